"""Test helpers: check a component's partials in one call."""

from __future__ import annotations

import warnings

import numpy as np
import openmdao.api as om
from openmdao.utils.assert_utils import assert_check_partials


def run_component(component, inputs: dict, discrete: dict | None = None) -> om.Problem:
    """A one-component problem with ``inputs`` set (names -> values), run once."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("comp", component, promotes=["*"])
    problem.setup(force_alloc_complex=True)
    for name, value in {**inputs, **(discrete or {})}.items():
        problem.set_val(name, value)
    problem.run_model()
    return problem


def check_partials(component, inputs: dict, *, method: str = "cs", atol: float = 1e-10,
                   rtol: float = 1e-10, step=None, step_calc: str = "abs",
                   discrete: dict | None = None) -> om.Problem:
    """Assert the component's partials against OpenMDAO's complex step (or central finite
    differences, where the kernel cannot be complex-stepped; ``step_calc="rel"`` scales the step
    with each input) at the given, non-degenerate inputs."""
    problem = run_component(component, inputs, discrete)
    options = {"method": method, "compact_print": True, "out_stream": None}
    if step is not None:
        options["step"] = step
    if method == "fd":
        options["form"] = "central"
        options["step_calc"] = step_calc
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="(?s).*zero derivatives")  # couplings of balanced layups
        data = problem.check_partials(**options)
    assert_check_partials(data, atol=atol, rtol=rtol)
    return problem


def varied_planform(rotor, num_radial: int, rng) -> dict:
    """A tapered, swept, nonlinearly twisted planform at the rotor's ``num_radial`` aerodynamic
    stations (``chord`` m, ``sweep`` and ``twist`` rad, ``quarter_chord_offset`` m), random but
    far from every singular point, so partials tests exercise every planform term."""
    x = np.linspace(0.3, 1.0, num_radial)
    chord = float(rotor.chord(0.75)) * (1.2 - 0.4 * x) * rng.uniform(0.9, 1.1, num_radial)
    return {"chord": chord, "sweep": rng.uniform(-0.2, 0.3, num_radial),
            "twist": np.radians(6.0 - 12.0 * x + 4.0 * x**2) + rng.uniform(-0.02, 0.02, num_radial),
            "quarter_chord_offset": chord * rng.uniform(-0.3, 0.6, num_radial)}
