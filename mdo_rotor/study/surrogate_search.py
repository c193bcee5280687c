"""Multistart gradient optimization on surrogates (response surfaces) over a coded design space.

Response-surface studies optimize cheap surfaces, then verify the optimum by the analysis. The
surfaces may be nonconvex (a quadratic with an indefinite Hessian), so one gradient run is not
enough: :func:`optimize_on_surrogates` runs SLSQP from the centre of the coded box and from
``num_starts - 1`` seeded uniform points in it, and keeps the best feasible end point (the least
infeasible one, flagged, if none is feasible).

The surfaces take either the coded vector (one vector input of the space's size: fitted in coded
variables) or the physical variables by name (published or recoded surfaces); either way the
driver sees the coded variables, so its tolerances mean the same in every space. The objective
is scaled by its value at the centre and each constraint by its limit, so SLSQP's tolerances are
relative.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import openmdao.api as om

from ..components.surrogates.response_surface_comp import ResponseSurfaceComp
from ..utils.checks import count
from .design_space import CodedDesignSpace, percent_change

_PROBLEM_NUMBERS = itertools.count(1)            # OpenMDAO wants every problem name unique


@dataclass
class SurrogateSearch:
    """Result of :func:`optimize_on_surrogates`.

    ``best`` is one entry of ``runs``: ``start`` and ``coded`` (the start and the end point,
    clipped to the box), ``objective``, ``values`` (every surface at the end point),
    ``violation`` (the largest constraint excess relative to its limit, 0 when feasible) and
    ``converged`` (SLSQP's own verdict on the run).
    ``feasible``: whether ``best`` meets every constraint within the feasibility tolerance;
    ``num_at_best``: feasible runs that ended within ``same_optimum_tolerance`` (coded) of it.
    """

    best: dict
    feasible: bool
    runs: list = field(default_factory=list)
    num_feasible: int = 0
    num_at_best: int = 0

    @property
    def num_starts(self) -> int:
        return len(self.runs)


def start_points(space: CodedDesignSpace, num_starts: int, seed: int) -> np.ndarray:
    """The centre of the box, then ``num_starts - 1`` seeded uniform points in ``[-bound, bound]^k``."""
    count(num_starts, "num_starts", 1)
    count(seed, "seed")
    rng = np.random.default_rng(seed)
    return np.vstack([np.zeros((1, space.size)), rng.uniform(-space.bound, space.bound, (num_starts - 1, space.size))])


def _takes_coded_vector(surface, space: CodedDesignSpace) -> bool:
    """True for a surface of one vector input of the space's size, False for one of the space's
    physical variables by name; anything else is refused."""
    names = tuple(name for name, _ in surface.inputs)
    if len(surface.inputs) == 1 and surface.inputs[0][1] == space.size and names[0] not in space.variables:
        return True
    if names == tuple(space.variables) and all(size == 1 for _, size in surface.inputs):
        return False
    raise ValueError(f"surface '{surface.name}' takes {list(surface.inputs)}; a surface on design space "
                     f"'{space.name}' takes either one coded vector of {space.size} values or the variables "
                     f"{list(space.variables)}")


class _SurfaceProblem:
    """SLSQP on :class:`ResponseSurfaceComp` with the coded variables as the driver's variables."""

    def __init__(self, surfaces: dict, objective: str, space: CodedDesignSpace, maximize: bool, limits: dict,
                 tol: float, maxiter: int):
        styles = {_takes_coded_vector(surface, space) for surface in surfaces.values()}
        if len(styles) != 1:
            raise ValueError("the surfaces mix coded and physical inputs; give them all in one form")
        vector_names = {surface.inputs[0][0] for surface in surfaces.values()} if True in styles else set()
        if len(vector_names) > 1:
            raise ValueError(f"the coded surfaces take differently named vectors {sorted(vector_names)}; they must "
                             "share one input, the design variable")
        self.coded_input = surfaces[objective].inputs[0][0] if styles.pop() else None
        self.surfaces, self.space = surfaces, space
        problem = om.Problem(name=f"surrogate_search_{objective}_{next(_PROBLEM_NUMBERS)}", reports=False)
        model = problem.model
        model.add_subsystem("surfaces", ResponseSurfaceComp(surfaces=surfaces), promotes=["*"])
        if self.coded_input is not None:
            model.add_design_var(self.coded_input, lower=-space.bound, upper=space.bound)
        else:
            lower, upper = space.physical_bounds()
            for name, c, s, low, high in zip(space.variables, space.center, space.scale, lower, upper):
                model.add_design_var(name, lower=low, upper=high, ref0=c, ref=c + s)
        reference = abs(float(self.evaluate(np.zeros(space.size))[objective])) or 1.0
        model.add_objective(objective, ref=-reference if maximize else reference)
        for name, upper in limits.items():
            model.add_constraint(name, upper=upper, ref=abs(upper) or 1.0)
        problem.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=tol, maxiter=maxiter, disp=False)
        problem.setup()
        self.problem = problem

    def evaluate(self, coded) -> dict:
        """Every surface at coded ``x`` (evaluated directly, as the component does)."""
        return surface_values(self.surfaces, self.space, coded)

    def run_from(self, start: np.ndarray) -> tuple[np.ndarray, bool]:
        """Run the driver from coded ``start``: the end point (coded, clipped to the box) and
        whether SLSQP reported convergence."""
        if self.coded_input is not None:
            self.problem.set_val(self.coded_input, start)
        else:
            for name, value in zip(self.space.variables, self.space.center_array + self.space.scale_array * start):
                self.problem.set_val(name, value)
        converged = bool(self.problem.run_driver().success)
        if self.coded_input is not None:
            end = np.array(self.problem.get_val(self.coded_input), dtype=float)
        else:
            point = np.array([self.problem.get_val(name)[0] for name in self.space.variables])
            end = (point - self.space.center_array) / self.space.scale_array
        return np.clip(end, -self.space.bound, self.space.bound), converged


