"""The Markdown report of study C: Tables 5 and 6 and the objective changes beside ours (ours,
report, difference, reason), from the study's results (``run.py``)."""

from __future__ import annotations

import numpy as np

from mdo_rotor.api import Comparison, Section, Table, methods_beside_published, render_markdown, run_preamble

from .paper import METHODS, TABLE_5, TABLE_6, TEXT

LABELS = {"min_sum_beta": "Min Sum-beta", "ks": "K-S"}
OBJECTIVES = {"figure_of_merit": "FOM", "propulsive_efficiency": "eta_ax"}
REFERENCE_REASON = "calibrated (README): the airfoil's cd0 and drag-divergence Mach number"
CHANGE_REASONS = {"figure_of_merit": "the solidity's gain alone: our hover C_T/sigma does not rise (below)",
                  "propulsive_efficiency": "sweep lowers the normal Mach number below the calibrated drag rise"}
TABLE_5_ROWS = {"figure_of_merit": ("FOM", 3), "propulsive_efficiency": ("eta_ax", 3), "weight": ("W (lb)", 1),
                "first_frequency": ("f_1 (per rev)", 3),
                **{f"root_{k}": (f"cruise root {k} real part (1/s), least stable first", 3) for k in range(1, 5)},
                "beta_1": ("beta_1", 3), "beta_2": ("beta_2", 3), "mean_chord": ("c_e (ft)", 2),
                "solidity": ("sigma", 3), "CT_sigma": ("hover C_T/sigma", 3)}
VALUE_KEYS = {"figure_of_merit": "figure_of_merit", "propulsive_efficiency": "propulsive_efficiency",
              "weight": "weight_lb", "first_frequency": "first_frequency_per_rev", "mean_chord": "mean_chord_ft",
              "solidity": "solidity", "CT_sigma": "hover_CT_sigma"}
TABLE_6_ROWS = {"t_r1": ("t_r1 (in)", 3), "t_r4": ("t_r4 (in)", 3), **{f"c_{k}": (f"c_{k}", 3) for k in range(4)},
                **{f"theta_{k}": (f"theta_{k} (deg)", 2) for k in range(4)}, "epsilon_1": ("eps_1", 4),
                "epsilon_2": ("eps_2", 4)}


def published_roots() -> dict:
    """Table 5's cruise roots as four modes (alpha_1 = alpha_2 and alpha_3 = alpha_4 list one
    complex pair each; alpha_5 and alpha_6 one mode each), least stable first, per column."""
    columns = ("reference", "min_sum_beta", "ks")
    rows = {}
    for column in columns:
        distinct = sorted((TABLE_5[f"alpha_{k}"][column] for k in (1, 3, 5, 6)), reverse=True)
        for k, value in enumerate(distinct, start=1):
            rows.setdefault(f"root_{k}", {})[column] = value
    return rows


def _value(values: dict, row: str, betas=None):
    if row.startswith("root_"):
        return sorted(values["cruise_real_parts"], reverse=True)[int(row[-1]) - 1]
    if row.startswith("beta_"):
        return None if betas is None else betas[int(row[-1]) - 1]
    return values[VALUE_KEYS[row]]


def final_betas(method_result: dict):
    """Min Sum-beta's pseudo variables at its optimum (FOM's, eta's), or None."""
    for name, value in method_result.get("design_si", {}).items():
        if name.endswith("beta"):
            return list(np.atleast_1d(value))
    return None


def summary(results: dict) -> Section:
    reference = results["reference"]["values"]
    rows = [Comparison(f"reference {OBJECTIVES[name]}", reference[name], TABLE_5[name]["reference"],
                       REFERENCE_REASON, digits=3) for name in OBJECTIVES]
    for method in METHODS:
        changes = results["methods"][method]["objective_change_percent"]
        rows += [Comparison(f"{LABELS[method]}: {OBJECTIVES[name]} change (%)", changes[f"responses.{name}"],
                            100.0 * (TABLE_5[name][method] / TABLE_5[name]["reference"] - 1.0),
                            CHANGE_REASONS[name], digits=1) for name in OBJECTIVES]
    outcome = "; ".join(f"{LABELS[m]} {results['methods'][m]['cycles']} cycles and {results['methods'][m]['analyses']}"
                        f" analyses, {'converged' if results['methods'][m]['success'] else 'not converged'}"
                        f" ({results['methods'][m]['message']})" for m in METHODS)
    worst = max(results["methods"][m]["max_constraint_violation"] for m in METHODS)
    solidity = {m: results["methods"][m]["values"]["solidity"] / reference["solidity"] - 1.0 for m in METHODS}
    return Section("Summary", rows,
                   f"From the reference, {outcome}; the largest normalized constraint violation at an optimum "
                   f"{max(worst, 0.0):.3g}. Solidity change: "
                   + ", ".join(f"{LABELS[m]} {100 * solidity[m]:+.1f} %" for m in METHODS)
                   + f" (the report: {TEXT['mean_chord_gain_percent']['min_sum_beta']:+.0f} % and "
                   f"{TEXT['mean_chord_gain_percent']['ks']:+.0f} %).")


