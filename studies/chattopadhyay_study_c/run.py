"""Seed 001's study C (Chattopadhyay & McCarthy, ch. V), end to end: the calibrated reference
proprotor, the Min Sum-beta and K-S optima on the sequential approximate optimizer, the report, the
figures and the N2 diagram (README.md). ``mdo-rotor study run chattopadhyay_c [--quick] [--out DIR]``
or ``python -m studies.chattopadhyay_study_c.run``; writes ``results.json``, ``report.md``, the
figures, ``n2.html`` and ``<method>_cases.sql`` to ``DIR`` (default ``chattopadhyay_c_out/``)."""

from __future__ import annotations

import warnings

from mdo_rotor.api import Timings, finish_with_figures, study_arguments, study_output

from . import DEFAULT_OUT, analysis, formulations, plots, report
from .paper import METHODS

# The results file's headline figures of each blade (Table 5's rows)
HEADLINE = ("figure_of_merit", "propulsive_efficiency", "weight_lb", "first_frequency_per_rev", "cruise_real_parts",
            "solidity", "mean_chord_ft", "hover_CT_sigma")


def headline(values: dict) -> dict:
    """The headline figures and the design (Table 6's units) of one analysed blade."""
    return {**{name: values[name] for name in HEADLINE}, "design": values["design"]}


def main(argv=None) -> dict:
    args = study_arguments(argv, __doc__.splitlines()[0], DEFAULT_OUT, "coarser rotor model and fewer cycles")
    warnings.filterwarnings("ignore", message="The following groups have a nonlinear solver")
    out = args.out
    with study_output(out) as output:
        seconds = Timings()
        reference = seconds.measure("reference", formulations.reference_analysis, args.quick)
        output.partial["reference"] = {**headline(reference["values"]), **reference}
        methods = output.partial["methods"] = {}
        for method in METHODS:
            result = seconds.measure(method, formulations.run_method, method, args.quick, out, reference)
            methods[method] = {**headline(result["values"]), **result}
        results = {"quick": args.quick, "discretisation": analysis.grid(args.quick),
                   "reference": output.partial["reference"], "methods": methods}
        text = finish_with_figures(output, results, seconds, make_plots=plots.make_plots, markdown=report.markdown,
                                   n2_problem=lambda: analysis.build_problem(args.quick),
                                   n2_title="Chattopadhyay & McCarthy, study C: hover and cruise points")
    print(text)
    return results


if __name__ == "__main__":
    main()
