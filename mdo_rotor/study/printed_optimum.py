"""A paper's printed response surfaces re-optimized: does its printed optimum follow from its
printed surfaces? A formulation check every response-surface study can run before it trusts a
difference between its own optimum and the paper's.

The surfaces are taken in the paper's physical variables (coded about its centre with its
half-ranges, as printed); the search is :func:`~mdo_rotor.api.optimize_on_surrogates` with tight
tolerances (the printed coefficients define the problem exactly), and the optimum is compared
with the printed design digit by digit (:func:`~mdo_rotor.api.printed_agreement`).
"""

from __future__ import annotations

import numpy as np

from .comparison import printed_agreement
from .design_space import CodedDesignSpace, percent_change
from .surrogate_search import optimize_on_surrogates

EXACT_SEARCH = {"tol": 1e-12, "maxiter": 300, "feasibility_tolerance": 1e-8}


def changes_from_intercepts(surfaces: dict, values: dict) -> dict:
    """Each value's change from its surface's intercept (the value at the centre), percent."""
    return {name: percent_change(values[name], surfaces[name].coefficients[0]) for name in surfaces}


def reoptimize_printed_surfaces(surfaces: dict, objective: str, space: CodedDesignSpace, *, names,
                                maximize: bool = False, limits: dict | None = None, printed=None,
                                num_starts: int = 20, seed: int = 0) -> dict:
    """Optimize ``objective`` on a paper's printed ``surfaces`` (``{response:
    QuadraticResponseSurface}`` in the physical variables of ``space``) subject to ``surface <=
    limit`` for each of ``limits``, in the coded box of ``space``.

    Parameters
    ----------
    names : sequence of str
        Labels of the physical variables in the result (the paper's symbols).
    printed : sequence of str, optional
        The paper's printed optimum (strings, as printed: ``"0.0050"`` has four decimals).

    Returns
    -------
    dict
        ``coded_optimum``, ``optimum`` (physical, by ``names``), ``rs_values`` (every surface at
        the optimum) and ``rs_percent_change`` (from each intercept), ``active_constraints``
        (within 1e-6 of the limit, relative), ``at_coded_bounds``, ``num_starts``,
        ``num_feasible``, ``num_at_best``; with ``printed`` also ``comparison``
        (:func:`~mdo_rotor.api.printed_agreement`) and ``rs_at_published_optimum`` (the surfaces
        at the printed design: ``coded``, ``rs_values``, ``rs_percent_change``). Raises a
        RuntimeError when no start reaches a feasible point (the printed problem has none).
    """
    limits = dict(limits or {})
    search = optimize_on_surrogates(surfaces, objective, space, maximize=maximize, limits=limits,
                                    num_starts=num_starts, seed=seed, **EXACT_SEARCH)
    if not search.feasible:
        raise RuntimeError(f"no SLSQP start reached a feasible point for {objective} with limits {limits}")
    coded, values = np.array(search.best["coded"]), search.best["values"]
    optimum = space.to_physical(coded)
    result = {"coded_optimum": coded.tolist(), "optimum": dict(zip(names, optimum.tolist())),
              "rs_values": values, "rs_percent_change": changes_from_intercepts(surfaces, values),
              "active_constraints": [name for name, upper in limits.items()
                                     if values[name] >= upper - 1e-6 * abs(upper)],
              "at_coded_bounds": [bool(abs(v) > space.bound - 1e-8) for v in coded],
              "num_starts": search.num_starts, "num_feasible": search.num_feasible, "num_at_best": search.num_at_best}
    if printed is not None:
        point = np.array([float(v) for v in printed])
        at_printed = {name: float(surface(point)) for name, surface in surfaces.items()}
        result["comparison"] = printed_agreement(optimum, printed, names)
        result["rs_at_published_optimum"] = {"coded": space.to_coded(point).tolist(), "rs_values": at_printed,
                                             "rs_percent_change": changes_from_intercepts(surfaces, at_printed)}
    return result
