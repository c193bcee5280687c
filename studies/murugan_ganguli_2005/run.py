"""Two-level composite rotor design of Murugan & Ganguli (J. Aircraft 42(4), 2005), end to end:
the upper level, the formulation check, the lower level, the report, the plots and the N2
diagram (README.md). ``mdo-rotor study run murugan2005 [--quick] [--out DIR]`` or ``python -m
studies.murugan_ganguli_2005.run``; writes ``results.json``, ``report.md``, the figures, ``n2.html``
and the recorded designs of experiments (``*_doe.sql``) to ``DIR`` (default ``murugan2005_out/``)."""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

from mdo_rotor.api import Timings, study_output, write_n2

from . import DEFAULT_OUT, formulation_check, lower_level, plots, report, upper_level
from .paper import BASELINE, BOX_BEAM_TABLES, DESIGN_VARIABLES, NAMES

OPTIMUM_TARGETS = "our vibration optimum"        # the box beams of results.json's box_beams


def nondimensional_targets(design: dict) -> tuple:
    """(EI_flap, EI_lag, GJ, mass) of an upper-level design (nondimensional, Table 1 units)."""
    return tuple(float(design[name]) for name in DESIGN_VARIABLES)


def box_beam_targets(upper: dict, quick: bool) -> dict:
    """The stiffness and mass targets of the lower level: the baseline (Table 7), our own
    upper-level optima, and (full run) the paper's optima of Tables 8-10."""
    targets = {"baseline (Table 7)": BASELINE,
               OPTIMUM_TARGETS: nondimensional_targets(upper["vibration_optimum"]["design"])}
    stability = {case.get("c"): case for case in upper["stability_optima"]}
    targets["our unconstrained stability optimum"] = nondimensional_targets(stability[None]["design"])
    targets["our stability optimum, c = 5 %"] = nondimensional_targets(stability[0.05]["design"])
    if not quick:
        for table in (8, 9, 10):
            published = BOX_BEAM_TABLES[table]
            targets[f"paper's Table {table} targets"] = tuple(published["target"][k] for k in
                                                               ("EI_flap", "EI_lag", "GJ", "mass"))
    return targets


def summary(upper: dict, lower: dict) -> dict:
    """The headline numbers (the keys the study promises in results.json)."""
    baseline, vibration = upper["baseline"], upper["vibration_optimum"]
    stability = {case.get("c"): case for case in upper["stability_optima"]}
    return {
        "vibration": {
            "baseline_Jv": baseline["responses"]["J_v"],
            "optimum_Jv": vibration["verified"]["responses"]["J_v"],
            "reduction_percent": -vibration["verified"]["change_percent"]["J_v"],
            "optimum_design": {NAMES[k]: v for k, v in vibration["design"].items()},
            "response_surface_prediction_percent": vibration["rs_J_v_change_percent"],
        },
        "stability": {
            "baseline_lag_damping_percent": baseline["responses"]["lag_damping_percent"],
            "unconstrained": {
                "damping_increase_percent": stability[None]["verified"]["change_percent"]["lag_damping_percent"],
                "design": {NAMES[k]: v for k, v in stability[None]["design"].items()},
                "change_percent": stability[None]["verified"]["change_percent"]},
            "constrained": [{"c_percent": round(100 * c, 6),
                             "damping_increase_percent": case["verified"]["change_percent"]["lag_damping_percent"],
                             "change_percent": case["verified"]["change_percent"],
                             "design": {NAMES[k]: v for k, v in case["design"].items()}}
                            for c, case in sorted((c, s) for c, s in stability.items() if c is not None)],
        },
        "frequencies": {"baseline": [m["frequency_per_rev"] for m in upper["frequencies"]["baseline"]],
                        "optimum": [m["frequency_per_rev"] for m in upper["frequencies"]["vibration_optimum"]],
                        "mode_types": [m["type"] for m in upper["frequencies"]["baseline"]]},
        "box_beams": _box_beam_summary(lower[OPTIMUM_TARGETS]),
        "box_beams_by_target": {label: _box_beam_summary(result) for label, result in lower.items()},
    }


def _box_beam_summary(result: dict) -> dict:
    """Per material: outer width and height (m, and in), ply angles and counts, stiffness errors."""
    keys = ("width_in", "height_in", "theta_deg", "ply_counts", "group_counts", "relative_errors", "objective",
            "box_mass", "nonstructural_mass")
    return {material: {"width": design["width_m"], "height": design["height_m"], **{k: design[k] for k in keys}}
            for material, design in result["materials"].items()}


def main(argv=None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="coarser rotor model and shorter GA (under a minute)")
    parser.add_argument("--out", type=Path, default=Path(DEFAULT_OUT), help="output folder (default murugan2005_out/)")
    args = parser.parse_args(argv)
    warnings.filterwarnings("ignore", message="The following groups have a nonlinear solver")
    out = args.out
    with study_output(out) as output:
        seconds = Timings()
        upper = output.partial["upper_level"] = seconds.measure(
            "upper level", upper_level.run_upper_level, out, quick=args.quick)
        check = output.partial["formulation_check"] = seconds.measure(
            "formulation check", formulation_check.run_formulation_check, num_starts=5 if args.quick else 20)
        with seconds.timing("lower level"):
            lower = {label: lower_level.design_box_beams(targets, quick=args.quick)
                     for label, targets in box_beam_targets(upper, args.quick).items()}
        with seconds.timing("plots and N2"):
            figures = plots.make_plots(upper, lower, out)
            write_n2(upper_level.analysis_problem(quick=args.quick), out / "n2.html",
                     title="Murugan & Ganguli (2005): the upper-level analysis")
        seconds.total()
        results = {"quick": args.quick, **summary(upper, lower), "upper_level": upper, "formulation_check": check,
                   "lower_level": lower, "figures": figures, "seconds": seconds}
        text = report.markdown(results)
        (out / "report.md").write_text(text)
        output.complete(results)
    print(text)
    return results


if __name__ == "__main__":
    main()
