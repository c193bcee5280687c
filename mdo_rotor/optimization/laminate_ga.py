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
- every wall has the layup of Eq. (25), ``[theta_1, (+-theta_2), ..., (+-theta_7)]_s``: 26 plies
  of 0.005 in, ``theta_1 = 0`` fixed, ``theta_2..theta_7`` from {0, +-45, 90}; a ``+-0`` or
  ``+-90`` group is two identical plies;
- design variables: the ply angles (discrete), the outer breadth ``b`` (chordwise) and height
  ``h`` (continuous, bounds per material); GA population 20, crossover 0.5, mutation 0.01.

Encoding on OpenMDAO's ``SimpleGADriver`` (a binary GA: tournament selection, k-point crossover,
bit-flip mutation, elitism). Each ply group is an integer design variable ``ply_choice`` in
0..3 (two bits, no unused code) selecting ``theta`` from :data:`PLY_ANGLE_CHOICES`
``(0, +45, -45, 90)``; the group is the pair ``(theta, -theta)``. ``b`` and ``h`` are
continuous, each encoded on ``bits`` bits, i.e. ``2**bits`` evenly spaced levels from the lower to
the upper bound. The model is :class:`DiscreteBoxBeamComp` (one station) followed by
:class:`StiffnessMismatchComp`.

Public entry points: :func:`laminate_design_problem` (the problem with its seeded GA driver),
:func:`run_laminate_design` (several seeded runs, the best design, its stiffness errors and the
convergence history) and the helpers :func:`ply_codes`, :func:`wall_layup`,
:func:`num_groups_for`.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import openmdao.api as om
from openmdao.drivers.genetic_algorithm_driver import GeneticAlgorithm
from scipy.optimize import minimize

from ..components.structures.discrete_box_beam_comp import DiscreteBoxBeamComp
from ..specs import OrthotropicMaterial, load

INCH = 0.0254                                   # m
SEED002_PLY_THICKNESS = 0.005 * INCH            # m; the paper prints "0.005 in. (0.0127 mm)", 0.127 mm is meant
SEED002_PLIES_PER_WALL = 26                     # Eq. (25)
FIXED_OUTER_PLIES = (0.0,)                      # theta_1 = 0 deg, Eq. (25)

# Integer code -> ply angle theta (deg) of a group (theta, -theta). Four codes fill two bits, so no
# code is wasted; +45 and -45 give the same balanced group in two stacking orders.
PLY_ANGLE_CHOICES = (0.0, 45.0, -45.0, 90.0)
PLY_GROUPS = tuple((theta, theta) if theta in (0.0, 90.0) else (theta, -theta) for theta in PLY_ANGLE_CHOICES)

# Seed 002, "Low Vibration Blade Cross Section": outer breadth and height bounds (in) per material.
SEED002_DIMENSION_BOUNDS = {
    "graphite_epoxy": ((4.0, 5.0), (2.0, 3.0)),
    "boron_epoxy": ((3.0, 5.0), (2.0, 3.0)),
    "s_glass_epoxy": ((5.0, 7.0), (3.0, 4.0)),
}

STIFFNESS_NAMES = ("EI_flap", "EI_lag", "GJ")   # EI_y (flap), EI_z (lag), GJ of Eq. (23)
DESIGN_VARIABLES = ("ply_choice", "width", "height")
ANGLE_TOLERANCE = 1e-9                          # deg, to match a given angle with a choice


def num_groups_for(plies_per_wall) -> int:
    """Number of chosen ply groups ``n`` in a wall of ``plies_per_wall`` plies laid up as Eq. (25),
    ``[0, (+-theta_2), ..., (+-theta_(n+1))]_s``: ``plies_per_wall = 2 (1 + 2 n)``, i.e. 6, 10,
    14, ..., 26 (seed 002, n = 6), ..."""
    if isinstance(plies_per_wall, bool) or not isinstance(plies_per_wall, int | np.integer) \
            or plies_per_wall < 6 or (plies_per_wall - 2) % 4 != 0:
        raise ValueError("plies_per_wall: an Eq. (25) wall [0, (+-theta_2), ..., (+-theta_(n+1))]_s has "
                         f"2*(1 + 2*n) plies with n >= 1 (6, 10, 14, ..., 26, ...), got {plies_per_wall!r}")
    return (int(plies_per_wall) - 2) // 4


