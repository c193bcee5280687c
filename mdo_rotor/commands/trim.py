"""``mdo-rotor trim ROTOR_OR_VEHICLE``: wind-tunnel trim of a rotor, or free-flight trim of a
vehicle, in steady flight, with the periodic aeroelastic response and hub loads."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..components.dynamics.beam_fe import DOF_PER_NODE, root_condition
from ..components.trim.envelope import envelope_violations
from ..components.trim.rotor_loads_comp import PERFORMANCE
from ..models.trimmed_rotor import TrimmedRotorGroup
from ..models.trimmed_vehicle import TrimmedVehicleGroup
from ..specs import DefinitionError, VehicleSpec, load
from .options import COLLECTIVE, CT_SIGMA, EXIT_NOT_CONVERGED, flag_error, real, reject_given, whole
from .output import print_json
from .performance import add_flight_arguments, check_flight_speed, flight_state

LOADS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
# Discretization limits, keeping the dense Newton Jacobian of the coupled trim (about
# (azimuths x modes)^2 entries) to a size that fits in memory.
MAX_MODES = 40
MAX_ELEMENTS = 100
MAX_ANNULI = 100
MAX_AZIMUTH = 360
DEFAULT_SHAFT_ANGLE = 0.0      # deg, when --shaft-angle is not given
DEFAULT_CLIMB_ANGLE = 0.0      # deg, when --climb-angle is not given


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
    parser.add_argument("--speed", type=real(0.0, units="m/s"), required=True, metavar="M_S",
                        help="flight (tunnel) speed, m/s, below the speed of sound")
    parser.add_argument("--climb-angle", type=real(-90.0, 90.0, units="deg"), default=None, metavar="DEG",
                        help="vehicle: flight-path angle, climbing (deg, default 0)")
    target = parser.add_mutually_exclusive_group()
    target.add_argument("--thrust", type=real(0.0, units="N"), metavar="N", help="rotor: target thrust (N)")
    target.add_argument("--ct-sigma", type=CT_SIGMA, metavar="X", help="rotor: target CT/sigma, in (0, 0.3]")
    target.add_argument("--collective", type=COLLECTIVE, metavar="DEG",
                        help="fixed collective over the twist (deg, within +-60)")
    parser.add_argument("--shaft-angle", type=real(-90.0, 90.0, units="deg"), default=None, metavar="DEG",
                        help="rotor: shaft angle, positive tilting the disk aft (deg, default 0; -90: axial flight)")
    parser.add_argument("--free-rotor-speed", action="store_true",
                        help="rotor: trim the rotor speed for zero mean shaft torque (autorotation)")
    parser.add_argument("--trim-moments", action="store_true",
                        help="rotor: trim the cyclics to zero hub roll and pitch moments instead of zero flapping")
    parser.add_argument("--inflow", default="linear", choices=("uniform", "linear", "pitt_peters"),
                        help="inflow model (default: linear, Drees)")
    parser.add_argument("--modes", type=whole(1, MAX_MODES), default=10, metavar="K",
                        help=f"elastic modes (default 10, at most {MAX_MODES})")
    parser.add_argument("--azimuth", type=whole(1, MAX_AZIMUTH), default=None, metavar="N",
                        help="collocation azimuths, a multiple of the blades (default 6 per blade)")
    parser.add_argument("--radial", type=whole(2, MAX_ANNULI), default=10, metavar="N",
                        help=f"aerodynamic annuli (default 10, from 2 to {MAX_ANNULI})")
    parser.add_argument("--elements", type=whole(1, MAX_ELEMENTS), default=10, metavar="N",
                        help=f"beam elements (default 10, at most {MAX_ELEMENTS})")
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
    converged, message, violations = solve(problem, rotor)
    report = trim_report(problem, rotor, group, state, args, pairs, converged, message, violations)
    if args.json:
        print_json(report)
    else:
        print_report(report)
    return 0 if converged else EXIT_NOT_CONVERGED


def check_discretization(args, rotor) -> None:
    """The azimuth count and the number of modes fit the rotor's blades and beam mesh."""
    if args.azimuth is not None and args.azimuth % rotor.num_blades:
        raise flag_error("--azimuth", f"must be a multiple of the {rotor.num_blades} blades of "
                         f"'{rotor.name}', got {args.azimuth}")
    if rotor.blade is not None and not rotor.blade.rigid:
        try:
            free = DOF_PER_NODE * (args.elements + 1) - len(root_condition(rotor.hub).fixed)
        except ValueError:
            return                  # a hub the beam model cannot take: the set-up names the rotor file
        if args.modes > free:
            raise flag_error("--modes", f"{args.modes} modes asked of a blade of {args.elements} elements, which "
                             f"has {free} degrees of freedom; raise --elements or lower --modes")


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
    reject_given(args, "applies to a vehicle in free flight; a rotor in a wind tunnel has a shaft angle "
                 "(--shaft-angle)", "--climb-angle")
    if args.thrust is None and args.ct_sigma is None and args.collective is None:
        raise flag_error("--thrust/--ct-sigma/--collective",
                         "a rotor trim needs a target thrust, CT/sigma or a fixed collective")
    check_discretization(args, rotor)
    state = flight_state(args, rotor)
    check_flight_speed("--speed", args.speed, state)
    pairs = trim_pairs(rotor, args)
    problem, group = _set_up(lambda: TrimmedRotorGroup(rotor=rotor, trim=pairs, **discretization(args), **options),
                             source, args, state)
    problem.set_val("shaft_angle", np.radians(shaft_angle_deg(args)))
    if args.collective is not None:
        problem.set_val("collective", np.radians(args.collective))
    elif args.thrust is not None:
        problem.set_val("thrust_target", args.thrust)
    else:
        problem.set_val("CT_sigma_target", args.ct_sigma)
    return problem, group, rotor, state, pairs


