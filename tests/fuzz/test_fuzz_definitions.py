"""Property: any definition file, however malformed, loads or raises one DefinitionError, and
every verb that takes it ends in exit status 0, 1 or 2 with no traceback."""

import contextlib
import io
import json
import tempfile
from pathlib import Path

from fuzz_strategies import mutated_definition
from hypothesis import given

from mdo_rotor.cli import main
from mdo_rotor.specs import DefinitionError, load

# The verbs a definition of each kind goes through, with a small discretization.
VERBS = {
    "rotor": [["modes", "{path}", "--n-modes", "2", "--elements", "3", "--json"],
              ["hover", "{path}", "--collective", "8", "--radial", "6", "--json"]],
    "section": [["section", "{path}", "--json"]],
}


def strict_json(text: str):
    """JSON with no NaN or Infinity (not JSON, and never a number to report)."""
    def refuse(constant):
        raise AssertionError(f"{constant} in the JSON output")
    return json.loads(text, parse_constant=refuse)


def exits_cleanly(argv) -> tuple[int, str]:
    """``(status, stderr)`` of ``mdo-rotor argv``, asserting a clean end: 0 or 1 with one strict
    JSON object on stdout (with --json), or 2 with nothing on stdout."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(argv)
        except SystemExit as stop:
            status = stop.code
    err = err.getvalue()
    assert status in (0, 1, 2), (argv, status, err)
    assert "Traceback" not in err and "internal error" not in err, (argv, err)
    if status == 2:
        assert out.getvalue() == "", argv
    elif "--json" in argv:
        report = strict_json(out.getvalue())
        assert report.get("converged", True) is (status == 0), (argv, status)
        if status == 0:         # a converged result has every number (null only where documented)
            assert not nulls(report), (argv, nulls(report))
    return status, err


# Keys documented as null in a converged result: no efficiency outside the thrusting state, no
# lag mode, no per-rev frequency at rest.
NULLABLE = {"propulsive_efficiency", "lag_damping_ratio", "frequencies_per_rev"}


def nulls(report, path="") -> list[str]:
    """Paths of the null values of a JSON object outside the documented ones."""
    if isinstance(report, dict):
        return [p for key, value in report.items() if key not in NULLABLE for p in nulls(value, f"{path}.{key}")]
    if isinstance(report, list):
        return [p for i, value in enumerate(report) for p in nulls(value, f"{path}[{i}]")]
    return [path] if report is None else []


@given(text=mutated_definition())
def test_any_definition_loads_or_names_its_problem(text):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "definition.yaml"
        path.write_bytes(text.encode("utf-8", "surrogatepass"))
        try:
            spec = load(path)
        except DefinitionError as error:
            assert str(path) in str(error) and "\n" not in str(error)
            status, err = exits_cleanly(["check", str(path)])
            assert status == 2 and err.count("\n") == 1
            return
        assert exits_cleanly(["check", str(path)])[0] == 0
        for argv in VERBS.get(spec.kind, []):
            exits_cleanly([part.format(path=path) for part in argv])
