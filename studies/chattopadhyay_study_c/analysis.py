"""The analysis of seed 001's study C (Chattopadhyay & McCarthy, ch. V) as one OpenMDAO model with
two analysis points: hover at sea level and 570 rpm (BEMT trimmed to C_P/sigma = 0.0131: the
figure of merit; the blade's modes in vacuum: f_1) and axial cruise at 400 kt, 20,000 ft and
375 rpm (the elastic blade trimmed to C_T/sigma = 0.08 with uniform inflow: the propulsive
efficiency; the constant-coefficient stability of three bending and one torsion mode). The two
points sit in a ``ParallelGroup`` fed by one set of design variables: the cubic chord and twist
(Eqs. 27-28), the swept lifting line (Eqs. 29-31), the two root wall thicknesses of the two-cell
box and the ten leading-edge weights (Eq. 26), 22 in all."""

from __future__ import annotations

import itertools

import numpy as np
import openmdao.api as om

from mdo_rotor.api import (BladeModesGroup, LiftingLineSweepComp, PolynomialDistributionComp, RotorPerformanceGroup,
                           SolidityComp, TrimmedRotorGroup, TwoCellBladeComp, annulus_midpoints, isa, load)

from .paper import TABLE_6

ROTOR, SECTION = "chattopadhyay_proprotor", "chattopadhyay_proprotor_box"
HOVER, CRUISE = "chattopadhyay_proprotor_hover", "chattopadhyay_proprotor_cruise"
HOVER_RPM, CRUISE_RPM = 570.0, 375.0
HOVER_CP_SIGMA, CRUISE_CT_SIGMA = 0.0131, 0.08
NUM_SEGMENTS = 10                                    # NSEG
# The cruise stability's modal basis: the six lowest modes. The report's CAMRAD/JA analysis had
# "three bending degrees of freedom and one torsional"; the reference's four lowest cruise modes
# are all bending (its first torsion is the sixth), and once the sections are swept the lowest
# modes couple flap with the pitching of the offset sections, so the basis is taken by frequency,
# not by type. The hover f_1 is the lowest of the four lowest modes (any type).
CRUISE_MODES, HOVER_MODES = 6, 4
SOLIDITY_ANNULI = 40
UNSTEADY = True                      # attached-flow lag states in the stability (the stability command's default)
DISCRETISATIONS = {"full": {"num_radial": 20, "num_elements": 12, "num_azimuth": 12, "bemt_annuli": 40},
                   "quick": {"num_radial": 10, "num_elements": 8, "num_azimuth": 12, "bemt_annuli": 20}}
# The pitch (over the built-in twist) at which each point's modes are computed: the trimmed
# collectives of the reference blade (hover 14 deg, cruise 63 deg at 0.75R less its 0.2 deg
# twist); the principal axes turn with the pitch, and in cruise the blade's flapwise bending is
# mostly its section's lagwise stiffness.
HOVER_COLLECTIVE, CRUISE_COLLECTIVE = np.radians(14.0), np.radians(63.0)
DESIGN_UNITS = {"chord_coefficients": None, "twist_coefficients": "deg", "sweep_coefficients": None,
                "wall_thickness_root": "inch", "nonstructural_mass": "kg/m"}
_PROBLEM_NUMBERS = itertools.count(1)


def grid(quick: bool) -> dict:
    return dict(DISCRETISATIONS["quick" if quick else "full"])


def reference_design(section=None) -> dict:
    """Table 6's reference blade (c/R, deg, eps, in) with the section file's nonstructural masses
    per segment (kg/m: the leading-edge weight w_t, a design variable, and the skin and honeycomb
    w_sk + w_hc of Eq. 26, fixed)."""
    table = {name: entry["reference"] for name, entry in TABLE_6.items()}
    section = load(SECTION) if section is None else section
    return {"chord_coefficients": np.array([table[f"c_{k}"] for k in range(4)]),
            "twist_coefficients": np.array([table[f"theta_{k}"] for k in range(4)]),
            "sweep_coefficients": np.array([table["epsilon_1"], table["epsilon_2"]]),
            "wall_thickness_root": np.array([table["t_r1"], table["t_r4"]]),
            "nonstructural_mass": np.tile([m.mass_per_length for m in section.nonstructural_masses],
                                          (NUM_SEGMENTS, 1))}


