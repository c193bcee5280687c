"""Floquet stability of seed 002's trimmed rotor (the setting of bench_trim.py: 4 flap + 4 lag +
2 torsion modes, 24 azimuths, mu = 0.3, CT/sigma = 0.07, Drees inflow), quasi-steady (20 states)
and with the attached-flow lag states (40 states).

Printed, as medians and as ratios to the trimmed analysis of the same run: the trimmed analysis
(``run_model`` without stability), the Floquet analysis of the converged trim (linearization,
96 Magnus steps, eigen-analysis, mode assignment), and the finite-difference total derivatives
of the first lag mode's damping with respect to the four nondimensional blade properties
(``approx_totals``: one trim and Floquet analysis per design variable).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import timeit  # noqa: E402

import numpy as np  # noqa: E402
import openmdao.api as om  # noqa: E402

from seed002 import DESIGN, TABLE_1, add_rotor, set_condition  # noqa: E402

FIRST_LAG = 4                       # the basis is 4 flap, 4 lag, 2 torsion modes


def build(stability: bool, unsteady: bool) -> om.Problem:
    problem = om.Problem(reports=False)
    model = problem.model
    rotor = add_rotor(model, unsteady=unsteady, stability=stability, vibratory=False)
    if stability:
        for name in DESIGN:
            model.add_design_var(name, lower=0.5 * TABLE_1[name], upper=2.0 * TABLE_1[name])
        model.add_objective("damping_ratio", index=FIRST_LAG, scaler=-1.0)
        model.approx_totals(method="fd", step=1e-6, form="forward", step_calc="rel")
    problem.setup()
    set_condition(problem, rotor)
    return problem


def median(function, repeat: int) -> float:
    return float(np.median(timeit.repeat(function, repeat=repeat, number=1)))


def main(repeat: int = 7) -> None:
    for unsteady in (False, True):
        baseline = build(stability=False, unsteady=unsteady)
        baseline.run_model()
        analysis = median(baseline.run_model, repeat)
        problem = build(stability=True, unsteady=unsteady)
        problem.run_model()
        stability = problem.model.rotor.stability
        floquet = median(lambda: stability.analyse(stability._inputs), repeat)
        totals = median(lambda: problem.compute_totals(), max(3, repeat // 2))
        states = 2 * 10 + (2 * 10 if unsteady else 0)
        print(f"seed 002 rotor, {'lag states' if unsteady else 'quasi-steady'} ({states} perturbation states): "
              f"first lag damping {100 * problem.get_val('damping_ratio')[FIRST_LAG]:.3f} %")
        for name, seconds in (("trimmed analysis (baseline)", analysis), ("Floquet analysis", floquet),
                              ("FD totals, 4 design variables", totals)):
            print(f"  {name:<32} {seconds * 1e3:8.1f} ms   {seconds / analysis:6.2f} x analysis")


if __name__ == "__main__":
    main()
