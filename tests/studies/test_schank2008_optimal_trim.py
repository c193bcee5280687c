"""The optimal-trim study (studies/schank2008_optimal_trim) on a coarser rotor model: the thesis'
hover trends (Schank 2008, Tables 3 and 5) with every accepted iterate trimmed."""


import numpy as np
import pytest

from mdo_rotor.specs import load



@pytest.fixture(scope="module")
def study(study_module):
    return study_module("schank2008_optimal_trim", "run")


def test_hover_first_line_search_lowers_power_by_slowing_the_rotor(study):
    """Table 3: from 40.2 rad/s the first line search slows the rotor towards 30-31 rad/s and cuts
    the power by 4.6 % (1,527 to 1,457.5 hp). Here, one line search: the rotor slows to
    31-34 rad/s and the power falls by more than 4 %; every iterate trimmed."""
    vehicle = load(study.VEHICLE)
    result = study.run_case(vehicle, "hover", {"rotor_speed": study.HOVER_BOUNDS},
                            {"flight_speed": 0.0, "rotor_speed": 40.2}, quick=True,
                            driver_options={**study.GRG_OPTIONS, "radius": {"rotor_speed": 10.0}, "maxiter": 1})
    history = result["history"]
    assert len(history) == 2
    assert all(row["max_residual"] <= 1e-8 for row in history)
    assert 31.0 <= history[-1]["independents"]["rotor_speed"] <= 34.0
    assert history[-1]["objective"] < 0.96 * history[0]["objective"]


def test_hover_on_an_active_blade_loading_limit_stays_there(study):
    """Table 5: started on the CT/sigma limit above the optimum rotor speed (slack 0, rotor
    speed dependent), the reduced gradient pushes the slack below zero, so the optimizer stays
    on the constraint (the thesis stops after one iteration with no change)."""
    vehicle = load(study.VEHICLE)
    limit = study.hover_limit_at(vehicle, 34.90, True)
    result = study.run_case(vehicle, "hover, slack", {}, {"flight_speed": 0.0, "rotor_speed": 34.90},
                            ct_sigma_limit=limit, rotor_speed_dependent=True, quick=True,
                            driver_options=study.GRG_OPTIONS)
    assert result["success"]
    assert result["rotor_speed"] == pytest.approx(34.90, abs=1e-6)
    assert result["history"][-1]["independents"]["slack[0]"] == pytest.approx(0.0, abs=1e-9)
    assert abs(result["ct_sigma_margin"]) < 1e-8


def test_failed_start_is_reported_not_raised(study):
    """A start outside the trim envelope (hover at 25 rad/s: stall) is a recorded failure."""
    vehicle = load(study.VEHICLE)
    result = study.run_case(vehicle, "hover at 25 rad/s", {"rotor_speed": (20.0, 40.0)},
                            {"flight_speed": 0.0, "rotor_speed": 25.0}, quick=True)
    assert not result["success"] and result["message"] == "no trim at the starting point"
    assert np.isnan(result["power"])


@pytest.mark.slow
def test_full_study(study):
    """Every case of the study on the full model (about fifteen minutes). Thesis Tables 6-8 and 11:
    the same forward-flight optimum, 875-876 hp near 128-134 ft/s and 35.8-36.2 rad/s, from every
    start, with the blade-loading limit inactive there; about 40 % below the hover power."""
    results = {r["label"]: r for r in study.cases(load(study.VEHICLE), quick=False)}
    forward = [r for label, r in results.items() if label.startswith("forward flight from [1")]
    assert len(forward) == 7                      # [135, 35.2] (no trim), [135, 37], [165, 48] x 3 formulations
    converged = [r for r in forward if np.isfinite(r["power"])]
    assert len(converged) == 6
    for r in converged:
        assert r["success"]
        assert 110.0 <= r["flight_speed"] / study.FT <= 135.0
        assert 35.0 <= r["rotor_speed"] <= 38.0
        assert 860.0 <= r["power"] / study.HP <= 890.0
        assert r.get("ct_sigma_margin", -1.0) < 0.0
        assert all(row["max_residual"] <= 1e-8 for row in r["history"])
    hover = results["hover (Table 3)"]
    assert converged[0]["power"] < 0.62 * hover["history"][0]["objective"]
