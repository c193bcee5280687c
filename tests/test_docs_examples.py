"""The getting-started page's blade-design example runs as printed and reaches the optimum the page
describes (4/rev vertical hub force from about 135 N to about 68 N)."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def python_block(page: str, heading: str) -> str:
    section = (ROOT / page).read_text(encoding="utf-8").split(f"## {heading}", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.+?)\n```", section, re.S)[0]


def test_design_your_own_blade_example(capsys):
    code = python_block("docs/getting_started.md", "Design your own blade")
    assert len(code.splitlines()) < 50
    namespace = {}
    exec(compile(code, "getting_started.md", "exec"), namespace)     # noqa: S102 - the page's own example
    problem = namespace["problem"]
    assert problem.driver.result.success
    assert problem.get_val("hub_loads_nrev")[4, 2] == pytest.approx(68.0, rel=0.03)
    assert problem.get_val("power")[0] <= 175e3 * (1 + 1e-6)


def test_a_study_in_one_page(capsys):
    """The writing-a-study page's example runs as printed: nine recorded cases, all trimmed; a
    feasible optimum of the surfaces, verified by the analysis below the baseline's 4/rev vertical
    hub force (the centre run of the design) and within the power limit to the fit error; a
    complete results.json."""
    code = python_block("docs/writing_a_study.md", "A study in one page")
    namespace = {}
    exec(compile(code, "writing_a_study.md", "exec"), namespace)     # noqa: S102 - the page's own example
    cases, optimum = namespace["cases"], namespace["optimum"]
    assert len(cases) == 9 and all(case["success"] for case in cases)
    baseline = next(case for case in cases if case["design"] == {"chord_taper_ratio": 1.0, "EI_flap_nd": 0.0108})
    assert optimum["feasible"] and namespace["ours"] < baseline["responses"]["F4z"]
    assert optimum["constraint_limits"] == {"power": 175e3}
    assert namespace["check"].get_val("power")[0] <= 175e3 * 1.05
    results = (namespace["out"] / "results.json").read_text()
    assert '"status": "complete"' in results
    assert "| 4/rev vertical hub force at the optimum (N) |" in capsys.readouterr().out
