"""Figures of the seed 002 study, made from its results (the recorded designs of experiments, the
fitted surfaces and the GA histories): response-surface contours, blade frequencies at the
baseline and the optimum, GA convergence."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mdo_rotor.api import surface_slice  # noqa: E402

from . import upper_level  # noqa: E402
from .paper import PUBLISHED  # noqa: E402

LABELS = ("x1 (EI_flap)", "x2 (EI_lag)", "x3 (GJ)", "x4 (mass)")


def response_surface_contours(upper: dict, path: Path) -> None:
    vibration = upper_level.response_surfaces(upper["vibration_surfaces"])
    stability = upper_level.response_surfaces(upper["stability_surfaces"])
    optimum = np.array(upper["vibration_optimum"]["coded"])
    unconstrained = np.array(next(c for c in upper["stability_optima"] if c.get("c") is None)["coded"])
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    X, Y, Z = surface_slice(vibration["log_J_v"], optimum, 0, 2, 2.0)
    ratio = np.exp(Z - float(vibration["log_J_v"](np.zeros(4))))
    shown = axes[0].contourf(X, Y, ratio, levels=np.linspace(0.5, 3.0, 11), extend="both", cmap="viridis")
    figure.colorbar(shown, ax=axes[0], label="J_v / J_v baseline (surface of ln J_v)")
    axes[0].plot(optimum[0], optimum[2], "r*", markersize=12, label="optimum (Eqs. 10-11)")
    axes[0].plot(0, 0, "wo", label="baseline")
    axes[0].set(xlabel=LABELS[0], ylabel=LABELS[2], title="Vibration space: x2, x4 at the optimum")
    axes[0].legend(loc="lower left", fontsize=8)
    X, Y, Z = surface_slice(stability["lag_damping_percent"], unconstrained, 2, 3, 1.0)
    shown = axes[1].contourf(X, Y, Z, levels=12, cmap="magma")
    figure.colorbar(shown, ax=axes[1], label="first lag mode damping (%)")
    for case in upper["stability_optima"]:
        x = case["coded"]
        label = "unconstrained" if case.get("c") is None else f"c = {100 * case['c']:.0f} %"
        axes[1].plot(x[2], x[3], "o", markersize=5, label=label)
    axes[1].set(xlabel=LABELS[2], ylabel=LABELS[3], title="Stability space: x1, x2 at the unconstrained optimum")
    axes[1].legend(loc="upper right", fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


TABLE_3_MODES = (("lag", 0), ("flap", 0), ("flap", 1), ("torsion", 0))    # kind and rank of Table 3's rows


def table_3_frequencies(modes) -> list:
    """Frequencies (per rev) of Table 3's modes (first lag, first two flap, first torsion) in a
    mode table (``upper_level.mode_table``), each the n-th of its kind by frequency."""
    values = []
    for kind, rank in TABLE_3_MODES:
        of_kind = sorted(m["frequency_per_rev"] for m in modes if m["type"] == kind)
        values.append(of_kind[rank])
    return values


def paper_frequencies(design: str) -> list:
    """Table 3's frequencies (per rev) at the paper's ``"baseline"`` or ``"vibration_optimum"``."""
    return [mode["per_rev"] for mode in PUBLISHED["frequencies"][design]]


def frequency_bars(upper: dict, path: Path) -> None:
    """Table 3's modes at the baseline and the vibration optimum: ours beside the paper's."""
    series = {"ours, baseline": table_3_frequencies(upper["frequencies"]["baseline"]),
              "ours, vibration optimum": table_3_frequencies(upper["frequencies"]["vibration_optimum"]),
              "paper, baseline": paper_frequencies("baseline"),
              "paper, optimum": paper_frequencies("vibration_optimum")}
    figure, axis = plt.subplots(figsize=(8, 4))
    width, x = 0.2, np.arange(len(TABLE_3_MODES))
    for k, (label, values) in enumerate(series.items()):
        axis.bar(x + (k - 1.5) * width, values, width, label=label)
    axis.set_xticks(x, [f"{kind} {rank + 1}" for kind, rank in TABLE_3_MODES])
    axis.set(ylabel="frequency (per rev)", title="Rotating blade frequencies in vacuum (Table 3)")
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def ga_convergence(lower: dict, label: str, path: Path) -> None:
    """Best and mean J of each generation of every material's best GA run (history rows are runs)."""
    figure, axis = plt.subplots(figsize=(7, 4))
    for design in lower[label]["materials"].values():
        run = design["best_run"]
        line, = axis.semilogy(design["history"]["best"][run], label=f"{design['material_label']}, best")
        axis.semilogy(design["history"]["mean"][run], ":", color=line.get_color(),
                      label=f"{design['material_label']}, population mean")
    axis.set(xlabel="generation", ylabel="J (Eq. 23)",
             title=f"Genetic algorithm, best run before refinement ({label})")
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def make_plots(upper: dict, lower: dict, out: Path) -> list:
    """All figures into ``out``; returns their file names."""
    files = {"response_surfaces.png": lambda p: response_surface_contours(upper, p),
             "frequencies.png": lambda p: frequency_bars(upper, p),
             "ga_convergence.png": lambda p: ga_convergence(lower, "our vibration optimum", p)}
    for name, draw in files.items():
        draw(Path(out) / name)
    return list(files)
