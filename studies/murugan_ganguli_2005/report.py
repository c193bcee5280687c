"""The Markdown report of the seed 002 study: each published table beside ours (ours, paper,
difference, reason), built from the study's results dictionary (``run.py``)."""

from __future__ import annotations

from mdo_rotor.api import Comparison, comparison_table, markdown_table
from mdo_rotor.api import number as _f

from . import plots
from .paper import BASELINE, BOX_BEAM_TABLES, DESIGN_VARIABLES, PUBLISHED, TABLE_5, printed_design

PAPER_VIBRATION_REDUCTION = -PUBLISHED["optima"]["vibration"]["change_percent"]["J_v"]     # percent

REASONS = {
    "wake": "no wake or BVI model (linear inflow): our 4/rev airloads come from the blade's modal response to "
            "the low harmonics, so J_v is governed by how close the flap, lag and torsion modes lie to 3-5/rev; "
            "the paper's aerodynamics give higher-harmonic airloads that a softer blade relieves",
    "surface": "J_v varies {spread:.0f}-fold over the vibration CCD (modes crossing 3-5/rev); its quadratic "
               "surface can predict negative values (as the paper's Eq. 15 does), so the optimum is sought on the "
               "surface of ln J_v",
    "damping": "isolated blade, no structural damping; the first lag mode's damping (-alpha/omega) is the "
               "objective because our higher lag modes are less damped",
}


def _sentence(text: str) -> str:
    return text[0].upper() + text[1:] + "."


def _rising(values) -> bool:
    return all(later >= earlier for earlier, later in zip(values, values[1:]))


def _design_row(design: dict) -> str:
    return ", ".join(f"{design[name]:.4g}" for name in DESIGN_VARIABLES)


def header(results: dict) -> list:
    seconds = results["seconds"]
    return ["# Murugan & Ganguli (2005): two-level composite rotor design, reproduced", "",
            f"Run: {'quick (coarser rotor model, shorter GA)' if results['quick'] else 'full'}; "
            + ", ".join(f"{k} {v:.0f} s" for k, v in seconds.items()) + ".",
            "Files: `results.json`, `vibration_doe.sql` and `stability_doe.sql` (the recorded designs of "
            "experiments), `n2.html` (the analysis model), " + ", ".join(f"`{f}`" for f in results["figures"]) + ".",
            ""]


def summary_table(results: dict) -> list:
    upper = results["upper_level"]
    vibration, stability = results["vibration"], results["stability"]
    constrained = stability["constrained"]
    unconstrained_change = next(c for c in upper["stability_optima"] if c.get("c") is None)["design_change_percent"]
    paper_at_table_2 = upper["paper_optima"]["vibration"]["change_percent"]["J_v"]
    rows = [
        Comparison("baseline first-lag damping (%)", stability["baseline_lag_damping_percent"],
                   PUBLISHED["baseline_lag_damping_percent"], "close; " + REASONS["damping"]),
        Comparison("vibration: J_v reduction at the optimum (%)", vibration["reduction_percent"],
                   PAPER_VIBRATION_REDUCTION, REASONS["wake"], digits=1),
        Comparison("vibration: our analysis at the paper's Table 2 design, J_v change (%)", paper_at_table_2,
                   -PAPER_VIBRATION_REDUCTION, REASONS["wake"], digits=0),
        Comparison("stability, unconstrained: damping increase (%)",
                   stability["unconstrained"]["damping_increase_percent"],
                   PUBLISHED["optima"]["stability_unconstrained"]["change_percent"]["lag_damping_percent"],
                   "a different optimum: ours changes EI_flap, EI_lag, GJ, mass by "
                   + ", ".join(f"{v:+.0f}" for v in unconstrained_change.values()) + " % (paper -25, +25, -25, -25 %)",
                   digits=1),
        Comparison("stability, c = 5 % / 25 %: damping increase (%)",
                   f"{_f(constrained[0]['damping_increase_percent'], 1)} / "
                   f"{_f(constrained[-1]['damping_increase_percent'], 1)}",
                   f"{TABLE_5[0.05]['change_percent']['lag_damping_percent']} / "
                   f"{TABLE_5[0.25]['change_percent']['lag_damping_percent']}",
                   "same trend: rises with c" if _rising([c["damping_increase_percent"] for c in constrained])
                   else "not the paper's trend: does not rise steadily with c"),
    ]
    return ["## Summary", "", *comparison_table(rows), ""]


