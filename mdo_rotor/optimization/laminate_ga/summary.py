"""A box-beam design described for a results file: JSON-ready, the counts keyed by angle."""

from __future__ import annotations

import numpy as np

from .layup import group_counts, ply_counts


def _by_angle(counts: dict) -> dict:
    return {f"{angle:g}": number for angle, number in counts.items()}        # JSON keys "0", "45", ...


def design_summary(design, stiffness_reference: float | None = None) -> dict:
    """A :class:`~.problem.LaminateDesign`, or the fields :func:`~.problem.evaluate_laminate_design`
    returns, as plain numbers: ``width_m``, ``height_m``,
    ``group_angles_deg``, ``wall_layup_deg``, ``group_counts`` and ``ply_counts`` (keyed
    ``"0"``, ``"45"``, ...), ``stiffness_dimensional`` (N*m**2) and, with a
    ``stiffness_reference`` (N*m**2, for example m0 Omega^2 R^4), ``stiffness`` over it;
    ``relative_errors``, ``objective`` (Eq. 23), ``box_mass`` and ``nonstructural_mass`` (kg/m,
    None without a target mass); for a searched design also ``ga_objective`` (before any
    refinement), ``history`` (``best`` and ``mean`` Eq. 23 per generation of every run),
    ``run_objectives``, ``best_run`` and ``num_evaluations``."""
    searched = not isinstance(design, dict)
    if searched:
        design, search = design.evaluation(), design
    summary = {"width_m": design["width"], "height_m": design["height"],
               "group_angles_deg": [float(angle) for angle in design["group_angles"]],
               "wall_layup_deg": [float(angle) for angle in design["ply_angles"]],
               "group_counts": _by_angle(group_counts(design["group_angles"])),
               "ply_counts": _by_angle(ply_counts(design["ply_angles"])),
               "stiffness_dimensional": dict(design["stiffness"]), "relative_errors": dict(design["relative_errors"]),
               "objective": design["objective"], "box_mass": design["box_mass_per_length"],
               "nonstructural_mass": design["nonstructural_mass_per_length"]}
    if stiffness_reference is not None:
        summary["stiffness"] = {name: value / stiffness_reference for name, value in design["stiffness"].items()}
    if searched:
        summary.update(ga_objective=search.ga_objective,
                       history={"best": search.history.tolist(), "mean": search.history_mean.tolist()},
                       run_objectives=list(search.run_objectives), best_run=int(np.argmin(search.run_objectives)),
                       num_evaluations=int(search.num_evaluations))
    return summary
