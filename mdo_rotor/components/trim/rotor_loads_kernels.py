"""Force summation of rotor loads in numpy: the kernels behind
:class:`~mdo_rotor.components.trim.rotor_loads_comp.RotorLoadsComp`.

One blade's per-azimuth integrals ``L`` (n_az, 8: the force and moment about the rotor centre in
the hub-rotating frame, the aerodynamic normal force and its radial moment, :data:`INTEGRALS`)
map linearly to the rotor's means, the fixed-frame hub loads and the blade-frame root loads
(:func:`summation_maps`); the means give the performance coefficients (:func:`performance`) and
the load histories their harmonics (:func:`harmonic_loads`). :func:`modal_chain` carries the
sensitivities to the modal fields back to the modal coordinates and shapes.
"""

from __future__ import annotations

import numpy as np

from ..dynamics import periodic_response as pr

INTEGRALS = pr.HUB_LOADS + ("aero_lift", "aero_lift_moment")


def summation_maps(psi, num_blades: int, structural_root: float, precone: float):
    """Constant matrices from the flattened per-azimuth integrals ``vec(L)`` (n_az * 8) to

    - ``raw`` (9, n_az * 8): the means thrust, H (aft), Y (advancing side), M_X, M_Y, M_Z, the
      aerodynamic lift and its sine and cosine radial moments (all blades: ``N_b/n_az`` sums);
    - ``hub`` (n_az * 6, n_az * 8): the fixed-frame hub loads at each azimuth, the sum over the
      blades of the rotated blade loads (blade ``b`` at ``psi + 2 pi b/N_b``);
    - ``root`` (n_az * 6, n_az * 8): one blade's root loads in the blade frame, moments about the
      structural root ``e`` with the precone undone.
    """
    n_az, n_l = psi.size, len(INTEGRALS)
    col = {name: k for k, name in enumerate(INTEGRALS)}
    c, s = np.cos(psi), np.sin(psi)

    def row(weights):
        out = np.zeros((n_az, n_l))
        for name, value in weights.items():
            out[:, col[name]] = value
        return out.ravel()

    mean = num_blades / n_az
    raw = np.array([
        row({"F_z": mean}),                                             # thrust
        row({"F_x": mean * c, "F_y": -mean * s}),                       # H (aft)
        row({"F_x": mean * s, "F_y": mean * c}),                        # Y (advancing side)
        row({"M_x": mean * c, "M_y": -mean * s}),                       # M_X
        row({"M_x": mean * s, "M_y": mean * c}),                        # M_Y
        row({"M_z": mean}),                                             # M_Z
        row({"aero_lift": mean}),
        row({"aero_lift_moment": mean * s}),
        row({"aero_lift_moment": mean * c}),
    ])
    hub = np.zeros((n_az, 6, n_az, n_l))
    step = n_az // num_blades
    for i in range(n_az):
        for b in range(num_blades):
            k = (i + b * step) % n_az
            ck, sk = c[k], s[k]
            for offset in (0, 3):
                hub[i, offset + 0, k, offset + 0] += ck
                hub[i, offset + 0, k, offset + 1] -= sk
                hub[i, offset + 1, k, offset + 0] += sk
                hub[i, offset + 1, k, offset + 1] += ck
                hub[i, offset + 2, k, offset + 2] += 1.0
    e, beta = structural_root, precone
    o = e * np.array([np.cos(beta), 0.0, np.sin(beta)])
    cross = np.array([[0.0, -o[2], o[1]], [o[2], 0.0, -o[0]], [-o[1], o[0], 0.0]])   # o x F
    to_blade = np.array([[np.cos(beta), 0.0, np.sin(beta)], [0.0, 1.0, 0.0], [-np.sin(beta), 0.0, np.cos(beta)]])
    block = np.zeros((6, n_l))
    block[:3, :3] = to_blade
    block[3:, 3:6] = to_blade
    block[3:, :3] = -to_blade @ cross
    return raw, hub.reshape(n_az * 6, n_az * n_l), np.kron(np.eye(n_az), block)


def performance(raw, rotor_speed, density, shaft_angle, disk_area: float, radius: float, solidity: float) -> dict:
    """Rotor means and coefficients from ``raw`` (:func:`summation_maps`): thrust, H and Y forces,
    roll and pitch moments, torque and power (rotor speed in rad/s), CT, CT/sigma, CP, CP/sigma,
    CQ/sigma (over ``rho A (Omega R)^2``), the propulsive force and lift in wind axes at the
    shaft angle, and the aerodynamic coefficients the inflow model takes. Complex-step safe."""
    thrust, H, Y, MX, MY, MZ, lift_a, roll_a, pitch_a = raw
    omega, rho, alpha = rotor_speed, density, shaft_angle
    tip = omega * radius
    force_ref = rho * disk_area * tip**2
    torque = -MZ
    return {"thrust": thrust, "H_force": H, "Y_force": Y, "roll_moment": -MX, "pitch_moment": MY,
            "torque": torque, "power": torque * omega, "CT": thrust / force_ref,
            "CT_sigma": thrust / (force_ref * solidity), "CP": torque * omega / (force_ref * tip),
            "CP_sigma": torque * omega / (force_ref * tip * solidity),
            "CQ_sigma": torque / (force_ref * radius * solidity),
            "propulsive_force": -(H * np.cos(alpha) + thrust * np.sin(alpha)),
            "lift": thrust * np.cos(alpha) - H * np.sin(alpha),
            "aero_CT": lift_a / force_ref, "aero_C_roll": roll_a / (force_ref * radius),
            "aero_C_pitch": pitch_a / (force_ref * radius)}