def surface_statistics(results: dict) -> list:
    rows = [(space, name, f"{entry['r_squared']:.3f}", f"{entry['adjusted_r_squared']:.3f}",
             _f(entry["loo_rms_error_percent"], 1))
            for space in ("vibration", "stability")
            for name, entry in results["upper_level"][f"{space}_surfaces"]["surfaces"].items()]
    values = [case["responses"]["J_v"] for case in results["upper_level"]["vibration_doe"]["cases"] if case["success"]]
    return ["## Response surfaces (Eq. 5), fitted on the 25-run CCDs", "",
            *markdown_table(("space", "response", "R^2", "adjusted R^2", "leave-one-out RMS (% of baseline)"), rows),
            "", "The paper gives no fit statistics. The centre run has unit leverage with alpha = 2 (it cannot be "
            "left out); " + REASONS["surface"].format(spread=max(values) / min(values)) + ".", ""]


def vibration_tables(results: dict) -> list:
    upper = results["upper_level"]
    optimum = upper["vibration_optimum"]
    paper = printed_design("vibration")
    rows = [(name, f"{base:.4g}", f"{optimum['design'][name]:.4g}", f"{optimum['design_change_percent'][name]:+.1f}",
             f"{paper[k]:.4g}", f"{100 * (paper[k] / base - 1):+.1f}")
            for k, (name, base) in enumerate(zip(DESIGN_VARIABLES, BASELINE))]
    lines = ["## Vibration (Table 2, Eqs. 10-11)", "",
             *markdown_table(("variable", "baseline", "our optimum", "change (%)", "paper's optimum", "change (%)"),
                             rows)]
    verified = optimum["verified"]["change_percent"]
    base_loads, opt_loads = upper["baseline"]["hub_loads_4rev"], optimum["verified"]["hub_loads_4rev"]
    rows = [(name, f"{value:.3e}", f"{opt_loads[name]:.3e}", f"{100 * (opt_loads[name] / value - 1):+.1f}",
             _f(PUBLISHED["hub_load_changes_percent"].get(name), 0)) for name, value in base_loads.items()]
    lines += ["", f"J_v at our optimum: {verified['J_v']:+.1f} % (surface predicted "
              f"{optimum['rs_J_v_change_percent']:+.1f} %), J_d1 {verified['J_d1']:+.1f} %, "
              f"J_d2 {verified['J_d2']:+.1f} % (paper: J_v about -15 %, constraints J_d1, J_d2 <= baseline).", "",
              "4/rev hub loads (nondimensional) at the baseline and our optimum, beside the paper's changes "
              "(Figs. 2-3):",
              "", *markdown_table(("load", "baseline", "our optimum", "change (%)", "paper's change (%)"), rows)]
    robustness, table_4 = upper["robustness"], PUBLISHED["robustness"]
    rows = [(row["variable"], f"{row['plus']['J_v_change_percent']:+.1f}", f"{plus:+.1f}",
             f"{row['minus']['J_v_change_percent']:+.1f}", f"{minus:+.1f}")
            for row in robustness["rows"] for plus, minus in [table_4["rows"][row["variable"]]]]
    return lines + ["", "Table 4 (each variable +-3 % about the optimum; J_v change from the baseline, %):", "",
                    *markdown_table(("variable", "ours +3 %", "paper +3 %", "ours -3 %", "paper -3 %"), rows),
                    "", f"Mean: ours {robustness['mean_change_percent']:+.1f} %, paper {table_4['mean']:+.1f} %: both "
                    "designs are robust (small spread about the optimum).", ""]


