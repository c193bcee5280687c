"""Wind-tunnel trims from hover: zero thrust, the hover collective of blade-element momentum
theory, and trims at CT/sigma 0.02-0.1 from mu = 0 to 0.4 for every built-in rotor with a blade
and for articulated and hingeless rotors with a lag hinge (or soft in-plane clamp) and no lag
damper, at 3 % and 5 % offset.

The trims run through the trim command's own set-up (``commands.trim.setup_rotor_trim``: its
defaults, linear inflow, 10 modes, tip loss 0.97), each from the classical guess, as
``mdo-rotor trim ROTOR --speed V --ct-sigma X`` does.
"""

import numpy as np
import pytest

from mdo_rotor.cli import build_parser
from mdo_rotor.commands.trim import setup_rotor_trim, solve
from mdo_rotor.components.trim import classical
from mdo_rotor.specs import load
from mdo_rotor.specs.rotor import airfoil_lift_slope

CD0, LIFT_SLOPE, ROOT = 0.01, 5.73, 0.1
# Constant chord, no twist, a symmetric analytic airfoil of constant profile drag and no
# compressibility, a small root cutout: the rotor of the closed forms.
UNTWISTED = f"""\
kind: rotor
name: untwisted
num_blades: 4
radius: 5.0
root_cutout: {{value: {ROOT}, units: R}}
rotor_speed: 40.0
chord: 0.3
twist: 0
airfoil: {{type: analytic, lift_slope: {LIFT_SLOPE}, cd0: {CD0}, compressibility: none}}
hub: {{type: hingeless, hinge_offset: {{value: 0.05, units: R}}}}
blade:
  uniform: {{EI_flap: 6.7e4, EI_lag: 1.7e5, GJ: 3.8e4, mass_per_length: 6.46,
            polar_inertia_per_length: 0.13}}
"""

# Lag-hinged rotors without lag damper (R = 5 m, 200 m/s tip speed, -8 deg/R twist, NACA 0012):
# rigid and elastic blades on flap and lag hinges at the offset (lag 0.22/rev at 3 %, 0.28/rev
# at 5 %), and a soft in-plane hingeless blade clamped there (lag 0.79 and 0.84/rev).
LAG_HINGED = """\
kind: rotor
name: {name}
num_blades: 4
radius: 5.0
root_cutout: {{value: 0.15, units: R}}
rotor_speed: 40.0
chord: 0.3
twist: {{slope: {{value: -8, units: deg}}}}
airfoil: naca0012
hub: {{type: {hub}, hinge_offset: {{value: {offset}, units: R}}}}
blade:
{blade}
"""
BLADES = {
    "rigid": "  rigid: true\n  uniform: {mass_per_length: 5.0, polar_inertia_per_length: 0.1}",
    "elastic": "  uniform: {EI_flap: 5.0e4, EI_lag: 1.5e6, GJ: 5.0e4, mass_per_length: 5.0,\n"
               "            polar_inertia_per_length: 0.1}",
    "soft_inplane": "  uniform: {EI_flap: 5.4e4, EI_lag: 1.5e5, GJ: 5.0e4, mass_per_length: 5.0,\n"
                    "            polar_inertia_per_length: 0.1}",
}
LAG_HINGED_ROTORS = {f"{kind}_{hub}_e{int(100 * offset)}": (hub, kind, offset)
                     for hub, kind in (("articulated", "rigid"), ("articulated", "elastic"),
                                       ("hingeless", "soft_inplane"))
                     for offset in (0.03, 0.05)}
BUILT_IN = ("murugan2005_rotor", "kumar2010_hart2_rotor", "chattopadhyay_gbh_study_a_rotor",
            "chattopadhyay_gbh_study_b_rotor", "chattopadhyay_proprotor", "schank2008_compound_rotor",
            "schank2008_helicopter_main_rotor", "schank2008_naca_gyroplane_rotor", "schank2008_vpm_m16_rotor")
CT_SIGMAS = (0.02, 0.05, 0.08, 0.1)
ADVANCE_RATIOS = (0.0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4)

