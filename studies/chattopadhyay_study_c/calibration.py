"""Calibration of study C's reference blade to Table 5, for what the report leaves out.

The report gives the reference's planform (Table 6), its root walls (0.400 in) and five figures
(W = 194 lb, f_1 = 0.812/rev, FOM = 0.662, eta = 0.647, the six cruise roots), but not the box's
outer dimensions, the nonstructural weights, the airfoil data or the control-system stiffness.
Four of the unknowns are solved here for four of the figures, each pair with the two it governs
most:

- the box's width (its three webs about 25 % chord, at +-``half_width``) and a leading-edge
  weight w_t uniform along the span (lb/ft), for W = 194 lb and f_1 = 0.812/rev (the lowest hover
  mode: the lag mode of a soft-inplane blade);
- the airfoil's zero-lift drag cd0 and drag-divergence Mach number, at a 15 deg stall, for
  FOM = 0.662 (hover at C_P/sigma = 0.0131) and eta = 0.647 (cruise at C_T/sigma = 0.08).

The skin and honeycomb weight (Eq. 26's w_sk + w_hc) is an estimate, not a fit: an aluminium
skin about 0.02 in thick round a 1.5-ft chord and Nomex honeycomb filling the section outside the
box, about 1.5 lb/ft. The cruise roots are not fitted (README.md). The results are written into
the section and airfoil files (``chattopadhyay_proprotor_box``, ``naca64_proprotor_analytic``);
``python -m studies.chattopadhyay_study_c.calibration`` solves them again on the full model.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.optimize import brentq, fsolve

from mdo_rotor.api import load

from . import analysis
from .paper import TABLE_5

LB_PER_FT = 0.45359237 / 0.3048          # kg/m per lb/ft
STALL_ANGLE_DEG = 15.0
SKIN_AND_HONEYCOMB_LB_PER_FT = 1.5
# Outer box height over chord at a web station: through the section file's three heights of a
# 15 %-thick NACA 64-series section (10 %, 25 %, 45 % chord), quadratic.
_HEIGHT = np.poly1d(np.polyfit([0.10, 0.25, 0.45], [0.115, 0.145, 0.138], 2))


def trial_blade(half_width, leading_edge_mass, cd0, drag_divergence_mach, stall_angle_deg=STALL_ANGLE_DEG,
                skin_mass=SKIN_AND_HONEYCOMB_LB_PER_FT):
    """The built-in rotor and section with a trial box width (over chord), leading-edge weight and
    skin weight (lb/ft) and airfoil drag data."""
    rotor, section = load(analysis.ROTOR), load(analysis.SECTION)
    webs = (0.25 - half_width, 0.25, 0.25 + half_width)
    leading_edge, skin = section.nonstructural_masses
    section = dataclasses.replace(
        section, web_x_over_c=webs, web_height_over_c=tuple(float(_HEIGHT(x)) for x in webs),
        nonstructural_masses=(dataclasses.replace(leading_edge, mass_per_length=leading_edge_mass * LB_PER_FT),
                              dataclasses.replace(skin, mass_per_length=skin_mass * LB_PER_FT)))
    airfoil = dataclasses.replace(rotor.airfoils[0].airfoil, cd0=cd0, drag_divergence_mach=drag_divergence_mach,
                                  stall_angle=np.radians(stall_angle_deg))
    return dataclasses.replace(rotor, airfoils=(dataclasses.replace(rotor.airfoils[0], airfoil=airfoil),)), section


def reference_figures(rotor=None, section=None, quick=False) -> dict:
    """Table 5's reference figures of a blade (the built-in one by default): W (lb), f_1 (per rev),
    FOM, eta, the hover C_T/sigma, the cruise real parts (1/s) and the hover frequencies, with
    the modes' dominant motions."""
    values = analysis.report_values(analysis.analysed_reference(quick, "chattopadhyay_c_calibration", rotor, section))
    figures = {name: values[name] for name in ("weight_lb", "first_frequency_per_rev", "figure_of_merit",
                                               "propulsive_efficiency", "hover_CT_sigma", "cruise_real_parts")}
    return {**figures,
            "hover_frequencies_per_rev": [mode["frequency_per_rev"] for mode in values["hover_modes"]],
            "hover_mode_types": [mode["type"] for mode in values["hover_modes"]],
            "cruise_mode_types": [mode["type"] for mode in values["cruise_modes"]]}


def calibrate(quick=False, start=(0.10, 5.0, 0.014, 0.65)) -> dict:
    """Solve the box width and leading-edge weight for W and f_1, then (alternating, the weight
    and frequency not depending on them) cd0 and M_dd for FOM and eta."""
    targets = {name: TABLE_5[name]["reference"] for name in
               ("weight", "first_frequency", "figure_of_merit", "propulsive_efficiency")}
    half_width, leading_edge, cd0, mdd = start

    def structure_miss(x):
        figures = reference_figures(*trial_blade(x[0], x[1], cd0, mdd), quick=quick)
        return [figures["weight_lb"] / targets["weight"] - 1.0,
                figures["first_frequency_per_rev"] / targets["first_frequency"] - 1.0]

    half_width, leading_edge = fsolve(structure_miss, [half_width, leading_edge], epsfcn=1e-4, xtol=1e-6)

    def airfoil_figure(name, cd0_value, mdd_value):
        return reference_figures(*trial_blade(half_width, leading_edge, cd0_value, mdd_value), quick=quick)[name]

    for _ in range(3):
        cd0 = brentq(lambda c: airfoil_figure("figure_of_merit", c, mdd) - targets["figure_of_merit"],
                     0.004, 0.03, xtol=1e-6)
        mdd = brentq(lambda m: airfoil_figure("propulsive_efficiency", cd0, m) - targets["propulsive_efficiency"],
                     0.55, 0.85, xtol=1e-5)
    return {"half_width_over_c": float(half_width), "leading_edge_mass_lb_per_ft": float(leading_edge),
            "cd0": float(cd0), "drag_divergence_mach": float(mdd),
            "figures": reference_figures(*trial_blade(half_width, leading_edge, cd0, mdd), quick=quick)}


if __name__ == "__main__":
    result = calibrate()
    for key, value in result.items():
        print(f"{key}: {value}")
