"""Section models of the trimmed rotor: the rotor file's properties, seed 001's generic-stiffness
blade (Eqs. 9-16) and chord-scaled two-cell spar (Eq. 19), the blade's mass properties, and their
partials."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.components.structures.blade_mass_comp import BladeMassComp
from mdo_rotor.components.structures.blade_properties import blade_properties
from mdo_rotor.components.structures.blade_properties_comp import (
    BladePropertiesComp,
    element_midpoints,
    segment_overlap,
)
from mdo_rotor.components.structures.generic_stiffness_comp import GenericStiffnessBladeComp
from mdo_rotor.components.structures.two_cell_blade_comp import TwoCellBladeComp
from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials, run_component

LB_FT2 = 4.4482216 * 0.3048**2          # lbf ft^2 in N m^2


def test_file_properties_pass_through_with_unit_partials():
    rotor = load("murugan2005_rotor")
    problem = check_partials(BladePropertiesComp(rotor=rotor, num_elements=4), {})
    x = element_midpoints(rotor, 4) / rotor.radius
    assert problem.get_val("EI_flap") == pytest.approx(blade_properties(rotor, x)["EI_flap"], rel=1e-15)


def test_segment_overlap_keeps_segment_totals():
    """Each segment's length is shared out among the elements exactly, whether or not the element
    edges fall on the segment edges."""
    rotor = load("chattopadhyay_gbh_study_a_rotor")
    for elements in (6, 7, 12):
        overlap = segment_overlap(rotor, elements, 6)
        length = (rotor.radius - rotor.structural_root) / elements
        assert overlap.sum(axis=1) == pytest.approx(np.ones(elements))
        assert (overlap * length).sum(axis=0) == pytest.approx(np.full(6, (rotor.radius - rotor.structural_root) / 6))


def generic(rotor, **options):
    """Study A's generic blade on 6 elements, and the elements' r/R."""
    comp = GenericStiffnessBladeComp(rotor=rotor, num_elements=6, material=load("titanium_6al4v"), **options)
    return comp, element_midpoints(rotor, 6) / rotor.radius


def test_generic_stiffness_blade_reproduces_the_reference_area_and_weight():
    """Seed 001 Study A (digest section 3.1): titanium (E = 16.5 Msi), EI_xx + EI_zz = 10277 + 354
    lb ft^2 and k_r = 0.27 ft give A = 6.14e-5 ft^2 at the root of an untapered blade, whose walls
    weigh 0.017 lb/ft; with taper 0.5 the tip stiffness falls with cbar^4 and the area with cbar^2."""
    rotor = load("chattopadhyay_gbh_study_a_rotor")
    comp, x = generic(rotor)
    c_r = float(rotor.chord(0.0))
    inputs = {"element_chord": np.full(6, c_r), "chord_root": c_r, "EI_flap_root": 354 * LB_FT2, "EI_lag_root": 10277 * LB_FT2,
              "GJ_root": 261 * LB_FT2, "gyration_radius_root": 0.27 * 0.3048, "nonstructural_mass": np.zeros(6)}
    problem = run_component(comp, inputs)
    area_ft2 = problem.get_val("structural_area") / 0.3048**2
    assert area_ft2 == pytest.approx(np.full(6, 6.14e-5), rel=0.01)
    weight_lb_ft = problem.get_val("mass_per_length", units="lbm/ft")
    assert weight_lb_ft == pytest.approx(np.full(6, 0.0173), rel=0.02)
    tapered, _ = generic(rotor)
    taper = run_component(tapered, {**inputs, "element_chord": c_r * (1 - 0.5 * x)})
    ratio = 1 - 0.5 * x
    assert taper.get_val("EI_flap") / (354 * LB_FT2) == pytest.approx(ratio**4, rel=1e-12)
    assert taper.get_val("structural_area") / problem.get_val("structural_area") == pytest.approx(ratio**2, rel=1e-12)


def test_generic_stiffness_partials():
    rotor = load("chattopadhyay_gbh_study_a_rotor")
    comp, x = generic(rotor)
    rng = np.random.default_rng(7)
    check_partials(comp, {"element_chord": 0.14 * (1 - 0.3 * x), "chord_root": 0.15, "EI_flap_root": 480.0,
                          "EI_lag_root": 1.4e4, "GJ_root": 350.0, "gyration_radius_root": 0.08,
                          "nonstructural_mass": rng.uniform(0.5, 1.5, 6)}, atol=1e-9, rtol=1e-9)


def two_cell(rotor, n=5):
    """Study B's spar on ``n`` elements, and the elements' r/R."""
    section = rotor.blade.sections[0].section
    comp = TwoCellBladeComp.from_section(section, float(rotor.chord(0.0)), num_segments=10, rotor=rotor,
                                         num_elements=n)
    return comp, element_midpoints(rotor, n) / rotor.radius


def test_two_cell_spar_matches_the_files_chord_scaled_sections():
    """Study B's rotor file scales its two-cell section with the chord (Eq. 19); the spar from the
    same section with the root thicknesses at the root chord gives the same element properties."""
    rotor = load("chattopadhyay_gbh_study_b_rotor")
    comp, x = two_cell(rotor)
    problem = run_component(comp, {"element_chord": rotor.chord(x)})
    expected = blade_properties(rotor, x)
    for name in ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length", "cg_offset",
                 "tension_center_offset", "aerodynamic_center_offset"):
        assert problem.get_val(name) == pytest.approx(expected[name], rel=1e-9, abs=1e-12), name


def test_two_cell_spar_partials():
    rotor = load("chattopadhyay_gbh_study_b_rotor")
    comp, x = two_cell(rotor, n=3)
    rng = np.random.default_rng(8)
    masses = comp.options["values"]["nonstructural_mass"] * rng.uniform(0.5, 1.5, (10, 2))
    check_partials(comp, {"element_chord": 0.137 * (1 - 0.2 * x), "chord_root": 0.14,
                          "member_thickness_root": 1e-3 * rng.uniform(0.6, 1.2, 5), "nonstructural_mass": masses},
                   atol=1e-8, rtol=1e-8)


def test_blade_mass_properties_of_a_uniform_blade():
    """A uniform blade of mass m per length from e to R: mass m (R - e), polar inertia of N_b
    blades N_b m (R^3 - e^3)/3, one blade's inertia about its root m (R - e)^3/3 (seed 001's
    autorotational inertia W L^2/3, digest section 6.3), root centrifugal force
    Omega^2 m (R^2 - e^2)/2 and stress over A."""
    rotor = load("murugan2005_rotor")
    m, area, e, R = 6.46, 2.0e-4, rotor.structural_root, rotor.radius
    problem = check_partials(BladeMassComp(rotor=rotor, num_elements=5, stress=True),
                             {"mass_per_length": np.full(5, m), "structural_area": np.full(5, area)})
    omega = rotor.rotor_speed
    assert problem.get_val("blade_mass")[0] == pytest.approx(m * (R - e), rel=1e-12)
    assert problem.get_val("rotor_polar_inertia")[0] == pytest.approx(rotor.num_blades * m * (R**3 - e**3) / 3, rel=1e-12)
    assert problem.get_val("blade_inertia_about_root")[0] == pytest.approx(m * (R - e) ** 3 / 3, rel=1e-12)
    assert problem.get_val("root_centrifugal_force")[0] == pytest.approx(omega**2 * m * (R**2 - e**2) / 2, rel=1e-12)
    assert problem.get_val("root_centrifugal_stress")[0] == pytest.approx(omega**2 * m * (R**2 - e**2) / 2 / area,
                                                                          rel=1e-12)


def test_trimmed_rotor_with_the_two_cell_spar_and_its_totals():
    """Study B's rotor trimmed with the spar as its section model: the same frequencies and trim as
    the rotor file's chord-scaled sections, and totals of thrust, a 4/rev hub load, the
    frequencies, blade mass, polar inertia and root stress with respect to root thicknesses,
    nonstructural masses and chord."""
    rotor = load("chattopadhyay_gbh_study_b_rotor")
    section = rotor.blade.sections[0].section

    def design(model):
        model.add_design_var("member_thickness_root", indices=[0, 3])
        model.add_design_var("nonstructural_mass", indices=[0, 3], flat_indices=True)
        model.add_design_var("chord", indices=[1])
        model.add_objective("blade_mass")
        for name in ("thrust", "frequencies_per_rev", "rotor_polar_inertia", "root_centrifugal_stress"):
            model.add_constraint(name, upper=1e9)
        model.add_constraint("hub_loads_nrev", indices=[4 * 6 + 2], flat_indices=True, upper=1e6)

    results = []
    for structure in (None, TwoCellBladeComp.from_section(section, float(rotor.chord(0.0)), num_segments=2)):
        problem = trimmed(rotor, design if structure is not None else None, structure=structure)
        results.append([problem.get_val(name).copy() for name in ("frequencies_per_rev", "collective", "blade_mass")])
    for file_value, spar_value in zip(*results):
        assert spar_value == pytest.approx(file_value, rel=1e-7)
    # Table 3's reference blade weighs 3.18 lb (the file's masses are calibrated to it)
    assert results[1][2][0] * 2.20462 == pytest.approx(3.18, rel=0.01)
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=2e-4)


def trimmed(rotor, design=None, values=None, num_elements=4, **options):
    """A reduced trimmed rotor at mu = 0.3, CT/sigma = 0.07, the shaft 4 deg forward, run once;
    ``design(model)`` adds design variables and responses before set-up, ``values`` are set."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_azimuth=20, num_radial=4,
                                                           num_elements=num_elements,
                                                           mode_counts={"flap": 2, "lag": 1, "torsion": 1}, **options),
                                promotes=["*"])
    if design is not None:
        design(problem.model)
    problem.setup()
    for name, value in (values or {}).items():
        problem.set_val(name, value)
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-4.0))
    problem.set_val("CT_sigma_target", 0.07)
    problem.run_model()
    return problem


