"""BladeModesComp: outputs, analytic eigen-derivatives (exact identities and finite differences)."""

import numpy as np
import pytest

from mdo_rotor.components.dynamics import beam_fe, modes
from mdo_rotor.components.dynamics.blade_modes_comp import BladeModesComp
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials, run_component

COUNTS = {"flap": 2, "lag": 2, "torsion": 1}


def random_inputs(rotor, n, seed=0):
    """The rotor's own properties perturbed by +-20 %, with non-zero offsets so every coupling
    term is exercised."""
    rng = np.random.default_rng(seed)
    mesh = beam_fe.uniform_mesh(rotor.structural_root, rotor.radius, n)
    inputs = {k: v * rng.uniform(0.8, 1.2, n) for k, v in modes.element_properties(rotor, mesh).items()}
    inputs["cg_offset"] = rng.uniform(-0.01, 0.01, n)
    inputs["tension_center_offset"] = rng.uniform(-0.01, 0.01, n)
    inputs["rotor_speed"] = rotor.rotor_speed
    return inputs


@pytest.fixture(scope="module")
def linearized():
    rotor = load("kumar2010_hart2_rotor")
    n = 6
    inputs = random_inputs(rotor, n)
    problem = run_component(BladeModesComp(rotor=rotor, num_elements=n, mode_counts=COUNTS,
                                           collective=0.1), inputs)
    return problem, inputs


def test_outputs_follow_the_mode_counts(linearized):
    problem, _ = linearized
    types = problem.model.comp._discrete_outputs["mode_types"]
    assert types == ("flap", "flap", "lag", "lag", "torsion")
    f = problem.get_val("frequencies")
    assert np.all(np.diff(f[:2]) > 0) and np.all(np.diff(f[2:4]) > 0)
    assert problem.get_val("frequencies_per_rev") == pytest.approx(f / problem.get_val("rotor_speed"))



def test_stiffness_scaling_identity(linearized):
    """K is linear in (EI, GJ, Omega^2); scaling them by s scales every eigenvalue by s, so
    sum EI dw/dEI + sum GJ dw/dGJ + (Omega/2) dw/dOmega = w/2 exactly, and the mass-normalized
    shapes do not change: the same combination of shape derivatives vanishes."""
    problem, inputs = linearized
    problem.model.comp.compute_partials(
        {k: np.atleast_1d(v) for k, v in inputs.items()}, partials := _Store(), None)
    omega = problem.get_val("frequencies")
    total = sum(partials["frequencies", name] @ inputs[name] for name in ("EI_flap", "EI_lag", "GJ"))
    total = total + 0.5 * inputs["rotor_speed"] * partials["frequencies", "rotor_speed"].ravel()
    assert total == pytest.approx(omega / 2.0, rel=1e-6)
    shapes = sum(partials["mode_shapes", name] @ inputs[name] for name in ("EI_flap", "EI_lag", "GJ"))
    shapes = shapes + 0.5 * inputs["rotor_speed"] * partials["mode_shapes", "rotor_speed"].ravel()
    assert np.max(np.abs(shapes)) < 1e-6 * np.max(np.abs(problem.get_val("mode_shapes")))


def test_mass_and_stiffness_scaling_identity(linearized):
    """Scaling stiffness, mass and polar inertia together leaves the eigenvalues unchanged
    (K -> sK, M -> sM) and divides the mass-normalized shapes by sqrt(s)."""
    problem, inputs = linearized
    problem.model.comp.compute_partials({k: np.atleast_1d(v) for k, v in inputs.items()}, partials := _Store(), None)
    names = ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length")
    total = sum(partials["frequencies", name] @ inputs[name] for name in names)
    assert np.max(np.abs(total)) < 1e-6 * np.max(problem.get_val("frequencies"))
    shapes = sum(partials["mode_shapes", name] @ inputs[name] for name in names)
    expected = -0.5 * problem.get_val("mode_shapes").ravel()
    assert shapes == pytest.approx(expected, abs=1e-6 * np.max(np.abs(expected)))


class _Store(dict):
    """A stand-in for OpenMDAO's partials object."""

    def __setitem__(self, key, value):
        super().__setitem__(key, np.asarray(value))


def test_check_partials_finite_differences():
    """Central differences with relative steps: the eigensolver's absolute accuracy,
    eps * |K| ~ 1e-6 relative on the low frequencies, is the noise floor of the check."""
    rotor = load("murugan2005_rotor")
    n = 5
    check_partials(BladeModesComp(rotor=rotor, num_elements=n, mode_counts=COUNTS), random_inputs(rotor, n, 3),
                   method="fd", step=1e-4, step_calc="rel", atol=1e-3, rtol=1e-3)


