"""Aeroelastic stability of the trimmed periodic response: Floquet analysis (constant-coefficient
eigenanalysis in hover and axial flight)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from scipy.optimize import linear_sum_assignment

from . import floquet
from .blade_response_comp import BladeResponseComp, declare_grid_options


class FloquetStabilityComp(om.ExplicitComponent):
    """Characteristic exponents of the blade equations linearized about the periodic response
    (``BladeResponseComp.perturbation_system``): modal coordinates and rates, and with
    ``unsteady`` the attached-flow lag states; the inflow frozen at its periodic value.

    A time-invariant system (hover, axial flight) is solved by its eigenvalues; otherwise the
    transition matrix over one revolution gives the exponents with their frequencies resolved
    against the azimuth-averaged system (:mod:`floquet`). Each mode of the modal basis is
    assigned the aeroelastic mode it participates in most (a linear assignment on the eigenvector
    shares), so output ``k`` follows mode ``k`` of the basis:

    - ``real_part_per_rev`` (k): decay rate sigma over the rotor speed (negative: stable);
    - ``frequency_per_rev`` (k): damped frequency omega over the rotor speed;
    - ``damping_ratio`` (k): ``-sigma/sqrt(sigma^2 + omega^2)``;
    - ``least_damping_ratio`` and ``lag_damping_ratio`` (the least-damped lag mode, with
      ``mode_types``).

    Inputs are those of ``BladeResponseComp`` and its converged states. Partials by finite
    differences (an eigensolver cannot be complex-stepped): one analysis per input entry, so
    studies with few design variables should take total derivatives by finite differences of the
    whole model (``approx_totals``) instead.
    """

    def initialize(self):
        declare_grid_options(self.options)
        self.options.declare("mode_types", default=None, allow_none=True, recordable=False,
                             desc="flap / lag / torsion of each mode of the basis: a tuple, a callable "
                                  "returning it, or None for the discrete input mode_types")
        self.options.declare("steps_per_sample", types=int, default=4, lower=1, desc="Magnus steps per azimuth step")

    def setup(self):
        keys = ("rotor", "num_azimuth", "num_radial", "num_modes", "camber", "unsteady", "tip_loss_factor")
        self.equations = BladeResponseComp(**{key: self.options[key] for key in keys})
        self.equations.setup_geometry()
        self.equations.add_response_inputs(self)
        n_az, n_m = self.options["num_azimuth"], self.options["num_modes"]
        self.add_input("modal_coordinates", val=np.zeros((n_az, n_m)), desc="periodic modal coordinates")
        for name in self.equations.lag_names:
            self.add_input(name, val=np.zeros(self.equations.grid.shape), units="rad", desc=f"periodic {name}")
        if self.options["mode_types"] is None:
            self.add_discrete_input("mode_types", val=("flap",) * n_m, desc="dominant motion of each mode")
        for name, desc in (("real_part_per_rev", "real part of the characteristic exponent over rotor speed"),
                           ("frequency_per_rev", "damped frequency over rotor speed"),
                           ("damping_ratio", "damping ratio -sigma/|lambda|")):
            self.add_output(name, val=np.zeros(n_m), desc=desc)
        self.add_output("least_damping_ratio", val=0.0, desc="smallest damping ratio of the modes")
        self.add_output("lag_damping_ratio", val=0.0, desc="damping ratio of the least-damped lag mode")
        self.declare_partials("*", "*", method="fd", step=1e-6, step_calc="rel_avg")

    def analyse(self, inputs, discrete_inputs=None):
        """Exponents (per rev) assigned to the modes of the basis, and the full set."""
        n_m = self.options["num_modes"]
        values = {name: inputs[name] for name in inputs}
        A, labels = self.equations.perturbation_system(values, values)
        self.time_invariant = floquet.is_time_invariant(A)
        exponents, vectors = floquet.characteristic_exponents(A, self.options["steps_per_sample"])
        # share of each mode's displacement in each eigenvector (rates scaled by |lambda| to
        # displacement units), out of the whole vector: an aerodynamic lag-state eigenvector has
        # a small share in every mode
        scale = np.maximum(np.abs(exponents), 1e-6)
        share = np.abs(vectors[:n_m]) ** 2 + np.abs(vectors[n_m:2 * n_m] / scale) ** 2
        total = share.sum(axis=0) + (np.abs(vectors[2 * n_m:]) ** 2).sum(axis=0)
        share = share / np.maximum(total, 1e-300)
        candidates = np.nonzero(exponents.imag >= -1e-9)[0]
        rows, cols = linear_sum_assignment(-share[:, candidates])
        assigned = np.empty(n_m, dtype=complex)
        assigned[rows] = exponents[candidates[cols]]
        return assigned, exponents

    def types(self, discrete_inputs=None) -> tuple:
        """Flap / lag / torsion of each mode of the basis (empty when unknown)."""
        types = self.options["mode_types"]
        if callable(types):
            return tuple(types())
        if types is None:
            return tuple(discrete_inputs["mode_types"]) if discrete_inputs else ()
        return tuple(types)

    def compute(self, inputs, outputs, discrete_inputs=None, discrete_outputs=None):
        assigned, _ = self.analyse(inputs)
        sigma, omega = assigned.real, assigned.imag
        ratio = -sigma / np.maximum(np.abs(assigned), 1e-300)
        outputs["real_part_per_rev"] = sigma
        outputs["frequency_per_rev"] = omega
        outputs["damping_ratio"] = ratio
        outputs["least_damping_ratio"] = ratio.min()
        lag = [ratio[k] for k, kind in enumerate(self.types(discrete_inputs)) if kind == "lag"]
        outputs["lag_damping_ratio"] = min(lag) if lag else ratio.min()
