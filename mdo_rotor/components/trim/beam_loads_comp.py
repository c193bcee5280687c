"""Spanwise 1-D beam loads of the periodic response, for strain recovery."""

from __future__ import annotations

import numpy as np

from ...utils import stationwise
from ..dynamics import periodic_response as pr
from ..dynamics.beam_fe import DOF_PER_NODE, PHI, VP, WP, V, W
from .rotor_loads_comp import RotorLoadsComp

BEAM_LOADS = ("axial_force", "chordwise_shear", "flapwise_shear", "torque", "flap_moment", "lag_moment")
NODE_FIELDS = (("w", W), ("v", V), ("w_slope", WP), ("v_slope", VP), ("pitch", PHI))


class BeamLoadsComp(RotorLoadsComp):
    """The six beam loads ``[F1, F2, F3, M1, M2, M3]`` (``beam_loads``, N and N*m, shape
    (azimuths, nodes, 6)) at every node of the structural mesh, by force summation of the
    airloads and inertial loads outboard of the node (whole Gauss points; the annulus cut by a
    node by the share of its width outboard), with the moments about the deflected node and the
    components in the deformed section frame: ``x1`` along the bent axis, ``x2`` along the chord
    towards the leading edge and ``x3`` normal to it (pitched by the control, twist and elastic
    pitch), the order and signs of :class:`SectionStrainComp` (axial force positive in tension).

    Inputs beyond :class:`RotorLoadsComp`'s: the nodal ``mode_shapes`` and ``node_shortening``.
    Partials analytic (reverse accumulation through the integrals, point-wise complex step of the
    frame change).
    """

    def setup(self):
        rotor = self.options["rotor"]
        self.nodes = np.linspace(rotor.structural_root, rotor.radius, self.options["num_elements"] + 1)
        super().setup()
        n_m = self.options["num_modes"]
        if n_m:
            self.add_input("mode_shapes", val=np.zeros((n_m, DOF_PER_NODE * self.nodes.size)),
                           desc="mass-normalized mode shapes on the mesh DOFs")
            self.add_input("node_shortening", val=np.zeros((self.nodes.size, n_m, n_m)),
                           desc="foreshortening matrices G at the nodes")
        self.pitch_coupling = np.tan(rotor.hub.delta3)
        x, _ = pr.aero_stations(rotor, self.options["num_radial"])
        self.node_twist = stationwise.linear_interpolation_matrix(x, self.nodes / rotor.radius)
        self.node_psi = np.repeat(self.psi, self.nodes.size)

    def _integral_columns(self):
        """Six columns per node: the force and moment about the rotor centre of what lies
        outboard of the node."""
        rotor = self.options["rotor"]
        edges = np.linspace(rotor.root_cutout, rotor.radius, self.options["num_radial"] + 1)
        wa, wi = self.aero.weight, self.inertial.weight
        r_i = self.inertial.r[: wi.size]
        columns = []
        for r in self.nodes:
            share = np.clip((edges[1:] - r) / np.diff(edges), 0.0, 1.0)
            outboard = (r_i > r).astype(float)
            columns += [((name, wa * share), (name, wi * outboard)) for name in pr.HUB_LOADS]
        return columns

    def _add_outputs(self):
        self.add_output("beam_loads", val=np.zeros((self.options["num_azimuth"], self.nodes.size, 6)),
                        desc="F1, F2, F3 (N), M1, M2, M3 (N*m) at the nodes, section frame")

    def _node_fields(self, inputs, q):
        """Deflections, slopes, elastic pitch and foreshortening at the nodes, (n_az, nodes) each."""
        n_m = self.options["num_modes"]
        shape = (self.options["num_azimuth"], self.nodes.size)
        if not n_m:
            return {name: np.zeros(shape) for name in ("w", "v", "w_slope", "v_slope", "pitch", "u")}
        phi = inputs["mode_shapes"]
        fields = {name: q @ phi[:, dof::DOF_PER_NODE] for name, dof in NODE_FIELDS}
        fields["pitch"] = fields["pitch"] - self.pitch_coupling * (q @ phi[:, WP])[:, None]
        fields["u"] = -0.5 * np.einsum("il,sln,in->is", q, inputs["node_shortening"], q)
        return fields

    def _frame(self, values):
        """Point-wise (azimuth x node): integrals L (six columns) and node fields -> beam loads."""
        beta = self.grid_precone
        c, s = np.cos(beta), np.sin(beta)
        F = np.stack([values[f"L{k}"] for k in range(3)])
        M = np.stack([values[f"L{k}"] for k in range(3, 6)])
        X = values["r"] + values["u"]
        p = np.stack([c * X - s * values["w"], values["v"], s * X + c * values["w"]])
        M = M - np.cross(p, F, axis=0)
        to_blade = lambda a: np.stack([c * a[0] + s * a[2], a[1], -s * a[0] + c * a[2]])
        F, M = to_blade(F), to_blade(M)
        wr, vr = values["w_slope"], values["v_slope"]
        theta, _, _ = pr.control_pitch(values, values["psi"], values["twist"])
        theta = theta + values["pitch"]
        axis = np.stack([np.ones_like(wr), vr, wr])
        lead = np.stack([-vr, np.ones_like(wr), np.zeros_like(wr)])
        up = np.stack([-wr, np.zeros_like(wr), np.ones_like(wr)])
        chord = np.cos(theta) * lead + np.sin(theta) * up
        normal = -np.sin(theta) * lead + np.cos(theta) * up
        out = {}
        for name, vector, direction in zip(BEAM_LOADS, (F, F, F, M, M, M), (axis, chord, normal) * 2):
            out[name] = np.sum(vector * direction, axis=0)
        return out

    @property
    def grid_precone(self):
        return self.aero.precone

    def _frame_inputs(self, L, fields, scalars, twist):
        n_s = self.nodes.size
        point = {f"L{k}": L.reshape(L.shape[0], n_s, 6)[:, :, k].ravel() for k in range(6)}
        point.update({name: value.ravel() for name, value in fields.items()})
        fixed = {"r": np.tile(self.nodes, L.shape[0]), "psi": self.node_psi,
                 "twist": np.tile(self.node_twist @ twist, L.shape[0])}
        controls = {name: scalars[name] for name in pr.CONTROLS}
        return point, fixed, controls

    def compute(self, inputs, outputs):
        state = self._evaluate(inputs)
        point, fixed, controls = self._frame_inputs(state.L, self._node_fields(inputs, state.q), state.scalars,
                                                    inputs["twist"])
        loads = self._frame({**point, **fixed, **controls})
        shape = (self.options["num_azimuth"], self.nodes.size)
        outputs["beam_loads"] = np.stack([loads[name].reshape(shape) for name in BEAM_LOADS], axis=-1)

    def setup_partials(self):
        wrt = list(pr.AERO_SCALARS) + list(self._element_inputs()) + list(pr.PLANFORM_FIELDS) + self.point_inputs
        if self.options["num_modes"]:
            wrt += ["modal_coordinates", "inertial_shortening", "aero_shortening", "mode_shapes", "node_shortening"] \
                + [f"aero_{k}" for k in ("w", "w1", "v", "v1", "pitch")] + [f"inertial_{k}" for k in ("w", "v", "pitch")]
        self.declare_partials("beam_loads", wrt)

    def _element_inputs(self):
        from .rotor_loads_comp import ELEMENT_PROPERTIES
        return ELEMENT_PROPERTIES

    def compute_partials(self, inputs, partials):
        n_az, n_m, n_s = self.options["num_azimuth"], self.options["num_modes"], self.nodes.size
        state = self._evaluate(inputs)
        q = state.q
        point, fixed, controls = self._frame_inputs(state.L, self._node_fields(inputs, q), state.scalars,
                                                    inputs["twist"])
        d = stationwise.pointwise_complex_step(lambda v: self._frame({**v, **fixed}), point, controls,
                                               list(BEAM_LOADS))
        # d(loads)/d(L): a 6 x 6 block per (azimuth, node) -> weights on vec(L) (n_az, n_s * 6)
        n_out = n_az * n_s * 6
        weights = np.zeros((n_az, n_s, 6, n_az, n_s, 6))
        ia, isn = np.meshgrid(np.arange(n_az), np.arange(n_s), indexing="ij")
        for k, name in enumerate(BEAM_LOADS):
            for c in range(6):
                weights[ia, isn, k, ia, isn, c] = d[name, f"L{c}"].reshape(n_az, n_s)
        result = self._weighted_partials(weights.reshape(n_out, -1), inputs, state)
        for name in pr.CONTROLS:
            direct = np.stack([d[out, name].reshape(n_az, n_s) for out in BEAM_LOADS], axis=-1)
            result[name] = result[name] + direct.reshape(n_out, 1)
        # the node twist turns the section frame as the collective does, node by node
        by_node = np.stack([d[out, "collective"].reshape(n_az, n_s) for out in BEAM_LOADS], axis=-1)   # (i, s, k)
        result["twist"] = result["twist"] + np.einsum("isk,sj->iskj", by_node, self.node_twist).reshape(n_out, -1)
        if n_m:
            phi = inputs["mode_shapes"]
            sens = {f: np.stack([d[out, f].reshape(n_az, n_s) for out in BEAM_LOADS], axis=-1)   # (i, s, k)
                    for f in ("w", "v", "w_slope", "v_slope", "pitch", "u")}
            dq = np.zeros((n_az, n_s, 6, n_az, n_m))
            dphi = np.zeros((n_az, n_s, 6, n_m, phi.shape[1]))
            i = np.arange(n_az)
            for name, dof in NODE_FIELDS:
                columns = phi[:, dof::DOF_PER_NODE]                                        # (l, s)
                dq[i, :, :, i, :] += np.einsum("isk,ls->iskl", sens[name], columns)
                for s_index in range(n_s):
                    dphi[:, s_index, :, :, DOF_PER_NODE * s_index + dof] += np.einsum("ik,il->ikl",
                                                                                       sens[name][:, s_index], q)
            # elastic pitch includes -tan(delta3) w'(root)
            dq[i, :, :, i, :] -= self.pitch_coupling * np.einsum("isk,l->iskl", sens["pitch"], phi[:, WP])
            dphi[:, :, :, :, WP] -= self.pitch_coupling * np.einsum("isk,il->iskl", sens["pitch"], q)
            Gq = np.einsum("sln,in->isl", inputs["node_shortening"], q)
            dq[i, :, :, i, :] -= np.einsum("isk,isl->iskl", sens["u"], Gq)
            result["modal_coordinates"] = result["modal_coordinates"] + dq.reshape(n_out, -1)
            result["mode_shapes"] = dphi.reshape(n_out, -1)
            result["node_shortening"] = np.zeros((n_az, n_s, 6, n_s, n_m, n_m))
            for s_index in range(n_s):
                result["node_shortening"][:, s_index, :, s_index] = -0.5 * np.einsum(
                    "ik,il,in->ikln", sens["u"][:, s_index], q, q)
            result["node_shortening"] = result["node_shortening"].reshape(n_out, -1)
        for name, value in result.items():
            partials["beam_loads", name] = value
