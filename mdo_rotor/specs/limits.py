"""The envelope of a trim: control limits of a rotor and attitude limits of a vehicle.

A trim whose controls or attitudes end beyond these limits has no physical meaning for the
rotorcraft (the blade would stall or the swashplate run out of travel long before), so the
analyses report it as not converged (``within_limits: false``), naming the control.

Rotor file (optional; the defaults are those below)::

    control_limits:
      collective_min: {value: -10, units: deg}   # the collective over the built-in twist
      collective_max: {value: 30, units: deg}
      cyclic: {value: 25, units: deg}            # magnitude sqrt(theta_1c^2 + theta_1s^2)

Vehicle file (optional)::

    attitude_limits:
      pitch: {value: 20, units: deg}             # |pitch attitude|
      roll: {value: 20, units: deg}              # |roll attitude|
      shaft_tilt: {value: 30, units: deg}        # |shaft tilt|, a trim variable of a tilting shaft
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .airfoil import ANGLE_HINT
from .reader import Fields

DEFAULT_COLLECTIVE = (np.radians(-10.0), np.radians(30.0))
DEFAULT_CYCLIC = np.radians(25.0)
DEFAULT_ATTITUDE = np.radians(20.0)
DEFAULT_SHAFT_TILT = np.radians(30.0)
WIDEST_CONTROL = np.radians(80.0)          # what a file may declare (a proprotor's cruise collective)


@dataclass(frozen=True)
class ControlLimits:
    """Collective range and cyclic magnitude of a rotor's controls (rad)."""

    collective_min: float = DEFAULT_COLLECTIVE[0]
    collective_max: float = DEFAULT_COLLECTIVE[1]
    cyclic: float = DEFAULT_CYCLIC


@dataclass(frozen=True)
class AttitudeLimits:
    """Largest pitch and roll attitudes and shaft tilt of a vehicle in trim (rad)."""

    pitch: float = DEFAULT_ATTITUDE
    roll: float = DEFAULT_ATTITUDE
    shaft_tilt: float = DEFAULT_SHAFT_TILT


def parse_control_limits(fields: Fields | None) -> ControlLimits:
    if fields is None:
        return ControlLimits()
    bounds = dict(lower=-WIDEST_CONTROL, upper=WIDEST_CONTROL, hint=ANGLE_HINT)
    low = fields.quantity("collective_min", "rad", DEFAULT_COLLECTIVE[0], **bounds)
    high = fields.quantity("collective_max", "rad", DEFAULT_COLLECTIVE[1], **bounds)
    if not low < high:
        raise fields.error("collective_max", f"must exceed collective_min ({np.degrees(low):.4g} deg), "
                           f"got {np.degrees(high):.4g} deg")
    cyclic = fields.quantity("cyclic", "rad", DEFAULT_CYCLIC, positive=True, upper=WIDEST_CONTROL, hint=ANGLE_HINT)
    fields.finish()
    return ControlLimits(low, high, cyclic)


def parse_attitude_limits(fields: Fields | None) -> AttitudeLimits:
    if fields is None:
        return AttitudeLimits()
    bounds = dict(positive=True, upper=np.radians(90.0), hint=ANGLE_HINT)
    limits = AttitudeLimits(pitch=fields.quantity("pitch", "rad", DEFAULT_ATTITUDE, **bounds),
                            roll=fields.quantity("roll", "rad", DEFAULT_ATTITUDE, **bounds),
                            shaft_tilt=fields.quantity("shaft_tilt", "rad", DEFAULT_SHAFT_TILT, **bounds))
    fields.finish()
    return limits
