"""Natural modes of a rotating blade in vacuum, their classification and the rigid-blade limit."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..structures.blade_properties import blade_properties
from ..structures.swept_sections import about_pitch_axis, element_offsets
from . import beam_fe
from .beam_fe import DOF_PER_NODE, PHI, V, VP, W, WP

MODE_TYPES = ("flap", "lag", "torsion")
_GROUPS = {"flap": (W, WP), "lag": (V, VP), "torsion": (PHI,)}


@dataclass(frozen=True)
class Modes:
    """Modes of one blade at one rotor speed.

    Attributes
    ----------
    frequencies : ndarray, shape (n,)
        Natural frequencies (rad/s), ascending.
    shapes : ndarray, shape (n_dof, n)
        Mass-normalized shapes on every DOF of the mesh (zeros on the fixed root DOFs):
        ``shapes.T M shapes = I`` and ``shapes.T K shapes = diag(frequencies**2)``.
    fractions : ndarray, shape (n, 3)
        Share of each mode's kinetic energy in flap, lag and torsion DOFs.
    types : tuple of str
        Dominant motion of each mode: ``flap``, ``lag`` or ``torsion``.
    rotor_speed : float
    """

    frequencies: np.ndarray
    shapes: np.ndarray
    fractions: np.ndarray
    types: tuple
    rotor_speed: float

    @property
    def per_rev(self):
        return self.frequencies / self.rotor_speed

    def nodal(self, quantity: str):
        """Shapes of one quantity (``w``, ``w'``, ``v``, ``v'``, ``phi``) at the nodes, (nodes, n)."""
        index = {"w": W, "w'": WP, "v": V, "v'": VP, "phi": PHI}[quantity]
        return self.shapes[index::DOF_PER_NODE]


def solve(K, M, condition, num_modes: int | None = None):
    """Eigenpairs of the restrained system: (omega^2 (n,), full-DOF mass-normalized shapes, free DOFs)."""
    Kr, Mr, free = beam_fe.apply_root(K, M, condition)
    count = Kr.shape[0] if num_modes is None else min(num_modes, Kr.shape[0])
    # Jacobi scaling: slopes and twist have masses many orders below the deflections', which
    # makes M badly conditioned; D M D with D = diag(M)^-1/2 has a unit diagonal and the same
    # eigenvalues, and its eigenvectors scale back by D.
    scale = 1.0 / np.sqrt(np.diag(Mr))
    eigenvalues, vectors = scipy.linalg.eigh(Kr * np.outer(scale, scale), Mr * np.outer(scale, scale),
                                             subset_by_index=[0, count - 1])
    shapes = np.zeros((K.shape[0], count))
    shapes[free] = vectors * scale[:, None]         # eigh normalizes to vectors.T Mr vectors = I
    return eigenvalues, shapes, free


def classify(shapes, M):
    """Kinetic-energy shares (modes, 3) of flap, lag and torsion DOFs and the dominant type."""
    fractions = np.zeros((shapes.shape[1], 3))
    for j, name in enumerate(MODE_TYPES):
        mask = np.zeros(M.shape[0], dtype=bool)
        for dof in _GROUPS[name]:
            mask[dof::DOF_PER_NODE] = True
        part = np.where(mask[:, None], shapes, 0.0)
        fractions[:, j] = np.einsum("im,ij,jm->m", part, M, part)
    fractions /= fractions.sum(axis=1, keepdims=True)
    return fractions, tuple(MODE_TYPES[i] for i in np.argmax(fractions, axis=1))


def blade_modes(mesh, properties, rotor_speed, condition, num_modes: int | None = None) -> Modes:
    """Modes of a meshed blade with element ``properties`` at ``rotor_speed`` (rad/s)."""
    K, M = beam_fe.assemble(mesh, properties, rotor_speed)
    eigenvalues, shapes, free = solve(K, M, condition, num_modes)
    # Round-off in omega^2 scales with the largest eigenvalue of the (Jacobi-scaled) system, of
    # the order of max K_ii / M_ii: a free hinge at rest gives -1e-16 of it, a real negative
    # stiffness far more.
    spectrum = np.max(np.diag(K)[free] / np.diag(M)[free])
    if np.any(eigenvalues < -1e-12 * spectrum):
        raise ValueError("the blade has a negative stiffness mode (unstable in vacuum): check the "
                         "root springs and stiffness data")
    fractions, types = classify(shapes, M)
    return Modes(np.sqrt(np.clip(eigenvalues, 0.0, None)), shapes, fractions, types, float(rotor_speed))


def element_properties(rotor, mesh) -> dict:
    """Blade properties of a rotor spec at the element midpoints, as the FE model needs them:
    a swept blade's offsets and polar inertia about the pitch axis (``swept_sections``)."""
    x = mesh.midpoints / rotor.radius
    props = blade_properties(rotor, x)
    if props["EI_flap"] is None:
        raise ValueError(f"rotor '{rotor.name}' has a rigid blade; use rigid_blade_frequencies")
    values = {name: np.zeros_like(x) if props[name] is None and name.endswith("offset") else props[name]
              for name in beam_fe.PROPERTY_NAMES}
    if values["polar_inertia_per_length"] is None:
        raise ValueError(f"rotor '{rotor.name}' gives no polar inertia, which torsion needs")
    values.update(about_pitch_axis(values, element_offsets(rotor, x)))
    return values