def shaft_angle_deg(args) -> float:
    return DEFAULT_SHAFT_ANGLE if args.shaft_angle is None else args.shaft_angle


def climb_angle_deg(args) -> float:
    return DEFAULT_CLIMB_ANGLE if args.climb_angle is None else args.climb_angle


def setup_vehicle_trim(args, vehicle, **options):
    """Problem of the free-flight trim of ``vehicle`` at ``--speed`` (rotor speed given, or free
    for a gyroplane): ``(problem, group, main rotor, flight state, trim pairs)``."""
    source = vehicle.source or vehicle.name
    if args.thrust is not None or args.ct_sigma is not None:
        raise flag_error("--thrust/--ct-sigma", "a vehicle trims to its weight; give no target")
    free_speed = ("a gyroplane's rotor speed is always a trim variable" if vehicle.configuration == "gyroplane"
                  else f"a {vehicle.configuration}'s rotor speed is set (--rpm or --rotor-speed); free rotor "
                  "speed applies to a rotor in a wind tunnel")
    reject_given(args, free_speed, "--free-rotor-speed")
    reject_given(args, "applies to a rotor in a wind tunnel; a vehicle's attitude is trimmed", "--shaft-angle")
    reject_given(args, "applies to a rotor in a wind tunnel; a vehicle's cyclics trim its moments", "--trim-moments")
    fixed_collective = vehicle.configuration in ("gyroplane", "compound")
    if fixed_collective and args.collective is None:
        raise flag_error("--collective", f"a {vehicle.configuration} flies at a fixed collective; give it in deg")
    if not fixed_collective and args.collective is not None:
        raise flag_error("--collective", "a helicopter's collective is a trim variable")
    rotor = vehicle.main_rotor
    check_discretization(args, rotor)
    state = flight_state(args, rotor)
    check_flight_speed("--speed", args.speed, state)
    problem, group = _set_up(lambda: TrimmedVehicleGroup(vehicle=vehicle, **discretization(args), **options),
                             source, args, state)
    problem.set_val("climb_angle", np.radians(climb_angle_deg(args)))
    if fixed_collective:
        problem.set_val("collective", np.radians(args.collective))
    pairs = {name: equation for name, equation in group.vehicle_trim.items()}
    return problem, group, rotor, state, pairs


def solve(problem, rotor, vehicle=None):
    """Run the trim: ``(converged, message, violations)``; a solved trim beyond the envelope
    (``envelope_violations``) is not converged, and the message names the control."""
    try:
        problem.run_model()
    except om.AnalysisError as failure:
        solved, message = False, str(failure)
    else:
        solved, message = True, ""
    violations = envelope_violations(lambda name: float(problem.get_val(name)[0]), rotor, vehicle)
    if solved and violations:
        message = "the trim lies outside the envelope: " + "; ".join(violations)
    return solved and not violations, message, violations


def run_vehicle(args, vehicle) -> int:
    problem, group, rotor, state, pairs = setup_vehicle_trim(args, vehicle, unsteady=args.unsteady)
    converged, message, violations = solve(problem, rotor, vehicle)
    report = trim_report(problem, rotor, group, state, args, pairs, converged, message, violations)
    report.update(vehicle_report(problem, vehicle, args))
    if args.json:
        print_json(report)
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
    report["climb_angle"] = np.radians(climb_angle_deg(args))
    return report


def print_vehicle_report(report) -> None:
    print(f"  attitudes (deg)        pitch {np.degrees(report['attitudes']['pitch']):.3f}  "
          f"roll {np.degrees(report['attitudes']['roll']):.3f}")
    for key, value in report["vehicle"].items():
        print(f"  {key:<22} {value:>12.5g}")


def trim_report(problem, rotor, group, state, args, pairs, converged, message, violations) -> dict:
    """The JSON object of ``mdo-rotor trim`` (SI units, angles in rad)."""
    value = lambda name: float(problem.get_val(name)[0])
    nb = rotor.num_blades
    report = {"rotor": rotor.name, "converged": converged, "within_limits": not violations,
              "limit_violations": violations, "trim": pairs,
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
