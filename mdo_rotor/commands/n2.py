"""``mdo-rotor n2 ROTOR_OR_VEHICLE``: the N2 diagram of the analysis ``trim`` (or, with
``--stability``, ``stability``) runs, as a self-contained HTML page, with every design input
(planform, element properties, controls) visible."""

from __future__ import annotations

from pathlib import Path

import openmdao.api as om

from ..models.trimmed_rotor import TrimmedRotorGroup
from ..models.trimmed_vehicle import TrimmedVehicleGroup
from ..specs import DefinitionError, VehicleSpec, load
from ..study.figures import write_n2
from .options import flag_error, output_file, whole
from .output import print_json
from .trim import MAX_ELEMENTS, MAX_MODES


def register(verbs) -> None:
    parser = verbs.add_parser("n2", help="write the N2 diagram (HTML) of the trimmed analysis of a rotor or vehicle")
    parser.add_argument("rotor", metavar="ROTOR_OR_VEHICLE", help="rotor or vehicle YAML file or built-in name")
    parser.add_argument("--stability", action="store_true",
                        help="the stability analysis (Floquet, attached-flow lag states) as well")
    parser.add_argument("--modes", type=whole(1, MAX_MODES), default=10, metavar="K",
                        help=f"elastic modes (default 10, at most {MAX_MODES})")
    parser.add_argument("--elements", type=whole(1, MAX_ELEMENTS), default=10, metavar="N",
                        help=f"beam elements (default 10, at most {MAX_ELEMENTS})")
    parser.add_argument("--out", metavar="FILE", default=None, help="HTML file to write (default: NAME_n2.html here)")
    parser.add_argument("--json", action="store_true", help="print one JSON object: the file and the model's size")
    parser.set_defaults(run=run)


def run(args) -> int:
    spec = load(args.rotor)
    if spec.kind not in ("rotor", "vehicle"):
        raise DefinitionError(spec.source or spec.name, "kind", f"takes a rotor or a vehicle, not a {spec.kind}")
    out = output_file("--out", args.out or f"{spec.name}_n2.html")
    if out.suffix.lower() not in (".html", ".htm"):
        raise flag_error("--out", f"'{out}': the N2 diagram is an HTML page; give a .html file")
    options = dict(num_modes=args.modes, num_elements=args.elements, stability=args.stability,
                   unsteady=args.stability)
    rotor = spec.main_rotor if isinstance(spec, VehicleSpec) else spec
    if rotor.blade is None:
        raise DefinitionError(rotor.source or rotor.name, "blade", "the trimmed analysis needs blade properties")
    group = TrimmedVehicleGroup(vehicle=spec, **options) if isinstance(spec, VehicleSpec) else \
        TrimmedRotorGroup(rotor=rotor, **options)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor" if spec.kind == "rotor" else "vehicle", group, promotes=["*"])
    try:
        problem.setup()
        problem.final_setup()
    except ValueError as error:
        raise DefinitionError(spec.source or spec.name, "blade", str(error)) from None
    try:
        write_n2(problem, out, title=f"mdo-rotor: {spec.name}")
    except OSError as error:
        raise flag_error("--out", f"cannot write '{out}' ({error.strerror or error})") from None
    inputs = problem.model.list_inputs(out_stream=None, prom_name=True, is_indep_var=True)
    design = sorted({meta["prom_name"] for _, meta in inputs})
    systems = [system.pathname for system in problem.model.system_iter(recurse=True)]
    report = {"file": str(Path(out)), "name": spec.name, "stability": args.stability, "systems": systems,
              "independent_inputs": design}
    if args.json:
        print_json(report)
    else:
        print(f"N2 diagram of {spec.name} written to {out} ({len(systems)} systems, "
              f"{len(design)} independent inputs)")
    return 0
