"""Vehicle trim components: the shaft-angle relation, the equilibrium residuals of a hovering
helicopter, and the power and efficiency definitions, each against closed forms, with partials."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from mdo_rotor.components.trim.vehicle_trim_comps import (
    ShaftAngleComp,
    VehicleEquilibriumComp,
    VehiclePerformanceComp,
    vehicle_trim,
)
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials, run_component


def test_shaft_angle_is_attitude_less_climb_and_forward_tilt():
    """alpha_s = Theta - gamma - tau (docs/theory/vehicle.md): nose up 0.1, climbing 0.03, fixed
    forward tilt 0.05 plus 0.02 of tilting shaft gives 0.1 - 0.03 - 0.07 = 0."""
    inputs = {"pitch_attitude": 0.1, "climb_angle": 0.03, "shaft_tilt": 0.02}
    problem = run_component(ShaftAngleComp(fixed_tilt=0.05), inputs)
    assert problem.get_val("shaft_angle")[0] == pytest.approx(0.0, abs=1e-15)
    check_partials(ShaftAngleComp(fixed_tilt=0.05), inputs)


def hover_equilibrium(thrust_factor):
    """The thesis helicopter in hover, level, its rotor thrust a multiple of the weight along the
    shaft and no other hub load: residuals of VehicleEquilibriumComp."""
    vehicle = load("schank2008_helicopter")
    comp = VehicleEquilibriumComp(vehicle=vehicle, trim=vehicle_trim(vehicle), solidity=0.0925)
    problem = run_component(comp, {"thrust": thrust_factor * vehicle.gross_weight, "flight_speed": 0.0})
    problem.model.run_apply_nonlinear()
    residuals = problem.model.comp._residuals
    return vehicle, {name: float(residuals[name][0]) for name in vehicle_trim(vehicle)}


def test_hovering_helicopter_balances_when_thrust_equals_weight():
    """Level hover, the c.g. on the shaft (the built-in's assumption), no tail-rotor thrust, no
    torque, no fuselage drag at V = 0: every equation balances at T = W; 1 % more thrust leaves
    only the vertical force, 1 % of the weight (the equations' scale)."""
    _, balanced = hover_equilibrium(1.0)
    assert all(abs(value) < 1e-12 for value in balanced.values()), balanced
    _, excess = hover_equilibrium(1.01)
    assert abs(excess["collective"]) == pytest.approx(0.01, rel=1e-12)      # collective pairs with F_z
    assert all(abs(value) < 1e-12 for name, value in excess.items() if name != "collective")


def test_vehicle_equilibrium_partials():
    """Complex-step partials (residuals over inputs and over the trim unknowns) against central
    differences at a forward-flight state with every trim unknown non-zero."""
    vehicle = load("schank2008_helicopter")
    comp = VehicleEquilibriumComp(vehicle=vehicle, trim=vehicle_trim(vehicle), solidity=0.0925)
    inputs = {"thrust": 6.5e4, "H_force": 800.0, "Y_force": -300.0, "roll_moment": 2e3, "pitch_moment": -1e3,
              "torque": 4e4, "flight_speed": 40.0, "climb_angle": 0.02}
    problem = run_component(comp, inputs)
    for name, value in {"pitch_attitude": -0.05, "roll_attitude": -0.04, "tail_rotor_thrust": 5e3,
                        "collective": 0.15, "cyclic_cos": 0.02, "cyclic_sin": -0.05}.items():
        problem.set_val(name, value)
    data = problem.check_partials(method="fd", form="central", step=1e-6, step_calc="rel", compact_print=True,
                                  out_stream=None)
    assert_check_partials(data, atol=1e-6, rtol=1e-5)


def test_performance_definitions_of_the_compound():
    """The compound gyroplane (wing, auxiliary thrust, no tail rotor): auxiliary power T V/eta,
    total = rotor + auxiliary, equivalent drag P/V, L/D = W V/P, wing CL = a (alpha + i - alpha_0)
    with alpha the pitch attitude less the climb angle."""
    vehicle = load("schank2008_compound_gyroplane")
    inputs = {"power": 2.0e5, "flight_speed": 120.0, "density": 0.46, "rotor_speed": 20.0, "pitch_attitude": 0.03,
              "climb_angle": 0.01, "auxiliary_thrust": 1.5e4}
    problem = run_component(VehiclePerformanceComp(vehicle=vehicle), inputs)
    auxiliary = 1.5e4 * 120.0 / vehicle.auxiliary_thrust.propulsive_efficiency
    total = 2.0e5 + auxiliary
    wing = vehicle.wing
    expected = {"tail_rotor_power": 0.0, "auxiliary_power": auxiliary, "total_power": total,
                "equivalent_drag": total / 120.0, "lift_to_drag": vehicle.gross_weight * 120.0 / total,
                "wing_CL": wing.lift_slope * (0.02 + wing.incidence - wing.zero_lift_angle)}
    for name, value in expected.items():
        assert problem.get_val(name)[0] == pytest.approx(value, rel=1e-12, abs=1e-12), name
    # the component's own partials are complex step: check them by central differences
    check_partials(VehiclePerformanceComp(vehicle=vehicle), inputs, method="fd", atol=1e-6, rtol=1e-6, step=1e-6,
                   step_calc="rel")


def test_performance_partials_with_a_tail_rotor():
    """The helicopter's tail-rotor power (momentum theory, rotor speed geared to the main rotor):
    positive for a positive thrust; complex-step partials."""
    vehicle = load("schank2008_helicopter")
    inputs = {"power": 7.0e5, "flight_speed": 40.0, "density": 1.2, "rotor_speed": 38.0, "pitch_attitude": -0.03,
              "climb_angle": 0.0, "tail_rotor_thrust": 5.0e3}
    problem = check_partials(VehiclePerformanceComp(vehicle=vehicle), inputs, method="fd", atol=1e-6, rtol=1e-6,
                             step=1e-6, step_calc="rel")
    assert problem.get_val("tail_rotor_power")[0] > 0.0
    assert problem.get_val("total_power")[0] == pytest.approx(7.0e5 + problem.get_val("tail_rotor_power")[0])
    assert np.isfinite(problem.get_val("lift_to_drag")[0])
