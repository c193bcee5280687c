"""Total derivatives of seed 002's hub-load vibration index with respect to 20 planform and
section variables, against one trimmed analysis of the same model in the same run.

The model of bench_trim.py (seed 002's rotor at mu = 0.3, 10 modes, 24 azimuths, 10 elements
and annuli) with the Eq. 7 index J_v of the 4/rev hub loads (HubLoadIndexComp) as the one
objective. Design variables: the chord at the 10 aerodynamic stations, the twist at 6 of them
and the four nondimensional blade properties of UniformBladeComp: 20 in all. One objective and
20 variables make the adjoint (reverse) mode the economical one: a linearization and one
transposed solve through the trimmed response. Printed, as medians: the trimmed analysis, the
totals, their ratio (target: under 3), and the largest difference against central differences.

Single-threaded BLAS, as in bench_trim.py.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import timeit  # noqa: E402

import numpy as np  # noqa: E402
import openmdao.api as om  # noqa: E402

from seed002 import TABLE_1, add_rotor, set_condition  # noqa: E402

from mdo_rotor.api import HubLoadIndexComp  # noqa: E402


def build() -> om.Problem:
    problem = om.Problem(reports=False)
    model = problem.model
    rotor = add_rotor(model)
    scales = rotor.reference_scales()
    model.add_subsystem("index", HubLoadIndexComp(max_harmonic=8, force_reference=scales["force"],
                                                  moment_reference=scales["moment"], vibration_harmonic=4),
                        promotes=["*"])
    model.add_design_var("chord", lower=0.1, upper=0.5)
    model.add_design_var("twist", indices=[0, 2, 4, 6, 8, 9], lower=-0.5, upper=0.5)
    for name, value in TABLE_1.items():
        model.add_design_var(name, lower=0.5 * value, upper=2.0 * value)
    model.add_objective("J_v")
    problem.setup(mode="rev")
    set_condition(problem, rotor)
    return problem


def median(function, repeat: int) -> float:
    return float(np.median(timeit.repeat(function, repeat=repeat, number=1)))


def main(repeat: int = 7) -> dict:
    problem = build()
    problem.run_model()
    analysis = median(problem.run_model, repeat)
    totals = median(lambda: problem.compute_totals(), repeat)
    check = problem.check_totals(method="fd", form="central", step=1e-5, step_calc="rel_avg", out_stream=None)
    # relative to the largest entry of the whole gradient: some entries (the lag stiffness's) are
    # four orders below the others and their differences are at the noise of the trim's tolerance
    scale = max(np.max(np.abs(d["J_rev"])) for d in check.values())
    worst = max(np.max(np.abs(d["J_rev"] - d["J_fd"])) for d in check.values()) / scale
    print("seed 002 rotor, J_v with respect to 20 planform and section variables (adjoint):")
    print(f"  trimmed analysis (run_model)        {analysis * 1e3:8.1f} ms")
    print(f"  analytic totals (20 variables)      {totals * 1e3:8.1f} ms   {totals / analysis:5.2f} x analysis")
    print(f"  largest difference against central differences, relative to the largest derivative: {worst:.1e}")
    return {"analysis": analysis, "totals": totals, "ratio": totals / analysis, "worst": worst}


if __name__ == "__main__":
    main()
