"""``mdo-rotor trim ROTOR_OR_VEHICLE``: wind-tunnel trim of a rotor, or free-flight trim of a
vehicle, in steady flight, with the periodic aeroelastic response and hub loads."""

from __future__ import annotations

import json

import numpy as np
import openmdao.api as om

from ..components.trim.rotor_loads_comp import PERFORMANCE
from ..models.trimmed_rotor import TrimmedRotorGroup
from ..models.trimmed_vehicle import TrimmedVehicleGroup
from ..specs import DefinitionError, VehicleSpec, load
from .performance import add_flight_arguments, flight_state

LOADS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
EXIT_NOT_CONVERGED = 1


def register(verbs) -> None:
    parser = verbs.add_parser("trim", help="trim a rotor in a wind tunnel or a vehicle in free flight: "
                                           "response, hub loads, power")
    add_trim_arguments(parser)
    parser.add_argument("--unsteady", action="store_true", help="attached-flow unsteady aerodynamics (lag states)")
    parser.set_defaults(run=run)


def add_trim_arguments(parser) -> None:
    """The rotor or vehicle, flight condition, trim targets and discretization (shared with
    ``mdo-rotor stability``)."""
    parser.add_argument("rotor", metavar="ROTOR_OR_VEHICLE", help="rotor or vehicle YAML file or built-in name")
    parser.add_argument("--speed", type=float, required=True, metavar="M_S", help="flight (tunnel) speed, m/s")
    parser.add_argument("--climb-angle", type=float, default=0.0, metavar="DEG",
                        help="vehicle: flight-path angle, climbing (deg, default 0)")
    target = parser.add_mutually_exclusive_group()
    target.add_argument("--thrust", type=float, metavar="N", help="target thrust (N)")
    target.add_argument("--ct-sigma", type=float, metavar="X", help="target CT/sigma")
    target.add_argument("--collective", type=float, metavar="DEG", help="fixed collective over the twist (deg)")
    parser.add_argument("--shaft-angle", type=float, default=0.0, metavar="DEG",
                        help="shaft angle, positive tilting the disk aft (deg, default 0; -90: axial flight)")
    parser.add_argument("--free-rotor-speed", action="store_true",
                        help="trim the rotor speed for zero mean shaft torque (autorotation)")
    parser.add_argument("--trim-moments", action="store_true",
                        help="trim the cyclics to zero hub roll and pitch moments instead of zero flapping")
    parser.add_argument("--inflow", default="linear", choices=("uniform", "linear", "pitt_peters"),
                        help="inflow model (default: linear, Drees)")
    parser.add_argument("--modes", type=int, default=10, metavar="K", help="elastic modes (default 10)")
    parser.add_argument("--azimuth", type=int, default=None, metavar="N",
                        help="collocation azimuths, a multiple of the blades (default 6 per blade)")
    parser.add_argument("--radial", type=int, default=10, metavar="N", help="aerodynamic annuli (default 10)")
    parser.add_argument("--elements", type=int, default=10, metavar="N", help="beam elements (default 10)")
    add_flight_arguments(parser)


def trim_pairs(rotor, args) -> dict:
    """Controls and the targets they are trimmed to, from the command-line options."""
    pairs = {}
    if args.collective is None:
        pairs["collective"] = "thrust" if args.thrust is not None else "CT_sigma"
    no_flapping = rotor.blade is not None and rotor.blade.rigid and rotor.hub.type == "hingeless"
    if args.trim_moments or no_flapping:
        pairs.update(cyclic_cos="pitch_moment", cyclic_sin="roll_moment")
    else:
        pairs.update(cyclic_cos="flap_sin", cyclic_sin="flap_cos")
    if args.free_rotor_speed:
        pairs["rotor_speed"] = "torque"
    return pairs


def run(args) -> int:
    spec = load(args.rotor)
    if isinstance(spec, VehicleSpec):
        return run_vehicle(args, spec)
    problem, group, rotor, state, pairs = setup_rotor_trim(args, spec, unsteady=args.unsteady)
    converged, message = solve(problem)
    report = trim_report(problem, rotor, group, state, args, pairs, converged, message)
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print_report(report)
    return 0 if converged else EXIT_NOT_CONVERGED


def check_discretization(args) -> None:
    for name, value in (("--modes", args.modes), ("--radial", args.radial), ("--elements", args.elements)):
        if value < 1:
            raise DefinitionError("command line", name, "must be at least 1")
    if not np.isfinite(args.speed) or args.speed < 0.0:
        raise DefinitionError("command line", "--speed", f"must be a non-negative speed in m/s, got {args.speed}")


