"""The Markdown report of the seed 002 study: each published table beside ours (ours, paper,
difference, reason), built from the study's results dictionary (``run.py``)."""

from __future__ import annotations

from mdo_rotor.api import Comparison, Section, Table, nondecreasing, paired_cells, render_markdown, trend_agreement
from mdo_rotor.api import number as _f

from . import plots
from .paper import BASELINE, BOX_BEAM_TABLES, DESIGN_VARIABLES, PUBLISHED, TABLE_5, printed_design

PAPER_VIBRATION_REDUCTION = -PUBLISHED["optima"]["vibration"]["change_percent"]["J_v"]     # percent
TABLE_5_KEYS = ("lag_damping_percent", "J_v", "J_d1", "J_d2")
TABLE_5_COLUMNS = ("c (%)", "damping, ours", "paper", "J_v, ours", "paper", "J_d1, ours", "paper", "J_d2, ours",
                   "paper")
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


def _design_row(design: dict) -> str:
    return ", ".join(f"{design[name]:.4g}" for name in DESIGN_VARIABLES)


def summary(results: dict) -> Section:
    upper, stability = results["upper_level"], results["stability"]
    constrained = stability["constrained"]
    unconstrained_change = next(c for c in upper["stability_optima"] if c.get("c") is None)["design_change_percent"]
    return Section("Summary", [
        Comparison("baseline first-lag damping (%)", stability["baseline_lag_damping_percent"],
                   PUBLISHED["baseline_lag_damping_percent"], "close; " + REASONS["damping"]),
        Comparison("vibration: J_v reduction at the optimum (%)", results["vibration"]["reduction_percent"],
                   PAPER_VIBRATION_REDUCTION, REASONS["wake"], digits=1),
        Comparison("vibration: our analysis at the paper's Table 2 design, J_v change (%)",
                   upper["paper_optima"]["vibration"]["change_percent"]["J_v"], -PAPER_VIBRATION_REDUCTION,
                   REASONS["wake"], digits=0),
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
                   "same trend: rises with c" if nondecreasing([c["damping_increase_percent"] for c in constrained])
                   else "not the paper's trend: does not rise steadily with c")])


def surface_statistics(results: dict) -> Section:
    rows = [(space, name, f"{entry['r_squared']:.3f}", f"{entry['adjusted_r_squared']:.3f}",
             _f(entry["loo_rms_error_percent"], 1))
            for space in ("vibration", "stability")
            for name, entry in results["upper_level"][f"{space}_surfaces"]["surfaces"].items()]
    values = [case["responses"]["J_v"] for case in results["upper_level"]["vibration_doe"]["cases"] if case["success"]]
    return Section("Response surfaces (Eq. 5), fitted on the 25-run CCDs",
                   Table(("space", "response", "R^2", "adjusted R^2", "leave-one-out RMS (% of baseline)"), rows),
                   "The paper gives no fit statistics. The centre run has unit leverage with alpha = 2 (it cannot be "
                   "left out); " + REASONS["surface"].format(spread=max(values) / min(values)) + ".")


def vibration(results: dict) -> Section:
    upper = results["upper_level"]
    optimum, paper = upper["vibration_optimum"], printed_design("vibration")
    design = [(name, f"{base:.4g}", f"{optimum['design'][name]:.4g}", f"{optimum['design_change_percent'][name]:+.1f}",
               f"{paper[k]:.4g}", f"{100 * (paper[k] / base - 1):+.1f}")
              for k, (name, base) in enumerate(zip(DESIGN_VARIABLES, BASELINE))]
    verified = optimum["verified"]["change_percent"]
    base_loads, opt_loads = upper["baseline"]["hub_loads_4rev"], optimum["verified"]["hub_loads_4rev"]
    loads = [(name, f"{value:.3e}", f"{opt_loads[name]:.3e}", f"{100 * (opt_loads[name] / value - 1):+.1f}",
              _f(PUBLISHED["hub_load_changes_percent"].get(name), 0)) for name, value in base_loads.items()]
    robustness, table_4 = upper["robustness"], PUBLISHED["robustness"]
    perturbed = [(row["variable"], f"{row['plus']['J_v_change_percent']:+.1f}", f"{plus:+.1f}",
                  f"{row['minus']['J_v_change_percent']:+.1f}", f"{minus:+.1f}")
                 for row in robustness["rows"] for plus, minus in [table_4["rows"][row["variable"]]]]
    return Section(
        "Vibration (Table 2, Eqs. 10-11)",
        Table(("variable", "baseline", "our optimum", "change (%)", "paper's optimum", "change (%)"), design),
        f"J_v at our optimum: {verified['J_v']:+.1f} % (surface predicted {optimum['rs_J_v_change_percent']:+.1f} %), "
        f"J_d1 {verified['J_d1']:+.1f} %, J_d2 {verified['J_d2']:+.1f} % (paper: J_v about -15 %, constraints J_d1, "
        "J_d2 <= baseline).",
        Table(("load", "baseline", "our optimum", "change (%)", "paper's change (%)"), loads,
              "4/rev hub loads (nondimensional) at the baseline and our optimum, beside the paper's changes "
              "(Figs. 2-3):"),
        Table(("variable", "ours +3 %", "paper +3 %", "ours -3 %", "paper -3 %"), perturbed,
              "Table 4 (each variable +-3 % about the optimum; J_v change from the baseline, %):"),
        f"Mean: ours {robustness['mean_change_percent']:+.1f} %, paper {table_4['mean']:+.1f} %: both designs are "
        "robust (small spread about the optimum).")


