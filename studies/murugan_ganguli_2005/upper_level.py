"""Upper level of Murugan & Ganguli (2005): the aeroelastic analysis of the uniform blade over
EI_flap, EI_lag, GJ and mass at mu = 0.3 (one OpenMDAO model), the central composite designs of
the vibration and stability spaces, their quadratic response surfaces, the vibration problem
(Eqs. 10-11) and the stability problems (Eqs. 12-14) on them, each optimum verified by the
analysis, and the Table 4 robustness check. The load indices, the coded spaces and the
differences from the paper's analysis are set out in README.md (Method)."""

from __future__ import annotations

import functools
import itertools
import math
from pathlib import Path

import openmdao.api as om

from mdo_rotor.api import (BaselineAnalysis, CentralCompositeGenerator, HubLoadIndexComp, Timings,
                           TrimmedVehicleGroup, UniformBladeComp, fit_coded_surfaces, fraction, hub_load_amplitudes,
                           json_ready, load, mode_table, optimize_on_fit, run_coded_doe)

from .paper import ALLOWANCE, BASELINE, DESIGN_VARIABLES, OPTIMA, SPACES, design_space, printed_design

VEHICLE = "murugan2005_helicopter"
REFERENCE_SCALES = load(VEHICLE).main_rotor.reference_scales()         # m0 Omega^2 R^n of Table 1
ADVANCE_RATIO = 0.3
GYRATION_RADIUS = 0.0283                                  # k_m/R: first torsion 4.551/rev (digest 2.2)
MODE_COUNTS = {"flap": 4, "lag": 4, "torsion": 2}         # the paper's normal-mode basis
RESPONSES = ("J_v", "J_d1", "J_d2", "lag_damping_percent")
# Fitted besides the responses: ln J_v. J_v spans a factor of eight over the vibration CCD (modes
# near 3-5/rev), and its quadratic surface predicts negative values, as the paper's Eq. 15 does;
# the surface of ln J_v stays positive when exponentiated and is the vibration objective.
FITTED = RESPONSES + ("log_J_v",)
VIBRATION_HARMONIC = 4                                    # N_b/rev
ROOT_HARMONICS = (1, 2)
CCD_ALPHA = 2.0
STABILITY_ALLOWANCES = (0.05, 0.10, 0.15, 0.20, 0.25)     # c of Eq. 14, Table 5
ROBUSTNESS_PERTURBATION = 0.03                            # Table 4
# Azimuths (a multiple of 4 above 16 for the 8/rev hub harmonics), beam elements, aerodynamic
# annuli. Full: the 4/rev hub loads within about 5 % of a 20-annulus model; quick: about 20 %.
DISCRETISATIONS = {"full": {"num_azimuth": 24, "num_elements": 10, "num_radial": 16},
                   "quick": {"num_azimuth": 20, "num_elements": 6, "num_radial": 6}}
_PROBLEM_NUMBERS = itertools.count(1)        # OpenMDAO wants every problem name unique
RECORDED = list(FITTED) + ["frequencies_per_rev", "real_part_per_rev", "frequency_per_rev", "hub_loads_nrev",
                           "root_loads_nrev", "collective", "cyclic_cos", "cyclic_sin", "shaft_angle", "CT_sigma"]


# -- the analysis -----------------------------------------------------------------------------

def _build_problem(quick: bool, name: str) -> om.Problem:
    """The analysis model, not yet set up."""
    vehicle = load(VEHICLE)
    rotor = vehicle.main_rotor
    grid = DISCRETISATIONS["quick" if quick else "full"]
    problem = om.Problem(name=f"{name}_{next(_PROBLEM_NUMBERS)}", reports=False)
    model = problem.model
    blade = UniformBladeComp(num_elements=grid["num_elements"], reference_mass=REFERENCE_SCALES["mass_per_length"],
                             radius=rotor.radius, rotor_speed=rotor.rotor_speed, gyration_radius=GYRATION_RADIUS)
    group = TrimmedVehicleGroup(vehicle=vehicle, inflow="linear", unsteady=True, stability=True,
                                mode_counts=MODE_COUNTS, structure=blade, **grid)
    model.add_subsystem("rotor", group, promotes=["*"])
    model.add_subsystem("indices", HubLoadIndexComp(
        max_harmonic=2 * rotor.num_blades, force_reference=REFERENCE_SCALES["force"],
        moment_reference=REFERENCE_SCALES["moment"], vibration_harmonic=VIBRATION_HARMONIC,
        root_harmonics=ROOT_HARMONICS), promotes=["*"])
    # Eq. 4 for the first lag mode: BladeModesComp orders the basis flap, lag, torsion
    first_lag = MODE_COUNTS["flap"]
    model.add_subsystem("lag_damping", om.ExecComp("lag_damping_percent = -100.0 * real_part / frequency",
                                                   has_diag_partials=True),
                        promotes_outputs=["lag_damping_percent"])
    model.connect("real_part_per_rev", "lag_damping.real_part", src_indices=[first_lag])
    model.connect("frequency_per_rev", "lag_damping.frequency", src_indices=[first_lag])
    model.add_subsystem("log_vibration", om.ExecComp("log_J_v = log(J_v)", has_diag_partials=True), promotes=["*"])
    return problem