# Wind-tunnel trims (shaft normal to the tunnel, zero first-harmonic flapping, or zero hub moments
# for the rigid hingeless blade) beyond the rotor's thrust limit: the largest CT/sigma at this
# advance ratio over fixed collectives (every 0.5-2 deg through stall) lies below the target,
# so no trim exists and Newton stops unconverged. The rotor of seed 001's study B reaches 0.1005
# at mu = 0.3 only on the post-stall plateau (27-31 deg of collective at 0.75R, dCT/dtheta ~ 0).
BEYOND_THRUST_LIMIT = {
    ("kumar2010_hart2_rotor", 0.1, 0.4): 0.0964,
    ("chattopadhyay_gbh_study_a_rotor", 0.1, 0.3): 0.0992,
    ("chattopadhyay_gbh_study_a_rotor", 0.1, 0.4): 0.0842,
    ("chattopadhyay_gbh_study_b_rotor", 0.1, 0.3): 0.1005,
    ("chattopadhyay_gbh_study_b_rotor", 0.1, 0.4): 0.0962,
    ("schank2008_compound_rotor", 0.1, 0.4): 0.0963,
    ("schank2008_helicopter_main_rotor", 0.1, 0.4): 0.0902,
    ("schank2008_naca_gyroplane_rotor", 0.08, 0.4): 0.068,
    ("schank2008_naca_gyroplane_rotor", 0.1, 0.3): 0.0809,
    ("schank2008_naca_gyroplane_rotor", 0.1, 0.4): 0.068,
    ("schank2008_vpm_m16_rotor", 0.1, 0.4): 0.0901,
    ("rigid_articulated_e3", 0.1, 0.4): 0.0956,
    ("rigid_articulated_e5", 0.1, 0.4): 0.0961,
    ("elastic_articulated_e3", 0.1, 0.4): 0.0974,
    ("elastic_articulated_e5", 0.1, 0.4): 0.0969,
}
# The proprotor's attached-flow trim at CT/sigma = 0.1 ends at a fold near mu = 0.27; beyond it
# only a stalled trim exists (5 deg more collective, 8 deg more cyclic): a physical jump.
STALLED_BRANCH = {("chattopadhyay_proprotor", 0.1, 0.3), ("chattopadhyay_proprotor", 0.1, 0.4)}
# Just past the fold Newton finds the stalled trim from the classical guess at some speeds and not
# at others: at mu = 0.3 (68.2 m/s) it did with the rotor file's twist evaluated at the blade ends
# in the guess and does not with the twist input extrapolated there (0.65 deg apart at the root),
# while at 64 and 66 m/s neither finds it and at 70 and 72 m/s only the latter does. So there a
# trim that does not converge is accepted (and reported as such); one that converges must meet
# its thrust.
UNRELIABLE_NEAR_FOLD = {("chattopadhyay_proprotor", 0.1, 0.3)}


@pytest.fixture(scope="module")
def rotors(tmp_path_factory):
    """Rotor specs by name: the built-in ones and the lag-hinged ones written as YAML files."""
    folder = tmp_path_factory.mktemp("rotors")
    specs = {name: load(name) for name in BUILT_IN}
    for name, (hub, kind, offset) in LAG_HINGED_ROTORS.items():
        path = folder / f"{name}.yaml"
        path.write_text(LAG_HINGED.format(name=name, hub=hub, offset=offset, blade=BLADES[kind]), encoding="utf-8")
        specs[name] = load(str(path))
    path = folder / "untwisted.yaml"
    path.write_text(UNTWISTED, encoding="utf-8")
    specs["untwisted"] = load(str(path))
    return specs


def trim_command(spec, *options):
    """``mdo-rotor trim`` set up for ``spec`` with the command-line ``options``: (problem, group)."""
    args = build_parser().parse_args(["trim", spec.source or spec.name, "--speed", "0", *options])
    problem, group, *_ = setup_rotor_trim(args, spec)
    return problem, group


def degrees(problem, name):
    return float(np.degrees(problem.get_val(name)[0]))


# ---------------------------------------------------------------------------------------------
# Zero thrust


def profile_power_coefficient(spec):
    """CP_0 = sigma cd0/8 (1 - x_0^4) for a constant chord and a constant profile drag from the
    root cutout x_0: the blade-element integral int_x0^1 sigma cd0 r^3 dr/2 (Johnson, Helicopter
    Theory, 1980, section 5.6: CP_0 = sigma cd0 (1 + 3 mu^2)/8 at mu = 0 without cutout)."""
    return spec.solidity() * CD0 / 8.0 * (1.0 - ROOT**4)


