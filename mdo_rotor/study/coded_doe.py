"""Designs of experiments over a coded design space and the response surfaces fitted to them:
the run (recorded, a failed case kept as failed), its cases in coded and physical values, the
quadratic surfaces (Eq. 5 of seed 002) fitted in the coded variables, those surfaces rebuilt
from a fit summary (``results.json``) for optimization and plots, and the optimum on them with
constraints relative to the baseline."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..components.surrogates.recorded_cases import fit_recorded_cases
from ..components.surrogates.response_surface import QuadraticResponseSurface
from ..optimization.doe import CaseStatusDOEDriver
from ..utils.checks import choice, is_number
from .cases import read_recorded_cases, run_recorded_doe, surface_summary
from .design_space import CodedDesignSpace
from .surrogate_search import optimize_on_surrogates, optimum_summary


def run_coded_doe(problem, space: CodedDesignSpace, generator, recorder_path, recorded, responses, *,
                  vectors=(), prepare=None, level: float = 1.0) -> dict:
    """Run ``generator`` (an OpenMDAO DOE generator) on the not yet set-up ``problem`` with the
    variables of ``space`` as design variables bounded at coded ``+-level`` (``level=1`` maps a
    :class:`~mdo_rotor.optimization.doe.CentralCompositeGenerator`'s factorial points to them),
    recorded by :class:`~mdo_rotor.optimization.doe.CaseStatusDOEDriver` in ``recorder_path``
    (the ``recorded`` outputs; a failed analysis is recorded as failed and the run goes on).

    Returns ``space``, ``recorder_path`` (absolute), ``cases`` (:func:`read_recorded_cases` of
    ``responses`` and ``vectors``, each with its ``coded`` point), ``num_failed``, ``seconds``."""
    path = Path(recorder_path).resolve()
    space.add_design_vars(problem.model, level=level)
    seconds = run_recorded_doe(problem, CaseStatusDOEDriver(generator), path, recorded, prepare=prepare)
    cases = read_recorded_cases(path, space.variables, responses, vectors=vectors)
    for case in cases:
        case["coded"] = space.to_coded(case["design"]).round(12).tolist()
    return {"space": space.name, "recorder_path": str(path), "cases": cases,
            "num_failed": sum(not case["success"] for case in cases), "seconds": seconds}


def fit_coded_surfaces(recorder_path, space: CodedDesignSpace, responses) -> dict:
    """Quadratic response surfaces of ``responses`` in the coded variables of ``space``, fitted
    on the successful cases of a recording (:func:`~mdo_rotor.api.fit_recorded_cases`).

    Returns ``space``, ``coded_variables`` (``"x1 = name"``, ...), ``coefficient_names`` (b0,
    b1..bn, the interactions, the squares), ``surfaces`` (per response:
    :func:`surface_summary` and ``unit_leverage_cases``, the cases that cannot be left out),
    ``used_cases`` and ``skipped_cases`` (name and reason)."""
    coding = {name: (center, scale) for name, center, scale in zip(space.variables, space.center, space.scale)}
    fit = fit_recorded_cases(str(recorder_path), inputs=list(space.variables), responses=list(responses),
                             coding=coding)
    surfaces = {name: {**surface_summary(fit[name]), "unit_leverage_cases": [
        fit.used_cases[i] for i in fit[name].statistics.unit_leverage_cases]} for name in responses}
    return {"space": space.name, "coded_variables": [f"x{i + 1} = {n}" for i, n in enumerate(space.variables)],
            "coefficient_names": fit[responses[0]].coefficient_names, "surfaces": surfaces,
            "used_cases": list(fit.used_cases),
            "skipped_cases": [{"name": case.name, "reason": case.reason} for case in fit.skipped_cases]}


def coded_surfaces(fit: dict) -> dict:
    """``{response: QuadraticResponseSurface}`` in the coded vector input ``x`` from a
    :func:`fit_coded_surfaces` result (or any dict of its layout with ``coefficients``), as
    :func:`~mdo_rotor.api.optimize_on_surrogates` takes them."""
    try:
        entries, size = fit["surfaces"], len(fit["coded_variables"])
    except (KeyError, TypeError):
        raise ValueError("expected a fit_coded_surfaces result: a dict with 'surfaces' and 'coded_variables'") \
            from None
    return {name: QuadraticResponseSurface(entry["coefficients"], [("x", size)], name=name)
            for name, entry in entries.items()}


def optimize_on_fit(fit: dict, space: CodedDesignSpace, objective: str, *, maximize: bool = False, limited=(),
                    growth: float = 0.0, limits: dict | None = None, num_starts: int = 8, seed: int = 0,
                    verify=None) -> dict:
    """The optimum of ``objective`` on the surfaces of a :func:`fit_coded_surfaces` result of
    ``space``, with each ``limited`` response at most its value at the centre (the baseline
    design, where the fit's intercept lies) plus ``growth`` times its magnitude and each of ``limits``
    (``{response: upper limit}``, in the response's units) at most its limit, by
    :func:`~mdo_rotor.api.optimize_on_surrogates` from ``num_starts`` starts.

    Returns ``space`` and :func:`~mdo_rotor.api.optimum_summary`; with ``verify`` (a function of
    the physical design, such as the analysis) also ``verified``, its result at the optimum. A fit
    of another space is refused."""
    fitted_space = fit.get("space") if isinstance(fit, dict) else None
    if fitted_space != space.name:
        raise ValueError(f"these response surfaces are of the {fitted_space!r} design space; this problem needs "
                         f"the {space.name!r} space's")
    if not (is_number(growth) and np.isfinite(growth) and growth > -1.0):
        raise ValueError(f"growth: expected a fraction above -1 (0.05 allows 5 % above the baseline), got {growth!r}")
    surfaces = coded_surfaces(fit)
    for name in (objective, *limited, *(limits or {})):
        choice(name, surfaces, "optimize_on_fit", "response")
    baseline = {name: float(surfaces[name](np.zeros(space.size))) for name in limited}
    # b + growth |b|, written b (1 + growth sgn b) so that a positive baseline's limit is (1 + growth) b exactly
    limits = {**{name: value * (1.0 + growth * np.sign(value)) for name, value in baseline.items()}, **(limits or {})}
    search = optimize_on_surrogates({name: surfaces[name] for name in (objective, *limits)}, objective, space,
                                    maximize=maximize, limits=limits, num_starts=num_starts, seed=seed)
    result = {"space": space.name, **optimum_summary(search, surfaces, space, limits)}
    if verify is not None:
        result["verified"] = verify(space.to_physical(result["coded"]))
    return result
