"""The objective of the laminate genetic algorithm: the normalized stiffness mismatch of Murugan &
Ganguli (2005), Eq. (23), and the check of its target stiffnesses."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import openmdao.api as om

from .layup import is_sequence

STIFFNESS_NAMES = ("EI_flap", "EI_lag", "GJ")   # EI_y (flap), EI_z (lag), GJ of Eq. (23)


def validate_targets(targets) -> dict:
    """Target stiffnesses (N*m**2) as ``{"EI_flap", "EI_lag", "GJ"}``, from a mapping with those
    keys or a sequence of three values in that order; each must be finite and positive (Eq. 23
    divides by them)."""
    if isinstance(targets, Mapping):
        if set(targets) != set(STIFFNESS_NAMES):
            raise ValueError(f"targets: expected the keys {STIFFNESS_NAMES}, got {tuple(targets)}")
        values = {name: targets[name] for name in STIFFNESS_NAMES}
    else:
        if not is_sequence(targets) or np.ndim(targets) != 1 or len(targets) != 3:
            raise ValueError("targets: expected three stiffnesses (EI_flap, EI_lag, GJ) in N*m**2, "
                             f"got {targets!r}")
        values = dict(zip(STIFFNESS_NAMES, targets))
    checked = {}
    for name, value in values.items():
        is_number = isinstance(value, int | float | np.integer | np.floating) and not isinstance(value, bool)
        number = float(value) if is_number else np.nan
        if not (np.isfinite(number) and number > 0.0):
            raise ValueError(f"targets: {name} must be a positive, finite stiffness in N*m**2, got {value!r}")
        checked[name] = number
    return checked


class StiffnessMismatchComp(om.ExplicitComponent):
    """Normalized stiffness mismatch of seed 002, Eq. (23).

    ``stiffness_mismatch = sum over (EI_flap, EI_lag, GJ) of ((S_target - S) / S_target)**2``,
    dimensionless, zero exactly at the targets. The targets are inputs so that an upper level can
    connect them. Analytic partials, with ``r = (S_target - S) / S_target``:
    ``dJ/dS = -2 r / S_target`` and ``dJ/dS_target = 2 r S / S_target**2``.
    """

    def setup(self):
        for name in STIFFNESS_NAMES:
            self.add_input(name, val=1.0, units="N*m**2", desc=f"achieved {name}")
            self.add_input(f"{name}_target", val=1.0, units="N*m**2", desc=f"target {name} (positive)")
        self.add_output("stiffness_mismatch", val=0.0, desc="Eq. (23): sum of squared relative stiffness errors")

    def setup_partials(self):
        for name in STIFFNESS_NAMES:
            self.declare_partials("stiffness_mismatch", [name, f"{name}_target"])

    def _relative_errors(self, inputs):
        for name in STIFFNESS_NAMES:
            target = inputs[f"{name}_target"]
            if np.any(target.real <= 0.0):
                raise ValueError(f"{self.msginfo}: {name}_target must be positive, got {target.real}")
            yield name, target, inputs[name], (target - inputs[name]) / target

    def compute(self, inputs, outputs):
        outputs["stiffness_mismatch"] = sum(r**2 for *_, r in self._relative_errors(inputs))

    def compute_partials(self, inputs, partials):
        for name, target, value, r in self._relative_errors(inputs):
            partials["stiffness_mismatch", name] = -2.0 * r / target
            partials["stiffness_mismatch", f"{name}_target"] = 2.0 * r * value / target**2