def ply_codes(group_angles, plies_per_wall=None) -> np.ndarray:
    """Integer codes (indices into :data:`PLY_ANGLE_CHOICES`) of the group angles
    ``theta_2..theta_(n+1)`` (deg) of Eq. (25).

    Parameters
    ----------
    group_angles : sequence of float
        One angle per ply group, each one of 0, 45, -45, 90 deg.
    plies_per_wall : int, optional
        When given, the number of groups must be :func:`num_groups_for` of it.

    Returns
    -------
    ndarray of int, shape (n,)
    """
    try:
        angles = np.asarray(group_angles, dtype=float) if _is_sequence(group_angles) else None
    except (TypeError, ValueError):
        angles = None
    if angles is None or angles.ndim != 1 or angles.size == 0:
        raise ValueError(f"group_angles: expected a sequence of ply-group angles (deg), got {group_angles!r}")
    if plies_per_wall is not None and angles.size != num_groups_for(plies_per_wall):
        raise ValueError(f"group_angles: a {plies_per_wall}-ply wall has {num_groups_for(plies_per_wall)} ply "
                         f"groups, got {angles.size}")
    choices = np.array(PLY_ANGLE_CHOICES)
    match = np.abs(angles[:, None] - choices[None, :]) <= ANGLE_TOLERANCE
    unknown = ~match.any(axis=1)
    if np.any(unknown):
        raise ValueError(f"group_angles: unknown ply angle {float(angles[unknown][0]):g} deg; the choices are "
                         f"{PLY_ANGLE_CHOICES} deg")
    return np.argmax(match, axis=1)


def wall_layup(group_angles) -> tuple:
    """The whole wall of Eq. (25), outer to inner (deg): ``[0, (+-theta_2), ..., (+-theta_(n+1))]_s``
    with ``(+-theta)`` the pair ``(theta, -theta)`` and ``+-0``, ``+-90`` two identical plies;
    ``2 (1 + 2 n)`` plies for ``n`` groups."""
    half = list(FIXED_OUTER_PLIES)
    for code in ply_codes(group_angles):
        half.extend(PLY_GROUPS[code])
    return tuple(half + half[::-1])


def _is_sequence(value) -> bool:
    return not isinstance(value, str) and isinstance(value, Sequence | np.ndarray)


def validate_targets(targets) -> dict:
    """Target stiffnesses (N*m**2) as ``{"EI_flap", "EI_lag", "GJ"}``, from a mapping with those
    keys or a sequence of three values in that order; each must be finite and positive (Eq. 23
    divides by them)."""
    if isinstance(targets, Mapping):
        if set(targets) != set(STIFFNESS_NAMES):
            raise ValueError(f"targets: expected the keys {STIFFNESS_NAMES}, got {tuple(targets)}")
        values = {name: targets[name] for name in STIFFNESS_NAMES}
    else:
        if not _is_sequence(targets) or np.ndim(targets) != 1 or len(targets) != 3:
            raise ValueError("targets: expected three stiffnesses (EI_flap, EI_lag, GJ) in N*m**2, "
                             f"got {targets!r}")
        values = dict(zip(STIFFNESS_NAMES, targets))
    checked = {}
    for name, value in values.items():
        is_number = isinstance(value, int | float | np.integer | np.floating) and not isinstance(value, bool)
        number = float(value) if is_number else np.nan
        if not (np.isfinite(number) and number > 0.0):
            raise ValueError(f"targets: {name} must be a positive, finite stiffness in N*m**2, got {value!r}")
        checked[name] = number
    return checked


class StiffnessMismatchComp(om.ExplicitComponent):
    """Normalized stiffness mismatch of seed 002, Eq. (23).

    ``stiffness_mismatch = sum over (EI_flap, EI_lag, GJ) of ((S_target - S) / S_target)**2``,
    dimensionless, zero exactly at the targets. The targets are inputs so that an upper level can
    connect them. Analytic partials, with ``r = (S_target - S) / S_target``:
    ``dJ/dS = -2 r / S_target`` and ``dJ/dS_target = 2 r S / S_target**2``.
    """

    def setup(self):
        for name in STIFFNESS_NAMES:
            self.add_input(name, val=1.0, units="N*m**2", desc=f"achieved {name}")
            self.add_input(f"{name}_target", val=1.0, units="N*m**2", desc=f"target {name} (positive)")
        self.add_output("stiffness_mismatch", val=0.0, desc="Eq. (23): sum of squared relative stiffness errors")

    def setup_partials(self):
        for name in STIFFNESS_NAMES:
            self.declare_partials("stiffness_mismatch", [name, f"{name}_target"])

    def _relative_errors(self, inputs):
        for name in STIFFNESS_NAMES:
            target = inputs[f"{name}_target"]
            if np.any(target.real <= 0.0):
                raise ValueError(f"{self.msginfo}: {name}_target must be positive, got {target.real}")
            yield name, target, inputs[name], (target - inputs[name]) / target

    def compute(self, inputs, outputs):
        outputs["stiffness_mismatch"] = sum(r**2 for *_, r in self._relative_errors(inputs))

    def compute_partials(self, inputs, partials):
        for name, target, value, r in self._relative_errors(inputs):
            partials["stiffness_mismatch", name] = -2.0 * r / target
            partials["stiffness_mismatch", f"{name}_target"] = 2.0 * r * value / target**2


