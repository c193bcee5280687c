"""Formulation check of Murugan & Ganguli (2005): the printed response surfaces re-optimised exactly.

Seed 002 (S. Murugan and R. Ganguli, "Aeroelastic Stability Enhancement and Vibration Suppression in a
Composite Helicopter Rotor", Journal of Aircraft 42(4), 2005) prints its quadratic response surfaces
(RS, Eq. 5) in coded variables ``x1..x4`` = ``EI_y, EI_z, GJ, m`` (stiffness over ``m0 Omega^2 R^4``,
mass over ``m0``). Their optima depend only on the printed coefficients, so they can be reproduced
without the paper's aeroelastic code:

1. Stability (Eqs. 12-14, 18-21, 22): maximise the lag damping ``J_s`` (Eq. 18) in the +-25 % box,
   unconstrained, and with ``J_v, J_d1, J_d2`` (Eqs. 19-21) at most ``(1 + c)`` times their baseline
   values for ``c = 5, 10, 15, 20, 25 %`` (Eq. 14; Eq. 22 is ``c = 5 %``). SLSQP
   (``om.ScipyOptimizeDriver``) on :class:`ResponseSurfaceComp` with seeded multi-starts; the result is
   compared with Table 5 and the unconstrained optimum printed in the text.
2. Vibration (Eqs. 15-17): the surfaces evaluated at the Table 2 optimum, their Hessians, and the
   minimum of Eq. (15) subject to Eqs. (16)-(17) (Eqs. 10-11), which show that Eq. (15) as printed
   cannot have produced Table 2 (a norm of hub loads cannot be negative).

Coding (text after Eq. 17; seed 002 digest, section 1.5): ``EI_y = 0.0027 x1 + 0.0108``,
``EI_z = 0.0067 x2 + 0.0268``, ``GJ = 0.0015375 x3 + 0.00615`` (the exact 25 %, printed rounded as
0.0015; either value gives the same coded optimum), and ``m = 0.05 x4 + 1`` for the vibration surfaces
(bounds ``x in [-2, 2]^4``, the CCD axial distance, inferred from Table 2) but ``m = 0.25 x4 + 1`` for
the stability surfaces (the text: "+-25 % from the baseline value for each design variable", bounds
``x in [-1, 1]^4``; the unconstrained optimum ``m = 0.75`` is -25 %).

Percent changes are RS predictions, ``100 (y(x*)/b0 - 1)`` with ``b0`` the surface's centre value.
Table 5's percent columns are the paper's analysis-verified values (its J_d1 increase exceeds c for
c = 5 and 10 %), so they are reported beside the RS predictions, not compared with them.

Every public function returns plain dicts, lists, floats and strings (JSON-serialisable).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from mdo_rotor.components.surrogates.response_surface import QuadraticResponseSurface
from mdo_rotor.components.surrogates.response_surface_comp import ResponseSurfaceComp

DESIGN_VARIABLES = ("EI_flap", "EI_lag", "GJ", "mass")     # x1..x4: EI_y, EI_z, GJ / (m0 Omega^2 R^4), m/m0
BASELINE = (0.0108, 0.0268, 0.00615, 1.0)                   # Table 1
GJ_HALF_RANGE = 0.0015375                                   # exact 25 % of 0.00615 (printed 0.0015)
PRINTED_GJ_HALF_RANGE = 0.0015
HALF_RANGES = {"vibration": (0.0027, 0.0067, GJ_HALF_RANGE, 0.05),     # +-25 % stiffness, +-5 % mass
               "stability": (0.0027, 0.0067, GJ_HALF_RANGE, 0.25)}     # +-25 % of every variable
CODED_BOUNDS = {"vibration": 2.0, "stability": 1.0}         # half-width of the box in coded variables

# Printed coefficients, in the order [b0, b1, b2, b3, b4, b12, b13, b14, b23, b24, b34, b11, b22, b33, b44]
# (QuadraticResponseSurface's order); Eq. (16) prints the x1 x4 term as "0.3481(x4x1)".
PUBLISHED_SURFACES = {
    "vibration": {
        "J_v": (15, (0.2094, -0.2498, 0.1526, -0.0912, -0.3304, -0.2595, 0.1511, 0.3460, -0.2440, -0.2447,
                     0.1750, 0.0858, 0.0766, 0.0880, 0.0904)),
        "J_d1": (16, (3.2547, -0.3910, 0.8935, -0.2026, -0.2714, -0.3762, 0.1918, 0.3481, -0.0985, -0.5074,
                      0.3270, 0.0821, 0.2508, 0.0525, 0.0721)),
        "J_d2": (17, (0.8693, -0.0167, 0.1581, -0.0769, -0.1277, -0.1759, 0.1597, 0.2023, -0.1428, -0.2319,
                      0.0743, 0.0287, 0.0302, 0.0218, 0.0244)),
    },
    "stability": {
        "J_s": (18, (0.61, -0.0983, 0.125, -0.0442, -0.1858, -0.0013, 0.0163, 0.045, -0.035, -0.0337, 0.0338,
                     0.0092, 0.0079, 0.0117, -0.0171)),
        "J_v": (19, (0.0713, -0.0183, -0.0173, -0.0201, -0.0367, 0.0342, 0.0359, 0.0037, 0.0207, 0.0073,
                     -0.0104, 0.0027, 0.008, 0.0122, 0.0267)),
        "J_d1": (20, (1.4804, -0.1749, 1.0696, 0.0207, -1.5929, -0.0791, -0.0039, 0.0907, 0.0420, -0.9361,
                      -0.0238, 0.0458, 0.2243, 0.0624, 0.7696)),
        "J_d2": (21, (0.6657, -0.0568, -0.0159, 0.0004, 0.0031, 0.0184, 0.0233, 0.0096, -0.0018, 0.0515,
                      0.0114, -0.0002, 0.0048, -0.0065, -0.0422)),
    },
}
CONSTRAINED_RESPONSES = ("J_v", "J_d1", "J_d2")             # g1, g2, g3 of Eq. (14)

# Table 5 (percent changes from the baseline, analysis-verified) and the optimum [EI_y, EI_z, GJ, m] as
# printed (strings keep the printed digits). The unconstrained optimum and its changes are in the text
# ("an increase of 125 %", "59 % increase in the vibration level", "275 % increase in the blade root
# dynamic stresses", which the paper does not split into J_d1 and J_d2).
TABLE_5 = {
    0.05: {"damping_increase": 6.56, "J_v": -15.70, "J_d1": 12.32, "J_d2": -7.62,
           "optimum": ("0.0081", "0.0335", "0.0051", "1.1847")},
    0.10: {"damping_increase": 9.84, "J_v": -15.41, "J_d1": 13.79, "J_d2": -7.33,
           "optimum": ("0.0081", "0.0335", "0.0050", "1.1728")},
    0.15: {"damping_increase": 11.48, "J_v": -14.35, "J_d1": 15.27, "J_d2": -7.17,
           "optimum": ("0.0081", "0.0335", "0.0049", "1.1616")},
    0.20: {"damping_increase": 16.39, "J_v": -13.28, "J_d1": 17.21, "J_d2": -7.04,
           "optimum": ("0.0081", "0.0335", "0.0048", "1.1508")},
    0.25: {"damping_increase": 19.67, "J_v": -12.21, "J_d1": 18.91, "J_d2": -6.92,
           "optimum": ("0.0081", "0.0335", "0.0047", "1.1405")},
}
UNCONSTRAINED_PUBLISHED = {"damping_increase": 125.0, "J_v": 59.0, "dynamic_stresses": 275.0,
                           "optimum": ("0.0081", "0.0335", "0.0046", "0.75")}
TABLE_2_OPTIMUM = ("0.0062", "0.0134", "0.0033", "1.0999")  # vibration optimum [EI_y, EI_z, GJ, m]
STABILITY_CASES = (None, 0.05, 0.10, 0.15, 0.20, 0.25)      # None: unconstrained

FEASIBILITY_TOLERANCE = 1e-8        # relative to the constraint's bound
SAME_OPTIMUM_TOLERANCE = 1e-6       # coded distance between starts that found the same optimum


def published_surfaces(space: str = "stability", gj_half_range: float = GJ_HALF_RANGE) -> dict:
    """The printed response surfaces of one design space as ``{response: QuadraticResponseSurface}``
    in the physical (nondimensional) variables :data:`DESIGN_VARIABLES`, coded about :data:`BASELINE`
    with the space's half-ranges (``gj_half_range`` for GJ)."""
    if space not in PUBLISHED_SURFACES:
        raise ValueError(f"space: expected one of {tuple(PUBLISHED_SURFACES)}, got {space!r}")
    if not (isinstance(gj_half_range, int | float) and np.isfinite(gj_half_range) and gj_half_range > 0.0):
        raise ValueError(f"gj_half_range: must be a positive number, got {gj_half_range!r}")
    half_range = np.array(HALF_RANGES[space], dtype=float)
    half_range[2] = gj_half_range
    return {name: QuadraticResponseSurface(coefficients, list(DESIGN_VARIABLES), BASELINE, half_range, name=name)
            for name, (_, coefficients) in PUBLISHED_SURFACES[space].items()}


