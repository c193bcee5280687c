"""The Markdown report of study B: Tables 3 and 4 and the objective changes beside ours (ours,
report, difference, reason), from the study's results (``run.py``)."""

from __future__ import annotations

from mdo_rotor.api import Comparison, Section, Table, methods_beside_published, render_markdown, run_preamble

from .paper import METHODS, PUBLISHED, TABLE_3, TABLE_4

LABELS = {"min_sum_beta": "Min Sum-beta", "ks": "K-S"}
REASON = ("airloads have no wake, and Eq. 21's twist as printed (+30 deg at the axis to -10 deg at the tip) "
          "makes large 3/rev and 4/rev airloads that a change of twist removes: our reference loads differ from "
          "the report's (f_z ten times larger, m_z six times smaller), and the formulations reduce them by far "
          "more")
TABLE_3_ROWS = {"f_z": ("4/rev f_z (lb)", 3), "m_z": ("4/rev m_z (lb-ft)", 3), "f_r": ("3/rev f_r (lb)", 3),
                "f_x": ("3/rev f_x (lb)", 3), "m_x": ("3/rev m_x (lb-ft)", 3), "m_c": ("3/rev m_c (lb-ft)", 3),
                "power_coefficient": ("C_p", 5), "thrust": ("T (lb)", 1), "weight": ("W (lb)", 3),
                "autorotational_inertia": ("AI (lb-ft^2)", 2),
                **{f"x_e{k}": (f"x_e{k}", 4) for k in range(1, 6)}}
TABLE_4_ROWS = {**{f"t_r{k}": (f"t_r{k} (in)", 4) for k in range(1, 6)}, "c_r": ("c_r (ft)", 3),
                "inverse_taper": ("inverse taper", 3), "alpha": ("alpha", 4), "p": ("p", 5),
                "theta_r": ("theta_r (deg)", 1), "tau": ("tau", 3), "delta": ("delta", 3)}
VALUE_KEYS = {"power_coefficient": "power_coefficient", "thrust": "thrust_lb", "weight": "weight_lb",
              "autorotational_inertia": "autorotational_inertia_lb_ft2"}


def _table_3_value(values: dict, row: str):
    if row.startswith("x_e"):
        return values["x_e"][int(row[-1]) - 1]                  # Table 3 lists the first five of the ten segments
    return values[VALUE_KEYS.get(row, row)]


def summary(results: dict) -> Section:
    rows = [Comparison(f"{LABELS[method]}: {name} change (%)",
                       results["methods"][method]["objective_change_percent"][name],
                       100.0 * (TABLE_3[name][method] / TABLE_3[name]["reference"] - 1.0), "our loads: see below",
                       digits=1)
            for method in METHODS for name in ("f_z", "m_z")]
    outcome = "; ".join(f"{LABELS[m]} {results['methods'][m]['cycles']} cycles and {results['methods'][m]['analyses']}"
                        f" analyses, {'converged' if results['methods'][m]['success'] else 'not converged'}"
                        f" ({results['methods'][m]['message']})" for m in METHODS)
    worst = max(results["methods"][m]["max_constraint_violation"] for m in METHODS)
    return Section("Summary", rows,
                   f"From the reference, {outcome}; the largest constraint violation at an optimum "
                   f"{100 * max(worst, 0.0):.2g} % of its bound (the report: Min Sum-beta in "
                   f"{PUBLISHED['min_sum_beta_cycles']} cycles). Our {REASON}.")


def tables(results: dict) -> list:
    reference = results["reference"]["values"]
    ours = {"reference": reference, **{m: results["methods"][m]["values"] for m in METHODS}}
    methods = {"reference": "reference", **LABELS}
    columns, rows = methods_beside_published(TABLE_3_ROWS, methods, lambda m, row: _table_3_value(ours[m], row),
                                             TABLE_3, source="report")
    designs = {"reference": results["reference"]["design"], **{m: results["methods"][m]["design"] for m in METHODS}}
    design_columns, design_rows = methods_beside_published(TABLE_4_ROWS, methods, lambda m, name: designs[m][name],
                                                           TABLE_4, row_title="variable", source="report")
    return [Section("Objectives and constraints (Table 3)", Table(columns, rows),
                    "Our load, C_p and x_e bounds are Table 3's ratio of bound to reference about our own reference "
                    "values (README)."),
            Section("Design variables (Table 4)", Table(design_columns, design_rows),
                    "The report gives no side bounds; ours (README) let the root twist, its ratio and the chord move "
                    "30 %, and several optima sit on them.")]


def markdown(results: dict) -> str:
    preamble = run_preamble(results)
    return render_markdown("Chattopadhyay & McCarthy, study B: the integrated two-cell blade, reproduced",
                           [summary(results), *tables(results)], preamble)
