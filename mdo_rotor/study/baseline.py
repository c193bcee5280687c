"""An analysis evaluated at designs of a coded space, each compared with the baseline design's
analysis: what a response-surface study verifies its optima with (the paper's optima are such
"analysis-verified" values)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from .cases import run_analysis
from .design_space import CodedDesignSpace, percent_change
from .output import json_ready


class BaselineAnalysis:
    """The analysis ``problem`` (set up, its other inputs set) at designs of ``space``.

    Parameters
    ----------
    problem : om.Problem or callable
        The set-up analysis, or a function returning it (built on first use).
    space : CodedDesignSpace
        Its design variables (promoted inputs); the baseline is the space's centre.
    responses : sequence of str
        Scalar outputs reported and compared with the baseline.
    details : dict, optional
        ``{key: function(problem)}`` of further results of a successful analysis (JSON-ready).
    """

    def __init__(self, problem, space: CodedDesignSpace, responses, details: dict | None = None):
        self._problem, self.space = problem, space
        self.responses, self.details = tuple(responses), dict(details or {})
        self._baseline = None

    @property
    def problem(self) -> om.Problem:
        if callable(self._problem) and not isinstance(self._problem, om.Problem):
            self._problem = self._problem()
        return self._problem

    def evaluate(self, design) -> dict:
        """The analysis at a physical design (mapping by variable or values in order):
        ``design``, ``success``, ``message`` (the cause of a failed analysis), ``responses`` and
        each detail (None when the analysis failed), ``seconds``."""
        vector = self.space.check_design(design)
        problem = self.problem
        run = run_analysis(problem, dict(zip(self.space.variables, vector)))
        result = {"design": dict(zip(self.space.variables, vector.tolist())), "success": run["success"],
                  "message": run["message"]}
        if not run["success"]:
            return {**result, "responses": None, **dict.fromkeys(self.details), "seconds": run["seconds"]}
        responses = {name: float(problem.get_val(name)[0]) for name in self.responses}
        return {**result, "responses": responses, **{key: detail(problem) for key, detail in self.details.items()},
                "seconds": run["seconds"]}

    @property
    def baseline(self) -> dict:
        """:meth:`evaluate` at the space's centre (run once); an ``AnalysisError`` if it fails."""
        if self._baseline is None:
            baseline = self.evaluate(self.space.center)
            if not baseline["success"]:
                raise om.AnalysisError(f"the baseline analysis failed: {baseline['message']}")
            self._baseline = baseline
        return self._baseline

    def verify(self, design) -> dict:
        """:meth:`evaluate` with the percent changes of the responses from the baseline analysis
        (``change_percent``) and of the variables from the baseline design
        (``design_change_percent``); ``baseline`` and ``change_percent`` are None if the analysis
        failed."""
        result = self.evaluate(design)
        result["design_change_percent"] = {name: percent_change(result["design"][name], centre)
                                           for name, centre in zip(self.space.variables, self.space.center)}
        result["baseline"] = result["change_percent"] = None
        if result["success"]:
            baseline = self.baseline["responses"]
            result["baseline"] = baseline
            result["change_percent"] = {name: percent_change(result["responses"][name], baseline[name])
                                        for name in self.responses}
        return json_ready(result)

    def one_at_a_time(self, design, response: str, fraction: float) -> dict:
        """Each variable ``+-fraction`` (relative) about ``design`` with the others held, by the
        analysis: ``design``, ``perturbation``, ``response``'s value and change from the baseline
        (percent) at the design (keys ``<response>``, ``<response>_change_percent``), ``rows``
        (per variable: ``variable``, ``plus`` and ``minus`` with ``value`` and the same two keys,
        None for a failed analysis) and ``mean_change_percent`` over the successful perturbed
        analyses."""
        if isinstance(fraction, bool) or not isinstance(fraction, int | float) or not 0 < fraction < 1:
            raise ValueError(f"perturbation must be a fraction in (0, 1), got {fraction!r}")
        center = self.space.check_design(design)
        reference = self.baseline["responses"][response]

        def point(vector):
            result = self.evaluate(vector)
            value = result["responses"][response] if result["success"] else None
            return value, None if value is None else percent_change(value, reference)

        at_design, change = point(center)
        rows, changes = [], []
        for i, name in enumerate(self.space.variables):
            row = {"variable": name}
            for label, sign in (("plus", 1.0), ("minus", -1.0)):
                vector = center.copy()
                vector[i] *= 1.0 + sign * fraction
                value, delta = point(vector)
                row[label] = {"value": float(vector[i]), response: value, f"{response}_change_percent": delta}
                if delta is not None:
                    changes.append(delta)
            rows.append(row)
        return json_ready({"design": dict(zip(self.space.variables, center.tolist())), "perturbation": fraction,
                          response: at_design, f"{response}_change_percent": change, "rows": rows,
                          "mean_change_percent": float(np.mean(changes)) if changes else None})
