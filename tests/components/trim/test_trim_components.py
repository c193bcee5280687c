"""Loads by force summation, inflow states, flight state and trim residuals: partials by
complex step on reduced sizes, and bad input."""

import dataclasses

import numpy as np
import pytest
import scipy.integrate
from scipy.optimize import brentq

from mdo_rotor.components.aerodynamics.inflow_comps import FlightStateComp, InflowStatesComp
from mdo_rotor.components.trim import classical
from mdo_rotor.components.trim.rotor_loads_comp import AERO_SHAPES, INERTIAL_SHAPES, RotorLoadsComp
from mdo_rotor.components.trim.wind_tunnel_trim_comp import WindTunnelTrimComp
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials, run_component, varied_planform

N_ELEMENTS, N_MODES, N_RADIAL = 3, 3, 4
N_AZIMUTH = 20            # a multiple of the 4 blades that resolves 8/rev


def coupled_rotor():
    rotor = load("murugan2005_rotor")
    hub = dataclasses.replace(rotor.hub, precone=np.radians(2.5), delta3=np.radians(15.0))
    return dataclasses.replace(rotor, hub=hub)


def symmetric(G):
    """Foreshortening matrices are symmetric in the two modes."""
    return G + np.transpose(G, (0, 2, 1))


def loads_inputs(rng, n_i):
    inputs = {f"aero_{kind}": rng.normal(size=(N_MODES, N_RADIAL)) * 0.1 for kind in AERO_SHAPES}
    inputs.update({f"inertial_{kind}": rng.normal(size=(N_MODES, n_i)) * 0.1 for kind in INERTIAL_SHAPES})
    inputs.update({
        "modal_coordinates": rng.normal(size=(N_AZIMUTH, N_MODES)) * 0.2,
        "inertial_shortening": symmetric(rng.normal(size=(n_i, N_MODES, N_MODES)) * 0.01),
        "aero_shortening": symmetric(rng.normal(size=(N_RADIAL, N_MODES, N_MODES)) * 0.01),
        "tip_flap": rng.normal(size=N_MODES),
        "mass_per_length": rng.uniform(5, 7, N_ELEMENTS), "cg_offset": rng.uniform(-0.01, 0.01, N_ELEMENTS),
        "polar_inertia_per_length": rng.uniform(0.1, 0.2, N_ELEMENTS),
        "rotor_speed": 39.0, "advance_ratio": 0.3, "normal_flow_ratio": 0.02, "inflow_0": 0.04,
        "inflow_sin": -0.01, "inflow_cos": 0.02, "density": 1.1, "speed_of_sound": 335.0,
        "collective": 0.12, "cyclic_cos": 0.02, "cyclic_sin": -0.05,
    })
    inputs.update(varied_planform(load("murugan2005_rotor"), N_RADIAL, rng))
    return inputs