def rotor_modes(rotor, rotor_speed: float | None = None, num_elements: int = 20, num_modes: int = 10,
                collective: float = 0.0, family: str = "cyclic") -> Modes:
    """Modes of a rotor spec's elastic blade (structural root to tip) at ``rotor_speed`` (rad/s;
    the rotor's own speed when None), pitched to ``collective`` (rad) over its built-in twist."""
    rotor_speed = rotor.rotor_speed if rotor_speed is None else rotor_speed
    mesh = beam_fe.uniform_mesh(rotor.structural_root, rotor.radius, num_elements,
                                lambda r: rotor.twist(r / rotor.radius), collective)
    condition = beam_fe.root_condition(rotor.hub, family)
    return blade_modes(mesh, element_properties(rotor, mesh), rotor_speed, condition, num_modes)


def rigid_blade_frequencies(rotor, rotor_speed: float | None = None) -> dict:
    """Flap and lag frequencies (rad/s) of a rigid blade about hinges at the structural root e.

    omega_flap^2 = Omega^2 (1 + e S/I) + K_flap/I and omega_lag^2 = Omega^2 e S/I + K_lag/I (so
    nu^2 = omega^2/Omega^2 = 1 + e S/I + K_flap/(I Omega^2), ... and at rest omega^2 = K/I), with the
    blade's first and second mass moments about the hinge S = int m (r - e) dr and
    I = int m (r - e)^2 dr (Johnson, Rotorcraft Aeromechanics, 2013, sections 16.3-16.4). A
    hingeless rigid blade has neither motion (infinite frequencies).
    """
    rotor_speed = rotor.rotor_speed if rotor_speed is None else rotor_speed
    e = rotor.structural_root
    if rotor.hub.type == "hingeless":
        return {"flap": np.inf, "lag": np.inf}
    r = np.linspace(e, rotor.radius, 4001)
    m = rotor.blade.mass_per_length(r / rotor.radius)
    first, second = np.trapezoid(m * (r - e), r), np.trapezoid(m * (r - e) ** 2, r)
    flap2 = rotor_speed**2 * (1.0 + e * first / second) + rotor.hub.flap_spring / second
    lag2 = rotor_speed**2 * e * first / second + rotor.hub.lag_spring / second
    if rotor.hub.type in ("teetering", "gimballed"):
        lag2 = np.inf
    return {"flap": np.sqrt(flap2), "lag": np.sqrt(lag2)}