def _printed(values) -> tuple[np.ndarray, list[int]]:
    """Values and numbers of printed decimals of printed strings such as ``"0.0050"``."""
    return (np.array([float(v) for v in values]),
            [len(v.split(".")[1]) if "." in v else 0 for v in values])


def compare_to_printed(found, printed) -> dict:
    """Compare physical values ``found`` with printed strings ``printed`` (one per design variable).

    ``matches`` is True where ``found`` rounds to the printed value; ``printed_units_off`` is
    ``(found - printed)`` in units of the last printed digit; ``within_one_unit`` allows the rounded
    value to differ from the printed one by one unit of the last digit."""
    values, decimals = _printed(printed)
    rows = {}
    for name, value, target, digits in zip(DESIGN_VARIABLES, np.asarray(found, dtype=float), values, decimals):
        unit = 10.0 ** -digits
        rounded = round(float(value), digits)
        rows[name] = {"found": float(value), "rounded": rounded, "printed": float(target), "decimals": digits,
                      "printed_units_off": float((value - target) / unit),
                      "matches": bool(abs(rounded - target) < 0.5 * unit),
                      "within_one_unit": bool(abs(rounded - target) < 1.5 * unit)}
    return {"variables": rows, "all_match": all(row["matches"] for row in rows.values()),
            "all_within_one_unit": all(row["within_one_unit"] for row in rows.values())}


