"""The ``mdo-rotor`` command: output contract, JSON keys, exit status 2 on bad input."""

import json
import subprocess
import sys

import numpy as np
import pytest

from mdo_rotor import __version__
from mdo_rotor.cli import main


def run(*args):
    """Run the installed command in a subprocess (exit status and streams as a user sees them)."""
    return subprocess.run([sys.executable, "-m", "mdo_rotor.cli", *args], capture_output=True, text=True)


def test_version():
    result = run("--version")
    assert result.returncode == 0 and result.stdout.strip() == f"mdo-rotor {__version__}"


def test_list_json_has_every_kind(capsys):
    assert main(["list", "--json"]) == 0
    catalog = json.loads(capsys.readouterr().out)
    for key in ("rotors", "vehicles", "sections", "materials", "airfoils", "studies"):
        assert isinstance(catalog[key], list)
    assert "murugan2005_rotor" in catalog["rotors"]
    assert {"graphite_epoxy", "boron_epoxy", "s_glass_epoxy"} <= set(catalog["materials"])


def test_list_table(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    assert "rotors:" in out and "murugan2005_rotor" in out


def test_check_builtin_and_file(capsys, write_yaml):
    assert main(["check", "murugan2005_rotor"]) == 0
    assert capsys.readouterr().out.strip() == "ok: rotor murugan2005_rotor"
    path = write_yaml("kind: material\nname: al7075\ntype: isotropic\nE: 71.7 GPa\nG: 26.9 GPa\n"
                      "density: 2810\n")
    assert main(["check", str(path)]) == 0
    assert capsys.readouterr().out.strip() == "ok: material al7075"


def test_check_json_reports_sources_and_assumptions(capsys):
    assert main(["check", "murugan2005_rotor", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["ok"] and report["kind"] == "rotor" and report["name"] == "murugan2005_rotor"
    assert report["sources"] and "hub.hinge_offset" in report["assumptions"]


def test_bad_input_exits_2_with_file_field_reason_and_no_traceback(write_yaml):
    path = write_yaml("kind: material\nname: m\ntype: isotropic\nE: {value: 70, units: GPa}\n"
                      "nu: 0.3\ndensity: {value: 2800, units: N}\n")
    result = run("check", str(path))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert str(path) in result.stderr and "density" in result.stderr
    assert "not compatible with density" in result.stderr
    assert result.stdout == ""


def test_unknown_name_exits_2():
    result = run("check", "no_such_rotor")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "no_such_rotor" in result.stderr


@pytest.mark.parametrize("args", [["check"], ["check", "murugan2005_rotor", "--all"], ["frobnicate"]])
def test_usage_errors_exit_2(args):
    result = run(*args)
    assert result.returncode == 2 and "Traceback" not in result.stderr


def test_check_all_builtins(capsys):
    assert main(["check", "--all"]) == 0
    out = capsys.readouterr().out
    assert "all ok" in out


def test_section_json_keys_in_si(capsys):
    """Seed 002, Table 7 graphite/epoxy box: published mass 1.7103 kg/m plus 4.7497 kg/m of
    non-structural mass."""
    assert main(["section", "murugan2005_table7_graphite_epoxy", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    for key in ("EA", "EI_flap", "EI_lag", "GJ", "mass_per_length", "shear_center", "couplings"):
        assert key in report
    assert report["mass_per_length"] == pytest.approx(1.7103 + 4.7497, rel=1e-3)
    assert set(report["couplings"]) >= {"extension_twist", "flap_twist", "lag_twist"}
    assert set(report["shear_center"]) >= {"y", "z"}


def test_section_table_and_bad_name(capsys):
    assert main(["section", "chattopadhyay_study_b_box"]) == 0
    assert "torsional stiffness GJ" in capsys.readouterr().out
    result = run("section", "murugan2005_rotor")       # a rotor, not a section
    assert result.returncode == 2 and "no built-in section" in result.stderr


def test_modes_json(capsys):
    """Seed 002 rotor: the lowest mode is the soft-inplane lag mode at 0.744/rev (Table 3)."""
    assert main(["modes", "murugan2005_rotor", "--json", "--n-modes", "6"]) == 0
    report = json.loads(capsys.readouterr().out)
    for key in ("frequencies_rad_s", "frequencies_per_rev", "mode_types", "rotor_speed_rad_s"):
        assert key in report
    assert report["mode_types"][0] == "lag"
    assert report["frequencies_per_rev"][0] == pytest.approx(0.744, rel=5e-3)
    assert set(report["mode_types"]) <= {"flap", "lag", "torsion", "axial"}


def test_modes_of_a_structural_only_rotor_with_rpm_and_plot(capsys, write_yaml, tmp_path):
    """A rotor file with no airfoil and no chord; --rpm sets the speed; --plot writes a PNG."""
    path = write_yaml("kind: rotor\nname: bare\nnum_blades: 4\nradius: 5.0\nroot_cutout: 0.5\n"
                      "rotor_speed: 40.0\nhub: {type: hingeless, hinge_offset: 0.1}\n"
                      "blade: {uniform: {EI_flap: 7.0e4, EI_lag: 1.7e5, GJ: 4.0e4, mass_per_length: 6.5,\n"
                      "        polar_radius_of_gyration: 0.14}}\n")
    plot = tmp_path / "fan.png"
    assert main(["modes", str(path), "--rpm", "400", "--json", "--plot", str(plot)]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["rotor_speed_rad_s"] == pytest.approx(400 * 2 * 3.141592653589793 / 60)
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_modes_of_a_rigid_blade(capsys):
    assert main(["modes", "schank2008_helicopter_main_rotor", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["model"] == "rigid blade" and report["mode_types"] == ["flap", "lag"]


def test_modes_bad_input():
    result = run("modes", "graphite_epoxy")
    assert result.returncode == 2 and "no built-in rotor" in result.stderr
    result = run("modes", "murugan2005_rotor", "--rpm", "-5")
    assert result.returncode == 2 and "argument --rpm: must be non-negative" in result.stderr


def test_hover_json_keys_and_momentum_consistency(capsys):
    """HART II rotor trimmed to 3100 N (seed 003's thrust): the JSON carries the documented keys
    and the power decomposes into induced, profile and swirl power."""
    assert main(["hover", "kumar2010_hart2_rotor", "--thrust", "3100", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    for key in ("thrust", "torque", "power", "collective_rad", "CT", "CP", "figure_of_merit",
                "induced_power", "profile_power"):
        assert key in report
    assert report["thrust"] == pytest.approx(3100.0, rel=1e-6)
    parts = report["induced_power"] + report["profile_power"] + report["swirl_power"]
    assert report["power"] == pytest.approx(parts, rel=1e-8)
    assert 0.5 < report["figure_of_merit"] < 0.85


def test_axial_json_and_no_tip_loss(capsys):
    assert main(["axial", "chattopadhyay_proprotor", "--speed", "100", "--collective", "35", "--rpm", "570",
                 "--json"]) == 0
    with_loss = json.loads(capsys.readouterr().out)
    assert main(["axial", "chattopadhyay_proprotor", "--speed", "100", "--collective", "35", "--rpm", "570",
                 "--json", "--no-tip-loss"]) == 0
    without = json.loads(capsys.readouterr().out)
    assert "propulsive_efficiency" in with_loss and without["thrust"] > with_loss["thrust"]
    assert with_loss["propulsive_efficiency"] == pytest.approx(
        with_loss["thrust"] * 100.0 / with_loss["power"], rel=1e-9)
    assert with_loss["flow_state"] == "thrusting"


def test_axial_windmill_and_brake_states_have_no_efficiency(capsys):
    """At 100 m/s and 570 rpm the proprotor brakes at 31.5 deg (negative thrust, power absorbed)
    and windmills at 25 deg (power extracted); T V/P is no efficiency there, so none is reported."""
    states = {}
    for collective in ("31.5", "25"):
        assert main(["axial", "chattopadhyay_proprotor", "--speed", "100", "--collective", collective,
                     "--rpm", "570", "--json"]) == 0
        report = json.loads(capsys.readouterr().out)
        assert report["propulsive_efficiency"] is None
        states[collective] = (report["flow_state"], report["thrust"] < 0.0, report["power"] < 0.0)
    assert states == {"31.5": ("brake", True, False), "25": ("windmill", True, True)}


UNTWISTED = """\
kind: rotor
name: untwisted
num_blades: 4
radius: 5.0
root_cutout: {value: 0.1, units: R}
rotor_speed: 40.0
chord: 0.3
twist: 0
airfoil: {type: analytic, lift_slope: 5.73, cd0: 0.01, compressibility: none}
hub: {type: hingeless, hinge_offset: {value: 0.05, units: R}}
blade:
  uniform: {EI_flap: 6.7e4, EI_lag: 1.7e5, GJ: 3.8e4, mass_per_length: 6.46, polar_inertia_per_length: 0.13}
"""


def untwisted_profile_power():
    """sigma cd0/8 (1 - x_0^4) rho A (Omega R)^3: the profile power of the untwisted rotor, the
    only power at zero thrust in hover (Johnson, Helicopter Theory, 1980, section 5.6)."""
    sigma = 4 * 0.3 / (np.pi * 5.0)
    return sigma * 0.01 / 8 * (1 - 0.1**4) * 1.225 * np.pi * 5.0**2 * 200.0**3


def test_hover_at_zero_collective_is_the_zero_thrust_state(capsys, write_yaml):
    """An untwisted rotor at zero collective in hover has no thrust and no flow through the disk.
    Without the profile drag in the swirl (or in the classical small-angle form) its power is
    the profile power alone; with it (the default), the swirl of no mass flow takes up the whole
    blade speed and the annuli carry no load, as the JSON's ``zero_flow_annuli`` and the table
    say."""
    path = str(write_yaml(UNTWISTED))
    for options in (["--no-swirl-drag"], ["--small-angle"]):
        assert main(["hover", path, "--collective", "0", "--json", *options]) == 0
        report = json.loads(capsys.readouterr().out)
        assert abs(report["CT"]) < 1e-15 and report["induced_power"] == pytest.approx(0.0, abs=1e-12)
        assert report["zero_flow_annuli"] == 40 and report["flow_state"] == "thrusting"
        assert report["power"] == pytest.approx(untwisted_profile_power(), rel=5e-4)
        assert report["profile_power"] == pytest.approx(report["power"], rel=1e-12)
    assert main(["hover", path, "--collective", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["swirl_drag"] and report["zero_flow_annuli"] == 40 and abs(report["power"]) < 1e-20
    assert main(["hover", path, "--collective", "0"]) == 0
    assert "40 annuli have no flow through them" in capsys.readouterr().out


def test_trim_and_stability_at_zero_collective_in_hover(capsys, write_yaml):
    """``trim`` and ``stability`` at zero collective in hover: converged, zero thrust and inflow,
    the profile power alone (10 annuli: the midpoint rule's -h^2/2 is -0.4 %)."""
    path = str(write_yaml(UNTWISTED))
    assert main(["trim", path, "--speed", "0", "--collective", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["converged"] and abs(report["CT"]) < 1e-14
    assert all(abs(value) < 1e-10 for value in report["inflow_states"].values())
    assert report["power"] == pytest.approx(untwisted_profile_power(), rel=5e-3)
    assert main(["stability", path, "--speed", "0", "--collective", "0", "--modes", "4", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["converged"] and abs(report["CT"]) < 1e-14 and report["stable"]


def test_performance_bad_input():
    result = run("hover", "murugan2005_initial_box", "--thrust", "100")
    assert result.returncode == 2 and "no built-in rotor" in result.stderr
    result = run("hover", "kumar2010_hart2_rotor", "--collective", "-20", "--json")
    assert result.returncode == 1 and "Traceback" not in result.stderr       # outside the envelope, not bad input
    report = json.loads(result.stdout)
    assert report["converged"] is False and "no thrusting blade-element-momentum solution" in report["message"]
    assert report["thrust"] is None and report["power"] is None
    result = run("hover", "kumar2010_hart2_rotor", "--thrust", "100", "--density", "-1")
    assert result.returncode == 2 and "--density" in result.stderr


def test_trim_json(capsys):
    """Seed 002's rotor trimmed at mu = 0.3 to CT/sigma = 0.07: the documented keys, SI values,
    the hub loads at 0..2 N_b/rev with only blade-passage harmonics."""
    assert main(["trim", "murugan2005_rotor", "--speed", "59.44", "--ct-sigma", "0.07", "--shaft-angle", "-4",
                 "--modes", "6", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    for key in ("converged", "controls", "rotor_speed_rad_s", "thrust", "power", "torque", "hub_loads_nrev",
                "root_loads_nrev", "flapping", "frequencies_per_rev", "mode_types"):
        assert key in report
    assert report["converged"] is True
    assert set(report["controls"]) == {"collective", "cyclic_cos", "cyclic_sin", "shaft_angle"}
    assert report["controls"]["shaft_angle"] == pytest.approx(np.radians(-4.0))
    assert report["CT_sigma"] == pytest.approx(0.07, rel=1e-8)
    assert report["power"] == pytest.approx(report["torque"] * report["rotor_speed_rad_s"], rel=1e-10)
    hub = report["hub_loads_nrev"]
    assert set(hub) == {"Fx", "Fy", "Fz", "Mx", "My", "Mz"} and len(hub["Fz"]) == 9
    assert hub["Fz"][0] == pytest.approx(report["thrust"], rel=1e-8)
    assert abs(hub["Fz"][3]) < 1e-8 * report["thrust"] and hub["Fz"][4] > 1.0


def test_trim_free_rotor_speed(capsys):
    """The NACA gyroplane rotor autorotates: the rotor speed comes out of the trim with zero torque."""
    assert main(["trim", "schank2008_naca_gyroplane_rotor", "--speed", "25.5", "--collective", "2",
                 "--shaft-angle", "7", "--free-rotor-speed", "--rpm", "440", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["trim"]["rotor_speed"] == "torque" and abs(report["torque"]) < 1e-6
    assert 40.0 < report["rotor_speed_rad_s"] < 70.0


def test_trim_bad_input_and_non_convergence():
    result = run("trim", "murugan2005_rotor", "--speed", "-3", "--ct-sigma", "0.07")
    assert result.returncode == 2 and "--speed" in result.stderr
    result = run("trim", "chattopadhyay_proprotor_box", "--speed", "30", "--ct-sigma", "0.07")
    assert result.returncode == 2 and "rotor or a vehicle, not a section" in result.stderr
    result = run("trim", "no_such_rotor", "--speed", "30", "--ct-sigma", "0.07")
    assert result.returncode == 2 and "no_such_rotor" in result.stderr and "Traceback" not in result.stderr
    result = run("trim", "murugan2005_rotor", "--speed", "59", "--ct-sigma", "0.3", "--modes", "4", "--json")
    assert result.returncode == 1 and "Traceback" not in result.stderr
    report = json.loads(result.stdout)
    assert report["converged"] is False and "failed to converge" in report["message"]


def test_trim_vehicle_json(capsys):
    """The thesis' helicopter in free flight: the rotor keys plus attitudes and vehicle outputs."""
    assert main(["trim", "schank2008_helicopter", "--speed", "30", "--rotor-speed", "40.2", "--modes", "2",
                 "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["converged"] is True and report["configuration"] == "helicopter"
    assert set(report["attitudes"]) == {"pitch", "roll"}
    for key in ("total_power", "lift_to_drag", "tail_rotor_thrust", "tail_rotor_power"):
        assert key in report["vehicle"]
    assert report["vehicle"]["total_power"] > report["power"] > 0.0
    assert report["trim"]["tail_rotor_thrust"] == "M_z"


def test_trim_vehicle_bad_input():
    result = run("trim", "schank2008_vpm_m16", "--speed", "20")
    assert result.returncode == 2 and "--collective" in result.stderr and "fixed collective" in result.stderr
    result = run("trim", "schank2008_helicopter", "--speed", "20", "--ct-sigma", "0.07")
    assert result.returncode == 2 and "trims to its weight" in result.stderr
    result = run("trim", "naca0012", "--speed", "20", "--ct-sigma", "0.07")
    assert result.returncode == 2 and "rotor or a vehicle" in result.stderr


def test_stability_axial_flight_json(capsys):
    """Seed 001's proprotor in its 400 kt axial cruise (shaft at -90 deg): the constant-coefficient
    route, one mode object per basis mode with the documented keys, all stable; the damped
    frequencies near the vacuum ones (the aerodynamic shift is a few per cent: 4 % on the first
    flap mode, whose swept sections carry their lift aft of the pitch axis)."""
    assert main(["stability", "chattopadhyay_proprotor", "--speed", "205.8", "--ct-sigma", "0.08", "--shaft-angle", "-90",
                 "--rpm", "375", "--altitude", "6096", "--inflow", "uniform", "--modes", "4", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["converged"] is True and report["method"] == "constant_coefficient" and report["unsteady"] is True
    assert report["advance_ratio"] == pytest.approx(0.0, abs=1e-12) and report["CT_sigma"] == pytest.approx(0.08)
    assert len(report["modes"]) == 4 and report["stable"] is True
    for mode in report["modes"]:
        assert {"index", "type", "frequency_per_rev", "real_part_per_rev", "damping_ratio",
                "vacuum_frequency_per_rev"} <= set(mode)
        assert mode["type"] in ("flap", "lag", "torsion")
        assert mode["frequency_per_rev"] == pytest.approx(mode["vacuum_frequency_per_rev"], rel=0.05)
        sigma, omega = mode["real_part_per_rev"], mode["frequency_per_rev"]
        assert mode["damping_ratio"] == pytest.approx(-sigma / np.hypot(sigma, omega))
    lag = [mode["damping_ratio"] for mode in report["modes"] if mode["type"] == "lag"]
    assert report["lag_damping_ratio"] == pytest.approx(min(lag))


def test_stability_forward_flight_text():
    """Seed 002's rotor at mu = 0.3, quasi-steady: the Floquet route and the mode table."""
    result = run("stability", "murugan2005_rotor", "--speed", "59.44", "--ct-sigma", "0.07", "--shaft-angle", "-4",
                 "--modes", "4", "--quasi-steady")
    assert result.returncode == 0, result.stderr
    assert "stability (floquet, quasi-steady aerodynamics)" in result.stdout
    assert "least-damped lag mode" in result.stdout and "stable;" in result.stdout


def test_stability_bad_input_and_non_convergence():
    result = run("stability", "schank2008_naca_gyroplane_rotor", "--speed", "25.5", "--collective", "2",
                 "--shaft-angle", "7")
    assert result.returncode == 2 and "no degrees of freedom" in result.stderr
    result = run("stability", "murugan2005_rotor", "--speed", "59.44", "--ct-sigma", "0.07", "--shaft-angle", "-120")
    assert result.returncode == 2 and "--shaft-angle" in result.stderr
    result = run("stability", "murugan2005_rotor", "--speed", "59", "--ct-sigma", "0.3", "--modes", "4", "--json")
    assert result.returncode == 1 and "Traceback" not in result.stderr
    report = json.loads(result.stdout)
    assert report["converged"] is False and report["modes"] == []


def test_n2_shows_the_whole_graph_with_its_design_inputs(capsys, tmp_path):
    """The N2 page of the stability analysis holds every discipline (sections, modes, response,
    loads, trim, stability) and lists the planform and element properties as design inputs."""
    out = tmp_path / "rotor.html"
    assert main(["n2", "murugan2005_rotor", "--stability", "--modes", "4", "--out", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["file"] == str(out) and out.stat().st_size > 10_000 and "N2 diagram" in out.read_text()
    names = {part for path in report["systems"] for part in path.split(".")}
    for name in ("sections", "structure", "modes", "coupled", "response", "performance", "trim", "stability", "mass"):
        assert name in names, name
    assert {"chord", "twist", "sweep", "EI_flap_values", "mass_per_length_values"} <= set(report["independent_inputs"])
    assert main(["n2", "murugan2005_helicopter", "--out", str(tmp_path / "vehicle.html")]) == 0
    assert "written to" in capsys.readouterr().out


@pytest.mark.parametrize("args, message", [
    (["n2", "titanium_6al4v"], "takes a rotor or a vehicle"),
    (["n2", "murugan2005_rotor", "--out", "plot.png"], "give a .html file"),
    (["n2", "murugan2005_rotor", "--out", "no/such/folder/n2.html"], "does not exist"),
])
def test_n2_bad_input(args, message):
    result = run(*args)
    assert result.returncode == 2 and message in result.stderr and "Traceback" not in result.stderr


def test_study_list_names_the_studies(capsys):
    assert main(["study", "list", "--json"]) == 0
    studies = json.loads(capsys.readouterr().out)
    assert "schank2008_optimal_trim" in studies
    assert main(["list", "--json"]) == 0
    assert "schank2008_optimal_trim" in json.loads(capsys.readouterr().out)["studies"]


def test_study_run_calls_the_script_with_quick_and_out(tmp_path, demo_study, capsys):
    """A study registered by another distribution is listed with its README title and aliases,
    and its run.main gets --quick and --out."""
    demo_study(
        'ALIASES = ("demo",)\n',
        "import pathlib, sys\n"
        "def main(argv):\n"
        "    out = pathlib.Path(argv[argv.index('--out') + 1])\n"
        "    out.mkdir(parents=True, exist_ok=True)    # the command made it, checking it before any work\n"
        "    (out / 'argv.txt').write_text(' '.join(argv))\n")
    assert main(["study", "list"]) == 0
    assert "A demonstration study (also: demo)" in capsys.readouterr().out
    assert main(["study", "run", "demo", "--quick", "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "argv.txt").read_text() == f"--quick --out {tmp_path / 'out'}"


def test_unknown_study_is_bad_input(capsys):
    assert main(["study", "run", "no_such_study"]) == 2
    error = capsys.readouterr().err
    assert "no_such_study" in error and "schank2008_optimal_trim" in error


def test_a_study_that_cannot_be_imported_is_listed_with_its_error(demo_study, capsys):
    """A broken third-party study does not break the listing, and running it names the cause."""
    demo_study("raise ImportError('needs the package foo')\n", "def main(argv):\n    pass\n")
    assert main(["study", "list"]) == 0
    out = capsys.readouterr().out
    assert "murugan_ganguli_2005" in out and "demo_study" in out and "needs the package foo" in out
    assert main(["study", "run", "demo_study"]) == 2
    assert "cannot be imported" in capsys.readouterr().err


def test_a_study_package_without_a_run_module_is_listed_as_broken(demo_study, capsys):
    folder = demo_study("", "def main(argv):\n    pass\n")
    (folder / "run.py").unlink()
    assert main(["study", "list"]) == 0
    assert "no module 'run'" in capsys.readouterr().out
    assert main(["study", "run", "demo_study"]) == 2
    assert "cannot be imported" in capsys.readouterr().err
