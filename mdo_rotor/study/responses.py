"""Named responses picked out of a model's array outputs, and the constraint margins and the
optimizer cycles a study reports.

A study's objectives and constraints are often single entries of array outputs (the 4/rev entry
of a harmonic table, a few modes of a frequency vector). :func:`add_selected_outputs` gives each
a name of its own, so that the multiobjective builders, the driver and the report refer to
``f_z`` rather than to an index."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import openmdao.api as om


def add_selected_outputs(model, selections: dict, *, unitless_sources=()) -> None:
    """For each ``name: (source, flat_indices, units)`` of ``selections``, a promoted output
    ``name`` equal to the entries ``flat_indices`` (an int or a list) of the model's output
    ``source`` (a scalar for an int), converted to ``units`` (None: dimensionless). The entries of
    a source in ``unitless_sources`` (a table without units, such as load harmonics that mix N
    and N m) are taken to be in ``units`` already. One pass-through component each, with its
    constant partials."""
    for name, (source, indices, units) in selections.items():
        scalar = isinstance(indices, int | np.integer)
        flat = [int(indices)] if scalar else [int(k) for k in indices]
        shape = 1 if scalar else len(flat)
        source_units = None if source in unitless_sources else units
        model.add_subsystem(f"{name}_selection", om.ExecComp("y = x", x={"shape": shape, "units": source_units},
                                                             y={"shape": shape, "units": units},
                                                             has_diag_partials=True),
                            promotes_outputs=[("y", name)])
        model.connect(source, f"{name}_selection.x", src_indices=flat, flat_src_indices=True)


def constraint_margins(problem, constraints) -> tuple[list, float]:
    """Per side of each :class:`~mdo_rotor.api.Constraint` at the model's current point: ``name``,
    ``side``, ``value`` and ``bound`` (the output's units) and the normalized margin ``-g``
    (``g = +-(f - bound)/scale``, the K-S envelope's and ``g_max``'s form: positive inside); and the
    largest ``g`` over all (``<= 0`` when every constraint holds)."""
    rows, worst = [], -np.inf
    for constraint in constraints:
        value = np.atleast_1d(problem.get_val(constraint.name, units=constraint.units)).astype(float)
        for side, sign, bound, scale in constraint.sides():
            g = sign * (value - bound) / scale
            worst = max(worst, float(np.max(g)))
            rows.append({"name": constraint.name, "side": side, "value": value.tolist(), "bound": bound.tolist(),
                         "normalized_margin": (-g).tolist()})
    return rows, worst


def recorded_cycles(recorder_path, outputs: dict, design: bool = False) -> tuple[list, int]:
    """The cycle points an :class:`~mdo_rotor.api.SAODriver` recorded (its ``cycle k:`` cases) in
    order, each with its run (the case-name prefix a multi-run formulation gives, such as the
    global criterion's ``"f_z alone"``; ``"optimization"`` without one), its message, the
    ``outputs`` (``{name: units}``, each entry's first value) and, with ``design``, the design
    variables (``{name: list}``, model units); and the number of exact analyses recorded (every
    other driver case)."""
    reader = om.CaseReader(str(Path(recorder_path)))
    history, analyses = [], 0
    for case in reader.get_cases("driver", recurse=False):
        if not (case.msg or "").startswith("cycle"):
            analyses += 1
            continue
        history.append({"case": case.name, "run": case.name.partition("rank0:")[0].rstrip("_") or "optimization",
                        "message": case.msg,
                        **{name: float(np.ravel(case.get_val(name, units=units))[0])
                           for name, units in outputs.items()}})
        if design:
            history[-1]["design"] = {name: np.ravel(value).tolist()
                                     for name, value in case.get_design_vars(scaled=False).items()}
    return history, analyses
