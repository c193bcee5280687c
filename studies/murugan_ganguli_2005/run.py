"""Two-level composite rotor design of Murugan & Ganguli (J. Aircraft 42(4), 2005), end to end:
the upper level, the formulation check, the lower level, the report, the plots and the N2
diagram (README.md). ``mdo-rotor study run murugan2005 [--quick] [--out DIR]`` or ``python -m
studies.murugan_ganguli_2005.run``; writes ``results.json``, ``report.md``, the figures, ``n2.html``
and the recorded designs of experiments (``*_doe.sql``) to ``DIR`` (default ``murugan2005_out/``)."""

from __future__ import annotations

import warnings

from mdo_rotor.api import Timings, study_arguments, study_output, write_n2

from . import DEFAULT_OUT, formulation_check, lower_level, plots, report, upper_level
from .paper import BASELINE, BOX_BEAM_TABLES, DESIGN_VARIABLES, NAMES

OPTIMUM_TARGETS = "our vibration optimum"        # the box beams of results.json's box_beams


def box_beam_targets(upper: dict, quick: bool) -> dict:
    """The stiffness and mass targets of the lower level (nondimensional, Table 1 units): the
    baseline (Table 7), our own upper-level optima, and (full run) the paper's of Tables 8-10."""
    stability = {case.get("c"): case for case in upper["stability_optima"]}
    designs = {OPTIMUM_TARGETS: upper["vibration_optimum"], "our unconstrained stability optimum": stability[None],
               "our stability optimum, c = 5 %": stability[0.05]}
    targets = {"baseline (Table 7)": BASELINE,
               **{label: tuple(float(case["design"][name]) for name in DESIGN_VARIABLES)
                  for label, case in designs.items()}}
    for table in () if quick else (8, 9, 10):
        targets[f"paper's Table {table} targets"] = tuple(BOX_BEAM_TABLES[table]["target"][NAMES[name]]
                                                           for name in DESIGN_VARIABLES)
    return targets


def _short_names(design: dict) -> dict:
    return {NAMES[name]: value for name, value in design.items()}


def summary(upper: dict, lower: dict) -> dict:
    """The headline numbers (the keys the study promises in results.json)."""
    baseline, vibration = upper["baseline"], upper["vibration_optimum"]
    stability = {case.get("c"): case for case in upper["stability_optima"]}
    damping = {c: case["verified"]["change_percent"]["lag_damping_percent"] for c, case in stability.items()}
    modes = upper["frequencies"]
    return {
        "vibration": {"baseline_Jv": baseline["responses"]["J_v"],
                      "optimum_Jv": vibration["verified"]["responses"]["J_v"],
                      "reduction_percent": -vibration["verified"]["change_percent"]["J_v"],
                      "optimum_design": _short_names(vibration["design"]),
                      "response_surface_prediction_percent": vibration["rs_J_v_change_percent"]},
        "stability": {
            "baseline_lag_damping_percent": baseline["responses"]["lag_damping_percent"],
            "unconstrained": {"damping_increase_percent": damping[None],
                              "design": _short_names(stability[None]["design"]),
                              "change_percent": stability[None]["verified"]["change_percent"]},
            "constrained": [{"c_percent": round(100 * c, 6), "damping_increase_percent": damping[c],
                             "change_percent": case["verified"]["change_percent"],
                             "design": _short_names(case["design"])}
                            for c, case in sorted((c, s) for c, s in stability.items() if c is not None)]},
        "frequencies": {"baseline": [m["frequency_per_rev"] for m in modes["baseline"]],
                        "optimum": [m["frequency_per_rev"] for m in modes["vibration_optimum"]],
                        "mode_types": [m["type"] for m in modes["baseline"]]},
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
    args = study_arguments(argv, __doc__.splitlines()[0], DEFAULT_OUT,
                           "coarser rotor model and shorter GA (under a minute)")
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
        output.complete(results, report=text)
    print(text)
    return results


if __name__ == "__main__":
    main()