def _planform(rotor) -> dict:
    """Fresh parameterizations of Eqs. 27-29 (one set per analysis group)."""
    return {"chord": PolynomialDistributionComp(degree=3, about=0.75, scale=rotor.radius),
            "twist": PolynomialDistributionComp(degree=3, about=0.75),
            "sweep": LiftingLineSweepComp(degree=2)}


def _structure(rotor, section):
    return TwoCellBladeComp.from_section(section, float(rotor.chord(rotor.root_cutout / rotor.radius)),
                                         num_segments=NUM_SEGMENTS)


def build_problem(quick: bool, name: str = "chattopadhyay_c", rotor=None, section=None) -> om.Problem:
    """The two-point model, not yet set up. Top-level outputs: ``design.*`` (the design
    variables, units of :data:`DESIGN_UNITS`), ``geometry.solidity`` (Eq. 8 with r_0 = 0.0365R),
    and ``responses.figure_of_merit``, ``.propulsive_efficiency``, ``.weight`` (lbm),
    ``.hover_frequencies`` (per rev, the four lowest hover modes, ascending: f_1 is the first),
    ``.cruise_real_parts`` (1/s, the six lowest cruise modes), ``.tip_chord`` (m), ``.hover_CT_sigma`` (with the
    design's solidity), and ``geometry.end_chords.chord`` (m, at the root cutout and the tip).
    ``rotor`` and ``section`` replace the built-in definitions (the calibration's trial blades)."""
    rotor = load(ROTOR) if rotor is None else rotor
    section = load(SECTION) if section is None else section
    g = grid(quick)
    problem = om.Problem(name=f"{name}_{next(_PROBLEM_NUMBERS)}", reports=False)
    model = problem.model
    design = model.add_subsystem("design", om.IndepVarComp())
    for key, value in reference_design(section).items():
        design.add_output(key, val=value, units=DESIGN_UNITS[key])

    geometry = model.add_subsystem("geometry", om.Group())
    midpoints, _ = annulus_midpoints(rotor, SOLIDITY_ANNULI)
    geometry.add_subsystem("chord", PolynomialDistributionComp(field="chord", r_over_R=midpoints, degree=3, about=0.75,
                                                               scale=rotor.radius,
                                                               values={"coefficients": np.zeros(4)}))
    geometry.add_subsystem("end_chords", PolynomialDistributionComp(
        field="chord", r_over_R=np.array([rotor.root_cutout / rotor.radius, 1.0]), degree=3, about=0.75,
        scale=rotor.radius, values={"coefficients": np.zeros(4)}))
    geometry.add_subsystem("solidity", SolidityComp(rotor=rotor, num_annuli=SOLIDITY_ANNULI), promotes_outputs=["*"])
    geometry.connect("chord.chord", "solidity.chord")
    hover_state, cruise_state = isa(0.0), isa(float(load(CRUISE).altitude))
    hover_tip, cruise_tip = HOVER_RPM * np.pi / 30 * rotor.radius, CRUISE_RPM * np.pi / 30 * rotor.radius
    geometry.add_subsystem("targets", om.ExecComp(
        ["power_target = cp_sigma * solidity * rho_h * area * tip_h**3",
         "thrust_target = ct_sigma * solidity * rho_c * area * tip_c**2"],
        power_target={"units": "W"}, thrust_target={"units": "N"},
        cp_sigma={"val": HOVER_CP_SIGMA}, ct_sigma={"val": CRUISE_CT_SIGMA}, rho_h={"val": hover_state.density},
        rho_c={"val": cruise_state.density}, area={"val": rotor.disk_area}, tip_h={"val": hover_tip},
        tip_c={"val": cruise_tip}), promotes_inputs=["solidity"], promotes_outputs=["*"])

    points = model.add_subsystem("points", om.ParallelGroup())
    hover = points.add_subsystem("hover", om.Group())
    hover.add_subsystem("performance", RotorPerformanceGroup(rotor=rotor, trim_to="power", num_radial=g["bemt_annuli"],
                                                             planform=_planform(rotor)))
    hover.add_subsystem("modes", BladeModesGroup(rotor=rotor, num_radial=g["num_radial"],
                                                 num_elements=g["num_elements"], num_modes=HOVER_MODES,
                                                 collective=float(HOVER_COLLECTIVE),
                                                 planform=_planform(rotor), structure=_structure(rotor, section)))
    points.add_subsystem("cruise", TrimmedRotorGroup(
        rotor=rotor, trim={"collective": "thrust"}, inflow="uniform", stability=True, unsteady=UNSTEADY,
        num_modes=CRUISE_MODES, num_radial=g["num_radial"], num_elements=g["num_elements"],
        num_azimuth=g["num_azimuth"], vibratory=False, structural_collective=float(CRUISE_COLLECTIVE),
        planform=_planform(rotor), structure=_structure(rotor, section)))

    planform_inputs = ["points.hover.performance", "points.hover.modes", "points.cruise"]
    for parameter in ("chord_coefficients", "twist_coefficients", "sweep_coefficients"):
        model.connect(f"design.{parameter}", [f"{path}.{parameter}" for path in planform_inputs])
    model.connect("design.chord_coefficients", ["geometry.chord.coefficients", "geometry.end_chords.coefficients"])
    structures = ["points.hover.modes", "points.cruise"]
    model.connect("geometry.end_chords.chord", [f"{path}.chord_root" for path in structures], src_indices=[0])
    model.connect("design.wall_thickness_root", [f"{path}.member_thickness_root" for path in structures],
                  src_indices=[0, 0, 0, 1, 1])
    model.connect("design.nonstructural_mass", [f"{path}.nonstructural_mass" for path in structures])
    model.connect("geometry.power_target", "points.hover.performance.power_target")
    model.connect("geometry.thrust_target", "points.cruise.thrust_target")

    model.add_subsystem("responses", om.ExecComp(
        ["propulsive_efficiency = thrust * speed / shaft_power", "figure_of_merit = fom",
         "weight = blade_mass", "hover_frequencies = frequencies",
         "cruise_real_parts = real_part_per_rev * rotor_speed",
         "hover_CT_sigma = CT / solidity", "tip_chord = tip"],
        thrust={"units": "N"}, shaft_power={"units": "W"}, speed={"units": "m/s", "val": load(CRUISE).speed},
        blade_mass={"units": "lbm"}, weight={"units": "lbm"}, frequencies={"shape": HOVER_MODES},
        hover_frequencies={"shape": HOVER_MODES}, real_part_per_rev={"shape": CRUISE_MODES},
        cruise_real_parts={"shape": CRUISE_MODES, "units": "1/s"},
        rotor_speed={"units": "rad/s", "val": CRUISE_RPM * np.pi / 30}, CT={"val": 0.01}, solidity={"val": 0.1},
        tip={"units": "m"}, tip_chord={"units": "m"}))
    model.connect("geometry.end_chords.chord", "responses.tip", src_indices=[1])
    model.connect("points.cruise.thrust", "responses.thrust")
    model.connect("points.cruise.power", "responses.shaft_power")
    model.connect("points.hover.performance.figure_of_merit", "responses.fom")
    model.connect("points.hover.performance.CT", "responses.CT")
    model.connect("geometry.solidity", "responses.solidity")
    model.connect("points.cruise.blade_mass", "responses.blade_mass")
    model.connect("points.hover.modes.frequencies_per_rev", "responses.frequencies")
    model.connect("points.cruise.real_part_per_rev", "responses.real_part_per_rev")
    return problem


