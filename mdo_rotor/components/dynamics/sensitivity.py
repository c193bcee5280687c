"""Derivatives of blade modes with respect to element properties and rotor speed.

For ``K phi = lambda M phi`` with mass-normalized ``phi`` (``phi^T M phi = 1``) and a distinct
eigenvalue (Fox & Kapoor, AIAA J. 6(12), 1968):

    d lambda = phi^T (dK - lambda dM) phi

and the shape derivative by Nelson's method (AIAA J. 14(9), 1976): solve
``(K - lambda M) v = -(dK - lambda dM - d lambda M) phi`` with the component of ``v`` where
``|phi|`` peaks held at zero, then ``d phi = v + c phi`` with
``c = -phi^T dM phi / 2 - phi^T M v``.

The matrix derivatives ``dK``, ``dM`` come from complex steps of the element matrices (they are
polynomials in the properties; no eigen-solve is differentiated by complex step). Element
properties other than mass enter only their own element, so one complex evaluation per property
gives that property's derivative for every element; an element's mass also loads the
centrifugal tension inboard and is stepped element by element. The element's pitch (built-in
twist plus collective, ``Mesh.theta``) is local too and is differentiated the same way.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import scipy.linalg

from . import beam_fe
from .beam_fe import DOF_PER_NODE, PROPERTY_NAMES

STEP = 1e-30
LOCAL_PROPERTIES = tuple(name for name in PROPERTY_NAMES if name != "mass_per_length")


def element_matrix_derivatives(mesh, properties: dict, rotor_speed, twist: bool = False):
    """Derivatives of the element matrices (with ``twist``, also with respect to each element's
    pitch ``mesh.theta``, under the key ``"twist"``).

    Returns
    -------
    local : dict
        property -> (dKe, dMe), each (elements, 10, 10): the derivative of element e's matrices
        with respect to element e's own value of the property.
    mass : tuple
        (dKe, dMe) of shape (elements_perturbed, elements, 10, 10): every element's matrices with
        respect to each element's mass per length.
    speed : ndarray
        dKe/dOmega, (elements, 10, 10).
    """
    base = {name: np.asarray(value, dtype=complex) for name, value in properties.items()}
    local = {}
    for name in LOCAL_PROPERTIES:
        Ke, Me = beam_fe.element_matrices(mesh, {**base, name: base[name] + 1j * STEP}, rotor_speed)
        local[name] = (Ke.imag / STEP, Me.imag / STEP)
    if twist:
        pitched = replace(mesh, theta=np.asarray(mesh.theta, dtype=complex) + 1j * STEP)
        Ke, Me = beam_fe.element_matrices(pitched, base, rotor_speed)
        local["twist"] = (Ke.imag / STEP, Me.imag / STEP)
    n = mesh.num_elements
    dK_mass, dM_mass = [], []
    for e in range(n):
        mass = base["mass_per_length"].copy()
        mass[e] += 1j * STEP
        Ke, Me = beam_fe.element_matrices(mesh, {**base, "mass_per_length": mass}, rotor_speed)
        dK_mass.append(Ke.imag / STEP)
        dM_mass.append(Me.imag / STEP)
    Ke, _ = beam_fe.element_matrices(mesh, base, rotor_speed + 1j * STEP)
    return local, (np.array(dK_mass), np.array(dM_mass)), Ke.imag / STEP


def _element_slices(shapes, num_elements):
    """Element DOF vectors of each mode: (modes, elements, 10)."""
    index = np.arange(num_elements)[:, None] * DOF_PER_NODE + np.arange(2 * DOF_PER_NODE)[None, :]
    return shapes.T[:, index]


def eigenvalue_derivatives(mesh, derivatives, eigenvalues, shapes):
    """d(omega^2)/d(property of element e) and d(omega^2)/d(Omega), given the
    :func:`element_matrix_derivatives` of the blade.

    Returns
    -------
    dict
        property -> (modes, elements); ``"rotor_speed"`` -> (modes,).
    """
    local, (dK_mass, dM_mass), dK_speed = derivatives
    phi = _element_slices(shapes, mesh.num_elements)
    lam = eigenvalues[:, None, None, None]

    def quadratic(dK, dM):  # phi_e^T (dK_e - lambda dM_e) phi_e per mode and element
        return np.einsum("mei,meij,mej->me", phi, dK[None] - lam * dM[None], phi)

    out = {name: quadratic(*value) for name, value in local.items()}
    # Mass of element p: sum over the elements j whose matrices it changes.
    out["mass_per_length"] = np.einsum("mji,pjik,mjk->mp", phi, dK_mass, phi) \
        - eigenvalues[:, None] * np.einsum("mji,pjik,mjk->mp", phi, dM_mass, phi)
    out["rotor_speed"] = np.einsum("mei,eij,mej->m", phi, dK_speed, phi)
    return out


def scatter(mesh, element_vectors):
    """Assemble element vectors (..., elements, 10) into global vectors (..., n_dof)."""
    n_dof = DOF_PER_NODE * (mesh.num_elements + 1)
    out = np.zeros(element_vectors.shape[:-2] + (n_dof,))
    for e in range(mesh.num_elements):
        out[..., DOF_PER_NODE * e: DOF_PER_NODE * (e + 2)] += element_vectors[..., e, :]
    return out


def shape_derivatives(mesh, derivatives, condition, K, M, eigenvalues, shapes, d_eigen):
    """Nelson's method for every mode and parameter.

    Parameters
    ----------
    derivatives : tuple
        :func:`element_matrix_derivatives` of the blade.
    K, M : ndarray
        Global matrices (with the root springs added by the caller through ``condition``).
    d_eigen : dict
        Output of :func:`eigenvalue_derivatives`.

    Returns
    -------
    dict
        property -> (modes, n_dof, elements); ``"rotor_speed"`` -> (modes, n_dof).
    """
    local, (dK_mass, dM_mass), dK_speed = derivatives
    Kr, Mr, free = beam_fe.apply_root(K, M, condition)
    phi = _element_slices(shapes, mesh.num_elements)            # (m, e, 10)
    n_modes, n_dof = shapes.shape[1], shapes.shape[0]
    results = {name: np.zeros((n_modes, n_dof, mesh.num_elements)) for name in (*local, "mass_per_length")}
    results["rotor_speed"] = np.zeros((n_modes, n_dof))

    for k in range(n_modes):
        lam, mode = eigenvalues[k], shapes[:, k]
        # Right-hand sides -(dK - lam dM) phi as global vectors, one column per parameter.
        columns, names = [], []
        dM_phi_terms = []
        for name, (dK, dM) in local.items():
            rhs = -np.einsum("eij,ej->ei", dK - lam * dM, phi[k])            # (e, 10)
            global_rhs = np.stack([scatter(mesh, _only(rhs, e)) for e in range(mesh.num_elements)], axis=-1)
            columns.append(global_rhs + np.outer(M @ mode, d_eigen[name][k]))
            dM_phi_terms.append(np.einsum("ej,eij,ei->e", phi[k], dM, phi[k]))
            names.append(name)
        mass_rhs = -np.einsum("pjik,jk->pji", dK_mass - lam * dM_mass, phi[k])   # (p, e, 10)
        columns.append(scatter(mesh, mass_rhs).T + np.outer(M @ mode, d_eigen["mass_per_length"][k]))
        dM_phi_terms.append(np.einsum("ji,pjik,jk->p", phi[k], dM_mass, phi[k]))
        names.append("mass_per_length")
        speed_rhs = scatter(mesh, -np.einsum("eij,ej->ei", dK_speed, phi[k]))[:, None] \
            + (M @ mode)[:, None] * d_eigen["rotor_speed"][k]
        columns.append(speed_rhs)
        dM_phi_terms.append(np.zeros(1))
        names.append("rotor_speed")

        rhs = np.concatenate(columns, axis=1)[free]
        pivot = int(np.argmax(np.abs(mode[free])))
        A = Kr - lam * Mr
        A[pivot, :], A[:, pivot], A[pivot, pivot] = 0.0, 0.0, 1.0
        rhs[pivot, :] = 0.0
        v = scipy.linalg.solve(A, rhs, assume_a="sym")
        dM_phi = np.concatenate(dM_phi_terms)
        c = -0.5 * dM_phi - (mode[free] @ Mr) @ v
        derivative = np.zeros((n_dof, rhs.shape[1]))
        derivative[free] = v + np.outer(mode[free], c)
        start = 0
        for name, block in zip(names, columns):
            width = block.shape[1]
            if name == "rotor_speed":
                results[name][k] = derivative[:, start]
            else:
                results[name][k] = derivative[:, start:start + width]
            start += width
    return results


def _only(vectors, e):
    """Element vectors with every element but e zeroed."""
    out = np.zeros_like(vectors)
    out[e] = vectors[e]
    return out
