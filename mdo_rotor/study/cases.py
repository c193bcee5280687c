"""Analysis cases of a study: one analysis with its failure kept as a result, a recorded design
of experiments run and read back, and a fitted surface summarized for a report.

A study never lets one failed analysis end the run: :func:`run_analysis` returns ``success`` and
the solver's message, and a design of experiments records a failed case as failed
(:class:`~mdo_rotor.optimization.doe.CaseStatusDOEDriver`) and goes on.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import openmdao.api as om

from ..components.surrogates.smt_adapter import single_threaded_blas


def failure_message(error, default: str = "analysis failed") -> str:
    """The last line of a solver's error or of a recorded case's message (the line that names the
    cause); ``default`` when there is none."""
    lines = str(error).strip().splitlines()
    return lines[-1].strip() if lines else default


def run_analysis(problem: om.Problem, values: dict) -> dict:
    """Set ``values`` (``{promoted input: value}``, in the model's units) and run the model.

    Returns ``success``, ``message`` (empty on success; the cause of an ``AnalysisError``, such
    as a trim that did not converge, otherwise) and ``seconds``. Other errors propagate: they
    are defects, not analysis failures."""
    for name, value in values.items():
        problem.set_val(name, value)
    started = time.perf_counter()
    try:
        with single_threaded_blas():
            problem.run_model()
    except om.AnalysisError as failure:
        return {"success": False, "message": failure_message(failure), "seconds": time.perf_counter() - started}
    return {"success": True, "message": "", "seconds": time.perf_counter() - started}


def run_recorded_doe(problem: om.Problem, driver, recorder_path, includes, prepare=None) -> float:
    """Run a design of experiments on the (not yet set-up) ``problem`` with ``driver``, recording
    the ``includes`` outputs in ``recorder_path`` (SqliteRecorder; parent folders made); the
    design variables must already be added. ``prepare(problem)`` runs after set-up (initial
    values). Returns the wall time of the run (s); the problem is cleaned up (recording closed)."""
    path = Path(recorder_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    problem.driver = driver
    driver.recording_options["includes"] = list(includes)
    driver.add_recorder(om.SqliteRecorder(str(path)))
    problem.setup()
    if prepare is not None:
        prepare(problem)
    started = time.perf_counter()
    with single_threaded_blas():
        problem.run_driver()
    seconds = time.perf_counter() - started
    problem.cleanup()
    return seconds


def read_recorded_cases(recorder_path, variables, responses, vectors=()) -> list:
    """The driver cases of a recording in run order, one dict each: ``name``, ``design``
    (``{variable: float}``), ``success``, ``message`` (the last line of the failure, empty on
    success), ``responses`` (``{response: float}``, None for a failed case) and each output of
    ``vectors`` as a list (None for a failed case)."""
    reader = om.CaseReader(str(recorder_path))
    cases = []
    for case in reader.get_cases("driver", recurse=False):
        entry = {"name": case.name,
                 "design": {name: float(np.ravel(case.get_val(name))[0]) for name in variables},
                 "success": bool(case.success)}
        if case.success:
            entry.update(message="", responses={name: float(np.ravel(case.get_val(name))[0]) for name in responses},
                         **{name: np.ravel(case.get_val(name)).tolist() for name in vectors})
        else:
            entry.update(message=failure_message(case.msg or "", "failed"), responses=None,
                         **dict.fromkeys(vectors))
        cases.append(entry)
    return cases


def surface_summary(surface) -> dict:
    """A fitted :class:`~mdo_rotor.api.QuadraticResponseSurface` for a report: ``coefficients``,
    ``r_squared``, ``adjusted_r_squared``, ``rms_error``, ``loo_rms_error`` and
    ``loo_max_error`` (RMS and largest leave-one-out residual over the cases that can be left
    out; a unit-leverage case cannot), ``loo_rms_error_percent`` (of the intercept, the centre
    value), ``loo_residuals``."""
    stats = surface.statistics
    loo = stats.loo_residuals[np.isfinite(stats.loo_residuals)]
    loo_rms = float(np.sqrt(np.mean(loo**2))) if loo.size else math.nan
    return {"coefficients": surface.coefficients.tolist(), "r_squared": stats.r_squared,
            "adjusted_r_squared": stats.adjusted_r_squared, "rms_error": stats.rms_error,
            "loo_rms_error": loo_rms, "loo_max_error": float(np.max(np.abs(loo))) if loo.size else None,
            "loo_rms_error_percent": 100.0 * loo_rms / abs(surface.coefficients[0]),
            "loo_residuals": stats.loo_residuals.tolist()}
