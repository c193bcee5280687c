"""Lower level of Murugan & Ganguli (2005): composite box beams whose stiffness matches the
upper-level targets (Eq. 23), by genetic algorithm, in the three materials of Table 6; and the
published designs of Tables 7-10 in the same model. The search settings and their reasons are in
README.md (Method). Stiffness is nondimensional over m0 Omega^2 R^4 and mass over m0, the
reference quantities of the ``murugan2005_rotor`` file (6.1879e6 N*m**2 and 6.46 kg/m)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from mdo_rotor.api import (choice, choices, count, laminate_design_problem, load, named_values, run_laminate_design,
                           wall_layup)

from .paper import BOX_BEAM_TABLES as PUBLISHED_TABLES
from .paper import PUBLISHED

INCH = 0.0254                                   # m
PROBLEM = PUBLISHED["box_beam_problem"]         # Eq. 25's walls and the breadth and height bounds
# Table 1's nondimensionalization, from the rotor file (R = 4.94 m, Omega R = 198.12 m/s, m0 = 6.46 kg/m)
_SCALES = load("murugan2005_rotor").reference_scales()
M0 = _SCALES["mass_per_length"]                 # kg/m, reference mass per length
STIFFNESS_REFERENCE = _SCALES["stiffness"]      # m0 Omega^2 R^4, N*m**2

MATERIALS = ("graphite_epoxy", "boron_epoxy", "s_glass_epoxy")          # Table 6
MATERIAL_LABELS = {"graphite_epoxy": "Graphite/epoxy", "boron_epoxy": "Boron/epoxy",
                   "s_glass_epoxy": "S-glass/epoxy"}
TARGET_NAMES = ("EI_flap", "EI_lag", "GJ", "mass")   # EI_y, EI_z, GJ / (m0 Omega^2 R^4), m/m0
STIFFNESS_NAMES = TARGET_NAMES[:3]
PLY_KINDS = (0.0, 45.0, 90.0)                   # group kinds of Eq. (25): 0/0, +45/-45, 90/90

GA_SETTINGS = {"pop_size": 20, "Pc": 0.5, "Pm": 0.01}                    # the paper's
FULL_SEARCH = {"num_runs": 16, "max_gen": 10, "bits": 8, "refine": True}  # assumed (not in the paper)
QUICK_SEARCH = {"num_runs": 3, "max_gen": 6, "bits": 8, "refine": True}


def published_group_counts(table: int, material: str) -> dict:
    """Ply-group counts ``{"0": n_0, "45": n_45, "90": n_90}`` of a published design (theta_2..theta_7):
    the quantity a membrane wall model can identify (stacking order and +-45 sign order cannot be)."""
    if table not in PUBLISHED_TABLES:
        raise ValueError(f"table: expected one of {tuple(PUBLISHED_TABLES)}, got {table!r}")
    theta = PUBLISHED_TABLES[table]["materials"][_check_material(material)]["theta"][1:]
    return {f"{kind:g}": sum(1 for angle in theta if abs(angle) == kind) for kind in PLY_KINDS}


def _check_material(material) -> str:
    return choice(material, MATERIALS, "materials", "material", " (Table 6, with the paper's bounds)")


def check_targets(targets) -> dict:
    """Nondimensional targets ``{"EI_flap", "EI_lag", "GJ", "mass"}`` (stiffness over ``m0 Omega^2 R^4``,
    mass over ``m0``) from a mapping with those keys or a sequence of four values in that order; each
    must be finite and positive."""
    return named_values(targets, TARGET_NAMES, "targets", positive=True, what="nondimensional value")


def dimensional_targets(targets) -> dict:
    """Targets in SI: ``EI_flap``, ``EI_lag``, ``GJ`` (N*m**2) = nondimensional x ``m0 Omega^2 R^4`` and
    ``mass_per_length`` (kg/m) = ``m m0``."""
    targets = check_targets(targets)
    values = {name: targets[name] * STIFFNESS_REFERENCE for name in STIFFNESS_NAMES}
    values["mass_per_length"] = targets["mass"] * M0
    return values


def _box_problem(material: str) -> dict:
    """The wall and dimension settings of the paper's lower level for ``material`` (SI)."""
    width, height = PROBLEM["dimension_bounds_in"][material]
    return {"plies_per_wall": PROBLEM["plies_per_wall"], "ply_thickness": PROBLEM["ply_thickness_in"] * INCH,
            "width_bounds": tuple(value * INCH for value in width),
            "height_bounds": tuple(value * INCH for value in height)}


