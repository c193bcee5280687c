"""Components of the periodic response: modal coefficients, rigid-blade modes, the collocated
modal equations. Partials by complex step on reduced sizes, with every coupling switched on."""

import dataclasses

import numpy as np
import pytest

from mdo_rotor.components.dynamics import beam_fe, modal_sampling
from mdo_rotor.components.dynamics.blade_response_comp import AERO_SHAPES, BladeResponseComp
from mdo_rotor.components.dynamics.modal_coefficients_comp import ModalCoefficientsComp
from mdo_rotor.components.dynamics.rigid_blade_modes_comp import RigidBladeModesComp
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials, run_component, varied_planform

N_ELEMENTS, N_MODES, N_RADIAL, N_AZIMUTH = 4, 3, 4, 8


def coupled_rotor():
    """Seed 002's rotor on an articulated hub with dampers, precone and pitch-flap coupling."""
    rotor = load("murugan2005_rotor")
    hub = dataclasses.replace(rotor.hub, type="articulated", flap_damper=300.0, lag_damper=900.0,
                              precone=np.radians(2.5), delta3=np.radians(20.0))
    return dataclasses.replace(rotor, hub=hub)


def random_shapes(rotor, rng):
    return rng.normal(size=(N_MODES, beam_fe.DOF_PER_NODE * (N_ELEMENTS + 1))) * 0.2


def test_sampling_reproduces_the_hermite_interpolant_and_foreshortening():
    """A cubic w(r) = r^3 is represented exactly by the Hermite DOFs; its foreshortening
    int_0^r (3 s^2)^2 ds = 9 r^5/5 is integrated exactly."""
    nodes = np.linspace(0.0, 1.0, 4)
    dof = np.zeros(beam_fe.DOF_PER_NODE * nodes.size)
    dof[beam_fe.W::beam_fe.DOF_PER_NODE] = nodes**3
    dof[beam_fe.WP::beam_fe.DOF_PER_NODE] = 3 * nodes**2
    r = np.array([0.1, 0.37, 0.5, 0.91, 1.0])
    rows = modal_sampling.interpolation_rows(nodes, r)
    assert rows["w"] @ dof == pytest.approx(r**3, rel=1e-12)
    assert rows["w1"] @ dof == pytest.approx(3 * r**2, rel=1e-12)
    S = modal_sampling.shortening_matrices(nodes, r)
    assert np.einsum("a,jab,b->j", dof, S, dof) == pytest.approx(9 * r**5 / 5, rel=1e-12)
    with pytest.raises(ValueError, match="sample radii"):
        modal_sampling.interpolation_rows(nodes, np.array([1.2]))


def test_modal_coefficients_partials():
    rotor = coupled_rotor()
    rng = np.random.default_rng(1)
    x = np.linspace(0.3, 0.95, N_RADIAL)
    comp = ModalCoefficientsComp(rotor=rotor, num_elements=N_ELEMENTS, num_modes=N_MODES, r_over_R=x)
    check_partials(comp, {"mode_shapes": random_shapes(rotor, rng), "mass_per_length": rng.uniform(4, 8, N_ELEMENTS)},
                   atol=1e-8, rtol=1e-8)


def test_rigid_flap_frequency_of_a_uniform_blade():
    """Uniform blade, hinge offset e: nu_flap^2 = 1 + 3e/(2(1 - e)) and nu_lag^2 = 3e/(2(1 - e))
    (e over R; Johnson, Rotorcraft Aeromechanics, 2013, Eq. 16.30 for a uniform blade)."""
    rotor = load("schank2008_helicopter_main_rotor")
    e = rotor.structural_root / rotor.radius
    mass = np.full(6, 9.945)
    problem = run_component(RigidBladeModesComp(rotor=rotor, num_elements=6),
                            {"mass_per_length": mass, "rotor_speed": rotor.rotor_speed})
    nu = problem.get_val("frequencies_per_rev")
    spring = rotor.hub.flap_spring / (rotor.rotor_speed**2 * 9.945 * (rotor.radius * (1 - e)) ** 3 / 3)
    assert nu[0] == pytest.approx(np.sqrt(1 + 1.5 * e / (1 - e) + spring), rel=1e-12)
    # mass normalization: W^T M W = 1 with W = (r - e)/sqrt(I)
    inertia = 9.945 * (rotor.radius - rotor.structural_root) ** 3 / 3
    tip = problem.get_val("mode_shapes")[0, -beam_fe.DOF_PER_NODE + beam_fe.W]
    assert tip == pytest.approx((rotor.radius - rotor.structural_root) / np.sqrt(inertia), rel=1e-12)
    # its partials are complex step: check them by central differences
    check_partials(RigidBladeModesComp(rotor=rotor, num_elements=6),
                   {"mass_per_length": mass * np.linspace(0.8, 1.2, 6), "rotor_speed": 25.0}, method="fd",
                   step=1e-6, step_calc="rel", atol=1e-6, rtol=1e-6)


@pytest.mark.parametrize("camber, unsteady", [(False, False), (True, False), (True, True)])
def test_response_partials(camber, unsteady):
    rotor = coupled_rotor()
    rng = np.random.default_rng(2)
    comp = BladeResponseComp(rotor=rotor, num_azimuth=N_AZIMUTH, num_radial=N_RADIAL, num_modes=N_MODES, camber=camber,
                             unsteady=unsteady)
    inputs = {f"aero_{kind}": rng.normal(size=(N_MODES, N_RADIAL)) * 0.1 for kind in AERO_SHAPES}
    inputs.update({
        "modal_coordinates": rng.normal(size=(N_AZIMUTH, N_MODES)) * 0.2,
        "frequencies_per_rev": np.array([1.1, 0.7, 3.9]),
        "modal_damping": rng.normal(size=(N_MODES, N_MODES)) * 3.0,
        "coriolis": rng.normal(size=(N_MODES,) * 3),
        "precone_coupling": rng.normal(size=(N_MODES, N_MODES)),
        "precone_load": rng.normal(size=N_MODES),
        "aero_lag_shortening": (lambda G: G + np.transpose(G, (0, 2, 1)))(rng.normal(size=(N_RADIAL, N_MODES, N_MODES)) * 0.05),
        "rotor_speed": 39.0, "advance_ratio": 0.3, "normal_flow_ratio": 0.02, "inflow_0": 0.04,
        "inflow_sin": -0.01, "inflow_cos": 0.02, "density": 1.1, "speed_of_sound": 335.0,
        "collective": 0.12, "cyclic_cos": 0.02, "cyclic_sin": -0.05,
    })
    inputs.update(varied_planform(rotor, N_RADIAL, rng))
    if camber:
        inputs["camber"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 1e-3
        inputs["camber_rate"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 0.1
    if unsteady:
        inputs["lag_state_1"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 1e-3
        inputs["lag_state_2"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 1e-3
    check_partials(comp, inputs, atol=1e-8, rtol=1e-7)


def test_response_rejects_a_rotor_without_airfoils():
    rotor = dataclasses.replace(load("murugan2005_rotor"), airfoils=())
    with pytest.raises(ValueError, match="chord and an airfoil"):
        run_component(BladeResponseComp(rotor=rotor, num_modes=2), {})
