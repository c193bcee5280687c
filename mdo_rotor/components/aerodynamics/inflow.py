"""Rotor inflow models: uniform momentum (Glauert), linear (Drees), Pitt-Peters three-state.

Inflow ratios are positive down through the disk and non-dimensional with the tip speed.
``disk_incidence`` is the tilt of the disk plane, positive forward (nose down), so that the
free stream contributes ``mu tan(disk_incidence)`` to the inflow; ``mu`` is the advance ratio
parallel to the disk. Azimuth is zero with the blade aft and increases with rotation.
"""

from __future__ import annotations

import numpy as np
from openmdao.utils import cs_safe

# Pitt-Peters apparent-mass matrix (Pitt & Peters, Vertica 5, 1981): time in 1/Omega.
PITT_PETERS_MASS = np.diag([128.0 / (75.0 * np.pi), 64.0 / (45.0 * np.pi), 64.0 / (45.0 * np.pi)])


def momentum_residual(induced, inflow_ratio, advance_ratio, thrust_coefficient, induced_factor=1.0):
    """Glauert's momentum balance multiplied through by the mass-flow term:

        R = 2 lambda_i sqrt(mu^2 + lambda^2) - kappa CT,

    with ``lambda`` the total inflow ratio. Where ``sqrt(mu^2 + lambda^2) > 0`` its root is that of
    ``lambda_i - kappa CT/(2 sqrt(mu^2 + lambda^2))``, but it stays finite with finite slopes
    (``dR/dCT = -kappa``) as the thrust and the inflow vanish in hover, where the divided form's
    slope ``d(lambda_i)/dCT = 1/(2 sqrt(mu^2 + lambda^2))`` is unbounded. In hover it reads
    ``2 lambda_i |lambda_i| = kappa CT``: a negative thrust gives the upward inflow of the same
    magnitude, the sign-correct momentum result. Complex-step safe (at ``lambda = 0`` the principal
    square root's derivative is multiplied by ``lambda_i = 0``)."""
    return 2.0 * induced * np.sqrt(advance_ratio**2 + inflow_ratio**2) - induced_factor * thrust_coefficient


def wake_skew(advance_ratio, inflow_ratio, mean_induced=None):
    """Wake skew angle chi = atan(mu / lambda) from the disk normal (rad).

    With ``mean_induced`` given and negative (a negative thrust, whose induced flow and wake go
    up), the angle is that of the mirror image in the disk plane, a positive thrust with
    ``-lambda``: chi = atan(mu / (-lambda)). The inflow models are then odd in the loading, as
    momentum theory is, and the skew of a negative-thrust rotor in hover is zero rather than
    180 deg, where Drees' and Pitt-Peters' gradients have poles. With no flow through or along
    the disk (``mu = lambda = 0``, zero thrust in hover) there is no wake to skew and the angle,
    undefined there, is taken as zero (``arctan2``'s value; its slopes are not formed)."""
    if mean_induced is not None and np.real(mean_induced) < 0.0:
        inflow_ratio = -inflow_ratio
    if np.real(advance_ratio) == 0.0 and np.real(inflow_ratio) == 0.0:
        return 0.0 * (advance_ratio + inflow_ratio)
    return cs_safe.arctan2(advance_ratio, inflow_ratio)


def drees_coefficients(advance_ratio, inflow_ratio, mean_induced=None):
    """Drees' linear inflow gradients k_x = 4/3 (1 - cos chi - 1.8 mu^2)/sin chi and k_y = -2 mu,
    written without the 0/0 of hover: (1 - cos chi)/sin chi = tan(chi/2) and
    mu^2/sin chi = mu sqrt(mu^2 + lambda^2) (Johnson, Rotorcraft Aeromechanics, section 11.2).
    ``mean_induced`` selects the skew of a negative thrust (``wake_skew``)."""
    chi = wake_skew(advance_ratio, inflow_ratio, mean_induced)
    total = np.sqrt(advance_ratio**2 + inflow_ratio**2)
    k_x = 4.0 / 3.0 * (np.tan(chi / 2.0) - 1.8 * advance_ratio * total)
    return k_x, -2.0 * advance_ratio


