"""Blade root and hub loads by force summation, rotor performance and flapping."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import openmdao.api as om

from ...atmosphere import SEA_LEVEL_DENSITY, SEA_LEVEL_SPEED_OF_SOUND
from ...utils import stationwise
from ...utils.spectral import azimuths, derivative_matrix
from ..dynamics import modal_sampling
from ..dynamics import periodic_response as pr
from ..dynamics.blade_response_comp import SCALAR_DESC, SCALAR_UNITS, add_planform_inputs, declare_grid_options
from .rotor_loads_kernels import harmonic_load_jacobians, harmonic_loads, modal_chain, performance, summation_maps

AERO_SHAPES = ("w", "w1", "v", "v1", "pitch")
INERTIAL_SHAPES = ("w", "v", "pitch")
ELEMENT_PROPERTIES = {"mass_per_length": ("kg/m", "mass per length"),
                      "cg_offset": ("m", "centre of gravity forward of the elastic axis"),
                      "polar_inertia_per_length": ("kg*m**2/m", "polar mass moment of inertia about the elastic axis")}
PERFORMANCE = {
    "thrust": ("N", "mean hub force along the shaft, up"),
    "H_force": ("N", "mean in-plane hub force, aft"),
    "Y_force": ("N", "mean in-plane hub force, towards the advancing side"),
    "roll_moment": ("N*m", "mean hub rolling moment, positive advancing side down"),
    "pitch_moment": ("N*m", "mean hub pitching moment, positive nose up"),
    "torque": ("N*m", "mean shaft torque the drive supplies (positive: power absorbed)"),
    "power": ("W", "mean shaft power, torque times rotor speed"),
    "CT": (None, "thrust coefficient T/(rho pi R^2 (Omega R)^2)"),
    "CT_sigma": (None, "thrust coefficient over solidity"),
    "CP": (None, "power coefficient"),
    "CP_sigma": (None, "power coefficient over solidity"),
    "CQ_sigma": (None, "torque coefficient over solidity"),
    "propulsive_force": ("N", "force along the flight direction, positive forward"),
    "lift": ("N", "force normal to the flight direction, up"),
    "aero_CT": (None, "aerodynamic thrust coefficient (inflow model input)"),
    "aero_C_roll": (None, "lift roll moment coefficient, positive more lift on the advancing side"),
    "aero_C_pitch": (None, "lift pitch moment coefficient, positive more lift aft"),
}


class RotorLoadsComp(om.ExplicitComponent):
    """Rotor loads of the periodic response by force summation (aerodynamic plus inertial).

    For one blade at each azimuth ``psi_i`` the airloads (``periodic_response.aero_hub_integrands``
    at the annulus midpoints) and the d'Alembert inertial loads
    (``periodic_response.inertial_hub_integrands`` at 3 Gauss points per element of the
    structural mesh, exact for the cubic mode shapes) are integrated along the span into the
    force and moment about the rotor centre in the hub-rotating frame. All blades follow the
    same periodic motion, blade ``b`` at ``psi + 2 pi b/N_b``, so with the azimuth count a
    multiple of N_b the fixed-frame hub loads at every collocation azimuth are exact sums of the
    collocated values: only multiples of N_b/rev survive.

    ``outputs="performance"``: means (thrust, H, Y, hub moments, torque, power, coefficients, the
    propulsive force and lift in wind axes at the ``shaft_angle``), the flapping harmonics
    ``beta_0, beta_1c, beta_1s`` (tip flap deflection over R - e, plus the precone) and the
    aerodynamic coefficients the inflow model needs; the trim loop uses these.

    ``outputs="vibratory"``: the time histories and harmonics 0..2 N_b of the hub loads (fixed
    frame at the rotor centre: X aft, Y to the advancing side, Z up) and of one blade's root
    loads (blade frame at the structural root: x radial, y lead, z up), each
    ``[Fx, Fy, Fz, Mx, My, Mz]``, as ``*_cos``, ``*_sin`` coefficients and ``*_nrev`` amplitudes
    (``sqrt(cos^2 + sin^2)``; the 0/rev entry is the signed mean).

    Partials analytic: point-wise complex step of the integrands with respect to the modal fields
    and scalars, chained to the modal coordinates and shapes.
    """

    def initialize(self):
        declare_grid_options(self.options, rigid_allowed=True)
        self.options.declare("num_elements", types=int, default=10, lower=1, desc="structural mesh elements")
        self.options.declare("outputs", default="performance", values=("performance", "vibratory"),
                             desc="which outputs")
        self.options.declare("solidity", types=float, default=None, allow_none=True,
                             desc="solidity for the coefficients (default: the rotor's thrust-weighted)")

    def setup(self):
        rotor, n_az, n_m = self.options["rotor"], self.options["num_azimuth"], self.options["num_modes"]
        nb = rotor.num_blades
        if n_az % nb:
            raise ValueError(f"{self.msginfo}: num_azimuth ({n_az}) must be a multiple of the {nb} blades")
        self.max_harmonic = 2 * nb
        if self.options["outputs"] == "vibratory" and 2 * self.max_harmonic >= n_az:
            raise ValueError(f"{self.msginfo}: hub loads to {self.max_harmonic}/rev need more than "
                             f"{2 * self.max_harmonic} azimuths, got {n_az}")
        psi = azimuths(n_az)
        self.psi = psi
        x, width = pr.aero_stations(rotor, self.options["num_radial"])
        self.aero = pr.grid_points(psi, x * rotor.radius, width, rotor.radius, rotor.hub.precone)
        self.planform = pr.planform(rotor, x)
        self.section = pr.section_data(rotor, x, n_az, pr.tip_loss_weights(rotor, self.options["num_radial"],
                                                                           self.options["tip_loss_factor"]))
        nodes = np.linspace(rotor.structural_root, rotor.radius, self.options["num_elements"] + 1)
        r_i, w_i, self.element = modal_sampling.gauss_points(nodes)
        self.inertial = pr.grid_points(psi, r_i, w_i, rotor.radius, rotor.hub.precone)
        # the twist is piecewise linear through its values at the aerodynamic stations
        self.inertial_twist = stationwise.linear_interpolation_matrix(x, r_i / rotor.radius)
        self.D = derivative_matrix(n_az)
        self.D2 = self.D @ self.D
        self.solidity = self.options["solidity"] or rotor.solidity()
        self.columns = self._integral_columns()
        self._setup_maps()

        n_a, n_i, n_e = x.size, r_i.size, self.options["num_elements"]
        if n_m:
            self.add_input("modal_coordinates", val=np.zeros((n_az, n_m)), desc="modal coordinates q(psi)")
            for kind in AERO_SHAPES:
                self.add_input(f"aero_{kind}", val=np.zeros((n_m, n_a)), desc=f"mode shapes at the aero points: {kind}")
            for kind in INERTIAL_SHAPES:
                self.add_input(f"inertial_{kind}", val=np.zeros((n_m, n_i)),
                               desc=f"mode shapes at the inertial points: {kind}")
            self.add_input("inertial_shortening", val=np.zeros((n_i, n_m, n_m)), desc="foreshortening matrices G")
            self.add_input("aero_shortening", val=np.zeros((n_a, n_m, n_m)), desc="foreshortening at the aero points")
            self.add_input("tip_flap", val=np.zeros(n_m), desc="flap angle per unit modal coordinate")
        for name, (units, desc) in ELEMENT_PROPERTIES.items():
            self.add_input(name, val=np.zeros(n_e), units=units, desc=desc)
        for name in pr.AERO_SCALARS:
            default = {"rotor_speed": rotor.rotor_speed, "density": SEA_LEVEL_DENSITY,
                       "speed_of_sound": SEA_LEVEL_SPEED_OF_SOUND}.get(name, 0.0)
            self.add_input(name, val=default, units=SCALAR_UNITS.get(name), desc=SCALAR_DESC[name])
        add_planform_inputs(self, self.planform)
        self.point_inputs = []
        if self.options["camber"]:
            self.add_input("camber", val=np.zeros((n_az, n_a)), desc="camber deformation over chord")
            self.add_input("camber_rate", val=np.zeros((n_az, n_a)), units="1/s", desc="camber rate")
            self.point_inputs = ["camber", "camber_rate"]
        if self.options["unsteady"]:
            for name in ("lag_state_1", "lag_state_2"):
                self.add_input(name, val=np.zeros((n_az, n_a)), units="rad", desc=f"attached-flow {name}")
            self.point_inputs = self.point_inputs + ["lag_state_1", "lag_state_2"]
        self._add_outputs()

    def _add_outputs(self):
        rotor, n_az = self.options["rotor"], self.options["num_azimuth"]
        if self.options["outputs"] == "performance":
            self.add_input("shaft_angle", val=0.0, units="rad", desc="shaft angle, positive tilting the disk aft")
            # Scaled by the loads of CT/sigma = 1 at the rotor's own speed, so the Newton norms of
            # the trim loop weigh forces, moments and modal residuals alike.
            force = SEA_LEVEL_DENSITY * rotor.disk_area * rotor.tip_speed**2 * self.solidity
            refs = {"N": force, "N*m": force * rotor.radius, "W": force * rotor.tip_speed}
            for name, (units, desc) in PERFORMANCE.items():
                self.add_output(name, val=0.0, units=units, desc=desc, ref=refs.get(units, 1.0))
            self.add_output("flapping", val=np.zeros(3), units="rad", desc="beta_0, beta_1c, beta_1s")
        else:
            h = self.max_harmonic + 1
            for frame, desc in (("hub", "hub loads, fixed frame at the rotor centre"),
                                ("root", "one blade's root loads, blade frame at the structural root")):
                self.add_output(f"{frame}_loads", val=np.zeros((n_az, 6)), desc=f"{desc}, time history")
                for part in ("cos", "sin", "nrev"):
                    self.add_output(f"{frame}_loads_{part}", val=np.zeros((h, 6)),
                                    desc=f"{desc}: harmonic {part} 0..{self.max_harmonic}/rev")

    def _integral_columns(self):
        """What each per-azimuth integral sums: (aero point output, aero weights (m)) and
        (inertial point output, inertial weights (m)), either None. Here :data:`~.rotor_loads_kernels.INTEGRALS`: the
        total force and moment about the rotor centre, the aerodynamic normal force and its
        radial moment."""
        wa, wi = self.aero.weight, self.inertial.weight
        columns = [((name, wa), (name, wi)) for name in pr.HUB_LOADS]
        return columns + [(("lift_z", wa), None), (("lift_z", wa * self.aero.r[: wa.size]), None)]

    def _setup_maps(self):
        """Constant matrices from the per-azimuth integrals L (n_az, 8), flattened, to outputs."""
        rotor, n_az = self.options["rotor"], self.options["num_azimuth"]
        self.raw, self.hub_map, self.root_map = summation_maps(self.psi, rotor.num_blades, rotor.structural_root,
                                                               rotor.hub.precone)
        self.cos_rows, self.sin_rows = pr.harmonic_matrices(n_az, min(self.max_harmonic, (n_az - 1) // 2))

    # -- integrals ----------------------------------------------------------------------------

    def _modal(self, inputs):
        n_m, n_az = self.options["num_modes"], self.options["num_azimuth"]
        if not n_m:
            zeros = np.zeros((n_az, 0))
            aero = {k: np.zeros((0, self.aero.num_points)) for k in AERO_SHAPES}
            aero["shortening"] = np.zeros((self.aero.num_points, 0, 0))
            return (np.zeros((3, n_az, 0)), aero, {k: np.zeros((0, self.inertial.num_points)) for k in INERTIAL_SHAPES},
                    np.zeros((self.inertial.num_points, 0, 0)), zeros)
        q = inputs["modal_coordinates"]
        coordinates = np.stack([q, self.D @ q, self.D2 @ q])
        aero = {k: inputs[f"aero_{k}"] for k in AERO_SHAPES}
        aero["shortening"] = inputs["aero_shortening"]
        return (coordinates, aero, {k: inputs[f"inertial_{k}"] for k in INERTIAL_SHAPES},
                inputs["inertial_shortening"], q)

    def _point_values(self, inputs, coordinates, aero_shapes, inertial_shapes, G):
        scalars = {name: inputs[name][0] for name in pr.AERO_SCALARS}
        aero = {k: v.ravel() for k, v in pr.modal_fields(coordinates, aero_shapes, pr.AERO_FIELDS).items()}
        aero["u"] = pr.shortening_fields(coordinates, aero_shapes["shortening"])["u"].ravel()
        n_az = self.options["num_azimuth"]
        aero.update({name: pr.over_azimuth(inputs[name], n_az) for name in pr.PLANFORM_FIELDS})
        aero.update({name: inputs[name].ravel() for name in self.point_inputs})
        inertial = pr.modal_fields(coordinates, inertial_shapes, pr.INERTIAL_FIELDS)
        inertial.update(pr.shortening_fields(coordinates, G))
        inertial = {k: v.ravel() for k, v in inertial.items()}
        inertial["twist"] = pr.over_azimuth(self.inertial_twist @ inputs["twist"], n_az)
        for name in ELEMENT_PROPERTIES:
            inertial[{"mass_per_length": "mass", "polar_inertia_per_length": "polar_inertia"}.get(name, name)] = \
                np.tile(inputs[name][self.element], n_az)
        return aero, inertial, scalars

    def _aero(self, values):
        return pr.aero_hub_integrands(values, values, self.aero, self.section)

    def _inertial(self, values):
        return pr.inertial_hub_integrands(values, values, self.inertial)

    def _integrals(self, aero_out, inertial_out):
        """L (n_az, columns) from the point integrands (:meth:`_integral_columns`)."""
        sa, si = self.aero.shape, self.inertial.shape
        L = np.zeros((self.options["num_azimuth"], len(self.columns)), dtype=np.result_type(*aero_out.values()))
        for c, (aero, inertial) in enumerate(self.columns):
            if aero is not None:
                L[:, c] += aero_out[aero[0]].reshape(sa) @ aero[1]
            if inertial is not None:
                L[:, c] += inertial_out[inertial[0]].reshape(si) @ inertial[1]
        return L

    def _evaluate(self, inputs):
        """Modal fields, point values and the per-azimuth integrals at the current inputs."""
        coordinates, aero_shapes, inertial_shapes, G, q = self._modal(inputs)
        aero, inertial, scalars = self._point_values(inputs, coordinates, aero_shapes, inertial_shapes, G)
        L = self._integrals(self._aero({**aero, **scalars}), self._inertial({**inertial, **scalars}))
        return SimpleNamespace(coordinates=coordinates, aero_shapes=aero_shapes, inertial_shapes=inertial_shapes,
                               G=G, q=q, aero=aero, inertial=inertial, scalars=scalars, L=L)

    def compute(self, inputs, outputs):
        state = self._evaluate(inputs)
        L, q = state.L, state.q
        if self.options["outputs"] == "performance":
            for name, value in self._performance(self.raw @ L.ravel(), inputs).items():
                outputs[name] = value
            outputs["flapping"] = self._flapping(inputs, q)
        else:
            for name, value in self._vibratory(L.ravel()).items():
                outputs[name] = value

    def _performance(self, raw, inputs):
        rotor = self.options["rotor"]
        return performance(raw, inputs["rotor_speed"][0], inputs["density"][0], inputs["shaft_angle"][0],
                           rotor.disk_area, rotor.radius, self.solidity)

    def _flapping(self, inputs, q):
        if not self.options["num_modes"]:
            return np.array([self.options["rotor"].hub.precone, 0.0, 0.0])
        beta = q @ inputs["tip_flap"] + self.options["rotor"].hub.precone
        return np.array([self.cos_rows[0] @ beta, self.cos_rows[1] @ beta, self.sin_rows[1] @ beta])

    def _vibratory(self, L_flat):
        return harmonic_loads(L_flat, self.hub_map, self.root_map, self.cos_rows, self.sin_rows,
                              self.options["num_azimuth"])

    # -- derivatives --------------------------------------------------------------------------

    def compute_partials(self, inputs, partials):
        state = self._evaluate(inputs)
        L, q = state.L, state.q
        if self.options["outputs"] == "performance":
            raw = self.raw @ L.ravel()
            post_raw, post_extra = self._post_partials(raw, inputs)
            weights = post_raw @ self.raw                                   # d outputs / d L, (outputs, size)
            d = self._weighted_partials(weights, inputs, state)
            for name, value in d.items():
                value = value + post_extra[name][:, None] if name in post_extra else value
                for row, out in enumerate(PERFORMANCE):
                    partials[out, name] = value[row]
            for row, out in enumerate(PERFORMANCE):
                partials[out, "shaft_angle"] = post_extra["shaft_angle"][row]
            if self.options["num_modes"]:
                rows = np.stack([self.cos_rows[0], self.cos_rows[1], self.sin_rows[1]])       # (3, n_az)
                partials["flapping", "modal_coordinates"] = np.einsum("hi,l->hil", rows, inputs["tip_flap"]).reshape(3, -1)
                partials["flapping", "tip_flap"] = rows @ q
            return
        for frame, matrix in (("hub", self.hub_map), ("root", self.root_map)):
            maps = harmonic_load_jacobians(matrix, self.cos_rows, self.sin_rows, L.ravel())
            d = self._weighted_partials(np.vstack(maps), inputs, state)
            sizes = np.cumsum([0] + [block.shape[0] for block in maps])
            for part, (a, b) in zip(("", "_cos", "_sin", "_nrev"), zip(sizes[:-1], sizes[1:])):
                for name, value in d.items():
                    partials[f"{frame}_loads{part}", name] = value[a:b]

    def _post_partials(self, raw, inputs):
        """Complex-step partials of :meth:`_performance` (cheap scalar algebra) with respect to the
        raw integrals and to rotor speed, density and shaft angle."""
        extra = ("rotor_speed", "density", "shaft_angle")
        base = {name: np.atleast_1d(inputs[name][0]) for name in extra}
        step = 1e-30
        d_raw = np.zeros((len(PERFORMANCE), raw.size))
        for k in range(raw.size):
            perturbed = raw.astype(complex)
            perturbed[k] += 1j * step
            d_raw[:, k] = [np.imag(v) / step for v in self._performance(perturbed, base).values()]
        d_extra = {}
        for name in extra:
            values = {**base, name: base[name] + 1j * step}
            d_extra[name] = np.array([np.imag(v) / step for v in self._performance(raw.astype(complex), values).values()])
        return d_raw, d_extra

    def _aero_partials(self, aero, scalars, outputs):
        """Point-wise partials of the airload integrands: complex step in the fields and the
        scalars that are not controls or inflow states (:func:`periodic_response.derived_scalar_partials`)."""
        cs = {name: scalars[name] for name in pr.CS_SCALARS}
        fixed = {name: value for name, value in scalars.items() if name not in cs}
        stepped = {name: value for name, value in aero.items() if name != "twist"}   # twist: the pitch's partials
        fixed["twist"] = aero["twist"]
        d = stationwise.pointwise_complex_step(lambda v: self._aero({**v, **fixed}), stepped, cs, outputs)
        return pr.derived_scalar_partials(d, outputs, self.aero)

    def _weighted_partials(self, weights, inputs, state):
        """Partials of ``weights @ vec(L)`` with respect to every input (reverse accumulation).

        ``weights`` (outputs, n_az * 8) are the derivatives of the outputs with respect to the
        per-azimuth integrals L. The point-wise sensitivities of each integral column are formed
        once, ``P[c, i, j] = weight_c(j) d(point output of c)(i, j)/d input``, and contracted with
        the weights azimuth by azimuth, ``S[i, k, j] = sum_c W[k, i, c] P[c, i, j]`` (a batched
        matrix product), so the cost grows with the outputs only through that product.
        """
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        coordinates, aero_shapes, inertial_shapes, G = state.coordinates, state.aero_shapes, state.inertial_shapes, state.G
        aero, inertial, scalars = state.aero, state.inertial, state.scalars
        n_k = weights.shape[0]
        Wt = weights.reshape(n_k, n_az, len(self.columns)).transpose(1, 0, 2)        # (i, k, c)
        sa, si = self.aero.shape, self.inertial.shape
        aero_names = list(pr.HUB_LOADS) + ["lift_z"]
        da = self._aero_partials(aero, scalars, aero_names)
        inertial_scalars = {k: scalars[k] for k in pr.INERTIAL_SCALARS}
        fixed = {k: v for k, v in inertial_scalars.items() if k != "rotor_speed"}
        fixed["twist"] = inertial["twist"]
        stepped = {name: value for name, value in inertial.items() if name != "twist"}
        di = stationwise.pointwise_complex_step(lambda v: self._inertial({**v, **fixed}), stepped,
                                                {"rotor_speed": scalars["rotor_speed"]}, list(pr.HUB_LOADS))
        pr.derived_scalar_partials(di, pr.HUB_LOADS, self.inertial, aero=False)
        zeros_a, zeros_i = np.zeros(sa), np.zeros(si)

        def aero_sensitivity(name):
            P = np.stack([zeros_a if a is None else a[1] * da[a[0], name].reshape(sa)
                          for a, _ in self.columns]).transpose(1, 0, 2)
            return np.matmul(Wt, P)                                                  # (i, k, j)

        def inertial_sensitivity(name):
            P = np.stack([zeros_i if m is None else m[1] * di[m[0], name].reshape(si)
                          for _, m in self.columns]).transpose(1, 0, 2)
            return np.matmul(Wt, P)

        out = {}
        for name in pr.AERO_SCALARS:
            value = aero_sensitivity(name).sum(axis=(0, 2))
            if name in inertial_scalars:
                value = value + inertial_sensitivity(name).sum(axis=(0, 2))
            out[name] = value[:, None]
        for name in self.point_inputs:
            out[name] = aero_sensitivity(name).transpose(1, 0, 2).reshape(n_k, -1)
        for name in pr.PLANFORM_FIELDS:                                               # station values
            out[name] = aero_sensitivity(name).sum(axis=0)
        out["twist"] = out["twist"] + inertial_sensitivity("twist").sum(axis=0) @ self.inertial_twist
        for name in ELEMENT_PROPERTIES:
            key = {"mass_per_length": "mass", "polar_inertia_per_length": "polar_inertia"}.get(name, name)
            per_point = inertial_sensitivity(key).sum(axis=0)                        # (k, j)
            out[name] = np.zeros((n_k, inputs[name].size))
            np.add.at(out[name].T, self.element, per_point.T)
        if not n_m:
            return out
        return modal_chain(out, n_k, aero_sensitivity, inertial_sensitivity, coordinates, aero_shapes,
                           inertial_shapes, G, self.D, self.D2)

    def setup_partials(self):
        wrt = list(pr.AERO_SCALARS) + list(ELEMENT_PROPERTIES) + list(pr.PLANFORM_FIELDS) + self.point_inputs
        if self.options["num_modes"]:
            wrt += ["modal_coordinates", "inertial_shortening", "aero_shortening"] + [f"aero_{k}" for k in AERO_SHAPES] \
                + [f"inertial_{k}" for k in INERTIAL_SHAPES]
        if self.options["outputs"] == "performance":
            self.declare_partials(list(PERFORMANCE), wrt + ["shaft_angle"])
            if self.options["num_modes"]:
                self.declare_partials("flapping", ["modal_coordinates", "tip_flap"])
        else:
            names = [f"{frame}_loads{part}" for frame in ("hub", "root") for part in ("", "_cos", "_sin", "_nrev")]
            self.declare_partials(names, wrt)
