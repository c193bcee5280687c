"""Blade-element momentum theory for hover, climb and axial (propeller) flight.

Annuli at ``num_radial`` equal steps from the root cutout to the tip, evaluated at their
midpoints. At each annulus the inflow angle ``phi`` (between the rotor plane and the local flow)
is the unknown. Blade-element forces per unit span, ``dT = B q c cn``, ``dQ = B q c ct r`` with
``cn = cl cos phi - cd sin phi`` and ``ct = cl sin phi + cd cos phi``, equal the annulus momentum
flux with Prandtl's loss factor F, axially ``dT = 4 pi r rho F (V + v) v`` and in swirl
``dQ = 4 pi r^3 rho F (V + v) (u/r)``. With ``sigma' = B c/(2 pi r)``,
``k = sigma' cn/(4 F sin phi)`` and ``k' = sigma' ct/(4 F sin phi)`` they give the induced
velocities ``v = k W`` and ``u = k' W`` at the disk; with ``W sin phi = V + v`` and
``W cos phi = Omega r - u``, eliminating W leaves one residual per annulus,

    R(phi) = sin(phi) - k - (V/(Omega r)) (cos(phi) + k') = 0,    W = Omega r / (cos(phi) + k'),

which, unlike the axial-induction form of CCBlade (Ning, Wind Energy 17, 2014), stays regular in
hover (V = 0: sin phi = k). It is solved multiplied through by sin(phi),

    sin(phi)^2 - sigma' cn/(4 F) - (V/(Omega r)) (sin(phi) cos(phi) + sigma' ct'/(4 F)) = 0,

the same roots on 0 < phi < pi, but finite at phi = 0, where no air goes through the annulus:
in hover an untwisted blade at zero pitch has the root phi = 0 (no thrust, no induced flow;
``zero_flow_annuli``), which k's 0/0 hid. ``ct'`` is ``ct`` with the profile drag's torque in the
swirl (``swirl_drag``, the default of CCBlade and of AeroDyn's TIDrag), ``cl sin(phi)`` without
(the swirl of the lift, Glauert's vortex theory). With the drag in the swirl an annulus without
mass flow cannot balance its drag torque by a finite swirl: the momentum swirl takes the whole
blade speed, W = Omega r sin(phi)/(sin(phi) cos(phi) + sigma' ct/(4 F)) = 0, and the annulus
carries no load; without it W = Omega r/(cos(phi) + sigma' cl/(4 F)) stays Omega r at zero lift
and the power is the profile power. The ``small_angle`` option is the classical helicopter BEMT
(Leishman, Principles of Helicopter Aerodynamics, 2006, section 3.2): W = Omega r, cn = cl,
ct = cl phi + cd, no swirl, which for linear lift gives Leishman's closed-form inflow.

Prandtl losses (Glauert's form): F = (2/pi) arccos(exp(-f)), f = B (R - r)/(2 r sin phi) at the
tip and B (r - r_root)/(2 r_root sin phi) at the root (the hub-loss form of AeroDyn and
CCBlade, which reaches one a short way outboard of the root). The Mach number of each annulus is that of the
undisturbed flow, sqrt(V^2 + (Omega r)^2)/a, times cos(sweep) (simple sweep theory: the section
sees the normal component); induced velocities are small beside it in hover and cruise. The
formulation covers thrusting rotors (hover, climb, propellers); windmill and brake states are
outside it. Inboard of the radius where Omega r = V (the root of a proprotor in fast cruise) the
inflow angle may exceed 90 deg (the momentum swirl exceeds Omega r); such annuli are accepted,
as their loads are small, and are counted by ``reversed_swirl_annuli``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from openmdao.utils import cs_safe

from .airfoil import coefficients, evaluator_for


@dataclass(frozen=True)
class BEMTGeometry:
    """Annulus geometry of a rotor: midpoints ``r`` (m), widths ``dr``, chord, twist and sweep at
    ``r``, and airfoil evaluators with the indices of the annuli each covers."""

    r: np.ndarray
    dr: np.ndarray
    chord: np.ndarray
    twist: np.ndarray
    sweep: np.ndarray
    num_blades: int
    radius: float
    root: float
    airfoil_groups: tuple

    @property
    def local_solidity(self):
        return self.num_blades * self.chord / (2.0 * np.pi * self.r)


def geometry_of(rotor, num_radial: int = 40) -> BEMTGeometry:
    """Annuli of a rotor spec, which must define chord and airfoil(s)."""
    if rotor.chord is None or not rotor.airfoils:
        raise ValueError(f"rotor '{rotor.name}' needs a chord and an airfoil for blade-element analysis")
    edges = np.linspace(rotor.root_cutout, rotor.radius, num_radial + 1)
    r = 0.5 * (edges[:-1] + edges[1:])
    x = r / rotor.radius
    sweep = rotor.sweep(x) if rotor.sweep is not None else np.zeros_like(r)
    groups = {}
    for i, xi in enumerate(x):
        airfoil = rotor.airfoil_at(xi)
        groups.setdefault(id(airfoil), [airfoil, []])[1].append(i)
    airfoil_groups = tuple((evaluator_for(a), np.array(idx)) for a, idx in groups.values())
    return BEMTGeometry(r, np.diff(edges), rotor.chord(x), rotor.twist(x), sweep, rotor.num_blades,
                        rotor.radius, rotor.root_cutout, airfoil_groups)


def section_coefficients(geometry: BEMTGeometry, alpha, mach):
    """cl, cd, cm at every annulus (complex-step safe)."""
    dtype = np.result_type(alpha, mach, float)
    cl, cd, cm = (np.zeros(geometry.r.shape, dtype=dtype) for _ in range(3))
    for evaluator, index in geometry.airfoil_groups:
        cl[index], cd[index], cm[index] = coefficients(evaluator, alpha[index], mach[index])
    return cl, cd, cm


def loss_factor(geometry: BEMTGeometry, phi, tip_loss: bool, root_loss: bool):
    """Prandtl tip and root loss factor F(phi) per annulus. At phi = 0 (no flow through the
    annulus) the exponent is infinite and F = 1, its limit, with zero slope."""
    s = cs_safe.abs(np.sin(phi))
    flow = np.real(s) > 0.0
    s = np.where(flow, s, 1.0)
    factor = np.ones_like(phi)
    half_blades = geometry.num_blades / 2.0
    if tip_loss:
        f = half_blades * (geometry.radius - geometry.r) / (geometry.r * s)
        factor = factor * np.where(flow, (2.0 / np.pi) * np.arccos(np.exp(-f)), 1.0)
    if root_loss and geometry.root > 0.0:
        f = half_blades * (geometry.r - geometry.root) / (geometry.root * s)
        factor = factor * np.where(flow, (2.0 / np.pi) * np.arccos(np.exp(-f)), 1.0)
    return factor


def _state(geometry, phi, collective, rotor_speed, axial_speed, speed_of_sound, options):
    """Angle of attack, coefficients, loss and the momentum terms of the residual, ``k sin(phi)
    = sigma' cn/(4 F)`` and ``k' sin(phi) = sigma' ct'/(4 F)`` (``ct' = ct`` with the drag in the
    swirl, ``cl sin(phi)`` without; no swirl in the small-angle form)."""
    omega_r = rotor_speed * geometry.r
    alpha = collective + geometry.twist - phi
    mach = np.sqrt(axial_speed**2 + omega_r**2) / speed_of_sound * np.cos(geometry.sweep)
    cl, cd, cm = section_coefficients(geometry, alpha, mach)
    F = loss_factor(geometry, phi, options["tip_loss"], options["root_loss"])
    if options["small_angle"]:
        sin_phi, cos_phi = phi, np.ones_like(phi)
        cn, ct = cl, cl * phi + cd
    else:
        sin_phi, cos_phi = np.sin(phi), np.cos(phi)
        cn, ct = cl * cos_phi - cd * sin_phi, cl * sin_phi + cd * cos_phi
    k_sin = geometry.local_solidity * cn / (4.0 * F)
    if options["small_angle"]:
        k_swirl_sin = 0.0 * k_sin
    else:
        swirl_force = ct if options.get("swirl_drag", True) else cl * sin_phi
        k_swirl_sin = geometry.local_solidity * swirl_force / (4.0 * F)
    return dict(omega_r=omega_r, alpha=alpha, mach=mach, cl=cl, cd=cd, cm=cm, F=F, sin_phi=sin_phi,
                cos_phi=cos_phi, cn=cn, ct=ct, k_sin=k_sin, k_swirl_sin=k_swirl_sin)


def residual(geometry, phi, collective, rotor_speed, axial_speed, speed_of_sound, options):
    """Non-dimensional BEMT residual per annulus (see the module docstring), multiplied through by
    sin(phi): ``sin(phi)^2 - k sin(phi) - (V/(Omega r)) (sin(phi) cos(phi) + k' sin(phi))``."""
    s = _state(geometry, phi, collective, rotor_speed, axial_speed, speed_of_sound, options)
    return (s["sin_phi"] ** 2 - s["k_sin"]
            - axial_speed / s["omega_r"] * (s["sin_phi"] * s["cos_phi"] + s["k_swirl_sin"]))


def annulus_loads(geometry, phi, collective, rotor_speed, axial_speed, density, speed_of_sound, options):
    """Per-annulus thrust dT (N), torque dQ (N*m), induced power v dT (W), profile power D W (W,
    the power the profile drag dissipates), swirl power u dQ/r (W) and the flow state, at the
    inflow angles ``phi``. Shaft power = thrust x axial speed + induced + profile + swirl power
    (exactly, annulus by annulus)."""
    s = _state(geometry, phi, collective, rotor_speed, axial_speed, speed_of_sound, options)
    if options["small_angle"]:
        W = s["omega_r"]
        induced = s["omega_r"] * phi - axial_speed
    else:
        if options.get("swirl_drag", True):
            # Omega r/(cos(phi) + k'), written so that phi = 0 is finite: there the drag torque
            # with no mass flow makes the momentum swirl equal Omega r and W zero
            W = s["omega_r"] * s["sin_phi"] / (s["sin_phi"] * s["cos_phi"] + s["k_swirl_sin"])
        else:
            W = s["omega_r"] / (s["cos_phi"] + geometry.local_solidity * s["cl"] / (4.0 * s["F"]))
        induced = W * s["sin_phi"] - axial_speed
    q = 0.5 * density * W**2
    blades = geometry.num_blades
    thrust = blades * q * geometry.chord * s["cn"] * geometry.dr
    torque = blades * q * geometry.chord * s["ct"] * geometry.r * geometry.dr
    profile = blades * q * geometry.chord * s["cd"] * W * geometry.dr         # drag times its velocity
    swirl = s["omega_r"] - (W if options["small_angle"] else W * s["cos_phi"])   # u, the disk swirl
    return {"thrust": thrust, "torque": torque, "induced_power": induced * thrust,
            "swirl_power": swirl * torque / geometry.r,
            "profile_power": profile, "velocity": W, "induced_velocity": induced, **s}


def reversed_swirl_annuli(phi) -> int:
    """Number of annuli whose inflow angle exceeds 90 deg (see the module docstring)."""
    return int(np.count_nonzero(np.real(phi) > np.pi / 2.0))


def zero_flow_annuli(phi) -> int:
    """Number of annuli with no flow through them, inflow angle zero (below 1e-12 rad: zero
    thrust in hover; see the module docstring)."""
    return int(np.count_nonzero(np.abs(np.real(phi)) < 1e-12))


def solve_inflow(geometry, collective, rotor_speed, axial_speed, speed_of_sound, options, iterations: int = 40,
                 scan_points: int = 24):
    """Inflow angle of every annulus by bisection, polished by Newton steps. The bracket is the
    last sign change of the residual on ``scan_points`` angles over [0, pi/2] (or (pi/2, pi)
    inboard of the radius where Omega r = V, if the residual keeps its sign below 90 deg).

    Past stall, where the lift falls with the angle of attack, an annulus can have several
    momentum solutions; the largest inflow angle is the least stalled (alpha = pitch - phi), the
    attached-flow solution wherever the scan brackets one. Always taking it makes the solution a
    function of the blade's state rather than of the bisection's path, so the rotor's loads change
    continuously until that solution disappears. (Roots closer than one scan step, 3.75 deg, are
    not told apart; an annulus whose residual has the same sign at 0 and 90 deg has no thrusting
    solution there, whatever it does in between.)

    Raises
    ------
    ValueError
        Naming the annuli where no thrusting solution exists (the residual keeps one sign).
    """
    args = (collective, rotor_speed, axial_speed, speed_of_sound, options)
    # The root lies below 90 deg, except inboard of a propeller in fast axial flight (Omega r < V),
    # where the momentum swirl can exceed Omega r and put it just above: there momentum theory
    # has little meaning, but the loads are small and the solution continuous.
    grid = np.linspace(0.0, np.pi / 2.0, scan_points + 1)
    values = np.array([residual(geometry, np.full(geometry.r.shape, angle), *args) for angle in grid])
    found = np.sign(values[0]) != np.sign(values[-1])
    crossing = np.sign(values[:-1]) != np.sign(values[1:])                          # (scan, annuli)
    last = np.where(found, scan_points - 1 - np.argmax(crossing[::-1], axis=0), 0)
    columns = np.arange(geometry.r.size)
    low, high = np.where(found, grid[last], 0.0), np.where(found, grid[last + 1], np.pi / 2.0)
    r_low, r_high = np.where(found, values[last, columns], values[0]), np.where(found, values[last + 1, columns],
                                                                                 values[-1])
    upper = ~found & (rotor_speed * geometry.r < axial_speed)
    if np.any(upper) and not options["small_angle"]:
        far = np.full(geometry.r.shape, np.pi - 1e-7)
        r_far = residual(geometry, far, *args)
        low, r_low = np.where(upper, high, low), np.where(upper, r_high, r_low)
        high, r_high = np.where(upper, far, high), np.where(upper, r_far, r_high)
    bad = np.sign(r_low) == np.sign(r_high)
    if np.any(bad):
        stations = ", ".join(f"{x:.3g}" for x in geometry.r[bad] / geometry.radius)
        raise ValueError(f"no thrusting blade-element-momentum solution at r/R = {stations}: "
                         "the collective is too low for the axial speed (windmill or brake state)")
    for _ in range(iterations):
        mid = 0.5 * (low + high)
        r_mid = residual(geometry, mid, *args)
        lower_side = np.sign(r_mid) == np.sign(r_low)
        low, r_low = np.where(lower_side, mid, low), np.where(lower_side, r_mid, r_low)
        high = np.where(lower_side, high, mid)
    phi = 0.5 * (low + high)
    for _ in range(3):
        step = 1e-30
        slope = np.imag(residual(geometry, phi + 1j * step, *args)) / step
        phi = phi - residual(geometry, phi, *args) / slope
    # an annulus without mass flow (zero pitch in hover) has its root at phi = 0 exactly
    return np.where((values[0] == 0.0) & (last == 0), 0.0, phi)
