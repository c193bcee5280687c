"""``mdo-rotor section SECTION``: cross-section properties by the thin-walled theory."""

from __future__ import annotations

import numpy as np

from ..components.structures.sections import model_of
from ..specs import load
from .output import print_json

# (key in the JSON object, property, SI units, label)
ROWS = (
    ("EA", "EA", "N", "axial stiffness EA"),
    ("EI_flap", "EI_flap", "N*m^2", "flapwise bending stiffness EI_flap"),
    ("EI_lag", "EI_lag", "N*m^2", "lagwise bending stiffness EI_lag"),
    ("GJ", "GJ", "N*m^2", "torsional stiffness GJ"),
    ("mass_per_length", "mass_per_length", "kg/m", "mass per length"),
    ("polar_inertia_per_length", "polar_inertia_per_length", "kg*m^2/m", "polar inertia about the shear centre"),
    ("area", "area", "m^2", "structural area"),
)
COUPLINGS = (("extension_twist", "N*m"), ("flap_twist", "N*m^2"), ("lag_twist", "N*m^2"), ("flap_lag", "N*m^2"))


def register(verbs) -> None:
    parser = verbs.add_parser("section", help="cross-section stiffness, couplings, mass and centres")
    parser.add_argument("section", metavar="SECTION", help="section YAML file or built-in name")
    parser.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    parser.set_defaults(run=run)


def section_report(section) -> dict:
    """The JSON object of ``mdo-rotor section``: properties in SI units.

    Positions (``shear_center``, ``tension_center``, ``cg``) are ``{y, z}`` in m, y chordwise
    (positive forward) and z flapwise (positive up), from the box centre for a box beam and from
    the leading edge for a two-cell box, which also reports ``x_over_c`` (aft of the leading edge
    over chord). ``couplings`` are about the tension centre; ``stiffness_matrix`` is the 4x4
    [axial, torsion, flap, lag] matrix about the shear centre.
    """
    props = model_of(section).properties()
    stiffness = float(np.max(np.abs(props["stiffness_matrix"])))
    length = float(props["EI_flap"] / props["EA"]) ** 0.5          # radius of gyration scale

    def clean(value, scale):
        """Round-off (below 1e-12 of the section's own scale) shows as zero."""
        return 0.0 if abs(value) < 1e-12 * scale else float(value)

    report = {"name": section.name, "type": section.type, "material": section.material.name}
    report.update({key: float(props[prop]) for key, prop, _, _ in ROWS})
    for centre in ("shear_center", "tension_center", "cg"):
        point = {"y": clean(props[f"{centre}_y"], length), "z": clean(props[f"{centre}_z"], length)}
        if f"{centre}_x_over_c" in props:
            point["x_over_c"] = float(props[f"{centre}_x_over_c"])
        report[centre] = point
    report["couplings"] = {
        "extension_twist": clean(props["extension_twist"], stiffness * length),
        "flap_twist": clean(props["flap_twist"], stiffness * length**2),
        "lag_twist": clean(props["lag_twist"], stiffness * length**2),
        "flap_lag": clean(props["EI_flap_lag"], stiffness * length**2),
    }
    report["stiffness_matrix"] = [[clean(v, stiffness) for v in row] for row in props["stiffness_matrix"]]
    return report


def run(args) -> int:
    section = load(args.section, "section")
    report = section_report(section)
    if args.json:
        print_json(report)
        return 0
    print(f"section {report['name']} ({report['type']}, {report['material']})")
    for key, _, units, label in ROWS:
        print(f"  {label:<40} {report[key]:>12.5g} {units}")
    for key, units in COUPLINGS:
        print(f"  {'coupling ' + key.replace('_', '-'):<40} {report['couplings'][key]:>12.5g} {units}")
    for centre in ("shear_center", "tension_center", "cg"):
        point = report[centre]
        where = f"y = {point['y']:.5g} m, z = {point['z']:.5g} m"
        if "x_over_c" in point:
            where += f"  (x/c = {point['x_over_c']:.4f})"
        print(f"  {centre.replace('_', ' '):<40} {where}")
    return 0
