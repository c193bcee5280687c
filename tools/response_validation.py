"""Print the validation tables of docs/validation/response.md (Markdown) for the trimmed-rotor
analysis: the rigid blade against Johnson's closed form, the force-summation hinge moments, seed
002's and seed 003's rotors at their published conditions, and the thesis' autorotation trim.

Run from the repository root: ``.venv/bin/python tools/response_validation.py`` (about a minute).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import load
from mdo_rotor.utils.classical_rotor import CASES, articulated_rigid_rotor, classical
from mdo_rotor.utils.classical_rotor import run_fixed_controls as run_fixed

LOADS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")


def problem_of(rotor, **options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, **options), promotes=["*"])
    problem.setup()
    return problem


def closed_form_table():
    print("| theta_0, theta_1c, theta_1s (deg) | lambda | mu | CT/sigma model | CT/sigma closed form x cos beta "
          "| beta_0, beta_1c, beta_1s model (deg) | closed form (deg) |")
    print("|---|---|---|---|---|---|---|")
    problem = problem_of(articulated_rigid_rotor(), trim={}, inflow="prescribed", num_radial=40, num_azimuth=24,
                         vibratory=False, tip_loss_factor=1.0)
    for *case, _ in CASES:
        angles = np.radians(case[:3])
        ct, flap = run_fixed(problem, *angles, *case[3:])
        expected_ct, expected = classical(*angles, *case[3:])
        coning = 1.0 - 0.5 * (expected[0] ** 2 + 0.5 * (expected[1] ** 2 + expected[2] ** 2))
        print(f"| {case[0]:g}, {case[1]:g}, {case[2]:g} | {case[3]:g} | {case[4]:g} | {ct:.5f} | "
              f"{expected_ct * coning:.5f} | {', '.join(f'{x:.3f}' for x in np.degrees(flap))} | "
              f"{', '.join(f'{x:.3f}' for x in np.degrees(expected))} |")


def hinge_table():
    rotor = load("schank2008_helicopter_main_rotor")
    problem = problem_of(rotor, num_azimuth=30)
    problem.set_val("flight_speed", 0.25 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-3.0))
    problem.set_val("CT_sigma_target", 0.08)
    problem.run_model()
    root = problem.get_val("root_loads")
    flap_scale = problem.get_val("thrust")[0] / rotor.num_blades * rotor.radius / 2
    torque = problem.get_val("torque")[0] / rotor.num_blades
    print(f"- largest flap-hinge moment {np.abs(root[:, 4]).max():.1f} N m, "
          f"{100 * np.abs(root[:, 4]).max() / flap_scale:.2f} % of T R/(2 N_b) = {flap_scale:.0f} N m;")
    print(f"- largest lag-hinge moment {np.abs(root[:, 5]).max():.1f} N m, "
          f"{100 * np.abs(root[:, 5]).max() / torque:.2f} % of the torque per blade, {torque:.0f} N m.")


def trimmed_rotor(name, speed, shaft_angle, trim, target, **options):
    rotor = load(name)
    problem = problem_of(rotor, trim=trim, inflow="linear", **options)
    problem.set_val("flight_speed", speed)
    problem.set_val("shaft_angle", np.radians(shaft_angle))
    for key, value in target.items():
        problem.set_val(key, value)
    problem.run_model()
    return rotor, problem


def seed_tables():
    wind_tunnel = {"collective": "CT_sigma", "cyclic_cos": "flap_sin", "cyclic_sin": "flap_cos"}
    rotor, p2 = trimmed_rotor("murugan2005_rotor", 0.3 * 198.12, -4.0, wind_tunnel, {"CT_sigma_target": 0.07},
                              mode_counts={"flap": 4, "lag": 4, "torsion": 2})
    moments = {"collective": "thrust", "cyclic_cos": "pitch_moment", "cyclic_sin": "roll_moment"}
    hart, p3 = trimmed_rotor("kumar2010_hart2_rotor", 0.25 * 218.0, -5.0, moments, {"thrust_target": 3100.0},
                             mode_counts={"flap": 4, "lag": 4, "torsion": 2})
    for label, r, p in (("seed 002 rotor, mu = 0.3, CT/sigma = 0.07, shaft 4 deg forward, zero flapping", rotor, p2),
                        ("HART II rotor, mu = 0.25, 3,100 N, shaft 5 deg forward, zero hub moments", hart, p3)):
        controls = np.degrees([p.get_val(n)[0] for n in ("collective", "cyclic_cos", "cyclic_sin")])
        print(f"\n**{label}.** Controls (deg) theta_0 {controls[0]:.3f}, theta_1c {controls[1]:.3f}, "
              f"theta_1s {controls[2]:.3f}; thrust {p.get_val('thrust')[0]:.0f} N, power "
              f"{p.get_val('power')[0] / 1e3:.1f} kW, H {p.get_val('H_force')[0]:.1f} N; coning "
              f"{np.degrees(p.get_val('flapping')[0]):.2f} deg; frequencies (/rev) "
              f"{', '.join(f'{x:.3f}' for x in p.get_val('frequencies_per_rev'))}.\n")
        hub = p.get_val("hub_loads_nrev")[4]
        thrust = p.get_val("thrust")[0]
        print("| 4/rev hub load | " + " | ".join(LOADS) + " |")
        print("|---|" + "---|" * 6)
        print("| amplitude (N, N m) | " + " | ".join(f"{x:.2f}" for x in hub) + " |")
        print("| over thrust (forces) or thrust x R (moments), % | "
              + " | ".join(f"{100 * x / (thrust * (1 if k < 3 else r.radius)):.3f}" for k, x in enumerate(hub)) + " |")
        if r is rotor:
            m0, omega, R = 6.46, r.rotor_speed, r.radius
            forces, moments_ = hub[:3] / (m0 * omega**2 * R**2), hub[3:] / (m0 * omega**2 * R**3)
            jv = np.linalg.norm(forces) + np.linalg.norm(moments_)
            root = p.get_val("root_loads_nrev")
            jd1 = np.linalg.norm(root[1, 3:] / (m0 * omega**2 * R**3))
            jd2 = np.linalg.norm(root[2, 3:] / (m0 * omega**2 * R**3))
            print(f"\nSeed 002's indices (Eq. 7, forces over m0 Omega^2 R^2, moments over m0 Omega^2 R^3): "
                  f"J_v = {jv:.3e}; the 1/rev and 2/rev root moments give J_d1 = {jd1:.3e}, J_d2 = {jd2:.3e}.")


def autorotation_table():
    rotor = load("schank2008_naca_gyroplane_rotor")
    print("| mu | collective (deg) | step 1: shaft angle (deg) | thrust (N) | step 2 from 440 rpm | from 660 rpm |")
    print("|---|---|---|---|---|---|")
    for mu in (0.15, 0.29, 0.45):
        for collective in (0.0, 2.0, 4.0, 6.0):
            speed = mu * rotor.tip_speed
            step1 = problem_of(rotor, trim={"cyclic_sin": "roll_moment", "shaft_angle": "torque"})
            step1.set_val("flight_speed", speed)
            step1.set_val("collective", np.radians(collective))
            try:
                step1.run_model()
            except om.AnalysisError:
                print(f"| {mu:g} | {collective:g} | no converged trim | | | |")
                continue
            alpha = step1.get_val("shaft_angle")[0]
            cells = []
            for start in (440.0, 660.0):
                step2 = problem_of(rotor, trim={"cyclic_sin": "roll_moment", "rotor_speed": "torque"})
                step2.set_val("flight_speed", speed)
                step2.set_val("collective", np.radians(collective))
                step2.set_val("shaft_angle", alpha)
                step2.set_val("rotor_speed", start * np.pi / 30.0)
                try:
                    step2.run_model()
                    iterations = step2.model.rotor.coupled.nonlinear_solver._iter_count
                    cells.append(f"{step2.get_val('rotor_speed', units='rpm')[0]:.2f} rpm, "
                                 f"{step2.get_val('thrust')[0]:.0f} N ({iterations} it.)")
                except om.AnalysisError:
                    cells.append("no convergence")
            print(f"| {mu:g} | {collective:g} | {np.degrees(alpha):.2f} | {step1.get_val('thrust')[0]:.0f} | "
                  f"{cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    print("## Rigid articulated blade against the closed form\n")
    closed_form_table()
    print("\n## Force summation at the hinges (thesis helicopter rotor, mu = 0.25, CT/sigma = 0.08)\n")
    hinge_table()
    print("\n## Seed rotors at their published conditions")
    seed_tables()
    print("\n## Autorotation of the NACA wind-tunnel rotor (thesis section 4.3.1)\n")
    autorotation_table()