def frequencies(results: dict) -> Section:
    upper = results["upper_level"]
    columns = [plots.table_3_frequencies(upper["frequencies"]["baseline"]), plots.paper_frequencies("baseline"),
               plots.table_3_frequencies(upper["paper_optima"]["vibration"]["modes"]),
               plots.paper_frequencies("vibration_optimum"),
               plots.table_3_frequencies(upper["frequencies"]["vibration_optimum"])]
    rows = [(f"{kind} {rank + 1}", *(f"{column[k]:.3f}" for column in columns))
            for k, (kind, rank) in enumerate(plots.TABLE_3_MODES)]
    return Section("Frequencies (Table 3, per rev)",
                   Table(("mode", "baseline, ours", "baseline, paper", "paper's optimum design, ours",
                          "paper's optimum, paper", "our optimum design"), rows),
                   "The structural model reproduces Table 3 at both of the paper's designs (uniform blade, 0.02R root "
                   "offset, k_m/R = 0.0283 fitted to the baseline torsion). Our vibration optimum is a different "
                   "design, so its frequencies move differently.")


def stability(results: dict) -> Section:
    upper = results["upper_level"]
    cases = {case.get("c"): case for case in upper["stability_optima"]}
    change, paper_at = cases[None]["verified"]["change_percent"], upper["paper_optima"]
    ours = [(f"{100 * c:.0f}", *paired_cells(cases[c]["verified"]["change_percent"], row["change_percent"],
                                             TABLE_5_KEYS), _design_row(cases[c]["design"]), ", ".join(row["design"]))
            for c, row in TABLE_5.items()]
    at_paper = {c: paper_at[f"stability_c{round(100 * c):02d}"]["change_percent"] for c in TABLE_5}
    trends = ((nondecreasing([row["lag_damping_percent"] for row in at_paper.values()]),
               "the damping rises with c", "the damping does not rise steadily with c"),
              (all(row["J_d1"] > 0 for row in at_paper.values()), "J_d1 rises", "J_d1 does not always rise"),
              (all(row["J_d2"] < 0 for row in at_paper.values()), "J_d2 falls", "J_d2 does not always fall"),
              (all(row["J_v"] < 0 for row in at_paper.values()), "J_v falls", "J_v does not always fall"))
    unconstrained = paper_at["stability_unconstrained"]["change_percent"]
    return Section(
        "Stability (Table 5, Eqs. 12-14)",
        f"Unconstrained: ours [{_design_row(cases[None]['design'])}], damping {change['lag_damping_percent']:+.1f} %, "
        f"J_v {change['J_v']:+.1f} %, J_d1 {change['J_d1']:+.1f} %; paper [0.0081, 0.0335, 0.0046, 0.75], +125 %, "
        "+59 %, +275 %.",
        f"Our analysis at the paper's unconstrained design: damping {unconstrained['lag_damping_percent']:+.1f} %, "
        f"J_v {unconstrained['J_v']:+.1f} %, J_d1 {unconstrained['J_d1']:+.1f} %.",
        Table(TABLE_5_COLUMNS + ("our design", "paper's design"), ours),
        "Our values are analysis-verified at the surface optimum, as the paper's are. " + _sentence(REASONS["damping"]),
        Table(TABLE_5_COLUMNS, [(f"{100 * c:.0f}", *paired_cells(at_paper[c], row["change_percent"], TABLE_5_KEYS))
                                for c, row in TABLE_5.items()],
              "Our analysis at the paper's Table 5 designs (percent changes from our baseline):"),
        "At the paper's designs, " + trend_agreement(trends, "Table 5") + ". " + _sentence(REASONS["wake"]))