def harmonic_loads(L_flat, hub_map, root_map, cos_rows, sin_rows, num_azimuth: int) -> dict:
    """Hub and root load histories (n_az, 6) and their harmonics: ``*_cos``, ``*_sin``
    coefficients and ``*_nrev`` amplitudes ``sqrt(cos^2 + sin^2)`` (the 0/rev entry the signed
    mean)."""
    out = {}
    for frame, matrix in (("hub", hub_map), ("root", root_map)):
        history = (matrix @ L_flat).reshape(num_azimuth, 6)
        cos, sin = cos_rows @ history, sin_rows @ history
        amplitude = np.sqrt(cos**2 + sin**2)
        amplitude[0] = cos[0]
        out.update({f"{frame}_loads": history, f"{frame}_loads_cos": cos, f"{frame}_loads_sin": sin,
                    f"{frame}_loads_nrev": amplitude})
    return out


def harmonic_load_jacobians(matrix, cos_rows, sin_rows, L_flat):
    """d(history, cos, sin, amplitude)/d vec(L) of one frame, stacked (as :func:`harmonic_loads`;
    the amplitude's derivative smooth where it is positive, the 0/rev row the mean's)."""
    eye6 = np.eye(6)
    cos_map, sin_map = np.kron(cos_rows, eye6) @ matrix, np.kron(sin_rows, eye6) @ matrix
    cos, sin = cos_map @ L_flat, sin_map @ L_flat
    amplitude = np.sqrt(cos**2 + sin**2)
    safe = np.where(amplitude > 1e-300, amplitude, 1.0)
    amp_map = (cos / safe)[:, None] * cos_map + (sin / safe)[:, None] * sin_map
    amp_map[:6] = cos_map[:6]
    return [matrix, cos_map, sin_map, amp_map]


def modal_chain(out, num_outputs: int, aero_sensitivity, inertial_sensitivity, coordinates, aero_shapes,
                inertial_shapes, G, D, D2):
    """Add to ``out`` the partials with respect to the mode shapes, the foreshortening matrices
    and the modal coordinates, from the sensitivities ``S(field)`` (n_az, n_k, points) of the
    ``num_outputs`` outputs to each modal field at the points.

    The fields are ``sum_l c_l(psi) shape_l(point)`` with ``c`` the coordinates ``q``, ``q'``
    or ``q''`` (:data:`periodic_response.AERO_FIELDS`, ``INERTIAL_FIELDS``) and the
    foreshortening ``u = -1/2 q G q``, ``u' = -q' G q``, ``u'' = -(q' G q' + q'' G q)``;
    ``q' = D q``, ``q'' = D^2 q``.
    """
    n_az, n_m, n_k = coordinates.shape[1], coordinates.shape[2], num_outputs
    d_coord = np.zeros((3, n_az, n_k, n_m))

    def to_shape(S, c):
        """sum_i c[i, l] S[i, k, j] -> (k, l, j)."""
        return (c.T @ S.reshape(n_az, -1)).reshape(n_m, n_k, -1).transpose(1, 0, 2)

    for definitions, sensitivity, shapes, prefix in ((pr.AERO_FIELDS, aero_sensitivity, aero_shapes, "aero"),
                                                    (pr.INERTIAL_FIELDS, inertial_sensitivity, inertial_shapes,
                                                     "inertial")):
        for field, kind, order in definitions:
            S = sensitivity(field)
            d_coord[order] += S @ shapes[kind].T
            key = f"{prefix}_{kind}"
            out[key] = out.get(key, 0.0) + to_shape(S, coordinates[order])
    Su, Sr, Sa = (inertial_sensitivity(name) for name in pr.SHORTENING_FIELDS)
    Su_aero = aero_sensitivity("u")
    q0, q1, q2 = coordinates
    Gq, Gq1, Gq2 = (np.einsum("jln,in->ijl", G, c) for c in (q0, q1, q2))
    Ga_q = np.einsum("jln,in->ijl", aero_shapes["shortening"], q0)
    # u = -1/2 q G q, u' = -q' G q, u'' = -(q' G q' + q'' G q) (G symmetric)
    d_coord[0] -= np.matmul(Su, Gq) + np.matmul(Sr, Gq1) + np.matmul(Sa, Gq2) + np.matmul(Su_aero, Ga_q)
    d_coord[1] -= np.matmul(Sr, Gq) + 2.0 * np.matmul(Sa, Gq1)
    d_coord[2] -= np.matmul(Sa, Gq)

    def outer(S, a, b):
        """sum_i S[i, k, j] a_il b_in -> (k, j, l, n)."""
        ab = (a[:, :, None] * b[:, None, :]).reshape(n_az, -1)
        return (ab.T @ S.reshape(n_az, -1)).reshape(n_m, n_m, n_k, -1).transpose(2, 3, 0, 1)

    out["inertial_shortening"] = -(0.5 * outer(Su, q0, q0) + outer(Sr, q1, q0) + outer(Sa, q1, q1)
                                   + outer(Sa, q2, q0)).reshape(n_k, -1)
    out["aero_shortening"] = -0.5 * outer(Su_aero, q0, q0).reshape(n_k, -1)
    for key in [k for k in out if k.startswith(("aero_", "inertial_")) and not k.endswith("shortening")]:
        out[key] = out[key].reshape(n_k, -1)
    # d/dq(b) = d/dq0(b) + sum_i D[i, b] d/dq1(i) + D2[i, b] d/dq2(i)
    total = d_coord[0] + np.einsum("ib,ikl->bkl", D, d_coord[1]) + np.einsum("ib,ikl->bkl", D2, d_coord[2])
    out["modal_coordinates"] = total.transpose(1, 0, 2).reshape(n_k, -1)
    return out
