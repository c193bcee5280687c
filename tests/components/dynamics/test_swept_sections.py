"""A swept blade's sections about the straight pitch axis (``structures.swept_sections``) and the
flap-torsion coupling the offset brings into the stability: the rigid pitch-flap blade of
Miller & Ellis against its closed-form equations."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from mdo_rotor.components.structures.swept_sections import SweptSectionComp, about_pitch_axis
from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import BladeProperties, HubSpec, RotorSpec, SpanwiseDistribution
from mdo_rotor.specs.rotor import AirfoilStation
from mdo_rotor.utils.classical_rotor import LINEAR

RADIUS, ROOT, OMEGA, CHORD, RHO, LIFT_SLOPE = 5.0, 0.25, 30.0, 0.4, 1.225, 5.7
MASS, GYRATION = 8.0, 0.15                   # kg/m; the section's own polar radius of gyration (m)
PITCH_FREQUENCY = 4.0                        # per rev, of the pitch link and control system
STIFF = 1.0e10                               # N m^2: bending and torsion rigid against the loads


def test_parallel_axis_and_partials():
    """Moving a section aft by d puts its c.g. and tension centre d aft and adds the parallel-axis
    terms: I about the axis = I_cg + m e'^2 with I_cg = I_p - m e_g^2 (Steiner)."""
    rng = np.random.default_rng(3)
    props = {"cg_offset": rng.uniform(-0.05, 0.05, 6), "tension_center_offset": rng.uniform(-0.02, 0.02, 6),
             "polar_inertia_per_length": rng.uniform(0.1, 0.3, 6), "mass_per_length": rng.uniform(5, 10, 6)}
    d = rng.uniform(-0.3, 0.6, 6)
    out = about_pitch_axis(props, d)
    m, e = props["mass_per_length"], props["cg_offset"]
    assert out["cg_offset"] == pytest.approx(e - d)
    assert out["tension_center_offset"] == pytest.approx(props["tension_center_offset"] - d)
    assert out["polar_inertia_per_length"] == pytest.approx(props["polar_inertia_per_length"] - m * e**2
                                                             + m * (e - d) ** 2)
    stations, elements = np.linspace(0.1, 0.95, 5), np.linspace(0.12, 0.97, 6)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("swept", SweptSectionComp(r_over_R=stations, element_r_over_R=elements),
                                promotes=["*"])
    problem.setup(force_alloc_complex=True)
    for name, value in props.items():
        problem.set_val(name if name == "mass_per_length" else f"section_{name}", value)
    problem.set_val("quarter_chord_offset", rng.uniform(-0.3, 0.6, 5))
    problem.run_model()
    assert_check_partials(problem.check_partials(method="cs", out_stream=None), atol=1e-10, rtol=1e-10)


def pitch_flap_rotor(flap_inertia_guess=None):
    """A rigid blade on flap and lag hinges at 0.05R with a soft pitch link: bending and torsion
    far stiffer than the loads, so the lowest modes are the rigid flap, lag and pitch motions;
    uniform chord, no twist, linear lift without drag."""
    pitch_inertia = MASS * GYRATION**2 * (RADIUS - ROOT)
    blade = BladeProperties("uniform", EI_flap=SpanwiseDistribution.constant(STIFF, "N*m**2"),
                            EI_lag=SpanwiseDistribution.constant(STIFF, "N*m**2"),
                            GJ=SpanwiseDistribution.constant(STIFF / 100, "N*m**2"),
                            mass_per_length=SpanwiseDistribution.constant(MASS, "kg/m"),
                            polar_inertia_per_length=SpanwiseDistribution.constant(MASS * GYRATION**2, "kg*m"),
                            cg_offset=SpanwiseDistribution.constant(0.0, "m"),
                            tension_center_offset=SpanwiseDistribution.constant(0.0, "m"))
    hub = HubSpec("articulated", hinge_offset=ROOT, lag_hinge_offset=ROOT,
                  pitch_link_stiffness=(PITCH_FREQUENCY**2 - 1.0) * OMEGA**2 * pitch_inertia)
    return RotorSpec("pitch_flap", 3, RADIUS, ROOT, OMEGA, hub, chord=SpanwiseDistribution.constant(CHORD, "m"),
                     twist=SpanwiseDistribution.constant(0.0, "rad"), airfoils=(AirfoilStation(0.0, LINEAR),),
                     blade=blade)


