"""Vehicle trim: statics of the airframe loads, the thesis' helicopter power bucket, a gyroplane
with free rotor speed, the compound over its (V, Omega) box with failed trims recorded, seed
002's propulsive trim, total derivatives and bad input."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.atmosphere import isa
from mdo_rotor.components.trim import vehicle as kernel
from mdo_rotor.models.trimmed_vehicle import TrimmedVehicleGroup
from mdo_rotor.specs import load

FT, KT, HP = 0.3048, 0.514444, 745.7


def vehicle_problem(name, design_vars=(), **options):
    vehicle = load(name)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("vehicle", TrimmedVehicleGroup(vehicle=vehicle, **options), promotes=["*"])
    for design_var in design_vars:
        problem.model.add_design_var(design_var)
    if design_vars:
        problem.model.add_objective("total_power")
        problem.model.add_constraint("pitch_attitude", upper=1.0)
    problem.setup()
    return vehicle, problem


def hub_loads(**values):
    base = dict.fromkeys(kernel.HUB_OUTPUTS, 0.0)
    base.update(values)
    return base


def test_airframe_statics():
    """Hover, shaft vertical, c.g. under the hub: a thrust equal to the weight balances the
    vertical force; the shaft torque is a nose-right yawing moment the tail rotor's thrust Q/l
    cancels; tail thrust at hub height above the c.g. rolls the vehicle right by T_tr h."""
    vehicle = load("schank2008_helicopter")
    W, arm, h = vehicle.gross_weight, vehicle.tail_rotor.arm, vehicle.cg_z
    torque = 20000.0
    v = hub_loads(thrust=W, torque=torque)
    v.update(pitch=0.0, roll=0.0, climb=0.0, speed=0.0, density=1.225, tau=0.0, tail_thrust=torque / arm,
             auxiliary_thrust=0.0, elevator=0.0)
    force, moment, _ = kernel.airframe_loads(vehicle, v)
    assert force == pytest.approx((0.0, torque / arm, 0.0), abs=1e-9)
    assert moment == pytest.approx((h * torque / arm, 0.0, 0.0), abs=1e-6)


def test_edgewise_induced_velocity():
    """Glauert: v = sqrt(T/(2 rho A)) in hover and T/(2 rho A V) at high speed."""
    assert kernel.edgewise_induced_velocity(1000.0, 0.0, 1.2, 2.0) == pytest.approx(np.sqrt(1000.0 / 4.8))
    assert kernel.edgewise_induced_velocity(1000.0, 80.0, 1.2, 2.0) == pytest.approx(1000.0 / (4.8 * 80.0), rel=1e-3)


@pytest.fixture(scope="module")
def helicopter_sweep():
    """The thesis' sample helicopter at 40.2 rad/s (its Table 3 and Table 6 starting rotor speed)."""
    vehicle, problem = vehicle_problem("schank2008_helicopter", inflow="linear", warm_start=True)
    results = {}
    for speed in (0.0, 60.0, 130.0, 190.0):
        problem.set_val("flight_speed", speed * FT)
        problem.set_val("rotor_speed", 40.2)
        problem.run_model()
        results[speed] = {name: problem.get_val(name)[0] for name in
                          ("total_power", "power", "tail_rotor_thrust", "roll_attitude", "pitch_attitude", "torque",
                           "thrust")}
    return vehicle, results


def test_helicopter_power_bucket(helicopter_sweep):
    """Power falls from hover to the bucket (the induced power) and rises at high speed (profile and
    parasite power), as the thesis' Fig. 14; hover power near momentum theory's ideal."""
    vehicle, results = helicopter_sweep
    power = [results[v]["total_power"] for v in (0.0, 60.0, 130.0, 190.0)]
    assert power[0] > power[1] > power[2] and power[3] > power[2]
    rotor = vehicle.main_rotor
    ideal = vehicle.gross_weight**1.5 / np.sqrt(2 * 1.225 * rotor.disk_area)
    assert 1.1 < results[0.0]["power"] / ideal < 1.6            # a figure of merit of 0.6 to 0.9