@pytest.mark.parametrize("outputs", ["performance", "vibratory"])
def test_loads_partials(outputs):
    rotor = coupled_rotor()
    rng = np.random.default_rng(3)
    comp = RotorLoadsComp(rotor=rotor, num_azimuth=N_AZIMUTH, num_radial=N_RADIAL, num_elements=N_ELEMENTS,
                          num_modes=N_MODES, camber=True, unsteady=True, outputs=outputs, solidity=0.07)
    inputs = loads_inputs(rng, 3 * N_ELEMENTS)
    inputs["camber"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 1e-3
    inputs["camber_rate"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 0.1
    inputs["lag_state_1"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 1e-3
    inputs["lag_state_2"] = rng.normal(size=(N_AZIMUTH, N_RADIAL)) * 1e-3
    if outputs == "performance":
        inputs["shaft_angle"] = 0.05
    check_partials(comp, inputs, atol=1e-7, rtol=1e-7)


def test_loads_partials_of_a_rigid_hingeless_blade():
    rotor = load("schank2008_naca_gyroplane_rotor")
    comp = RotorLoadsComp(rotor=rotor, num_azimuth=N_AZIMUTH, num_radial=N_RADIAL, num_elements=N_ELEMENTS)
    rng = np.random.default_rng(4)
    inputs = {k: v for k, v in loads_inputs(rng, 3 * N_ELEMENTS).items()
              if not k.startswith(("aero_", "inertial_", "modal", "tip"))}
    inputs["shaft_angle"] = -0.1
    check_partials(comp, inputs, atol=1e-7, rtol=1e-7)


def test_loads_reject_azimuths_that_are_no_multiple_of_the_blades():
    with pytest.raises(ValueError, match="multiple of the 4 blades"):
        run_component(RotorLoadsComp(rotor=load("murugan2005_rotor"), num_azimuth=10, num_modes=2), {})
    with pytest.raises(ValueError, match="need more than 16 azimuths"):
        run_component(RotorLoadsComp(rotor=load("murugan2005_rotor"), num_azimuth=16, num_modes=2,
                                     outputs="vibratory"), {})


@pytest.mark.parametrize("model", ["uniform", "linear", "pitt_peters"])
def test_inflow_states_partials(model):
    """Complex-step partials, checked by central differences."""
    inputs = {"CT": 0.006, "C_roll": 2e-4, "C_pitch": -3e-4, "advance_ratio": 0.3, "normal_flow_ratio": 0.03,
              "inflow_0": 0.01, "inflow_sin": -0.01, "inflow_cos": 0.005}
    check_partials(InflowStatesComp(model=model), inputs, method="fd", step=1e-7, atol=1e-6, rtol=1e-6)


def inflow_residuals(model, **values):
    problem = run_component(InflowStatesComp(model=model), values)
    problem.model.run_apply_nonlinear()
    return {name: problem.model.comp._residuals[name][0] for name in ("inflow_0", "inflow_sin", "inflow_cos")}


def test_inflow_states_solve_momentum_theory():
    """Hover: lambda = sqrt(CT/2); forward flight: Glauert's lambda_i = CT/(2 sqrt(mu^2 + lambda^2))
    with Drees' gradients k_x = 4/3 (1 - cos chi - 1.8 mu^2)/sin chi, k_y = -2 mu (Johnson,
    Rotorcraft Aeromechanics, 2013, section 11.2) and, for Pitt-Peters in hover, the momentum mean."""
    ct = 0.006
    hover = inflow_residuals("uniform", CT=ct, advance_ratio=0.0, normal_flow_ratio=0.0, inflow_0=np.sqrt(ct / 2))
    assert max(abs(v) for v in hover.values()) < 1e-14
    mu, nf, lam_i = 0.25, -0.01, 0.0098
    total = nf + lam_i
    chi = np.arctan2(mu, total)
    k_x, k_y = 4 / 3 * (1 - np.cos(chi) - 1.8 * mu**2) / np.sin(chi), -2 * mu
    ct_glauert = lam_i * 2 * np.sqrt(mu**2 + total**2)
    drees = inflow_residuals("linear", CT=ct_glauert, advance_ratio=mu, normal_flow_ratio=nf, inflow_0=lam_i,
                             inflow_sin=k_y * lam_i, inflow_cos=k_x * lam_i)
    assert max(abs(v) for v in drees.values()) < 1e-14
    pitt = inflow_residuals("pitt_peters", CT=ct, advance_ratio=0.0, normal_flow_ratio=0.0, inflow_0=np.sqrt(ct / 2))
    assert abs(pitt["inflow_0"]) < 1e-14


def test_flight_state_and_trim_partials():
    check_partials(FlightStateComp(radius=4.9), {"flight_speed": 60.0, "shaft_angle": 0.07, "rotor_speed": 40.0})
    rotor = load("murugan2005_rotor")
    trim = {"collective": "thrust", "cyclic_cos": "flap_sin", "shaft_angle": "propulsive_force",
            "rotor_speed": "torque"}
    check_partials(WindTunnelTrimComp(trim=trim, rotor=rotor, solidity=0.07),
                   {"thrust": 1.0e4, "flapping": [0.03, 0.01, -0.02], "propulsive_force": 200.0, "torque": 10.0,
                    "thrust_target": 9000.0})


def test_trim_rejects_unknown_pairs():
    rotor = load("murugan2005_rotor")
    with pytest.raises(ValueError, match="unknown trim control 'pitch'"):
        run_component(WindTunnelTrimComp(trim={"pitch": "thrust"}, rotor=rotor, solidity=0.07), {})
    with pytest.raises(ValueError, match="unknown trim target 'drag'"):
        run_component(WindTunnelTrimComp(trim={"collective": "drag"}, rotor=rotor, solidity=0.07), {})
    with pytest.raises(ValueError, match="used once"):
        run_component(WindTunnelTrimComp(trim={"collective": "thrust", "cyclic_cos": "thrust"}, rotor=rotor,
                                         solidity=0.07), {})


def test_beam_loads_partials():
    from mdo_rotor.components.trim.beam_loads_comp import BeamLoadsComp

    rotor = coupled_rotor()
    rng = np.random.default_rng(5)
    n_az = 8
    comp = BeamLoadsComp(rotor=rotor, num_azimuth=n_az, num_radial=N_RADIAL, num_elements=N_ELEMENTS,
                         num_modes=N_MODES, solidity=0.07)
    inputs = loads_inputs(rng, 3 * N_ELEMENTS)
    inputs["modal_coordinates"] = inputs["modal_coordinates"][:n_az]
    inputs["mode_shapes"] = rng.normal(size=(N_MODES, 5 * (N_ELEMENTS + 1))) * 0.1
    inputs["node_shortening"] = symmetric(rng.normal(size=(N_ELEMENTS + 1, N_MODES, N_MODES)) * 0.01)
    check_partials(comp, inputs, atol=1e-6, rtol=1e-7)


def test_beam_loads_at_the_tip_vanish_and_the_axial_force_is_the_centrifugal_pull():
    """A rigid, non-flapping blade: the axial force at radius r is the centrifugal pull
    Omega^2 int_r^R m r' dr' (the airloads' radial components are small), and the tip carries no
    load."""
    rotor = load("schank2008_naca_gyroplane_rotor")
    from mdo_rotor.components.trim.beam_loads_comp import BeamLoadsComp

    n_e = 4
    mass = 1.674
    problem = run_component(BeamLoadsComp(rotor=rotor, num_azimuth=8, num_radial=6, num_elements=n_e),
                            {"mass_per_length": np.full(n_e, mass), "rotor_speed": rotor.rotor_speed,
                             "advance_ratio": 0.0, "inflow_0": 0.0, "collective": 0.0})
    loads = problem.get_val("beam_loads")
    nodes = np.linspace(rotor.structural_root, rotor.radius, n_e + 1)
    pull = rotor.rotor_speed**2 * mass * (rotor.radius**2 - nodes**2) / 2
    assert loads[:, :, 0] == pytest.approx(np.broadcast_to(pull, (8, n_e + 1)), rel=1e-6, abs=1e-6)
    assert np.abs(loads[:, -1]).max() < 1e-9


@pytest.mark.parametrize("inflow", [1e-4, 0.05, 1.38])
def test_axial_thrust_integrals(inflow):
    """The thrust integrals of the trim guess with exact inflow angles: int r U dr and
    int r^2 U dr (U = sqrt(r^2 + l^2)) in closed form, int r U atan(l/r) dr by adaptive
    quadrature; at small inflow the classical 1/3, 1/4 and l/2 (Johnson, Helicopter Theory,
    section 5.3)."""
    pitch, twist, inflow_term = classical.axial_thrust_integrals(inflow)
    a = inflow
    assert pitch == pytest.approx(((1 + a**2) ** 1.5 - a**3) / 3, rel=1e-10)
    assert twist == pytest.approx((2 + a**2) * np.sqrt(1 + a**2) / 8
                                  - a**4 / 8 * (np.log(1 + np.sqrt(1 + a**2)) - np.log(a)), rel=1e-8)
    quadrature = scipy.integrate.quad(lambda r: r * np.hypot(r, a) * np.arctan2(a, r), 0.0, 1.0,
                                      epsabs=1e-13, epsrel=1e-12)[0]
    assert inflow_term == pytest.approx(quadrature, rel=1e-6)
    if inflow < 0.01:
        assert (pitch, twist, inflow_term) == pytest.approx((1 / 3, 1 / 4, inflow / 2), rel=1e-3)


def test_vehicle_equations_partials():
    """The explicit trim equations of a vehicle (thesis helicopter: tail rotor, fuselage drag):
    complex-step partials against central differences at a non-trivial flight state."""
    from mdo_rotor.components.trim.vehicle_trim_comps import VehicleEquationsComp, vehicle_trim

    vehicle = load("schank2008_helicopter")
    comp = VehicleEquationsComp(vehicle=vehicle, equations=tuple(vehicle_trim(vehicle).values()), solidity=0.0925)
    inputs = {"thrust": 6.5e4, "H_force": 800.0, "Y_force": -300.0, "roll_moment": 2e3, "pitch_moment": -1e3,
              "torque": 4e4, "flight_speed": 40.0, "pitch_attitude": -0.05, "roll_attitude": -0.04,
              "tail_rotor_thrust": 5e3, "climb_angle": 0.02}
    check_partials(comp, inputs, method="fd", atol=1e-6, rtol=1e-5, step=1e-6, step_calc="rel")


@pytest.mark.parametrize("model", ["uniform", "linear", "pitt_peters"])
@pytest.mark.parametrize("mu", [0.0, 0.25])
def test_inflow_states_are_odd_in_the_loading(model, mu):
    """Mirror symmetry of momentum theory (with the shaft normal to the flow): negating the thrust,
    the lift moments and the induced inflow negates every residual, so a negative thrust has the
    upward inflow of the positive one (Johnson, Rotorcraft Aeromechanics, 2013, section 4.1)."""
    values = {"CT": 0.006, "C_roll": 2e-4, "C_pitch": -3e-4, "advance_ratio": mu, "normal_flow_ratio": 0.0,
              "inflow_0": 0.04, "inflow_sin": -0.01, "inflow_cos": 0.005}
    flipped = {k: (v if k in ("advance_ratio", "normal_flow_ratio") else -v) for k, v in values.items()}
    up, down = inflow_residuals(model, **values), inflow_residuals(model, **flipped)
    for name in up:
        assert down[name] == pytest.approx(-up[name], abs=1e-15)


@pytest.mark.parametrize("model", ["uniform", "linear", "pitt_peters"])
def test_inflow_states_at_zero_thrust_in_hover(model):
    """Zero thrust and no moments in hover: the state with no induced flow satisfies every model,
    and the residuals stay finite with finite slopes there (the mass-flow parameters vanish, as
    in ``inflow.momentum_residual``), checked by central differences about it."""
    zero = {"CT": 0.0, "C_roll": 0.0, "C_pitch": 0.0, "advance_ratio": 0.0, "normal_flow_ratio": 0.0,
            "inflow_0": 0.0, "inflow_sin": 0.0, "inflow_cos": 0.0}
    assert all(value == 0.0 for value in inflow_residuals(model, **zero).values())
    near = dict(zero, CT=2e-6, C_roll=1e-8, C_pitch=-1e-8, inflow_0=1e-3, inflow_sin=1e-5, inflow_cos=-1e-5)
    check_partials(InflowStatesComp(model=model), near, method="fd", step=1e-9, atol=1e-6, rtol=1e-5)


def test_pitt_peters_states_give_colemans_gradient_in_forward_flight():
    """Steady Pitt-Peters with thrust only: lambda_0 = CT/(2 V_T) and lambda_c = (15 pi/32)
    tan(chi/2) lambda_0, Coleman-Feingold-Stempin's gradient (Peters & HaQuang, JAHS 33(4), 1988)."""
    mu, ct = 0.2, 0.006
    lam0 = brentq(lambda v: v - ct / (2 * np.hypot(mu, v)), 1e-6, 1.0, xtol=1e-15)
    lam_c = 15 * np.pi / 32 * np.tan(np.arctan2(mu, lam0) / 2) * lam0
    residuals = inflow_residuals("pitt_peters", CT=ct, C_roll=0.0, C_pitch=0.0, advance_ratio=mu,
                                 normal_flow_ratio=0.0, inflow_0=lam0, inflow_sin=0.0, inflow_cos=lam_c)
    assert max(abs(v) for v in residuals.values()) < 1e-15
