"""Figures of study B from its results: the objective and design histories per cycle (the
report's Figs. 18-20), the chord, twist and nonstructural weights (Figs. 12, 15, 16), and the
stiffnesses and x_e (Figs. 14, 17) of the reference and the optima."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mdo_rotor.api import design_histories, draw_figures, figure_file, objective_histories

from . import analysis
from .paper import METHODS
from .report import LABELS

TITLES = {"f_z": "4/rev vertical root shear", "m_z": "4/rev lag moment at the axis"}


def f_z_m_z_histories(results: dict, path: Path) -> None:
    objective_histories(path, {LABELS[m]: results["methods"][m]["history"] for m in METHODS},
                        results["reference"]["loads"], TITLES)


def planform_and_masses(results: dict, path: Path) -> None:
    """Eq. 20's chord, Eq. 21's twist and the two nonstructural weights per segment."""
    x = np.linspace(0.0, 1.0, 201)
    segments = np.linspace(0.1099, 1.0, analysis.NUM_SEGMENTS + 1)
    designs = {"reference": results["reference"]["design"], **{m: results["methods"][m]["design"] for m in METHODS}}
    with figure_file(path, (11, 7.5), ncols=2, nrows=2) as (_, axes):
        for label, design in designs.items():
            name = LABELS.get(label, label)
            tip = (1 - x ** (1 / design["alpha"])) ** design["p"]                     # Eq. 20's tip shape
            chord = design["c_r"] * (x * (design["inverse_taper"] - 1) + 1) * tip
            axes[0].plot(x, chord, label=name)
            axes[1].plot(x, design["theta_r"] * (1 + x ** design["delta"] * (design["tau"] - 1)), label=name)
            axes[2].stairs(design["w_t_lb_per_ft"], segments, label=name)
            axes[3].stairs(design["w_c_lb_per_ft"], segments, label=name)
        for axis, ylabel in zip(axes, ("chord (ft)", "twist (deg)", "leading-edge weight w_t (lb/ft)",
                                       "cell weight w_c (lb/ft)")):
            axis.set(xlabel="r/R", ylabel=ylabel)
            axis.legend(fontsize=7)


def design_variable_histories(results: dict, path: Path) -> None:
    runs = {LABELS[method]: [entry["design"] for entry in results["methods"][method]["history"]] for method in METHODS}
    design_histories(path, runs, results["methods"]["ks"]["history"][0]["design"],
                     {"member_thickness_root": "walls (mean)", "nonstructural_mass": "w_t, w_c (mean)"})


def stiffness_and_offsets(results: dict, path: Path) -> None:
    """The element stiffnesses of the box (Fig. 14) and x_e per segment (Fig. 17)."""
    designs = {"reference": results["reference"]["values"], **{m: results["methods"][m]["values"] for m in METHODS}}
    with figure_file(path, (11, 7.5), ncols=2, nrows=2) as (_, axes):
        for label, values in designs.items():
            stations = np.linspace(0.1099, 1.0, len(values["EI_flap"]) + 1)
            for axis, name in zip(axes, ("EI_flap", "EI_lag", "GJ")):
                axis.stairs(values[name], stations, label=LABELS.get(label, label))
            axes[3].plot(np.arange(1, analysis.NUM_SEGMENTS + 1), values["x_e"], "o-", label=LABELS.get(label, label))
        for axis, ylabel in zip(axes, ("EI flap (lb ft^2)", "EI lag (lb ft^2)", "GJ (lb ft^2)", "x_e")):
            axis.set(xlabel="r/R" if ylabel != "x_e" else "segment", ylabel=ylabel)
            axis.legend(fontsize=7)


def make_plots(results: dict, out: Path) -> list:
    files = {"objective_histories.png": f_z_m_z_histories, "design_histories.png": design_variable_histories,
             "planform_and_masses.png": planform_and_masses, "stiffness_and_offsets.png": stiffness_and_offsets}
    return draw_figures(results, out, files)
