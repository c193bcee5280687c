"""Formulation check of Murugan & Ganguli (2005): the printed response surfaces (Eqs. 15-21)
re-optimized exactly, against Table 5, the unconstrained optimum of the text and Table 2 (README.md,
Method). Percent changes are surface predictions, ``100 (y(x*)/b0 - 1)``."""

from __future__ import annotations

import copy
import dataclasses

import numpy as np

from mdo_rotor.api import (QuadraticResponseSurface, changes_from_intercepts, fraction, positive,
                           reoptimize_printed_surfaces)

from .paper import ALLOWANCE, BASELINE, DESIGN_VARIABLES, NAMES, OPTIMA, PUBLISHED, SPACES, TABLE_5, printed_surfaces

CONSTRAINED_RESPONSES = ("J_v", "J_d1", "J_d2")             # g1, g2, g3 of Eq. (14)
STABILITY_CASES = (None, 0.05, 0.10, 0.15, 0.20, 0.25)      # None: unconstrained


def _named(values) -> dict:
    """Physical values keyed by the short names (EI_flap, EI_lag, GJ, mass)."""
    return {NAMES[name]: float(value) for name, value in zip(DESIGN_VARIABLES, values)}


def optimise_stability(c=None, *, constrained_responses=CONSTRAINED_RESPONSES, num_starts: int = 20, seed: int = 0,
                       gj_half_range: float | None = None) -> dict:
    """Maximise Eq. (18) on the printed stability surfaces, unconstrained (``c=None``) or subject to
    Eq. (14) with growth ``c`` (a fraction: 0.05 for 5 %) on ``constrained_responses``.

    Returns ``case``, ``c``, ``constrained_responses``; ``coded_optimum`` (x1..x4) and ``optimum``
    (physical, by short name); ``rs_values`` and ``rs_percent_change`` (RS-predicted, of J_s, J_v,
    J_d1, J_d2); ``active_constraints``; multi-start counts; and, for the cases the paper reports,
    ``published`` (its row) with ``comparison`` (:func:`~mdo_rotor.api.printed_agreement`) and
    ``rs_at_published_optimum`` (the surfaces at the printed optimum, coded and percent changes).
    """
    c = fraction(c, "c", ALLOWANCE, allow_none=True)
    unknown = set(constrained_responses) - set(CONSTRAINED_RESPONSES)
    if isinstance(constrained_responses, str) or unknown:
        raise ValueError(f"constrained_responses: expected names from {CONSTRAINED_RESPONSES}, "
                         f"got {constrained_responses!r}")
    surfaces = printed_surfaces("stability", gj_half_range)
    space = dataclasses.replace(SPACES["stability"], scale=tuple(surfaces["J_s"].half_range))   # their coding
    limits = {} if c is None else {name: (1.0 + c) * surfaces[name].coefficients[0]
                                   for name in CONSTRAINED_RESPONSES if name in constrained_responses}
    published = OPTIMA["stability_unconstrained"] if c is None else TABLE_5.get(round(c, 6))
    found = reoptimize_printed_surfaces(surfaces, "J_s", space, names=list(NAMES.values()), maximize=True,
                                        limits=limits, printed=published and published["design"],
                                        num_starts=num_starts, seed=seed)
    return {"case": "unconstrained" if c is None else f"c = {100 * c:g} %", "c": c,
            "constrained_responses": sorted(limits, key=CONSTRAINED_RESPONSES.index), **found,
            "gj_half_range": float(surfaces["J_s"].half_range[2]),
            **({} if published is None else {"published": copy.deepcopy(published)})}


def stability_check(cases=STABILITY_CASES, *, num_starts: int = 20, seed: int = 0,
                    gj_half_range: float | None = None) -> dict:
    """:func:`optimise_stability` for every case (None: unconstrained; fractions c): ``cases``;
    ``alternatives``, the c = 5 % problem without the J_d2 constraint g3 (Table 5's c = 5 % row
    violates it on the printed surfaces); per case ``matches`` (the design rounds to the printed
    one) and ``within_one_unit`` (within one unit of the last printed digit)."""
    results = [optimise_stability(c, num_starts=num_starts, seed=seed, gj_half_range=gj_half_range) for c in cases]
    alternative = optimise_stability(0.05, constrained_responses=("J_v", "J_d1"), num_starts=num_starts, seed=seed,
                                     gj_half_range=gj_half_range)
    alternative["case"] = "c = 5 %, g3 (J_d2) dropped"
    return {"cases": results, "alternatives": [alternative],
            "matches": {r["case"]: r["comparison"]["all_match"] for r in results if "comparison" in r},
            "within_one_unit": {r["case"]: r["comparison"]["all_within_one_unit"]
                                for r in results if "comparison" in r}}


