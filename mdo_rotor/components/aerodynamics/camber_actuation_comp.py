"""Harmonic camber actuation of blade segments: seed 003's design variables on the grid."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...utils.spectral import azimuths

# Kumar et al., section 2: the unit actuation force gives 0.038 % chord of camber at the tip.
CAMBER_PER_UNIT_FORCE = 3.8e-4


class CamberActuationComp(om.ExplicitComponent):
    """Camber deformation ``delta(psi, r) = sum_N A_{s,N} delta_bar cos(N psi + phase_{s,N})``
    over the blade segments ``s`` (a parabolic camber, maximum over chord at mid-chord), and its
    rate ``d delta/dt = Omega d delta/dpsi``, at ``num_azimuth`` equally spaced azimuths and the
    radial stations ``r_over_R``.

    ``segment_edges`` (r/R, n_segments + 1) bound the segments; ``harmonics`` are the actuation
    frequencies N (per rev); ``delta_bar`` converts an amplitude (seed 003: in units of its
    reference force, 3.8e-4 camber per unit, taken uniform along the span) to camber. Stations
    outside every segment get no camber. Analytic partials.
    """

    def initialize(self):
        self.options.declare("num_azimuth", types=int, lower=1, desc="equally spaced azimuth points")
        self.options.declare("r_over_R", types=np.ndarray, desc="radial stations")
        self.options.declare("segment_edges", types=(list, tuple, np.ndarray), desc="segment bounds, r/R")
        self.options.declare("harmonics", types=(list, tuple), default=(3,), desc="actuation harmonics N")
        self.options.declare("delta_bar", types=float, default=CAMBER_PER_UNIT_FORCE,
                             desc="camber over chord per unit amplitude")

    def setup(self):
        edges = np.asarray(self.options["segment_edges"], dtype=float)
        if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0.0):
            raise ValueError(f"{self.msginfo}: segment_edges must increase, got {edges}")
        x = self.options["r_over_R"]
        self.segment = np.searchsorted(edges, x, side="right") - 1
        self.segment[(x < edges[0]) | (x > edges[-1])] = -1
        self.segment[np.isclose(x, edges[-1])] = edges.size - 2
        self.psi = azimuths(self.options["num_azimuth"])
        self.N = np.array(self.options["harmonics"], dtype=float)
        shape = (edges.size - 1, self.N.size)
        self.add_input("amplitude", val=np.zeros(shape), desc="actuation amplitude per segment and harmonic")
        self.add_input("phase", val=np.zeros(shape), units="rad", desc="actuation phase per segment and harmonic")
        self.add_input("rotor_speed", val=1.0, units="rad/s", desc="rotor speed")
        grid = (self.options["num_azimuth"], x.size)
        self.add_output("camber", val=np.zeros(grid), desc="camber deformation over chord")
        self.add_output("camber_rate", val=np.zeros(grid), units="1/s", desc="rate of the camber deformation")

    def setup_partials(self):
        self.declare_partials(["camber", "camber_rate"], ["amplitude", "phase"])
        self.declare_partials("camber_rate", "rotor_speed")

    def _terms(self, amplitude, phase):
        """cos and sin of N psi + phase per (psi, station, harmonic), zero off the segments."""
        on = self.segment >= 0
        seg = np.where(on, self.segment, 0)
        argument = self.N[None, None, :] * self.psi[:, None, None] + phase[seg][None, :, :]
        mask = on[None, :, None]
        return amplitude[seg][None], np.cos(argument) * mask, np.sin(argument) * mask

    def compute(self, inputs, outputs):
        bar, omega = self.options["delta_bar"], inputs["rotor_speed"][0]
        amp, cos_t, sin_t = self._terms(inputs["amplitude"], inputs["phase"])
        outputs["camber"] = bar * np.sum(amp * cos_t, axis=-1)
        outputs["camber_rate"] = -bar * omega * np.sum(amp * self.N * sin_t, axis=-1)

    def compute_partials(self, inputs, partials):
        bar, omega = self.options["delta_bar"], inputs["rotor_speed"][0]
        amp, cos_t, sin_t = self._terms(inputs["amplitude"], inputs["phase"])
        n_seg, n_harm = inputs["amplitude"].shape
        grid = cos_t.shape[:2]
        d = {name: np.zeros(grid + (n_seg, n_harm)) for name in
             ("camber_amplitude", "camber_phase", "rate_amplitude", "rate_phase")}
        on = self.segment >= 0
        for j in np.nonzero(on)[0]:
            s = self.segment[j]
            d["camber_amplitude"][:, j, s, :] = bar * cos_t[:, j, :]
            d["camber_phase"][:, j, s, :] = -bar * amp[0, j] * sin_t[:, j, :]
            d["rate_amplitude"][:, j, s, :] = -bar * omega * self.N * sin_t[:, j, :]
            d["rate_phase"][:, j, s, :] = -bar * omega * amp[0, j] * self.N * cos_t[:, j, :]
        size = grid[0] * grid[1]
        partials["camber", "amplitude"] = d["camber_amplitude"].reshape(size, -1)
        partials["camber", "phase"] = d["camber_phase"].reshape(size, -1)
        partials["camber_rate", "amplitude"] = d["rate_amplitude"].reshape(size, -1)
        partials["camber_rate", "phase"] = d["rate_phase"].reshape(size, -1)
        partials["camber_rate", "rotor_speed"] = (-bar * np.sum(amp * self.N * sin_t, axis=-1)).ravel()
