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

import numpy as np
import openmdao.api as om

from mdo_rotor.api import (BaselineAnalysis, CaseStatusDOEDriver, CentralCompositeGenerator, HubLoadIndexComp,
                           QuadraticResponseSurface, Timings, TrimmedVehicleGroup, UniformBladeComp,
                           fit_recorded_cases, json_ready, load, optimize_on_surrogates, optimum_summary,
                           read_recorded_cases, run_recorded_doe, surface_summary)

from .paper import BASELINE, DESIGN_VARIABLES, OPTIMA, SPACES, design_space, printed_design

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


def coded_to_physical(space, coded) -> dict:
    """``{name: value}`` of the physical design at coded ``x`` in ``space``."""
    return dict(zip(DESIGN_VARIABLES, design_space(space).to_physical(coded).tolist()))


def physical_to_coded(space, design) -> list:
    """Coded ``x`` (list of 4) of a physical design in ``space``."""
    return design_space(space).to_coded(design).tolist()


def load_reference() -> tuple:
    """``(m0 Omega^2 R^2 (N), m0 Omega^2 R^3 (N*m))`` of Table 1's rotor."""
    return REFERENCE_SCALES["force"], REFERENCE_SCALES["moment"]


# -- the analysis -----------------------------------------------------------------------------

def discretisation(quick: bool = False) -> dict:
    """Azimuths, beam elements and aerodynamic annuli of the full or quick analysis."""
    return dict(DISCRETISATIONS["quick" if quick else "full"])


