"""The analysis of seed 001's study A (Chattopadhyay & McCarthy, ch. III) as one OpenMDAO model:
the generic-stiffness blade (Eqs. 7-16) of the Growth Black Hawk wind-tunnel model, trimmed at
mu = 0.3 in the heavy-gas medium, with the 2 objectives and 21 constraints of Table 1; the
reference blade's nonstructural weights calibrated to Table 1. The choices the report leaves
open are set out in README.md (Analysis)."""

from __future__ import annotations

import functools
import itertools

import numpy as np
import openmdao.api as om
from scipy.optimize import minimize

from mdo_rotor.api import (BLADE_LOAD_TABLES, BladeLoadsAtAxisComp, Constraint, GenericStiffnessBladeComp, Objective,
                           TaperedChordComp, TrimmedRotorGroup, add_selected_outputs, blade_load_selections, load)

from .paper import PUBLISHED, TABLE_1, TABLE_2

ROTOR, FLIGHT, MATERIAL = "chattopadhyay_gbh_study_a_rotor", "chattopadhyay_tdt_heavy_gas", "titanium_6al4v"
FT, LBF, LBM = 0.3048, 4.4482216152605, 0.45359237           # m, N, kg
LB_FT, LB_FT2, LBM_FT2 = LBF * FT, LBF * FT**2, LBM * FT**2   # N m, N m^2, kg m^2
NUM_SEGMENTS = 6                                              # NSEG
MODE_COUNTS = {"flap": 4, "lag": 2, "torsion": 1}
# f3-f6 of Table 1, the first four elastic flap and lag modes by frequency at the reference: the
# second, third and fourth flap (index 1, 2, 3 of the flap, lag, torsion basis) and the second lag
WINDOW_MODES = {"f3": 1, "f4": 2, "f5": 5, "f6": 3}
# Azimuths (a multiple of 4 above 16 for the 8/rev root harmonics), aerodynamic annuli, elements
# (two per segment in the full model, one in the quick)
DISCRETISATIONS = {"full": {"num_azimuth": 24, "num_radial": 10, "num_elements": 12},
                   "quick": {"num_azimuth": 20, "num_radial": 6, "num_elements": 6}}
PROPULSIVE_FORCE_COEFFICIENT = 0.004     # C_X/sigma of the trim (not given; f/A = 0.011 at mu = 0.3, digest 6)
# Root loads of Table 1 (frame, blade-frame component: x radial, y lead, z up; harmonic), the
# forces at the blade root and the moments at the rotation axis (README: root loads)
LOADS = {"f_z": ("root", "Fz", 4), "f_x": ("root", "Fy", 3), "f_r": ("root", "Fx", 3),
         "m_x": ("axis", "My", 3), "m_c": ("axis", "Mx", 3), "m_z": ("axis", "Mz", 4)}
OBJECTIVES = ("f_z", "f_x")
LOAD_UNITS = {"f_z": "N", "f_x": "N", "f_r": "N", "m_x": "N*m", "m_c": "N*m", "m_z": "N*m"}
LOAD_CONSTRAINTS = ("f_r", "m_x", "m_c", "m_z")
DESIGN_VARIABLES = ("chord_root", "chord_taper_ratio", "EI_lag_root", "EI_flap_root", "GJ_root",
                    "gyration_radius_root", "nonstructural_mass")
_PROBLEM_NUMBERS = itertools.count(1)        # OpenMDAO wants every problem name unique


def grid(quick: bool) -> dict:
    return dict(DISCRETISATIONS["quick" if quick else "full"])


def reference_design() -> dict:
    """Table 2's reference blade in SI (the nonstructural weights come from :func:`calibrate`)."""
    table = {name: entry["reference"] for name, entry in TABLE_2.items()}
    return {"chord_root": table["c_r"] * FT, "chord_taper_ratio": table["inverse_taper"],
            "EI_lag_root": table["EI_xxr"] * LB_FT2, "EI_flap_root": table["EI_zzr"] * LB_FT2,
            "GJ_root": table["GJ_r"] * LB_FT2, "gyration_radius_root": table["k_r"] * FT}


def _structure(nonstructural_mass) -> GenericStiffnessBladeComp:
    return GenericStiffnessBladeComp(material=load(MATERIAL), num_segments=NUM_SEGMENTS,
                                     values={**reference_design(),
                                             "nonstructural_mass": np.asarray(nonstructural_mass)})


