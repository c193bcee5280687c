"""Figures of study A from its results: the objective histories per cycle (the report's Figs. 6-7),
the spanwise chord, lag stiffness, nonstructural weight and centrifugal stress of the reference and
the three optima (Figs. 2-4), and the Pareto front with the three optima on it (beyond the report)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mdo_rotor.api import design_histories, draw_figures, figure_file, load, objective_histories

from . import analysis
from .paper import METHODS

LABELS = {"reference": "reference", "global_criterion": "global criterion", "min_sum_beta": "Min Sum-beta",
          "ks": "K-S"}


def _own_runs(results: dict) -> dict:
    """Each formulation's recorded cycles (the global criterion: its own run, after the pre-runs)."""
    return {LABELS[method]: [entry for entry in results["methods"][method]["history"]
                             if method != "global_criterion" or entry["run"] == "global criterion"]
            for method in METHODS}


def f_histories(results: dict, path: Path) -> None:
    """f_z and f_x over their reference values, cycle by cycle, for each formulation."""
    objective_histories(path, _own_runs(results), results["reference"]["loads"],
                        {"f_z": "4/rev vertical root shear", "f_x": "3/rev in-plane root shear"})


def spanwise_properties(results: dict, path: Path) -> None:
    """Chord (Eq. 7), lag stiffness EI_xx (Eq. 9), nonstructural weight per segment and the
    segment centrifugal stress of the reference and the optima."""
    rotor = load(analysis.ROTOR)
    r_over_R = np.linspace(rotor.structural_root / rotor.radius, 1.0, 60)
    segments = np.linspace(rotor.structural_root / rotor.radius, 1.0, analysis.NUM_SEGMENTS + 1)
    designs = {"reference": (results["reference"]["design"], results["reference"]["values"]),
               **{method: (results["methods"][method]["design"], results["methods"][method]["values"])
                  for method in METHODS}}
    with figure_file(path, (11, 7.5), ncols=2, nrows=2) as (_, axes):
        for label, (design, values) in designs.items():
            chord_ratio = r_over_R * (design["inverse_taper"] - 1.0) + 1.0
            axes[0].plot(r_over_R, design["c_r"] * chord_ratio, label=LABELS[label])
            axes[1].plot(r_over_R, design["EI_xxr"] * chord_ratio**4, label=LABELS[label])
            axes[2].stairs(design["nonstructural_weight_lb_per_ft"], segments, label=LABELS[label])
            axes[3].plot(segments[:-1], np.asarray(values["segment_stress_lb_per_ft2"]) / 1e6, "o-",
                         label=LABELS[label])
        axes[3].axhline(analysis.PUBLISHED["allowable_stress_lb_per_ft2"] / 1e6, color="grey", linestyle="--",
                        label="allowable")
        for axis, ylabel in zip(axes, ("chord (ft)", "EI_xx, lag (lb ft^2)", "nonstructural weight (lb/ft)",
                                       "centrifugal stress (10^6 lb/ft^2)")):
            axis.set(xlabel="r/R", ylabel=ylabel)
            axis.legend(fontsize=7)


def pareto_front(results: dict, path: Path) -> None:
    """The epsilon-constraint front of f_z and f_x (over their reference values) with the three
    formulations' optima and the reference."""
    points = [p for p in results["pareto_front"]["points"] if p["max_constraint_violation"] <= 1e-3]
    with figure_file(path, (6.5, 5)) as (_, axis):
        axis.plot([1 + p["objective_change_percent"]["f_x"] / 100 for p in points],
                  [1 + p["objective_change_percent"]["f_z"] / 100 for p in points], "k.-",
                  label="front (epsilon constraint)")
        for method in METHODS:
            change = results["methods"][method]["objective_change_percent"]
            axis.plot(1 + change["f_x"] / 100, 1 + change["f_z"] / 100, "o", markersize=8, label=LABELS[method])
        axis.plot(1.0, 1.0, "s", color="grey", label="reference")
        axis.set(xlabel="f_x / reference (3/rev in-plane root shear)", ylabel="f_z / reference (4/rev vertical)",
                 title="What each formulation trades")
        axis.legend(fontsize=8)


def design_variable_histories(results: dict, path: Path) -> None:
    """Each design variable over the reference, cycle by cycle, for each formulation."""
    runs = {label: [entry["design"] for entry in cycles] for label, cycles in _own_runs(results).items()}
    reference = results["methods"]["ks"]["history"][0]["design"]            # every run starts there
    design_histories(path, runs, reference, {"chord_root": "c_r", "chord_taper_ratio": "inverse taper",
                                             "EI_lag_root": "EI_xxr", "EI_flap_root": "EI_zzr", "GJ_root": "GJ_r",
                                             "gyration_radius_root": "k_r", "nonstructural_mass": "w (mean)"})


def make_plots(results: dict, out: Path) -> list:
    """The figures into ``out``; returns their file names."""
    files = {"objective_histories.png": f_histories, "design_histories.png": design_variable_histories,
             "spanwise_properties.png": spanwise_properties, "pareto_front.png": pareto_front}
    return draw_figures(results, out, files)