def _build_problem(quick: bool, name: str) -> om.Problem:
    """The analysis model, not yet set up."""
    vehicle = load(VEHICLE)
    rotor = vehicle.main_rotor
    grid = discretisation(quick)
    problem = om.Problem(name=f"{name}_{next(_PROBLEM_NUMBERS)}", reports=False)
    model = problem.model
    blade = UniformBladeComp(num_elements=grid["num_elements"], reference_mass=REFERENCE_SCALES["mass_per_length"],
                             radius=rotor.radius, rotor_speed=rotor.rotor_speed, gyration_radius=GYRATION_RADIUS)
    group = TrimmedVehicleGroup(vehicle=vehicle, inflow="linear", unsteady=True, stability=True,
                                mode_counts=MODE_COUNTS, structure=blade, **grid)
    model.add_subsystem("rotor", group, promotes=["*"])
    force, moment = load_reference()
    model.add_subsystem("indices", HubLoadIndexComp(max_harmonic=2 * rotor.num_blades, force_reference=force,
                                                    moment_reference=moment, vibration_harmonic=VIBRATION_HARMONIC,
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


def analysis_problem(quick: bool = False, space=None, name: str | None = None) -> om.Problem:
    """The set-up analysis problem at the Table 1 baseline (``run_model`` runs it).

    Inputs ``EI_flap_nd``, ``EI_lag_nd``, ``GJ_nd``, ``mass_nd``; outputs ``J_v``, ``J_d1``,
    ``J_d2``, ``lag_damping_percent``, ``frequencies_per_rev`` (vacuum, per rev, flap modes, lag
    modes, torsion modes), ``real_part_per_rev`` and ``frequency_per_rev`` (Floquet), the trim.
    With ``space`` the four inputs are design variables bounded at the coded levels +-1 of that
    space (what :class:`CentralCompositeGenerator` maps its factorial points to)."""
    problem = _build_problem(quick, name or f"murugan2005_analysis{'_quick' if quick else ''}")
    if space is not None:
        design_space(space).add_design_vars(problem.model, level=1.0)
    problem.setup()
    _set_baseline(problem)
    return problem


def mode_table(problem: om.Problem) -> list:
    """One dict per mode of the basis, ascending in vacuum frequency (the paper's mode numbers,
    Table 3): ``mode_number``, ``type``, ``frequency_per_rev`` (vacuum), and the Floquet
    ``floquet_frequency_per_rev``, ``real_part_per_rev`` and ``damping_percent`` (Eq. 4)."""
    types = problem.model.rotor.mode_types
    vacuum = problem.get_val("frequencies_per_rev")
    sigma, omega = problem.get_val("real_part_per_rev"), problem.get_val("frequency_per_rev")
    order = np.argsort(vacuum)
    return [{"mode_number": rank + 1, "type": types[k], "frequency_per_rev": float(vacuum[k]),
             "floquet_frequency_per_rev": float(omega[k]), "real_part_per_rev": float(sigma[k]),
             "damping_percent": float(-100.0 * sigma[k] / omega[k]) if omega[k] > 0 else None}
            for rank, k in enumerate(order)]


@functools.lru_cache(maxsize=2)
def _analysis(quick: bool) -> BaselineAnalysis:
    """One analysis per discretisation, reused by :func:`evaluate` and :func:`verify` (each run
    starts from the classical trim guess, so results do not depend on the previous design)."""
    return BaselineAnalysis(lambda: analysis_problem(quick), SPACES["vibration"], RESPONSES,
                            details={"hub_loads_4rev": hub_load_components, "modes": mode_table})


def evaluate(design, quick: bool = False) -> dict:
    """Analysis of one physical design (dict by name or 4 values): ``design``, ``success``,
    ``message``, ``responses`` (J_v, J_d1, J_d2, lag_damping_percent; None if the analysis
    failed), ``hub_loads_4rev`` (:func:`hub_load_components`), ``modes`` (:func:`mode_table`),
    ``seconds``."""
    return _analysis(bool(quick)).evaluate(design)


def verify(design, quick: bool = False) -> dict:
    """:func:`evaluate` of ``design`` with the percent changes of its responses from the
    baseline analysis (``change_percent``; the damping change is the "increase in damping" of
    Table 5) and of its variables (``design_change_percent``); ``baseline`` and ``change_percent``
    are None if the analysis failed."""
    return _analysis(bool(quick)).verify(design)


def hub_load_components(problem: om.Problem) -> dict:
    """The 4/rev fixed-frame hub load amplitudes ``Fx, Fy, Fz`` over ``m0 Omega^2 R^2`` and
    ``Mx, My, Mz`` over ``m0 Omega^2 R^3`` (the paper's Figs. 2-3; X aft, Y to the advancing
    side, Z up)."""
    amplitudes = problem.get_val("hub_loads_nrev")[VIBRATION_HARMONIC]
    force, moment = load_reference()
    scales = (force,) * 3 + (moment,) * 3
    return {name: float(a / scale) for name, a, scale in zip(("Fx", "Fy", "Fz", "Mx", "My", "Mz"), amplitudes, scales)}


# -- design of experiments and response surfaces ----------------------------------------------

def run_doe(space, quick: bool = False, recorder_path=None) -> dict:
    """The 25-run central composite design (alpha = 2, one centre run) of ``space``, recorded
    by ``CaseStatusDOEDriver`` in ``recorder_path`` (default ``<space>_doe.sql`` here): a failed
    analysis is recorded as failed and the design goes on.

    Returns ``space``, ``recorder_path``, ``quick``, ``cases`` (one dict per run in CCD order:
    ``name``, ``coded``, ``design``, ``success``, ``message``, ``responses`` or None,
    ``frequencies_per_rev``), ``num_failed``, ``seconds``."""
    space = design_space(space)
    path = Path(recorder_path or f"{space.name}_doe.sql").resolve()
    problem = _build_problem(quick, f"murugan2005_{space.name}_doe")
    space.add_design_vars(problem.model, level=1.0)
    driver = CaseStatusDOEDriver(CentralCompositeGenerator(alpha=CCD_ALPHA, center_points=1, bounds_at="factorial"))
    seconds = run_recorded_doe(problem, driver, path, RECORDED, prepare=_set_baseline)
    cases = read_recorded_cases(path, DESIGN_VARIABLES, RESPONSES, vectors=("frequencies_per_rev",))
    for case in cases:
        case["coded"] = space.to_coded(case["design"]).round(12).tolist()
    return json_ready({"space": space.name, "recorder_path": str(path), "quick": bool(quick), "cases": cases,
                      "num_failed": sum(not case["success"] for case in cases), "seconds": seconds})


def fit_surfaces(doe, space=None) -> dict:
    """Quadratic response surfaces (Eq. 5) of J_v, J_d1, J_d2, lag damping and ln J_v in the
    coded variables of the space, from a :func:`run_doe` result (or its recording path and
    ``space``).

    Returns ``space``, ``coefficient_names`` (b0, b1..b4, b12..b34, b11..b44: the order of Eqs.
    15-21), ``surfaces`` (per response: :func:`~mdo_rotor.api.surface_summary` and
    ``unit_leverage_cases``), ``used_cases``, ``skipped_cases``. With alpha = 2 and one centre run
    the centre run has unit leverage (the other 24 lie on the sphere |x| = 2): the intercept is
    exactly the baseline analysis and the centre run cannot be left out
    (docs/theory/optimization_doe.md)."""
    if isinstance(doe, dict):
        path, space = doe["recorder_path"], doe["space"] if space is None else space
    else:
        path = doe
    if space is None:
        raise ValueError("fit_surfaces needs the design space of a recording path: 'vibration' or 'stability'")
    space = design_space(space)
    coding = {name: (center, scale) for name, center, scale in zip(DESIGN_VARIABLES, BASELINE, space.scale)}
    fit = fit_recorded_cases(str(path), inputs=list(DESIGN_VARIABLES), responses=list(FITTED), coding=coding)
    surfaces = {name: {**surface_summary(fit[name]), "unit_leverage_cases": [
        fit.used_cases[i] for i in fit[name].statistics.unit_leverage_cases]} for name in FITTED}
    return json_ready({"space": space.name, "coded_variables": [f"x{i + 1} = {n}" for i, n in
                                                               enumerate(DESIGN_VARIABLES)],
                      "coefficient_names": fit[RESPONSES[0]].coefficient_names, "surfaces": surfaces,
                      "used_cases": list(fit.used_cases),
                      "skipped_cases": [{"name": c.name, "reason": c.reason} for c in fit.skipped_cases]})


def response_surfaces(surfaces) -> dict:
    """``{response: QuadraticResponseSurface}`` in the coded vector input ``x`` (4,) from a
    :func:`fit_surfaces` result (or any dict of the same layout with ``coefficients``)."""
    try:
        entries = surfaces["surfaces"]
    except (KeyError, TypeError):
        raise ValueError("surfaces must be a fit_surfaces result: a dict with 'space' and 'surfaces'") from None
    return {name: QuadraticResponseSurface(entry["coefficients"], [("x", len(DESIGN_VARIABLES))], name=name)
            for name, entry in entries.items()}


# -- optimization on the response surfaces ----------------------------------------------------

def _optimum_report(problem_name: str, space, rs: dict, search, limits: dict, verify_design: bool,
                    quick: bool) -> dict:
    result = {"problem": problem_name, "space": space.name, **optimum_summary(search, rs, space, limits)}
    if verify_design:
        result["verified"] = verify(space.to_physical(result["coded"]), quick)
    return json_ready(result)


def _checked_space(surfaces, expected: str):
    space = surfaces.get("space") if isinstance(surfaces, dict) else None
    if space != expected:
        raise ValueError(f"these response surfaces are of the {space!r} design space; this problem needs "
                         f"the {expected!r} space's (fit_surfaces of run_doe('{expected}', ...))")
    return design_space(space)


def optimize_vibration(surfaces, *, objective: str = "log_J_v", verify_optimum: bool = True, quick: bool = False,
                       starts: int = 8, seed: int = 0) -> dict:
    """Eqs. 10-11 on the vibration space's surfaces: minimize J_v subject to
    ``J_d1 <= J_d1^0`` and ``J_d2 <= J_d2^0`` (the surfaces' values at the baseline, i.e. the
    baseline analysis, see :func:`fit_surfaces`), ``x in [-2, 2]^4``; SLSQP from the centre and
    ``starts - 1`` seeded random points. ``objective``: the surface of ``log_J_v`` (default; the
    same minimizer as J_v, and positive J_v predictions) or of ``J_v`` itself (the paper's Eq. 15
    form, which here, as in the paper, predicts negative vibration).

    Returns ``coded``, ``design`` (Table 2), ``design_change_percent``, ``at_bound``,
    ``rs_prediction``, ``rs_change_percent``, ``rs_J_v_change_percent`` (the predicted J_v change,
    from ``exp(log_J_v)`` for the default objective), ``active_constraints``, ``feasible``,
    ``starts`` and, with ``verify_optimum``, ``verified`` (:func:`verify`: the analysis at the
    optimum, with ``change_percent``; the paper's 15 % J_v reduction is such a value)."""
    if objective not in ("log_J_v", "J_v"):
        raise ValueError(f"objective must be 'log_J_v' or 'J_v', got {objective!r}")
    space = _checked_space(surfaces, "vibration")
    rs = response_surfaces(surfaces)
    limits = {name: float(rs[name](np.zeros(len(DESIGN_VARIABLES)))) for name in ("J_d1", "J_d2")}
    search = optimize_on_surrogates({name: rs[name] for name in (objective, *limits)}, objective, space,
                                    limits=limits, num_starts=starts, seed=seed)
    report = _optimum_report("vibration", space, rs, search, limits, verify_optimum, quick)
    report["objective"] = objective
    predicted = report["rs_prediction"]
    if objective == "log_J_v":
        change = predicted["log_J_v"] - report["rs_baseline"]["log_J_v"]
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
    space = _checked_space(surfaces, "stability")
    if c is not None and (isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c) or c < 0):
        raise ValueError(f"c is the allowed fractional growth of J_v, J_d1 and J_d2 (0.05 for 5 %), or None for "
                         f"the unconstrained problem; got {c!r}")
    rs = response_surfaces(surfaces)
    zero = np.zeros(len(DESIGN_VARIABLES))
    limits = {} if c is None else {name: (1.0 + c) * float(rs[name](zero)) for name in ("J_v", "J_d1", "J_d2")}
    search = optimize_on_surrogates({name: rs[name] for name in ("lag_damping_percent", *limits)},
                                    "lag_damping_percent", space, maximize=True, limits=limits, num_starts=starts,
                                    seed=seed)
    result = _optimum_report("stability", space, rs, search, limits, verify_optimum, quick)
    result["c"] = c
    return result


def stability_sweep(surfaces, allowances=(None,) + STABILITY_ALLOWANCES, **options) -> list:
    """:func:`optimize_stability` for each ``c`` (default: unconstrained, then Table 5's 5-25 %)."""
    return [optimize_stability(surfaces, c, **options) for c in allowances]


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
    results = {"quick": bool(quick), "discretisation": discretisation(quick), "baseline": baseline}
    for name in SPACES:
        doe = seconds.measure(f"{name}_doe", run_doe, name, quick, out / f"{name}_doe.sql")
        results[f"{name}_doe"] = doe
        results[f"{name}_surfaces"] = seconds.measure(f"{name}_fit", fit_surfaces, doe)
    options = {"quick": quick, "starts": starts, "seed": seed}
    vibration = seconds.measure("vibration_optimum", optimize_vibration, results["vibration_surfaces"], **options)
    results["vibration_optimum"] = vibration
    results["robustness"] = seconds.measure("robustness", robustness, vibration["design"], quick)
    results["stability_optima"] = seconds.measure("stability_optima", stability_sweep,
                                                  results["stability_surfaces"], **options)
    results["frequencies"] = {"baseline": baseline["modes"], "vibration_optimum": vibration["verified"]["modes"]}
    results["paper_optima"] = seconds.measure("paper_optima", lambda: {
        label: {"paper_change_percent": entry["change_percent"], **verify(printed_design(label), quick)}
        for label, entry in OPTIMA.items()})
    seconds.total()
    results["seconds"] = seconds
    return json_ready(results)