def test_helicopter_trim_balances_torque_and_side_force(helicopter_sweep):
    """The tail rotor carries the main rotor's torque on its arm; the vehicle rolls left to
    balance the tail thrust (the thesis' negative roll attitudes, Table 3)."""
    vehicle, results = helicopter_sweep
    hover = results[0.0]
    arm = vehicle.tail_rotor.arm + vehicle.cg_x
    assert hover["tail_rotor_thrust"] * arm == pytest.approx(hover["torque"], rel=0.05)
    assert hover["roll_attitude"] < 0.0
    assert results[190.0]["pitch_attitude"] < results[60.0]["pitch_attitude"] < 0.0       # nose down to fly fast


def test_gyroplane_trims_with_free_rotor_speed():
    """The VPM M16 autorotates (zero torque) with its rotor speed out of the trim; the rotor speed
    rises and the pitch attitude falls with airspeed (the thesis, Figs. 32-33)."""
    vehicle, problem = vehicle_problem("schank2008_vpm_m16", inflow="linear")
    speeds, attitudes = [], []
    for mph in (40.0, 70.0):
        problem.set_val("flight_speed", mph * 0.44704)
        problem.set_val("collective", np.radians(2.5))
        problem.set_val("rotor_speed", vehicle.main_rotor.rotor_speed)
        problem.run_model()
        assert abs(problem.get_val("torque")[0]) < 1e-6 * vehicle.gross_weight * vehicle.main_rotor.radius
        speeds.append(problem.get_val("rotor_speed")[0])
        attitudes.append(problem.get_val("pitch_attitude")[0])
    assert speeds[1] > speeds[0] and attitudes[1] < attitudes[0]


def test_compound_box_records_the_trims_that_do_not_exist(tmp_path):
    """The thesis' compound over its box (200-350 kt, 12-25 rad/s, 30,000 ft): a DOE records every
    corner; where no trim exists the case is recorded as failed and the run goes on."""
    air = isa(9144.0)
    vehicle, problem = vehicle_problem("schank2008_compound_gyroplane_tilting", inflow="linear", num_modes=4,
                                       num_elements=6)
    problem.model.add_design_var("flight_speed", lower=200 * KT, upper=350 * KT)
    problem.model.add_design_var("rotor_speed", lower=12.0, upper=25.0)
    problem.model.add_objective("lift_to_drag", scaler=-1.0)
    problem.driver = om.DOEDriver(om.FullFactorialGenerator(levels=2))
    recorder = om.SqliteRecorder(str(tmp_path / "box.sql"))
    problem.driver.add_recorder(recorder)
    problem.driver.recording_options["includes"] = ["wing_CL", "lift_to_drag"]
    problem.setup()
    problem.set_val("collective", np.radians(1.0))
    problem.set_val("density", air.density)
    problem.set_val("speed_of_sound", air.speed_of_sound)
    problem.run_driver()
    problem.cleanup()
    cases = om.CaseReader(str(tmp_path / "box.sql")).get_cases("driver")
    assert len(cases) == 4
    trimmed = [case for case in cases if case.success]
    assert trimmed, "some corner of the box trims"
    for case in trimmed:
        assert 2.0 < case.get_val("lift_to_drag")[0] < 30.0 and abs(case.get_val("wing_CL")[0]) < 2.0


def test_seed002_helicopter_trims_propulsively():
    """Seed 002's rotor on a BO105-class helicopter (weight from CT/sigma = 0.07, Table 1) at
    mu = 0.3: the rotor thrust balances weight and drag, CT/sigma = 0.07 within the drag's share,
    the shaft tilts forward by atan(D/W) less the rotor's own H-force tilt."""
    vehicle, problem = vehicle_problem("murugan2005_helicopter", inflow="linear", num_modes=6)
    problem.set_val("flight_speed", 0.3 * vehicle.main_rotor.tip_speed)
    problem.run_model()
    drag = 0.5 * 1.225 * (0.3 * vehicle.main_rotor.tip_speed) ** 2 * vehicle.fuselage.drag_area
    assert problem.get_val("CT_sigma")[0] == pytest.approx(0.07 * np.hypot(1.0, drag / vehicle.gross_weight), rel=0.01)
    assert problem.get_val("shaft_angle")[0] == pytest.approx(-np.arctan(drag / vehicle.gross_weight), abs=0.02)


