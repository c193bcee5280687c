"""Rotor performance in hover and axial flight by BEMT, with the collective trimmed to a target."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..components.aerodynamics import bemt
from ..components.aerodynamics.bemt_comps import (
    KERNEL_OPTIONS,
    PLANFORM,
    BEMTInflowComp,
    BEMTPerformanceComp,
    declare_bemt_options,
    geometry_with,
    performance,
)
from ..components.planform.parameterization_comps import add_parameterizations

TRIM_TARGETS = {"thrust": "N", "CT_sigma": None, "CP_sigma": None, "power": "W"}


class RotorPerformanceGroup(om.Group):
    """BEMT of one rotor (``BEMTInflowComp`` + ``BEMTPerformanceComp``).

    Promoted inputs: ``rotor_speed``, ``axial_speed``, ``density``, ``speed_of_sound``, the
    planform at the annulus midpoints (``chord`` m, ``twist``, ``sweep`` rad, the rotor file's by
    default, or fed by the ``planform`` parameterizations: field -> component of
    ``components.planform.parameterization_comps``, whose parameters are promoted as
    ``<field>_<parameter>``) and, unless trimmed, ``collective``. With ``trim_to`` set to ``thrust``, ``CT_sigma``, ``CP_sigma`` or
    ``power``, a balance makes ``collective`` an implicit output that meets the input
    ``<trim_to>_target``, solved by Newton (the inflow component converging itself at every
    iteration) from a bracketed starting collective; untrimmed, the inflow is solved once. Total
    derivatives through the trimmed state come from a direct linear solve.
    """

    def initialize(self):
        declare_bemt_options(self)
        self.options.declare("trim_to", default=None, values=(None, *TRIM_TARGETS),
                             desc="quantity the collective is trimmed to")
        self.options.declare("solidity", types=float, default=None, allow_none=True,
                             desc="solidity for CT/sigma and CP/sigma (default: the rotor's)")
        self.options.declare("collective_guess", types=float, default=0.15, desc="initial collective (rad)")
        self.options.declare("planform", types=dict, default={}, recordable=False,
                             desc="field (chord, twist, sweep) -> parameterization component")

    def setup(self):
        shared = {key: self.options[key] for key in ("rotor", "num_radial", *KERNEL_OPTIONS)}
        if self.options["planform"]:
            geometry = bemt.geometry_of(self.options["rotor"], self.options["num_radial"])
            add_parameterizations(self, self.options["planform"], geometry.r / geometry.radius,
                                  {name: getattr(geometry, name) for name in PLANFORM})
        self.add_subsystem("inflow", BEMTInflowComp(**shared), promotes_inputs=["*"], promotes_outputs=["phi"])
        self.add_subsystem("performance", BEMTPerformanceComp(**shared, solidity=self.options["solidity"]),
                           promotes=["*"])
        target = self.options["trim_to"]
        if target is not None:
            balance = om.BalanceComp()
            balance.add_balance("collective", units="rad", val=self.options["collective_guess"],
                                lhs_name=target, rhs_name=f"{target}_target", eq_units=TRIM_TARGETS[target],
                                normalize=True, lower=-0.6, upper=1.2)
            self.add_subsystem("trim", balance, promotes=["*"])
        if target is None:
            # The inflow component converges itself; its errors (no thrusting solution) surface as they are.
            self.nonlinear_solver = om.NonlinearRunOnce()
            self.linear_solver = om.DirectSolver()
            return
        newton = om.NewtonSolver(solve_subsystems=True, maxiter=30, atol=1e-9, rtol=1e-9, iprint=-1)
        newton.options["err_on_non_converge"] = True
        # Bounds only: with the inflow re-solved inside every iteration the Newton step on the
        # collective is exact to first order, and an Armijo search on the stale inflow residuals
        # needlessly halves it.
        newton.linesearch = om.BoundsEnforceLS(iprint=-1)
        self.nonlinear_solver = newton
        self.linear_solver = om.DirectSolver()

    def configure(self):
        if self.options["trim_to"] is None:
            self.set_input_defaults("collective", self.options["collective_guess"], units="rad")

    def guess_nonlinear(self, inputs, outputs, residuals):
        """Start Newton near the trimmed collective: bracket the target over the collective range
        with the numpy kernels (a few milliseconds each) and interpolate."""
        target = self.options["trim_to"]
        # The residuals are those of the previous solve (zero before the first one): keep a
        # converged collective as the start of the next solve, bracket otherwise.
        if target is None or (getattr(self, "_solved_before", False) and abs(residuals["collective"][0]) < 1e-3):
            return
        self._solved_before = True
        comp = self.inflow
        # The parameterizations sit inside this Newton group and have not run before its first
        # guess: the planform from their kernels at the current parameters.
        planform = {name: inputs[f"performance.{name}"] for name in PLANFORM}
        for field, parameterization in self.options["planform"].items():
            planform[field] = parameterization.values_at(
                {name: inputs[f"{field}_parameterization.{name}"] for name in parameterization.PARAMETERS})
        geometry = geometry_with(comp.geometry, planform)
        scalars = {name: inputs[f"performance.{name}"][0]
                   for name in ("rotor_speed", "axial_speed", "density", "speed_of_sound")}
        wanted = inputs[f"trim.{target}_target"][0]
        options = {key: comp.options[key] for key in KERNEL_OPTIONS}
        solidity = self.performance.solidity

        def miss(collective):
            try:
                phi = bemt.solve_inflow(geometry, collective, scalars["rotor_speed"], scalars["axial_speed"],
                                        scalars["speed_of_sound"], options)
            except ValueError:
                return -np.inf
            values, _ = performance(geometry, phi, collective, scalars["rotor_speed"], scalars["axial_speed"],
                                    scalars["density"], scalars["speed_of_sound"], options, solidity)
            return values[target] - wanted

        grid = np.linspace(-0.5, 1.15, 34)
        misses = np.array([miss(c) for c in grid])
        crossing = np.nonzero((misses[:-1] < 0.0) & (misses[1:] >= 0.0))[0]
        if crossing.size:
            i = crossing[0]
            outputs["collective"] = grid[i] - misses[i] * (grid[i + 1] - grid[i]) / (misses[i + 1] - misses[i])
