"""The envelope of a trim: margins of the controls and attitudes to the limits of the rotor and
vehicle files, their partials, and the analyses reporting a trim beyond them as unconverged."""

import json

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from mdo_rotor import data as builtin_data
from mdo_rotor.cli import main
from mdo_rotor.components.trim.envelope import EnvelopeMarginsComp, envelope_violations
from mdo_rotor.specs import DefinitionError, load
from mdo_rotor.specs.limits import AttitudeLimits, ControlLimits

DEG = np.pi / 180.0


def margins_problem(rotor, vehicle=None, **values):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("envelope", EnvelopeMarginsComp(rotor=rotor, vehicle=vehicle), promotes=["*"])
    problem.setup(force_alloc_complex=True)
    for name, value in values.items():
        problem.set_val(name, value)
    problem.run_model()
    return problem


def test_default_limits_are_documented_and_no_wider_than_30_deg():
    limits = load("murugan2005_rotor").control_limits
    defaults = (limits.collective_min, limits.collective_max, limits.cyclic)
    assert defaults == pytest.approx((-10 * DEG, 30 * DEG, 25 * DEG))
    assert max(abs(limits.collective_min), limits.collective_max, limits.cyclic) <= 30 * DEG
    assert load("murugan2005_helicopter").attitude_limits == AttitudeLimits(20 * DEG, 20 * DEG, 30 * DEG)


def test_margins_against_their_definitions():
    """Collective 15 deg in [-10, 30]: (15 + 10) / 40 and (30 - 15) / 40; cyclic (3, 4) deg, 5 deg
    in magnitude against 25 deg: 1 - (5 / 25)^2."""
    rotor = load("murugan2005_rotor")
    problem = margins_problem(rotor, collective=15 * DEG, cyclic_cos=3 * DEG, cyclic_sin=4 * DEG)
    assert problem.get_val("envelope_margins") == pytest.approx([25 / 40, 15 / 40, 1 - (5 / 25) ** 2])


def test_vehicle_margins_and_partials():
    vehicle = load("schank2008_compound_gyroplane_tilting")
    problem = margins_problem(vehicle.main_rotor, vehicle, collective=5 * DEG, cyclic_cos=-2 * DEG,
                              cyclic_sin=6 * DEG, pitch_attitude=-4 * DEG, roll_attitude=1.5 * DEG,
                              shaft_tilt=10 * DEG, elevator=-3 * DEG, auxiliary_thrust=9000.0)
    comp = problem.model.envelope
    assert comp.margin_names == ("collective_min", "collective_max", "cyclic", "pitch_attitude", "roll_attitude",
                                 "shaft_tilt", "elevator", "auxiliary_thrust")
    margins = dict(zip(comp.margin_names, problem.get_val("envelope_margins")))
    assert margins["pitch_attitude"] == pytest.approx(1 - (4 / 20) ** 2)
    assert margins["shaft_tilt"] == pytest.approx(1 - (10 / 30) ** 2)
    assert margins["auxiliary_thrust"] == pytest.approx(1 - (9000.0 / vehicle.auxiliary_thrust.max_thrust) ** 2)
    assert_check_partials(problem.check_partials(method="cs", out_stream=None), atol=1e-10, rtol=1e-10)


def test_violations_name_the_control_and_the_file_field():
    rotor = load("murugan2005_rotor")
    values = {"collective": 43 * DEG, "cyclic_cos": 0.0, "cyclic_sin": -34 * DEG}
    found = envelope_violations(values.__getitem__, rotor)
    assert found[0].startswith("collective 43 deg is outside its range -10 deg to 30 deg (control_limits of rotor")
    assert found[1].startswith("cyclic (magnitude of cyclic_cos and cyclic_sin) 34 deg is beyond +-25 deg")
    inside = {"collective": 8 * DEG, "cyclic_cos": 2 * DEG, "cyclic_sin": -3 * DEG}
    assert envelope_violations(inside.__getitem__, rotor) == []


def test_a_rotor_file_may_declare_its_limits(write_yaml):
    text = ("kind: rotor\nname: r\nnum_blades: 4\nradius: 5.0\nroot_cutout: 0.5\nrotor_speed: 40.0\n"
            "hub: {type: hingeless, hinge_offset: 0.1}\n"
            "control_limits: {collective_min: -2 deg, collective_max: 18 deg, cyclic: 12 deg}\n")
    assert load(write_yaml(text)).control_limits == ControlLimits(-2 * DEG, 18 * DEG, 12 * DEG)
    with pytest.raises(DefinitionError, match="collective_max: must exceed collective_min"):
        load(write_yaml(text.replace("collective_max: 18 deg", "collective_max: -5 deg")))
    with pytest.raises(DefinitionError, match="control_limits.cyclic: must be at most"):
        load(write_yaml(text.replace("cyclic: 12 deg", "cyclic: 85 deg")))


def run_json(argv, capsys):
    status = main(argv + ["--json"])
    return status, json.loads(capsys.readouterr().out)


def test_a_helicopter_trimmed_beyond_its_attitude_limit_is_not_converged(capsys):
    """Seed 002's helicopter at 99 m/s: the Newton solve succeeds with the nose 21 deg down, beyond
    the default 20 deg pitch-attitude limit, so the trim is reported as unconverged (exit 1)."""
    status, report = run_json(["trim", "murugan2005_helicopter", "--speed", "99", "--modes", "4"], capsys)
    assert status == 1 and report["converged"] is False and report["within_limits"] is False
    assert "pitch attitude" in report["message"] and "attitude_limits.pitch" in report["message"]
    assert report["attitudes"]["pitch"] < -20 * DEG


def test_a_rotor_trimmed_beyond_its_collective_limit_is_not_converged(capsys, write_yaml):
    """Seed 002's rotor trims at mu = 0.3, CT/sigma = 0.07 with about 8 deg of collective: inside
    the default limits, and beyond a file's collective_max of 3 deg."""
    argv = ["--speed", "59.44", "--ct-sigma", "0.07", "--shaft-angle", "-4", "--modes", "4"]
    status, report = run_json(["trim", "murugan2005_rotor", *argv], capsys)
    assert status == 0 and report["within_limits"] is True and report["limit_violations"] == []
    assert 3 * DEG < report["controls"]["collective"] < 30 * DEG
    text = builtin_data.read_text("rotor", "murugan2005_rotor") + "control_limits: {collective_max: 3 deg}\n"
    status, report = run_json(["trim", str(write_yaml(text)), *argv], capsys)
    assert status == 1 and report["converged"] is False and report["within_limits"] is False
    assert len(report["limit_violations"]) == 1
    assert report["limit_violations"][0].startswith("collective") and "to 3 deg" in report["message"]
