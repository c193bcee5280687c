"""Lower level of Murugan & Ganguli (2005): composite box beams whose stiffness matches the
upper-level targets (Eq. 23), by genetic algorithm, in the three materials of Table 6; and the
published designs of Tables 7-10 in the same model. The search settings and their reasons are in
README.md (Method). Stiffness is nondimensional over m0 Omega^2 R^4 and mass over m0, the
reference quantities of the ``murugan2005_rotor`` file (6.1879e6 N*m**2 and 6.46 kg/m)."""

from __future__ import annotations

from collections.abc import Mapping

from mdo_rotor.api import (choice, choices, count, design_summary, evaluate_laminate_design, group_counts, load,
                           named_values, run_laminate_design, with_overrides)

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

GA_SETTINGS = {"pop_size": 20, "Pc": 0.5, "Pm": 0.01}                    # the paper's
FULL_SEARCH = {"num_runs": 16, "max_gen": 10, "bits": 8, "refine": True}  # assumed (not in the paper)
QUICK_SEARCH = {"num_runs": 3, "max_gen": 6, "bits": 8, "refine": True}


def published_group_counts(table: int, material: str) -> dict:
    """Ply-group counts ``{"0": n_0, "45": n_45, "90": n_90}`` of a published design (theta_2..theta_7):
    the quantity a membrane wall model can identify (stacking order and +-45 sign order cannot be)."""
    if table not in PUBLISHED_TABLES:
        raise ValueError(f"table: expected one of {tuple(PUBLISHED_TABLES)}, got {table!r}")
    theta = PUBLISHED_TABLES[table]["materials"][_check_material(material)]["theta"][1:]
    return {f"{angle:g}": number for angle, number in group_counts(theta).items()}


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
    return with_overrides({**GA_SETTINGS, **(QUICK_SEARCH if quick else FULL_SEARCH)}, overrides, "search")


def _box_result(targets: dict, design, material: str) -> dict:
    """One box beam for results.json (:func:`~mdo_rotor.api.design_summary`), with breadth and
    height in inches, theta_1..theta_7 as printed and the stiffness over m0 Omega^2 R^4."""
    summary = design_summary(design, STIFFNESS_REFERENCE)
    return {"width_in": summary["width_m"] / INCH, "height_in": summary["height_m"] / INCH,
            "theta_deg": [0.0] + [abs(angle) for angle in summary["group_angles_deg"]], **summary,
            "target_mass": dimensional_targets(targets)["mass_per_length"], "material": material,
            "material_label": MATERIAL_LABELS[material]}


def design_box_beam(targets, material: str, *, quick: bool = False, seed: int = 0,
                    search: Mapping | None = None) -> dict:
    """GA box-beam design (:func:`~mdo_rotor.api.run_laminate_design`, run ``k`` seeded
    ``seed + k``) of one of :data:`MATERIALS` for nondimensional ``targets``
    (:func:`check_targets`), with :data:`QUICK_SEARCH` or :data:`FULL_SEARCH` and the overrides
    ``search``: :func:`~mdo_rotor.api.design_summary` with breadth and height in inches,
    ``theta_deg`` (theta_1..theta_7 as printed, 45 for a +-45 pair), the target mass, the
    material, ``settings`` and ``seed``."""
    material = _check_material(material)
    targets = check_targets(targets)
    count(seed, "seed")
    settings = _search_settings(quick, search)
    dimensional = dimensional_targets(targets)
    design = run_laminate_design([dimensional[name] for name in STIFFNESS_NAMES], material, seed=int(seed),
                                 target_mass_per_length=dimensional["mass_per_length"], **_box_problem(material),
                                 **settings)
    return {**_box_result(targets, design, material), "settings": dict(settings), "seed": int(seed)}


def design_box_beams(targets, materials=MATERIALS, quick: bool = False, seed: int = 0,
                     search: Mapping | None = None) -> dict:
    """:func:`design_box_beam` for every material of ``materials`` (all three by default), with
    the targets (nondimensional and SI), ``stiffness_reference`` (N*m**2), ``m0`` (kg/m) and the
    breadth and height bounds (in)."""
    targets = check_targets(targets)
    materials = choices(materials, MATERIALS, "materials", "material")
    _search_settings(quick, search)                   # report bad settings before any run
    return {"targets": targets, "targets_dimensional": dimensional_targets(targets), "quick": bool(quick),
            "seed": int(seed), "stiffness_reference": STIFFNESS_REFERENCE, "m0": M0,
            "dimension_bounds_in": {m: [list(b) for b in PROBLEM["dimension_bounds_in"][m]] for m in materials},
            "materials": {m: design_box_beam(targets, m, quick=quick, seed=seed, search=search) for m in materials}}


def evaluate_box_beam(targets, material: str, width: float, height: float, theta) -> dict:
    """A given box beam (outer ``width`` and ``height`` in m, ``theta`` = theta_1..theta_7 in deg
    with theta_1 = 0) in the same model, for nondimensional ``targets``: the layout of
    :func:`design_box_beam` without the search fields."""
    material = _check_material(material)
    targets = check_targets(targets)
    theta = [float(angle) for angle in theta]
    if len(theta) != 7 or theta[0] != 0.0:
        raise ValueError(f"theta: expected theta_1..theta_7 (deg) with theta_1 = 0 (Eq. 25), got {theta!r}")
    dimensional = dimensional_targets(targets)
    design = evaluate_laminate_design([dimensional[name] for name in STIFFNESS_NAMES], material, theta[1:], width,
                                      height, target_mass_per_length=dimensional["mass_per_length"],
                                      **_box_problem(material))
    return _box_result(targets, design, material)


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
