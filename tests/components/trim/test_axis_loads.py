"""BladeLoadsAtAxisComp: the root loads moved to the rotation axis by r x F (closed form) and its
analytic partials (check_partials)."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from mdo_rotor.components.trim.axis_loads_comp import BladeLoadsAtAxisComp, transfer_matrix


def problem_with(cos, sin, offset=0.157):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("axis", BladeLoadsAtAxisComp(max_harmonic=cos.shape[0] - 1, offset=offset),
                                promotes=["*"])
    problem.setup(force_alloc_complex=True)
    problem.set_val("root_loads_cos", cos)
    problem.set_val("root_loads_sin", sin)
    problem.run_model()
    return problem


def test_moments_about_the_axis_are_the_root_moments_plus_r_cross_f():
    """r = (e, 0, 0): r x F = (0, -e Fz, e Fy), so a pure vertical shear Fz at the hinge gives a flap moment
    -e Fz at the axis and a pure in-plane shear Fy a lag moment e Fy; forces and the torsion are unchanged."""
    rng = np.random.default_rng(2)
    cos, sin = rng.normal(size=(5, 6)), rng.normal(size=(5, 6))
    e = 0.157
    problem = problem_with(cos, sin, e)
    axis_cos = problem.get_val("axis_loads_cos")
    assert axis_cos[:, :4] == pytest.approx(cos[:, :4], rel=1e-15)
    assert axis_cos[:, 4] == pytest.approx(cos[:, 4] - e * cos[:, 2], rel=1e-14)
    assert axis_cos[:, 5] == pytest.approx(cos[:, 5] + e * cos[:, 1], rel=1e-14)
    force = np.array([1.0, 2.0, 3.0])
    moment_of_force = np.cross([e, 0.0, 0.0], force)
    assert (transfer_matrix(e) @ np.r_[force, 0, 0, 0])[3:] == pytest.approx(moment_of_force, abs=1e-15)


def test_amplitudes_and_the_mean():
    cos = np.zeros((3, 6))
    sin = np.zeros((3, 6))
    cos[0, 2], cos[2, 2], sin[2, 2] = -4.0, 3.0, 4.0          # mean -4, 2/rev amplitude 5 of Fz
    problem = problem_with(cos, sin, 0.5)
    amplitude = problem.get_val("axis_loads_nrev")
    assert amplitude[0, 2] == -4.0 and amplitude[2, 2] == pytest.approx(5.0, rel=1e-15)
    assert amplitude[2, 4] == pytest.approx(0.5 * 5.0, rel=1e-15)                # |My| = e |Fz|
    assert amplitude[1, :] == pytest.approx(np.zeros(6), abs=0.0)


def test_partials():
    rng = np.random.default_rng(3)
    problem = problem_with(rng.normal(size=(9, 6)), rng.normal(size=(9, 6)))
    assert_check_partials(problem.check_partials(method="cs", out_stream=None), atol=1e-10, rtol=1e-10)


def test_axis_loads_of_a_trimmed_rotor_sum_to_its_hub_loads():
    """N_b blades in the same periodic motion: the fixed-frame vertical force and torque are N_b times one
    blade's vertical shear and moment about the shaft, harmonic by harmonic at multiples of N_b (the rotating
    z is the fixed Z), so hub Fz (0 and 4/rev) and the mean hub Mz are 4 x the axis loads' of a 4-bladed rotor."""
    from mdo_rotor.api import TrimmedRotorGroup, load

    rotor = load("murugan2005_rotor")
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_azimuth=20, num_radial=4, num_elements=4,
                                                           mode_counts={"flap": 2, "lag": 1, "torsion": 1}),
                                promotes=["*"])
    problem.model.add_subsystem("axis", BladeLoadsAtAxisComp(max_harmonic=2 * rotor.num_blades,
                                                             offset=float(rotor.structural_root)), promotes=["*"])
    problem.setup()
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-4.0))
    problem.set_val("CT_sigma_target", 0.07)
    problem.run_model()
    hub, axis = problem.get_val("hub_loads_nrev"), problem.get_val("axis_loads_nrev")
    assert hub[0, 2] == pytest.approx(4.0 * axis[0, 2], rel=1e-8)
    assert hub[4, 2] == pytest.approx(4.0 * axis[4, 2], rel=1e-8)
    assert hub[0, 5] == pytest.approx(4.0 * axis[0, 5], rel=1e-8)