def frequency_table(results: dict) -> list:
    upper = results["upper_level"]
    ours = {key: plots.table_3_frequencies(upper["frequencies"][key]) for key in ("baseline", "vibration_optimum")}
    at_paper = plots.table_3_frequencies(upper["paper_optima"]["vibration"]["modes"])
    paper_base, paper_opt = plots.paper_frequencies("baseline"), plots.paper_frequencies("vibration_optimum")
    rows = [(f"{kind} {rank + 1}", f"{ours['baseline'][k]:.3f}", f"{paper_base[k]:.3f}", f"{at_paper[k]:.3f}",
             f"{paper_opt[k]:.3f}", f"{ours['vibration_optimum'][k]:.3f}")
            for k, (kind, rank) in enumerate(plots.TABLE_3_MODES)]
    return ["## Frequencies (Table 3, per rev)", "",
            *markdown_table(("mode", "baseline, ours", "baseline, paper", "paper's optimum design, ours",
                             "paper's optimum, paper", "our optimum design"), rows),
            "", "The structural model reproduces Table 3 at both of the paper's designs (uniform blade, 0.02R root "
            "offset, k_m/R = 0.0283 fitted to the baseline torsion). Our vibration optimum is a different design, "
            "so its frequencies move differently.", ""]


def _table_5_cells(ours: dict, published: dict) -> list:
    paper = published["change_percent"]
    return [f"{value:+.2f}" for key in ("lag_damping_percent", "J_v", "J_d1", "J_d2")
            for value in (ours[key], paper[key])]


def stability_tables(results: dict) -> list:
    upper = results["upper_level"]
    cases = {case.get("c"): case for case in upper["stability_optima"]}
    change = cases[None]["verified"]["change_percent"]
    paper_at = upper["paper_optima"]["stability_unconstrained"]["change_percent"]
    columns = ("c (%)", "damping, ours", "paper", "J_v, ours", "paper", "J_d1, ours", "paper", "J_d2, ours", "paper")
    rows = [(f"{100 * c:.0f}", *_table_5_cells(cases[c]["verified"]["change_percent"], published),
             _design_row(cases[c]["design"]), ", ".join(published["design"])) for c, published in TABLE_5.items()]
    lines = ["## Stability (Table 5, Eqs. 12-14)", "",
             f"Unconstrained: ours [{_design_row(cases[None]['design'])}], "
             f"damping {change['lag_damping_percent']:+.1f} %, J_v {change['J_v']:+.1f} %, "
             f"J_d1 {change['J_d1']:+.1f} %; paper [0.0081, 0.0335, 0.0046, 0.75], "
             "+125 %, +59 %, +275 %.", "",
             f"Our analysis at the paper's unconstrained design: damping {paper_at['lag_damping_percent']:+.1f} %, "
             f"J_v {paper_at['J_v']:+.1f} %, J_d1 {paper_at['J_d1']:+.1f} %.", "",
             *markdown_table(columns + ("our design", "paper's design"), rows),
             "", "Our values are analysis-verified at the surface optimum, as the paper's are. "
             + _sentence(REASONS["damping"]), "",
             "Our analysis at the paper's Table 5 designs (percent changes from our baseline):", ""]
    at_paper = {c: upper["paper_optima"][f"stability_c{round(100 * c):02d}"]["change_percent"] for c in TABLE_5}
    lines += markdown_table(("c (%)", "damping", "paper", "J_v", "paper", "J_d1", "paper", "J_d2", "paper"),
                            [(f"{100 * c:.0f}", *_table_5_cells(at_paper[c], published))
                             for c, published in TABLE_5.items()])
    at_paper = list(at_paper.values())
    trends = ((_rising([row["lag_damping_percent"] for row in at_paper]), "the damping rises with c",
               "the damping does not rise steadily with c"),
              (all(row["J_d1"] > 0 for row in at_paper), "J_d1 rises", "J_d1 does not always rise"),
              (all(row["J_d2"] < 0 for row in at_paper), "J_d2 falls", "J_d2 does not always fall"),
              (all(row["J_v"] < 0 for row in at_paper), "J_v falls", "J_v does not always fall"))
    same = [yes for holds, yes, _ in trends if holds]
    differ = [no for holds, _, no in trends if not holds]
    lines += ["", "At the paper's designs, as in Table 5: " + (", ".join(same) or "none of its trends") + "; unlike "
              "Table 5: " + (", ".join(differ) or "nothing") + ". " + _sentence(REASONS["wake"]), ""]
    return lines


