"""The analysis of seed 001's study B (Chattopadhyay & McCarthy, ch. IV) as one OpenMDAO model:
the two-cell box-beam blade (Eqs. 19, 22) with the nonlinear chord (Eq. 20) and twist (Eq. 21)
of the Growth Black Hawk wind-tunnel model, trimmed at mu = 0.3 in the heavy-gas medium to a
constant thrust (Eq. 25), with the 2 objectives and the constraints of Table 3. All 32 design
variables are inputs of the graph."""

from __future__ import annotations

import itertools

import numpy as np
import openmdao.api as om

from mdo_rotor.api import (BLADE_LOAD_TABLES, BladeLoadsAtAxisComp, Constraint, Objective, PowerTwistComp,
                           TaperedChordComp, TrimmedRotorGroup, TwoCellBladeComp, add_selected_outputs,
                           blade_load_selections, load)

from .paper import TABLE_3, TABLE_4

ROTOR, FLIGHT, SECTION = "chattopadhyay_gbh_study_b_rotor", "chattopadhyay_tdt_heavy_gas", "chattopadhyay_study_b_box"
FT, LBF, LBM, INCH = 0.3048, 4.4482216152605, 0.45359237, 0.0254
NUM_SEGMENTS = 10                                             # NSEG
MODE_COUNTS = {"flap": 4, "lag": 2, "torsion": 1}
DISCRETISATIONS = {"full": {"num_azimuth": 24, "num_radial": 10, "num_elements": 10},
                   "quick": {"num_azimuth": 20, "num_radial": 6, "num_elements": 10}}
PROPULSIVE_FORCE_COEFFICIENT = 0.004     # C_X/sigma of the trim, as study A (not given)
# The loads of Table 3 (frame, blade-frame component, harmonic): forces at the root, moments at the axis
LOADS = {"f_z": ("root", "Fz", 4), "m_z": ("axis", "Mz", 4), "f_r": ("root", "Fx", 3), "f_x": ("root", "Fy", 3),
         "m_x": ("axis", "My", 3), "m_c": ("axis", "Mx", 3)}
OBJECTIVES = ("f_z", "m_z")
LOAD_CONSTRAINTS = ("f_r", "f_x", "m_x", "m_c")
X_E_REFERENCE = TABLE_3["x_e1"]["reference"]                  # normalizes x_e >= 0 (digest 1.4)
_PROBLEM_NUMBERS = itertools.count(1)


def grid(quick: bool) -> dict:
    return dict(DISCRETISATIONS["quick" if quick else "full"])


def reference_design() -> dict:
    """Table 4's reference blade in SI, with the section file's nonstructural masses (w_t at the
    leading edge, w_c at 35 % chord, the same in every segment: the section's calibration to
    Table 3's W, AI and x_e)."""
    table = {name: entry["reference"] for name, entry in TABLE_4.items()}
    section = load(SECTION)
    return {"chord_root": table["c_r"] * FT, "chord_taper_ratio": table["inverse_taper"],
            "chord_tip_length": table["alpha"], "chord_tip_shape": table["p"],
            "twist_root": np.radians(table["theta_r"]), "twist_tip_ratio": table["tau"],
            "twist_exponent": table["delta"],
            "member_thickness_root": np.array([table[f"t_r{k}"] for k in range(1, 6)]) * INCH,
            "nonstructural_mass": np.tile([m.mass_per_length for m in section.nonstructural_masses],
                                          (NUM_SEGMENTS, 1))}