def _segment_stress_elements(num_elements: int) -> list:
    """The inboard element of each segment (stress constraints i = 1..NSEG of Table 1)."""
    return [k * num_elements // NUM_SEGMENTS for k in range(NUM_SEGMENTS)]


def build_problem(quick: bool, nonstructural_mass, name: str = "chattopadhyay_a") -> om.Problem:
    """The analysis model, not yet set up: the trimmed rotor (collective to the thrust, cyclics to
    zero first-harmonic flapping, shaft angle to the propulsive force), the loads at the axis, and
    the responses ``f_z`` ... ``m_z`` (N, N m), ``window_frequencies`` (f3-f6, per rev),
    ``segment_stress`` (Pa), with ``thrust``, ``blade_mass`` and ``blade_inertia_about_root``."""
    rotor = load(ROTOR)
    discretisation = grid(quick)
    problem = om.Problem(name=f"{name}_{next(_PROBLEM_NUMBERS)}", reports=False)
    model = problem.model
    trim = {"collective": "thrust", "cyclic_cos": "flap_sin", "cyclic_sin": "flap_cos",
            "shaft_angle": "propulsive_force"}
    model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, mode_counts=MODE_COUNTS, inflow="linear", trim=trim,
                                                   structure=_structure(nonstructural_mass),
                                                   planform={"chord": TaperedChordComp()}, **discretisation),
                        promotes=["*"])
    model.add_subsystem("axis", BladeLoadsAtAxisComp(max_harmonic=2 * rotor.num_blades,
                                                     offset=float(rotor.structural_root)), promotes=["*"])
    selections = blade_load_selections(LOADS)
    selections["window_frequencies"] = ("frequencies_per_rev", list(WINDOW_MODES.values()), None)
    selections["segment_stress"] = ("centrifugal_stress", _segment_stress_elements(discretisation["num_elements"]),
                                    "Pa")
    add_selected_outputs(model, selections, unitless_sources=BLADE_LOAD_TABLES.values())
    return problem


def set_flight_condition(problem: om.Problem) -> None:
    """mu = 0.3 in the heavy gas; the thrust of Table 1 (T_L = 297.10 lb: the reference C_T/sigma
    at the reference solidity, held as the design changes) and C_X/sigma = 0.004 at the reference
    solidity."""
    rotor, flight = load(ROTOR), load(FLIGHT)
    solidity = rotor.num_blades * TABLE_2["c_r"]["reference"] * FT / (np.pi * rotor.radius)
    problem.set_val("flight_speed", flight.advance_ratio * rotor.tip_speed, units="m/s")
    problem.set_val("density", flight.density, units="kg/m**3")
    problem.set_val("speed_of_sound", flight.speed_of_sound, units="m/s")
    problem.set_val("thrust_target", TABLE_1["thrust"]["lower"], units="lbf")
    problem.set_val("propulsive_force_target", PROPULSIVE_FORCE_COEFFICIENT * solidity * flight.density
                    * np.pi * rotor.radius**2 * rotor.tip_speed**2, units="N")


def set_design(problem: om.Problem, design: dict) -> None:
    for name, value in design.items():
        problem.set_val(name, value)


# -- the reference blade ----------------------------------------------------------------------

CALIBRATION_TARGETS = {"weight": TABLE_1["weight"]["reference"],
                       "autorotational_inertia": TABLE_1["autorotational_inertia"]["reference"],
                       **{f: TABLE_1[f]["reference"] for f in WINDOW_MODES}}
SMOOTHING = 0.02          # weight of the nonstructural weights' departure from uniform in the fit


