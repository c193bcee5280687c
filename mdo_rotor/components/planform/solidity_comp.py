"""The design's mean chord and solidity from its chord distribution."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import RotorSpec
from ..dynamics.periodic_response import aero_stations as annulus_midpoints   # r/R and widths (m)


class SolidityComp(om.ExplicitComponent):
    """Mean chord ``c_e = (1/R) int_{r_0}^{R} c dr`` (seed 001 Eq. 8, taken literally: the blade
    from the root cutout r_0, divided by the radius, not by the blade's length) and solidity
    ``sigma = N_b c_e/(pi R)``, from the chord ``chord`` (m) at the midpoints of ``num_annuli``
    equal annuli from the root cutout to the tip (the midpoint rule: exact for a linear chord,
    within 2e-4 of the integral for seed 001's cubic chords at 40 annuli). With ``r_0 = 0.0365R``
    it gives the report's c_e = 1.48, 2.07, 2.52 ft and sigma = 0.113, 0.158, 0.193 for its three
    proprotor designs. Constant partials.

    Unlike the rotor file's thrust-weighted solidity (the reference of ``CT_sigma`` in the
    analyses, fixed at set-up), this one follows the design: a study that holds C_T/sigma or
    C_P/sigma of the current design trims to the thrust or power these give."""

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor (radius, root cutout, blades)")
        self.options.declare("num_annuli", types=int, default=40, lower=1, desc="annuli of the chord input")

    def setup(self):
        rotor = self.options["rotor"]
        x, width = annulus_midpoints(rotor, self.options["num_annuli"])
        chord = np.ones_like(x) if rotor.chord is None else np.asarray(rotor.chord(x), dtype=float) * np.ones_like(x)
        self.add_input("chord", val=chord, units="m", desc="chord at the annulus midpoints")
        self.add_output("mean_chord", val=1.0, units="m", desc="mean chord c_e of Eq. 8")
        self.add_output("solidity", val=0.1, desc="N_b c_e/(pi R)")
        self.weights = width / rotor.radius
        self.declare_partials("mean_chord", "chord", val=self.weights[None, :])
        self.declare_partials("solidity", "chord",
                              val=rotor.num_blades * self.weights[None, :] / (np.pi * rotor.radius))

    def compute(self, inputs, outputs):
        rotor = self.options["rotor"]
        outputs["mean_chord"] = self.weights @ inputs["chord"]
        outputs["solidity"] = rotor.num_blades * outputs["mean_chord"] / (np.pi * rotor.radius)
