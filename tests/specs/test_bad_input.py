"""Bad definition input ends in one DefinitionError that names the file, the field and the reason."""

import pytest

from mdo_rotor.specs import DefinitionError, load

ROTOR = """\
kind: rotor
name: test_rotor
num_blades: 4
radius: {value: 16.2, units: ft}
root_cutout: {value: 0.2, units: R}
rotor_speed: {value: 383, units: rpm}
chord: {value: 0.27, units: m}
twist: {slope: {value: -8, units: deg}}
airfoil: {type: analytic, lift_slope: 5.73, cd0: 0.01}
hub: {type: hingeless, hinge_offset: {value: 0.02, units: R}}
blade:
  uniform: {EI_flap: 6.7e4, EI_lag: 1.7e5, GJ: 3.8e4, mass_per_length: 6.46,
            polar_inertia_per_length: 0.13}
"""

BOX = """\
kind: section
name: test_box
type: box_beam
width: {value: 4.2, units: inch}
height: {value: 2.2, units: inch}
material: graphite_epoxy
ply_thickness: {value: 0.005, units: inch}
layup: [0, 45, -45, 90, 90, -45, 45, 0]
"""


def load_text(write_yaml, text):
    return load(write_yaml(text))


def test_valid_files_load(write_yaml):
    rotor = load_text(write_yaml, ROTOR)
    assert rotor.num_blades == 4 and rotor.radius == pytest.approx(16.2 * 0.3048)
    box = load_text(write_yaml, BOX)
    assert box.walls["top"].thickness == pytest.approx(8 * 0.005 * 0.0254)


def expect_error(write_yaml, text, field, reason):
    path = write_yaml(text)
    with pytest.raises(DefinitionError) as caught:
        load(path)
    error = caught.value
    assert error.source == str(path)            # names the file
    assert error.field == field                  # names the field
    assert reason in error.reason                # says why
    assert str(path) in str(error) and field in str(error)


@pytest.mark.parametrize(
    "old, new, field, reason",
    [
        # missing field
        ("num_blades: 4\n", "", "num_blades", "missing required field"),
        ("hub: {type: hingeless, hinge_offset: {value: 0.02, units: R}}\n", "", "hub", "missing required field"),
        ("mass_per_length: 6.46,", "", "blade.uniform.mass_per_length", "missing required field"),
        # wrong type
        ("num_blades: 4", "num_blades: four", "num_blades", "expected a whole number"),
        ("num_blades: 4", "num_blades: 4.5", "num_blades", "expected a whole number"),
        ("type: hingeless", "type: rigid", "hub.type", "must be one of articulated, hingeless"),
        ("radius: {value: 16.2, units: ft}", "radius: [16.2]", "radius", "expected a number"),
        # negative or zero size
        ("radius: {value: 16.2, units: ft}", "radius: -4.9", "radius", "must be positive"),
        ("radius: {value: 16.2, units: ft}", "radius: 0", "radius", "must be positive"),
        ("chord: {value: 0.27, units: m}", "chord: -0.27", "chord", "must not be negative"),
        ("GJ: 3.8e4", "GJ: 0.0", "blade.uniform.GJ", "must be positive"),
        ("num_blades: 4", "num_blades: 0", "num_blades", "must be at least 1"),
        # unknown and incompatible units
        ("radius: {value: 16.2, units: ft}", "radius: {value: 16.2, units: fet}", "radius", "unknown units 'fet'"),
        ("radius: {value: 16.2, units: ft}", "radius: {value: 16.2, units: kg}", "radius", "not compatible with length"),
        ("rotor_speed: {value: 383, units: rpm}", "rotor_speed: {value: 383, units: m/s}", "rotor_speed", "not compatible with angular rate"),
        ("twist: {slope: {value: -8, units: deg}}", "twist: {slope: {value: -8, units: m}}", "twist", "not compatible with angle"),
        # non-physical values
        ("rotor_speed: {value: 383, units: rpm}", "rotor_speed: 383", "rotor_speed", "supersonic"),
        ("root_cutout: {value: 0.2, units: R}", "root_cutout: {value: 0.6, units: R}", "root_cutout", "inside half the radius"),
        ("twist: {slope: {value: -8, units: deg}}", "twist: {slope: -8}", "twist", "plain numbers are radians"),
        # unknown airfoil, unknown field
        ("airfoil: {type: analytic, lift_slope: 5.73, cd0: 0.01}", "airfoil: naca0021", "airfoil", "unknown airfoil 'naca0021'"),
        ("num_blades: 4", "num_blades: 4\nraduis: 3", "raduis", "did you mean 'radius'?"),
        ("lift_slope: 5.73", "lift_slope: 573", "airfoil.lift_slope", "per radian"),
    ],
)
def test_rotor_errors_name_the_field(write_yaml, old, new, field, reason):
    assert old in ROTOR
    expect_error(write_yaml, ROTOR.replace(old, new, 1), field, reason)


