"""The Markdown report of study A: each of the report's Tables 1 and 2 and its objective changes
beside ours (ours, report, difference, reason), from the study's results (``run.py``)."""

from __future__ import annotations

from mdo_rotor.api import Comparison, Section, Table, methods_beside_published, render_markdown, run_preamble
from mdo_rotor.api import number as _f

from . import analysis
from .paper import METHODS, PUBLISHED, TABLE_1, TABLE_2
from .plots import LABELS

REASONS = {
    "loads": "our root loads come from a linear-inflow analysis without a wake, so the 3/rev and 4/rev airloads "
             "come only from the blade's motion at the low harmonics: the vibratory root loads are smaller than "
             "CAMRAD's and far more sensitive to the modes and the chord, so the same formulations reduce them "
             "by more, to other optima (a finite-state wake, Peters-He, would give the higher-harmonic inflow)",
    "calibration": "our nonstructural weights are fitted (the report plots but does not tabulate them): weight "
                   "and inertia exactly, the frequencies as close as the generic blade allows in the windows",
    "bounds": "the report gives no side bounds but the inverse taper's 1.33; ours (README) let the root chord "
              "and stiffnesses move 30 %, and several optima sit on them",
}
TABLE_1_ROWS = {"f3": ("f3 (per rev)", 2), "f4": ("f4 (per rev)", 2), "f5": ("f5 (per rev)", 2),
                "f6": ("f6 (per rev)", 2), "autorotational_inertia": ("AI (lb-ft^2)", 2),
                "weight": ("W (lb)", 2), "f_r": ("3/rev f_r (lb)", 3), "m_x": ("3/rev m_x (lb-ft)", 3),
                "m_c": ("3/rev m_c (lb-ft)", 3), "m_z": ("4/rev m_z (lb-ft)", 3), "thrust": ("T (lb)", 2)}
TABLE_2_ROWS = {"EI_xxr": ("EI_xxr, lag (lb-ft^2)", 1), "EI_zzr": ("EI_zzr, flap (lb-ft^2)", 1),
                "GJ_r": ("GJ_r (lb-ft^2)", 1), "k_r": ("k_r (ft)", 3), "inverse_taper": ("inverse taper", 3),
                "c_r": ("c_r (ft)", 3)}


def _sentence(text: str) -> str:
    return text[0].upper() + text[1:] + "."


def _table_1_value(values: dict, row: str):
    if row in analysis.WINDOW_MODES:
        return values["frequencies_per_rev"][row]
    return {"autorotational_inertia": values["autorotational_inertia_lb_ft2"], "weight": values["weight_lb"],
            "thrust": values["thrust_lb"]}.get(row, values.get(row))


def _outcome(result: dict) -> str:
    verdict = "converged" if result["success"] else "not converged"
    return f"{result['cycles']} cycles and {result['analyses']} analyses, {verdict} ({result['message']})"


def summary(results: dict) -> Section:
    rows = [Comparison(f"{LABELS[method]}: {name} change (%)",
                       results["methods"][method]["objective_change_percent"][name],
                       PUBLISHED["objective_change_percent"][method][name], "our loads: see below", digits=1)
            for method in METHODS for name in analysis.OBJECTIVES]
    outcome = "; ".join(f"{LABELS[m]} {_outcome(results['methods'][m])}" for m in METHODS)
    worst = max(results["methods"][m]["max_constraint_violation"] for m in METHODS)
    feasibility = ("every optimum satisfies every constraint" if worst <= 0.0
                   else f"no optimum violates a constraint by more than {100 * worst:.2g} % of its bound")
    return Section("Summary", rows, f"From the calibrated reference, {feasibility}: {outcome}. "
                   + _sentence(REASONS["loads"]))


def reference(results: dict) -> Section:
    values = results["reference"]["values"]
    rows = [(label, _f(TABLE_1[row]["reference"], digits), _f(_table_1_value(values, row), digits))
            for row, (label, digits) in TABLE_1_ROWS.items()]
    calibration = results["reference"]["calibration"]
    return Section(
        "The reference blade (Tables 1-2, reference columns)",
        Table(("quantity", "report", "ours"), rows),
        "Table 2's reference design with nonstructural weights "
        + ", ".join(f"{w:.3f}" for w in calibration["nonstructural_weight_lb_per_ft"])
        + " lb/ft (root to tip segments): " + REASONS["calibration"] + ". The root loads are ours, "
        "not the report's: the load constraints keep Table 1's ratio of bound to reference about our own "
        "reference values (README).")


def _bounds(entry: dict, row: str, digits: int, reference: dict) -> str:
    """The report's bounds, and for the load rows ours (Table 1's ratio about our reference)."""
    lower, upper = (entry.get(side) for side in ("lower", "upper"))
    printed = (f"{_f(lower, digits)} to {_f(upper, digits)}" if lower is not None and upper is not None
               else f">= {_f(lower, digits)}" if lower is not None else f"<= {_f(upper, digits)}")
    if row not in analysis.LOAD_CONSTRAINTS:
        return printed
    return f"{printed} (ours: {_f(reference[row] * entry['upper'] / entry['reference'], digits)})"


def constraints_table(results: dict) -> Section:
    reference = results["reference"]["values"]
    columns, rows = methods_beside_published(
        TABLE_1_ROWS, {m: LABELS[m] for m in METHODS},
        lambda method, row: _table_1_value(results["methods"][method]["values"], row), TABLE_1,
        ("bounds", lambda row, digits: _bounds(TABLE_1[row], row, digits, reference)), source="report")
    return Section("Constraints at the optima (Table 1)", Table(columns, rows),
                   "The load rows differ in magnitude from the report's; their bounds are ours (README).")


def design_table(results: dict) -> Section:
    columns, rows = methods_beside_published(
        TABLE_2_ROWS, {m: LABELS[m] for m in METHODS}, lambda method, name: results["methods"][method]["design"][name],
        TABLE_2, ("reference", lambda name, digits: _f(TABLE_2[name]["reference"], digits)), row_title="variable",
        source="report")
    return Section("Design variables at the optima (Table 2)", Table(columns, rows), _sentence(REASONS["bounds"]))


def front(results: dict) -> Section:
    rows = [(f"{point['level']:.2f}", _f(point["objective_change_percent"]["f_x"], 1),
             _f(point["objective_change_percent"]["f_z"], 1), "yes" if point["success"] else "no",
             _f(100 * point["max_constraint_violation"], 3)) for point in results["pareto_front"]["points"]]
    optima = "; ".join(f"{LABELS[m]} f_x {_f(results['methods'][m]['objective_change_percent']['f_x'], 1)} %, "
                       f"f_z {_f(results['methods'][m]['objective_change_percent']['f_z'], 1)} %" for m in METHODS)
    return Section(
        "Beyond the report: the Pareto front of f_z and f_x",
        Table(("f_x level (of the reference)", "f_x change (%)", "f_z change (%)", "converged",
               "largest violation (% of bound)"), rows,
              "f_z minimized under the 21 constraints with f_x held below each level (epsilon constraint), each "
              "point from the reference:"),
        f"The formulations' optima: {optima} (`pareto_front.png`). A point of the front below-left of an optimum "
        "dominates it: that formulation stopped at a local optimum or short of the front.")


def markdown(results: dict) -> str:
    preamble = run_preamble(results)
    sections = (summary, reference, constraints_table, design_table, front)
    return render_markdown("Chattopadhyay & McCarthy, study A: multiobjective blade design, reproduced",
                           [section(results) for section in sections], preamble)