def _search_settings(quick: bool, overrides: Mapping | None) -> dict:
    settings = {**GA_SETTINGS, **(QUICK_SEARCH if quick else FULL_SEARCH)}
    unknown = set(overrides or {}) - set(settings)
    if unknown:
        raise ValueError(f"search: unknown settings {sorted(unknown)}; the settings are {sorted(settings)}")
    settings.update(overrides or {})
    return settings


def _box_result(targets: dict, group_angles, width: float, height: float, stiffness: dict, objective: float,
                box_mass: float) -> dict:
    """The JSON-serialisable description of one box beam (SI inputs)."""
    dimensional = dimensional_targets(targets)
    layup = wall_layup(group_angles)
    theta = [0.0] + [abs(float(angle)) for angle in group_angles]
    return {
        "width_in": width / INCH, "height_in": height / INCH, "width_m": width, "height_m": height,
        "theta_deg": theta, "group_angles_deg": [float(angle) for angle in group_angles],
        "wall_layup_deg": [float(angle) for angle in layup],
        "group_counts": {f"{kind:g}": sum(1 for angle in group_angles if abs(angle) == kind) for kind in PLY_KINDS},
        "ply_counts": {f"{kind:g}": sum(1 for angle in layup if angle == kind) for kind in (0.0, 45.0, -45.0, 90.0)},
        "stiffness": {name: stiffness[name] / STIFFNESS_REFERENCE for name in STIFFNESS_NAMES},
        "stiffness_dimensional": dict(stiffness),
        "relative_errors": {name: (stiffness[name] - dimensional[name]) / dimensional[name]
                            for name in STIFFNESS_NAMES},
        "objective": objective,
        "box_mass": box_mass,
        "nonstructural_mass": dimensional["mass_per_length"] - box_mass,
        "target_mass": dimensional["mass_per_length"],
    }


def design_box_beam(targets, material: str, *, quick: bool = False, seed: int = 0,
                    search: Mapping | None = None) -> dict:
    """GA box-beam design of one material for nondimensional ``targets`` (:func:`check_targets`).

    Parameters
    ----------
    targets : mapping or sequence
        ``EI_flap``, ``EI_lag``, ``GJ`` over ``m0 Omega^2 R^4`` and ``mass`` over ``m0``.
    material : str
        One of :data:`MATERIALS`.
    quick : bool
        :data:`QUICK_SEARCH` instead of :data:`FULL_SEARCH`.
    seed : int
        Seed of run 0 (run ``k`` uses ``seed + k``).
    search : mapping, optional
        Overrides of the search settings (``num_runs``, ``max_gen``, ``bits``, ``refine``, ``pop_size``,
        ``Pc``, ``Pm``).

    Returns
    -------
    dict
        Breadth and height (``width_in``, ``height_in``, ``width_m``, ``height_m``); ``theta_deg``
        (theta_1..theta_7 as the paper prints them, 45 for a +-45 pair), ``group_angles_deg`` (signed
        codes), ``wall_layup_deg`` (all 26 plies), ``group_counts`` (pairs of 0/45/90) and ``ply_counts``
        (plies per wall at 0/45/-45/90); ``stiffness`` (nondimensional), ``stiffness_dimensional``
        (N*m**2), ``relative_errors`` ((achieved - target)/target); ``objective`` (J, Eq. 23, after
        refinement) and ``ga_objective`` (the GA's best before refinement); ``box_mass``,
        ``nonstructural_mass`` and ``target_mass`` (kg/m); ``history`` with ``best`` and ``mean`` J per
        generation of every run (lists of ``num_runs`` lists of ``max_gen + 1`` values; the GA's
        values, before refinement), ``run_objectives`` and ``best_run``; ``num_evaluations``,
        ``settings`` and ``seed``.
    """
    material = _check_material(material)
    targets = check_targets(targets)
    count(seed, "seed")
    settings = _search_settings(quick, search)
    dimensional = dimensional_targets(targets)
    design = run_laminate_design([dimensional[name] for name in STIFFNESS_NAMES], material, seed=int(seed),
                                 target_mass_per_length=dimensional["mass_per_length"], **_box_problem(material),
                                 **settings)
    result = _box_result(targets, design.group_angles, design.width, design.height, design.stiffness,
                         design.objective, design.box_mass_per_length)
    result.update({
        "material": material, "material_label": MATERIAL_LABELS[material],
        "ga_objective": design.ga_objective,
        "history": {"best": design.history.tolist(), "mean": design.history_mean.tolist()},
        "run_objectives": list(design.run_objectives),
        "best_run": int(np.argmin(design.run_objectives)),
        "num_evaluations": int(design.num_evaluations),
        "settings": dict(settings), "seed": int(seed),
    })
    return result