def test_twist_input_partials():
    """The built-in twist as an input at aerodynamic stations (interpolated to the elements),
    nonlinear so the interpolation matters, with unequal stiffnesses so pretwist couples flap and
    lag."""
    rotor = load("murugan2005_rotor")
    n = 5
    stations = np.linspace(0.15, 0.95, 4)
    inputs = random_inputs(rotor, n, 5)
    inputs["twist"] = np.radians([8.0, -2.0, -5.0, -12.0])
    check_partials(BladeModesComp(rotor=rotor, num_elements=n, mode_counts=COUNTS, twist_stations=stations), inputs,
                   method="fd", step=1e-4, step_calc="rel", atol=1e-3, rtol=1e-3)


def test_twist_input_reproduces_the_rotor_files_linear_twist():
    """A linear twist is reproduced exactly by its values at any stations (piecewise-linear
    interpolation extrapolated linearly to the structural root and the tip)."""
    rotor = load("murugan2005_rotor")
    inputs = random_inputs(rotor, 6, 6)
    fixed = run_component(BladeModesComp(rotor=rotor, num_elements=6, mode_counts=COUNTS), inputs)
    stations = np.array([0.3, 0.55, 0.9])
    design = run_component(BladeModesComp(rotor=rotor, num_elements=6, mode_counts=COUNTS, twist_stations=stations),
                           {**inputs, "twist": rotor.twist(stations)})
    assert design.get_val("frequencies") == pytest.approx(fixed.get_val("frequencies"), rel=1e-10)


def test_articulated_blade_partials():
    rotor = load("chattopadhyay_gbh_study_a_rotor")
    n = 5
    # The FD error falls with a larger step (noise ~ 1/h dominates truncation ~ h^2 here).
    check_partials(BladeModesComp(rotor=rotor, num_elements=n, num_modes=4), random_inputs(rotor, n, 4),
                   method="fd", step=1e-2, step_calc="rel", atol=1e-3, rtol=1e-3)


def test_missing_mode_type_is_an_analysis_error():
    import openmdao.api as om

    rotor = load("murugan2005_rotor")
    inputs = random_inputs(rotor, 2)
    with pytest.raises(om.AnalysisError, match="torsion modes"):
        run_component(BladeModesComp(rotor=rotor, num_elements=2, mode_counts={"torsion": 5}), inputs)


def test_tracked_modes_follow_the_reference_through_a_frequency_crossing():
    """Seed 002's soft-inplane blade (first lag 0.74/rev below the first flap 1.15/rev) with its
    lag stiffness raised fivefold (first lag 1.42/rev): the lowest-mode ordering swaps the two,
    the tracked outputs keep the reference's order (mode 0 is still the lag mode, MAC above 0.9),
    and the tracked partials hold."""
    rotor = load("murugan2005_rotor")
    n = 6
    mesh = beam_fe.uniform_mesh(rotor.structural_root, rotor.radius, n)
    reference = modes.element_properties(rotor, mesh)
    soft = {**{k: v for k, v in reference.items()}, "rotor_speed": rotor.rotor_speed,
            "EI_lag": reference["EI_lag"] * 5.0}
    lowest = run_component(BladeModesComp(rotor=rotor, num_elements=n, num_modes=3), soft)
    tracked = run_component(BladeModesComp(rotor=rotor, num_elements=n, num_modes=3, track_modes=True), soft)
    reference_order = run_component(BladeModesComp(rotor=rotor, num_elements=n, num_modes=3, track_modes=True),
                                    {**reference, "rotor_speed": rotor.rotor_speed})
    types = tracked.model.comp.mode_types
    assert types == reference_order.model.comp.mode_types
    assert lowest.model.comp.mode_types[0] != types[0]            # the lowest mode is no longer the reference's first
    assert np.all(tracked.get_val("mode_correlation") > 0.9)          # the lag shape changes with the stiffness
    f_tracked, f_lowest = tracked.get_val("frequencies"), lowest.get_val("frequencies")
    assert sorted(f_tracked) == pytest.approx(sorted(f_lowest), rel=1e-9)     # the same modes, reordered
    check_partials(BladeModesComp(rotor=rotor, num_elements=5, mode_counts=COUNTS, track_modes=True),
                   random_inputs(rotor, 5, 3), method="fd", step=1e-4, step_calc="rel", atol=1e-3, rtol=1e-3)