def _surface_problem(surfaces: dict, objective: str, maximize: bool, upper_bounds: dict, bound: float) -> om.Problem:
    """SLSQP on the response surfaces: design variables :data:`DESIGN_VARIABLES` in the coded box
    ``[-bound, bound]^4`` (scaled so that the driver sees the coded variables), one objective, and
    ``response <= upper`` constraints (scaled by the upper bound)."""
    surface = surfaces[objective]
    center, half_range = surface.center, surface.half_range
    problem = om.Problem(reports=False)
    model = problem.model
    model.add_subsystem("rs", ResponseSurfaceComp(surfaces=surfaces), promotes=["*"])
    for name, c, h in zip(DESIGN_VARIABLES, center, half_range):
        model.add_design_var(name, lower=c - bound * h, upper=c + bound * h, ref0=c, ref=c + h)
    b0 = surface.coefficients[0]
    model.add_objective(objective, scaler=(-1.0 if maximize else 1.0) / abs(b0))
    for name, upper in upper_bounds.items():
        model.add_constraint(name, upper=upper, ref=abs(upper))
    problem.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-12, maxiter=300, disp=False)
    problem.setup()
    problem.final_setup()
    return problem


def _multistart(problem: om.Problem, surfaces: dict, objective: str, maximize: bool, upper_bounds: dict,
                bound: float, num_starts: int, seed: int) -> dict:
    """Run SLSQP from the centre and ``num_starts - 1`` seeded uniform random coded points; keep the
    best feasible end point (constraints within :data:`FEASIBILITY_TOLERANCE` of their bounds)."""
    _check_starts(num_starts, seed)
    surface = surfaces[objective]
    rng = np.random.default_rng(seed)
    starts = np.vstack([np.zeros((1, 4)), rng.uniform(-bound, bound, (num_starts - 1, 4))])
    ends = []
    for start in starts:
        for name, value in zip(DESIGN_VARIABLES, surface.physical(start)):
            problem.set_val(name, value)
        problem.run_driver()
        point = np.array([problem.get_val(name)[0] for name in DESIGN_VARIABLES])
        coded = np.clip(surface.coded(point), -bound, bound)
        values = {name: float(s(surface.physical(coded))) for name, s in surfaces.items()}
        feasible = all(values[name] <= upper + FEASIBILITY_TOLERANCE * abs(upper)
                       for name, upper in upper_bounds.items())
        ends.append((coded, values, feasible))
    sign = -1.0 if maximize else 1.0
    feasible = [end for end in ends if end[2]]
    if not feasible:
        raise RuntimeError(f"no SLSQP start reached a feasible point for {objective} with bounds {upper_bounds}")
    coded, values, _ = min(feasible, key=lambda end: sign * end[1][objective])
    same = sum(1 for end in feasible if np.max(np.abs(end[0] - coded)) < SAME_OPTIMUM_TOLERANCE)
    return {"coded": coded, "values": values, "num_starts": int(num_starts), "num_feasible": len(feasible),
            "num_at_best": int(same)}


