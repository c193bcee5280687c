"""Classical rigid-blade trim of an articulated rotor with uniform inflow: the starting point of
the coupled Newton trim.

Linear lift (slope ``a``), no hinge offset, flap frequency 1/rev, linear twist ``theta_tw``,
uniform inflow ``lambda`` and first-harmonic flapping (Johnson, Helicopter Theory, 1980,
sections 5.3-5.5, with theta_1s multiplying sin psi):

    CT/(sigma a) = 1/2 [theta_0 (1/3 + mu^2/2) + theta_tw (1 + mu^2)/4 + mu theta_1s/2 - lambda/2]
    beta_0  = gamma [theta_0 (1 + mu^2)/8 + theta_tw (1/10 + mu^2/12) + mu theta_1s/6 - lambda/6]
    beta_1c = -[8/3 mu theta_0 + 2 mu theta_tw + (1 + 3/2 mu^2) theta_1s - 2 mu lambda]/(1 - mu^2/2)
    beta_1s = theta_1c - 4/3 mu beta_0/(1 + mu^2/2)
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq


TYPICAL_LOCK_NUMBER = 8.0      # the guess's Lock number when the rotor's cannot be computed


def lock_number(rotor, density) -> float:
    """The rotor's Lock number at ``density`` (kg/m^3), or :data:`TYPICAL_LOCK_NUMBER` when its
    definition lacks what it needs (a chord, an airfoil's lift slope, the blade's inertia): the
    classical guess only needs its order of magnitude."""
    try:
        return float(rotor.computed_lock_number(density))
    except (TypeError, AttributeError, ValueError):
        return TYPICAL_LOCK_NUMBER


def thrust_and_flapping(theta_0, theta_1c, theta_1s, theta_tw, inflow, mu, lock_number, lift_slope, solidity):
    """CT and (beta_0, beta_1c, beta_1s) of the classical equations of the module docstring."""
    ct = solidity * lift_slope / 2.0 * (theta_0 * (1 / 3 + mu**2 / 2) + theta_tw * (1 + mu**2) / 4
                                        + mu * theta_1s / 2 - inflow / 2)
    beta_0 = lock_number * (theta_0 * (1 + mu**2) / 8 + theta_tw * (0.1 + mu**2 / 12) + mu * theta_1s / 6
                            - inflow / 6)
    beta_1c = -(8 / 3 * mu * theta_0 + 2 * mu * theta_tw + (1 + 1.5 * mu**2) * theta_1s - 2 * mu * inflow) \
        / (1 - mu**2 / 2)
    beta_1s = theta_1c - 4 / 3 * mu * beta_0 / (1 + mu**2 / 2)
    return ct, np.array([beta_0, beta_1c, beta_1s])


def axial_thrust_integrals(inflow):
    """The hover integrals of the thrust, ``int r^2 dr = 1/3``, ``int r^3 dr = 1/4`` (twist) and
    ``int (lambda/r) r^2 dr = lambda/2``, with the exact inflow angle ``atan(lambda/r)`` and the
    weight ``U^2 cos(phi) = r sqrt(r^2 + lambda^2)`` of the axial lift: equal to the classical
    values at small ``lambda``, right for a proprotor in cruise (``lambda`` above 1)."""
    r, w = np.polynomial.legendre.leggauss(48)
    r, w = 0.5 * (r + 1.0), 0.5 * w
    weight = r * np.sqrt(r**2 + inflow**2)
    return (float(np.sum(w * weight)), float(np.sum(w * weight * r)),
            float(np.sum(w * weight * np.arctan2(inflow, r))))


def trim_guess(ct_sigma, mu, normal_flow_ratio, theta_tw, lock_number, lift_slope, solidity):
    """Collective, cyclics (cos, sin), mean induced inflow for CT/sigma with zero first-harmonic
    flapping: the momentum inflow ``lambda_i = CT/(2 sqrt(mu^2 + lambda^2))`` by fixed-point
    iteration, then the 2 x 2 linear system in theta_0 and theta_1s."""
    ct = ct_sigma * solidity
    induced = np.sqrt(max(ct, 1e-6) / 2.0)
    for _ in range(50):
        total = normal_flow_ratio + induced
        induced = 0.5 * induced + 0.5 * ct / (2.0 * np.sqrt(mu**2 + total**2))
    inflow = normal_flow_ratio + induced
    # thrust row and beta_1c = 0 row in (theta_0, theta_1s); the axisymmetric part of the thrust
    # with the inflow angles and velocities of large axial flow (axial_thrust_integrals)
    pitch_weight, twist_weight, inflow_term = axial_thrust_integrals(inflow)
    A = np.array([[solidity * lift_slope / 2 * (pitch_weight + mu**2 / 2), solidity * lift_slope / 2 * mu / 2],
                  [8 / 3 * mu, 1 + 1.5 * mu**2]])
    b = np.array([ct - solidity * lift_slope / 2 * (theta_tw * (twist_weight + mu**2 / 4) - inflow_term),
                  -2 * mu * theta_tw + 2 * mu * inflow])
    theta_0, theta_1s = np.linalg.solve(A, b)
    theta_1c = _lateral_cyclic(theta_0, theta_1s, theta_tw, inflow, mu, lock_number)
    return {"collective": theta_0, "cyclic_cos": theta_1c, "cyclic_sin": theta_1s, "inflow_0": induced}


def _lateral_cyclic(theta_0, theta_1s, theta_tw, inflow, mu, lock_number):
    """theta_1c for beta_1s = 0: the coning beta_0 of ``thrust_and_flapping`` times 4/3 mu/(1 + mu^2/2)."""
    beta_0 = lock_number * (theta_0 * (1 + mu**2) / 8 + theta_tw * (0.1 + mu**2 / 12) + mu * theta_1s / 6 - inflow / 6)
    return 4 / 3 * mu * beta_0 / (1 + mu**2 / 2)


def collective_guess(theta_0, mu, normal_flow_ratio, theta_tw, lock_number, lift_slope, solidity):
    """Cyclics (cos, sin), mean induced inflow and CT of a rotor at the fixed collective
    ``theta_0`` (rad at r = 0) with zero first-harmonic flapping: the thrust and flapping rows of
    ``trim_guess`` with theta_0 given, and the momentum inflow as the root of the regular form
    ``2 lambda_i sqrt(mu^2 + lambda^2) = CT`` (``inflow.momentum_residual``), which is zero at zero
    thrust and negative (upward) for a negative thrust. The root is bracketed in
    ``[-1, 1]``: the momentum term grows as lambda_i |lambda_i| and the blade-element thrust is
    bounded."""
    def theta_1s(inflow):
        return (-2 * mu * theta_tw + 2 * mu * inflow - 8 / 3 * mu * theta_0) / (1 + 1.5 * mu**2)

    def thrust(inflow):
        pitch_weight, twist_weight, inflow_term = axial_thrust_integrals(inflow)
        return solidity * lift_slope / 2 * (theta_0 * (pitch_weight + mu**2 / 2) + mu * theta_1s(inflow) / 2
                                            + theta_tw * (twist_weight + mu**2 / 4) - inflow_term)

    def miss(induced):
        inflow = normal_flow_ratio + induced
        return 2.0 * induced * np.sqrt(mu**2 + inflow**2) - thrust(inflow)

    induced = brentq(miss, -1.0, 1.0, xtol=1e-15, rtol=1e-12)
    inflow = normal_flow_ratio + induced
    sine = theta_1s(inflow)
    return {"cyclic_cos": _lateral_cyclic(theta_0, sine, theta_tw, inflow, mu, lock_number), "cyclic_sin": sine,
            "inflow_0": induced, "CT": thrust(inflow)}


def autorotation_guess(collective, mu, theta_tw, lift_slope, solidity, profile_drag):
    """Shaft angle (positive aft, rad) and mean induced inflow of a rotor autorotating at
    ``collective`` (rad at r = 0), from the energy balance ``CT lambda + CP_0 = 0`` with the
    profile power ``CP_0 = sigma cd_0 (1 + 3 mu^2)/8``, momentum inflow and the classical thrust
    at zero cyclic flapping (Johnson, Helicopter Theory, section 5.6). Fixed-point iteration; the
    positive-lift branch."""
    cp0 = solidity * profile_drag * (1.0 + 3.0 * mu**2) / 8.0
    inflow = -0.01
    for _ in range(100):
        thrust_part = theta_tw * (1 + mu**2) / 4 - inflow / 2
        # theta_1s from beta_1c = 0, folded into the thrust (module docstring)
        theta_1s = -(8 / 3 * mu * collective + 2 * mu * theta_tw - 2 * mu * inflow) / (1 + 1.5 * mu**2)
        ct = solidity * lift_slope / 2 * (collective * (1 / 3 + mu**2 / 2) + mu * theta_1s / 2 + thrust_part)
        ct = max(ct, 1e-5)
        inflow = 0.5 * inflow + 0.5 * (-cp0 / ct)
    induced = ct / (2.0 * np.sqrt(mu**2 + inflow**2))
    normal_flow = inflow - induced                    # = -V sin(alpha_s)/(Omega R)
    return {"shaft_angle": float(np.arctan2(-normal_flow, mu)), "inflow_0": float(induced), "CT": float(ct),
            "cyclic_sin": float(theta_1s)}