def set_flight_conditions(problem: om.Problem) -> None:
    """Hover at sea level, 570 rpm, no axial speed; cruise along the shaft at 400 kt, 20,000 ft ISA,
    375 rpm."""
    cruise = load(CRUISE)
    hover_state, cruise_state = isa(0.0), isa(float(cruise.altitude))
    for path, rpm, state in (("points.hover.performance", HOVER_RPM, hover_state),
                             ("points.cruise", CRUISE_RPM, cruise_state)):
        problem.set_val(f"{path}.rotor_speed", rpm, units="rpm")
        problem.set_val(f"{path}.density", state.density, units="kg/m**3")
        problem.set_val(f"{path}.speed_of_sound", state.speed_of_sound, units="m/s")
    problem.set_val("points.hover.modes.rotor_speed", HOVER_RPM, units="rpm")
    problem.set_val("points.hover.performance.axial_speed", 0.0)
    problem.set_val("points.cruise.flight_speed", cruise.speed, units="m/s")
    problem.set_val("points.cruise.shaft_angle", -90.0, units="deg")


def analysed_reference(quick: bool, name: str, rotor=None, section=None) -> om.Problem:
    """The model (:func:`build_problem`, ``rotor`` and ``section`` as there) set up and run at the
    reference design in both flight conditions."""
    problem = build_problem(quick, name=name, rotor=rotor, section=section)
    problem.setup()
    set_flight_conditions(problem)
    set_design(problem, reference_design(section))
    problem.run_model()
    return problem