def formulation(results: dict) -> Section:
    check = results["formulation_check"]
    rows = [(case["case"], ", ".join(f"{value:.5g}" for value in case["optimum"].values()),
             ", ".join(str(v) for v in case["published"]["design"]),
             "yes" if case["comparison"]["all_match"] else "within one unit of the last digit"
             if case["comparison"]["all_within_one_unit"] else "no") for case in check["stability"]["cases"]]
    at_table_2 = check["vibration"]["at_table_2"]["exact_gj_coding"]["rs_values"]["J_v"]
    eigenvalues = ", ".join(f"{e:.3f}" for e in check["vibration"]["hessians"]["J_v"]["eigenvalues"])
    return Section(
        "Formulation check: the paper's printed surfaces (Eqs. 18-21) re-optimized",
        Table(("case", "our optimum of the printed surfaces", "paper (Table 5)", "match to printed digits"), rows),
        "The c = 5 % row violates the printed J_d2 constraint (the paper's row is the optimum without it); c = 10-25 % "
        "and the unconstrained vertex are reproduced (see the per-case comparison in `results.json`).",
        f"The printed vibration surface (Eq. 15) gives J_v = {at_table_2:.3f} at the Table 2 optimum (a sum of load "
        f"norms cannot be negative) and its Hessian is indefinite (eigenvalues {eigenvalues}): Table 2 cannot come "
        "from Eqs. 15-17 as printed.")


PUBLISHED_BY_LABEL = {"baseline (Table 7)": 7, "paper's Table 8 targets": 8, "paper's Table 9 targets": 9,
                      "paper's Table 10 targets": 10}


def _box_beam_row(label: str, design: dict, paper: dict | None) -> tuple:
    ours = (f"{design['width_in']:.2f} x {design['height_in']:.2f}",
            ", ".join(f"{t:g}" for t in design["theta_deg"][1:]),
            f"{design['box_mass']:.3f} / {design['nonstructural_mass']:.3f}")
    theirs = ("-",) * 3 if paper is None else (
        f"{paper['width_in']:.2f} x {paper['height_in']:.2f}", ", ".join(f"{t:g}" for t in paper["theta"][1:]),
        f"{paper['box_mass']:.3f} / {paper['nonstructural_mass']:.3f}")
    errors = ", ".join(f"{100 * design['relative_errors'][k]:+.1f}" for k in ("EI_flap", "EI_lag", "GJ"))
    return (label, design["material_label"], ours[0], theirs[0], ours[1], theirs[1], errors,
            f"{design['objective']:.1e}", ours[2], theirs[2])


def box_beams(results: dict) -> Section:
    rows = [_box_beam_row(label, design, BOX_BEAM_TABLES[PUBLISHED_BY_LABEL[label]]["materials"][material]
                          if label in PUBLISHED_BY_LABEL else None)
            for label, result in results["lower_level"].items() for material, design in result["materials"].items()]
    return Section(
        "Lower level: box beams by genetic algorithm (Tables 7-10, Eq. 23)",
        Table(("targets", "material", "b x h (in), ours", "paper", "theta_2..7 (deg), ours", "paper",
               "stiffness errors (%) EI_flap, EI_lag, GJ", "J", "box / nonstructural mass (kg/m)", "paper"), rows),
        "Only the numbers of 0, +-45 and 90 pairs affect the stiffness of these balanced walls, so the ply order is "
        "one of many equivalents; compare group counts, not sequences. The GA settings are the paper's (population "
        "20, crossover 0.5, mutation 0.01) with restarts and a local refinement of breadth and height (not in the "
        "paper).")


def markdown(results: dict) -> str:
    run = "quick (coarser rotor model, shorter GA)" if results["quick"] else "full"
    preamble = (f"Run: {run}; " + ", ".join(f"{k} {v:.0f} s" for k, v in results["seconds"].items()) + ".",
                "Files: `results.json`, `vibration_doe.sql` and `stability_doe.sql` (the recorded designs of "
                "experiments), `n2.html` (the analysis model), " + ", ".join(f"`{f}`" for f in results["figures"])
                + ".")
    sections = (summary, surface_statistics, vibration, frequencies, stability, formulation, box_beams)
    return render_markdown("Murugan & Ganguli (2005): two-level composite rotor design, reproduced",
                           [section(results) for section in sections], preamble)
