"""The designed blade's modes on their own (BladeModesGroup) and the pitch at which a trimmed
rotor's modal basis is computed (structural_collective): against the Euler-Bernoulli cantilever
and against the modes command's own path."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.components.dynamics.modes import rotor_modes
from mdo_rotor.components.planform.parameterization_comps import LiftingLineSweepComp
from mdo_rotor.models.blade_modes import BladeModesGroup
from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import BladeProperties, HubSpec, RotorSpec, SpanwiseDistribution, load
from mdo_rotor.specs.rotor import AirfoilStation
from mdo_rotor.utils.classical_rotor import LINEAR

LENGTH, MASS, EI_FLAP, EI_LAG = 4.0, 6.0, 2.0e4, 3.0e5
CANTILEVER = 1.875104069**2          # (beta L)^2 of the first bending mode of a clamped-free beam


def cantilever_rotor():
    """A uniform, untwisted, hingeless blade clamped at r = 0.2 m, stiff in torsion."""
    constant = SpanwiseDistribution.constant
    blade = BladeProperties("uniform", EI_flap=constant(EI_FLAP, "N*m**2"), EI_lag=constant(EI_LAG, "N*m**2"),
                            GJ=constant(1.0e6, "N*m**2"), mass_per_length=constant(MASS, "kg/m"),
                            polar_inertia_per_length=constant(0.01, "kg*m"), cg_offset=constant(0.0, "m"),
                            tension_center_offset=constant(0.0, "m"))
    return RotorSpec("cantilever", 3, 0.2 + LENGTH, 0.2, 30.0, HubSpec("hingeless", hinge_offset=0.2),
                     chord=constant(0.3, "m"), twist=constant(0.0, "rad"), airfoils=(AirfoilStation(0.0, LINEAR),),
                     blade=blade)


@pytest.mark.filterwarnings("ignore:divide by zero")      # per-rev frequencies at rest
@pytest.mark.parametrize("pitch_deg", [0.0, 63.0, 90.0])
def test_modes_at_a_pitch_turn_the_principal_axes(pitch_deg):
    """At rest the two first bending frequencies of a uniform cantilever are (beta L)^2
    sqrt(EI/(m L^4)) with EI_flap and EI_lag whatever the pitch; the pitch decides which of them
    is out of the rotor plane: past 45 deg the flap-type mode is the one of the section's lagwise
    stiffness (a proprotor in cruise)."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("modes", BladeModesGroup(rotor=cantilever_rotor(), num_elements=20,
                                                         mode_counts={"flap": 1, "lag": 1},
                                                         collective=float(np.radians(pitch_deg))), promotes=["*"])
    problem.setup()
    problem.set_val("rotor_speed", 0.0)
    problem.run_model()
    flap, lag = problem.get_val("frequencies")
    expected = {name: CANTILEVER * np.sqrt(value / (MASS * LENGTH**4)) for name, value in
                (("flap", EI_FLAP), ("lag", EI_LAG))}
    if pitch_deg > 45.0:
        expected = {"flap": expected["lag"], "lag": expected["flap"]}
    assert flap == pytest.approx(expected["flap"], rel=1e-4)
    assert lag == pytest.approx(expected["lag"], rel=1e-4)


def test_group_modes_match_the_trimmed_rotor_and_the_modes_command():
    """The proprotor's modes at 570 rpm and 14 deg pitch: BladeModesGroup with the sweep
    parameterization's line (the section offsets interpolated from the aerodynamic stations to the
    elements) against the trimmed rotor's modal basis at the same structural pitch (the same
    graph: to rounding) and the modes command's path (the file's line at the elements exactly:
    within the interpolation error, 0.1 %)."""
    rotor = load("chattopadhyay_proprotor")
    counts, pitch, speed = {"flap": 2, "lag": 1, "torsion": 1}, float(np.radians(14.0)), 570 * np.pi / 30
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("group", BladeModesGroup(rotor=rotor, num_elements=10, mode_counts=counts,
                                                         collective=pitch,
                                                         planform={"sweep": LiftingLineSweepComp(degree=2)}))
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, mode_counts=counts, num_elements=10,
                                                           structural_collective=pitch, vibratory=False))
    problem.setup()
    problem.set_val("group.rotor_speed", speed)
    problem.set_val("rotor.rotor_speed", speed)
    problem.set_val("rotor.CT_sigma_target", 0.1)          # a hover trim (the modes do not depend on it)
    problem.run_model()
    group = problem.get_val("group.frequencies")
    assert problem.get_val("rotor.frequencies") == pytest.approx(group, rel=1e-9)
    command = rotor_modes(rotor, speed, 10, 8, pitch)
    by_type = {kind: [f for f, t in zip(command.frequencies, command.types) if t == kind] for kind in counts}
    expected = by_type["flap"][:2] + by_type["lag"][:1] + by_type["torsion"][:1]
    assert group == pytest.approx(expected, rel=1e-3)
    assert problem.get_val("group.blade_mass", units="lbm")[0] > 100.0


def test_group_totals_through_the_planform_the_box_and_the_swept_sections():
    """check_totals of the four lowest frequencies and the blade mass of the proprotor's two-cell
    blade (seed 001 study C's section model) with respect to the chord and sweep coefficients, the
    root walls and the nonstructural masses: through the chord-scaled box, the quarter-chord line's
    offsets about the pitch axis and the eigen-derivatives."""
    from mdo_rotor.api import PolynomialDistributionComp, TwoCellBladeComp

    rotor, section = load("chattopadhyay_proprotor"), load("chattopadhyay_proprotor_box")
    structure = TwoCellBladeComp.from_section(section, float(rotor.chord(rotor.root_cutout / rotor.radius)))
    planform = {"chord": PolynomialDistributionComp(degree=3, about=0.75, scale=rotor.radius),
                "sweep": LiftingLineSweepComp(degree=2)}
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("blade", BladeModesGroup(rotor=rotor, num_radial=6, num_elements=6, num_modes=4,
                                                         collective=float(np.radians(14.0)), planform=planform,
                                                         structure=structure), promotes=["*"])
    for name in ("chord_coefficients", "sweep_coefficients", "member_thickness_root", "nonstructural_mass"):
        problem.model.add_design_var(name)
    problem.model.add_objective("blade_mass")
    problem.model.add_constraint("frequencies_per_rev", upper=1e3)
    problem.setup()
    problem.set_val("rotor_speed", 570 * np.pi / 30)
    problem.set_val("sweep_coefficients", [0.1, 0.15])          # swept, so the offset terms act
    problem.run_model()
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=1e-4)
