"""Figures of the seed 002 study, made from its results (the recorded designs of experiments, the
fitted surfaces and the GA histories): response-surface contours, blade frequencies at the
baseline and the optimum, GA convergence."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mdo_rotor.api import coded_surfaces, convergence_plot, figure_file, grouped_bars, modes_of_kind, surface_slice

from .paper import PUBLISHED

LABELS = ("x1 (EI_flap)", "x2 (EI_lag)", "x3 (GJ)", "x4 (mass)")
TABLE_3_MODES = (("lag", 0), ("flap", 0), ("flap", 1), ("torsion", 0))    # kind and rank of Table 3's rows


def response_surface_contours(upper: dict, path: Path) -> None:
    vibration, stability = coded_surfaces(upper["vibration_surfaces"]), coded_surfaces(upper["stability_surfaces"])
    optimum = np.array(upper["vibration_optimum"]["coded"])
    unconstrained = np.array(next(c for c in upper["stability_optima"] if c.get("c") is None)["coded"])
    with figure_file(path, (11, 4.6), ncols=2) as (figure, axes):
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
            label = "unconstrained" if case.get("c") is None else f"c = {100 * case['c']:.0f} %"
            axes[1].plot(case["coded"][2], case["coded"][3], "o", markersize=5, label=label)
        axes[1].set(xlabel=LABELS[2], ylabel=LABELS[3], title="Stability space: x1, x2 at the unconstrained optimum")
        axes[1].legend(loc="upper right", fontsize=7)


def table_3_frequencies(modes) -> list:
    """Frequencies (per rev) of Table 3's modes (first lag, first two flap, first torsion) in a
    mode table (:func:`~mdo_rotor.api.mode_table`), each the n-th of its kind by frequency."""
    return [modes_of_kind(modes, kind)[rank] for kind, rank in TABLE_3_MODES]


def paper_frequencies(design: str) -> list:
    """Table 3's frequencies (per rev) at the paper's ``"baseline"`` or ``"vibration_optimum"``."""
    return [mode["per_rev"] for mode in PUBLISHED["frequencies"][design]]


def make_plots(upper: dict, lower: dict, out: Path) -> list:
    """All figures into ``out``; returns their file names."""
    out = Path(out)
    response_surface_contours(upper, out / "response_surfaces.png")
    grouped_bars(out / "frequencies.png", [f"{kind} {rank + 1}" for kind, rank in TABLE_3_MODES],
                 {"ours, baseline": table_3_frequencies(upper["frequencies"]["baseline"]),
                  "ours, vibration optimum": table_3_frequencies(upper["frequencies"]["vibration_optimum"]),
                  "paper, baseline": paper_frequencies("baseline"),
                  "paper, optimum": paper_frequencies("vibration_optimum")},
                 "frequency (per rev)", "Rotating blade frequencies in vacuum (Table 3)")
    label = "our vibration optimum"             # each material's best GA run, before refinement
    convergence_plot(out / "ga_convergence.png",
                     {design["material_label"]: (design["history"]["best"][design["best_run"]],
                                                 design["history"]["mean"][design["best_run"]])
                      for design in lower[label]["materials"].values()},
                     "generation", "J (Eq. 23)", f"Genetic algorithm, best run before refinement ({label})")
    return ["response_surfaces.png", "frequencies.png", "ga_convergence.png"]