def _set_baseline(problem: om.Problem) -> None:
    rotor = load(VEHICLE).main_rotor
    problem.set_val("flight_speed", ADVANCE_RATIO * rotor.tip_speed, units="m/s")
    for name, value in zip(DESIGN_VARIABLES, BASELINE):
        problem.set_val(name, value)


def analysis_problem(quick: bool = False) -> om.Problem:
    """The set-up analysis problem at the Table 1 baseline (``run_model`` runs it): inputs
    ``EI_flap_nd``, ``EI_lag_nd``, ``GJ_nd``, ``mass_nd``; outputs ``J_v``, ``J_d1``, ``J_d2``,
    ``lag_damping_percent``, the vacuum ``frequencies_per_rev`` (flap, lag, torsion modes), the
    Floquet ``real_part_per_rev`` and ``frequency_per_rev``, the trim."""
    problem = _build_problem(quick, f"murugan2005_analysis{'_quick' if quick else ''}")
    problem.setup()
    _set_baseline(problem)
    return problem


def modes(problem: om.Problem) -> list:
    """The mode table (:func:`~mdo_rotor.api.mode_table`): the paper's mode numbers of Table 3."""
    return mode_table(problem, problem.model.rotor.mode_types)


def hub_load_components(problem: om.Problem) -> dict:
    """The 4/rev hub load amplitudes over ``m0 Omega^2 R^2`` and ``m0 Omega^2 R^3`` (Figs. 2-3)."""
    return hub_load_amplitudes(problem, VIBRATION_HARMONIC, REFERENCE_SCALES["force"], REFERENCE_SCALES["moment"])


@functools.lru_cache(maxsize=2)
def _analysis(quick: bool) -> BaselineAnalysis:
    """One analysis per discretisation (each run starts from the classical trim guess, so results
    do not depend on the previous design)."""
    return BaselineAnalysis(lambda: analysis_problem(quick), SPACES["vibration"], RESPONSES,
                            details={"hub_loads_4rev": hub_load_components, "modes": modes})


def verify(design, quick: bool = False) -> dict:
    """The analysis of one physical design, with its ``hub_loads_4rev`` and ``modes`` and the
    percent changes from the baseline analysis (:meth:`~mdo_rotor.api.BaselineAnalysis.verify`;
    the damping change is Table 5's "increase in damping")."""
    return _analysis(bool(quick)).verify(design)


# -- design of experiments and response surfaces ----------------------------------------------

def run_doe(space, quick: bool = False, recorder_path=None) -> dict:
    """The 25-run central composite design (alpha = 2, one centre run) of ``space``, recorded in
    ``recorder_path`` (default ``<space>_doe.sql``): :func:`~mdo_rotor.api.run_coded_doe`, with
    ``quick``."""
    space = design_space(space)
    problem = _build_problem(quick, f"murugan2005_{space.name}_doe")
    generator = CentralCompositeGenerator(alpha=CCD_ALPHA, center_points=1, bounds_at="factorial")
    doe = run_coded_doe(problem, space, generator, recorder_path or f"{space.name}_doe.sql", RECORDED, RESPONSES,
                        vectors=("frequencies_per_rev",), prepare=_set_baseline)
    return json_ready({**doe, "quick": bool(quick)})


def fit_surfaces(doe: dict) -> dict:
    """Quadratic response surfaces (Eq. 5) of J_v, J_d1, J_d2, lag damping and ln J_v in the
    coded variables, from a :func:`run_doe` result (:func:`~mdo_rotor.api.fit_coded_surfaces`).
    With alpha = 2 and one centre run the centre run has unit leverage (the other 24 lie on the
    sphere |x| = 2): the intercept is the baseline analysis (docs/theory/optimization_doe.md)."""
    if not isinstance(doe, dict) or "recorder_path" not in doe:
        raise ValueError("fit_surfaces takes a run_doe result (a dict with 'space' and 'recorder_path')")
    return json_ready(fit_coded_surfaces(doe["recorder_path"], design_space(doe["space"]), FITTED))


# -- optimization on the response surfaces ----------------------------------------------------

def _surface_optimum(surfaces, space: str, objective: str, quick: bool, verify_optimum: bool, **options) -> dict:
    """:func:`~mdo_rotor.api.optimize_on_fit` on the surfaces of ``space``, verified by the analysis."""
    result = optimize_on_fit(surfaces, design_space(space), objective,
                             verify=(lambda design: verify(design, quick)) if verify_optimum else None, **options)
    return json_ready({"problem": space, **result})


