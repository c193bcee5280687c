"""The blade's modal equations of motion in numpy: the kernels behind
:class:`~mdo_rotor.components.dynamics.blade_response_comp.BladeResponseComp`.

In the azimuth ``psi`` (``' = d/dpsi``, time ``t = psi/Omega``) each mode ``k`` of the rotating
blade in vacuum obeys (docs/theory/response.md)

    q_k'' + (C q')_k / Omega + (omega_k/Omega)^2 q_k - 2 sum_ln q_l q_n' B_lnk
          - 2 sin(beta_p) (P q')_k + sin(beta_p) cos(beta_p) p_k = Q_k / Omega^2

with ``C`` the modal damping, ``B`` the Coriolis coefficients, ``P`` and ``p`` the precone's
coupling and load, ``Q_k`` the generalized airload. At the collocation azimuths ``q' = D q`` and
``q'' = D^2 q`` (``D`` the spectral derivative matrix).
"""

from __future__ import annotations

import numpy as np


def modal_residual(coordinates, Q, frequencies_per_rev, modal_damping, coriolis, precone_coupling, precone_load,
                   omega: float, precone: float) -> np.ndarray:
    """The residual of the modal equations at the collocation azimuths, (n_az, n_m):
    ``coordinates`` = (q, q', q'') stacked, ``Q`` the generalized airloads (N*m per unit q)."""
    q, q1, q2 = coordinates
    return (q2 + q1 @ modal_damping.T / omega + frequencies_per_rev ** 2 * q
            - Q / omega**2 - 2.0 * np.einsum("il,in,lnk->ik", q, q1, coriolis)
            - 2.0 * np.sin(precone) * q1 @ precone_coupling.T
            + np.sin(precone) * np.cos(precone) * precone_load)


def modal_jacobian(D, D2, coordinates, d_coord, frequencies_per_rev, modal_damping, coriolis, precone_coupling,
                   omega: float, precone: float) -> np.ndarray:
    """d(residual)/dq of :func:`modal_residual`, (n_az n_m, n_az n_m), with ``d_coord[o]``
    (n_az, n_m, n_m) the derivatives of ``Q`` with respect to the o-th derivative of ``q`` at
    the same azimuth."""
    q, q1 = coordinates[0], coordinates[1]
    n_az, n_m = q.shape
    eye_m, eye_az = np.eye(n_m), np.eye(n_az)
    J = (np.einsum("ab,kl->akbl", D2, eye_m)
         + np.einsum("ab,kl->akbl", D, modal_damping) / omega
         + np.einsum("ab,kl->akbl", eye_az, np.diag(frequencies_per_rev ** 2)))
    J -= (np.einsum("ab,akl->akbl", eye_az, d_coord[0]) + np.einsum("ab,akl->akbl", D, d_coord[1])
          + np.einsum("ab,akl->akbl", D2, d_coord[2])) / omega**2
    diagonal = np.einsum("an,Lnk->akL", q1, coriolis)
    J[np.arange(n_az), :, np.arange(n_az), :] -= 2.0 * diagonal
    J -= 2.0 * np.einsum("ab,akL->akbL", D, np.einsum("al,lLk->akL", q, coriolis))
    J -= 2.0 * np.sin(precone) * np.einsum("ab,kl->akbl", D, precone_coupling)
    size = n_az * n_m
    return J.reshape(size, size)


def perturbation_matrices(coordinates, d_coord, frequencies_per_rev, modal_damping, coriolis, precone_coupling,
                          omega: float, precone: float):
    """Stiffness ``K``, damping ``C`` and mass ``M`` (n_az, n_m, n_m) of the modal equations
    linearized about the periodic response at each azimuth: ``M dq'' + C dq' + K dq = 0`` (the
    airload's dependence on the perturbations included through ``d_coord``)."""
    q, q1 = coordinates[0], coordinates[1]
    n_m = q.shape[1]
    K = np.diag(frequencies_per_rev ** 2)[None] - d_coord[0] / omega**2 - 2.0 * np.einsum("in,lnk->ikl", q1, coriolis)
    C = modal_damping[None] / omega - d_coord[1] / omega**2 - 2.0 * np.einsum("im,mlk->ikl", q, coriolis) \
        - 2.0 * np.sin(precone) * precone_coupling[None]
    M = np.eye(n_m)[None] - d_coord[2] / omega**2
    return K, C, M
