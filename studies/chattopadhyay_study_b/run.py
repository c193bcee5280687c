"""Seed 001's study B (Chattopadhyay & McCarthy, ch. IV), end to end: the reference two-cell blade,
the Min Sum-beta and K-S optima on the sequential approximate optimizer, the report, the figures
and the N2 diagram (README.md). ``mdo-rotor study run chattopadhyay_b [--quick] [--out DIR]`` or
``python -m studies.chattopadhyay_study_b.run``; writes ``results.json``, ``report.md``, the
figures, ``n2.html`` and ``<method>_cases.sql`` to ``DIR`` (default ``chattopadhyay_b_out/``)."""

from __future__ import annotations

import warnings

from mdo_rotor.api import Timings, finish_with_figures, study_arguments, study_output

from . import DEFAULT_OUT, analysis, formulations, plots, report
from .paper import METHODS


def main(argv=None) -> dict:
    args = study_arguments(argv, __doc__.splitlines()[0], DEFAULT_OUT, "coarser rotor model and fewer cycles")
    warnings.filterwarnings("ignore", message="The following groups have a nonlinear solver")
    out = args.out
    with study_output(out) as output:
        seconds = Timings()
        reference = output.partial["reference"] = seconds.measure("reference", formulations.reference_analysis,
                                                                  args.quick)
        methods = output.partial["methods"] = {}
        for method in METHODS:
            methods[method] = seconds.measure(method, formulations.run_method, method, args.quick, out, reference)
        results = {"quick": args.quick, "discretisation": analysis.grid(args.quick), "reference": reference,
                   "methods": methods}
        text = finish_with_figures(output, results, seconds, make_plots=plots.make_plots, markdown=report.markdown,
                                   n2_problem=lambda: analysis.build_problem(args.quick),
                                   n2_title="Chattopadhyay & McCarthy, study B: the analysis")
    print(text)
    return results


if __name__ == "__main__":
    main()