def _check_starts(num_starts, seed):
    if isinstance(num_starts, bool) or not isinstance(num_starts, int | np.integer) or num_starts < 1:
        raise ValueError(f"num_starts: expected a positive integer, got {num_starts!r}")
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed: expected a non-negative integer, got {seed!r}")


def _check_c(c):
    if c is None:
        return None
    if isinstance(c, bool) or not isinstance(c, int | float | np.floating) or not (np.isfinite(c) and c >= 0.0):
        raise ValueError(f"c: the allowed growth of Eq. (14) must be a non-negative fraction (0.05 for 5 %) or None "
                         f"(unconstrained), got {c!r}")
    return float(c)


def _percent_changes(surfaces: dict, values: dict) -> dict:
    return {name: float(100.0 * (values[name] / surfaces[name].coefficients[0] - 1.0)) for name in surfaces}


def optimise_stability(c=None, *, constrained_responses=CONSTRAINED_RESPONSES, num_starts: int = 20, seed: int = 0,
                       gj_half_range: float = GJ_HALF_RANGE) -> dict:
    """Maximise Eq. (18) on the printed stability surfaces, unconstrained (``c=None``) or subject to
    Eq. (14) with growth ``c`` (a fraction: 0.05 for 5 %) on ``constrained_responses``.

    Returns
    -------
    dict
        ``case``, ``c``, ``constrained_responses``; ``coded_optimum`` (x1..x4) and ``optimum``
        (physical, nondimensional, keyed by :data:`DESIGN_VARIABLES`); ``rs_values`` and
        ``rs_percent_change`` (RS-predicted, of J_s, J_v, J_d1, J_d2); ``active_constraints``;
        multi-start counts; and, for the cases the paper reports, ``published`` (its row) with
        ``comparison`` (:func:`compare_to_printed`) and ``rs_at_published_optimum`` (the surfaces at
        the printed optimum, coded and percent changes).
    """
    c = _check_c(c)
    unknown = set(constrained_responses) - set(CONSTRAINED_RESPONSES)
    if isinstance(constrained_responses, str) or unknown:
        raise ValueError(f"constrained_responses: expected names from {CONSTRAINED_RESPONSES}, "
                         f"got {constrained_responses!r}")
    surfaces = published_surfaces("stability", gj_half_range)
    upper_bounds = {} if c is None else {name: (1.0 + c) * surfaces[name].coefficients[0]
                                         for name in CONSTRAINED_RESPONSES if name in constrained_responses}
    problem = _surface_problem(surfaces, "J_s", True, upper_bounds, CODED_BOUNDS["stability"])
    best = _multistart(problem, surfaces, "J_s", True, upper_bounds, CODED_BOUNDS["stability"], num_starts, seed)
    problem.cleanup()
    coded, values = best["coded"], best["values"]
    optimum = surfaces["J_s"].physical(coded)
    active = [name for name, upper in upper_bounds.items() if values[name] >= upper * (1.0 - 1e-6)]
    result = {"case": "unconstrained" if c is None else f"c = {100 * c:g} %", "c": c,
              "constrained_responses": sorted(upper_bounds, key=CONSTRAINED_RESPONSES.index),
              "coded_optimum": [float(v) for v in coded],
              "optimum": dict(zip(DESIGN_VARIABLES, (float(v) for v in optimum))),
              "rs_values": values, "rs_percent_change": _percent_changes(surfaces, values),
              "active_constraints": active, "at_coded_bounds": [bool(abs(v) > 1.0 - 1e-8) for v in coded],
              "num_starts": best["num_starts"], "num_feasible": best["num_feasible"],
              "num_at_best": best["num_at_best"],
              "gj_half_range": float(gj_half_range)}
    published = UNCONSTRAINED_PUBLISHED if c is None else TABLE_5.get(round(c, 6))
    if published is not None:
        printed_point, _ = _printed(published["optimum"])
        printed_coded = surfaces["J_s"].coded(printed_point)
        printed_values = {name: float(s(printed_point)) for name, s in surfaces.items()}
        result["published"] = {key: (list(value) if key == "optimum" else value) for key, value in published.items()}
        result["comparison"] = compare_to_printed(optimum, published["optimum"])
        result["rs_at_published_optimum"] = {"coded": [float(v) for v in printed_coded], "rs_values": printed_values,
                                             "rs_percent_change": _percent_changes(surfaces, printed_values)}
    return result


