"""The study toolkit: what every study of mdo_rotor needs and none should write again.

- :mod:`.design_space`: coded design spaces (``p = p_0 + s x``) and percent changes;
- :mod:`.surrogate_search`: multistart SLSQP on response surfaces over a coded space;
- :mod:`.cases`: analyses whose failures are results, recorded designs of experiments,
  fit summaries;
- :mod:`.coded_doe`: designs of experiments over a coded space and their fitted surfaces;
- :mod:`.rotor_results`: mode tables and hub load amplitudes of a run rotor model;
- :mod:`.responses`: named responses picked out of array outputs, constraint margins, the cycles
  an optimizer recorded;
- :mod:`.figures`: figure files, grouped bars, convergence histories, surface slices, the N2;
- :mod:`.comparison`: ours-beside-the-paper Markdown tables and agreement with printed digits;
- :mod:`.published`: published tables read from the data file beside a study;
- :mod:`.output`: the output folder, ``results.json`` (numpy-aware, ``status``) and timings;
- :mod:`.registry`: the installed studies, by entry point;
- input checks (:mod:`mdo_rotor.utils.checks`, shared with the library).

The public names are exported from :mod:`mdo_rotor.api`; docs/writing_a_study.md shows them at work.
"""