@functools.lru_cache(maxsize=2)
def calibrate(quick: bool = False) -> dict:
    """The reference blade's nonstructural weights (kg/m per segment; the report plots them only,
    Fig. 4): Table 1's weight (3.41 lb) and autorotational inertia (19.75 lb ft^2) exactly, and
    f3-f6 as close to 3.07, 6.76, 9.28 and 12.63 /rev (least squares of the relative errors) as
    the generic-stiffness blade allows inside Table 1's windows, with a small penalty
    (``SMOOTHING``) on each weight's departure from their mean that makes the fit unique (SLSQP).

    Returns ``nonstructural_mass`` (kg/m), ``nonstructural_weight_lb_per_ft``, ``achieved`` and
    ``relative_error`` by target, ``success`` and ``message`` (scipy's)."""
    rotor = load(ROTOR)
    length = rotor.radius - rotor.structural_root
    structural = 0.0173 * LBM / FT                             # kg/m, the walls' order (digest 3.1)
    start = np.full(NUM_SEGMENTS, TABLE_1["weight"]["reference"] * LBM / length - structural)
    problem = om.Problem(name=f"chattopadhyay_a_calibration_{next(_PROBLEM_NUMBERS)}", reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(
        rotor=rotor, mode_counts=MODE_COUNTS, trim={}, vibratory=False, structure=_structure(start),
        planform={"chord": TaperedChordComp()}, num_azimuth=12, num_radial=4,
        num_elements=grid(quick)["num_elements"]), promotes=["*"])
    outputs = ("blade_mass", "blade_inertia_about_root", "frequencies_per_rev")
    problem.model.add_design_var("nonstructural_mass")
    for name in outputs:
        problem.model.add_constraint(name, lower=-np.inf)
    problem.setup()
    set_design(problem, reference_design())
    target = np.array(list(CALIBRATION_TARGETS.values()))
    windows = list(WINDOW_MODES.values())
    lower = np.array([TABLE_1[f]["lower"] for f in WINDOW_MODES])
    upper = np.array([TABLE_1[f]["upper"] for f in WINDOW_MODES])

    last = {}

    def evaluate(w):
        """Weight (lb), inertia (lb ft^2), f3-f6 and their Jacobian with respect to ``w`` (the last
        point's kept: SLSQP asks for the misfit and both constraints at each point)."""
        if last.get("w") is not None and np.array_equal(last["w"], w):
            return last["values"], last["jacobian"]
        problem.set_val("nonstructural_mass", w)
        problem.run_model()
        values = np.r_[problem.get_val("blade_mass", units="lbm"),
                       problem.get_val("blade_inertia_about_root", units="lbm*ft**2"),
                       problem.get_val("frequencies_per_rev")[windows]]
        totals = problem.compute_totals(of=list(outputs), wrt=["nonstructural_mass"])
        jacobian = np.vstack([totals["blade_mass", "nonstructural_mass"] / LBM,
                              totals["blade_inertia_about_root", "nonstructural_mass"] / LBM_FT2,
                              totals["frequencies_per_rev", "nonstructural_mass"][windows]])
        last.update(w=np.array(w, copy=True), values=values, jacobian=jacobian)
        return values, jacobian

    def misfit(w):
        values, jacobian = evaluate(w)
        error = values[2:] / target[2:] - 1.0
        smooth = w / np.mean(w) - 1.0
        d_smooth = np.eye(w.size) / np.mean(w) - np.outer(w, np.ones(w.size)) / (w.size * np.mean(w) ** 2)
        value = error @ error + SMOOTHING**2 * smooth @ smooth
        gradient = 2.0 * error @ (jacobian[2:] / target[2:, None]) + 2.0 * SMOOTHING**2 * smooth @ d_smooth
        return value, gradient

    def masses(w):
        values, jacobian = evaluate(w)
        return values[:2] / target[:2] - 1.0, jacobian[:2] / target[:2, None]

    def inside_windows(w):
        values, jacobian = evaluate(w)
        return np.r_[values[2:] - lower, upper - values[2:]], np.vstack([jacobian[2:], -jacobian[2:]])

    fit = minimize(misfit, start, jac=True, method="SLSQP", bounds=[(0.0, 5.0 * value) for value in start],
                   constraints=[{"type": "eq", "fun": lambda w: masses(w)[0], "jac": lambda w: masses(w)[1]},
                                {"type": "ineq", "fun": lambda w: inside_windows(w)[0],
                                 "jac": lambda w: inside_windows(w)[1]}],
                   options={"ftol": 1e-12, "maxiter": 200})
    values, _ = evaluate(fit.x)
    problem.cleanup()
    return {"nonstructural_mass": fit.x.tolist(), "nonstructural_weight_lb_per_ft": (fit.x * FT / LBM).tolist(),
            "achieved": dict(zip(CALIBRATION_TARGETS, values.tolist())),
            "relative_error": dict(zip(CALIBRATION_TARGETS, (values / target - 1.0).tolist())),
            "success": bool(fit.success), "message": str(fit.message)}


# -- design variables and constraints ---------------------------------------------------------

def design_bounds(reference: dict, nonstructural_mass) -> dict:
    """``{name: (lower, upper, ref)}`` of the 12 design variables (SI). The report gives only the
    inverse taper's upper bound (1.33); the others (digest 6): +-30 % on the root chord and
    stiffnesses, an inverse taper from 0.6, k_r from 0.1 to 0.4 ft (the report's optima reach
    0.11 ft) and each nonstructural weight from 0.1 to 3 times the reference's."""
    w = np.asarray(nonstructural_mass, dtype=float)
    bounds = {name: (0.7 * reference[name], 1.3 * reference[name], reference[name])
              for name in ("chord_root", "EI_lag_root", "EI_flap_root", "GJ_root")}
    bounds["chord_taper_ratio"] = (0.6, PUBLISHED["settings"]["inverse_taper_upper"], 1.0)
    bounds["gyration_radius_root"] = (0.1 * FT, 0.4 * FT, reference["gyration_radius_root"])
    bounds["nonstructural_mass"] = (0.1 * w, 3.0 * w, w)
    return {name: bounds[name] for name in DESIGN_VARIABLES}