def pitt_peters_gain(advance_ratio, inflow_ratio, mean_induced):
    """Steady Pitt-Peters gain L: [lambda_0, lambda_s, lambda_c] = L [CT, C_roll, C_pitch].

    Peters & HaQuang, "Dynamic inflow for practical applications", JAHS 33(4), 1988:
    L = Lhat V^-1, the thrust column divided by V_T = sqrt(mu^2 + lambda^2) and the moment columns
    by the mass-flow parameter V = (mu^2 + lambda (lambda + lambda_0))/V_T, with
    Lhat11 = 1/2, Lhat13 = Lhat31 = 15 pi/64 tan(chi/2), Lhat22 = 4/(1 + cos chi),
    Lhat33 = 4 cos chi/(1 + cos chi) for the wake skew chi. The moments are lift moments, positive with more
    lift on the advancing side (C_roll = int dCT r sin psi) and aft (C_pitch = int dCT r cos psi),
    so each raises the inflow where it adds lift.
    """
    mu, lam = advance_ratio, inflow_ratio
    total = np.sqrt(mu**2 + lam**2)
    mass_flow = (mu**2 + lam * (lam + mean_induced)) / total
    chi = wake_skew(mu, lam, mean_induced)
    coupling = 15.0 * np.pi / 64.0 * np.tan(chi / 2.0)
    gain = np.zeros(np.shape(total) + (3, 3), dtype=np.result_type(total, float))
    gain[..., 0, 0] = 0.5 / total
    gain[..., 0, 2] = coupling / mass_flow
    gain[..., 2, 0] = coupling / total
    gain[..., 1, 1] = 4.0 / ((1.0 + np.cos(chi)) * mass_flow)
    gain[..., 2, 2] = 4.0 * np.cos(chi) / ((1.0 + np.cos(chi)) * mass_flow)
    return gain


def pitt_peters_residuals(states, loading, advance_ratio, inflow_ratio):
    """The steady Pitt-Peters balance ``states = L loading`` (``pitt_peters_gain``) with each row
    multiplied through by its mass-flow parameter, 2 V_T for the mean and V for the moments:

        R_0 = 2 V_T lambda_0 - CT - 2 Lhat13 (V_T/V) C_pitch
        R_s = V lambda_s - Lhat22 C_roll
        R_c = V lambda_c - Lhat31 (V/V_T) CT - Lhat33 C_pitch,

    with ``V = V_T + lambda_0 lambda/V_T``. The roots are those of the gain form wherever the
    mass-flow parameters are positive, and the rows stay finite with finite slopes at zero thrust
    in hover, where both vanish (the gain form's entries 1/V_T and 1/V are unbounded there; with
    the mean row's ``2 lambda_0 |lambda_0| - CT`` as in ``momentum_residual``). The skew
    couplings Lhat13, Lhat31 vanish with the skew; with no flow through or along the disk at all
    (``V_T = 0``) there is none, and their ratios of mass-flow parameters are not formed."""
    mu, lam = advance_ratio, inflow_ratio
    lam0, lam_s, lam_c = states
    ct, c_roll, c_pitch = loading
    total = np.sqrt(mu**2 + lam**2)
    chi = wake_skew(mu, lam, lam0)
    cos_chi = np.cos(chi)
    # lambda/V_T = +-cos(chi) (the sign of the skew's mirror image): finite where V_T = 0
    direction = -cos_chi if np.real(lam0) < 0.0 else cos_chi
    mass_flow = total + lam0 * direction
    coupling = 15.0 * np.pi / 64.0 * np.tan(chi / 2.0)
    if np.real(total) > 0.0:
        coupling_0, coupling_c = coupling * total / mass_flow, coupling * mass_flow / total
    else:
        coupling_0 = coupling_c = 0.0 * coupling
    return (2.0 * total * lam0 - ct - 2.0 * coupling_0 * c_pitch,
            mass_flow * lam_s - 4.0 / (1.0 + cos_chi) * c_roll,
            mass_flow * lam_c - coupling_c * ct - 4.0 * cos_chi / (1.0 + cos_chi) * c_pitch)