def recovered(rotor, **options):
    return trimmed(rotor, beam_loads=True, **options)


def test_strain_recovery_takes_the_beam_loads_of_its_node():
    """Seed 002's initial box section at the blade root: the group's max_strain at every azimuth is
    the section's strain recovery applied to that node's six beam loads."""
    from mdo_rotor.components.structures.section_strain_comp import SectionStrainComp

    rotor = load("murugan2005_rotor")
    section = load("murugan2005_initial_box")
    problem = recovered(rotor, strain_recovery={"r_over_R": 0.0, "model": SectionStrainComp(section=section)})
    node = problem.model.rotor.strain_node
    assert node == 0
    loads = problem.get_val("beam_loads")[:, node, :]
    names = ("axial_force", "chordwise_shear", "flapwise_shear", "torque", "flap_moment", "lag_moment")
    alone = run_component(SectionStrainComp(section=section, num_cases=loads.shape[0]),
                          {name: loads[:, k] for k, name in enumerate(names)})
    assert problem.get_val("max_strain") == pytest.approx(alone.get_val("max_strain"), rel=1e-12)


def test_corner_stress_of_the_spar_carries_the_centrifugal_force():
    """Study B's spar along the blade: the corner stresses average (over the azimuth and the six
    corners) to the centrifugal force over the wall area at each element's inboard node within
    the effect of the bending moments' mean, and match E (N/EA + z M2/EI_flap - y M3/EI_lag)."""
    rotor = load("chattopadhyay_gbh_study_b_rotor")
    spar = TwoCellBladeComp.from_section(rotor.blade.sections[0].section, float(rotor.chord(0.0)), num_segments=2)
    problem = recovered(rotor, structure=spar, corner_stress=True)
    stress = problem.get_val("corner_stress").reshape(20, 4, 6)                     # (azimuth, element, corner)
    loads = problem.get_val("beam_loads")
    E = spar.options["material"].E
    expected = E * (loads[:, :4, 0, None] / problem.get_val("EA")[None, :, None]
                    + problem.get_val("corner_z")[None] * loads[:, :4, 4, None] / problem.get_val("EI_flap")[None, :, None]
                    - problem.get_val("corner_y")[None] * loads[:, :4, 5, None] / problem.get_val("EI_lag")[None, :, None])
    assert stress == pytest.approx(expected, rel=1e-12)
    mean_axial = loads[:, :4, 0].mean(axis=0)
    assert mean_axial == pytest.approx(problem.get_val("centrifugal_force"), rel=0.02)   # coning: cos(beta) ~ 1
    assert problem.get_val("centrifugal_stress") == pytest.approx(
        problem.get_val("centrifugal_force") / problem.get_val("structural_area"), rel=1e-12)