def optimize_vibration(surfaces, *, objective: str = "log_J_v", verify_optimum: bool = True, quick: bool = False,
                       starts: int = 8, seed: int = 0) -> dict:
    """Eqs. 10-11 on the vibration space's surfaces: minimize J_v with J_d1 and J_d2 at most their
    baseline values, ``x in [-2, 2]^4``, SLSQP from the centre and ``starts - 1`` seeded points.
    ``objective``: the surface of ``log_J_v`` (default; positive J_v predictions) or of ``J_v``
    (the paper's Eq. 15 form, which predicts negative vibration here as in the paper). Returns
    :func:`~mdo_rotor.api.optimum_summary` with ``rs_J_v_change_percent`` (the predicted J_v
    change) and ``verified`` (the analysis at the optimum; the paper's -15 % is such a value)."""
    if objective not in ("log_J_v", "J_v"):
        raise ValueError(f"objective must be 'log_J_v' or 'J_v', got {objective!r}")
    report = _surface_optimum(surfaces, "vibration", objective, quick, verify_optimum, limited=("J_d1", "J_d2"),
                              num_starts=starts, seed=seed)
    report["objective"] = objective
    if objective == "log_J_v":
        change = report["rs_prediction"]["log_J_v"] - report["rs_baseline"]["log_J_v"]
        report["rs_J_v_change_percent"] = 100.0 * (math.exp(change) - 1)
    else:
        report["rs_J_v_change_percent"] = report["rs_change_percent"]["J_v"]
    return report


def optimize_stability(surfaces, c: float | None = None, *, verify_optimum: bool = True, quick: bool = False,
                       starts: int = 8, seed: int = 0) -> dict:
    """Eqs. 12-14 on the stability space's surfaces: maximize the first-lag damping with
    ``x in [-1, 1]^4``, unconstrained (``c=None``) or with J_v, J_d1 and J_d2 at most ``(1 + c)``
    times their baseline values (``c`` a fraction: 0.05 for the paper's 5 %, Eq. 22). Returns
    as :func:`optimize_vibration`, with ``c``; ``verified["change_percent"]`` is a Table 5 row."""
    c = fraction(c, "c", ALLOWANCE, allow_none=True)
    result = _surface_optimum(surfaces, "stability", "lag_damping_percent", quick, verify_optimum, maximize=True,
                              limited=() if c is None else ("J_v", "J_d1", "J_d2"), growth=c or 0.0,
                              num_starts=starts, seed=seed)
    result["c"] = c
    return result


def robustness(design, quick: bool = False, perturbation: float = ROBUSTNESS_PERTURBATION) -> dict:
    """Table 4: each variable ``+-perturbation`` (fraction) about ``design`` with the others
    held, by the analysis; J_v's change from the baseline analysis in percent (``rows``, and
    ``mean_change_percent`` over the successful perturbed analyses)."""
    return _analysis(bool(quick)).one_at_a_time(design, "J_v", perturbation)


# -- the whole upper level --------------------------------------------------------------------

def run_upper_level(out_dir, quick: bool = False, starts: int = 8, seed: int = 0) -> dict:
    """Both problems end to end: the baseline analysis, the two 25-run designs (recorded in
    ``out_dir/<space>_doe.sql``), their surfaces, the vibration optimum with its Table 3
    frequencies and Table 4 robustness, and the unconstrained and Table 5 stability optima, all
    verified by the analysis, and this analysis at the paper's own optima (``paper_optima``, with
    the paper's percent changes beside ours). Returns one JSON-serialisable dict with
    ``seconds`` per step."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    seconds = Timings()
    baseline = seconds.measure("baseline", verify, BASELINE, quick)
    results = {"quick": bool(quick), "discretisation": dict(DISCRETISATIONS["quick" if quick else "full"]),
               "baseline": baseline}
    for name in SPACES:
        doe = seconds.measure(f"{name}_doe", run_doe, name, quick, out / f"{name}_doe.sql")
        results[f"{name}_doe"] = doe
        results[f"{name}_surfaces"] = seconds.measure(f"{name}_fit", fit_surfaces, doe)
    options = {"quick": quick, "starts": starts, "seed": seed}
    vibration = seconds.measure("vibration_optimum", optimize_vibration, results["vibration_surfaces"], **options)
    results["vibration_optimum"] = vibration
    results["robustness"] = seconds.measure("robustness", robustness, vibration["design"], quick)
    results["stability_optima"] = seconds.measure("stability_optima", lambda: [
        optimize_stability(results["stability_surfaces"], c, **options) for c in (None, *STABILITY_ALLOWANCES)])
    results["frequencies"] = {"baseline": baseline["modes"], "vibration_optimum": vibration["verified"]["modes"]}
    results["paper_optima"] = seconds.measure("paper_optima", lambda: {
        label: {"paper_change_percent": entry["change_percent"], **verify(printed_design(label), quick)}
        for label, entry in OPTIMA.items()})
    seconds.total()
    results["seconds"] = seconds
    return json_ready(results)
