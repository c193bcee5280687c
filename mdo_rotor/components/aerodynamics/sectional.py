"""Sectional aerodynamics of blade elements on an (azimuth x radial) grid: strip theory with
pitch-rate, camber and attached-flow unsteady terms.

Velocities are those normal to the blade span: ``u_t`` in the rotor plane towards the leading
edge (Omega r plus the in-plane free stream; negative in reverse flow) and ``u_p`` normal to it,
positive down through the disk (inflow plus the blade's own flapping velocity). Then

- inflow angle ``phi = atan2(u_p, u_t)``, resultant ``U = sqrt(u_t^2 + u_p^2)``, normal Mach
  number ``U cos(sweep)/a``;
- quasi-steady circulatory angle at the three-quarter chord (thin-airfoil theory, the section
  pitching about an axis ``e`` aft of its quarter chord, ``u_p`` that axis' plunge; ``e`` is
  ``ac_offset``, zero for a pitch axis at the quarter chord):
  ``alpha_qs = theta - phi + (c/2 - e) theta_dot / U + 2 delta + c delta_dot/(2 U)``,
  where ``delta`` is a parabolic camber deformation (maximum camber over chord at mid-chord):
  its zero-lift angle is -2 delta and the rate of the deforming mean line adds the downwash
  term ``c delta_dot/(2 U)`` (Glauert expansion of the camber motion; Peters, Hsieh & Torrero,
  JAHS 52(3), 2007);
- with attached-flow lag states (``unsteady.py``) the effective angle is
  ``alpha_e = alpha_qs - X1 - X2``, otherwise ``alpha_qs``;
- circulatory lift ``q c cl(alpha_e, M)`` plus the apparent-mass lift of Theodorsen's theory
  ``pi rho b^2 (h_ddot + U theta_dot + (b/2 - e) theta_ddot)`` (b = c/2, h positive down); drag
  ``q c cd(alpha_e, M)``; quarter-chord moment ``q c^2 (cm(alpha_e, M) - pi delta)`` plus the
  apparent-mass moment ``-pi rho b^3 ((h_ddot - e theta_ddot)/2 + U theta_dot + 3 b theta_ddot/8)``
  about the quarter chord, whose plunge is ``h_ddot - e theta_ddot`` (Bisplinghoff, Ashley &
  Halfman, Aeroelasticity, 1955, section 5-6: Theodorsen's about any axis, moved to the quarter
  chord);
- blade-frame forces: normal ``F_n = L cos phi - D sin phi`` (up, out of the rotor plane) and
  in-plane ``F_x = L sin phi + D cos phi`` (positive opposing the rotation).

All kernels work on flattened points and are complex-step safe.
"""

from __future__ import annotations

import numpy as np
from openmdao.utils import cs_safe

from .airfoil import coefficients, wrap_angle


def flow_state(u_t, u_p, theta, theta_dot, chord, sweep, speed_of_sound, camber=None, camber_rate=None,
               ac_offset=0.0):
    """Inflow angle, resultant velocity, normal Mach number and the quasi-steady angle;
    ``ac_offset`` (m) is the quarter chord forward of the pitch axis (``e``)."""
    phi = cs_safe.arctan2(u_p, u_t)
    velocity = np.sqrt(u_t**2 + u_p**2)
    mach = velocity * np.cos(sweep) / speed_of_sound
    alpha = theta - phi + (0.5 * chord - ac_offset) * theta_dot / velocity
    if camber is not None:
        alpha = alpha + 2.0 * camber + 0.5 * chord * camber_rate / velocity
    return {"inflow_angle": phi, "velocity": velocity, "mach": mach, "alpha_qs": alpha}


def section_loads(groups, alpha_effective, inflow_angle, velocity, mach, chord, density,
                  theta_dot=0.0, theta_ddot=0.0, plunge_acceleration=0.0, camber=None, lift_factor=1.0,
                  ac_offset=0.0):
    """Lift, drag, moment (per unit span, the moment about the quarter chord) and blade-frame
    forces at every point.

    ``groups`` is a sequence of (evaluator, indices) assigning an airfoil to the points;
    ``lift_factor`` scales the lift (a tip-loss weight: 0 outboard of the effective tip);
    ``ac_offset`` (m) is the quarter chord forward of the pitch axis whose plunge acceleration is
    ``plunge_acceleration`` (positive down).
    """
    dtype = np.result_type(alpha_effective, velocity, mach, density, float)
    cl, cd, cm = (np.zeros(np.shape(alpha_effective), dtype=dtype) for _ in range(3))
    alpha = wrap_angle(np.real(alpha_effective)) + 1j * np.imag(alpha_effective) if np.iscomplexobj(alpha_effective) \
        else wrap_angle(alpha_effective)
    for evaluator, index in groups:
        cl[index], cd[index], cm[index] = coefficients(evaluator, alpha[index], mach[index])
    q = 0.5 * density * velocity**2
    b = 0.5 * chord
    lift = lift_factor * (q * chord * cl
                          + np.pi * density * b**2 * (plunge_acceleration + velocity * theta_dot
                                                      + (0.5 * b - ac_offset) * theta_ddot))
    drag = q * chord * cd
    moment_coefficient = cm if camber is None else cm - np.pi * camber
    # the quarter chord's plunge (down): ac_offset forward of the axis, it rises as the nose pitches up
    moment = q * chord**2 * moment_coefficient - np.pi * density * b**3 * (
        0.5 * (plunge_acceleration - ac_offset * theta_ddot) + velocity * theta_dot + 0.375 * b * theta_ddot)
    cos_phi, sin_phi = np.cos(inflow_angle), np.sin(inflow_angle)
    return {"cl": cl, "cd": cd, "cm": moment_coefficient, "lift": lift, "drag": drag, "moment": moment,
            "normal_force": lift * cos_phi - drag * sin_phi,
            "inplane_force": lift * sin_phi + drag * cos_phi}
