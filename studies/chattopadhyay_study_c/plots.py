"""Figures of study C from its results: the objective histories per cycle (the report's Fig. 31),
the chord, twist and leading-edge weights (Figs. 23, 27, 28), the stiffnesses (Figs. 24-26) and
the swept lifting line (Fig. 30) of the reference and the optima."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mdo_rotor.api import draw_figures, figure_file, objective_histories

from . import analysis
from .paper import METHODS
from .report import LABELS

TITLES = {"responses.figure_of_merit": "hover figure of merit", "responses.propulsive_efficiency":
          "cruise propulsive efficiency"}
ROOT = 0.0365                                       # r/R of the root cutout and the clamp


def _designs(results: dict) -> dict:
    return {"reference": results["reference"]["values"]["design"],
            **{LABELS[m]: results["methods"][m]["values"]["design"] for m in METHODS}}


def _cubic(coefficients, y):
    return sum(c * (y - 0.75) ** k for k, c in enumerate(coefficients))


def objective_history_plot(results: dict, path: Path) -> None:
    objective_histories(path, {LABELS[m]: results["methods"][m]["history"] for m in METHODS},
                        results["reference"]["objectives"], TITLES)


def planform_and_masses(results: dict, path: Path) -> None:
    """Eq. 27's chord (ft), Eq. 28's twist (deg), Eq. 31's sweep (deg) and the leading-edge weights."""
    y = np.linspace(ROOT, 1.0, 201)
    segments = np.linspace(ROOT, 1.0, analysis.NUM_SEGMENTS + 1)
    radius_ft = 12.5
    with figure_file(path, (11, 7.5), ncols=2, nrows=2) as (_, axes):
        for label, d in _designs(results).items():
            axes[0].plot(y, radius_ft * _cubic([d[f"c_{k}"] for k in range(4)], y), label=label)
            axes[1].plot(y, _cubic([d[f"theta_{k}"] for k in range(4)], y), label=label)
            axes[2].plot(y, np.degrees(np.arctan(d["epsilon_1"] + 2 * d["epsilon_2"] * y)), label=label)
            axes[3].stairs(d["w_t_lb_per_ft"], segments, label=label)
        labels = ("chord (ft)", "twist (deg)", "sweep (deg, aft)", "leading-edge weight w_t (lb/ft)")
        for axis, ylabel in zip(axes, labels):
            axis.set(xlabel="r/R", ylabel=ylabel)
            axis.legend(fontsize=7)


def stiffness(results: dict, path: Path) -> None:
    """The section stiffnesses of the box along the span (Figs. 24-26), about its own axes."""
    designs = {"reference": results["reference"]["values"], **{LABELS[m]: results["methods"][m]["values"]
                                                               for m in METHODS}}
    with figure_file(path, (13, 4), ncols=3) as (_, axes):
        for label, values in designs.items():
            stations = np.linspace(ROOT, 1.0, len(values["EI_flap_lb_ft2"]) + 1)
            for axis, name in zip(axes, ("EI_flap_lb_ft2", "EI_lag_lb_ft2", "GJ_lb_ft2")):
                axis.stairs(values[name], stations, label=label)
        for axis, ylabel in zip(axes, ("EI flap (lb ft^2)", "EI lag (lb ft^2)", "GJ (lb ft^2)")):
            axis.set(xlabel="r/R", ylabel=ylabel, yscale="log")
            axis.legend(fontsize=7)


def lifting_line(results: dict, path: Path) -> None:
    """The blade in the rotor plane (Fig. 30): the quarter-chord line x/R = eps_1 y + eps_2 y^2
    (Eq. 29, aft down the page) with the leading and trailing edges a quarter and three quarters
    of the chord from it."""
    y = np.linspace(ROOT, 1.0, 201)
    with figure_file(path, (6.5, 6.0)) as (_, axis):
        for label, d in _designs(results).items():
            line = d["epsilon_1"] * y + d["epsilon_2"] * y**2
            chord = _cubic([d[f"c_{k}"] for k in range(4)], y)
            drawn = axis.plot(y, -line, label=label)[0]
            axis.plot(y, -line + 0.25 * chord, color=drawn.get_color(), linewidth=0.6)
            axis.plot(y, -line - 0.75 * chord, color=drawn.get_color(), linewidth=0.6)
        axis.set(xlabel="r/R", ylabel="chordwise position x/R (leading edge up)", aspect="equal")
        axis.legend(fontsize=7)


def make_plots(results: dict, out: Path) -> list:
    files = {"objective_histories.png": objective_history_plot, "planform_and_masses.png": planform_and_masses,
             "stiffness.png": stiffness, "lifting_line.png": lifting_line}
    return draw_figures(results, out, files)