@pytest.mark.parametrize("name, design_vars, settings", [
    ("schank2008_helicopter", ("rotor_speed", "flight_speed"), {"flight_speed": 30.0, "rotor_speed": 40.2}),
    ("schank2008_vpm_m16", ("collective", "flight_speed"), {"flight_speed": 25.0, "collective": 0.044}),
    ("schank2008_compound_gyroplane_tilting", ("rotor_speed", "flight_speed"),
     {"flight_speed": 130.0, "rotor_speed": 16.0, "collective": 0.0175}),
    ("murugan2005_helicopter", ("chord", "twist"), {"flight_speed": 59.0}),      # the planform at every station
])
def test_vehicle_totals(name, design_vars, settings):
    """check_totals through each vehicle trim on a reduced rotor model (central differences)."""
    options = dict(num_modes=2, num_elements=4, num_radial=6, vibratory=False, inflow="linear")
    vehicle, problem = vehicle_problem(name, design_vars, **options)
    if vehicle.configuration == "compound":
        air = isa(9144.0)
        problem.set_val("density", air.density)
        problem.set_val("speed_of_sound", air.speed_of_sound)
    for key, value in settings.items():
        problem.set_val(key, value)
    problem.run_model()
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-5, rtol=1e-3)


def test_driver_trim_mode_equations_and_totals():
    """trim_by='driver': the vehicle's trim unknowns become inputs and its equations outputs.
    At the controls the Newton trim finds, every equation vanishes (the same equations); the
    totals of the equations and the power with respect to the controls and rotor speed pass
    check_totals (the blade response still Newton-solved inside)."""
    options = dict(num_modes=2, num_elements=4, num_radial=6, vibratory=False, inflow="linear")
    vehicle, newton = vehicle_problem("schank2008_helicopter", **options)
    newton.set_val("flight_speed", 30.0)
    newton.run_model()
    group = newton.model.vehicle
    unknowns = group.vehicle_trim
    _, driven = vehicle_problem("schank2008_helicopter", trim_by="driver", **options)
    driven.model.add_design_var("rotor_speed")
    for name in unknowns:
        driven.model.add_design_var(name)
    driven.model.add_objective("power")
    for equation in unknowns.values():
        driven.model.add_constraint(f"trim_{equation}", equals=0.0)
    driven.setup()
    driven.set_val("flight_speed", 30.0)
    for name in unknowns:
        driven.set_val(name, newton.get_val(name))
    driven.run_model()
    for equation in unknowns.values():
        assert abs(driven.get_val(f"trim_{equation}")[0]) < 1e-8
    assert driven.get_val("power")[0] == pytest.approx(newton.get_val("power")[0], rel=1e-8)
    data = driven.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=1e-3)


def test_vehicle_without_its_propulsor_is_refused():
    from mdo_rotor.specs import DefinitionError

    inline = {"kind": "vehicle", "name": "bare", "description": "no propulsor", "sources": ["test"],
              "configuration": "gyroplane", "gross_weight": 4000.0, "main_rotor": "schank2008_vpm_m16_rotor",
              "cg": {"z": 1.0}, "fuselage": {"drag_area": 0.5}}
    import yaml

    with pytest.raises(DefinitionError, match="auxiliary_thrust"):
        path = "bare_vehicle.yaml"
        with open(path, "w") as handle:
            yaml.safe_dump(inline, handle)
        try:
            load(path)
        finally:
            import os
            os.remove(path)
