"""Lower-level box-beam design of Murugan & Ganguli (2005): a genetic algorithm picks the ply angles
and the outer breadth and height of a composite box beam so that its flap, lag and torsion
stiffnesses match upper-level targets.

Seed 002 (S. Murugan and R. Ganguli, Journal of Aircraft 42(4), 2005, section "Composite Box-Beam
Design: Lower-Level Problem"):

- objective, Eq. (23)::

      J = ((EI_y^f - EI_y)/EI_y^f)**2 + ((EI_z^f - EI_z)/EI_z^f)**2 + ((GJ^f - GJ)/GJ^f)**2

  with ``f`` the target, ``EI_y`` the flap (``EI_flap``) and ``EI_z`` the lag (``EI_lag``)
  stiffness. Every error is relative to its target, so J is dimensionless, independent of units
  and of the nondimensionalization, and weighs the three stiffnesses equally; ``J = 0.01`` is an
  RMS relative error of ``sqrt(0.01/3) = 5.8 %``. Axial stiffness and mass are not in J; mass is
  made up afterwards with non-structural mass;
- every wall has the layup of Eq. (25), ``[theta_1, (+-theta_2), ..., (+-theta_(n+1))]_s`` with
  ``theta_1 = 0`` fixed and ``theta_2..theta_(n+1)`` from {0, +-45, 90}; a ``+-0`` or ``+-90``
  group is two identical plies (the paper: 26 plies of 0.005 in, n = 6);
- design variables: the ply angles (discrete), the outer breadth ``b`` (chordwise) and height
  ``h`` (continuous, bounds per material); GA population 20, crossover 0.5, mutation 0.01.

The plies per wall, the ply thickness and the breadth and height bounds are required arguments:
they belong to a study (the paper's are in ``studies/murugan_ganguli_2005/published_tables.yaml``,
``box_beam_problem``), not to this package.

Encoding on OpenMDAO's ``SimpleGADriver`` (a binary GA: tournament selection, k-point crossover,
bit-flip mutation, elitism). Each ply group is an integer design variable ``ply_choice`` in
0..3 (two bits, no unused code) selecting ``theta`` from :data:`PLY_ANGLE_CHOICES`
``(0, +45, -45, 90)``; the group is the pair ``(theta, -theta)``. ``b`` and ``h`` are
continuous, each encoded on ``bits`` bits, i.e. ``2**bits`` evenly spaced levels from the lower to
the upper bound. The model is :class:`DiscreteBoxBeamComp` (one station) followed by
:class:`StiffnessMismatchComp`.

Modules: :mod:`.layup` (ply coding and wall layups), :mod:`.mismatch` (Eq. 23 and its targets),
:mod:`.driver` (the seeded, recording GA driver), :mod:`.problem` (the design problem, its runs and
the refinement of breadth and height), :mod:`.summary` (a design for a results file).

Public entry points: :func:`laminate_design_problem` (the problem with its seeded GA driver),
:func:`run_laminate_design` (several seeded runs, the best design, its stiffness errors and the
convergence history), :func:`evaluate_laminate_design` (a given box beam in the same model) and
the helpers :func:`ply_codes`, :func:`wall_layup`, :func:`num_groups_for`.
"""

from .driver import LaminateGADriver
from .layup import (
    ANGLE_TOLERANCE,
    FIXED_OUTER_PLIES,
    PLY_ANGLE_CHOICES,
    PLY_GROUPS,
    group_counts,
    num_groups_for,
    ply_codes,
    ply_counts,
    wall_layup,
)
from .mismatch import STIFFNESS_NAMES, StiffnessMismatchComp, validate_targets
from .summary import design_summary
from .problem import (
    DESIGN_FIELDS,
    DESIGN_VARIABLES,
    REQUIRED_SETTINGS,
    LaminateDesign,
    evaluate_laminate_design,
    laminate_design_problem,
    refine_dimensions,
    run_laminate_design,
)

__all__ = [
    "ANGLE_TOLERANCE", "DESIGN_FIELDS", "DESIGN_VARIABLES", "FIXED_OUTER_PLIES", "PLY_ANGLE_CHOICES", "PLY_GROUPS",
    "REQUIRED_SETTINGS", "STIFFNESS_NAMES", "LaminateDesign", "LaminateGADriver", "StiffnessMismatchComp",
    "design_summary", "evaluate_laminate_design", "group_counts", "laminate_design_problem", "num_groups_for",
    "ply_codes", "ply_counts", "refine_dimensions", "run_laminate_design", "validate_targets", "wall_layup",
]