def stability_check(cases=STABILITY_CASES, *, num_starts: int = 20, seed: int = 0,
                    gj_half_range: float = GJ_HALF_RANGE) -> dict:
    """:func:`optimise_stability` for every case (None: unconstrained; fractions c), and the same c = 5 %
    problem without the J_d2 constraint ``g3`` (the Table 5 c = 5 % row violates it on the printed
    surfaces; see ``alternatives``).

    Returns
    -------
    dict
        ``cases`` (list of :func:`optimise_stability` results), ``alternatives`` (the c = 5 % case on
        J_v and J_d1 only), ``matches`` (case -> whether the design variables round to the printed ones)
        and ``within_one_unit`` (case -> within one unit of the last printed digit).
    """
    results = [optimise_stability(c, num_starts=num_starts, seed=seed, gj_half_range=gj_half_range) for c in cases]
    alternative = optimise_stability(0.05, constrained_responses=("J_v", "J_d1"), num_starts=num_starts, seed=seed,
                                     gj_half_range=gj_half_range)
    alternative["case"] = "c = 5 %, g3 (J_d2) dropped"
    return {"cases": results, "alternatives": [alternative],
            "matches": {r["case"]: r["comparison"]["all_match"] for r in results if "comparison" in r},
            "within_one_unit": {r["case"]: r["comparison"]["all_within_one_unit"]
                                for r in results if "comparison" in r}}


def coded_hessian(space: str, response: str) -> np.ndarray:
    """Hessian ``d^2 y/dx^2`` (4, 4) of a printed surface in its coded variables (``2 B`` of Eq. 5)."""
    if space not in PUBLISHED_SURFACES or response not in PUBLISHED_SURFACES[space]:
        raise ValueError(f"no printed surface {response!r} in space {space!r}")
    coefficients = PUBLISHED_SURFACES[space][response][1]
    return QuadraticResponseSurface(coefficients, [f"x{i + 1}" for i in range(4)]).hessian()


def _definiteness(eigenvalues) -> str:
    if np.all(eigenvalues > 0.0):
        return "positive definite"
    if np.all(eigenvalues < 0.0):
        return "negative definite"
    return "indefinite" if np.any(eigenvalues > 0.0) and np.any(eigenvalues < 0.0) else "semidefinite"


