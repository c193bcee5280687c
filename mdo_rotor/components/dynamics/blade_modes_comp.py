"""Rotating blade modes in vacuum as an OpenMDAO component with analytic eigen-derivatives."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import openmdao.api as om
from scipy.optimize import linear_sum_assignment

from ...specs import RotorSpec
from ...utils.stationwise import linear_interpolation_matrix
from . import beam_fe, modes, sensitivity
from .beam_fe import DOF_PER_NODE, PHI, PROPERTY_NAMES, V, W

PROPERTY_UNITS = {
    "EI_flap": ("N*m**2", "flapwise bending stiffness"),
    "EI_lag": ("N*m**2", "lagwise bending stiffness"),
    "GJ": ("N*m**2", "torsional stiffness"),
    "mass_per_length": ("kg/m", "mass per unit span"),
    "polar_inertia_per_length": ("kg*m**2/m", "polar mass moment of inertia about the elastic axis"),
    "cg_offset": ("m", "centre of gravity forward of the elastic axis"),
    "tension_center_offset": ("m", "tension centre forward of the elastic axis"),
}
_SIGN_DOF = {"flap": W, "lag": V, "torsion": PHI}


class BladeModesComp(om.ExplicitComponent):
    """Natural frequencies and mass-normalized mode shapes of a rotating elastic blade.

    The blade of ``rotor`` (its radius, structural root, hub and twist) is meshed with
    ``num_elements`` equal elements (see ``beam_fe``); the element properties and the rotor
    speed are inputs. With ``mode_counts`` (e.g. ``{"flap": 4, "lag": 4, "torsion": 2}``) the
    outputs hold the lowest modes of each type, in that order, so a mode keeps its place when
    frequencies cross; otherwise the ``num_modes`` lowest modes. Each shape's sign makes its
    dominant tip deflection positive.

    With ``track_modes`` each output follows one mode of the reference blade (the rotor file's
    properties at its own speed, selected as above) by shape correlation: the modal assurance
    criterion ``MAC_kj = (phi_k^T M psi_j)^2 / ((phi_k^T M phi_k)(psi_j^T M psi_j))`` (``M`` the
    reference mass matrix) between the reference shapes ``phi_k`` and the ``3 num_modes`` lowest
    current shapes ``psi_j``, assigned one to one for the largest total correlation, so that
    "the second flap mode" stays the same mode when frequencies cross or a coupled mode's
    dominant motion changes; each shape's sign then follows its reference shape, and
    ``mode_types`` (and the ``mode_correlation`` output, the MAC of each assignment) report the
    reference's types.

    With ``twist_stations`` (r/R) the built-in twist is the input ``twist`` (rad) at those
    stations, piecewise linear between them and extrapolated linearly to the structural root and
    the tip (the aerodynamic stations of the trimmed rotor, so one twist feeds the airloads and
    the beam); otherwise the rotor file's twist at the element midpoints, fixed.

    Partials are analytic: eigenvalue derivatives ``d(w^2) = phi^T (dK - w^2 dM) phi`` and
    Nelson's eigenvector derivatives, with the property derivatives of K and M by complex step
    of the element matrices (``sensitivity``). Check them with finite differences: an eigensolver
    cannot be complex-stepped.
    """

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor: geometry, hub, twist")
        self.options.declare("num_elements", types=int, default=20, lower=1, desc="beam finite elements")
        self.options.declare("num_modes", types=int, default=10, lower=1, desc="modes (without mode_counts)")
        self.options.declare("mode_counts", types=dict, default=None, allow_none=True,
                             desc="number of flap, lag and torsion modes to output, in that order")
        self.options.declare("collective", types=float, default=0.0, desc="pitch over the built-in twist (rad)")
        self.options.declare("family", default="cyclic", values=("cyclic", "collective"),
                             desc="mode family of a teetering or gimballed hub")
        self.options.declare("discrete_types", types=bool, default=True,
                             desc="mode_types as a discrete output (off inside a Newton-solved group)")
        self.options.declare("twist_stations", types=np.ndarray, default=None, allow_none=True,
                             desc="r/R of the twist input (None: the rotor file's twist, no input)")
        self.options.declare("track_modes", types=bool, default=False,
                             desc="follow the reference blade's modes by shape correlation (MAC)")

    def setup(self):
        rotor, n = self.options["rotor"], self.options["num_elements"]
        self.mesh = beam_fe.uniform_mesh(rotor.structural_root, rotor.radius, n,
                                         lambda r: rotor.twist(r / rotor.radius), self.options["collective"])
        self.condition = beam_fe.root_condition(rotor.hub, self.options["family"])
        counts = self.options["mode_counts"]
        self.num_modes = sum(counts.values()) if counts else self.options["num_modes"]
        free = DOF_PER_NODE * (n + 1) - len(self.condition.fixed)
        if self.num_modes > free:
            raise ValueError(f"{self.num_modes} modes asked of a blade of {n} elements, which has {free} "
                             "degrees of freedom; raise the number of elements or ask fewer modes")
        self.num_dof = DOF_PER_NODE * (n + 1)
        for name in PROPERTY_NAMES:
            units, desc = PROPERTY_UNITS[name]
            self.add_input(name, val=np.ones(n), units=units, desc=f"{desc} at the element midpoints")
        self.add_input("rotor_speed", val=rotor.rotor_speed, units="rad/s", desc="rotor speed")
        stations = self.options["twist_stations"]
        self.twist_map = None
        if stations is not None:
            self.twist_map = linear_interpolation_matrix(stations, self.mesh.midpoints / rotor.radius)
            self.add_input("twist", val=np.asarray(rotor.twist(stations), dtype=float) * np.ones(len(stations)),
                           units="rad", desc="built-in twist at the twist stations")
        self.add_output("frequencies", val=np.ones(self.num_modes), units="rad/s", desc="natural frequencies")
        self.add_output("frequencies_per_rev", val=np.ones(self.num_modes), desc="natural frequencies over rotor speed")
        self.add_output("mode_shapes", val=np.zeros((self.num_modes, self.num_dof)),
                        desc="mass-normalized shapes on the DOFs [w, w', v, v', phi] of each node")
        self.mode_types = ("flap",) * self.num_modes
        self.reference = None
        if self.options["track_modes"]:
            self.reference = self._reference_modes()
            self.mode_types = self.reference[2]
            self.add_output("mode_correlation", val=np.ones(self.num_modes),
                            desc="MAC of each output mode with its reference mode")
        if self.options["discrete_types"]:
            self.add_discrete_output("mode_types", val=self.mode_types, desc="dominant motion of each mode")

    def setup_partials(self):
        wrt = list(PROPERTY_NAMES) + ["rotor_speed"] + (["twist"] if self.twist_map is not None else [])
        for of in ("frequencies", "frequencies_per_rev", "mode_shapes"):
            self.declare_partials(of, wrt)
        if self.reference is not None:
            self.declare_partials("mode_correlation", wrt)

    def _mesh(self, inputs):
        """The mesh with the element pitch of the twist input (when there is one)."""
        if self.twist_map is None:
            return self.mesh
        return replace(self.mesh, theta=self.twist_map @ inputs["twist"] + self.options["collective"])

    def _reference_modes(self):
        """Shapes (dof, modes), mass matrix and types of the rotor file's blade at its speed (a
        swept blade's sections about the pitch axis, as the analyses place them)."""
        from ..structures.blade_properties_comp import file_element_properties
        from ..structures.swept_sections import about_pitch_axis, element_offsets

        rotor = self.options["rotor"]
        reference = file_element_properties(rotor, self.options["num_elements"], PROPERTY_NAMES)
        reference.update(about_pitch_axis(reference, element_offsets(rotor, self.mesh.midpoints / rotor.radius)))
        reference["rotor_speed"] = np.array([rotor.rotor_speed])
        if self.twist_map is not None:
            reference["twist"] = np.asarray(rotor.twist(self.options["twist_stations"]), dtype=float)
        _, _, _, M, _, shapes, types = self._solve(reference, track=False)
        return shapes, M, types

    def _solve(self, inputs, track=True):
        properties = {name: inputs[name] for name in PROPERTY_NAMES}
        speed = float(inputs["rotor_speed"][0])
        K, M = beam_fe.assemble(self._mesh(inputs), properties, speed)
        counts = self.options["mode_counts"]
        if track and self.reference is not None:
            return self._tracked(properties, speed, K, M)
        wanted = 3 * self.num_modes if counts else self.num_modes
        eigenvalues, shapes, _ = modes.solve(K, M, self.condition, wanted)
        _, types = modes.classify(shapes, M)
        if counts:
            chosen = []
            for kind in ("flap", "lag", "torsion"):
                found = [i for i, t in enumerate(types) if t == kind][: counts.get(kind, 0)]
                if len(found) < counts.get(kind, 0):
                    raise om.AnalysisError(f"{self.msginfo}: only {len(found)} {kind} modes among the "
                                           f"{wanted} lowest; raise num_elements or lower mode_counts")
                chosen += found
        else:
            chosen = list(range(self.num_modes))
        eigenvalues, shapes = eigenvalues[chosen], shapes[:, chosen]
        types = tuple(types[i] for i in chosen)
        tip = self.num_dof - DOF_PER_NODE
        signs = np.array([np.sign(shapes[tip + _SIGN_DOF[t], j]) or 1.0 for j, t in enumerate(types)])
        return properties, speed, K, M, eigenvalues, shapes * signs, types

    def _tracked(self, properties, speed, K, M):
        """The current modes that correlate best with the reference modes, in their order."""
        reference, M_ref, types = self.reference
        free = K.shape[0] - len(self.condition.fixed)
        eigenvalues, shapes, _ = modes.solve(K, M, self.condition, min(3 * self.num_modes, free))
        cross = reference.T @ M_ref @ shapes                                    # (reference, candidates)
        norms = np.einsum("ik,ij,jk->k", reference, M_ref, reference)[:, None] * \
            np.einsum("ik,ij,jk->k", shapes, M_ref, shapes)[None, :]
        mac = cross**2 / norms
        rows, chosen = linear_sum_assignment(-mac)
        chosen = chosen[np.argsort(rows)]
        self.correlation = mac[np.arange(self.num_modes), chosen]
        signs = np.where(cross[np.arange(self.num_modes), chosen] < 0.0, -1.0, 1.0)
        return properties, speed, K, M, eigenvalues[chosen], shapes[:, chosen] * signs, types

    def compute(self, inputs, outputs, discrete_inputs=None, discrete_outputs=None):
        _, speed, _, _, eigenvalues, shapes, types = self._solve(inputs)
        frequencies = np.sqrt(np.clip(eigenvalues, 0.0, None))
        outputs["frequencies"] = frequencies
        outputs["frequencies_per_rev"] = frequencies / speed
        outputs["mode_shapes"] = shapes.T
        if self.reference is not None:
            outputs["mode_correlation"] = self.correlation
        self.mode_types = types
        if discrete_outputs is not None and self.options["discrete_types"]:
            discrete_outputs["mode_types"] = types

    def compute_partials(self, inputs, partials, discrete_inputs=None):
        properties, speed, K, M, eigenvalues, shapes, _ = self._solve(inputs)
        frequencies = np.sqrt(np.clip(eigenvalues, 1e-300, None))
        mesh, twist = self._mesh(inputs), self.twist_map is not None
        derivatives = sensitivity.element_matrix_derivatives(mesh, properties, speed, twist=twist)
        d_eigen = sensitivity.eigenvalue_derivatives(mesh, derivatives, eigenvalues, shapes)
        d_shape = sensitivity.shape_derivatives(mesh, derivatives, self.condition, K, M,
                                                eigenvalues, shapes, d_eigen)
        if twist:   # element pitch -> twist stations
            d_eigen["twist"] = d_eigen["twist"] @ self.twist_map
            d_shape["twist"] = d_shape["twist"] @ self.twist_map
        for name in list(PROPERTY_NAMES) + ["rotor_speed"] + (["twist"] if twist else []):
            d_frequency = d_eigen[name] / (2.0 * frequencies.reshape((-1,) + (1,) * (d_eigen[name].ndim - 1)))
            d_frequency = d_frequency.reshape(self.num_modes, -1)
            partials["frequencies", name] = d_frequency
            per_rev = d_frequency / speed
            if name == "rotor_speed":
                per_rev = per_rev - (frequencies / speed**2)[:, None]
            partials["frequencies_per_rev", name] = per_rev
            partials["mode_shapes", name] = d_shape[name].reshape(self.num_modes * self.num_dof, -1)
            if self.reference is not None:
                partials["mode_correlation", name] = self._correlation_partials(shapes, d_shape[name])

    def _correlation_partials(self, shapes, d_shapes):
        """d MAC_k from the shape derivatives: with c = phi^T M psi, a = phi^T M phi and
        b = psi^T M psi, d MAC = (2 c b dc - c^2 db)/(a b^2), dc = phi^T M dpsi, db = 2 psi^T M dpsi."""
        reference, M_ref, _ = self.reference
        d = d_shapes.reshape(self.num_modes, self.num_dof, -1)                # (modes, dof, parameters)
        M_phi, M_psi = M_ref @ reference, M_ref @ shapes                       # (dof, modes)
        c = np.einsum("ik,ik->k", reference, M_psi)
        a = np.einsum("ik,ik->k", reference, M_phi)
        b = np.einsum("ik,ik->k", shapes, M_psi)
        dc = np.einsum("ik,kip->kp", M_phi, d)
        db = 2.0 * np.einsum("ik,kip->kp", M_psi, d)
        return (2.0 * (c * b)[:, None] * dc - (c**2)[:, None] * db) / (a * b**2)[:, None]
