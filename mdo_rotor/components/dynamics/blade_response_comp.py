"""Periodic modal response of a rotor blade in forward flight, by time-spectral collocation."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import openmdao.api as om

from ...atmosphere import SEA_LEVEL_DENSITY, SEA_LEVEL_SPEED_OF_SOUND
from ...specs import RotorSpec
from ...utils import stationwise
from ...utils.spectral import azimuths, derivative_matrix
from ..aerodynamics import unsteady
from . import periodic_response as pr
from .modal_equations import modal_jacobian, modal_residual, perturbation_matrices

RESPONSE_FIELDS = tuple(f for f in pr.AERO_FIELDS if f[0] not in ("w", "v"))  # the airloads ignore w, v
AERO_SHAPES = ("w", "w1", "v", "v1", "phi", "pitch")
SCALAR_UNITS = {"rotor_speed": "rad/s", "density": "kg/m**3", "speed_of_sound": "m/s",
                "collective": "rad", "cyclic_cos": "rad", "cyclic_sin": "rad"}
SCALAR_DESC = {"rotor_speed": "rotor speed", "advance_ratio": "advance ratio in the hub plane",
               "normal_flow_ratio": "free stream along the shaft over tip speed, positive down",
               "inflow_0": "mean induced inflow ratio", "inflow_sin": "induced inflow, sin psi gradient",
               "inflow_cos": "induced inflow, cos psi gradient", "density": "air density",
               "speed_of_sound": "speed of sound", "collective": "collective pitch at r = 0 over the twist",
               "cyclic_cos": "cyclic pitch theta_1c (cos psi)", "cyclic_sin": "cyclic pitch theta_1s (sin psi)"}


PLANFORM_UNITS = {"chord": ("m", "chord"), "sweep": ("rad", "sweep of the quarter-chord line, aft positive"),
                  "quarter_chord_offset": ("m", "sections' offset aft of the pitch axis (the quarter-chord line)"),
                  "twist": ("rad", "built-in twist (the collective is measured from it)")}


def declare_grid_options(options, rigid_allowed: bool = False) -> None:
    """The options every component of the periodic response shares (this one, the Floquet
    analysis, the loads): ``rotor``, ``num_azimuth``, ``num_radial``, ``num_modes`` (0 allowed,
    the default, with ``rigid_allowed``: a hingeless rigid blade), ``camber``, ``unsteady`` (the
    attached-flow lag states, R. T. Jones' Wagner function) and ``tip_loss_factor``."""
    options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with chord and airfoils")
    options.declare("num_azimuth", types=int, default=24, lower=4, desc="collocation azimuths")
    options.declare("num_radial", types=int, default=10, lower=1, desc="aerodynamic annuli")
    if rigid_allowed:
        options.declare("num_modes", types=int, default=0, lower=0, desc="modes (0: rigid blade without hinges)")
    else:
        options.declare("num_modes", types=int, lower=1, desc="modes of the blade")
    options.declare("camber", types=bool, default=False, desc="camber-morphing inputs")
    options.declare("unsteady", types=bool, default=False, desc="attached-flow lag states")
    options.declare("tip_loss_factor", types=float, default=1.0, lower=0.8, upper=1.0,
                    desc="effective tip B: no lift outboard of B R (1: no tip loss)")


def add_planform_inputs(component, defaults: dict) -> None:
    """Declare the blade's ``chord``, ``sweep`` and ``twist`` at the aerodynamic stations on
    ``component``, with the rotor file's values (``periodic_response.planform``) as defaults."""
    for name in pr.PLANFORM_FIELDS:
        units, desc = PLANFORM_UNITS[name]
        component.add_input(name, val=defaults[name], units=units, desc=f"{desc} at the aerodynamic stations")


class BladeResponseComp(om.ImplicitComponent):
    """Steady periodic response of the modal blade: the modal coordinates ``q_k(psi_i)`` at
    ``num_azimuth`` equally spaced azimuths are the roots of the collocated modal equations

        R_ik = q''_ik + (C q')_ik/Omega + nu_k^2 q_ik - Q_ik/Omega^2
               - 2 sum_ln q_il q'_in B_lnk - 2 sin(beta_p) (P q')_ik + sin(beta_p) cos(beta_p) S_k,

    with ``' = d/dpsi`` by the spectral derivative matrix (harmonics up to (N-1)/2 exactly),
    ``nu`` the modal frequencies per rev, ``C`` the root dampers, ``Q_ik = sum_j dr_j (f_z W_kj
    + f_y V_kj + m_x Phi_kj - f_x (G_j q_i)_k)`` the airloads' generalized forces (the radial
    one working through the lagwise foreshortening, ``G`` = ``aero_lag_shortening``) (``periodic_response.aero_loads``
    at the midpoints of ``num_radial`` annuli from the root cutout to the tip), ``B`` the Coriolis
    coefficients of the shortening velocity, and ``P``, ``S`` the precone's Coriolis coupling and
    centrifugal flap load (all from :class:`ModalCoefficientsComp`). Mass-normalized modes make
    the modal mass the identity and the stiffness ``diag(nu^2 Omega^2)``; the derivation is in
    docs/theory/response.md.

    Partials are analytic: the airloads are differentiated point-wise by complex step with
    respect to the modal fields (deflections, slopes, rates, pitch), the planform and the
    scalars, and chained to the modal coordinates (through the spectral derivative) and to the
    sampled shapes.

    The aerodynamic path (kinematics, sectional flow, sectional loads and, with ``unsteady``,
    the attached-flow lag states) is fused into this component: the unfused components
    (``SectionFlowComp``, ``SectionLoadsComp``, ``AttachedFlowLagComp``) would carry a dozen
    azimuth-by-span variables and their Jacobians between components at every Newton iteration.
    They stay as the tested reference of the fused kernel (tests/components/aerodynamics).
    """

    def initialize(self):
        declare_grid_options(self.options)

    def setup_geometry(self):
        """Grid, section data and the names of the point inputs and lag states (no variables), so
        that other components (the Floquet analysis) can evaluate these equations."""
        rotor, n_az = self.options["rotor"], self.options["num_azimuth"]
        x, width = pr.aero_stations(rotor, self.options["num_radial"])
        self.grid = pr.grid_points(azimuths(n_az), x * rotor.radius, width, rotor.radius, rotor.hub.precone)
        self.planform = pr.planform(rotor, x)
        self.section = pr.section_data(rotor, x, n_az, pr.tip_loss_weights(rotor, self.options["num_radial"],
                                                                           self.options["tip_loss_factor"]))
        self.D = derivative_matrix(n_az)
        self.D2 = self.D @ self.D
        self.point_inputs = ["camber", "camber_rate"] if self.options["camber"] else []
        self.lag_names = ["lag_state_1", "lag_state_2"] if self.options["unsteady"] else []

    def add_response_inputs(self, component):
        """Declare the inputs of these equations on ``component`` (this one or a Floquet analysis)."""
        rotor, n_az, n_m = self.options["rotor"], self.options["num_azimuth"], self.options["num_modes"]
        n_a = self.grid.num_points
        grid = (n_az, n_a)
        component.add_input("frequencies_per_rev", val=np.ones(n_m), desc="modal frequencies over rotor speed")
        component.add_input("modal_damping", val=np.zeros((n_m, n_m)), units="1/s", desc="root dampers, modal")
        component.add_input("coriolis", val=np.zeros((n_m, n_m, n_m)), desc="Coriolis coefficients B_lnk")
        component.add_input("precone_coupling", val=np.zeros((n_m, n_m)), desc="precone Coriolis coupling")
        component.add_input("precone_load", val=np.zeros(n_m), desc="precone centrifugal flap load")
        component.add_input("aero_lag_shortening", val=np.zeros((n_a, n_m, n_m)),
                            desc="lagwise foreshortening matrices at the aero points")
        for kind in AERO_SHAPES:
            component.add_input(f"aero_{kind}", val=np.zeros((n_m, n_a)), desc=f"mode shapes at the aero points: {kind}")
        for name in pr.AERO_SCALARS:
            default = {"rotor_speed": rotor.rotor_speed, "density": SEA_LEVEL_DENSITY,
                       "speed_of_sound": SEA_LEVEL_SPEED_OF_SOUND}.get(name, 0.0)
            component.add_input(name, val=default, units=SCALAR_UNITS.get(name), desc=SCALAR_DESC[name])
        add_planform_inputs(component, self.planform)
        if self.options["camber"]:
            component.add_input("camber", val=np.zeros(grid), desc="camber deformation over chord")
            component.add_input("camber_rate", val=np.zeros(grid), units="1/s", desc="camber rate")

    def setup(self):
        self.setup_geometry()
        self.add_response_inputs(self)
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        self.add_output("modal_coordinates", val=np.zeros((n_az, n_m)), desc="modal coordinates q(psi)")
        for name in self.lag_names:
            self.add_output(name, val=np.zeros(self.grid.shape), units="rad",
                            desc=f"attached-flow {name.replace('_', ' ')}")

    def setup_partials(self):
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        n_a = self.grid.num_points
        out = "modal_coordinates"
        self.declare_partials(out, [out] + [f"aero_{k}" for k in AERO_SHAPES] + list(pr.AERO_SCALARS)
                              + list(pr.PLANFORM_FIELDS))
        rows = np.arange(n_az * n_m)
        mode = np.tile(np.arange(n_m), n_az)
        self.declare_partials(out, "frequencies_per_rev", rows=rows, cols=mode)
        beta = self.grid.precone
        if beta:
            self.declare_partials(out, "precone_load", rows=rows, cols=mode, val=np.sin(beta) * np.cos(beta))
        # Row (i, k) depends on entries of mode k only: C[k, l], P[k, n] and B[l, n, k].
        per_mode = np.arange(n_m)
        self.declare_partials(out, ["modal_damping", "precone_coupling"], rows=np.repeat(rows, n_m),
                              cols=(mode[:, None] * n_m + per_mode[None, :]).ravel())
        l, n = np.meshgrid(per_mode, per_mode, indexing="ij")
        self.declare_partials(out, "coriolis", rows=np.repeat(rows, n_m * n_m),
                              cols=((l * n_m + n).ravel()[None, :] * n_m + mode[:, None]).ravel())
        # ... and on G[j, l, k] for every aero point j and mode l.
        j, l = np.meshgrid(np.arange(n_a), per_mode, indexing="ij")
        self.declare_partials(out, "aero_lag_shortening", rows=np.repeat(rows, n_a * n_m),
                              cols=((j * n_m + l).ravel()[None, :] * n_m + mode[:, None]).ravel())
        if self.point_inputs + self.lag_names:
            i, k, j = np.meshgrid(np.arange(n_az), np.arange(n_m), np.arange(n_a), indexing="ij")
            self.declare_partials(out, self.point_inputs + self.lag_names, rows=(i * n_m + k).ravel(),
                                  cols=(i * n_a + j).ravel())
        if self.lag_names:
            # R_X(a, j) couples the azimuths of one radial station through D
            index = np.arange(n_az * n_a).reshape(n_az, n_a)
            rows = np.repeat(index[:, None, :], n_az, axis=1).ravel()
            cols = np.repeat(index[None, :, :], n_az, axis=0).ravel()
            for name in self.lag_names:
                self.declare_partials(name, [name] + self.point_inputs, rows=rows, cols=cols)
                self.declare_partials(name, [out] + [f"aero_{k}" for k in AERO_SHAPES] + list(pr.AERO_SCALARS))
                # each point (a, j) of a lag state sees its own station's planform only
                self.declare_partials(name, list(pr.PLANFORM_FIELDS), rows=np.arange(n_az * n_a),
                                      cols=np.tile(np.arange(n_a), n_az))

    # -- evaluation --------------------------------------------------------------------------

    def _coordinates(self, q):
        return np.stack([q, self.D @ q, self.D2 @ q])

    def _point_values(self, inputs, coordinates, outputs=None):
        shapes = {kind: inputs[f"aero_{kind}"] for kind in AERO_SHAPES}
        fields = pr.modal_fields(coordinates, shapes, RESPONSE_FIELDS)
        point = {name: value.ravel() for name, value in fields.items()}
        point.update({name: pr.over_azimuth(inputs[name], self.grid.num_azimuth) for name in pr.PLANFORM_FIELDS})
        point.update({name: inputs[name].ravel() for name in self.point_inputs})
        point.update({name: outputs[name].ravel() for name in self.lag_names})
        scalars = {name: inputs[name][0] for name in pr.AERO_SCALARS}
        return shapes, point, scalars

    def chord_grid(self, inputs):
        """The chord (m) at every point of the grid, (num_azimuth, num_points)."""
        return np.broadcast_to(inputs["chord"], self.grid.shape)

    def _loads(self, values):
        return pr.aero_loads(values, values, self.grid, self.section, second_order=False)

    def apply_nonlinear(self, inputs, outputs, residuals):
        for name, value in self._state_residuals(inputs, outputs).items():
            residuals[name] = value

    def _state_residuals(self, inputs, outputs):
        """Residuals of the modal equations and, with ``unsteady``, of the lag states."""
        q = outputs["modal_coordinates"]
        coordinates = self._coordinates(q)
        shapes, point, scalars = self._point_values(inputs, coordinates, outputs)
        loads = self._loads({**point, **scalars})
        omega = scalars["rotor_speed"]
        Q = self._generalized(loads, shapes, q, inputs["aero_lag_shortening"])
        result = {"modal_coordinates": modal_residual(
            coordinates, Q, inputs["frequencies_per_rev"], inputs["modal_damping"], inputs["coriolis"],
            inputs["precone_coupling"], inputs["precone_load"], omega, self.grid.precone)}
        if self.lag_names:
            shape = self.grid.shape
            states = np.stack([outputs[name] for name in self.lag_names])
            lag = unsteady.lag_residuals(states, loads["alpha_qs"].reshape(shape), loads["velocity"].reshape(shape),
                                         loads["mach"].reshape(shape), self.chord_grid(inputs), omega, self.D)
            result.update(zip(self.lag_names, lag))
        return result

    def _generalized(self, loads, shapes, q, G):
        """Q_ik = sum_j dr_j (f_z W + f_y V + m_x Phi + f_x du/dq_k), with the radial airload
        working through the lagwise foreshortening, du/dq_k = -(G q)_k (moderate-deflection
        ordering, see ``periodic_response.aero_loads``)."""
        shape = self.grid.shape
        w = self.grid.weight
        Q = sum((loads[load].reshape(shape) * w) @ shapes[kind].T for load, kind in pr.VIRTUAL_WORK)
        return Q - np.einsum("ij,jlk,il->ik", loads["f_x"].reshape(shape) * w, G, q)

    # -- derivatives -------------------------------------------------------------------------

    def _sensitivities(self, inputs, outputs):
        """Point-wise airload partials and their chain to the modal coordinates and shapes."""
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        shape, w = self.grid.shape, self.grid.weight
        q = outputs["modal_coordinates"]
        coordinates = self._coordinates(q)
        shapes, point, scalars = self._point_values(inputs, coordinates, outputs)
        flow_out = ["alpha_qs", "velocity", "mach"] if self.lag_names else []
        loads_out = [load for load, _ in pr.VIRTUAL_WORK] + ["f_x"] + flow_out
        G = inputs["aero_lag_shortening"]
        H = -np.einsum("il,jlk->ikj", q, G) * w                 # dr_j du(i, j)/dq_k
        cs_scalars = {name: scalars[name] for name in pr.CS_SCALARS}
        fixed = {name: value for name, value in scalars.items() if name not in cs_scalars}
        fixed["twist"] = point.pop("twist")              # its partials are the pitch's
        d = stationwise.pointwise_complex_step(lambda v: self._loads({**v, **fixed}), point, cs_scalars, loads_out)
        point["twist"] = fixed["twist"]
        pr.derived_scalar_partials(d, loads_out, self.grid)
        base = self._loads({**point, **scalars})

        d_coord = np.zeros((3, n_az, n_m, n_m))                  # dQ_ik / d coordinates[o](i, l)
        d_shape = {kind: np.zeros((n_az, n_m, n_m, shape[1])) for kind in AERO_SHAPES}   # (i, k, l, j)
        for load, kind in pr.VIRTUAL_WORK:
            field_partials = {name: d[load, name].reshape(shape) for name, _, _ in RESPONSE_FIELDS}
            dc, ds = pr.chain_to_modes(field_partials, RESPONSE_FIELDS, shapes, coordinates)
            weighted = shapes[kind] * w                                               # (k, j)
            d_coord += np.einsum("kj,oijl->oikl", weighted, dc)
            for skind, value in ds.items():
                d_shape[skind] += np.einsum("kj,ijl->iklj", weighted, value)
            # the shape the load works on: dQ_ik/dS(k', j) = delta_kk' dr_j load(i, j)
            direct = base[load].reshape(shape) * w
            d_shape[kind] += np.einsum("kK,ij->ikKj", np.eye(n_m), direct)
        # the radial airload through the foreshortening
        field_partials = {name: d["f_x", name].reshape(shape) for name, _, _ in RESPONSE_FIELDS}
        dc, ds = pr.chain_to_modes(field_partials, RESPONSE_FIELDS, shapes, coordinates)
        d_coord += np.einsum("ikj,oijl->oikl", H, dc)
        for skind, value in ds.items():
            d_shape[skind] += np.einsum("ikj,ijl->iklj", H, value)
        fx = base["f_x"].reshape(shape) * w
        d_coord[0] -= np.einsum("ij,jlk->ikl", fx, G)
        return SimpleNamespace(inputs=inputs, q=q, coordinates=coordinates, shapes=shapes, scalars=scalars, d=d,
                               base=base, G=G,
                               H=H, fx=fx, d_coord=d_coord, d_shape=d_shape, omega=scalars["rotor_speed"])

    def _point_coupling(self, state, name):
        """dR_ik/d(point input)(i, j), shape (n_az, n_m, n_a)."""
        shape, w = self.grid.shape, self.grid.weight
        d, shapes = state.d, state.shapes
        value = sum(shapes[kind][None, :, :] * (d[load, name].reshape(shape) * w)[:, None, :]
                    for load, kind in pr.VIRTUAL_WORK) + state.H * d["f_x", name].reshape(shape)[:, None, :]
        return -value / state.omega**2

    def linearize(self, inputs, outputs, partials):
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        shape, w = self.grid.shape, self.grid.weight
        state = self._sensitivities(inputs, outputs)
        q, coordinates, shapes, d, base = state.q, state.coordinates, state.shapes, state.d, state.base
        G, H, fx, d_coord, d_shape, omega = state.G, state.H, state.fx, state.d_coord, state.d_shape, state.omega
        beta = self.grid.precone

        q1 = coordinates[1]
        size = n_az * n_m
        partials["modal_coordinates", "modal_coordinates"] = modal_jacobian(
            self.D, self.D2, coordinates, d_coord, inputs["frequencies_per_rev"], inputs["modal_damping"],
            inputs["coriolis"], inputs["precone_coupling"], omega, beta)

        for kind in AERO_SHAPES:
            partials["modal_coordinates", f"aero_{kind}"] = -(d_shape[kind] / omega**2).reshape(size, -1)
        for name in pr.AERO_SCALARS:
            dQ = sum((d[load, name].reshape(shape) * w) @ shapes[kind].T for load, kind in pr.VIRTUAL_WORK)
            dQ = dQ + np.einsum("ikj,ij->ik", H, d["f_x", name].reshape(shape))
            value = -dQ / omega**2
            if name == "rotor_speed":
                Q = self._generalized(base, shapes, q, G)
                value = value + 2.0 * Q / omega**3 - q1 @ inputs["modal_damping"].T / omega**2
            partials["modal_coordinates", name] = value.ravel()
        for name in self.point_inputs + self.lag_names:
            # dR_ik / d input(i, j) = -dr_j sum_loads S_load(k, j) d load(i, j) / d input / Omega^2
            partials["modal_coordinates", name] = self._point_coupling(state, name).ravel()
        for name in pr.PLANFORM_FIELDS:
            # a station's planform is the same at every azimuth: one column per station
            partials["modal_coordinates", name] = self._point_coupling(state, name).reshape(size, -1)
        partials["modal_coordinates", "aero_lag_shortening"] = np.repeat(
            (np.einsum("ij,il->ijl", fx, q) / omega**2).reshape(n_az, 1, -1), n_m, axis=1).ravel()
        partials["modal_coordinates", "frequencies_per_rev"] = (2.0 * inputs["frequencies_per_rev"] * q).ravel()
        # Sparse (one mode k per row): see setup_partials for the patterns.
        partials["modal_coordinates", "modal_damping"] = np.repeat(q1[:, None, :], n_m, axis=1).ravel() / omega
        partials["modal_coordinates", "coriolis"] = np.repeat(
            (-2.0 * np.einsum("il,in->iln", q, q1)).reshape(n_az, 1, -1), n_m, axis=1).ravel()
        partials["modal_coordinates", "precone_coupling"] = -2.0 * np.sin(beta) * np.repeat(
            q1[:, None, :], n_m, axis=1).ravel()
        if self.lag_names:
            self._lag_partials(inputs, outputs, partials, d, base, shapes, coordinates, omega)

    def _lag_partials(self, inputs, outputs, partials, d, base, shapes, coordinates, omega):
        """Partials of the lag-state residuals ``R = Omega D X + b beta^2 (2U/c) X - A Omega D alpha_qs``
        (``unsteady.lag_residuals``), through the flow at every point."""
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        shape = self.grid.shape
        n_a = shape[1]
        D, D2 = self.D, self.D2
        mach = base["mach"].reshape(shape)
        velocity = base["velocity"].reshape(shape)
        capped = mach < 0.95
        beta2 = 1.0 - np.minimum(mach, 0.95) ** 2
        chord = self.chord_grid(inputs)
        flow = {}                           # quantity -> (d/dq (a, j, b, l), d/dshape kind (a, j, l))
        for quantity in ("alpha_qs", "velocity", "mach"):
            field_partials = {name: d[quantity, name].reshape(shape) for name, _, _ in RESPONSE_FIELDS}
            dc, ds = pr.chain_to_modes(field_partials, RESPONSE_FIELDS, shapes, coordinates)
            to_q = (np.einsum("ab,ajl->ajbl", np.eye(n_az), dc[0]) + np.einsum("ab,ajl->ajbl", D, dc[1])
                    + np.einsum("ab,ajl->ajbl", D2, dc[2]))
            flow[quantity] = (to_q, ds)
        eye = np.eye(n_az)
        for name, a, b in zip(self.lag_names, unsteady.A_COEFFICIENTS, unsteady.B_COEFFICIENTS):
            X = outputs[name]
            gain = b * 2.0 * X / chord                                             # d decay-term / d(beta^2 U)
            e_u = gain * beta2
            e_m = gain * velocity * np.where(capped, -2.0 * mach, 0.0)
            decay = b * beta2 * 2.0 * velocity / chord
            own = omega * D[:, :, None] + eye[:, :, None] * decay[:, None, :]        # (a, c, j)
            partials[name, name] = own.ravel()
            lift_lag = -a * omega                                                   # times D acting on alpha_qs
            dq = (e_u[:, :, None, None] * flow["velocity"][0] + e_m[:, :, None, None] * flow["mach"][0]
                  + lift_lag * np.einsum("ac,cjbl->ajbl", D, flow["alpha_qs"][0]))
            partials[name, "modal_coordinates"] = dq.reshape(n_az * n_a, -1)
            for kind in AERO_SHAPES:
                local = np.zeros((n_az, n_a, n_m))
                for quantity, coefficient in (("velocity", e_u), ("mach", e_m)):
                    if kind in flow[quantity][1]:
                        local += coefficient[:, :, None] * flow[quantity][1][kind]
                if kind in flow["alpha_qs"][1]:
                    local += lift_lag * np.einsum("ac,cjl->ajl", D, flow["alpha_qs"][1][kind])
                value = np.zeros((n_az, n_a, n_m, n_a))
                value[:, np.arange(n_a), :, np.arange(n_a)] = local.transpose(1, 0, 2)
                partials[name, f"aero_{kind}"] = value.reshape(n_az * n_a, -1)
            alpha = base["alpha_qs"].reshape(shape)
            for scalar in pr.AERO_SCALARS:
                value = (e_u * d["velocity", scalar].reshape(shape) + e_m * d["mach", scalar].reshape(shape)
                         + lift_lag * D @ d["alpha_qs", scalar].reshape(shape))
                if scalar == "rotor_speed":
                    value = value + D @ X - a * D @ alpha
                partials[name, scalar] = value.ravel()
            for point in self.point_inputs:
                partials[name, point] = (lift_lag * D[:, :, None] * d["alpha_qs", point].reshape(shape)[None, :, :]
                                         ).ravel()
            for field in pr.PLANFORM_FIELDS:
                value = (e_u * d["velocity", field].reshape(shape) + e_m * d["mach", field].reshape(shape)
                         + lift_lag * D @ d["alpha_qs", field].reshape(shape))
                if field == "chord":
                    value = value - decay * X / chord                   # the decay rate 2 b beta^2 U / c
                partials[name, field] = value.ravel()

    # -- stability ------------------------------------------------------------------------------

    def perturbation_system(self, inputs, outputs):
        """The blade equations linearized about the periodic response, as the first-order system
        ``z' = A(psi) z`` (``' = d/dpsi``) at the collocation azimuths.

        States: the modal coordinates' perturbations and rates ``[dq, dq']`` and, with
        ``unsteady``, the lag states' perturbations at every aerodynamic point. The inflow is
        frozen at its periodic value (its perturbations are not states). Returns
        ``(A (n_az, n, n), labels)`` with ``labels`` naming each state (``("q", k)``,
        ``("rate", k)``, ``("lag_state_1", j)``, ...).
        """
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        state = self._sensitivities(inputs, outputs)
        K, C, M = perturbation_matrices(state.coordinates, state.d_coord, inputs["frequencies_per_rev"],
                                        inputs["modal_damping"], inputs["coriolis"], inputs["precone_coupling"],
                                        state.omega, self.grid.precone)
        eye = np.eye(n_m)
        M_inv = np.linalg.inv(M)
        n_lag = len(self.lag_names) * self.grid.num_points
        n = 2 * n_m + n_lag
        A = np.zeros((n_az, n, n))
        A[:, :n_m, n_m:2 * n_m] = eye
        A[:, n_m:2 * n_m, :n_m] = -M_inv @ K
        A[:, n_m:2 * n_m, n_m:2 * n_m] = -M_inv @ C
        labels = [("q", k) for k in range(n_m)] + [("rate", k) for k in range(n_m)]
        if self.lag_names:
            self._lag_rows(A, state, outputs, M_inv, K, C, labels)
        return A, labels

    def _lag_rows(self, A, state, outputs, M_inv, K, C, labels):
        """Rows of the lag-state perturbations: ``dX' = -(decay/Omega) dX - (X/Omega) d(decay)
        + A_i d(alpha_qs)'``, with ``d(alpha_qs)`` from the modal perturbations (no dependence on
        accelerations) and ``dq''`` from the modal rows."""
        n_m = self.options["num_modes"]
        shape, n_a = self.grid.shape, self.grid.num_points
        omega, d, base = state.omega, state.d, state.base
        flow = {}
        for quantity in ("alpha_qs", "velocity", "mach"):
            field_partials = {name: d[quantity, name].reshape(shape) for name, _, _ in RESPONSE_FIELDS}
            dc, _ = pr.chain_to_modes(field_partials, RESPONSE_FIELDS, state.shapes, state.coordinates)
            flow[quantity] = dc                                              # (3, n_az, n_a, n_m)
        if np.abs(flow["alpha_qs"][2]).max() > 0.0:
            raise RuntimeError("the circulatory angle depends on accelerations: not a first-order lag system")
        rate = lambda P: np.einsum("ab,bjl->ajl", self.D, P)                # d/dpsi of sampled coefficients
        a0, a1 = flow["alpha_qs"][0], flow["alpha_qs"][1]
        mach, velocity = base["mach"].reshape(shape), base["velocity"].reshape(shape)
        beta2 = 1.0 - np.minimum(mach, 0.95) ** 2
        chord = self.chord_grid(state.inputs)
        E = [self._point_coupling(state, name) for name in self.lag_names]  # (n_az, n_m, n_a) each
        for name in self.lag_names:
            labels += [(name, j) for j in range(n_a)]
        start = 2 * n_m
        for m, (name, a, b) in enumerate(zip(self.lag_names, unsteady.A_COEFFICIENTS, unsteady.B_COEFFICIENTS)):
            X = outputs[name]
            gain_u = b * beta2 * 2.0 / chord
            gain_m = b * 2.0 * velocity / chord * np.where(mach < 0.95, -2.0 * mach, 0.0)
            decay = b * beta2 * 2.0 * velocity / chord
            rows = slice(start + m * n_a, start + (m + 1) * n_a)
            drift = -(X / omega)[:, :, None]
            to_q = drift * (gain_u[:, :, None] * flow["velocity"][0] + gain_m[:, :, None] * flow["mach"][0]) \
                + a * (rate(a0) - np.einsum("ajl,alk->ajk", a1, M_inv @ K))
            to_rate = drift * (gain_u[:, :, None] * flow["velocity"][1] + gain_m[:, :, None] * flow["mach"][1]) \
                + a * (a0 + rate(a1) - np.einsum("ajl,alk->ajk", a1, M_inv @ C))
            A[:, rows, :n_m] = to_q
            A[:, rows, n_m:2 * n_m] = to_rate
            for mm, E_mm in enumerate(E):
                cols = slice(start + mm * n_a, start + (mm + 1) * n_a)
                block = -a * np.einsum("ajl,alk->ajk", a1, M_inv @ E_mm)
                if mm == m:
                    block = block - np.einsum("aj,jk->ajk", decay / omega, np.eye(n_a))
                A[:, rows, cols] = block
            # the modal rows' coupling to the lag states
            A[:, n_m:2 * n_m, rows] = -M_inv @ E[m]
