"""The line search of :class:`~mdo_rotor.optimization.grg.GRGDriver` (the thesis' section 3.2.3;
docs/theory/optimization_grg.md): from an accepted iterate along the reduced-gradient direction,
successive finite steps, each restored to the equality constraints by Newton, within the radii of
convergence, with halving on a failed restoration and a parabola through the bracketing steps.
A mixin of the driver: it reads the driver's entries, options and restoration."""

from __future__ import annotations

import numpy as np

from .grg_kernels import RestorationFailure, clipped_step, free_directions, parabola_vertex, spans


class LineSearch:
    """The GRG line search (a mixin of :class:`~mdo_rotor.optimization.grg.GRGDriver`)."""

    def _free_directions(self, x, independent, scaled_gradient):
        """True for independent entries free to move downhill, False for those held at a bound."""
        return free_directions(x, independent, scaled_gradient, self._entries)

    def _clipped_step(self, direction, widths, independent):
        """The finite step of ``step`` of the leading span, clipped to the radii of convergence."""
        return clipped_step(direction, widths, self.options["step"], self._radii(independent, widths))

    def _radii(self, independent, widths):
        radii = []
        for k, i in enumerate(independent):
            e = self._entries[i]
            value = self.options["radius"].get(e.name) if e.slack_of is None else None
            if value is None:
                radii.append(0.2 * widths[k])
            else:
                value = np.atleast_1d(np.asarray(value, dtype=float))
                radii.append(float(value[min(max(e.index, 0), value.size - 1)]))
        return np.array(radii)

    def _line_search(self, point, dependent, independent, step):
        """Successive finite steps ``scale * step`` from the best point so far, each restored; the
        scale halves on a failed restoration (``max_step_cuts`` times per line search) and when the
        first step already overshoots (until the step is below ``step_tol``); the search stops
        when the merit stops improving. The scale carries over to the next line search, doubled
        after a search of several improving steps. Returns the best point (None if no step
        improved)."""
        best, trail = point, [(0.0, point.merit)]
        cuts, position, scale = 0, 0.0, self._line_scale
        lower = np.array([self._entries[i].lower for i in independent])
        upper = np.array([self._entries[i].upper for i in independent])
        widths = spans(self._entries, point.x, independent)
        improving = 0
        for _ in range(self.options["max_line_steps"]):
            if np.max(np.abs(scale * step) / widths) < self.options["step_tol"]:
                break
            x = best.x.copy()
            target = np.clip(best.x[independent] + scale * step, lower, upper)
            x[independent] = target
            at_bound = np.any((target <= lower) & (step < 0) | (target >= upper) & (step > 0))
            try:
                trial = self._restore(x, dependent)
            except RestorationFailure:
                cuts += 1
                if cuts > self.options["max_step_cuts"]:
                    break
                scale *= 0.5
                continue
            if trial.merit < best.merit:
                position += scale
                trail.append((position, trial.merit))
                best, improving = trial, improving + 1
                if at_bound:
                    break
                continue
            if best is point:                  # the first step overshoots: a shorter one
                scale *= 0.5
                continue
            trail.append((position + scale, trial.merit))
            break
        self._line_scale = min(1.0, 2.0 * scale) if improving >= 3 else scale
        if self.options["refine"] and len(trail) >= 3 and best is not point:
            best = self._parabola(best, trail, point, dependent, independent, step) or best
        return None if best is point else best

    def _parabola(self, best, trail, origin, dependent, independent, step):
        """Minimum of the parabola through the best step and its neighbours, tried once."""
        vertex = parabola_vertex(trail)
        if vertex is None:
            return None
        x = origin.x.copy()
        lower = np.array([self._entries[i].lower for i in independent])
        upper = np.array([self._entries[i].upper for i in independent])
        x[independent] = np.clip(origin.x[independent] + vertex * step, lower, upper)
        try:
            trial = self._restore(x, dependent)
        except RestorationFailure:
            return None
        return trial if trial.merit < best.merit else None
