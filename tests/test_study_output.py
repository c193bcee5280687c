"""A study's output folder: checked before any work, results.json written last and atomically,
never stale, and saying whether the run completed."""

import json

import pytest

from mdo_rotor.api import study_output
from mdo_rotor.cli import main
from mdo_rotor.study.output import OutputFolderError, check_output_folder


def test_a_complete_run_writes_its_results_last_with_status(tmp_path):
    out = tmp_path / "out"
    (tmp_path / "out").mkdir()
    (out / "results.json").write_text('{"status": "complete", "stale": true}')
    with study_output(out) as output:
        assert not (out / "results.json").exists()          # the stale file is gone at the start
        output.complete({"answer": 42.0, "values": [1.0, float("nan")]})
    results = json.loads((out / "results.json").read_text())
    assert results["status"] == "complete" and results["answer"] == 42.0 and "stale" not in results
    assert results["values"] == [1.0, None]                   # NaN is not JSON: written as null
    assert not [p for p in out.iterdir() if p.name.startswith(".")]     # no temporary files left


@pytest.mark.parametrize("stop, reason", [(KeyboardInterrupt(), "interrupted by the user"),
                                          (RuntimeError("solver blew up"), "RuntimeError: solver blew up")])
def test_an_interrupted_run_says_so_and_keeps_its_partial_results(tmp_path, stop, reason):
    with pytest.raises(type(stop)):
        with study_output(tmp_path / "out") as output:
            output.partial["upper_level"] = {"J_v": 0.93}
            raise stop
    results = json.loads((tmp_path / "out" / "results.json").read_text())
    assert results["status"] == "interrupted" and results["reason"] == reason
    assert results["upper_level"] == {"J_v": 0.93}


def test_unusable_output_folders(tmp_path):
    afile = tmp_path / "a_file"
    afile.write_text("x")
    with pytest.raises(OutputFolderError, match="is a file, not a folder"):
        check_output_folder(afile)
    with pytest.raises(OutputFolderError, match="cannot write in"):
        check_output_folder(afile / "out")


def test_study_run_refuses_a_file_or_an_unwritable_folder_before_any_work(demo_study, tmp_path, capsys):
    folder = demo_study("", "import pathlib\n"
                        "STARTED = pathlib.Path(__file__).with_name('started')\n"
                        "def main(argv):\n"
                        "    STARTED.write_text('yes')\n")
    afile = tmp_path / "results.txt"
    afile.write_text("x")
    for out in (afile, afile / "out"):
        assert main(["study", "run", "demo_study", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "--out" in err and str(afile) in err
    assert not (folder / "started").exists()


def test_complete_writes_the_report_beside_the_results(tmp_path):
    from mdo_rotor.api import study_output

    with study_output(tmp_path / "out") as output:
        output.complete({"x": 1}, report="# A report\n")
    assert (tmp_path / "out" / "report.md").read_text() == "# A report\n"
    assert json.loads((tmp_path / "out" / "results.json").read_text())["status"] == "complete"


def test_finish_with_figures_draws_writes_the_n2_and_completes(tmp_path):
    """The end of a run: the figures drawn into the folder and named in the results, the N2 page
    of the given problem, the step "plots and N2" and the total timed, the report written from the
    JSON-ready results, then the results with status complete."""
    import openmdao.api as om

    from mdo_rotor.api import Timings, draw_figures, finish_with_figures, run_preamble

    def problem():
        built = om.Problem(reports=False)
        built.model.add_subsystem("double", om.ExecComp("y = 2 * x"))
        return built

    def make_plots(results, out):
        return draw_figures(results, out, {"a.png": lambda r, path: path.write_bytes(b"png")})

    seconds = Timings()
    with study_output(tmp_path / "out") as output:
        results = {"quick": True}
        text = finish_with_figures(output, results, seconds, make_plots=make_plots, n2_problem=problem,
                                   n2_title="demo", markdown=lambda r: "\n".join(run_preamble(r, quick="small")))
    out = tmp_path / "out"
    assert (out / "a.png").read_bytes() == b"png" and (out / "n2.html").stat().st_size > 0
    written = json.loads((out / "results.json").read_text())
    assert written["status"] == "complete" and written["figures"] == ["a.png"]
    assert set(written["seconds"]) == {"plots and N2", "total"}
    assert text == (out / "report.md").read_text()
    assert text.startswith("Run: quick (small); plots and N2 ")
    assert text.endswith("Files: `results.json`, `<method>_cases.sql` (every cycle and analysis), `n2.html`, `a.png`.")
