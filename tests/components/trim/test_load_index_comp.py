"""Vibration and dynamic-load indices (Murugan & Ganguli, J. Aircraft 42(4), 2005, Eqs. 7-9)
against hand-computed norms of given harmonics."""

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.components.trim.load_index_comp import HubLoadIndexComp, load_index
from mdo_rotor.utils.testing import check_partials, run_component


def harmonics():
    """Coefficients 0..8/rev of [Fx, Fy, Fz, Mx, My, Mz]: 3-4-5 and 5-12-13 triangles at 4/rev
    (|F| = 5 N, |M| = 13 N m), 1/rev |F| = sqrt(1 + 4 + 4) = 3, |M| = sqrt(4 + 16 + 16 + 1) ..."""
    cos, sin = np.full((9, 6), 7.0), np.full((9, 6), -7.0)      # other harmonics must not enter
    cos[4], sin[4] = [3, 0, 0, 0, 0, 12], [0, 4, 0, 5, 0, 0]
    cos[1], sin[1] = [1, 2, 0, 2, 4, 0], [0, 0, 2, 4, 0, 1]
    cos[2], sin[2] = [0, 0, 6, 0, 0, 0], [0, 8, 0, 0, 0, 0]
    return cos, sin


def test_load_index_against_hand_values():
    """J = |F|/F_ref + |M|/M_ref with |F| the norm of the three n/rev amplitudes."""
    cos, sin = harmonics()
    refs = (100.0, 1000.0)
    assert load_index(cos, sin, 4, *refs)[0] == pytest.approx(5 / 100 + 13 / 1000, rel=1e-14)
    assert load_index(cos, sin, 1, *refs)[0] == pytest.approx(3 / 100 + np.sqrt(37) / 1000, rel=1e-14)
    assert load_index(cos, sin, 2, *refs)[0] == pytest.approx(10 / 100, rel=1e-14)
    with pytest.raises(ValueError, match="harmonic 9 is not among the 1..8/rev"):
        load_index(cos, sin, 9, *refs)
    with pytest.raises(ValueError, match="must both be \\(harmonics, 6\\)"):
        load_index(cos[:, :5], sin, 1, *refs)


def test_hub_load_index_comp_values_and_partials():
    cos, sin = harmonics()
    refs = {"force_reference": 100.0, "moment_reference": 1000.0}
    problem = run_component(HubLoadIndexComp(max_harmonic=8, vibration_harmonic=4, **refs),
                            {"hub_loads_cos": cos, "hub_loads_sin": sin, "root_loads_cos": cos,
                             "root_loads_sin": sin})
    assert problem.get_val("J_v")[0] == pytest.approx(0.063, rel=1e-14)
    assert problem.get_val("J_d1")[0] == pytest.approx(0.03 + np.sqrt(37) / 1000, rel=1e-14)
    assert problem.get_val("J_d2")[0] == pytest.approx(0.1, rel=1e-14)
    rng = np.random.default_rng(0)
    check_partials(HubLoadIndexComp(max_harmonic=8, vibration_harmonic=4, **refs),
                   {name: rng.normal(size=(9, 6)) for name in
                    ("hub_loads_cos", "hub_loads_sin", "root_loads_cos", "root_loads_sin")})


def test_hub_load_index_comp_rejects_a_harmonic_beyond_its_inputs():
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("indices", HubLoadIndexComp(max_harmonic=8, vibration_harmonic=9,
                                                               force_reference=1.0, moment_reference=1.0))
    with pytest.raises(ValueError, match="must be integers in 1..8"):
        problem.setup()