def closed_form_roots(offset, pitch_link):
    """Characteristic exponents (per rev) of the rigid pitch-flap blade in hover at zero pitch and
    inflow, its sections ``offset`` aft of the pitch axis (Miller & Ellis, JAHS 1956; Johnson,
    Helicopter Theory, 1980, section 12.2: I_b (beta'' + nu^2 beta) - I_x (theta'' + theta) =
    gamma M_beta, I_f (theta'' + nu_theta^2 theta) - I_x (beta'' + beta) = gamma M_theta), written
    out here with hinge offset e, the flap arm h = r - e, and the strip-theory airloads of a
    thin airfoil pitching about an axis d aft of its quarter chord: circulatory lift at the
    three-quarter chord, apparent mass of Theodorsen's theory (b = c/2):

        L = 1/2 rho a c (Omega r)^2 (theta - h beta'/r + (c/2 + d) theta'/r)
            + pi rho b^2 Omega^2 (-h beta'' + r theta' + (b/2 + d) theta'')
        M = -pi rho b^3 Omega^2 ((-h beta'' + d theta'')/2 + r theta' + 3 b theta''/8) - d L

    (about the axis: the quarter-chord moment with the quarter chord's own plunge, which sits d
    aft of the axis, plus the lift's moment about the axis).

    Inertia of the offset sections: I_b = int m h^2, the flap-pitch product int m d h and the
    centrifugal coupling int m r d, I_f = int m (k^2 + d^2); the pitch link adds K/Omega^2."""
    r, w = np.polynomial.legendre.leggauss(40)
    r = ROOT + (r + 1.0) * (RADIUS - ROOT) / 2.0
    w = w * (RADIUS - ROOT) / 2.0
    h, b = r - ROOT, CHORD / 2.0
    d = offset

    def integral(f):
        return float(np.sum(w * f))

    pitch_inertia = integral(MASS * (GYRATION**2 + d**2) + 0.0 * r)
    mass = np.array([[integral(MASS * h**2), -integral(MASS * d * h)], [-integral(MASS * d * h), pitch_inertia]])
    stiffness = np.array([[integral(MASS * r * h), -integral(MASS * r * d)], [-integral(MASS * r * d), pitch_inertia]])
    stiffness[1, 1] += pitch_link / OMEGA**2
    k, nc = 0.5 * RHO * LIFT_SLOPE * CHORD * r**2, np.pi * RHO * b**2
    # Per unit span, over Omega^2: coefficients of (beta, theta) in L and M, by derivative order
    lift = {0: (0.0 * r, k), 1: (-k * h / r, k * (CHORD / 2 + d) / r + nc * r), 2: (-nc * h, nc * (b / 2 + d))}
    quarter = {0: (0.0 * r, 0.0 * r), 1: (0.0 * r, -np.pi * RHO * b**3 * r),
               2: (np.pi * RHO * b**3 * h / 2, -np.pi * RHO * b**3 * (3 * b / 8 + d / 2) + 0.0 * r)}
    Q = {order: np.array([[integral(h * lift[order][j]) for j in range(2)],
                          [integral(quarter[order][j] - d * lift[order][j]) for j in range(2)]]) for order in range(3)}
    inertia, damping, spring = mass - Q[2], -Q[1], stiffness - Q[0]
    system = np.block([[np.zeros((2, 2)), np.eye(2)],
                       [-np.linalg.solve(inertia, spring), -np.linalg.solve(inertia, damping)]])
    roots = np.linalg.eigvals(system)
    return np.sort_complex(roots[roots.imag > 0])


@pytest.fixture(scope="module")
def pitch_flap_problem():
    rotor = pitch_flap_rotor()
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, trim={}, inflow="prescribed", num_radial=40,
                                                           num_azimuth=12, num_elements=8, num_modes=3,
                                                           vibratory=False, tip_loss_factor=1.0, stability=True),
                                promotes=["*"])
    problem.setup()
    problem.set_val("density", RHO)
    problem.set_val("speed_of_sound", 1e6)
    return problem, rotor


@pytest.mark.parametrize("offset", [0.0, 0.1, 0.2, 0.4, -0.1])
def test_pitch_flap_roots_of_offset_sections(pitch_flap_problem, offset):
    """The flap and pitch roots of the blade whose sections are swept ``offset`` (m) aft of the
    pitch axis (a uniform quarter-chord offset: the inertial coupling of the offset c.g., the
    propeller moment of the offset mass, the lift's moment about the axis and the pitch-rate arm)
    match the closed form within 0.001 per rev (they agree to 3e-4); the lag root (decoupled at
    zero pitch) is left out. Moving the sections aft lowers the pitch root's damping, from -0.213
    to -0.093 per rev at 0.4 m: the classical approach to pitch-flap flutter as the c.g. moves
    aft."""
    problem, rotor = pitch_flap_problem
    problem.set_val("quarter_chord_offset", np.full(40, offset))
    problem.run_model()
    roots = problem.get_val("real_part_per_rev") + 1j * problem.get_val("frequency_per_rev")
    lag = np.argmin(np.abs(roots.imag - 0.3))
    ours = np.sort_complex(np.delete(roots, lag))
    expected = closed_form_roots(offset, rotor.hub.pitch_link_stiffness)
    assert np.abs(ours - expected).max() < 1e-3
    if offset:   # the coupling moves the roots: the test would see a missing term
        uncoupled = closed_form_roots(0.0, rotor.hub.pitch_link_stiffness)
        assert np.abs(expected - uncoupled).max() > 0.02