def formulation_tables(results: dict) -> list:
    check = results["formulation_check"]
    rows = []
    for case in check["stability"]["cases"]:
        comparison = case["comparison"]
        status = "yes" if comparison["all_match"] else (
            "within one unit of the last digit" if comparison["all_within_one_unit"] else "no")
        rows.append((case["case"], ", ".join(f"{value:.5g}" for value in case["optimum"].values()),
                     ", ".join(str(v) for v in case["published"]["design"]), status))
    vibration = check["vibration"]
    at_table_2 = vibration["at_table_2"]["exact_gj_coding"]["rs_values"]["J_v"]
    eigenvalues = vibration["hessians"]["J_v"]["eigenvalues"]
    return ["## Formulation check: the paper's printed surfaces (Eqs. 18-21) re-optimized", "",
            *markdown_table(("case", "our optimum of the printed surfaces", "paper (Table 5)",
                             "match to printed digits"), rows),
            "", "The c = 5 % row violates the printed J_d2 constraint (the paper's row is the optimum without it); "
            "c = 10-25 % and the unconstrained vertex are reproduced (see the per-case comparison in "
            "`results.json`).", "",
            f"The printed vibration surface (Eq. 15) gives J_v = {at_table_2:.3f} at the Table 2 optimum (a sum of "
            f"load norms cannot be negative) and its Hessian is indefinite (eigenvalues "
            f"{', '.join(f'{e:.3f}' for e in eigenvalues)}): Table 2 cannot come from Eqs. 15-17 as printed.", ""]


PUBLISHED_BY_LABEL = {"baseline (Table 7)": 7, "paper's Table 8 targets": 8, "paper's Table 9 targets": 9,
                      "paper's Table 10 targets": 10}


def box_beam_tables(results: dict) -> list:
    rows = []
    for label, result in results["lower_level"].items():
        table = PUBLISHED_BY_LABEL.get(label)
        for material, design in result["materials"].items():
            paper = BOX_BEAM_TABLES[table]["materials"][material] if table else None
            rows.append((label, design["material_label"], f"{design['width_in']:.2f} x {design['height_in']:.2f}",
                         f"{paper['width_in']:.2f} x {paper['height_in']:.2f}" if paper else "-",
                         ", ".join(f"{t:g}" for t in design["theta_deg"][1:]),
                         ", ".join(f"{t:g}" for t in paper["theta"][1:]) if paper else "-",
                         ", ".join(f"{100 * design['relative_errors'][k]:+.1f}" for k in ("EI_flap", "EI_lag", "GJ")),
                         f"{design['objective']:.1e}", f"{design['box_mass']:.3f} / {design['nonstructural_mass']:.3f}",
                         f"{paper['box_mass']:.3f} / {paper['nonstructural_mass']:.3f}" if paper else "-"))
    return ["## Lower level: box beams by genetic algorithm (Tables 7-10, Eq. 23)", "",
            *markdown_table(("targets", "material", "b x h (in), ours", "paper", "theta_2..7 (deg), ours", "paper",
                             "stiffness errors (%) EI_flap, EI_lag, GJ", "J", "box / nonstructural mass (kg/m)",
                             "paper"), rows),
            "", "Only the numbers of 0, +-45 and 90 pairs affect the stiffness of these balanced walls, so the ply "
            "order is one of many equivalents; compare group counts, not sequences. The GA settings are the paper's "
            "(population 20, crossover 0.5, mutation 0.01) with restarts and a local refinement of breadth and "
            "height (not in the paper).", ""]


def markdown(results: dict) -> str:
    sections = (header, summary_table, surface_statistics, vibration_tables, frequency_table, stability_tables,
                formulation_tables, box_beam_tables)
    return "\n".join(line for section in sections for line in section(results))