@pytest.mark.parametrize(
    "old, new, field, reason",
    [
        ("material: graphite_epoxy", "material: unobtainium", "material", "unknown material 'unobtainium'"),
        ("material: graphite_epoxy", "material: titanium_6al4v", "material", "needs an orthotropic ply"),
        ("width: {value: 4.2, units: inch}", "width: {value: -4.2, units: inch}", "width", "must be positive"),
        ("layup: [0, 45, -45, 90, 90, -45, 45, 0]", "layup: [0, 145]", "layup", "within -90 to 90 deg, got 145 deg"),
        ("ply_thickness: {value: 0.005, units: inch}", "ply_thickness: {value: 0.5, units: inch}", "ply_thickness", "must be at most"),
        ("ply_thickness: {value: 0.005, units: inch}", "ply_thickness: {value: 9, units: mm}", "layup", "leaves no hollow"),
        ("layup: [0, 45, -45, 90, 90, -45, 45, 0]", "layup: {top: [0, 0], bottom: [0, 0], left: [0]}", "layup.right", "missing required field"),
        ("height: {value: 2.2, units: inch}\n", "", "height", "missing required field"),
    ],
)
def test_section_errors_name_the_field(write_yaml, old, new, field, reason):
    assert old in BOX
    expect_error(write_yaml, BOX.replace(old, new, 1), field, reason)


def test_inline_material_errors_name_the_nested_field(write_yaml):
    text = BOX.replace("material: graphite_epoxy",
                       "material: {type: orthotropic, E1: 141.5 GPa, E2: 9.8 GPa, G12: 5.9 GPa, "
                       "nu12: 0.42, density: -1445}")
    expect_error(write_yaml, text, "material.density", "must be positive")


@pytest.mark.parametrize(
    "text, field, reason",
    [
        ("kind: material\nname: m\ntype: isotropic\nE: 70 GPa\ndensity: 2800\n", "", "needs 'G' or 'nu'"),
        ("kind: material\nname: m\ntype: isotropic\nE: 70 GPa\nG: 26 GPa\nnu: 0.1\ndensity: 2800\n", "G", "disagree"),
        ("kind: material\nname: m\ntype: isotropic\nE: 70 GPa\nnu: 0.7\ndensity: 2800\n", "nu", "must be at most"),
        ("kind: material\nname: m\ntype: orthotropic\nE1: 10 GPa\nE2: 10 GPa\nG12: 5 GPa\nnu12: 1.5\n"
         "density: 1500\n", "nu12", "below sqrt(E1/E2)"),
        ("kind: flight_condition\nname: f\nspeed: 50\n", "", "needs one of the fields 'altitude', 'density'"),
        ("kind: flight_condition\nname: f\nspeed: 50\naltitude: 0\ndensity: 1.2\n", "", "give only one of"),
        ("kind: flight_condition\nname: f\nspeed: {value: 100, units: kg}\naltitude: 0\n", "speed", "not compatible with speed"),
        ("kind: gizmo\nname: g\n", "kind", "must be one of rotor, vehicle"),
        ("kind: rotor\n", "name", "missing required field"),
        ("kind: rotor\nname: 2fast\n", "name", "must start with a letter"),
        ("kind: rotor\nname: r\nnum_blades: [4\n", "", "not valid YAML at line"),
        ("", "", "the file is empty"),
        ("- just\n- a list\n", "", "expected a mapping of fields"),
        ("kind: airfoil\nname: a\ntype: table\nalpha: {units: deg, values: [-10, 0, 10]}\nmach: [0.3]\n"
         "cl: [[-1], [0], [1]]\ncd: [[0.01], [0.01], [0.01]]\ncm: [[0], [0], [0]]\n", "alpha", "must cover -180 to 180 deg"),
        ("kind: vehicle\nname: v\ngross_weight: {value: 6000, units: kg}\nmain_rotor: murugan2005_rotor\n"
         "cg: {z: 1}\nfuselage: {drag_area: 1}\n", "gross_weight", "not compatible with force"),
    ],
)
def test_other_kinds(write_yaml, text, field, reason):
    expect_error(write_yaml, text, field, reason)


