"""Loads and exact maxima for the strain surrogate of Schank (2008), ch. 5 (:mod:`strain_ann`):
the names and units of the six loads and seven responses, the thesis' published numbers (read
from ``mdo_rotor/data/surrogates/schank2008_strain_surrogate.yaml`` by
:mod:`strain_ann_reference`), the load box of Table 15, the sampling of section 5.4.2 (CCD,
Latin hypercube, random validation cases) and the exact maxima of the section recovery.

Arrays: loads (n_cases, 6) in N and N*m, in the order of ``LOAD_NAMES``; maxima (n_cases, 7)
(strain, dimensionless) in the order of ``RESPONSES``, that of ``SectionStrainComp.max_strain``;
gradients (n_cases, 7, 6) in 1/N and 1/(N*m).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units
from smt.sampling_methods import LHS

from ...specs import BoxBeamSection, load
from ...utils.experimental_designs import central_composite_design, coded_scale
from ..structures.recovery import STRAIN_COMPONENTS
from ..structures.section_strain_comp import LOAD_INPUTS, SectionStrainComp
from .strain_ann_reference import read_strain_surrogate_reference

LOAD_NAMES = tuple(name for name, _, _ in LOAD_INPUTS)
LOAD_UNITS = tuple(units for _, units, _ in LOAD_INPUTS)
RESPONSES = STRAIN_COMPONENTS + ("von_mises",)
NUM_LOADS, NUM_RESPONSES = len(LOAD_NAMES), len(RESPONSES)

# The thesis' published numbers, from the data file (module docstring).
SCHANK2008 = read_strain_surrogate_reference(LOAD_NAMES, RESPONSES)
THESIS_LOAD_RANGES = SCHANK2008.load_ranges                    # Table 15: name -> (lower, upper, units)
THESIS_CCD_CASES, THESIS_LHS_CASES, THESIS_VALIDATION_CASES = (
    SCHANK2008.ccd_cases, SCHANK2008.lhs_cases, SCHANK2008.validation_cases)    # section 5.4.2
THESIS_TABLE_16 = SCHANK2008.table_16      # name -> (hidden nodes, fit std, overall std), microstrain
THESIS_HIDDEN_NODES = SCHANK2008.hidden_nodes
THESIS_TEXT_VON_MISES_FIT_STD, THESIS_VON_MISES_BAND = (
    SCHANK2008.text_von_mises_fit_std, SCHANK2008.von_mises_band)              # section 5.4.3, microstrain


def thesis_load_ranges() -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds (6,) of Table 15 in N and N*m, in ``LOAD_NAMES`` order."""
    lower, upper = [], []
    for name, units in zip(LOAD_NAMES, LOAD_UNITS):
        low, high, thesis_units = THESIS_LOAD_RANGES[name]
        lower.append(convert_units(low, thesis_units, units))
        upper.append(convert_units(high, thesis_units, units))
    return np.array(lower), np.array(upper)


def schank2008_rsta69_section() -> BoxBeamSection:
    """The built-in stand-in (``schank2008_rsta69_standin``) for the thesis' RSTA 69.75 section
    (Table 14: IM7/BMI, 50 plies of +-30, +-20 and +-60 deg; the VABS mesh is not published): a
    6 x 2 in graphite/epoxy box of 50 plies per wall, its dimensions and ply split invented (see
    its assumptions: ``mdo-rotor check schank2008_rsta69_standin --json``)."""
    return load("schank2008_rsta69_standin", "section")


def _check_bounds(lower, upper) -> tuple[np.ndarray, np.ndarray]:
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    if lower.shape != (NUM_LOADS,) or upper.shape != (NUM_LOADS,):
        raise ValueError(f"load bounds must have {NUM_LOADS} entries ({', '.join(LOAD_NAMES)}), got shapes "
                         f"{lower.shape} and {upper.shape}")
    if not (np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))):
        raise ValueError("load bounds must be finite")
    bad = np.flatnonzero(upper <= lower)
    if bad.size:
        raise ValueError(f"upper load bound must exceed the lower one; '{LOAD_NAMES[bad[0]]}' has "
                         f"[{lower[bad[0]]:g}, {upper[bad[0]]:g}]")
    return lower, upper


