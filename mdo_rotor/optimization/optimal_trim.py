"""Optimal trim of a vehicle (Schank 2008, ch. 3): minimum power over rotor speed (and flight
speed) subject to the trim equations, set up for ``GRGDriver`` (the trim unknowns as dependent
design variables, the equations as equality constraints) or for SLSQP, nested (the vehicle
trimmed by the model's own Newton inside every evaluation) or all at once (trim unknowns and
equations handed to SLSQP).

The blade-loading limit of the thesis (Eq. 3.26, ref. 67),

    CT/sigma <= (CT/sigma)_0 + 0.12 mu - 0.15 mu^2,

is the optional inequality constraint ``ct_sigma_margin <= 0``.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..components.trim.vehicle_trim_comps import VEHICLE_VARIABLES, vehicle_trim
from ..models.trimmed_vehicle import TrimmedVehicleGroup
from ..specs import VehicleSpec
from .grg import GRGDriver

FORMULATIONS = ("grg", "slsqp_nested", "slsqp_all_at_once")
CT_SIGMA_MARGIN_REF = 0.01      # constraint scaling: a GRG slack of 1 is a CT/sigma margin of 0.01
# bounds of the trim unknowns as dependent design variables (rad; thrusts in weights)
UNKNOWN_BOUNDS = {"collective": (-0.6, 1.0), "cyclic_cos": (-0.6, 0.6), "cyclic_sin": (-0.6, 0.6),
                  "rotor_speed": (0.3, 2.0)}


def native_trim(vehicle: VehicleSpec, values: dict, outputs=(), **group_options) -> dict:
    """The trim unknowns at ``values`` (flight_speed, rotor_speed, ...) by the Newton-trimmed
    vehicle (the thesis' native trim before the optimization starts), and the named
    ``outputs`` there. Raises ``om.AnalysisError`` where the vehicle has no trim."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("vehicle", TrimmedVehicleGroup(vehicle=vehicle, **group_options), promotes=["*"])
    problem.setup()
    for name, value in values.items():
        problem.set_val(name, value)
    problem.run_model()
    return {name: float(problem.get_val(name)[0]) for name in (*vehicle_trim(vehicle), *outputs)}


def optimal_trim_problem(vehicle: VehicleSpec, independents: dict, formulation: str = "grg", *,
                         fixed: dict | None = None, ct_sigma_limit: float | None = None,
                         rotor_speed_dependent: bool = False, objective: str = "power", objective_ref: float = 1e6,
                         driver_options: dict | None = None, recorder=None, **group_options) -> om.Problem:
    """A set-up problem minimising ``objective`` (W) of ``vehicle`` over the ``independents``
    (name -> (lower, upper) in SI units: ``flight_speed``, ``rotor_speed``), with the other
    inputs ``fixed`` (name -> value).

    ``formulation``: ``"grg"`` (``GRGDriver``; the trim unknowns are dependent design
    variables, and with ``rotor_speed_dependent`` the rotor speed too, for the slack equality of
    the blade-loading limit), ``"slsqp_nested"`` (SLSQP over the independents, the vehicle
    trimmed inside by Newton) or ``"slsqp_all_at_once"`` (SLSQP over independents and trim
    unknowns with the trim equations as equality constraints). ``ct_sigma_limit`` adds the
    blade-loading limit with ``(CT/sigma)_0`` (Eq. 3.26), a constraint ``ct_sigma_margin <= 0``
    (scaled by ``CT_SIGMA_MARGIN_REF``). Starting values of the trim unknowns must be set (``native_trim``) for
    the GRG and all-at-once formulations. The driver gets ``driver_options``.
    """
    if formulation not in FORMULATIONS:
        raise ValueError(f"unknown formulation {formulation!r}; choose from {FORMULATIONS}")
    unknown_names = [n for n in independents if n not in ("flight_speed", "rotor_speed")]
    if unknown_names:
        raise ValueError(f"independent variables {unknown_names} are not flight_speed or rotor_speed")
    if rotor_speed_dependent and (formulation != "grg" or "rotor_speed" in independents or ct_sigma_limit is None):
        raise ValueError("rotor_speed_dependent needs the GRG formulation, the blade-loading limit and the rotor "
                         "speed left out of the independents")
    trim = vehicle_trim(vehicle)
    by_driver = formulation != "slsqp_nested"
    problem = om.Problem(reports=False)
    model = problem.model
    model.add_subsystem("vehicle", TrimmedVehicleGroup(vehicle=vehicle, trim_by="driver" if by_driver else "newton",
                                                       warm_start=True, **group_options), promotes=["*"])
    if ct_sigma_limit is not None:
        model.add_subsystem("loading_limit", om.ExecComp(
            "ct_sigma_margin = CT_sigma - (limit_0 + 0.12*advance_ratio - 0.15*advance_ratio**2)",
            limit_0={"val": ct_sigma_limit}), promotes=["*"])
        model.add_constraint("ct_sigma_margin", upper=0.0, ref=CT_SIGMA_MARGIN_REF)
    for name, (lower, upper) in independents.items():
        model.add_design_var(name, lower=lower, upper=upper)
    dependent = []
    if by_driver:
        weight = vehicle.gross_weight
        for name in trim:
            if name in VEHICLE_VARIABLES:
                low, high = VEHICLE_VARIABLES[name][1:3]
                scale = weight if VEHICLE_VARIABLES[name][0] == "N" else 1.0
            else:
                low, high = UNKNOWN_BOUNDS[name]
                scale = vehicle.main_rotor.rotor_speed if name == "rotor_speed" else 1.0
            model.add_design_var(name, lower=low * scale, upper=high * scale)
            dependent.append(name)
        for equation in trim.values():
            model.add_constraint(f"trim_{equation}", equals=0.0)
        if rotor_speed_dependent:
            low, high = UNKNOWN_BOUNDS["rotor_speed"]
            model.add_design_var("rotor_speed", lower=low * vehicle.main_rotor.rotor_speed,
                                 upper=high * vehicle.main_rotor.rotor_speed)
            dependent.append("rotor_speed")
    model.add_objective(objective, ref=objective_ref)
    if formulation == "grg":
        options = {"dependent": dependent, "inequality": "slack" if rotor_speed_dependent else "penalty"}
        options.update(driver_options or {})
        problem.driver = GRGDriver(**options)
    else:
        problem.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-8, maxiter=200, disp=False)
        for key, value in (driver_options or {}).items():
            problem.driver.options[key] = value
    if recorder is not None:
        problem.driver.add_recorder(recorder)
    problem.setup()
    for name, value in (fixed or {}).items():
        problem.set_val(name, value)
    return problem


def model_evaluations(problem: om.Problem) -> int:
    """Model evaluations so far (every nonlinear solve of the model, finite differences included)."""
    return int(problem.model.iter_count)


def result_summary(problem: om.Problem, names=("power", "flight_speed", "rotor_speed", "CT_sigma")) -> dict:
    """Values at the model's current point (SI) and the evaluation count."""
    summary = {name: float(np.atleast_1d(problem.get_val(name))[0]) for name in names}
    summary["model_evaluations"] = model_evaluations(problem)
    return summary