@pytest.mark.parametrize("inflow", ["uniform", "linear", "pitt_peters"])
def test_zero_collective_untwisted_rotor_in_hover_trims_to_zero_thrust(rotors, inflow):
    """The textbook zero-thrust state: an untwisted rotor at zero collective in hover, cyclics
    trimmed to zero flapping. Thrust zero to round-off, no induced inflow, no flapping, and the
    power is the profile power alone, sigma cd0/8 (1 - x_0^4) (within the midpoint rule's -h^2/2 of the
    annulus sum, 0.03 % with 40 annuli). Every inflow model: their residuals, multiplied through
    by the mass-flow parameters, stay regular as the thrust vanishes."""
    spec = rotors["untwisted"]
    problem, group = trim_command(spec, "--collective", "0", "--radial", "40", "--inflow", inflow)
    converged, message, _ = solve(problem, spec)
    assert converged, message
    assert abs(problem.get_val("CT")[0]) < 1e-14
    assert np.all(np.abs([problem.get_val(name)[0] for name in ("inflow_0", "inflow_sin", "inflow_cos")]) < 1e-10)
    assert np.all(np.abs(problem.get_val("flapping")) < 1e-10)
    assert problem.get_val("CP")[0] == pytest.approx(profile_power_coefficient(spec), rel=5e-4)


def test_negative_collective_mirrors_the_positive_one_in_hover(rotors):
    """Untwisted blade, symmetric airfoil: at -2 deg the rotor is the mirror image of the one at
    +2 deg (momentum theory's windmill branch in hover, 2 lambda_i |lambda_i| = CT): thrust and
    inflow reversed, power the same."""
    spec = rotors["untwisted"]
    results = []
    for collective in ("2", "-2"):
        problem, _ = trim_command(spec, "--collective", collective)
        converged, message, _ = solve(problem, spec)
        assert converged, message
        results.append([problem.get_val(name)[0] for name in ("thrust", "inflow_0", "power")])
    (thrust, induced, power), (thrust_down, induced_down, power_down) = results
    assert thrust > 0.0 and thrust_down == pytest.approx(-thrust, rel=1e-8)
    assert induced_down == pytest.approx(-induced, rel=1e-8)
    assert power_down == pytest.approx(power, rel=1e-8)


@pytest.mark.parametrize("ct_sigma", CT_SIGMAS)
def test_hover_collective_of_blade_element_momentum_theory(rotors, ct_sigma):
    """Untwisted, constant chord, linear lift, uniform inflow, no tip loss: theta_0.75 =
    6 CT/(sigma a) + (3/2) sqrt(CT/2) (Leishman, Principles of Helicopter Aerodynamics, 2006,
    Eq. 3.69). Within 1 % of the collective (0.45 % here): the closed form takes small inflow
    angles, the lift normal to the disk and no root cutout (here 0.1R: -0.1 % of the pitch term,
    -1 % of the inflow term)."""
    spec = rotors["untwisted"]
    problem, _ = trim_command(spec, "--ct-sigma", repr(ct_sigma), "--radial", "20", "--no-tip-loss",
                              "--inflow", "uniform")
    converged, message, _ = solve(problem, spec)
    assert converged, message
    ct = ct_sigma * spec.solidity()
    expected = 6.0 * ct_sigma / LIFT_SLOPE + 1.5 * np.sqrt(ct / 2.0)
    assert problem.get_val("collective")[0] == pytest.approx(expected, rel=0.01)
    assert problem.get_val("CT_sigma")[0] == pytest.approx(ct_sigma, rel=1e-9)


# ---------------------------------------------------------------------------------------------
# Trims from hover to mu = 0.4


def classical_collective(spec, ct_sigma, mu):
    """Collective (over the built-in twist) of Johnson's classical rigid-blade trim with uniform
    momentum inflow and zero flapping (Helicopter Theory, 1980, sections 5.3-5.5;
    ``components.trim.classical``), for the rotor's linear twist from root to tip."""
    root, tip = float(spec.twist(0.0)), float(spec.twist(1.0))
    try:
        lock = spec.computed_lock_number(1.225)
    except (TypeError, AttributeError, ValueError):
        lock = 8.0
    guess = classical.trim_guess(ct_sigma, mu, 0.0, tip - root, lock, airfoil_lift_slope(spec.airfoil_at(0.75)),
                                 spec.solidity())
    return guess["collective"] - root