def _check_count(name, value, minimum=1) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def as_loads(loads) -> np.ndarray:
    """Loads as an array (n_cases, 6); one case may be given as a vector of 6."""
    loads = np.asarray(loads, dtype=float)
    if loads.ndim == 1 and loads.size == NUM_LOADS:
        loads = loads[None, :]
    if loads.ndim != 2 or loads.shape[1] != NUM_LOADS:
        raise ValueError(f"loads must have shape (n_cases, {NUM_LOADS}) with columns {', '.join(LOAD_NAMES)}; "
                         f"got shape {loads.shape}")
    if not np.all(np.isfinite(loads)):
        raise ValueError("loads must be finite")
    return loads


def ccd_loads(lower, upper) -> np.ndarray:
    """The thesis' CCD over the load box (n, 6), ``n = 2^(6-1) + 2*6`` (``THESIS_CCD_CASES``): the
    resolution-V half fraction of the corners and the face-centred axial points, no centre run,
    so that every run lies on the bounds of the ranges."""
    lower, upper = _check_bounds(lower, upper)
    coded = central_composite_design(NUM_LOADS, alpha="face_centered", center_points=0, fraction="resolution_v")
    center, half_range = coded_scale(lower, upper, alpha=1.0, bounds_at="axial")
    return center + half_range * coded


def lhs_loads(lower, upper, num_cases: int = THESIS_LHS_CASES, seed: int = 0) -> np.ndarray:
    """Latin-hypercube loads (num_cases, 6), each range cut into ``num_cases`` equal bins with one
    case per bin, the spread improved by the maximin criterion (SMT ``LHS``; the thesis used
    MATLAB's distance-optimized design)."""
    lower, upper = _check_bounds(lower, upper)
    num_cases = _check_count("num_cases", num_cases)
    return LHS(xlimits=np.column_stack([lower, upper]), criterion="maximin", seed=seed)(num_cases)


def random_loads(lower, upper, num_cases: int = THESIS_VALIDATION_CASES, seed: int = 1) -> np.ndarray:
    """Uniformly random loads (num_cases, 6) within the ranges: the thesis' validation cases."""
    lower, upper = _check_bounds(lower, upper)
    num_cases = _check_count("num_cases", num_cases)
    return lower + (upper - lower) * np.random.default_rng(seed).random((num_cases, NUM_LOADS))


def training_loads(lower, upper, num_lhs: int = THESIS_LHS_CASES, seed: int = 0) -> np.ndarray:
    """CCD followed by LHS cases, (THESIS_CCD_CASES + num_lhs, 6)."""
    return np.vstack([ccd_loads(lower, upper), lhs_loads(lower, upper, num_lhs, seed)])


def exact_max_strains(section, loads, points_per_wall: int = 21) -> tuple[np.ndarray, np.ndarray]:
    """Maxima over the section of each |strain component| and of the von Mises strain (n, 7), and
    their gradients with respect to the loads (n, 7, 6), from ``SectionStrainComp`` (all cases in
    one vectorized evaluation; the gradients are its analytic partials)."""
    loads = as_loads(loads)
    num_cases = loads.shape[0]
    problem = om.Problem(reports=False)
    comp = problem.model.add_subsystem(
        "section", SectionStrainComp(section=section, num_cases=num_cases, points_per_wall=points_per_wall))
    problem.setup()
    for j, name in enumerate(LOAD_NAMES):
        problem.set_val(f"section.{name}", loads[:, j])
    problem.run_model()
    maxima = problem.get_val("section.max_strain").copy()
    # Each case's maxima depend on its own loads only: the partials are (n, 7) per load.
    partials = {}
    comp.compute_partials({name: loads[:, j] for j, name in enumerate(LOAD_NAMES)}, partials)
    gradients = np.stack([partials["max_strain", name].reshape(num_cases, NUM_RESPONSES) for name in LOAD_NAMES],
                         axis=-1)
    return maxima, gradients


__all__ = [
    "LOAD_NAMES", "LOAD_UNITS", "NUM_LOADS", "NUM_RESPONSES", "RESPONSES", "SCHANK2008", "THESIS_CCD_CASES",
    "THESIS_HIDDEN_NODES", "THESIS_LHS_CASES", "THESIS_LOAD_RANGES", "THESIS_TABLE_16",
    "THESIS_TEXT_VON_MISES_FIT_STD", "THESIS_VALIDATION_CASES", "THESIS_VON_MISES_BAND", "as_loads", "ccd_loads",
    "exact_max_strains", "lhs_loads", "random_loads", "schank2008_rsta69_section", "thesis_load_ranges",
    "training_loads",
]
