"""One trimmed forward-flight analysis of seed 002's rotor and its total derivatives.

Seed 002 (Murugan & Ganguli 2005): 4 flap + 4 lag + 2 torsion modes, 24 azimuths, 10 beam
elements and 10 aerodynamic annuli, mu = 0.3, CT/sigma = 0.07, wind-tunnel trim (zero
first-harmonic flapping, shaft 4 deg forward), Drees inflow. Design variables: the four
nondimensional blade properties of the paper (EI_flap, EI_lag, GJ, mass); outputs: the six 4/rev
hub loads and the power.

Printed, as medians: ``run_model`` from the default (classical) initial guess, the analytic total
derivatives (adjoint or direct solve through the converged trim), and finite-difference totals
of the same derivatives (one trimmed analysis per design variable), with their ratio. The
targets on a 2-core machine: the trimmed analysis under 0.1 s, the four total derivatives under
twice that.

Single-threaded BLAS is set before numpy is imported: the dense LU of the few-hundred-unknown
trim Jacobian is faster on one thread than with the wake-up cost of a thread pool.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import timeit  # noqa: E402

import numpy as np  # noqa: E402
import openmdao.api as om  # noqa: E402

from seed002 import DESIGN, TABLE_1, add_rotor, set_condition  # noqa: E402


def build(approx: bool = False) -> om.Problem:
    problem = om.Problem(reports=False)
    model = problem.model
    rotor = add_rotor(model)
    for name in DESIGN:
        model.add_design_var(name, lower=0.5 * TABLE_1[name], upper=2.0 * TABLE_1[name])
    model.add_objective("power", ref=1e5)
    model.add_constraint("hub_loads_nrev", indices=list(range(4 * 6, 5 * 6)), flat_indices=True, upper=1e4)
    if approx:
        model.approx_totals(method="fd", step=1e-6, form="forward", step_calc="rel")
    problem.setup()
    set_condition(problem, rotor)
    return problem


def median(function, repeat: int, number: int = 1) -> float:
    return float(np.median(timeit.repeat(function, repeat=repeat, number=number))) / number


def main(repeat: int = 9) -> dict:
    problem = build()
    first = median(problem.run_model, repeat=1)               # includes the Jacobian structure set-up
    analysis = median(problem.run_model, repeat=repeat)
    iterations = problem.model.rotor.coupled.nonlinear_solver._iter_count
    analytic = median(lambda: problem.compute_totals(), repeat=repeat)
    fd_problem = build(approx=True)
    fd_problem.run_model()
    finite = median(lambda: fd_problem.compute_totals(), repeat=max(3, repeat // 3))
    check = problem.check_totals(method="fd", form="central", step=1e-5, step_calc="rel_avg", out_stream=None)
    worst = max(np.max(np.abs(d["J_fwd"] - d["J_fd"])) / max(np.max(np.abs(d["J_fwd"])), 1e-12) for d in check.values())
    rows = {"first run_model (with Jacobian set-up)": first, "trimmed analysis (run_model)": analysis,
            "analytic totals (4 design variables)": analytic, "finite-difference totals": finite}
    print(f"seed 002 rotor, 10 modes, 24 azimuths, 10 elements, 10 annuli: {iterations} Newton iterations")
    for name, seconds in rows.items():
        print(f"  {name:<40} {seconds * 1e3:8.1f} ms   {seconds / analysis:6.2f} x analysis")
    print(f"  finite-difference / analytic totals time: {finite / analytic:.1f}")
    print(f"  largest difference, analytic vs central-difference totals, relative to the largest entry: {worst:.1e}")
    return rows


if __name__ == "__main__":
    main()