def minimise_vibration_surface(bound: float = SPACES["vibration"].bound, *, num_starts: int = 20,
                               seed: int = 0) -> dict:
    """The vibration problem (Eqs. 10-11) on the printed surfaces: minimise Eq. (15) subject to
    Eqs. (16)-(17) at most their baseline values, in the coded box ``[-bound, bound]^4``.

    Returns ``coded_optimum``, ``optimum`` (physical), ``rs_values`` and ``rs_percent_change``."""
    bound = positive(bound, "bound", "a positive coded half-width")
    surfaces = printed_surfaces("vibration")
    space = dataclasses.replace(SPACES["vibration"], bound=bound, scale=tuple(surfaces["J_v"].half_range))
    limits = {name: surfaces[name].coefficients[0] for name in ("J_d1", "J_d2")}
    found = reoptimize_printed_surfaces(surfaces, "J_v", space, names=list(NAMES.values()), limits=limits,
                                        num_starts=num_starts, seed=seed)
    return {"bound": bound, **{key: found[key] for key in ("coded_optimum", "optimum", "rs_values",
                                                           "rs_percent_change", "num_starts", "num_at_best")}}


def vibration_surface_check(*, bounds=(1.0, 2.0), num_starts: int = 20, seed: int = 0) -> dict:
    """Why Eqs. (15)-(17) cannot be the surfaces behind Table 2 (seed 002 digest, section 5.1):
    ``table_2_optimum`` and, for the exact and the printed GJ coding, its coded point and the
    surfaces there (``at_table_2``); each surface's coded Hessian eigenvalues and definiteness; the
    constrained minimum of Eq. (15) in each coded box of ``bounds``; ``negative_J_v_at_table_2``."""
    point = np.array([float(v) for v in OPTIMA["vibration"]["design"]])
    at_table_2 = {}
    printed_gj = PUBLISHED["design_spaces"]["printed_gj_half_range"]
    for label, gj in (("exact_gj_coding", None), ("printed_gj_coding", printed_gj)):
        surfaces = printed_surfaces("vibration", gj)
        values = {name: float(s(point)) for name, s in surfaces.items()}
        at_table_2[label] = {"gj_half_range": float(surfaces["J_v"].half_range[2]),
                             "coded": [float(v) for v in surfaces["J_v"].coded(point)],
                             "rs_values": values, "rs_percent_change": changes_from_intercepts(surfaces, values)}
    hessians = {}
    for name, entry in PUBLISHED["surfaces"]["vibration"].items():
        coded_surface = QuadraticResponseSurface(entry["coefficients"], [f"x{i + 1}" for i in range(4)])
        hessians[name] = {"eigenvalues": np.linalg.eigvalsh(coded_surface.hessian()).tolist(),
                          "definiteness": coded_surface.definiteness()}
    minima = [minimise_vibration_surface(bound, num_starts=num_starts, seed=seed) for bound in bounds]
    return {"table_2_optimum": _named(point), "at_table_2": at_table_2, "hessians": hessians,
            "constrained_minima": minima,
            "negative_J_v_at_table_2": bool(at_table_2["exact_gj_coding"]["rs_values"]["J_v"] < 0.0),
            "paper_reduction": OPTIMA["vibration"]["change_percent"]["J_v"]}


def run_formulation_check(*, num_starts: int = 20, seed: int = 0) -> dict:
    """Both checks: ``{"stability": stability_check(...), "vibration": vibration_surface_check(...),
    "settings": {...}}``, JSON-serialisable."""
    return {"stability": stability_check(num_starts=num_starts, seed=seed),
            "vibration": vibration_surface_check(num_starts=num_starts, seed=seed),
            "settings": {"num_starts": int(num_starts), "seed": int(seed), "baseline": list(BASELINE),
                         "half_ranges": {name: list(space.scale) for name, space in SPACES.items()},
                         "coded_bounds": {name: space.bound for name, space in SPACES.items()},
                         "optimizer": "SLSQP (om.ScipyOptimizeDriver, tol 1e-12)"}}