def build_problem(quick: bool, name: str = "chattopadhyay_b") -> om.Problem:
    """The analysis model, not yet set up: the trimmed rotor (collective to the thrust, cyclics to
    zero first-harmonic flapping, shaft angle to the propulsive force), the loads at the axis and
    the responses ``f_z``, ``m_z``, ``f_r``, ``f_x``, ``m_x``, ``m_c`` (N, N m) and ``x_e`` (per
    segment), with ``thrust``, ``CP``, ``blade_mass`` and ``blade_inertia_about_root``."""
    rotor, section = load(ROTOR), load(SECTION)
    reference = reference_design()
    chord = TaperedChordComp(values={"root": reference["chord_root"], "taper_ratio": reference["chord_taper_ratio"],
                                     "tip_length": reference["chord_tip_length"],
                                     "tip_shape": reference["chord_tip_shape"]})
    twist = PowerTwistComp(values={"root": reference["twist_root"], "tip_ratio": reference["twist_tip_ratio"],
                                   "exponent": reference["twist_exponent"]})
    structure = TwoCellBladeComp.from_section(section, reference["chord_root"], num_segments=NUM_SEGMENTS)
    problem = om.Problem(name=f"{name}_{next(_PROBLEM_NUMBERS)}", reports=False)
    model = problem.model
    trim = {"collective": "thrust", "cyclic_cos": "flap_sin", "cyclic_sin": "flap_cos",
            "shaft_angle": "propulsive_force"}
    model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, mode_counts=MODE_COUNTS, inflow="linear", trim=trim,
                                                   structure=structure, planform={"chord": chord, "twist": twist},
                                                   **grid(quick)), promotes=["*"])
    model.add_subsystem("axis", BladeLoadsAtAxisComp(max_harmonic=2 * rotor.num_blades,
                                                     offset=float(rotor.structural_root)), promotes=["*"])
    elements = grid(quick)["num_elements"]
    selections = blade_load_selections(LOADS)
    selections["x_e"] = ("cg_offset_over_c", [k * elements // NUM_SEGMENTS for k in range(NUM_SEGMENTS)], None)
    add_selected_outputs(model, selections, unitless_sources=BLADE_LOAD_TABLES.values())
    return problem


def set_flight_condition(problem: om.Problem) -> None:
    """mu = 0.3 in the heavy gas; the thrust of Table 3 (T_L = 282 lb: Eq. 25's constant C_T) and
    C_X/sigma = 0.004 at the reference solidity 0.116."""
    rotor, flight = load(ROTOR), load(FLIGHT)
    problem.set_val("flight_speed", flight.advance_ratio * rotor.tip_speed, units="m/s")
    problem.set_val("density", flight.density, units="kg/m**3")
    problem.set_val("speed_of_sound", flight.speed_of_sound, units="m/s")
    problem.set_val("thrust_target", TABLE_3["thrust"]["lower"], units="lbf")
    problem.set_val("propulsive_force_target", PROPULSIVE_FORCE_COEFFICIENT * TABLE_3["solidity"]["reference"]
                    * flight.density * np.pi * rotor.radius**2 * rotor.tip_speed**2, units="N")


def set_design(problem: om.Problem, design: dict) -> None:
    for name, value in design.items():
        problem.set_val(name, value)


def design_bounds(reference: dict) -> dict:
    """``{name: (lower, upper, ref)}`` of the 32 design variables (SI). The report gives none
    (digest 6): +-30 % on the root chord and the root twist and the twist ratio, the inverse taper
    in [0.6, 1.33], alpha and p in [0.001, 1], delta in [0.5, 2], each wall from 0.01 in to 1.3
    times the reference, each nonstructural mass from 0.1 to 3 times the reference's."""
    def around(value, fraction=0.3):
        ends = (value * (1 - fraction), value * (1 + fraction))
        return min(ends), max(ends)

    walls, masses = reference["member_thickness_root"], reference["nonstructural_mass"]
    return {"chord_root": (*around(reference["chord_root"]), reference["chord_root"]),
            "chord_taper_ratio": (0.6, 1.33, 1.0), "chord_tip_length": (0.001, 1.0, reference["chord_tip_length"]),
            "chord_tip_shape": (0.001, 1.0, reference["chord_tip_shape"]),
            "twist_root": (*around(reference["twist_root"]), reference["twist_root"]),
            "twist_tip_ratio": (*around(reference["twist_tip_ratio"]), abs(reference["twist_tip_ratio"])),
            "twist_exponent": (0.5, 2.0, 1.0),
            "member_thickness_root": (np.full(5, 0.01 * INCH), 1.3 * walls, walls),
            "nonstructural_mass": (0.1 * masses, 3.0 * masses, masses)}


def add_design_variables(model, bounds: dict) -> None:
    for name, (lower, upper, ref) in bounds.items():
        model.add_design_var(name, lower=lower, upper=upper, ref=ref)


def objectives() -> list:
    """The 4/rev vertical root shear (N) and the 4/rev lag moment at the axis (N m), minimized."""
    return [Objective("f_z", units="N"), Objective("m_z", units="N*m")]


def constraints(reference_loads: dict, reference_power_coefficient: float) -> list:
    """Table 3's constraints: the four load limits and C_p at Table 3's ratio of bound to reference
    (all 1) times our reference values (our loads and power differ from the report's: README), the
    thrust (N), weight (kg), autorotational inertia (kg m^2) and x_e >= 0 in every segment
    (normalized by the reference 0.0137); each normalized, and seen by the driver, over its
    bound."""
    def bounded(name, side, bound, units=None):
        return Constraint(name, **{side: bound}, ref=abs(bound), units=units)

    power = TABLE_3["power_coefficient"]
    return [bounded(name, "upper", reference_loads[name] * TABLE_3[name]["upper"] / TABLE_3[name]["reference"],
                    "N" if name.startswith("f") else "N*m") for name in LOAD_CONSTRAINTS] + [
        bounded("CP", "upper", reference_power_coefficient * power["upper"] / power["reference"]),
        bounded("thrust", "lower", TABLE_3["thrust"]["lower"] * LBF, "N"),
        bounded("blade_mass", "upper", TABLE_3["weight"]["upper"] * LBM, "kg"),
        bounded("blade_inertia_about_root", "lower", TABLE_3["autorotational_inertia"]["lower"] * LBM * FT**2,
                "kg*m**2"),
        Constraint("x_e", lower=0.0, ref=X_E_REFERENCE, size=NUM_SEGMENTS)]


def report_values(problem: om.Problem) -> dict:
    """The objectives and Table 3's constraints at the model's current point in the report's units
    (lb, lb-ft, lb-ft^2), with C_p, C_T/sigma, the element stiffnesses (lb ft^2) and the trim."""
    values = {name: float(problem.get_val(name, units="lbf" if name.startswith("f") else "lbf*ft")[0])
              for name in LOADS}
    values.update({"thrust_lb": float(problem.get_val("thrust", units="lbf")[0]),
                   "weight_lb": float(problem.get_val("blade_mass", units="lbm")[0]),
                   "autorotational_inertia_lb_ft2": float(problem.get_val("blade_inertia_about_root",
                                                                          units="lbm*ft**2")[0]),
                   "power_coefficient": float(problem.get_val("CP")[0]),
                   "CT_sigma": float(problem.get_val("CT_sigma")[0]), "x_e": problem.get_val("x_e").tolist(),
                   **{name: problem.get_val(name, units="lbf*ft**2").tolist() for name in ("EI_flap", "EI_lag", "GJ")},
                   "controls_deg": {name: float(np.degrees(problem.get_val(name)[0]))
                                    for name in ("collective", "cyclic_cos", "cyclic_sin", "shaft_angle")}})
    return values


def design_in_report_units(design: dict) -> dict:
    """Table 4's variables (in, ft, deg) and the nonstructural weights (lb/ft, w_t and w_c per
    segment) of an SI design."""
    walls = np.asarray(design["member_thickness_root"]) / INCH
    masses = np.asarray(design["nonstructural_mass"]).reshape(NUM_SEGMENTS, -1) * FT / LBM
    return {**{f"t_r{k + 1}": float(wall) for k, wall in enumerate(walls)}, "c_r": design["chord_root"] / FT,
            "inverse_taper": design["chord_taper_ratio"], "alpha": design["chord_tip_length"],
            "p": design["chord_tip_shape"], "theta_r": float(np.degrees(design["twist_root"])),
            "tau": design["twist_tip_ratio"], "delta": design["twist_exponent"],
            "w_t_lb_per_ft": masses[:, 0].tolist(), "w_c_lb_per_ft": masses[:, 1].tolist()}
