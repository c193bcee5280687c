"""Whether a trimmed state lies inside the rotorcraft's envelope: controls and attitudes within
the limits of the rotor and vehicle files (``mdo_rotor.specs.limits``), the elevator within its
travel and the auxiliary thrust within its maximum (either way: a braking propulsor pulls back).

A Newton solve can "converge" to an equilibrium no rotorcraft reaches (43 deg of collective, a
22 deg nose-down attitude): its residuals are zero, but the state is outside the envelope where
the model means anything. :class:`EnvelopeMarginsComp` gives the margins as outputs of the
trimmed groups (constraints for a driver: all >= 0), and the analyses report a trim with a
negative margin as not converged, naming the control (:func:`envelope_violations`).

Margins are dimensionless and smooth: for the collective range [lo, hi],
``(theta_0 - lo) / (hi - lo)`` and ``(hi - theta_0) / (hi - lo)``; for a magnitude limit L on a
value x (cyclic sqrt(theta_1c^2 + theta_1s^2), attitudes, shaft tilt, elevator, auxiliary thrust)
``1 - (x / L)^2``, which is differentiable where ``|x|`` is not.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import openmdao.api as om


@dataclass(frozen=True)
class Limit:
    """One margin: ``kind`` "lower"/"upper" (a range on one input) or "magnitude" (of the inputs
    together), its bound(s) and the file field that sets it."""

    name: str
    inputs: tuple[str, ...]
    kind: str
    low: float
    high: float
    field: str
    units: str = "rad"


def envelope_limits(rotor, vehicle=None) -> list[Limit]:
    """The limits of a rotor (and its vehicle), in the order of the margins."""
    controls = rotor.control_limits
    where = f"control_limits of rotor '{rotor.name}'"
    limits = [Limit("collective_min", ("collective",), "lower", controls.collective_min, controls.collective_max,
                    where),
              Limit("collective_max", ("collective",), "upper", controls.collective_min, controls.collective_max,
                    where),
              Limit("cyclic", ("cyclic_cos", "cyclic_sin"), "magnitude", 0.0, controls.cyclic, where)]
    if vehicle is None:
        return limits
    attitudes = vehicle.attitude_limits
    where = f"vehicle '{vehicle.name}'"
    limits += [Limit("pitch_attitude", ("pitch_attitude",), "magnitude", 0.0, attitudes.pitch,
                     f"attitude_limits.pitch of {where}"),
               Limit("roll_attitude", ("roll_attitude",), "magnitude", 0.0, attitudes.roll,
                     f"attitude_limits.roll of {where}")]
    if vehicle.tilting_shaft:
        limits.append(Limit("shaft_tilt", ("shaft_tilt",), "magnitude", 0.0, attitudes.shaft_tilt,
                            f"attitude_limits.shaft_tilt of {where}"))
    if vehicle.elevator is not None:
        limits.append(Limit("elevator", ("elevator",), "magnitude", 0.0, vehicle.elevator.max_deflection,
                            f"elevator.max_deflection of {where}"))
    if vehicle.auxiliary_thrust is not None:
        limits.append(Limit("auxiliary_thrust", ("auxiliary_thrust",), "magnitude", 0.0,
                            vehicle.auxiliary_thrust.max_thrust, f"auxiliary_thrust.max_thrust of {where}", "N"))
    return limits


def margin_and_gradient(limit: Limit, values: np.ndarray) -> tuple[float, np.ndarray]:
    """The margin of ``limit`` at ``values`` (of its inputs) and its gradient."""
    if limit.kind == "lower":
        span = limit.high - limit.low
        return (values[0] - limit.low) / span, np.array([1.0 / span])
    if limit.kind == "upper":
        span = limit.high - limit.low
        return (limit.high - values[0]) / span, np.array([-1.0 / span])
    return 1.0 - np.sum(values**2) / limit.high**2, -2.0 * values / limit.high**2


def _shown(value: float, units: str) -> str:
    return f"{np.degrees(value):.4g} deg" if units == "rad" else f"{value:.5g} {units}"


def envelope_violations(value: Callable[[str], float], rotor, vehicle=None) -> list[str]:
    """What lies beyond its limit, one sentence each naming the control (empty inside).

    ``value(name)`` gives the trimmed value (SI, angles in rad) of a promoted variable of the
    trimmed rotor or vehicle group (the inputs of :func:`envelope_limits`).
    """
    found = []
    for limit in envelope_limits(rotor, vehicle):
        values = np.array([value(name) for name in limit.inputs])
        margin, _ = margin_and_gradient(limit, values)
        if margin >= 0.0:
            continue
        if limit.kind in ("lower", "upper"):
            found.append(f"collective {_shown(values[0], 'rad')} is outside its range {_shown(limit.low, 'rad')} "
                         f"to {_shown(limit.high, 'rad')} ({limit.field})")
        else:
            what = "cyclic (magnitude of cyclic_cos and cyclic_sin)" if limit.name == "cyclic" else \
                limit.name.replace("_", " ")
            size = float(np.hypot.reduce(values)) if values.size > 1 else float(values[0])
            found.append(f"{what} {_shown(size, limit.units)} is beyond +-{_shown(limit.high, limit.units)} "
                         f"({limit.field})")
    return found


class EnvelopeMarginsComp(om.ExplicitComponent):
    """Margins of the trimmed controls and attitudes to their limits (see the module docstring):
    output ``envelope_margins``, one per :func:`envelope_limits` entry, in the order of
    ``margin_names``; the state is inside the envelope when every margin is >= 0."""

    def initialize(self):
        self.options.declare("rotor", recordable=False, desc="rotor spec (its control_limits)")
        self.options.declare("vehicle", default=None, allow_none=True, recordable=False,
                             desc="vehicle spec (attitude limits, elevator, auxiliary thrust)")

    def setup(self):
        self.limits = envelope_limits(self.options["rotor"], self.options["vehicle"])
        self.margin_names = tuple(limit.name for limit in self.limits)
        self.input_names = list(dict.fromkeys(name for limit in self.limits for name in limit.inputs))
        for name in self.input_names:
            self.add_input(name, val=0.0, units="N" if name == "auxiliary_thrust" else "rad")
        self.add_output("envelope_margins", val=np.ones(len(self.limits)),
                        desc="dimensionless margins to the control and attitude limits (>= 0 inside)")

    def setup_partials(self):
        for name in self.input_names:
            rows = [k for k, limit in enumerate(self.limits) if name in limit.inputs]
            self.declare_partials("envelope_margins", name, rows=rows, cols=np.zeros(len(rows), dtype=int))

    def _evaluate(self, inputs):
        for limit in self.limits:
            yield limit, margin_and_gradient(limit, np.array([inputs[name][0] for name in limit.inputs]))

    def compute(self, inputs, outputs):
        outputs["envelope_margins"] = [margin for _, (margin, _) in self._evaluate(inputs)]

    def compute_partials(self, inputs, partials):
        slopes = {name: [] for name in self.input_names}
        for limit, (_, gradient) in self._evaluate(inputs):
            for name, slope in zip(limit.inputs, gradient):
                slopes[name].append(slope)
        for name, values in slopes.items():
            partials["envelope_margins", name] = values