def discretization(args) -> dict:
    """The trimmed groups' model options from the command line."""
    return {"inflow": args.inflow, "num_modes": args.modes, "num_azimuth": args.azimuth, "num_radial": args.radial,
            "num_elements": args.elements, "tip_loss_factor": 1.0 if args.no_tip_loss else 0.97}


def _set_up(make_group, source, args, state):
    """``(problem, group)``: the group ``make_group()`` set up (a ValueError becomes a
    DefinitionError of ``source``) with the flight speed and the flight state set."""
    problem = om.Problem(reports=False)
    try:
        group = make_group()
        problem.model.add_subsystem("rotor", group, promotes=["*"])
        problem.setup()
    except ValueError as problem_found:
        raise DefinitionError(source, "", str(problem_found)) from None
    problem.set_val("flight_speed", args.speed)
    for name in ("rotor_speed", "density", "speed_of_sound"):
        problem.set_val(name, state[name])
    return problem, group


def setup_rotor_trim(args, rotor, **options):
    """Problem of the wind-tunnel trim from the command-line options (``options`` go to the
    :class:`TrimmedRotorGroup`): ``(problem, group, rotor, flight state, trim pairs)``, set up
    with its inputs set."""
    if rotor.kind != "rotor":
        raise DefinitionError(rotor.source or rotor.name, "kind", f"takes a rotor or a vehicle, not a {rotor.kind}")
    source = rotor.source or rotor.name
    if args.thrust is None and args.ct_sigma is None and args.collective is None:
        raise DefinitionError("command line", "--thrust/--ct-sigma/--collective",
                              "a rotor trim needs a target thrust, CT/sigma or a fixed collective")
    check_discretization(args)
    if not abs(args.shaft_angle) <= 90.0:
        raise DefinitionError("command line", "--shaft-angle", f"{args.shaft_angle} deg is beyond +-90 deg")
    state = flight_state(args, rotor)
    pairs = trim_pairs(rotor, args)
    problem, group = _set_up(lambda: TrimmedRotorGroup(rotor=rotor, trim=pairs, **discretization(args), **options),
                             source, args, state)
    problem.set_val("shaft_angle", np.radians(args.shaft_angle))
    if args.collective is not None:
        problem.set_val("collective", np.radians(args.collective))
    elif args.thrust is not None:
        problem.set_val("thrust_target", args.thrust)
    else:
        problem.set_val("CT_sigma_target", args.ct_sigma)
    return problem, group, rotor, state, pairs


def setup_vehicle_trim(args, vehicle, **options):
    """Problem of the free-flight trim of ``vehicle`` at ``--speed`` (rotor speed given, or free
    for a gyroplane): ``(problem, group, main rotor, flight state, trim pairs)``."""
    source = vehicle.source or vehicle.name
    if args.thrust is not None or args.ct_sigma is not None:
        raise DefinitionError("command line", "--thrust/--ct-sigma", "a vehicle trims to its weight; give no target")
    fixed_collective = vehicle.configuration in ("gyroplane", "compound")
    if fixed_collective and args.collective is None:
        raise DefinitionError("command line", "--collective",
                              f"a {vehicle.configuration} flies at a fixed collective; give it in deg")
    if not fixed_collective and args.collective is not None:
        raise DefinitionError("command line", "--collective", "a helicopter's collective is a trim variable")
    check_discretization(args)
    rotor = vehicle.main_rotor
    state = flight_state(args, rotor)
    problem, group = _set_up(lambda: TrimmedVehicleGroup(vehicle=vehicle, **discretization(args), **options),
                             source, args, state)
    problem.set_val("climb_angle", np.radians(args.climb_angle))
    if fixed_collective:
        problem.set_val("collective", np.radians(args.collective))
    pairs = {name: equation for name, equation in group.vehicle_trim.items()}
    return problem, group, rotor, state, pairs


def solve(problem):
    """Run the trim: ``(converged, failure message)``."""
    try:
        problem.run_model()
    except om.AnalysisError as failure:
        return False, str(failure)
    return True, ""


def run_vehicle(args, vehicle) -> int:
    problem, group, rotor, state, pairs = setup_vehicle_trim(args, vehicle, unsteady=args.unsteady)
    converged, message = solve(problem)
    report = trim_report(problem, rotor, group, state, args, pairs, converged, message)
    report.update(vehicle_report(problem, vehicle, args))
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print_report(report)
        print_vehicle_report(report)
    return 0 if converged else EXIT_NOT_CONVERGED


