"""The laminate design problem on the genetic algorithm, its seeded runs and the refinement of
breadth and height (Murugan & Ganguli 2005, lower level).

:func:`laminate_design_problem` builds the OpenMDAO problem (ply-group codes, outer breadth and
height as design variables, :class:`DiscreteBoxBeamComp` and the Eq. (23) mismatch as the model,
:class:`LaminateGADriver` as the driver); :func:`run_laminate_design` runs it several times and
returns the best :class:`LaminateDesign`; :func:`refine_dimensions` polishes breadth and height at
a fixed layup. The walls (plies per wall, ply thickness) and the breadth and height bounds are a
study's data and have no defaults here.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import openmdao.api as om
from scipy.optimize import minimize

from ...components.structures.discrete_box_beam_comp import DiscreteBoxBeamComp
from ...specs import OrthotropicMaterial, load
from ...utils.checks import count, positive
from .driver import LaminateGADriver
from .layup import (FIXED_OUTER_PLIES, PLY_ANGLE_CHOICES, PLY_GROUPS, group_counts, num_groups_for, ply_codes,
                    wall_layup)
from .mismatch import STIFFNESS_NAMES, StiffnessMismatchComp, validate_targets

DESIGN_VARIABLES = ("ply_choice", "width", "height")
# The LaminateDesign fields that describe a design (what evaluate_laminate_design returns)
DESIGN_FIELDS = ("group_angles", "ply_choice", "ply_angles", "width", "height", "stiffness", "targets",
                 "relative_errors", "objective", "box_mass_per_length", "nonstructural_mass_per_length")

# The settings without defaults, and what each one is (for the error when one is missing).
REQUIRED_SETTINGS = {
    "plies_per_wall": "the plies in each wall, 2*(1 + 2*n) for n ply groups (Eq. 25)",
    "ply_thickness": "the ply thickness in m",
    "width_bounds": "the (lower, upper) bounds of the outer breadth (chordwise) in m",
    "height_bounds": "the (lower, upper) bounds of the outer height in m",
}


def _material(material) -> OrthotropicMaterial:
    spec = load(material, kind="material") if isinstance(material, str) else material
    if not isinstance(spec, OrthotropicMaterial):
        raise ValueError(f"material: the laminate design needs an orthotropic ply material, got {spec!r}")
    return spec


def _check_required(**settings):
    """A ValueError naming the first of ``settings`` left out (None)."""
    for name, value in settings.items():
        if value is None:
            raise ValueError(f"{name}: a required keyword argument, {REQUIRED_SETTINGS[name]}; none was given")


def _bounds(name: str, given, minimum: float) -> tuple[float, float]:
    """``(lower, upper)`` (m) of a breadth or height, above ``minimum`` (m, twice the wall)."""
    if np.shape(given) != (2,):
        raise ValueError(f"{name}: expected (lower, upper) in m, got {given!r}")
    lower, upper = (float(value) for value in given)
    if not (np.isfinite(lower) and np.isfinite(upper) and minimum < lower < upper):
        raise ValueError(f"{name}: need {minimum:.4g} m (twice the wall thickness) < lower < upper, got {given!r}")
    return lower, upper


def _check_probability(name: str, value):
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating) or not 0.0 <= value <= 1.0:
        raise ValueError(f"{name}: a probability in [0, 1] is needed, got {value!r}")


def laminate_design_problem(targets, material, *, plies_per_wall: int | None = None,
                            ply_thickness: float | None = None, width_bounds=None, height_bounds=None,
                            seed: int = 0, pop_size: int = 20, max_gen: int = 50, Pc: float = 0.5,
                            Pm: float = 0.01, bits: int = 8, initial_group_angles=None) -> om.Problem:
    """Seed 002's lower-level problem on a seeded :class:`LaminateGADriver`, not yet set up.

    Parameters
    ----------
    targets : mapping or sequence
        Target ``EI_flap`` (EI_y), ``EI_lag`` (EI_z), ``GJ`` in N*m**2 (see :func:`validate_targets`).
        Seed 002's targets are nondimensional; multiply them by ``m0 Omega**2 R**4``.
    material : str or OrthotropicMaterial
        Ply material, or the name of a built-in one (``graphite_epoxy``, ``boron_epoxy``,
        ``s_glass_epoxy``: Table 6).
    plies_per_wall : int
        Required. Plies in each wall, ``2 (1 + 2 n)`` for ``n`` chosen groups (Eq. 25; the paper
        has 26, six groups).
    ply_thickness : float
        Required. Ply thickness (m).
    width_bounds, height_bounds : (float, float)
        Required. Outer breadth (chordwise) and height bounds ``(lower, upper)`` (m); each lower
        bound must exceed twice the wall thickness ``plies_per_wall * ply_thickness``.
    seed : int
        Seed of the GA run, 0 <= seed < 2**32.
    pop_size, max_gen : int
        Population size (SimpleGADriver rounds an odd size up) and generations after the initial one.
    Pc, Pm : float
        Crossover probability per bit site of a pair and mutation probability per bit.
    bits : int
        Bits encoding each of breadth and height.
    initial_group_angles : sequence of float, optional
        The ply-group angles (deg) of the initial design, which SimpleGADriver places in the first
        population; default all 0. The initial breadth and height are the middle of their bounds.

    Returns
    -------
    om.Problem
        Design variables ``ply_choice`` (integer codes 0..3, one per group, into
        :data:`PLY_ANGLE_CHOICES`), ``width``, ``height`` (m); objective ``stiffness_mismatch``
        (Eq. 23); the targets are the inputs ``<name>_target``; the box outputs (``EI_flap``,
        ``EI_lag``, ``GJ``, ``EA``, ``mass_per_length``, ...) are promoted.

    Raises
    ------
    ValueError
        Naming the argument, when one of the required settings is missing or any argument is invalid.
    """
    _check_required(plies_per_wall=plies_per_wall, ply_thickness=ply_thickness, width_bounds=width_bounds,
                    height_bounds=height_bounds)
    targets = validate_targets(targets)
    spec = _material(material)
    num_groups = num_groups_for(plies_per_wall)
    if isinstance(ply_thickness, bool) or not isinstance(ply_thickness, int | float | np.floating) \
            or not (np.isfinite(ply_thickness) and ply_thickness > 0.0):
        raise ValueError(f"ply_thickness: must be a positive length in m, got {ply_thickness!r}")
    count(seed, "seed", 0, 2**32 - 1)
    count(pop_size, "pop_size", 2)
    count(max_gen, "max_gen", 1)
    count(bits, "bits", 1, 30)
    _check_probability("Pc", Pc)
    _check_probability("Pm", Pm)
    initial_codes = np.zeros(num_groups, dtype=int) if initial_group_angles is None \
        else ply_codes(initial_group_angles, plies_per_wall)
    # The walls meet inside the box unless each dimension exceeds twice the wall thickness.
    wall = plies_per_wall * ply_thickness
    width_bounds = _bounds("width_bounds", width_bounds, 2.0 * wall)
    height_bounds = _bounds("height_bounds", height_bounds, 2.0 * wall)

    problem = om.Problem(reports=False)
    model = problem.model
    design = model.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
    design.add_discrete_output("ply_choice", val=initial_codes, desc="code per ply group into PLY_ANGLE_CHOICES")
    design.add_output("width", val=np.mean(width_bounds), shape=(1,), units="m", desc="outer breadth (chordwise)")
    design.add_output("height", val=np.mean(height_bounds), shape=(1,), units="m", desc="outer height")
    box = DiscreteBoxBeamComp(num_stations=1, material=spec, choices=PLY_GROUPS, fixed_outer_plies=FIXED_OUTER_PLIES,
                              num_groups=num_groups, symmetric=True)
    model.add_subsystem("box", box, promotes=["*"])
    model.add_subsystem("mismatch", StiffnessMismatchComp(), promotes=["*"])
    for name, value in targets.items():
        model.set_input_defaults(f"{name}_target", value, units="N*m**2")
    model.set_input_defaults("ply_thickness", [ply_thickness], units="m")
    model.add_design_var("ply_choice", lower=0, upper=len(PLY_ANGLE_CHOICES) - 1)
    model.add_design_var("width", lower=width_bounds[0], upper=width_bounds[1], units="m")
    model.add_design_var("height", lower=height_bounds[0], upper=height_bounds[1], units="m")
    model.add_objective("stiffness_mismatch")
    problem.driver = LaminateGADriver(pop_size=int(pop_size), max_gen=int(max_gen), Pc=float(Pc), Pm=float(Pm),
                                      seed=int(seed), bits={"width": int(bits), "height": int(bits)})
    return problem


@dataclass(frozen=True)
class LaminateDesign:
    """Best box beam found by :func:`run_laminate_design`.

    Attributes
    ----------
    group_angles : tuple of float
        ``theta_2..theta_(n+1)`` of Eq. (25) (deg), each from :data:`PLY_ANGLE_CHOICES`.
    ply_choice : tuple of int
        Their integer codes.
    ply_angles : tuple of float
        The whole wall layup (deg), outer to inner (:func:`wall_layup`).
    width, height : float
        Outer breadth (chordwise) and height (m).
    stiffness, targets : dict
        Achieved and target ``EI_flap``, ``EI_lag``, ``GJ`` (N*m**2).
    relative_errors : dict
        ``(S - S_target) / S_target`` per stiffness (positive: too stiff).
    objective : float
        Eq. (23) at the design, the sum of the squared relative errors.
    box_mass_per_length : float
        Wall mass per span (kg/m).
    nonstructural_mass_per_length : float or None
        ``target_mass_per_length - box_mass_per_length`` (kg/m) when a target mass was given, the
        mass to add (negative: the walls alone exceed the target).
    ga_objective : float
        Lowest Eq. (23) value the GA runs reached, before any refinement of breadth and height.
    refined : bool
        Whether breadth and height were refined after each GA run (:func:`refine_dimensions`).
    history, history_mean : ndarray, shape (num_runs, max_gen + 1)
        Lowest and mean Eq. (23) value of each generation of each run (the GA's convergence).
    run_objectives : tuple of float
        Best Eq. (23) value of each run (after refinement, if any); the design is the lowest.
    num_evaluations : int
        Model evaluations of all GA runs and refinements.
    seed : int
        Seed of the search; run ``k`` used ``seed + k``.
    """

    group_angles: tuple
    ply_choice: tuple
    ply_angles: tuple
    width: float
    height: float
    stiffness: dict
    targets: dict
    relative_errors: dict
    objective: float
    box_mass_per_length: float
    nonstructural_mass_per_length: float | None
    ga_objective: float
    refined: bool
    history: np.ndarray
    history_mean: np.ndarray
    run_objectives: tuple
    num_evaluations: int
    seed: int

    def evaluation(self) -> dict:
        """The fields that describe the design (:data:`DESIGN_FIELDS`), as
        :func:`evaluate_laminate_design` returns them for a given box beam."""
        return {field: getattr(self, field) for field in DESIGN_FIELDS}

    def group_counts(self) -> dict:
        """Number of ply groups of each kind (:func:`~.layup.group_counts`)."""
        return group_counts(self.group_angles)


def run_laminate_design(targets, material, *, plies_per_wall: int | None = None,
                        ply_thickness: float | None = None, width_bounds=None, height_bounds=None,
                        seed: int = 0, pop_size: int = 20, max_gen: int = 50, Pc: float = 0.5, Pm: float = 0.01,
                        bits: int = 8, num_runs: int = 5, refine: bool = False, initial_group_angles=None,
                        target_mass_per_length: float | None = None) -> LaminateDesign:
    """Seed 002's lower level: the box beam whose EI_flap, EI_lag, GJ best match ``targets`` (Eq. 23).

    Runs the GA of :func:`laminate_design_problem` ``num_runs`` times, run ``k`` with seed
    ``seed + k`` (the paper: "The GA is run several times, and the optimum solution is taken as the
    value that gives the lowest (almost zero) J"), and returns the best design. Population 20,
    crossover 0.5 and mutation 0.01 are the paper's; generations, runs and bits are not given
    there (defaults 50, 5, 8).

    Parameters
    ----------
    targets, material, plies_per_wall, ply_thickness, width_bounds, height_bounds, seed, pop_size,
    max_gen, Pc, Pm, bits, initial_group_angles
        As in :func:`laminate_design_problem`; ``plies_per_wall``, ``ply_thickness`` (m),
        ``width_bounds`` and ``height_bounds`` (m) are required.
    num_runs : int
        Independent GA runs.
    refine : bool
        After each GA run, minimize Eq. (23) over breadth and height at the run's best layup
        (:func:`refine_dimensions`; not in the paper), then keep the best run.
    target_mass_per_length : float, optional
        Blade mass per length (kg/m); the result then gives the non-structural mass that makes it up.

    Returns
    -------
    LaminateDesign
        Raises ValueError as :func:`laminate_design_problem` does, and for ``num_runs`` and
        ``target_mass_per_length``.
    """
    _check_required(plies_per_wall=plies_per_wall, ply_thickness=ply_thickness, width_bounds=width_bounds,
                    height_bounds=height_bounds)
    count(num_runs, "num_runs", 1)
    count(seed, "seed", 0, 2**32 - num_runs)
    _check_target_mass(target_mass_per_length)
    problem = laminate_design_problem(targets, material, plies_per_wall=plies_per_wall, ply_thickness=ply_thickness,
                                      width_bounds=width_bounds, height_bounds=height_bounds, seed=seed,
                                      pop_size=pop_size, max_gen=max_gen, Pc=Pc, Pm=Pm, bits=bits,
                                      initial_group_angles=initial_group_angles)
    driver = problem.driver
    problem.setup()
    problem.final_setup()
    initial = {name: problem.get_val(name).copy() for name in DESIGN_VARIABLES}

    best, history, history_mean, ga_objectives, run_objectives, evaluations = None, [], [], [], [], 0
    for run in range(num_runs):
        for name, value in initial.items():
            problem.set_val(name, value)
        driver.options["seed"] = int(seed) + run
        problem.run_driver()
        history.append(driver.generation_best)
        history_mean.append(driver.generation_mean)
        ga_objectives.append(float(problem.get_val("stiffness_mismatch")[0]))
        evaluations += driver.num_evaluations
        if refine:
            evaluations += refine_dimensions(problem)
        run_objectives.append(float(problem.get_val("stiffness_mismatch")[0]))
        if best is None or run_objectives[-1] < best[0]:
            best = (run_objectives[-1], {name: problem.get_val(name).copy() for name in DESIGN_VARIABLES})
    for name, value in best[1].items():
        problem.set_val(name, value)
    problem.run_model()
    design = _design_of(problem, target_mass_per_length)
    problem.cleanup()
    return LaminateDesign(**design, ga_objective=min(ga_objectives), refined=refine, history=np.array(history),
                          history_mean=np.array(history_mean), run_objectives=tuple(run_objectives),
                          num_evaluations=evaluations, seed=int(seed))


def evaluate_laminate_design(targets, material, group_angles, width: float, height: float, *,
                             target_mass_per_length: float | None = None, **settings) -> dict:
    """A given box beam in the model of :func:`laminate_design_problem`: ``group_angles``
    (theta_2..theta_(n+1) of Eq. (25), deg; 45 stands for a +-45 pair), outer ``width`` and
    ``height`` (m), and ``settings`` (``plies_per_wall``, ``ply_thickness``, ``width_bounds``,
    ``height_bounds``: as for :func:`laminate_design_problem`).

    Returns
    -------
    dict
        The fields of :class:`LaminateDesign` that describe a design (``group_angles`` to
        ``nonstructural_mass_per_length``, :data:`DESIGN_FIELDS`), without the search's.
    """
    _check_target_mass(target_mass_per_length)
    problem = laminate_design_problem(targets, material, initial_group_angles=group_angles, **settings)
    wall = settings["plies_per_wall"] * settings["ply_thickness"]
    for name, value in (("width", width), ("height", height)):
        positive(value, name, f"an outer dimension in m above twice the wall thickness ({2 * wall:.4g} m)")
        if value <= 2.0 * wall:
            raise ValueError(f"{name}: expected an outer dimension in m above twice the wall thickness "
                             f"({2 * wall:.4g} m), got {value!r}")
    problem.setup()
    problem.set_val("width", [width], units="m")
    problem.set_val("height", [height], units="m")
    problem.run_model()
    design = _design_of(problem, target_mass_per_length)
    problem.cleanup()
    return design


def _check_target_mass(target_mass_per_length):
    if target_mass_per_length is not None:
        positive(target_mass_per_length, "target_mass_per_length", "a positive mass per length in kg/m")


def _design_of(problem: om.Problem, target_mass_per_length: float | None) -> dict:
    """The current design of a :func:`laminate_design_problem` problem as the LaminateDesign fields
    of :data:`DESIGN_FIELDS`; the non-structural mass that makes up ``target_mass_per_length``
    (kg/m), None without one (a warning when the walls alone exceed it)."""
    codes = tuple(int(code) for code in np.asarray(problem.get_val("ply_choice")).astype(int))
    group_angles = tuple(PLY_ANGLE_CHOICES[code] for code in codes)
    stiffness = {name: float(problem.get_val(name)[0]) for name in STIFFNESS_NAMES}
    targets = {name: float(problem.get_val(f"{name}_target")[0]) for name in STIFFNESS_NAMES}
    box_mass = float(problem.get_val("mass_per_length")[0])
    nonstructural = None if target_mass_per_length is None else float(target_mass_per_length) - box_mass
    if nonstructural is not None and nonstructural < 0.0:
        warnings.warn(f"the box walls ({box_mass:.4g} kg/m) exceed the target mass per length "
                      f"({target_mass_per_length:.4g} kg/m)", stacklevel=3)
    return {"group_angles": group_angles, "ply_choice": codes, "ply_angles": wall_layup(group_angles),
            "width": float(problem.get_val("width", units="m")[0]),
            "height": float(problem.get_val("height", units="m")[0]),
            "stiffness": stiffness, "targets": targets,
            "relative_errors": {name: (stiffness[name] - targets[name]) / targets[name] for name in STIFFNESS_NAMES},
            "objective": float(problem.get_val("stiffness_mismatch")[0]),
            "box_mass_per_length": box_mass, "nonstructural_mass_per_length": nonstructural}


def refine_dimensions(problem: om.Problem) -> int:
    """Minimize Eq. (23) over breadth and height at the problem's current layup, within the bounds
    of the ``width`` and ``height`` design variables, and leave the problem at the result.

    L-BFGS-B on the bounds mapped to [0, 1], with OpenMDAO's total derivatives (the box beam's
    complex-step partials and the mismatch's analytic ones). The binary GA resolves breadth and
    height only to its bit grid, and with a population of 20 seldom reaches even that; the layup it
    found is kept. The result is kept only if it improves on the starting point.

    Returns
    -------
    int
        Model evaluations made.
    """
    design_vars = problem.model.get_design_vars(use_prom_ivc=True)
    lower = np.array([design_vars[name]["lower"] for name in ("width", "height")], dtype=float).ravel()
    span = np.array([design_vars[name]["upper"] for name in ("width", "height")], dtype=float).ravel() - lower
    evaluations = 0

    def mismatch_and_gradient(x):
        nonlocal evaluations
        evaluations += 1
        problem.set_val("width", [lower[0] + span[0] * x[0]], units="m")
        problem.set_val("height", [lower[1] + span[1] * x[1]], units="m")
        problem.run_model()
        totals = problem.compute_totals(of=["stiffness_mismatch"], wrt=["width", "height"])
        gradient = np.array([totals["stiffness_mismatch", name][0, 0] for name in ("width", "height")]) * span
        return float(problem.get_val("stiffness_mismatch")[0]), gradient

    start = (np.array([problem.get_val("width", units="m")[0], problem.get_val("height", units="m")[0]]) - lower) / span
    start_value, _ = mismatch_and_gradient(start)
    result = minimize(mismatch_and_gradient, start, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * 2,
                      options={"ftol": 1e-15, "gtol": 1e-12, "maxiter": 200})
    mismatch_and_gradient(result.x if result.fun <= start_value else start)
    return evaluations