class _GenerationRecordingGA(GeneticAlgorithm):
    """OpenMDAO's genetic algorithm, keeping the fitness of every generation as it enters selection
    (after elitism has put the best point so far back into the population)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.generation_fitness = []

    def tournament(self, old_gen, fitness):
        self.generation_fitness.append(np.array(fitness, dtype=float))
        return super().tournament(old_gen, fitness)


class LaminateGADriver(om.SimpleGADriver):
    """``om.SimpleGADriver`` with a ``seed`` option and a record of every generation.

    SimpleGADriver draws its initial Latin hypercube from ``SimpleGADriver_seed`` (an environment
    variable read at construction) and its selection, crossover and mutation from numpy's global
    random generator. With ``seed`` set, a run seeds both from it and restores the global generator
    afterwards, so equal seeds give equal runs and callers' random streams are left alone (not
    thread-safe: the global generator is shared while a run lasts).

    After ``run``: ``generation_best`` and ``generation_mean`` hold the lowest and the mean fitness
    of each generation, ``max_gen + 1`` values (generation 0 is the initial population; elitism
    keeps the best non-increasing), and ``num_evaluations`` counts the model evaluations.
    OpenMDAO 3.45 deprecates SimpleGADriver in favour of pymooDriver (pymoo is not a dependency of
    this package); the deprecation warning is silenced here.
    """

    def __init__(self, **kwargs):
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=".*SimpleGADriver.*deprecated", category=om.OMDeprecationWarning)
            super().__init__(**kwargs)
        self.generation_best = np.zeros(0)
        self.generation_mean = np.zeros(0)
        self.num_evaluations = 0

    def _declare_options(self):
        super()._declare_options()
        self.options.declare("seed", default=None, types=int, allow_none=True, lower=0, upper=2**32 - 1,
                             desc="random seed of a run (initial population, selection, crossover, mutation)")

    def _setup_driver(self, problem):
        super()._setup_driver(problem)
        self._ga = _GenerationRecordingGA(self.objective_callback, comm=self._ga.comm, model_mpi=self._ga.model_mpi)

    def objective_callback(self, x, icase):
        self.num_evaluations += 1
        return super().objective_callback(x, icase)

    def run(self):
        self._ga.generation_fitness = []
        self.num_evaluations = 0
        seed = self.options["seed"]
        saved_state = np.random.get_state()
        try:
            if seed is not None:
                self._randomstate = seed       # the initial population's Latin hypercube
                np.random.seed(seed)           # selection, crossover and mutation
            with warnings.catch_warnings():    # pydoe 1.7 prefers its newer 'seed' argument
                warnings.filterwarnings("ignore", message=".*random_state.*", category=DeprecationWarning)
                warnings.filterwarnings("ignore", message=".*random_state.*", category=FutureWarning)
                failed = super().run()
        finally:
            if seed is not None:
                np.random.set_state(saved_state)
        fitness = np.array(self._ga.generation_fitness)
        self.generation_best = fitness.min(axis=1)
        self.generation_mean = fitness.mean(axis=1)
        return failed


def _material(material) -> OrthotropicMaterial:
    spec = load(material, kind="material") if isinstance(material, str) else material
    if not isinstance(spec, OrthotropicMaterial):
        raise ValueError(f"material: the laminate design needs an orthotropic ply material, got {spec!r}")
    return spec


def _bounds(name: str, given, seed_bounds, minimum: float) -> tuple[float, float]:
    if given is None:
        if seed_bounds is None:
            raise ValueError(f"{name}: no default bounds for this material (seed 002 gives them for "
                             f"{', '.join(SEED002_DIMENSION_BOUNDS)}); pass (lower, upper) in m")
        given = tuple(value * INCH for value in seed_bounds)
    if np.shape(given) != (2,):
        raise ValueError(f"{name}: expected (lower, upper) in m, got {given!r}")
    lower, upper = (float(value) for value in given)
    if not (np.isfinite(lower) and np.isfinite(upper) and minimum < lower < upper):
        raise ValueError(f"{name}: need {minimum:.4g} m (twice the wall thickness) < lower < upper, got {given!r}")
    return lower, upper


def _check_int(name: str, value, lower: int, upper: int | None = None):
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < lower \
            or (upper is not None and value > upper):
        bound = f" and <= {upper}" if upper is not None else ""
        raise ValueError(f"{name}: expected an integer >= {lower}{bound}, got {value!r}")


def _check_probability(name: str, value):
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating) or not 0.0 <= value <= 1.0:
        raise ValueError(f"{name}: a probability in [0, 1] is needed, got {value!r}")


def laminate_design_problem(targets, material, *, plies_per_wall: int = SEED002_PLIES_PER_WALL,
                            ply_thickness: float = SEED002_PLY_THICKNESS, width_bounds=None, height_bounds=None,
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
        Plies in each wall, ``2 (1 + 2 n)`` for ``n`` chosen groups (26: six groups, Eq. 25).
    ply_thickness : float
        Ply thickness (m); 0.005 in by default.
    width_bounds, height_bounds : (float, float), optional
        Outer breadth (chordwise) and height bounds (m); default: seed 002's for its three
        materials (4-5 x 2-3 in graphite/epoxy, 3-5 x 2-3 in boron/epoxy, 5-7 x 3-4 in S-glass).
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
    """
    targets = validate_targets(targets)
    spec = _material(material)
    num_groups = num_groups_for(plies_per_wall)
    if isinstance(ply_thickness, bool) or not isinstance(ply_thickness, int | float | np.floating) \
            or not (np.isfinite(ply_thickness) and ply_thickness > 0.0):
        raise ValueError(f"ply_thickness: must be a positive length in m, got {ply_thickness!r}")
    _check_int("seed", seed, 0, 2**32 - 1)
    _check_int("pop_size", pop_size, 2)
    _check_int("max_gen", max_gen, 1)
    _check_int("bits", bits, 1, 30)
    _check_probability("Pc", Pc)
    _check_probability("Pm", Pm)
    initial_codes = np.zeros(num_groups, dtype=int) if initial_group_angles is None \
        else ply_codes(initial_group_angles, plies_per_wall)
    seed_bounds = SEED002_DIMENSION_BOUNDS.get(spec.name, (None, None))
    wall = plies_per_wall * ply_thickness
    width_bounds = _bounds("width_bounds", width_bounds, seed_bounds[0], 2.0 * wall)
    height_bounds = _bounds("height_bounds", height_bounds, seed_bounds[1], 2.0 * wall)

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

    def group_counts(self) -> dict:
        """Number of ply groups of each kind, ``{0.0: n_0, 45.0: n_45, 90.0: n_90}``: the stacking
        order and the sign of a +-45 pair do not change the stiffness of balanced walls."""
        return {kind: sum(1 for theta in self.group_angles if abs(theta) == kind) for kind in (0.0, 45.0, 90.0)}