def vehicle_report(problem, vehicle, args) -> dict:
    """The vehicle's part of the JSON object: attitudes, vehicle powers and trim quantities."""
    report = {"vehicle_name": vehicle.name, "configuration": vehicle.configuration,
              "attitudes": {"pitch": float(problem.get_val("pitch_attitude")[0]),
                            "roll": float(problem.get_val("roll_attitude")[0])}}
    details = {"total_power": "total_power", "lift_to_drag": "lift_to_drag", "equivalent_drag": "equivalent_drag"}
    if vehicle.tail_rotor is not None:
        details.update(tail_rotor_thrust="tail_rotor_thrust", tail_rotor_power="tail_rotor_power")
    if vehicle.auxiliary_thrust is not None:
        details.update(auxiliary_thrust="auxiliary_thrust", auxiliary_power="auxiliary_power")
    if vehicle.wing is not None:
        details.update(wing_CL="wing_CL")
    if vehicle.elevator is not None:
        details.update(elevator="elevator")
    if vehicle.tilting_shaft:
        details.update(shaft_tilt="shaft_tilt")
    report["vehicle"] = {key: float(problem.get_val(name)[0]) for key, name in details.items()}
    if vehicle.wing is not None:
        report["vehicle"]["wing_CLmax"] = vehicle.wing.CLmax
    report["climb_angle"] = np.radians(args.climb_angle)
    return report


def print_vehicle_report(report) -> None:
    print(f"  attitudes (deg)        pitch {np.degrees(report['attitudes']['pitch']):.3f}  "
          f"roll {np.degrees(report['attitudes']['roll']):.3f}")
    for key, value in report["vehicle"].items():
        print(f"  {key:<22} {value:>12.5g}")


def trim_report(problem, rotor, group, state, args, pairs, converged, message) -> dict:
    """The JSON object of ``mdo-rotor trim`` (SI units, angles in rad)."""
    value = lambda name: float(problem.get_val(name)[0])
    nb = rotor.num_blades
    report = {"rotor": rotor.name, "converged": converged, "trim": pairs,
              "controls": {name: value(name) for name in ("collective", "cyclic_cos", "cyclic_sin", "shaft_angle")},
              "rotor_speed_rad_s": value("rotor_speed"), "flight_speed": args.speed,
              "advance_ratio": value("advance_ratio"), "density": state["density"],
              "speed_of_sound": state["speed_of_sound"], "inflow": args.inflow, "unsteady": args.unsteady,
              "tip_loss": not args.no_tip_loss, "solidity": group.solidity, "num_azimuth": group.num_azimuth}
    if not converged:
        report["message"] = message
    for name in PERFORMANCE:
        if not name.startswith("aero_"):
            report[name] = value(name)
    report["flapping"] = dict(zip(("beta_0", "beta_1c", "beta_1s"), map(float, problem.get_val("flapping"))))
    report["inflow_states"] = {name: value(name) for name in ("inflow_0", "inflow_sin", "inflow_cos")}
    for frame in ("hub", "root"):
        harmonics = problem.get_val(f"{frame}_loads_nrev")
        report[f"{frame}_loads_nrev"] = {load: [float(x) for x in harmonics[: 2 * nb + 1, k]]
                                         for k, load in enumerate(LOADS)}
    if group.num_modes:
        report["frequencies_per_rev"] = [float(x) for x in problem.get_val("frequencies_per_rev")]
        report["mode_types"] = list(group.mode_types)
    return report


def print_report(report) -> None:
    status = "trimmed" if report["converged"] else "NOT CONVERGED (last iterate shown)"
    print(f"{report['rotor']}: {status} at {report['flight_speed']:.4g} m/s, mu = {report['advance_ratio']:.4g}, "
          f"{report['rotor_speed_rad_s']:.5g} rad/s")
    if not report["converged"]:
        print(f"  {report['message']}")
    controls = report["controls"]
    for name in ("collective", "cyclic_cos", "cyclic_sin", "shaft_angle"):
        print(f"  {name:<22} {np.degrees(controls[name]):>12.4f} deg")
    for name, units in (("thrust", "N"), ("CT_sigma", ""), ("H_force", "N"), ("Y_force", "N"),
                        ("roll_moment", "N*m"), ("pitch_moment", "N*m"), ("torque", "N*m"), ("power", "W"),
                        ("propulsive_force", "N"), ("lift", "N")):
        print(f"  {name:<22} {report[name]:>12.5g} {units}")
    flap = report["flapping"]
    print("  flapping (deg)         " + "  ".join(f"{k} {np.degrees(v):.4f}" for k, v in flap.items()))
    nb = (len(report["hub_loads_nrev"]["Fz"]) - 1) // 2
    print(f"  {nb}/rev hub loads (N, N*m): "
          + "  ".join(f"{load} {report['hub_loads_nrev'][load][nb]:.4g}" for load in LOADS))