def optimize_on_surrogates(surfaces: dict, objective: str, space: CodedDesignSpace, *, maximize: bool = False,
                           limits: dict | None = None, num_starts: int = 8, seed: int = 0, tol: float = 1e-10,
                           maxiter: int = 200, feasibility_tolerance: float = 1e-6,
                           same_optimum_tolerance: float = 1e-6) -> SurrogateSearch:
    """Minimize (or maximize) surface ``objective`` subject to ``surface <= limit`` for each
    entry of ``limits``, in the coded box of ``space``, by SLSQP from :func:`start_points`.

    Parameters
    ----------
    surfaces : dict
        ``{response: QuadraticResponseSurface}`` on the space (coded vector or physical variables);
        must hold ``objective`` and every name of ``limits``; the others are evaluated at each end
        point too.
    objective : str
    space : CodedDesignSpace
    maximize : bool
    limits : dict, optional
        ``{response: upper limit}``.
    num_starts, seed : int
        Number of starts (the centre first) and the seed of the others.
    tol, maxiter
        SLSQP's tolerance (on the scaled problem) and iteration limit.
    feasibility_tolerance : float
        Largest constraint excess, relative to the limit, that counts as feasible.
    same_optimum_tolerance : float
        Coded distance within which two end points are the same optimum (``num_at_best``).
    """
    limits = dict(limits or {})
    missing = [name for name in [objective, *limits] if name not in surfaces]
    if missing:
        raise ValueError(f"the surfaces lack {missing}; they have {sorted(surfaces)}")
    starts = start_points(space, num_starts, seed)
    search = _SurfaceProblem(surfaces, objective, space, maximize, limits, tol, maxiter)
    runs = []
    for start in starts:
        coded, converged = search.run_from(start)
        values = search.evaluate(coded)
        violation = max([0.0] + [(values[name] - upper) / (abs(upper) or 1.0) for name, upper in limits.items()])
        runs.append({"start": start.tolist(), "coded": coded.tolist(), "objective": values[objective],
                     "violation": violation, "values": values, "converged": converged})
    search.problem.cleanup()
    feasible = [run for run in runs if run["violation"] <= feasibility_tolerance]
    sign = -1.0 if maximize else 1.0
    best = min(feasible, key=lambda r: sign * r["objective"]) if feasible else min(runs, key=lambda r: r["violation"])
    same = sum(1 for run in feasible
               if np.max(np.abs(np.array(run["coded"]) - np.array(best["coded"]))) < same_optimum_tolerance)
    return SurrogateSearch(best=best, feasible=bool(feasible), runs=runs, num_feasible=len(feasible), num_at_best=same)


def surface_values(surfaces: dict, space: CodedDesignSpace, coded) -> dict:
    """Every surface at coded ``x`` of ``space``, whether it takes the coded vector or the
    physical variables: ``{response: float}``."""
    coded = space.check_coded(coded, "coded point")
    physical = space.center_array + space.scale_array * coded
    return {name: float(surface(coded if _takes_coded_vector(surface, space) else physical))
            for name, surface in surfaces.items()}


def optimum_summary(search: SurrogateSearch, surfaces: dict, space: CodedDesignSpace, limits: dict) -> dict:
    """A surrogate optimum for a report: ``coded``, ``design`` (by variable),
    ``design_change_percent`` (from the space's centre), ``at_bound``, ``constraint_limits``,
    ``feasible``, ``active_constraints`` (predicted within 1e-6 of the limit, relative),
    ``rs_baseline`` and ``rs_prediction`` (every surface at the centre and at the optimum),
    ``rs_change_percent`` and ``starts`` (each start, its end point, objective and violation)."""
    x = np.array(search.best["coded"])
    design = space.to_physical(x)
    baseline = surface_values(surfaces, space, np.zeros(space.size))
    prediction = surface_values(surfaces, space, x)
    return {"coded": x.tolist(), "design": space.as_dict(design),
            "design_change_percent": {name: percent_change(value, centre)
                                      for name, value, centre in zip(space.variables, design, space.center)},
            "at_bound": space.at_bound(x), "constraint_limits": dict(limits), "feasible": search.feasible,
            "active_constraints": [name for name, upper in limits.items()
                                   if prediction[name] >= upper - 1e-6 * (abs(upper) or 1.0)],
            "rs_baseline": baseline, "rs_prediction": prediction,
            "rs_change_percent": {name: percent_change(prediction[name], baseline[name]) for name in prediction},
            "starts": [{key: run[key] for key in ("start", "coded", "objective", "violation")} for run in search.runs]}
