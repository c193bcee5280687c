"""``mdo-rotor modes ROTOR``: rotating blade frequencies and modes in vacuum, and the fan plot."""

from __future__ import annotations

import numpy as np

from ..components.dynamics.fan_plot import PLOT_FORMATS, plot_fan
from ..components.dynamics.modes import rigid_blade_frequencies, rotor_modes
from ..specs import DefinitionError, load
from .options import COLLECTIVE, flag_error, output_file, real, rotor_speed_from, whole
from .output import print_json

NON_NEGATIVE = real(0.0, what="non-negative (0: the blade at rest)")

MAX_ELEMENTS = 200      # beam elements: 200 give ~1000 degrees of freedom, dense eigensolution in seconds
MAX_MODES = 60


def register(verbs) -> None:
    parser = verbs.add_parser("modes", help="rotating blade natural frequencies and modes (fan plot)")
    parser.add_argument("rotor", metavar="ROTOR", help="rotor YAML file or built-in name")
    speed = parser.add_mutually_exclusive_group()
    speed.add_argument("--rpm", type=NON_NEGATIVE, help="rotor speed in rpm (default: the rotor's own; 0: at rest)")
    speed.add_argument("--rotor-speed", type=NON_NEGATIVE, metavar="RAD_S", help="rotor speed in rad/s")
    parser.add_argument("--n-modes", type=whole(1, MAX_MODES), default=8, metavar="K",
                        help=f"number of modes (default 8, at most {MAX_MODES})")
    parser.add_argument("--elements", type=whole(1, MAX_ELEMENTS), default=20,
                        help=f"beam finite elements (default 20, at most {MAX_ELEMENTS})")
    parser.add_argument("--collective", type=COLLECTIVE, default=0.0, metavar="DEG",
                        help="pitch over the built-in twist, deg (default 0, within +-60)")
    parser.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    parser.add_argument("--plot", metavar="FILE", help="write the fan plot (PNG) to FILE")
    parser.set_defaults(run=run)


def modes_report(rotor, rotor_speed, num_modes, num_elements, collective) -> dict:
    """The JSON object of ``mdo-rotor modes``."""
    if rotor.blade is None:
        raise DefinitionError(rotor.source or rotor.name, "blade", "the rotor has no blade properties")
    report = {"rotor": rotor.name, "hub": rotor.hub.type, "rotor_speed_rad_s": rotor_speed}
    if rotor.blade.rigid:
        rigid = rigid_blade_frequencies(rotor, rotor_speed)
        kinds = [k for k in ("flap", "lag") if np.isfinite(rigid[k])]
        report.update(model="rigid blade", frequencies_rad_s=[float(rigid[k]) for k in kinds],
                      mode_types=kinds)
    else:
        try:
            modes = rotor_modes(rotor, rotor_speed, num_elements, num_modes, collective)
        except ValueError as problem:
            raise DefinitionError(rotor.source or rotor.name, "blade", str(problem)) from None
        report.update(model=f"elastic blade, {num_elements} finite elements",
                      frequencies_rad_s=modes.frequencies.tolist(), mode_types=list(modes.types),
                      energy_fractions=[dict(zip(("flap", "lag", "torsion"), row.round(4).tolist()))
                                        for row in modes.fractions])
    # At rest (a ground vibration test) there is no per-rev frequency.
    report["frequencies_per_rev"] = ([f / rotor_speed for f in report["frequencies_rad_s"]] if rotor_speed > 0.0
                                     else None)
    report["frequencies_hz"] = [f / (2.0 * np.pi) for f in report["frequencies_rad_s"]]
    return report


def run(args) -> int:
    rotor = load(args.rotor, "rotor")
    speed = rotor_speed_from(args, rotor, allow_zero=True)
    plot = output_file("--plot", args.plot, PLOT_FORMATS) if args.plot else None
    collective = np.radians(args.collective)
    report = modes_report(rotor, speed, args.n_modes, args.elements, collective)
    if plot is not None:
        try:
            plot_fan(rotor, plot, num_modes=args.n_modes, num_elements=args.elements, collective=collective)
        except OSError as error:
            raise flag_error("--plot", f"cannot write '{plot}' ({error.strerror or error})") from None
        report["plot"] = str(plot)
    if args.json:
        print_json(report)
        return 0
    rpm = speed * 60 / (2 * np.pi)
    print(f"modes of {report['rotor']} ({report['hub']} hub, {report['model']}) at "
          f"{speed:.4g} rad/s ({rpm:.4g} rpm){' (at rest)' if speed == 0.0 else ''}")
    print(f"  {'mode':>4} {'type':<8} {'rad/s':>10} {'Hz':>9} {'per rev':>8}")
    for i, (kind, f) in enumerate(zip(report["mode_types"], report["frequencies_rad_s"]), 1):
        per_rev = f"{f / speed:>8.4f}" if speed > 0.0 else f"{'-':>8}"
        print(f"  {i:>4} {kind:<8} {f:>10.4g} {f / (2 * np.pi):>9.4g} {per_rev}")
    if plot is not None:
        print(f"fan plot written to {plot}")
    return 0