def minimise_vibration_surface(bound: float = CODED_BOUNDS["vibration"], *, num_starts: int = 20, seed: int = 0,
                               gj_half_range: float = GJ_HALF_RANGE) -> dict:
    """The vibration problem (Eqs. 10-11) on the printed surfaces: minimise Eq. (15) subject to
    Eqs. (16)-(17) at most their baseline values, in the coded box ``[-bound, bound]^4``.

    Returns ``coded_optimum``, ``optimum`` (physical), ``rs_values`` and ``rs_percent_change``."""
    if not (isinstance(bound, int | float) and np.isfinite(bound) and bound > 0.0):
        raise ValueError(f"bound: the coded half-width must be positive, got {bound!r}")
    surfaces = published_surfaces("vibration", gj_half_range)
    upper_bounds = {name: surfaces[name].coefficients[0] for name in ("J_d1", "J_d2")}
    problem = _surface_problem(surfaces, "J_v", False, upper_bounds, float(bound))
    best = _multistart(problem, surfaces, "J_v", False, upper_bounds, float(bound), num_starts, seed)
    problem.cleanup()
    return {"bound": float(bound), "coded_optimum": [float(v) for v in best["coded"]],
            "optimum": dict(zip(DESIGN_VARIABLES, (float(v) for v in surfaces["J_v"].physical(best["coded"])))),
            "rs_values": best["values"], "rs_percent_change": _percent_changes(surfaces, best["values"]),
            "num_starts": best["num_starts"], "num_at_best": best["num_at_best"]}


def vibration_surface_check(*, bounds=(1.0, 2.0), num_starts: int = 20, seed: int = 0) -> dict:
    """Why Eqs. (15)-(17) cannot be the surfaces behind Table 2 (seed 002 digest, section 5.1).

    Returns
    -------
    dict
        ``table_2_optimum`` (physical) and, for the exact and the printed GJ coding, its coded point,
        the three surfaces there and their percent changes (``at_table_2``); the coded Hessian
        eigenvalues and definiteness of each surface; the constrained minimum of Eq. (15) in each coded
        box of ``bounds``; and ``negative_J_v_at_table_2`` (a norm of hub loads cannot be negative).
    """
    point, _ = _printed(TABLE_2_OPTIMUM)
    at_table_2 = {}
    for label, gj in (("exact_gj_coding", GJ_HALF_RANGE), ("printed_gj_coding", PRINTED_GJ_HALF_RANGE)):
        surfaces = published_surfaces("vibration", gj)
        values = {name: float(s(point)) for name, s in surfaces.items()}
        at_table_2[label] = {"gj_half_range": gj, "coded": [float(v) for v in surfaces["J_v"].coded(point)],
                             "rs_values": values, "rs_percent_change": _percent_changes(surfaces, values)}
    hessians = {}
    for name in PUBLISHED_SURFACES["vibration"]:
        eigenvalues = np.linalg.eigvalsh(coded_hessian("vibration", name))
        hessians[name] = {"eigenvalues": [float(v) for v in eigenvalues], "definiteness": _definiteness(eigenvalues)}
    minima = [minimise_vibration_surface(bound, num_starts=num_starts, seed=seed) for bound in bounds]
    return {"table_2_optimum": dict(zip(DESIGN_VARIABLES, (float(v) for v in point))), "at_table_2": at_table_2,
            "hessians": hessians, "constrained_minima": minima,
            "negative_J_v_at_table_2": bool(at_table_2["exact_gj_coding"]["rs_values"]["J_v"] < 0.0),
            "paper_reduction": -15.0}


def run_formulation_check(*, num_starts: int = 20, seed: int = 0) -> dict:
    """Both checks: ``{"stability": stability_check(...), "vibration": vibration_surface_check(...),
    "settings": {...}}``, JSON-serialisable."""
    return {"stability": stability_check(num_starts=num_starts, seed=seed),
            "vibration": vibration_surface_check(num_starts=num_starts, seed=seed),
            "settings": {"num_starts": int(num_starts), "seed": int(seed), "baseline": list(BASELINE),
                         "half_ranges": {space: list(h) for space, h in HALF_RANGES.items()},
                         "coded_bounds": dict(CODED_BOUNDS), "optimizer": "SLSQP (om.ScipyOptimizeDriver, tol 1e-12)"}}