def solidity_share(results: dict) -> Section:
    """How much of each FOM change the solidity alone explains: at fixed C_P/sigma, FOM =
    (C_T/sigma)^1.5 sqrt(sigma) / (sqrt(2) C_P/sigma), so the FOM ratio is the solidity ratio's
    square root times the C_T/sigma ratio to the 1.5 (digest section 7)."""
    reference = results["reference"]["values"]
    rows = []
    for label, source in (("ours", None), ("report", "published")):
        for method in METHODS:
            if source is None:
                values = results["methods"][method]["values"]
                sigma = values["solidity"] / reference["solidity"]
                ct = values["hover_CT_sigma"] / reference["hover_CT_sigma"]
                fom = values["figure_of_merit"] / reference["figure_of_merit"]
            else:
                sigma = TABLE_5["solidity"][method] / TABLE_5["solidity"]["reference"]
                ct = TABLE_5["CT_sigma"][method] / TABLE_5["CT_sigma"]["reference"]
                fom = TABLE_5["figure_of_merit"][method] / TABLE_5["figure_of_merit"]["reference"]
            rows.append([f"{LABELS[method]}, {label}", f"{100 * (fom - 1):+.1f}", f"{100 * (np.sqrt(sigma) - 1):+.1f}",
                         f"{100 * (ct**1.5 - 1):+.1f}"])
    return Section("Where the FOM gain comes from", Table(["design", "FOM change (%)", "from sqrt(sigma) (%)",
                                                           "from (C_T/sigma)^1.5 (%)"], rows),
                   "At the fixed hover C_P/sigma = 0.0131 the figure of merit is (C_T/sigma)^1.5 sqrt(sigma)/(sqrt(2) "
                   "C_P/sigma): the two factors multiply to the FOM ratio, exactly for ours and to the rounding of "
                   "Table 5's three digits for the report's.")


def tables(results: dict) -> list:
    reference = results["reference"]["values"]
    ours = {"reference": reference, **{m: results["methods"][m]["values"] for m in METHODS}}
    betas = {"reference": [TABLE_5["beta_1"]["reference"], TABLE_5["beta_2"]["reference"]],
             **{m: final_betas(results["methods"][m]) for m in METHODS}}
    methods = {"reference": "reference", **LABELS}
    published = {**TABLE_5, **published_roots()}
    columns, rows = methods_beside_published(TABLE_5_ROWS, methods, lambda m, row: _value(ours[m], row, betas[m]),
                                             published, source="report")
    designs = {m: ours[m]["design"] for m in methods}
    design_columns, design_rows = methods_beside_published(TABLE_6_ROWS, methods, lambda m, name: designs[m][name],
                                                           TABLE_6, row_title="variable", source="report")
    return [Section("Objectives and constraints (Table 5)", Table(columns, rows),
                    "The report lists six cruise roots of four modes (alpha_1 = alpha_2 and alpha_3 = alpha_4 are the "
                    "real parts of complex pairs); ours are those of the six lowest cruise modes, in 1/s (the report "
                    "states no units). The four least stable of each are given, least stable first, since the report "
                    "names no modes; every mode's root and dominant motion is in results.json. f_1 is the lowest "
                    "hover mode of any kind: the reference's lag mode, the optima's mode that pitches the swept "
                    "sections about the pitch axis."),
            Section("Design variables (Table 6)", Table(design_columns, design_rows),
                    "The report gives no side bounds except |eps| <= tan 15 deg; ours are in README. The "
                    "leading-edge weights (the report's Fig. 27) are in results.json and the planform figure."),
            solidity_share(results)]


def markdown(results: dict) -> str:
    preamble = run_preamble(results)
    return render_markdown("Chattopadhyay & McCarthy, study C: the high-speed proprotor, reproduced",
                           [summary(results), *tables(results)], preamble)