def test_wrong_kind_for_a_reference(tmp_path, write_yaml):
    write_yaml("kind: airfoil\nname: a\ntype: analytic\nlift_slope: 6\ncd0: 0.01\n", "foil.yaml")
    text = BOX.replace("material: graphite_epoxy", "material: foil.yaml")
    expect_error(write_yaml, text, "material", "'foil.yaml' defines an airfoil, not a material")


def test_missing_file_and_unknown_name():
    with pytest.raises(DefinitionError, match="no such file"):
        load("does/not/exist.yaml")
    with pytest.raises(DefinitionError, match="did you mean 'murugan2005_rotor'"):
        load("murugan2005_rotr")


def test_reference_cycle(write_yaml):
    write_yaml("kind: section\nname: a\ntype: box_beam\nwidth: 0.1\nheight: 0.05\n"
               "material: b.yaml\nwall_thickness: 0.002\n", "a.yaml")
    path = write_yaml("kind: material\nname: b\ntype: isotropic\nE: 70 GPa\nnu: 0.3\n"
                      "density: a.yaml\n", "b.yaml")
    with pytest.raises(DefinitionError):
        load(path)


def test_nondimensional_blade_values_take_no_units(write_yaml):
    text = ROTOR.replace("blade:\n  uniform:", "blade:\n  nondimensional: {reference_mass_per_length: 6.46}\n  uniform:")
    text = text.replace("EI_flap: 6.7e4", "EI_flap: {value: 0.0108, units: N*m**2}")
    expect_error(write_yaml, text, "blade.uniform.EI_flap", "dimensionless")


def test_table_alpha_in_degrees_without_units_is_caught(write_yaml):
    text = ("kind: airfoil\nname: a\ntype: table\nalpha: [-180, 0, 180]\nmach: [0.3]\n"
            "cl: [[0], [0], [0]]\ncd: [[0.02], [0.01], [0.02]]\ncm: [[0], [0], [0]]\n")
    expect_error(write_yaml, text, "alpha", "plain numbers are radians")


def test_misspelt_optional_field_gets_a_suggestion(write_yaml):
    expect_error(write_yaml, ROTOR + "lock_numbr: 5.2\n", "lock_numbr", "did you mean 'lock_number'?")


def test_null_optional_field_is_absent(write_yaml):
    rotor = load_text(write_yaml, ROTOR.replace("twist: {slope: {value: -8, units: deg}}", "twist: null"))
    assert float(rotor.twist(0.5)) == 0.0


def test_temperature_offset_in_kelvin(write_yaml):
    condition = load_text(write_yaml, "kind: flight_condition\nname: f\nspeed: 0\naltitude: 0\n"
                                      "temperature_offset: 15 K\n")
    assert condition.temperature_offset == 15.0
    expect_error(write_yaml, "kind: flight_condition\nname: f\nspeed: 0\naltitude: 0\n"
                             "temperature_offset: 15 degC\n", "temperature_offset", "difference in K")


def test_lock_number_check(write_yaml):
    """gamma = rho a c R^4 / I_b: the ROTOR above has I_b = m (R - e)^3 / 3 about its clamp at
    0.02R, a = 5.73/rad, c = 0.27 m, so gamma = 3 rho a c R^4 / (m (R - e)^3) at sea level."""
    radius = 16.2 * 0.3048
    gamma = 3 * 1.225 * 5.73 * 0.27 * radius**4 / (6.46 * (0.98 * radius) ** 3)
    rotor = load_text(write_yaml, ROTOR + f"lock_number: {gamma:.4f}\n")
    assert rotor.computed_lock_number() == pytest.approx(gamma, rel=1e-4)
    expect_error(write_yaml, ROTOR + "lock_number: 8.0\n", "lock_number", "the blade data give 4.")


@pytest.mark.parametrize(
    "old, new, field, reason",
    [
        ("radius: {value: 16.2, units: ft}", "raduis: {value: 16.2, units: ft}", "radius",
         "missing required field; unknown field 'raduis' (did you mean 'radius'?)"),
        ("num_blades: 4", "num_blade: 4", "num_blades",
         "missing required field; unknown field 'num_blade' (did you mean 'num_blades'?)"),
        ("radius: {value: 16.2, units: ft}", "radius: 16.2 ft ft", "radius", "invalid unit expression 'ft ft'"),
        ("radius: {value: 16.2, units: ft}", 'radius: {value: 4.94, units: "m if m else m"}', "radius",
         "invalid unit expression"),
        ("radius: {value: 16.2, units: ft}", 'radius: {value: 4.94, units: ""}', "radius", "the unit text is empty"),
    ],
)
def test_typos_and_malformed_units_name_the_field(write_yaml, old, new, field, reason):
    expect_error(write_yaml, ROTOR.replace(old, new, 1), field, reason)


