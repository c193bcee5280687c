"""The output folder of a study run: checked before any work, ``results.json`` written last.

A study opens its folder with :func:`study_output` and ends with :meth:`StudyOutput.complete`::

    with study_output(out) as output:
        upper = run_upper_level(out)
        output.partial["upper_level"] = upper        # kept if the run stops later
        ...
        output.complete(results)

On entry the folder is created (or must be a writable folder) and a ``results.json`` left by an
earlier run is removed, so that a folder never shows stale results. :meth:`StudyOutput.complete`
writes ``results.json`` with ``"status": "complete"`` atomically (a temporary file renamed over
it). A run that stops early (an exception, Ctrl-C) writes ``"status": "interrupted"``, the reason
and what it had put in ``partial``. A run killed outright leaves no ``results.json``: never one
from another run.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

RESULTS_FILE = "results.json"


class OutputFolderError(ValueError):
    """The output folder cannot be used; the message names it and says why."""


def check_output_folder(folder: Path) -> None:
    """Raise :class:`OutputFolderError` unless ``folder`` is, or can be made, a writable folder.

    Creates the folder (and its parents) when it does not exist.
    """
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise OutputFolderError(f"'{folder}' is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".write-test-"):
            pass
    except OSError as error:
        raise OutputFolderError(f"cannot write in '{folder}' ({error.strerror or error})") from None


def json_ready(value):
    """``value`` with numpy scalars and arrays made plain Python, non-finite floats as None."""
    if isinstance(value, dict):
        return {str(key): json_ready(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(item) for item in value]
    if isinstance(value, np.ndarray):
        return json_ready(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def write_json_atomically(path: Path, data) -> None:
    """Write ``data`` as JSON to ``path`` through a temporary file in the same folder, so that
    ``path`` holds either the old text or the whole new text, never a part."""
    path = Path(path)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w") as stream:
            json.dump(json_ready(data), stream, indent=2)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


class StudyOutput:
    """The open output folder of one run (see the module docstring)."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.partial: dict = {}
        self.started = time.perf_counter()
        self.completed = False

    @property
    def results_path(self) -> Path:
        return self.folder / RESULTS_FILE

    def complete(self, results: dict, report: str | None = None) -> None:
        """Write ``report`` (Markdown, when given) to ``report.md``, then ``results`` with
        ``status: complete`` and the run's wall time (s)."""
        if report is not None:
            (self.folder / "report.md").write_text(report)
        write_json_atomically(self.results_path, {"status": "complete", **results,
                                                  "wall_seconds": time.perf_counter() - self.started})
        self.completed = True

    def __enter__(self) -> StudyOutput:
        check_output_folder(self.folder)
        self.results_path.unlink(missing_ok=True)
        return self

    def __exit__(self, kind, error, trace) -> bool:
        if error is not None and not self.completed:
            reason = "interrupted by the user" if isinstance(error, KeyboardInterrupt) else \
                f"{type(error).__name__}: {error}"
            write_json_atomically(self.results_path, {"status": "interrupted", "reason": reason, **self.partial,
                                                      "wall_seconds": time.perf_counter() - self.started})
        return False


class Timings(dict):
    """Wall times (s) of a study's steps by label, in the order they ran (a dict, so it goes into
    ``results.json`` as it is)::

        seconds = Timings()
        with seconds.timing("upper level"):
            ...
        doe = seconds.measure("vibration_doe", run_doe, "vibration")
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.started = time.perf_counter()

    def total(self, label: str = "total") -> float:
        """Record and return the wall time since these timings began (s), steps and the time
        between them included."""
        self[label] = time.perf_counter() - self.started
        return self[label]

    @contextmanager
    def timing(self, label: str):
        started = time.perf_counter()
        try:
            yield
        finally:
            self[label] = time.perf_counter() - started

    def measure(self, label: str, function, *args, **kwargs):
        """``function(*args, **kwargs)``, timed under ``label``."""
        with self.timing(label):
            return function(*args, **kwargs)


def finish_with_figures(output: StudyOutput, results: dict, seconds: Timings, *, make_plots, n2_problem, n2_title: str,
                        markdown) -> str:
    """The end of a study run: its figures (``make_plots(results, folder)``, their names in
    ``results["figures"]``) and the N2 diagram of ``n2_problem()`` (a problem not yet set up),
    timed as "plots and N2"; the total time; then the report ``markdown(results)`` and the
    complete results written (:meth:`StudyOutput.complete`). Returns the report."""
    from .figures import write_n2

    with seconds.timing("plots and N2"):
        results["figures"] = make_plots(results, output.folder)
        problem = n2_problem()
        problem.setup()
        write_n2(problem, output.folder / "n2.html", title=n2_title)
    seconds.total()
    results["seconds"] = seconds
    text = markdown(json_ready(results))
    output.complete(results, report=text)
    return text


def study_output(folder: Path) -> StudyOutput:
    """Open ``folder`` for a study run; see the module docstring."""
    return StudyOutput(folder)


def study_arguments(argv, description: str, default_out, quick_help: str) -> argparse.Namespace:
    """The command line every study's ``run.main(argv)`` takes (what ``mdo-rotor study run``
    passes): ``--quick`` (``quick_help`` says what it shortens) and ``--out DIR`` (a Path;
    default ``default_out``, a folder name or None)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--quick", action="store_true", help=quick_help)
    parser.add_argument("--out", type=Path, default=None if default_out is None else Path(default_out),
                        help=f"output folder (default {default_out or 'none: print only'})")
    return parser.parse_args(argv)