def run_laminate_design(targets, material, *, plies_per_wall: int = SEED002_PLIES_PER_WALL,
                        ply_thickness: float = SEED002_PLY_THICKNESS, width_bounds=None, height_bounds=None,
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
        As in :func:`laminate_design_problem`.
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
    """
    _check_int("num_runs", num_runs, 1)
    _check_int("seed", seed, 0, 2**32 - num_runs)
    if target_mass_per_length is not None and not (isinstance(target_mass_per_length, int | float | np.floating)
                                                   and np.isfinite(target_mass_per_length)
                                                   and target_mass_per_length > 0.0):
        raise ValueError(f"target_mass_per_length: must be a positive mass per length in kg/m, "
                         f"got {target_mass_per_length!r}")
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
    design = _design_of(problem)
    problem.cleanup()
    nonstructural = None
    if target_mass_per_length is not None:
        nonstructural = float(target_mass_per_length) - design["box_mass_per_length"]
        if nonstructural < 0.0:
            warnings.warn(f"run_laminate_design: the box walls ({design['box_mass_per_length']:.4g} kg/m) "
                          f"exceed the target mass per length ({target_mass_per_length:.4g} kg/m)", stacklevel=2)
    return LaminateDesign(**design, nonstructural_mass_per_length=nonstructural, ga_objective=min(ga_objectives),
                          refined=refine, history=np.array(history), history_mean=np.array(history_mean),
                          run_objectives=tuple(run_objectives), num_evaluations=evaluations, seed=int(seed))


def _design_of(problem: om.Problem) -> dict:
    """The current design of a :func:`laminate_design_problem` problem as LaminateDesign fields."""
    codes = tuple(int(code) for code in np.asarray(problem.get_val("ply_choice")).astype(int))
    group_angles = tuple(PLY_ANGLE_CHOICES[code] for code in codes)
    stiffness = {name: float(problem.get_val(name)[0]) for name in STIFFNESS_NAMES}
    targets = {name: float(problem.get_val(f"{name}_target")[0]) for name in STIFFNESS_NAMES}
    return {"group_angles": group_angles, "ply_choice": codes, "ply_angles": wall_layup(group_angles),
            "width": float(problem.get_val("width", units="m")[0]),
            "height": float(problem.get_val("height", units="m")[0]),
            "stiffness": stiffness, "targets": targets,
            "relative_errors": {name: (stiffness[name] - targets[name]) / targets[name] for name in STIFFNESS_NAMES},
            "objective": float(problem.get_val("stiffness_mismatch")[0]),
            "box_mass_per_length": float(problem.get_val("mass_per_length")[0])}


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