@pytest.mark.parametrize(
    "text, field, reason",
    [
        ("kind: material\nname: m\ntype: orthotropic\nE_1: 141.5 GPa\nE2: 9.8 GPa\nG12: 5.9 GPa\nnu12: 0.42\n"
         "density: 1445\n", "E1", "missing required field; unknown field 'E_1' (did you mean 'E1'?)"),
        ("kind: material\nname: m\ntype: isotropic\nE: 71.7 GPa GPa\nnu: 0.33\ndensity: 2800\n", "E",
         "invalid unit expression 'GPa GPa'"),
        ("kind: vehicle\nname: v\ngross_weight: 60000\nmain_rotor: murugan2005_rotor\ncg: {z: 1}\n"
         "fusilage: {drag_area: 1}\n", "fuselage", "unknown field 'fusilage' (did you mean 'fuselage'?)"),
    ],
)
def test_misspelt_required_fields_of_other_kinds(write_yaml, text, field, reason):
    expect_error(write_yaml, text, field, reason)


@pytest.mark.parametrize(
    "text, reason",
    [
        ("kind: rotor\nname: x\nname: y\n",
         "the key 'name' appears twice in one mapping, at line 2, column 1 and again at line 3, column 1"),
        ("kind: rotor\nname: x\nhub: {type: hingeless, type: articulated}\n",
         "the key 'type' appears twice in one mapping, at line 3, column 7 and again at line 3, column 24"),
        ("kind: rotor\nname: a\x00b\n", "not valid YAML at line 2, column 8: the character #x0000 is not allowed"),
        ("a: " + "[" * 3000 + "]" * 3000 + "\n", "nested too deeply"),
        ("a: " + "[" * 30 + "]" * 30 + "\n", "nested more than 24 deep"),
        ("a: &a [1, 2]\nb: &b [" + "*a, " * 9 + "]\nc: &c [" + "*b, " * 9 + "]\nd: &d [" + "*c, " * 9
         + "]\ne: &e [" + "*d, " * 9 + "]\nf: &f [" + "*e, " * 9 + "]\ng: [" + "*f, " * 9 + "]\n",
         "holds more than"),
    ],
)
def test_yaml_problems_are_one_line(write_yaml, text, reason):
    path = write_yaml(text)
    with pytest.raises(DefinitionError) as caught:
        load(path)
    assert reason in caught.value.reason and "\n" not in str(caught.value)


def test_merge_keys_may_override_without_being_duplicates(write_yaml):
    text = ROTOR.replace("airfoil: {type: analytic, lift_slope: 5.73, cd0: 0.01}",
                         "airfoil: {<<: {type: analytic, lift_slope: 5.0, cd0: 0.01}, lift_slope: 5.73}")
    assert load(write_yaml(text)).airfoils[0].airfoil.lift_slope == pytest.approx(5.73)


def test_non_files_are_named_for_what_they_are(tmp_path):
    folder = tmp_path / "rotor.yaml"
    folder.mkdir()
    with pytest.raises(DefinitionError, match="is a directory"):
        load(folder)
    with pytest.raises(DefinitionError, match="is a directory"):
        load(str(tmp_path))
    with pytest.raises(DefinitionError, match="not a regular file"):
        load("/dev/null")
    with pytest.raises(DefinitionError, match="no such file"):
        load(tmp_path / "absent.yaml")
    (tmp_path / "bytes.yaml").write_bytes(b"kind: rotor\n\xff\xfe\n")
    with pytest.raises(DefinitionError, match="is not UTF-8 text"):
        load(tmp_path / "bytes.yaml")


def test_a_referenced_folder_is_named_at_the_referring_field(write_yaml, tmp_path):
    (tmp_path / "ply").mkdir()
    text = BOX.replace("material: graphite_epoxy", "material: ./ply")
    expect_error(write_yaml, text, "material", "the material file './ply' is a directory")


def test_the_ideal_inviscid_section_has_zero_drag_and_negative_drag_is_refused(write_yaml):
    text = ROTOR.replace("cd0: 0.01", "cd0: 0")
    assert load(write_yaml(text)).airfoils[0].airfoil.cd0 == 0.0
    expect_error(write_yaml, ROTOR.replace("cd0: 0.01", "cd0: -0.001"), "airfoil.cd0", "must not be negative")
