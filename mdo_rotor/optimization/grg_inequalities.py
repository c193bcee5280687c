"""Inequality constraints of the GRG driver (Schank 2008, ch. 3): slack variables
(``g + s = 0``, ``s >= 0``, Eqs. 3.13-3.14) and the exterior-penalty continuation (Eqs. 3.15-3.16)
with its slack restoration. A mixin of :class:`~mdo_rotor.optimization.grg.GRGDriver`, which
owns the entries, the evaluation, the partition, the restoration and the iteration these call."""

from __future__ import annotations

import numpy as np

from .grg_kernels import Entry, RestorationFailure


class InequalityHandling:
    """Slacks and the penalty continuation (module docstring)."""

    def _use_slacks(self, rows):
        """Give the inequalities ``rows`` slack variables (entries after the design entries): their
        equalities ``g + s = 0`` join the constraints, the others stay in the penalty."""
        self._slacked = np.array(sorted(rows), dtype=int)
        self._penalized = np.ones(len(self._inequalities), dtype=bool)
        self._penalized[self._slacked] = False
        self._entries = self._entries[: self._n_design] + [Entry("slack", int(j), 0.0, np.inf, slack_of=int(j))
                                                           for j in self._slacked]

    def _slack_start(self, x, inequality):
        """``x`` with each slack at its inequality's margin ``max(-g, 0)``."""
        x = np.concatenate([x[: self._n_design], np.maximum(-inequality[self._slacked], 0.0)])
        return x

    def _violated(self, point):
        """Indices of the inequalities that ``point`` violates by more than ``feasibility_tol``."""
        return frozenset(int(j) for j in np.nonzero(point.inequality > self.options["feasibility_tol"])[0])

    def _inequality_label(self, j):
        name, k, kind, _ = self._inequalities[j]
        size = self._cons[name]["size"]
        return f"{name}{'' if size == 1 else f'[{k}]'} ({kind})"

    def _continue_penalty(self):
        """Exterior-penalty continuation (Eq. 3.16): while the last point violates an inequality,
        ``r_p`` grows by ``penalty_growth`` and the iteration restarts there, at most
        ``penalty_increases`` times. With ``slack_restoration``, as soon as two successive ``r_p`` leave
        the same inequalities violated (the active set is found; more continuation would only
        shrink their ``1/r_p`` excess on an ever worse-conditioned merit), or after the last
        continuation, those inequalities get slacks. Returns the failure flag."""
        previous, increases = None, 0
        while True:
            violated = self._violated(self._last_point)
            if not violated:
                return False
            if self.options["slack_restoration"] and violated == previous:
                break
            if increases == self.options["penalty_increases"]:
                break
            self._penalty *= self.options["penalty_growth"]
            increases += 1
            previous = violated
            if self._iterate(self._evaluate(self._last_point.x), self._last_dependent):
                return True
        if not self.options["slack_restoration"]:
            return False                                        # the final check reports the violation
        return self._restore_inequalities(violated)

    def _restore_inequalities(self, violated):
        """Slack variables for the ``violated`` inequalities (Eqs. 3.13-3.14; more dependents,
        chosen as in the automatic partition), a Newton restoration onto them from the last point
        and the iteration from there. Then the set is updated and the iteration goes on while it
        changes: an inequality the result violates gets a slack too, and one whose slack ended
        above ``feasibility_tol`` (inactive there) returns to the penalty, which is zero while it
        holds; at most ``2 m + 1`` sets for ``m`` inequalities. Returns the failure flag."""
        tol = self.options["feasibility_tol"]
        slacked, released = set(), set()
        for _ in range(2 * len(self._inequalities) + 1):
            slacked = (slacked - released) | violated
            self._use_slacks(slacked)
            labels = ", ".join(self._inequality_label(j) for j in self._slacked)
            last = self._last_point
            x = self._slack_start(last.x, last.inequality)
            try:
                start = self._evaluate(x)
                dependent = self._partition(self._jacobian(start)[1: 1 + len(start.residual)], x)
                point = self._restore(x, dependent)
            except (RestorationFailure, np.linalg.LinAlgError) as failure:
                self.message = f"restoration of the inequalities {labels} with slack variables failed: {failure}"
                return True
            if np.array_equal(point.x[: self._n_design], last.x[: self._n_design]):
                self._last_point, self._last_dependent = point, dependent       # only slacks released
            else:
                self._accept(point, dependent, delta=last.merit - point.merit)
            if self._iterate(point, dependent):
                return True
            last = self._last_point
            violated = self._violated(last) - slacked
            released = {int(j) for j, value in zip(self._slacked, last.x[self._n_design:]) if value > tol}
            if not violated and not released:
                break
        return False