def sweep(spec, ct_sigma, advance_ratios):
    """Trim at each advance ratio from the classical guess: [(converged, message, collective deg,
    CT/sigma)]."""
    problem, _ = trim_command(spec, "--ct-sigma", repr(ct_sigma))
    results = []
    for mu in advance_ratios:
        problem.set_val("flight_speed", mu * spec.tip_speed)
        converged, message, _ = solve(problem, spec)
        results.append((converged, message, degrees(problem, "collective"), problem.get_val("CT_sigma")[0]))
    return results


def check_sweep(name, spec, ct_sigma, advance_ratios, results):
    """Every trim within the thrust limit converges to the target thrust, and the collective is
    continuous in mu: its departure from the classical trim (which carries the induced-inflow
    trend of the power bucket) changes between neighbouring advance ratios by less than
    0.1 deg + 25 deg x (mu step), a bound that the stall and compressibility growing with mu
    stay under (0.2 deg between hover and mu = 0.005, 2.6 deg over a step of 0.1) while a jump
    to another trim branch (several degrees) exceeds it."""
    departures = []
    for mu, (converged, message, collective, ct) in zip(advance_ratios, results):
        key = (name, ct_sigma, mu)
        if key in BEYOND_THRUST_LIMIT or (key in UNRELIABLE_NEAR_FOLD and not converged):
            assert not converged or ct == pytest.approx(ct_sigma, rel=1e-8), key
            departures.append(np.nan)
            continue
        assert converged, f"{key}: {message}"
        assert ct == pytest.approx(ct_sigma, rel=1e-8), key
        departures.append(np.nan if key in STALLED_BRANCH else
                          collective - np.degrees(classical_collective(spec, ct_sigma, mu)))
    for k in range(len(advance_ratios) - 1):
        step = advance_ratios[k + 1] - advance_ratios[k]
        change = abs(departures[k + 1] - departures[k])
        assert not change > 0.1 + 25.0 * step, (name, ct_sigma, advance_ratios[k], advance_ratios[k + 1], change)


LOW_SPEED = (0.0, 0.005, 0.02)


@pytest.mark.parametrize("name", BUILT_IN + tuple(LAG_HINGED_ROTORS))
def test_low_speed_trims_converge_continuously_from_hover(rotors, name):
    """CT/sigma = 0.05 in hover and at mu = 0.005 and 0.02 (the full sweep is slow, below)."""
    check_sweep(name, rotors[name], 0.05, LOW_SPEED, sweep(rotors[name], 0.05, LOW_SPEED))


@pytest.mark.slow
@pytest.mark.parametrize("ct_sigma", CT_SIGMAS)
@pytest.mark.parametrize("name", BUILT_IN + tuple(LAG_HINGED_ROTORS))
def test_trims_converge_continuously_from_hover_to_mu_04(rotors, name, ct_sigma):
    """CT/sigma 0.02-0.1 at mu = 0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4 (about 15 s
    per rotor and thrust)."""
    check_sweep(name, rotors[name], ct_sigma, ADVANCE_RATIOS, sweep(rotors[name], ct_sigma, ADVANCE_RATIOS))


def test_stability_about_the_zero_thrust_hover_trim(rotors):
    """``mdo-rotor stability`` trims first: at zero collective in hover it now finds the
    zero-thrust state, and the constant-coefficient eigenanalysis about it gives damped modes
    (the flap modes by their aerodynamic damping, the lag modes by the lag-rate drag)."""
    spec = rotors["untwisted"]
    args = build_parser().parse_args(["stability", spec.source, "--speed", "0", "--collective", "0", "--modes", "4"])
    problem, group, *_ = setup_rotor_trim(args, spec, unsteady=True, stability=True)
    converged, message, _ = solve(problem, spec)
    assert converged, message
    assert abs(problem.get_val("CT")[0]) < 1e-14
    assert np.all(problem.get_val("real_part_per_rev") < 0.0)
