"""Command-line flags get the care definition files get: each bad value is exit status 2 with one
line naming the flag; a flag that does not apply to the target is an error, never ignored."""

import json

import numpy as np
import pytest

from mdo_rotor.cli import main

HOVER = ["hover", "kumar2010_hart2_rotor", "--ct-sigma", "0.08"]
TRIM = ["trim", "murugan2005_rotor", "--speed", "59", "--ct-sigma", "0.07"]
VEHICLE = ["trim", "schank2008_helicopter", "--speed", "30"]


def outcome(argv, capsys):
    """(exit status, stdout, stderr) of ``mdo-rotor argv`` run in this process."""
    try:
        status = main(argv)
    except SystemExit as stop:          # argparse's own usage errors
        status = stop.code
    captured = capsys.readouterr()
    return status, captured.out, captured.err


@pytest.mark.parametrize(
    "argv, flag, reason",
    [
        (["modes", "murugan2005_rotor", "--rpm", "nan"], "--rpm", "must be a finite number"),
        (["modes", "murugan2005_rotor", "--rotor-speed", "inf"], "--rotor-speed", "must be a finite number"),
        (["modes", "murugan2005_rotor", "--rpm", "5000"], "--rpm", "tip speed of 2587 m/s"),
        (["modes", "murugan2005_rotor", "--n-modes", "0"], "--n-modes", "must be from 1 to 60"),
        (["modes", "murugan2005_rotor", "--n-modes", "100000"], "--n-modes", "must be from 1 to 60"),
        (["modes", "murugan2005_rotor", "--elements", "100000000"], "--elements", "must be from 1 to 200"),
        (["modes", "murugan2005_rotor", "--collective", "75"], "--collective", "at most 60 deg"),
        (["modes", "murugan2005_rotor", "--elements", "x"], "--elements", "expected a whole number"),
        (HOVER + ["--rotor-speed", "inf"], "--rotor-speed", "must be a finite number"),
        (HOVER + ["--rotor-speed", "0"], "--rotor-speed", "must be positive"),
        (HOVER + ["--density", "0"], "--density", "must be above 0"),
        (HOVER + ["--density", "-1.2"], "--density", "must be above 0"),
        (HOVER + ["--density", "1.2", "--speed-of-sound", "-340"], "--speed-of-sound", "must be above 0"),
        (HOVER + ["--speed-of-sound", "300"], "--speed-of-sound", "applies with --density only"),
        (HOVER + ["--altitude", "1e6"], "--altitude", "the ISA's range"),
        (HOVER + ["--radial", "1"], "--radial", "must be from 2 to 1000"),
        (HOVER + ["--solidity", "0"], "--solidity", "must be above 0"),
        (["hover", "kumar2010_hart2_rotor", "--ct-sigma", "0"], "--ct-sigma", "must be above 0 and at most 0.3"),
        (["hover", "kumar2010_hart2_rotor", "--ct-sigma", "0.5"], "--ct-sigma", "must be above 0 and at most 0.3"),
        (["hover", "kumar2010_hart2_rotor", "--thrust", "-100"], "--thrust", "must be positive"),
        (["hover", "kumar2010_hart2_rotor", "--cp-sigma", "0"], "--cp-sigma", "must be positive"),
        (["hover", "kumar2010_hart2_rotor", "--collective", "61"], "--collective", "at most 60 deg"),
        (["axial", "kumar2010_hart2_rotor", "--speed", "400", "--collective", "10"], "--speed",
         "not below the speed of sound"),
        (["axial", "kumar2010_hart2_rotor", "--speed", "-5", "--collective", "10"], "--speed", "at least 0 m/s"),
        (TRIM + ["--azimuth", "5"], "--azimuth", "must be a multiple of the 4 blades"),
        (TRIM + ["--azimuth", "0"], "--azimuth", "must be from 1 to 360"),
        (TRIM + ["--radial", "1"], "--radial", "must be from 2 to 100"),
        (TRIM + ["--modes", "30", "--elements", "3"], "--modes", "15 degrees of freedom"),
        (TRIM + ["--modes", "1000"], "--modes", "must be from 1 to 40"),
        (TRIM + ["--elements", "1000000"], "--elements", "must be from 1 to 100"),
        (TRIM + ["--rpm", "nan"], "--rpm", "must be a finite number"),
        (TRIM + ["--rotor-speed", "inf"], "--rotor-speed", "must be a finite number"),
        (TRIM + ["--shaft-angle", "-120"], "--shaft-angle", "at least -90 deg"),
        (TRIM + ["--climb-angle", "5"], "--climb-angle", "applies to a vehicle in free flight"),
        (["trim", "murugan2005_rotor", "--speed", "inf", "--ct-sigma", "0.07"], "--speed", "must be a finite number"),
        (["trim", "murugan2005_rotor", "--speed", "59"], "--thrust/--ct-sigma/--collective", "needs a target"),
        (VEHICLE + ["--free-rotor-speed"], "--free-rotor-speed", "a helicopter's rotor speed is set"),
        (VEHICLE + ["--shaft-angle", "3"], "--shaft-angle", "applies to a rotor in a wind tunnel"),
        (VEHICLE + ["--trim-moments"], "--trim-moments", "applies to a rotor in a wind tunnel"),
        (VEHICLE + ["--ct-sigma", "0.07"], "--thrust/--ct-sigma", "trims to its weight"),
        (["trim", "schank2008_vpm_m16", "--speed", "30", "--collective", "2", "--free-rotor-speed"],
         "--free-rotor-speed", "always a trim variable"),
        (["stability", "murugan2005_rotor", "--speed", "59", "--ct-sigma", "0.07", "--azimuth", "6"], "--azimuth",
         "multiple of the 4 blades"),
        (["check", "--all", "murugan2005_rotor"], "--all", "'murugan2005_rotor' was given too"),
        (["modes", "murugan2005_rotor", "--plot", "no_such_folder/fan.png"], "--plot",
         "the folder 'no_such_folder' of 'no_such_folder/fan.png' does not exist"),
        (["modes", "murugan2005_rotor", "--plot", "fan.tiff"], "--plot", "unknown image format '.tiff'"),
    ],
)
def test_bad_flags_are_one_line_naming_the_flag(argv, flag, reason, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    status, out, err = outcome(argv, capsys)
    assert status == 2 and out == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("error: command line: ")
    assert flag in err and reason in err, err
    assert "built-in rotor" not in err          # blamed on the flag, not on the rotor file


def test_plot_onto_a_folder_is_refused_and_the_written_file_is_named(capsys, tmp_path):
    status, _, err = outcome(["modes", "murugan2005_rotor", "--n-modes", "2", "--plot", str(tmp_path)], capsys)
    assert status == 2 and "names a folder" in err
    assert not tmp_path.with_name(tmp_path.name + ".png").exists()
    status, out, _ = outcome(["modes", "murugan2005_rotor", "--n-modes", "2", "--plot", str(tmp_path / "fan")],
                             capsys)
    assert status == 0 and f"fan plot written to {tmp_path / 'fan.png'}" in out
    assert (tmp_path / "fan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


UNIFORM_BLADE = ("kind: rotor\nname: uniform\nnum_blades: 4\nradius: 5.0\nroot_cutout: 0.5\nrotor_speed: 40.0\n"
                 "hub: {type: HUB, hinge_offset: 0.1}\n"
                 "blade: {uniform: {EI_flap: 7.0e4, EI_lag: 1.7e5, GJ: 4.0e4, mass_per_length: 6.5,\n"
                 "        polar_radius_of_gyration: 0.14}}\n")


def test_modes_at_rest_are_those_of_the_cantilever(capsys, write_yaml):
    """At 0 rpm a uniform hingeless blade is a clamped-free beam of length L = R - e: bending
    omega_1 = 1.8751^2 sqrt(EI / (m L^4)), torsion omega_1 = (pi / 2 L) sqrt(GJ / (m k^2))
    (Blevins, Formulas for Natural Frequency and Mode Shape, 1979, tables 8-1 and 8-19)."""
    status, out, _ = outcome(["modes", str(write_yaml(UNIFORM_BLADE.replace("HUB", "hingeless"))), "--rpm", "0",
                              "--n-modes", "6", "--json"], capsys)
    assert status == 0
    report = json.loads(out)
    length, m = 4.9, 6.5
    bending = lambda beta_l, stiffness: beta_l**2 * np.sqrt(stiffness / (m * length**4))
    expected = {"flap": [bending(1.87510407, 7.0e4), bending(4.69409113, 7.0e4)],
                "lag": [bending(1.87510407, 1.7e5), bending(4.69409113, 1.7e5)],
                "torsion": [np.pi / (2 * length) * np.sqrt(4.0e4 / (m * 0.14**2))]}
    assert report["rotor_speed_rad_s"] == 0.0 and report["frequencies_per_rev"] is None
    found = {kind: [f for k, f in zip(report["mode_types"], report["frequencies_rad_s"]) if k == kind]
             for kind in expected}
    assert found["flap"][:2] == pytest.approx(expected["flap"], rel=1e-4)
    assert found["lag"][:1] == pytest.approx(expected["lag"][:1], rel=1e-4)
    # Linear torsion elements overestimate by (beta h)^2 / 24 = (pi / 40)^2 / 24 = 2.6e-4 with 20 elements.
    assert found["torsion"][0] == pytest.approx(expected["torsion"][0] * (1.0 + (np.pi / 40) ** 2 / 24), rel=2e-5)


def test_a_rigid_articulated_blade_at_rest_has_only_its_hinge_springs(capsys):
    """With no spring on its hinges a rigid articulated blade at rest has zero flap and lag
    frequencies (omega^2 = K / I, Johnson 2013, sections 16.3-16.4)."""
    status, out, _ = outcome(["modes", "schank2008_helicopter_main_rotor", "--rpm", "0", "--json"], capsys)
    assert status == 0
    report = json.loads(out)
    assert report["frequencies_rad_s"] == [0.0, 0.0] and report["frequencies_per_rev"] is None


def test_hover_above_stall_is_not_converged_with_its_json(capsys):
    """Exit 1, not 2: the input is valid, the analysis found no solution (above stall)."""
    status, out, err = outcome(["hover", "kumar2010_hart2_rotor", "--ct-sigma", "0.3", "--json"], capsys)
    assert status == 1
    report = json.loads(out)
    assert report["converged"] is False and report["message"]
    assert report["thrust"] is None and report["figure_of_merit"] is None