def set_design(problem: om.Problem, design: dict) -> None:
    for name, value in design.items():
        problem.set_val(f"design.{name}", value, units=DESIGN_UNITS[name])


def report_values(problem: om.Problem) -> dict:
    """The model's current point in the report's units: Table 5's rows (FOM, eta, W lb, f_1 per
    rev, the cruise real parts 1/s, c_e ft, sigma, the hover C_T/sigma), with the hover modes and
    the cruise roots per mode (per rev, each with its dominant motion), the trimmed collectives
    (deg at r = 0 over the twist), the cruise thrust and power, the section stiffnesses per
    element (lb ft^2, about the section's principal axes) and the design in Table 6's units."""
    def value(name, units=None):
        return problem.get_val(name, units=units).ravel().tolist()

    frequencies = value("responses.hover_frequencies")
    hover_types = problem.model.points.hover.modes.mode_types
    cruise_types = problem.model.points.cruise.mode_types
    return {"figure_of_merit": value("responses.figure_of_merit")[0],
            "propulsive_efficiency": value("responses.propulsive_efficiency")[0],
            "weight_lb": value("responses.weight", "lbm")[0],
            "first_frequency_per_rev": frequencies[0],
            "hover_modes": [{"type": kind, "frequency_per_rev": f} for kind, f in zip(hover_types, frequencies)],
            "cruise_real_parts": value("responses.cruise_real_parts", "1/s"),
            "cruise_modes": [{"type": kind, "real_part_per_rev": re, "frequency_per_rev": im}
                             for kind, re, im in zip(cruise_types, value("points.cruise.real_part_per_rev"),
                                                     value("points.cruise.frequency_per_rev"))],
            "mean_chord_ft": value("geometry.mean_chord", "ft")[0], "solidity": value("geometry.solidity")[0],
            "hover_CT_sigma": value("responses.hover_CT_sigma")[0],
            "tip_chord_ft": value("responses.tip_chord", "ft")[0],
            "collective_deg": {"hover": float(np.degrees(value("points.hover.performance.collective")[0])),
                               "cruise": float(np.degrees(value("points.cruise.collective")[0]))},
            "cruise_thrust_lb": value("points.cruise.thrust", "lbf")[0],
            "cruise_power_hp": value("points.cruise.power", "hp")[0],
            **{f"{name}_lb_ft2": value(f"points.cruise.{name}", "lbf*ft**2") for name in ("EI_flap", "EI_lag", "GJ")},
            "design": design_in_report_units(problem)}


def design_in_report_units(problem: om.Problem) -> dict:
    """Table 6's variables at the model's current point (walls in, c/R, twist deg, eps) and the
    leading-edge weights (lb/ft per segment)."""
    def get(name, units=None):
        return problem.get_val(f"design.{name}", units=units).ravel()

    chord, twist, sweep = get("chord_coefficients"), get("twist_coefficients", "deg"), get("sweep_coefficients")
    walls = get("wall_thickness_root", "inch")
    masses = problem.get_val("design.nonstructural_mass", units="lbm/ft")[:, 0]
    return {"t_r1": float(walls[0]), "t_r4": float(walls[1]), **{f"c_{k}": float(chord[k]) for k in range(4)},
            **{f"theta_{k}": float(twist[k]) for k in range(4)}, "epsilon_1": float(sweep[0]),
            "epsilon_2": float(sweep[1]), "w_t_lb_per_ft": masses.tolist()}
