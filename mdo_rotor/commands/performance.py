"""``mdo-rotor hover`` and ``mdo-rotor axial``: rotor performance by blade-element momentum theory."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..atmosphere import isa
from ..components.aerodynamics import bemt
from ..models.rotor_performance import RotorPerformanceGroup
from ..specs import DefinitionError, load
from .options import COLLECTIVE, CT_SIGMA, EXIT_NOT_CONVERGED, POSITIVE, flag_error, real, rotor_speed_from, whole
from .output import print_json

MAX_ANNULI = 1000

# (trim target, flag, units, help, argparse type in hover, in axial flight)
TRIMS = (("thrust", "--thrust", "N", "target thrust (N)", POSITIVE, real()),
         ("CT_sigma", "--ct-sigma", None, "target CT/sigma, in (0, 0.3]", CT_SIGMA, CT_SIGMA),
         ("CP_sigma", "--cp-sigma", None, "target CP/sigma", POSITIVE, real()))


def add_flight_arguments(parser) -> None:
    """Options shared by the aerodynamic verbs: rotor speed, air, loss model."""
    speed = parser.add_mutually_exclusive_group()
    speed.add_argument("--rpm", type=POSITIVE, help="rotor speed in rpm (default: the rotor's own)")
    speed.add_argument("--rotor-speed", type=POSITIVE, metavar="RAD_S", help="rotor speed in rad/s")
    air = parser.add_mutually_exclusive_group()
    air.add_argument("--altitude", type=real(), default=None, metavar="M", help="ISA altitude in m (default 0)")
    air.add_argument("--density", type=real(0.0, 100.0, lower_open=True, units="kg/m^3"), default=None,
                     metavar="KG_M3", help="air density in kg/m^3")
    parser.add_argument("--speed-of-sound", type=real(0.0, 2000.0, lower_open=True, units="m/s"), default=None,
                        metavar="M_S", help="speed of sound with --density (default: ISA sea level)")
    parser.add_argument("--no-tip-loss", action="store_true", help="leave out Prandtl's tip loss")
    parser.add_argument("--json", action="store_true", help="print one JSON object (SI units)")


def register(verbs) -> None:
    for verb, helptext in (("hover", "hover performance (BEMT) at a thrust, CT/sigma, CP/sigma or collective"),
                           ("axial", "axial-flight (climb, propeller) performance by BEMT")):
        parser = verbs.add_parser(verb, help=helptext)
        parser.add_argument("rotor", metavar="ROTOR", help="rotor YAML file or built-in name")
        if verb == "axial":
            parser.add_argument("--speed", type=real(0.0, units="m/s"), required=True, metavar="M_S",
                                help="axial (climb) speed, m/s, below the speed of sound")
        target = parser.add_mutually_exclusive_group(required=True)
        for _, flag, _, text, hover_type, axial_type in TRIMS:
            target.add_argument(flag, type=hover_type if verb == "hover" else axial_type, help=text)
        target.add_argument("--collective", type=COLLECTIVE, metavar="DEG", help="collective pitch (deg, within +-60)")
        add_flight_arguments(parser)
        parser.add_argument("--root-loss", action="store_true", help="add Prandtl's root loss")
        parser.add_argument("--small-angle", action="store_true", help="classical small-angle helicopter BEMT")
        parser.add_argument("--no-swirl-drag", action="store_true",
                            help="leave the profile drag's torque out of the swirl momentum balance "
                                 "(the swirl of the lift only)")
        parser.add_argument("--radial", type=whole(2, MAX_ANNULI), default=40,
                            help=f"blade-element annuli (default 40, from 2 to {MAX_ANNULI})")
        parser.add_argument("--solidity", type=real(0.0, 1.0, lower_open=True), default=None,
                            help="solidity for CT/sigma and CP/sigma, in (0, 1] (default: the rotor's "
                                 "thrust-weighted)")
        parser.set_defaults(run=run, verb=verb)


def flight_state(args, rotor) -> dict:
    """Rotor speed (rad/s), density and speed of sound from the shared options."""
    speed = rotor_speed_from(args, rotor)
    if args.speed_of_sound is not None and args.density is None:
        raise flag_error("--speed-of-sound", "applies with --density only (an --altitude or the default "
                         "sea level sets it from the ISA)")
    if args.density is not None:
        sound = args.speed_of_sound if args.speed_of_sound is not None else isa(0.0).speed_of_sound
        return {"rotor_speed": speed, "density": args.density, "speed_of_sound": sound}
    try:
        state = isa(args.altitude or 0.0)
    except ValueError as problem:
        raise flag_error("--altitude", str(problem)) from None
    return {"rotor_speed": speed, "density": state.density, "speed_of_sound": state.speed_of_sound}


def check_flight_speed(flag: str, speed: float, state: dict) -> None:
    """Flight (or axial) speed below the speed of sound of the air given."""
    if speed >= state["speed_of_sound"]:
        raise flag_error(flag, f"{speed:g} m/s is not below the speed of sound, {state['speed_of_sound']:.4g} m/s")


def run(args) -> int:
    rotor = load(args.rotor, "rotor")
    if rotor.chord is None or not rotor.airfoils:
        raise DefinitionError(rotor.source or rotor.name, "chord/airfoil",
                              "blade-element analysis needs the rotor's chord and airfoil")
    state = flight_state(args, rotor)
    axial_speed = getattr(args, "speed", 0.0) or 0.0
    check_flight_speed("--speed", axial_speed, state)
    trim = next(((name, getattr(args, name.lower())) for name, *_ in TRIMS
                 if getattr(args, name.lower()) is not None), (None, None))
    problem = om.Problem(reports=False)
    group = RotorPerformanceGroup(rotor=rotor, num_radial=args.radial, tip_loss=not args.no_tip_loss,
                                  root_loss=args.root_loss, small_angle=args.small_angle,
                                  swirl_drag=not args.no_swirl_drag, trim_to=trim[0],
                                  solidity=args.solidity)
    problem.model.add_subsystem("rotor", group, promotes=["*"])
    problem.setup()
    for name, value in state.items():
        problem.set_val(name, value)
    problem.set_val("axial_speed", axial_speed)
    if trim[0] is None:
        problem.set_val("collective", np.radians(args.collective))
    else:
        problem.set_val(f"{trim[0]}_target", trim[1])
    converged, message = True, ""
    try:
        problem.run_model()
    except om.AnalysisError as failure:
        converged, message = False, str(failure)
    # An unconverged iterate has no meaning as performance: its quantities are reported as null.
    value = lambda name: finite_or_none(problem.get_val(name)[0]) if converged else None
    report = {"rotor": rotor.name, "mode": args.verb, "converged": converged,
              "collective_rad": value("collective"),
              "rotor_speed_rad_s": state["rotor_speed"], "axial_speed": axial_speed, "density": state["density"],
              "speed_of_sound": state["speed_of_sound"], "solidity": group.performance.solidity,
              "tip_loss": not args.no_tip_loss, "swirl_drag": not args.no_swirl_drag}
    if not converged:
        report["message"] = message
    for name in ("thrust", "torque", "power", "induced_power", "profile_power", "swirl_power", "CT", "CP",
                 "CT_sigma", "CP_sigma"):
        report[name] = value(name)
    report["flow_state"] = flow_state(report["CT"], report["power"])
    if args.verb == "hover":
        report["figure_of_merit"] = value("figure_of_merit")
    else:
        # T V / P measures a propeller only; in windmill and brake states it is not an efficiency.
        report["propulsive_efficiency"] = (value("propulsive_efficiency")
                                           if report["flow_state"] == "thrusting" else None)
    report["reversed_swirl_annuli"] = bemt.reversed_swirl_annuli(problem.get_val("phi")) if converged else None
    report["zero_flow_annuli"] = bemt.zero_flow_annuli(problem.get_val("phi")) if converged else None
    status = 0 if converged else EXIT_NOT_CONVERGED
    if args.json:
        print_json(report)
        return status
    title = "hover" if args.verb == "hover" else f"axial flight at {axial_speed:.4g} m/s"
    print(f"{title}: {rotor.name} at {state['rotor_speed']:.4g} rad/s, rho = {state['density']:.4g} kg/m^3")
    if not converged:
        print(f"  NOT CONVERGED: {message}")
        return status
    rows = [("collective", np.degrees(report["collective_rad"]), "deg"), ("thrust", report["thrust"], "N"),
            ("torque", report["torque"], "N*m"), ("power", report["power"], "W"),
            ("induced power", report["induced_power"], "W"), ("profile power", report["profile_power"], "W"),
            ("swirl power", report["swirl_power"], "W"),
            ("CT", report["CT"], ""), ("CP", report["CP"], ""), ("CT/sigma", report["CT_sigma"], ""),
            ("CP/sigma", report["CP_sigma"], "")]
    rows.append(("figure of merit", report["figure_of_merit"], "") if args.verb == "hover"
                else ("propulsive efficiency", report["propulsive_efficiency"], ""))
    for label, value, units in rows:
        shown = f"{value:>12.5g}" if value is not None else f"{'undefined':>12}"
        print(f"  {label:<24} {shown} {units}")
    if report["flow_state"] != "thrusting":
        print(f"  the rotor is in a {report['flow_state']} state (thrust or power not positive); the BEMT "
              "formulation covers thrusting rotors")
    if report["zero_flow_annuli"] and report["swirl_drag"]:
        print(f"  {report['zero_flow_annuli']} annuli have no flow through them (zero thrust): with the profile drag "
              "in the swirl momentum balance their swirl equals the blade speed and they carry no load; "
              "--no-swirl-drag gives their profile power")
    return status


# |CT| below this is the round-off of a zero thrust (annulus loads at inflow angles of 1e-24 rad)
ZERO_THRUST = 1e-12


def finite_or_none(value) -> float | None:
    """A float for the JSON object, None where the (unconverged) iterate is not a finite number."""
    value = float(np.real(value))
    return value if np.isfinite(value) else None


def flow_state(thrust_coefficient: float | None, power: float | None) -> str | None:
    """``thrusting`` (thrust and power positive, or zero thrust), ``windmill`` (power extracted from
    the flow) or ``brake`` (negative thrust with power absorbed); None when either is unknown."""
    if thrust_coefficient is None or power is None:
        return None
    if power < 0.0:
        return "windmill"
    return "brake" if thrust_coefficient < -ZERO_THRUST else "thrusting"
