"""``mdo-rotor stability ROTOR_OR_VEHICLE``: aeroelastic stability of the trimmed blade, by Floquet
analysis in forward flight and constant-coefficient eigenanalysis in hover and axial flight."""

from __future__ import annotations

from ..specs import DefinitionError, VehicleSpec, load
from .output import print_json
from .trim import (EXIT_NOT_CONVERGED, add_trim_arguments, print_report, print_vehicle_report, setup_rotor_trim,
                   setup_vehicle_trim, solve, trim_report, vehicle_report)


def register(verbs) -> None:
    parser = verbs.add_parser("stability", help="aeroelastic stability (frequency and damping of the blade "
                                                "modes) about the trimmed response")
    add_trim_arguments(parser)
    parser.add_argument("--quasi-steady", action="store_true",
                        help="quasi-steady aerodynamics (default: attached-flow lag states in the equations)")
    parser.set_defaults(run=run)


def run(args) -> int:
    spec = load(args.rotor)
    options = dict(unsteady=not args.quasi_steady, stability=True)
    vehicle = spec if isinstance(spec, VehicleSpec) else None
    if vehicle is not None:
        problem, group, rotor, state, pairs = setup_vehicle_trim(args, vehicle, **options)
    else:
        problem, group, rotor, state, pairs = setup_rotor_trim(args, spec, **options)
    if not group.num_modes:
        raise DefinitionError(rotor.source or rotor.name, "blade",
                              "a rigid blade on a hingeless hub has no degrees of freedom to analyse")
    args.unsteady = not args.quasi_steady
    converged, message, violations = solve(problem, rotor, vehicle)
    report = trim_report(problem, rotor, group, state, args, pairs, converged, message, violations)
    if vehicle is not None:
        report.update(vehicle_report(problem, vehicle, args))
    report.update(stability_report(problem, group) if converged else {"modes": []})
    if args.json:
        print_json(report)
    else:
        print_report(report)
        if vehicle is not None:
            print_vehicle_report(report)
        print_stability(report)
    return 0 if converged else EXIT_NOT_CONVERGED


def stability_report(problem, group) -> dict:
    """``modes``: one object per mode of the modal basis, with the characteristic exponent
    assigned to it (``real_part_per_rev``, ``frequency_per_rev``: real and imaginary parts over
    the rotor speed), ``damping_ratio`` and the mode's ``type`` and vacuum frequency; the least
    damping ratio, that of the least-damped lag mode (None without lag modes), ``stable`` and the
    method (``constant_coefficient`` or ``floquet``)."""
    comp = group._get_subsystem("stability")
    types = group.mode_types
    values = {name: problem.get_val(name) for name in ("real_part_per_rev", "frequency_per_rev", "damping_ratio",
                                                       "frequencies_per_rev")}
    modes = [{"index": k, "type": types[k] if k < len(types) else "unknown",
              "vacuum_frequency_per_rev": float(values["frequencies_per_rev"][k]),
              "frequency_per_rev": float(values["frequency_per_rev"][k]),
              "real_part_per_rev": float(values["real_part_per_rev"][k]),
              "damping_ratio": float(values["damping_ratio"][k])} for k in range(group.num_modes)]
    has_lag = any(mode["type"] == "lag" for mode in modes)
    return {"modes": modes, "least_damping_ratio": float(problem.get_val("least_damping_ratio")[0]),
            "lag_damping_ratio": float(problem.get_val("lag_damping_ratio")[0]) if has_lag else None,
            "stable": bool(all(mode["real_part_per_rev"] < 0.0 for mode in modes)),
            "method": "constant_coefficient" if comp.time_invariant else "floquet"}


def print_stability(report) -> None:
    if not report["modes"]:
        return
    print(f"  stability ({report['method'].replace('_', '-')}, "
          f"{'unsteady' if report['unsteady'] else 'quasi-steady'} aerodynamics):")
    print(f"  {'mode':>4} {'type':<8} {'vacuum/rev':>10} {'freq/rev':>10} {'real/rev':>11} {'damping %':>10}")
    for mode in report["modes"]:
        print(f"  {mode['index'] + 1:>4} {mode['type']:<8} {mode['vacuum_frequency_per_rev']:>10.4f} "
              f"{mode['frequency_per_rev']:>10.4f} {mode['real_part_per_rev']:>11.5f} "
              f"{100.0 * mode['damping_ratio']:>10.4f}")
    verdict = "stable" if report["stable"] else "UNSTABLE"
    lag = "" if report["lag_damping_ratio"] is None else \
        f", least-damped lag mode {100.0 * report['lag_damping_ratio']:.4f} %"
    print(f"  {verdict}; least damping {100.0 * report['least_damping_ratio']:.4f} %{lag}")
