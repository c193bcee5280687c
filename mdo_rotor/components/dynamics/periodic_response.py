"""Periodic aeroelastic response of a modal blade in forward flight: kinematics, airloads and
inertial loads at points of the (azimuth x span) grid.

Frames (docs/theory/response.md): the *blade frame* rotates with the blade and is coned up by
the precone ``beta_p``: ``x`` radial out along the undeformed blade, ``y`` in the direction of
rotation (towards the leading edge, "lead"), ``z`` up. The *hub-rotating frame* is the blade
frame without the precone. Azimuth ``psi`` is zero with the blade aft (downstream) and grows
with rotation; primes are derivatives in ``psi`` (time ``t = psi/Omega``).

The blade deflects by ``w`` (flap, up), ``v`` (lag, leading) and twists by the elastic pitch
``phi`` (nose up); ``w = sum_k q_k(psi) W_k(r)`` and likewise, with the mass-normalized modes of
the rotating blade in vacuum. A modal *field* is such a sum at the points of the grid, of a mode
shape kind and a time-derivative order; the kernels below are *point-wise* in the fields (each
grid point depends only on its own fields and on scalars), so their derivatives are taken by
point-wise complex step and chained to the modal coordinates and to the mode shapes.

Velocities of the air relative to a blade section, in the deformed section's frame (moderate
deflections: slopes to first order, Hodges & Dowell, NASA TN D-7818):

    U_R = mu Omega R cos(psi)                                  (radial, outward)
    U_T = Omega r + mu Omega R sin(psi) + Omega v' + v_r U_R   (towards the leading edge)
    U_P = lambda Omega R + Omega w' + (beta_p + w_r) U_R       (down through the section)

with ``w_r = dw/dr``, ``v_r = dv/dr`` and the inflow ratio ``lambda = lambda_z + lambda_0 + x
(lambda_s sin psi + lambda_c cos psi)`` (``lambda_z`` the free stream's normal component). The
section pitch is ``theta = theta_0 + theta_tw(r) + theta_1c cos psi + theta_1s sin psi + phi``,
with the hub's pitch-flap coupling folded into the elastic-pitch shape (``ModalCoefficientsComp``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..aerodynamics import sectional

# (field, shape kind, order of the psi-derivative of the modal coordinates)
AERO_FIELDS = (("w_slope", "w1", 0), ("v_slope", "v1", 0), ("w", "w", 0), ("v", "v", 0),
               ("w_rate", "w", 1), ("v_rate", "v", 1), ("w_accel", "w", 2),
               ("pitch", "pitch", 0), ("pitch_rate", "pitch", 1), ("pitch_accel", "pitch", 2))
INERTIAL_FIELDS = (("w", "w", 0), ("v", "v", 0), ("w_rate", "w", 1), ("v_rate", "v", 1),
                   ("w_accel", "w", 2), ("v_accel", "v", 2),
                   ("pitch", "pitch", 0), ("pitch_rate", "pitch", 1), ("pitch_accel", "pitch", 2))
SHORTENING_FIELDS = ("u", "u_rate", "u_accel")
# The blade's planform at the aerodynamic points (chord m, sweep rad, built-in twist rad, the
# quarter-chord line's offset aft of the pitch axis m) and its twist at the inertial points: point
# fields like the deflections, so design changes reach the loads point by point (``twist`` adds to
# the pitch, its partials are the pitch's).
PLANFORM_FIELDS = ("chord", "sweep", "twist", "quarter_chord_offset")
CONTROLS = ("collective", "cyclic_cos", "cyclic_sin")
AERO_SCALARS = ("rotor_speed", "advance_ratio", "normal_flow_ratio", "inflow_0", "inflow_sin", "inflow_cos",
                "density", "speed_of_sound") + CONTROLS
INERTIAL_SCALARS = ("rotor_speed",) + CONTROLS
# Generalized forces: blade-frame load -> mode-shape kind whose virtual displacement it works on.
VIRTUAL_WORK = (("f_z", "w"), ("f_y", "v"), ("m_x", "phi"))
HUB_LOADS = ("F_x", "F_y", "F_z", "M_x", "M_y", "M_z")


@dataclass(frozen=True)
class GridPoints:
    """Spanwise points of one kind on the azimuth grid, flattened (azimuth-major).

    Attributes
    ----------
    psi, r : ndarray (num_azimuth * num_points,)
        Azimuth (rad) and radius (m) of every grid point.
    weight : ndarray (num_points,)
        Spanwise quadrature weight (m) of each point.
    """

    psi: np.ndarray
    r: np.ndarray
    weight: np.ndarray
    num_azimuth: int
    radius: float
    precone: float

    @property
    def num_points(self) -> int:
        return self.weight.size

    @property
    def shape(self):
        return (self.num_azimuth, self.num_points)


def grid_points(psi, r, weight, radius, precone) -> GridPoints:
    n_az, n_p = np.size(psi), np.size(r)
    return GridPoints(np.repeat(np.asarray(psi, dtype=float), n_p), over_azimuth(r, n_az),
                      np.asarray(weight, dtype=float), n_az, float(radius), float(precone))


def over_azimuth(station_values, num_azimuth: int):
    """Station values (num_points,) repeated at every azimuth, flat (azimuth-major)."""
    return np.tile(np.asarray(station_values), num_azimuth)


def modal_fields(coordinates, shapes, definitions):
    """Fields ``{name: (num_azimuth, num_points)}`` from the modal coordinates and their first
    two psi-derivatives ``coordinates`` (3, num_azimuth, num_modes) and sampled ``shapes``
    ``{kind: (num_modes, num_points)}``."""
    return {name: coordinates[order] @ shapes[kind] for name, kind, order in definitions}


def shortening_fields(coordinates, G):
    """Foreshortening ``u = -1/2 q^T G q`` and its psi-derivatives at points with matrices ``G``
    (points, modes, modes), each (num_azimuth, num_points)."""
    q, q1, q2 = coordinates
    Gq = np.einsum("jln,in->ijl", G, q)
    Gq1 = np.einsum("jln,in->ijl", G, q1)
    return {"u": -0.5 * np.einsum("il,ijl->ij", q, Gq),
            "u_rate": -np.einsum("il,ijl->ij", q1, Gq),
            "u_accel": -(np.einsum("il,ijl->ij", q1, Gq1) + np.einsum("il,ijl->ij", q2, Gq))}


def control_pitch(s, psi, twist):
    """Rigid pitch theta_0 + theta_tw + theta_1c cos + theta_1s sin and its psi-derivatives."""
    c, sn = np.cos(psi), np.sin(psi)
    theta = s["collective"] + twist + s["cyclic_cos"] * c + s["cyclic_sin"] * sn
    rate = -s["cyclic_cos"] * sn + s["cyclic_sin"] * c
    accel = -s["cyclic_cos"] * c - s["cyclic_sin"] * sn
    return theta, rate, accel


def aero_loads(p, s, g: GridPoints, section, second_order: bool = True):
    """Airloads per unit span at aerodynamic points, in the blade frame.

    Parameters
    ----------
    p : dict
        Point-wise flat arrays: the :data:`AERO_FIELDS`, the :data:`PLANFORM_FIELDS` and, with
        camber, ``camber`` (over chord) and ``camber_rate`` (1/s); with unsteady aerodynamics
        ``lag_state_1/2`` (rad).
    s : dict
        The :data:`AERO_SCALARS`.
    g : GridPoints
        The aerodynamic points.
    section : dict
        Fixed section data (:func:`section_data`): ``ac_offset`` (m, the section's quarter chord
        forward of its elastic axis), ``lift_factor`` (tip-loss weights), flat, and the airfoil
        ``groups`` of :func:`sectional.section_loads`. The aerodynamic centre lies
        ``ac_offset - quarter_chord_offset`` forward of the pitch axis: its lift twists the blade
        about the axis, and the pitch rate moves the three-quarter chord by the whole arm from
        the axis (``sectional.flow_state``).
    second_order : bool
        Rotate the normal force and the in-plane force into the blade frame to second order in the
        slopes (the section's normal ``(-w_r, -v_r w_r, 1 - w_r^2/2)``, its lead direction
        ``(-v_r, 1 - v_r^2/2, 0)``: lag, then flap, of the section frame), as the force summation
        needs for its thrust and moments; otherwise to first order, with only the lift's
        in-plane component ``-v_r w_r F_n`` of second order, as the modal equations take them
        (moderate-deflection ordering: the second-order terms are kept in the lag equation,
        where the airloads are themselves of second order, and dropped in the flap equation,
        where they would be an error of the linear flap kinematics).

    Returns
    -------
    dict of flat arrays: ``f_x, f_y, f_z`` (N/m), ``m_x`` (N*m/m, nose up about the elastic
    axis), and the flow ``alpha_qs, velocity, mach`` (for the attached-flow lag states).
    """
    omega, R = s["rotor_speed"], g.radius
    cos_psi, sin_psi = np.cos(g.psi), np.sin(g.psi)
    x = g.r / R
    inflow = s["normal_flow_ratio"] + s["inflow_0"] + x * (s["inflow_sin"] * sin_psi + s["inflow_cos"] * cos_psi)
    u_r = s["advance_ratio"] * omega * R * cos_psi
    u_t = omega * g.r + s["advance_ratio"] * omega * R * sin_psi + omega * p["v_rate"] + p["v_slope"] * u_r
    u_p = inflow * omega * R + omega * p["w_rate"] + (g.precone + p["w_slope"]) * u_r
    theta, theta_rate, theta_accel = control_pitch(s, g.psi, p["twist"])
    theta = theta + p["pitch"]
    theta_dot = omega * (theta_rate + p["pitch_rate"])
    theta_ddot = omega**2 * (theta_accel + p["pitch_accel"])
    camber = p.get("camber")
    chord = p["chord"]
    ac_offset = section["ac_offset"] - p["quarter_chord_offset"]
    flow = sectional.flow_state(u_t, u_p, theta, theta_dot, chord, p["sweep"],
                                s["speed_of_sound"], camber, p.get("camber_rate"), ac_offset)
    alpha = flow["alpha_qs"]
    if "lag_state_1" in p:
        alpha = alpha - p["lag_state_1"] - p["lag_state_2"]
    loads = sectional.section_loads(section["groups"], alpha, flow["inflow_angle"], flow["velocity"], flow["mach"],
                                    chord, s["density"], theta_dot, theta_ddot,
                                    -omega**2 * p["w_accel"], camber, section["lift_factor"], ac_offset)
    normal, inplane = loads["normal_force"], loads["inplane_force"]
    radial_drag = 0.5 * s["density"] * chord * loads["cd"] * flow["velocity"] * u_r
    # The lift of a flapped and lagged blade then puts no spurious moment about its lag hinge or
    # the shaft.
    w_r, v_r = p["w_slope"], p["v_slope"]
    tilt_w, tilt_v = (1.0 - 0.5 * w_r**2, 1.0 - 0.5 * v_r**2) if second_order else (1.0, 1.0)
    return {"f_x": -w_r * normal + v_r * inplane + radial_drag,
            "f_y": -tilt_v * inplane - v_r * w_r * normal,
            "f_z": tilt_w * normal,
            "m_x": loads["moment"] + ac_offset * normal,
            "alpha_qs": flow["alpha_qs"], "velocity": flow["velocity"], "mach": flow["mach"]}


def _to_hub(vector, precone):
    """Blade-frame (x, y, z) components to the hub-rotating frame (undo the precone)."""
    c, s = np.cos(precone), np.sin(precone)
    x, y, z = vector
    return c * x - s * z, y, s * x + c * z


def _hub_integrands(position, force, axial_moment, precone):
    """Force and moment about the rotation centre per unit span, hub-rotating frame."""
    X, Y, Z = _to_hub(position, precone)
    fx, fy, fz = _to_hub(force, precone)
    mx, _, mz = _to_hub((axial_moment, 0.0, 0.0), precone)
    return {"F_x": fx, "F_y": fy, "F_z": fz,
            "M_x": Y * fz - Z * fy + mx, "M_y": Z * fx - X * fz, "M_z": X * fy - Y * fx + mz}


def aero_hub_integrands(p, s, g: GridPoints, section):
    """Airload force and moment about the rotor centre per unit span (hub-rotating frame), at
    the deflected position ``(r + u, v, w)`` of the section."""
    loads = aero_loads(p, s, g, section)
    out = _hub_integrands((g.r + p["u"], p["v"], p["w"]), (loads["f_x"], loads["f_y"], loads["f_z"]), loads["m_x"],
                          g.precone)
    out["lift_z"] = out["F_z"]
    return out


def inertial_hub_integrands(p, s, g: GridPoints):
    """Inertial (d'Alembert) force and moment about the rotor centre per unit span, hub-rotating
    frame, of a section with mass ``mass`` at its centre of gravity, ``cg_offset`` forward of the
    elastic axis along the pitched chord, and the polar inertia about the centre of gravity
    ``polar_inertia - mass cg_offset^2``.

    With the section's c.g. at ``P = (X, Y, Z)`` (hub-rotating frame; blade frame ``(r + u,
    v + e_g cos theta, w + e_g sin theta)`` coned by the precone), the absolute acceleration in
    the rotating frame is ``Omega^2 (X'' - 2 Y' - X, Y'' + 2 X' - Y, Z'')``: relative,
    Coriolis and centripetal terms exactly. The section's rotary inertia adds the moment
    ``-Omega^2 I (theta'' + sin theta cos theta)`` about the blade axis (pitch acceleration and
    the propeller moment).
    """
    omega2 = s["rotor_speed"] ** 2
    theta, theta_rate, theta_accel = control_pitch(s, g.psi, p["twist"])
    theta = theta + p["pitch"]
    theta_rate = theta_rate + p["pitch_rate"]
    theta_accel = theta_accel + p["pitch_accel"]
    eg = p["cg_offset"]
    cos_t, sin_t = np.cos(theta), np.sin(theta)
    xb = (g.r + p["u"], p["u_rate"], p["u_accel"])
    yb = (p["v"] + eg * cos_t, p["v_rate"] - eg * sin_t * theta_rate,
          p["v_accel"] - eg * (cos_t * theta_rate**2 + sin_t * theta_accel))
    zb = (p["w"] + eg * sin_t, p["w_rate"] + eg * cos_t * theta_rate,
          p["w_accel"] + eg * (-sin_t * theta_rate**2 + cos_t * theta_accel))
    X, Y, Z = zip(*(_to_hub((xb[d], yb[d], zb[d]), g.precone) for d in range(3)))   # (value, rate, accel)
    m = p["mass"]
    force = (-m * omega2 * (X[2] - 2.0 * Y[1] - X[0]),
             -m * omega2 * (Y[2] + 2.0 * X[1] - Y[0]),
             -m * omega2 * Z[2])
    rotary = p["polar_inertia"] - m * eg**2
    axial = -omega2 * rotary * (theta_accel + sin_t * cos_t)
    c, sn = np.cos(g.precone), np.sin(g.precone)
    fx, fy, fz = force
    return {"F_x": fx, "F_y": fy, "F_z": fz,
            "M_x": Y[0] * fz - Z[0] * fy + c * axial,
            "M_y": Z[0] * fx - X[0] * fz,
            "M_z": X[0] * fy - Y[0] * fx + sn * axial}


def chain_to_modes(field_partials, definitions, shapes, coordinates):
    """Chain point-wise partials of one output to the modal coordinates and the shapes.

    Parameters
    ----------
    field_partials : dict
        ``field -> (num_azimuth, num_points)``: d output / d field.
    definitions : sequence
        (field, kind, order) triples.
    shapes : dict
        ``kind -> (num_modes, num_points)``.
    coordinates : ndarray (3, num_azimuth, num_modes)

    Returns
    -------
    d_coordinates : ndarray (3, num_azimuth, num_points, num_modes)
        d output(i, j) / d coordinates[order](i, l).
    d_shapes : dict
        ``kind -> (num_azimuth, num_points, num_modes)``: d output(i, j) / d shape(l, j).
    """
    n_az, n_p = next(iter(field_partials.values())).shape
    n_m = coordinates.shape[2]
    d_coordinates = np.zeros((3, n_az, n_p, n_m))
    d_shapes = {}
    for name, kind, order in definitions:
        P = field_partials[name]
        d_coordinates[order] += P[:, :, None] * shapes[kind].T[None, :, :]
        d_shapes[kind] = d_shapes.get(kind, 0.0) + P[:, :, None] * coordinates[order][:, None, :]
    return d_coordinates, d_shapes


def aero_stations(rotor, num_radial: int):
    """Midpoints r/R and widths (m) of ``num_radial`` equal annuli from the root cutout to the tip."""
    edges = np.linspace(rotor.root_cutout, rotor.radius, num_radial + 1)
    return 0.5 * (edges[:-1] + edges[1:]) / rotor.radius, np.diff(edges)


def tip_loss_weights(rotor, num_radial: int, tip_loss_factor: float):
    """Share of each annulus inboard of the effective tip ``B R``: the classical tip loss that
    carries no lift outboard of ``B R`` (Johnson, Rotorcraft Aeromechanics, 2013, section 3.3:
    B = 1 - sqrt(2 CT)/N_b, about 0.97), as a fixed weight per annulus."""
    edges = np.linspace(rotor.root_cutout, rotor.radius, num_radial + 1)
    tip = tip_loss_factor * rotor.radius
    return np.clip((tip - edges[:-1]) / np.diff(edges), 0.0, 1.0)


def planform(rotor, r_over_R) -> dict:
    """The rotor file's chord (m), sweep and built-in twist (rad) and quarter-chord offset (m,
    aft of the pitch axis) at stations ``r_over_R``: the defaults of the :data:`PLANFORM_FIELDS`
    inputs."""
    x = np.asarray(r_over_R, dtype=float)
    if rotor.chord is None:
        raise ValueError(f"rotor '{rotor.name}' needs a chord for the aeroelastic response")
    return {"chord": np.asarray(rotor.chord(x), dtype=float) * np.ones_like(x),
            "sweep": np.zeros_like(x) if rotor.sweep is None else np.asarray(rotor.sweep(x), dtype=float) * np.ones_like(x),
            "twist": np.asarray(rotor.twist(x), dtype=float) * np.ones_like(x),
            "quarter_chord_offset": np.zeros_like(x) if rotor.quarter_chord_offset is None
            else np.asarray(rotor.quarter_chord_offset(x), dtype=float) * np.ones_like(x)}


def section_data(rotor, r_over_R, num_azimuth: int, lift_weights=None) -> dict:
    """Aerodynamic-centre offset (flat over the grid), the airfoil groups of
    :func:`sectional.section_loads` and the lift weights (tip loss; default one) at stations
    ``r_over_R``."""
    from ..aerodynamics.airfoil import evaluator_for
    from ..structures.blade_properties import blade_properties

    x = np.asarray(r_over_R, dtype=float)
    if rotor.chord is None or not rotor.airfoils:
        raise ValueError(f"rotor '{rotor.name}' needs a chord and an airfoil for the aeroelastic response")
    shape = (num_azimuth, x.size)
    flat = lambda a: np.broadcast_to(np.asarray(a, dtype=float), shape).ravel()
    offset = None
    if rotor.blade is not None:
        offset = blade_properties(rotor, x)["aerodynamic_center_offset"]
    groups = {}
    for j, xj in enumerate(x):
        airfoil = rotor.airfoil_at(xj)
        groups.setdefault(id(airfoil), [airfoil, []])[1].append(j)
    points = np.arange(np.prod(shape)).reshape(shape)
    return {"ac_offset": flat(np.zeros_like(x) if offset is None else offset),
            "lift_factor": flat(np.ones_like(x) if lift_weights is None else lift_weights),
            "groups": tuple((evaluator_for(a), points[:, cols].ravel()) for a, cols in groups.values())}


def harmonic_matrices(num_azimuth: int, max_harmonic: int):
    """Rows giving the cos and sin coefficients 0..max_harmonic of a periodic sample on
    ``num_azimuth`` equally spaced azimuths: ``x(psi) = a_0 + sum a_n cos n psi + b_n sin n psi``
    (``a_0`` the mean, ``b_0 = 0``). Each (max_harmonic + 1, num_azimuth)."""
    if 2 * max_harmonic >= num_azimuth:
        raise ValueError(f"{num_azimuth} azimuth points resolve harmonics below {num_azimuth / 2:g}/rev, "
                         f"not {max_harmonic}/rev")
    psi = 2.0 * np.pi * np.arange(num_azimuth) / num_azimuth
    n = np.arange(max_harmonic + 1)[:, None]
    scale = np.where(n == 0, 1.0, 2.0) / num_azimuth
    return scale * np.cos(n * psi[None, :]), scale * np.sin(n * psi[None, :])


CS_SCALARS = ("rotor_speed", "advance_ratio", "density", "speed_of_sound")


def derived_scalar_partials(d, outputs, g: GridPoints, aero: bool = True):
    """Point-wise partials with respect to the controls and inflow states, exactly, from those
    with respect to the modal fields (so they need no complex-step evaluations of their own).

    The controls and the built-in twist add to the pitch field: ``theta = theta_0 + theta_tw +
    theta_1c cos + theta_1s sin + pitch``
    with rates ``-theta_1c sin + theta_1s cos + pitch_rate`` and accelerations likewise; the inflow
    ratio enters only through ``U_P = lambda Omega R + Omega w' + ...``, as ``R`` times the flap
    rate. ``d`` maps (output, field) to flat point-wise partials and is extended in place.
    """
    c, s = np.cos(g.psi), np.sin(g.psi)
    x = g.r / g.radius
    for out in outputs:
        pitch, rate, accel = (d[out, name] for name in ("pitch", "pitch_rate", "pitch_accel"))
        d[out, "collective"] = pitch
        d[out, "twist"] = pitch
        d[out, "cyclic_cos"] = c * pitch - s * rate - c * accel
        d[out, "cyclic_sin"] = s * pitch + c * rate - s * accel
        if aero:
            flow = g.radius * d[out, "w_rate"]
            d[out, "inflow_0"] = d[out, "normal_flow_ratio"] = flow
            d[out, "inflow_sin"] = x * s * flow
            d[out, "inflow_cos"] = x * c * flow
    return d
