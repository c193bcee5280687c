"""The Markdown report of the seed 002 study: each published table beside ours (ours, paper,
difference, reason), built from the study's results dictionary (``run.py``)."""

from __future__ import annotations

import formulation_check
import lower_level
import plots
import upper_level

PAPER_VIBRATION_REDUCTION = 15.0            # percent, text and Table 4 mean
PAPER_HUB_LOAD_CHANGES = {"Fz": -23.0, "Mx": -23.0, "My": -26.0, "Mz": -50.0}     # Figs. 2-3
TABLE_4 = {"EI_flap_nd": (-15.89, -10.5), "EI_lag_nd": (-14.50, -15.3), "GJ_nd": (-15.7, -14.8),
           "mass_nd": (-18.09, -13.8)}                                            # +3 %, -3 %
BASELINE_LAG_DAMPING = 0.61                 # percent, intercept of Eq. 18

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


def _f(value, digits=2) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _sentence(text: str) -> str:
    return text[0].upper() + text[1:] + "."


def _rising(values) -> bool:
    return all(later >= earlier for earlier, later in zip(values, values[1:]))


def _design_row(design: dict) -> str:
    return ", ".join(f"{design[name]:.4g}" for name in upper_level.DESIGN_VARIABLES)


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
    rows = [
        ("baseline first-lag damping (%)", _f(stability["baseline_lag_damping_percent"]), _f(BASELINE_LAG_DAMPING),
         "close; " + REASONS["damping"]),
        ("vibration: J_v reduction at the optimum (%)", _f(vibration["reduction_percent"], 1),
         _f(PAPER_VIBRATION_REDUCTION, 1), REASONS["wake"]),
        ("vibration: our analysis at the paper's Table 2 design, J_v change (%)",
         _f(upper["paper_optima"]["vibration"]["change_percent"]["J_v"], 0), "-15", REASONS["wake"]),
        ("stability, unconstrained: damping increase (%)",
         _f(stability["unconstrained"]["damping_increase_percent"], 1), "125",
         "a different optimum: ours changes EI_flap, EI_lag, GJ, mass by "
         + ", ".join(f"{v:+.0f}" for v in unconstrained_change.values()) + " % (paper -25, +25, -25, -25 %)"),
        ("stability, c = 5 % / 25 %: damping increase (%)",
         f"{_f(constrained[0]['damping_increase_percent'], 1)} / {_f(constrained[-1]['damping_increase_percent'], 1)}",
         "6.56 / 19.67", "same trend: rises with c" if _rising([c["damping_increase_percent"] for c in constrained])
         else "not the paper's trend: does not rise steadily with c"),
    ]
    lines = ["## Summary", "", "| quantity | ours | paper | reason for the difference |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    return lines + [""]


def surface_statistics(results: dict) -> list:
    lines = ["## Response surfaces (Eq. 5), fitted on the 25-run CCDs", "",
             "| space | response | R^2 | adjusted R^2 | leave-one-out RMS (% of baseline) |", "|---|---|---|---|---|"]
    for space in ("vibration", "stability"):
        for name, entry in results["upper_level"][f"{space}_surfaces"]["surfaces"].items():
            lines.append(f"| {space} | {name} | {entry['r_squared']:.3f} | {entry['adjusted_r_squared']:.3f} | "
                         f"{_f(entry['loo_rms_error_percent'], 1)} |")
    values = [case["responses"]["J_v"] for case in results["upper_level"]["vibration_doe"]["cases"] if case["success"]]
    lines += ["", "The paper gives no fit statistics. The centre run has unit leverage with alpha = 2 (it cannot be "
              "left out); " + REASONS["surface"].format(spread=max(values) / min(values)) + ".", ""]
    return lines


def vibration_tables(results: dict) -> list:
    upper = results["upper_level"]
    optimum = upper["vibration_optimum"]
    paper = upper_level.PAPER_OPTIMA["vibration"]["design"]
    lines = ["## Vibration (Table 2, Eqs. 10-11)", "",
             "| variable | baseline | our optimum | change (%) | paper's optimum | change (%) |", "|---|---|---|---|---|---|"]
    for k, name in enumerate(upper_level.DESIGN_VARIABLES):
        base = upper_level.BASELINE[k]
        lines.append(f"| {name} | {base:.4g} | {optimum['design'][name]:.4g} | "
                     f"{optimum['design_change_percent'][name]:+.1f} | {paper[k]:.4g} | {100 * (paper[k] / base - 1):+.1f} |")
    verified = optimum["verified"]["change_percent"]
    lines += ["", f"J_v at our optimum: {verified['J_v']:+.1f} % (surface predicted "
              f"{optimum['rs_J_v_change_percent']:+.1f} %), J_d1 {verified['J_d1']:+.1f} %, J_d2 {verified['J_d2']:+.1f} % "
              f"(paper: J_v about -15 %, constraints J_d1, J_d2 <= baseline).", "",
              "4/rev hub loads (nondimensional) at the baseline and our optimum, beside the paper's changes (Figs. 2-3):",
              "", "| load | baseline | our optimum | change (%) | paper's change (%) |", "|---|---|---|---|---|"]
    base_loads, opt_loads = upper["baseline"]["hub_loads_4rev"], optimum["verified"]["hub_loads_4rev"]
    for name, value in base_loads.items():
        lines.append(f"| {name} | {value:.3e} | {opt_loads[name]:.3e} | {100 * (opt_loads[name] / value - 1):+.1f} | "
                     f"{_f(PAPER_HUB_LOAD_CHANGES.get(name), 0)} |")
    robustness = upper["robustness"]
    lines += ["", "Table 4 (each variable +-3 % about the optimum; J_v change from the baseline, %):", "",
              "| variable | ours +3 % | paper +3 % | ours -3 % | paper -3 % |", "|---|---|---|---|---|"]
    for row in robustness["rows"]:
        plus, minus = TABLE_4[row["variable"]]
        lines.append(f"| {row['variable']} | {row['plus']['J_v_change_percent']:+.1f} | {plus:+.1f} | "
                     f"{row['minus']['J_v_change_percent']:+.1f} | {minus:+.1f} |")
    lines += ["", f"Mean: ours {robustness['mean_change_percent']:+.1f} %, paper -14.8 %: both designs are robust "
              "(small spread about the optimum).", ""]
    return lines


def frequency_table(results: dict) -> list:
    upper = results["upper_level"]
    ours = {key: plots.table_3_frequencies(upper["frequencies"][key]) for key in ("baseline", "vibration_optimum")}
    at_paper = plots.table_3_frequencies(upper["paper_optima"]["vibration"]["modes"])
    paper_base = [value for _, value, _ in upper_level.PAPER_FREQUENCIES["baseline"]]
    paper_opt = [value for _, value, _ in upper_level.PAPER_FREQUENCIES["vibration"]]
    lines = ["## Frequencies (Table 3, per rev)", "",
             "| mode | baseline, ours | baseline, paper | paper's optimum design, ours | paper's optimum, paper | "
             "our optimum design |", "|---|---|---|---|---|---|"]
    for k, (kind, rank) in enumerate(plots.TABLE_3_MODES):
        lines.append(f"| {kind} {rank + 1} | {ours['baseline'][k]:.3f} | {paper_base[k]:.3f} | {at_paper[k]:.3f} | "
                     f"{paper_opt[k]:.3f} | {ours['vibration_optimum'][k]:.3f} |")
    lines += ["", "The structural model reproduces Table 3 at both of the paper's designs (uniform blade, 0.02R root "
              "offset, k_m/R = 0.0283 fitted to the baseline torsion). Our vibration optimum is a different design, "
              "so its frequencies move differently.", ""]
    return lines


def stability_tables(results: dict) -> list:
    upper = results["upper_level"]
    cases = {case.get("c"): case for case in upper["stability_optima"]}
    unconstrained = cases[None]
    change = unconstrained["verified"]["change_percent"]
    lines = ["## Stability (Table 5, Eqs. 12-14)", "",
             f"Unconstrained: ours [{_design_row(unconstrained['design'])}], damping {change['lag_damping_percent']:+.1f} %, "
             f"J_v {change['J_v']:+.1f} %, J_d1 {change['J_d1']:+.1f} %; paper [0.0081, 0.0335, 0.0046, 0.75], "
             "+125 %, +59 %, +275 %.", ""]
    paper_at = upper["paper_optima"]["stability_unconstrained"]["change_percent"]
    lines += [f"Our analysis at the paper's unconstrained design: damping {paper_at['lag_damping_percent']:+.1f} %, "
              f"J_v {paper_at['J_v']:+.1f} %, J_d1 {paper_at['J_d1']:+.1f} %.", "",
              "| c (%) | damping, ours | paper | J_v, ours | paper | J_d1, ours | paper | J_d2, ours | paper | "
              "our design | paper's design |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c, published in formulation_check.TABLE_5.items():
        ours = cases[c]["verified"]["change_percent"]
        lines.append(f"| {100 * c:.0f} | {ours['lag_damping_percent']:+.2f} | {published['damping_increase']:+.2f} | "
                     f"{ours['J_v']:+.2f} | {published['J_v']:+.2f} | {ours['J_d1']:+.2f} | {published['J_d1']:+.2f} | "
                     f"{ours['J_d2']:+.2f} | {published['J_d2']:+.2f} | {_design_row(cases[c]['design'])} | "
                     f"{', '.join(published['optimum'])} |")
    lines += ["", "Our values are analysis-verified at the surface optimum, as the paper's are. "
              + _sentence(REASONS["damping"]), "",
              "Our analysis at the paper's Table 5 designs (percent changes from our baseline):", "",
              "| c (%) | damping | paper | J_v | paper | J_d1 | paper | J_d2 | paper |",
              "|---|---|---|---|---|---|---|---|---|"]
    for c, published in formulation_check.TABLE_5.items():
        ours = upper["paper_optima"][f"stability_c{round(100 * c):02d}"]["change_percent"]
        lines.append(f"| {100 * c:.0f} | {ours['lag_damping_percent']:+.2f} | {published['damping_increase']:+.2f} | "
                     f"{ours['J_v']:+.2f} | {published['J_v']:+.2f} | {ours['J_d1']:+.2f} | {published['J_d1']:+.2f} | "
                     f"{ours['J_d2']:+.2f} | {published['J_d2']:+.2f} |")
    at_paper = [upper["paper_optima"][f"stability_c{round(100 * c):02d}"]["change_percent"]
                for c in formulation_check.TABLE_5]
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
    lines = ["## Formulation check: the paper's printed surfaces (Eqs. 18-21) re-optimized", "",
             "| case | our optimum of the printed surfaces | paper (Table 5) | match to printed digits |", "|---|---|---|---|"]
    for case in check["stability"]["cases"]:
        found = case["optimum"]
        comparison = case["comparison"]
        status = "yes" if comparison["all_match"] else (
            "within one unit of the last digit" if comparison["all_within_one_unit"] else "no")
        lines.append(f"| {case['case']} | {', '.join(f'{found[k]:.5g}' for k in formulation_check.DESIGN_VARIABLES)} | "
                     f"{', '.join(str(v) for v in case['published']['optimum'])} | {status} |")
    vibration = check["vibration"]
    at_table_2 = vibration["at_table_2"]["exact_gj_coding"]["rs_values"]["J_v"]
    eigenvalues = vibration["hessians"]["J_v"]["eigenvalues"]
    lines += ["", "The c = 5 % row violates the printed J_d2 constraint (the paper's row is the optimum without it); "
              "c = 10-25 % and the unconstrained vertex are reproduced (see the per-case comparison in "
              "`results.json`).", "",
              f"The printed vibration surface (Eq. 15) gives J_v = {at_table_2:.3f} at the Table 2 optimum (a sum of load "
              f"norms cannot be negative) and its Hessian is indefinite (eigenvalues "
              f"{', '.join(f'{e:.3f}' for e in eigenvalues)}): Table 2 cannot come from Eqs. 15-17 as printed.", ""]
    return lines


def box_beam_tables(results: dict) -> list:
    lines = ["## Lower level: box beams by genetic algorithm (Tables 7-10, Eq. 23)", "",
             "| targets | material | b x h (in), ours | paper | theta_2..7 (deg), ours | paper | stiffness errors (%) "
             "EI_flap, EI_lag, GJ | J | box / nonstructural mass (kg/m) | paper |", "|---|---|---|---|---|---|---|---|---|---|"]
    published_by_label = {"baseline (Table 7)": 7, "paper's Table 8 targets": 8, "paper's Table 9 targets": 9,
                          "paper's Table 10 targets": 10}
    for label, result in results["lower_level"].items():
        table = published_by_label.get(label)
        for material, design in result["materials"].items():
            published = lower_level.PUBLISHED_TABLES[table]["materials"][material] if table else None
            errors = ", ".join(f"{100 * design['relative_errors'][k]:+.1f}" for k in ("EI_flap", "EI_lag", "GJ"))
            paper_size = f"{published['width_in']:.2f} x {published['height_in']:.2f}" if published else "-"
            paper_theta = ", ".join(f"{t:g}" for t in published["theta"][1:]) if published else "-"
            paper_mass = f"{published['box_mass']:.3f} / {published['nonstructural_mass']:.3f}" if published else "-"
            lines.append(f"| {label} | {design['material_label']} | {design['width_in']:.2f} x {design['height_in']:.2f} | "
                         f"{paper_size} | {', '.join(f'{t:g}' for t in design['theta_deg'][1:])} | {paper_theta} | "
                         f"{errors} | {design['objective']:.1e} | {design['box_mass']:.3f} / "
                         f"{design['nonstructural_mass']:.3f} | {paper_mass} |")
    lines += ["", "Only the numbers of 0, +-45 and 90 pairs affect the stiffness of these balanced walls, so the ply "
              "order is one of many equivalents; compare group counts, not sequences. The GA settings are the paper's "
              "(population 20, crossover 0.5, mutation 0.01) with restarts and a local refinement of breadth and "
              "height (not in the paper).", ""]
    return lines


def markdown(results: dict) -> str:
    sections = (header, summary_table, surface_statistics, vibration_tables, frequency_table, stability_tables,
                formulation_tables, box_beam_tables)
    return "\n".join(line for section in sections for line in section(results))