def add_design_variables(model, bounds: dict) -> None:
    for name, (lower, upper, ref) in bounds.items():
        model.add_design_var(name, lower=lower, upper=upper, ref=ref)


def constraints(reference_loads: dict) -> list:
    """The 21 constraints of Table 1 (ch. III (i)-(vii)) as :class:`~mdo_rotor.api.Constraint`:
    the four load limits at Table 1's ratio of bound to reference times our reference value (our
    loads differ from the report's in magnitude: README), the four frequency windows (per rev),
    the thrust (N), weight (kg), autorotational inertia (kg m^2) and the six segment stresses (Pa),
    each normalized by its bound; the driver sees each over its bound too (``ref``), so that its
    feasibility tolerance is relative for all."""
    def bounded(name, side, bound, units, size=1):
        return Constraint(name, **{side: bound}, ref=abs(bound), units=units, size=size)

    windows = [TABLE_1[f] for f in WINDOW_MODES]
    return [bounded(name, "upper", reference_loads[name] * TABLE_1[name]["upper"] / TABLE_1[name]["reference"],
                    LOAD_UNITS[name]) for name in LOAD_CONSTRAINTS] + [
        Constraint("window_frequencies", lower=np.array([w["lower"] for w in windows]),
                   upper=np.array([w["upper"] for w in windows]), size=len(windows)),
        bounded("thrust", "lower", TABLE_1["thrust"]["lower"] * LBF, "N"),
        bounded("blade_mass", "upper", TABLE_1["weight"]["upper"] * LBM, "kg"),
        bounded("blade_inertia_about_root", "lower", TABLE_1["autorotational_inertia"]["lower"] * LBM_FT2, "kg*m**2"),
        bounded("segment_stress", "upper", PUBLISHED["allowable_stress_lb_per_ft2"] * LBF / FT**2, "Pa", NUM_SEGMENTS)]


def objectives() -> list:
    """The two objectives of ch. III, minimized: the 4/rev vertical and the 3/rev in-plane root shear (N)."""
    return [Objective(name, units="N") for name in OBJECTIVES]


# -- one analysis in the report's units --------------------------------------------------------

REPORT_UNITS = {"f_z": ("lbf", "lb"), "f_x": ("lbf", "lb"), "f_r": ("lbf", "lb"), "m_x": ("lbf*ft", "lb-ft"),
                "m_c": ("lbf*ft", "lb-ft"), "m_z": ("lbf*ft", "lb-ft")}


def report_values(problem: om.Problem) -> dict:
    """The objectives and every constraint of Table 1 at the model's current point, in the
    report's units (lb, lb-ft, per rev, lb-ft^2, lb/ft^2), with the trim."""
    values = {name: float(problem.get_val(name)[0] / (LBF if unit == "lbf" else LB_FT))
              for name, (unit, _) in REPORT_UNITS.items()}
    values.update({"frequencies_per_rev": dict(zip(WINDOW_MODES, problem.get_val("window_frequencies").tolist())),
                   "thrust_lb": float(problem.get_val("thrust", units="lbf")[0]),
                   "weight_lb": float(problem.get_val("blade_mass", units="lbm")[0]),
                   "autorotational_inertia_lb_ft2": float(problem.get_val("blade_inertia_about_root",
                                                                          units="lbm*ft**2")[0]),
                   "segment_stress_lb_per_ft2": problem.get_val("segment_stress", units="lbf/ft**2").tolist(),
                   "controls_deg": {name: float(np.degrees(problem.get_val(name)[0]))
                                    for name in ("collective", "cyclic_cos", "cyclic_sin", "shaft_angle")}})
    return values


def design_in_report_units(design: dict) -> dict:
    """Table 2's variables (lb-ft^2, ft) and the nonstructural weights (lb/ft) of an SI design."""
    return {"EI_xxr": design["EI_lag_root"] / LB_FT2, "EI_zzr": design["EI_flap_root"] / LB_FT2,
            "GJ_r": design["GJ_root"] / LB_FT2, "k_r": design["gyration_radius_root"] / FT,
            "inverse_taper": design["chord_taper_ratio"], "c_r": design["chord_root"] / FT,
            "nonstructural_weight_lb_per_ft": (np.asarray(design["nonstructural_mass"]) * FT / LBM).tolist()}