def test_recovery_needs_beam_loads_and_the_spar():
    rotor = load("murugan2005_rotor")
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_modes=3, corner_stress=True))
    with pytest.raises(ValueError, match="set beam_loads=True"):
        problem.setup()
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_modes=3, beam_loads=True, corner_stress=True))
    with pytest.raises(ValueError, match="two-cell spar"):
        problem.setup()


def test_isotropic_box_beam_per_element_as_the_section_model():
    """Seed 002's rotor with an isotropic (titanium) box beam at every element as its section
    model: the trimmed rotor's vacuum frequencies are those of the beam modes fed the box's own
    properties, and the totals of the frequencies and the 4/rev vertical hub load with respect to
    the wall thicknesses and the box width match central differences."""
    from mdo_rotor.components.dynamics.blade_modes_comp import BladeModesComp
    from mdo_rotor.components.structures.box_beam_comp import BoxBeamComp

    rotor = load("murugan2005_rotor")
    titanium = load("titanium_6al4v")
    n = 4
    box = {"width": np.full(n, 0.107), "height": np.full(n, 0.056), "wall_thickness": np.full((n, 4), 1.2e-3),
           "nonstructural_mass": np.full(n, 4.0)}

    def design(model):
        model.add_design_var("wall_thickness", indices=[0, 5], flat_indices=True)
        model.add_design_var("width", indices=[1])
        model.add_objective("hub_loads_nrev", index=4 * 6 + 2, flat_indices=True)
        model.add_constraint("frequencies_per_rev", upper=1e3)

    problem = trimmed(rotor, design, box, num_elements=n, structure=BoxBeamComp(num_stations=n, material=titanium))
    names = ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length", "cg_offset",
             "tension_center_offset")
    alone = run_component(BladeModesComp(rotor=rotor, num_elements=n, mode_counts={"flap": 2, "lag": 1, "torsion": 1}),
                          {**{name: problem.get_val(name) for name in names}, "rotor_speed": rotor.rotor_speed})
    assert problem.get_val("frequencies_per_rev") == pytest.approx(alone.get_val("frequencies_per_rev"), rel=1e-10)
    # a millimetre wall moves the frequencies little: relative steps of 1e-4 keep the differences
    # above the eigensolver's and the trim's noise
    data = problem.check_totals(method="fd", form="central", step=1e-4, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=2e-4)


