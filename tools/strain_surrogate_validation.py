"""Print the validation tables of docs/validation/strain_surrogate.md (Markdown): the neural-network
strain surrogate of Schank (2008), ch. 5, trained and validated as in its section 5.4, beside the
thesis' Table 16 (goodness of fit) and Table 17 (recovery time).

Run from the repository root: ``.venv/bin/python tools/strain_surrogate_validation.py`` (a few
minutes: 2 x 6 networks on 1,044 cases); ``--quick`` uses a fifth of the sample and iterations.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mdo_rotor.components.surrogates import strain_ann as sa  # noqa: E402

TABLE_ORDER = ("von_mises", "eps11", "gamma12", "gamma13", "eps22", "gamma23", "eps33")   # Table 16 rows
THESIS_SYMBOL = {"von_mises": "eps_vm", "eps11": "eps11", "gamma12": "eps12", "gamma13": "eps13",
                 "eps22": "eps22", "gamma23": "eps23", "eps33": "eps33"}
STRAIN_LIMIT = 3.9e-3          # the thesis' von Mises constraint, Eq. (6.6)


def table_16(results: dict):
    """Table 16's layout, thesis and ours side by side (error std in microstrain)."""
    labels = list(results)
    print("| response (thesis name) | hidden nodes | thesis fit std | thesis overall std | "
          + " | ".join(f"{label}: fit std | {label}: overall std" for label in labels) + " |")
    print("|---|---|---|---|" + "---|---|" * len(labels))
    for response in TABLE_ORDER:
        nodes, fit, overall = sa.THESIS_TABLE_16[response]
        ours = " | ".join(f"{r.fit[response].std:.2f} | {r.validation[response].std:.2f}" for r in results.values())
        print(f"| {response} ({THESIS_SYMBOL[response]}) | {nodes} | {fit:g} | {overall:g} | {ours} |")


def detail_table(label: str, result):
    print(f"\n### {label[0].upper() + label[1:]}: error statistics (microstrain; shares of the cases)\n")
    print("| response | exact range (validation) | fit mean | fit std | fit max abs | overall mean | overall std "
          "| overall max abs | share within 2 std | share within +-86 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for response in TABLE_ORDER:
        f, v = result.fit[response], result.validation[response]
        print(f"| {response} | {v.exact_min:.0f} - {v.exact_max:.0f} | {f.mean:.2f} | {f.std:.2f} | {f.max_abs:.1f} "
              f"| {v.mean:.2f} | {v.std:.2f} | {v.max_abs:.1f} | {v.within_two_std:.3f} | {v.within_thesis_band:.3f} |")


def strain_level_table(results: dict):
    """Section 5.4.3: the von Mises error is larger at low strain."""
    print("\n### von Mises validation error std by strain level (microstrain)\n")
    print("| training | exact eps_vm < 3,900 | cases | exact eps_vm >= 3,900 | cases |")
    print("|---|---|---|---|---|")
    column = sa.RESPONSES.index("von_mises")
    for label, result in results.items():
        exact = result.validation_exact[:, column]
        error = result.validation_predicted[:, column] - exact
        low, high = exact < STRAIN_LIMIT, exact >= STRAIN_LIMIT
        print(f"| {label} | {1e6 * np.std(error[low], ddof=1):.1f} | {low.sum()} | "
              f"{1e6 * np.std(error[high], ddof=1):.1f} | {high.sum()} |")


def timing_table(result, num_cases: int = 1000, repeats: int = 3):
    """Table 17's comparison for a 1,000-step load history (the thesis' gust simulations)."""
    loads = sa.random_loads(result.ann.lower, result.ann.upper, num_cases, seed=11)
    section = sa.schank2008_rsta69_section()

    def best_time(function):
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            function()
            times.append(time.perf_counter() - start)
        return min(times)

    exact = best_time(lambda: sa.exact_max_strains(section, loads))
    network = best_time(lambda: result.ann.predict(loads))
    print(f"\n### Recovery time of the seven maxima for {num_cases} load cases (best of {repeats})\n")
    print("| method | thesis (Table 17, loads case 1) | here |")
    print("|---|---|---|")
    print(f"| exact recovery (thesis: VABS; here: SectionStrainComp, 84 points) | 7.579 h | {exact:.3f} s |")
    print(f"| neural-network surrogate | 1.069 s | {network:.3f} s |")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a fifth of the sample and of the iterations")
    args = parser.parse_args(argv)
    size = dict(num_lhs=156, num_validation=100, num_iterations=1000) if args.quick else \
        dict(num_lhs=sa.THESIS_LHS_CASES, num_validation=sa.THESIS_VALIDATION_CASES, num_iterations=5000)
    lower, upper = sa.thesis_load_ranges()
    print("Load ranges (Table 15, lb and in*lb read as the thesis' units) in SI: "
          + ", ".join(f"{name} [{lo:.5g}, {hi:.5g}] {units}"
                      for name, lo, hi, units in zip(sa.LOAD_NAMES, lower, upper, sa.LOAD_UNITS)))
    print(f"\nTraining: {sa.THESIS_CCD_CASES} CCD + {size['num_lhs']} LHS cases; validation: "
          f"{size['num_validation']} random cases; {size['num_iterations']} iterations per network; seed 0.\n")
    results = {}
    for label, weight in (("gradient-enhanced", 1.0), ("values only", 0.0)):
        start = time.perf_counter()
        results[label] = sa.validate_strain_ann(gradient_weight=weight, seed=0, **size)
        print(f"- {label} training and validation: {time.perf_counter() - start:.0f} s")
    print()
    table_16(results)
    for label, result in results.items():
        detail_table(label, result)
    strain_level_table(results)
    timing_table(results["gradient-enhanced"])


if __name__ == "__main__":
    main()