def design_box_beams(targets, materials=MATERIALS, quick: bool = False, seed: int = 0,
                     search: Mapping | None = None) -> dict:
    """:func:`design_box_beam` for every material of ``materials`` (all three by default).

    Returns
    -------
    dict
        ``targets`` (nondimensional), ``targets_dimensional`` (N*m**2 and kg/m), ``quick``, ``seed``,
        ``stiffness_reference`` (``m0 Omega^2 R^4``, N*m**2), ``m0`` (kg/m), ``dimension_bounds_in``
        (breadth and height bounds per material) and ``materials`` (material -> design).
    """
    targets = check_targets(targets)
    materials = choices(materials, MATERIALS, "materials", "material")
    _search_settings(quick, search)                   # report bad settings before any run
    return {"targets": targets, "targets_dimensional": dimensional_targets(targets), "quick": bool(quick),
            "seed": int(seed), "stiffness_reference": STIFFNESS_REFERENCE, "m0": M0,
            "dimension_bounds_in": {m: [list(b) for b in PROBLEM["dimension_bounds_in"][m]] for m in materials},
            "materials": {m: design_box_beam(targets, m, quick=quick, seed=seed, search=search) for m in materials}}


def evaluate_box_beam(targets, material: str, width: float, height: float, theta) -> dict:
    """A given box beam in the same model: stiffness, errors, J (Eq. 23) and masses for nondimensional
    ``targets``, outer ``width`` and ``height`` (m) and ``theta`` = theta_1..theta_7 (deg, theta_1 = 0;
    45 stands for a +-45 pair). Returns the layout of :func:`design_box_beam` without the search fields."""
    material = _check_material(material)
    targets = check_targets(targets)
    theta = [float(angle) for angle in theta]
    if len(theta) != 7 or theta[0] != 0.0:
        raise ValueError(f"theta: expected theta_1..theta_7 (deg) with theta_1 = 0 (Eq. 25), got {theta!r}")
    dimensional = dimensional_targets(targets)
    problem = laminate_design_problem([dimensional[name] for name in STIFFNESS_NAMES], material,
                                      initial_group_angles=theta[1:], **_box_problem(material))
    problem.setup()
    problem.set_val("width", [width], units="m")
    problem.set_val("height", [height], units="m")
    problem.run_model()
    stiffness = {name: float(problem.get_val(name, units="N*m**2")[0]) for name in STIFFNESS_NAMES}
    result = _box_result(targets, theta[1:], float(width), float(height), stiffness,
                         float(problem.get_val("stiffness_mismatch")[0]),
                         float(problem.get_val("mass_per_length", units="kg/m")[0]))
    result.update({"material": material, "material_label": MATERIAL_LABELS[material]})
    return result


def evaluate_published_designs(tables=tuple(PUBLISHED_TABLES)) -> dict:
    """The published designs of Tables 7-10 in this model (:func:`evaluate_box_beam` at the printed
    breadth, height and angles and the table's target), for side-by-side reporting:
    ``{table: {material: result}}``."""
    evaluated = {}
    for table in tables:
        if table not in PUBLISHED_TABLES:
            raise ValueError(f"tables: expected entries of {tuple(PUBLISHED_TABLES)}, got {table!r}")
        entry = PUBLISHED_TABLES[table]
        evaluated[table] = {material: evaluate_box_beam(entry["target"], material, design["width_in"] * INCH,
                                                        design["height_in"] * INCH, design["theta"])
                            for material, design in entry["materials"].items()}
    return evaluated