def test_generic_stiffness_blade_in_the_trimmed_rotor_gives_study_a_reference_weight_and_stress():
    """Seed 001 Study A's reference blade (Table 1, digest section 3.1) as the section model of the
    trimmed rotor: titanium, EI_zz = 354 and EI_xx = 10277 lb ft^2, GJ = 261 lb ft^2, k_r = 0.27
    ft, untapered, and nonstructural weights that make the 4.17-ft blade weigh 3.41 lb. The blade
    weighs 3.41 lb, the root centrifugal force is Omega^2 int m r dr = 1236 lb and the root stress
    2.0e7 lb/ft^2 (digest: 1236 lb over A = 6.14e-5 ft^2, below the 2.5e7 lb/ft^2 allowable), and
    the totals of the stress, weight, polar inertia and frequencies with respect to the root
    stiffness, the root radius of gyration and a segment's weight match central differences."""
    rotor = load("chattopadhyay_gbh_study_a_rotor")
    titanium = load("titanium_6al4v")
    length_ft = (rotor.radius - rotor.structural_root) / 0.3048
    walls = 0.0173                                                    # lb/ft, the previous test's wall weight
    values = {"EI_flap_root": 354 * LB_FT2, "EI_lag_root": 10277 * LB_FT2, "GJ_root": 261 * LB_FT2,
              "gyration_radius_root": 0.27 * 0.3048,
              "nonstructural_mass": np.full(6, (3.41 / length_ft - walls) * 0.45359237 / 0.3048)}
    model = GenericStiffnessBladeComp(material=titanium, num_segments=6, values=values)

    def design(m):
        m.add_design_var("EI_lag_root")
        m.add_design_var("gyration_radius_root")
        m.add_design_var("nonstructural_mass", indices=[5])
        m.add_objective("root_centrifugal_stress", ref=1e9)
        for name in ("blade_mass", "rotor_polar_inertia", "frequencies_per_rev"):
            m.add_constraint(name, upper=1e9)

    problem = trimmed(rotor, design, num_elements=6, structure=model)
    assert problem.get_val("blade_mass", units="lbm")[0] == pytest.approx(3.41, rel=0.005)
    assert problem.get_val("root_centrifugal_force", units="lbf")[0] == pytest.approx(1236.0, rel=0.005)
    assert problem.get_val("root_centrifugal_stress", units="lbf/ft**2")[0] == pytest.approx(2.0e7, rel=0.02)
    data = problem.check_totals(method="fd", form="central", step=1e-5, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=2e-4)


def test_element_chord_interpolates_the_station_chord():
    """ElementChordComp: the chord at the element midpoints from the chord at the aerodynamic
    stations, exact for Eq. 7's linear taper (extrapolated inboard of the first station), with its
    constant partials."""
    from mdo_rotor.components.structures.blade_properties_comp import ElementChordComp

    rotor = load("chattopadhyay_gbh_study_a_rotor")
    stations = np.linspace(0.2, 0.95, 5)
    c_r = float(rotor.chord(0.0))
    problem = check_partials(ElementChordComp(rotor=rotor, num_elements=6, chord_stations=stations),
                             {"chord": c_r * (1 - 0.4 * stations)})
    x = element_midpoints(rotor, 6) / rotor.radius
    assert problem.get_val("element_chord") == pytest.approx(c_r * (1 - 0.4 * x), rel=1e-12)
