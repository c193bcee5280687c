"""The seed 002 study end to end (studies.murugan_ganguli_2005.run, quick version): outputs, and
the paper's trends (Murugan & Ganguli, J. Aircraft 42(4), 2005): vibration index reduced at the
optimum (text: about 15 %), lag damping increased, more as the allowance c grows (Table 5), blade
frequencies of the paper's designs as in Table 3, box beams matching their targets (Eq. 23)."""

import json

import pytest

from mdo_rotor.cli import main as mdo_rotor

TABLE_3 = {"baseline": (0.744, 1.146, 3.512, 4.551), "optimum": (0.579, 1.105, 3.097, 3.223)}
pytestmark = pytest.mark.filterwarnings("ignore")


def table_3_modes(modes):
    """First lag, first and second flap, first torsion frequency (per rev) of a mode table."""
    def nth(kind, rank):
        return sorted(m["frequency_per_rev"] for m in modes if m["type"] == kind)[rank]
    return [nth("lag", 0), nth("flap", 0), nth("flap", 1), nth("torsion", 0)]


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("murugan2005")
    assert mdo_rotor(["study", "run", "murugan2005", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_outputs_are_written(study):
    out, results = study
    for name in ("results.json", "report.md", "n2.html", "vibration_doe.sql", "stability_doe.sql",
                 "response_surfaces.png", "frequencies.png", "ga_convergence.png"):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    for section in ("## Summary", "## Vibration (Table 2", "## Frequencies (Table 3", "## Stability (Table 5",
                    "## Formulation check", "## Lower level"):
        assert section in report
    for key in ("baseline_Jv", "optimum_Jv", "reduction_percent"):
        assert results["vibration"][key] is not None
    assert set(results["vibration"]["optimum_design"]) == {"EI_flap", "EI_lag", "GJ", "mass"}
    assert [c["c_percent"] for c in results["stability"]["constrained"]] == [5, 10, 15, 20, 25]
    assert len(results["frequencies"]["baseline"]) == len(results["frequencies"]["optimum"]) == 10


def test_vibration_index_reduced_at_the_optimum(study):
    """Text: J_v about 15 % lower at the analysis-verified optimum, the 1/rev and 2/rev root loads
    (Eqs. 10-11) not above the baseline's (accepted: 0.5 % surface error)."""
    _, results = study
    vibration = results["vibration"]
    assert vibration["reduction_percent"] > 5.0
    assert vibration["optimum_Jv"] < vibration["baseline_Jv"]
    verified = results["upper_level"]["vibration_optimum"]["verified"]["change_percent"]
    assert verified["J_d1"] < 0.5 and verified["J_d2"] < 0.5


def test_lag_damping_increases_and_grows_with_the_allowance(study):
    """Table 5: damping +6.56 % at c = 5 % rising to +19.67 % at c = 25 %; unconstrained higher still."""
    _, results = study
    increases = [c["damping_increase_percent"] for c in results["stability"]["constrained"]]
    assert all(value > 0.0 for value in increases)
    assert all(later >= earlier - 0.1 for earlier, later in zip(increases, increases[1:]))
    assert increases[-1] > increases[0]
    assert results["stability"]["unconstrained"]["damping_increase_percent"] >= increases[0] - 0.1


def test_frequencies_of_the_papers_designs_move_as_in_table_3(study):
    """Table 3: lag 0.744 -> 0.579, flap 1.146 -> 1.105, 3.512 -> 3.097, torsion 4.551 -> 3.223
    per rev from the baseline to the vibration optimum (within 1.5 %)."""
    _, results = study
    upper = results["upper_level"]
    baseline = table_3_modes(upper["frequencies"]["baseline"])
    at_optimum = table_3_modes(upper["paper_optima"]["vibration"]["modes"])
    assert baseline == pytest.approx(TABLE_3["baseline"], rel=0.015)
    assert at_optimum == pytest.approx(TABLE_3["optimum"], rel=0.015)
    assert all(after < before for before, after in zip(baseline, at_optimum))


def test_box_beams_match_their_targets(study):
    """Eq. 23: every material's box beam within 7 % of each stiffness target (quick GA), the
    nonstructural mass filling the blade to m m0."""
    _, results = study
    assert set(results["box_beams"]) == {"graphite_epoxy", "boron_epoxy", "s_glass_epoxy"}
    for key in ("width", "height", "ply_counts", "relative_errors"):
        assert key in results["box_beams"]["graphite_epoxy"]
    for label, designs in results["box_beams_by_target"].items():
        for material, design in designs.items():
            assert max(abs(e) for e in design["relative_errors"].values()) < 0.07, (label, material)
            assert design["nonstructural_mass"] > 0.0
