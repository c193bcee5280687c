"""Rotor results a study reports (mdo_rotor.study.rotor_results): the mode table, the modes of one
kind and the hub load amplitudes of one harmonic.

Closed forms: modes ranked by vacuum frequency (mode numbers 1, 2, ...), damping
``zeta = -100 sigma/omega`` percent of the Floquet root ``sigma + i omega`` (per rev), None for a
real root (omega = 0); hub load ``n``/rev amplitudes ``F/F_ref`` and ``M/M_ref``."""

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.api import hub_load_amplitudes, mode_table, modes_of_kind

MODE_TYPES = ("flap", "flap", "lag", "torsion", "flap")
VACUUM = [2.8, 1.1, 0.7, 4.5, 7.9]                  # per rev, in the group's order (not ascending)
FLOQUET = [2.75, 1.15, 0.0, 4.4, 8.0]               # omega, per rev; the lag root is real
SIGMA = [-0.1, -0.23, -0.05, 0.022, -0.4]           # real parts, per rev
MAX_HARMONIC = 4
# rows: harmonic 0..4; columns Fx, Fy, Fz (N), Mx, My, Mz (N*m)
HUB_LOADS = np.arange((MAX_HARMONIC + 1) * 6, dtype=float).reshape(MAX_HARMONIC + 1, 6)
HUB_LOADS[4] = [3.0, 4.0, 12.0, 20.0, 50.0, 70.0]


@pytest.fixture(scope="module")
def results_problem():
    problem = om.Problem(reports=False)
    outputs = problem.model.add_subsystem("results", om.IndepVarComp(), promotes=["*"])
    outputs.add_output("frequencies_per_rev", VACUUM)
    outputs.add_output("real_part_per_rev", SIGMA)
    outputs.add_output("frequency_per_rev", FLOQUET)
    outputs.add_output("hub_loads_nrev", HUB_LOADS)
    problem.setup()
    problem.run_model()
    return problem


def test_modes_ascend_in_vacuum_frequency_with_their_types(results_problem):
    """Vacuum 2.8, 1.1, 0.7, 4.5, 7.9 sort to the group's modes 2, 1, 0, 3, 4 (0-based)."""
    modes = mode_table(results_problem, MODE_TYPES)
    assert [mode["mode_number"] for mode in modes] == [1, 2, 3, 4, 5]
    assert [mode["frequency_per_rev"] for mode in modes] == [0.7, 1.1, 2.8, 4.5, 7.9]
    assert [mode["type"] for mode in modes] == ["lag", "flap", "flap", "torsion", "flap"]
    assert [mode["floquet_frequency_per_rev"] for mode in modes] == [0.0, 1.15, 2.75, 4.4, 8.0]
    assert [mode["real_part_per_rev"] for mode in modes] == [-0.05, -0.23, -0.1, 0.022, -0.4]
    assert all(isinstance(mode[key], float) for mode in modes
               for key in ("frequency_per_rev", "floquet_frequency_per_rev", "real_part_per_rev"))


def test_damping_is_minus_100_sigma_over_omega_and_none_for_a_real_root(results_problem):
    """-100 (-0.23)/1.15 = 20 %, -100 (-0.1)/2.75 = 3.6364 %, -100 (0.022)/4.4 = -0.5 % (unstable),
    -100 (-0.4)/8 = 5 %; omega = 0 has no damping ratio."""
    damping = [mode["damping_percent"] for mode in mode_table(results_problem, MODE_TYPES)]
    assert damping[0] is None
    assert damping[1:] == pytest.approx([20.0, 100 * 0.1 / 2.75, -0.5, 5.0], rel=1e-14)


def test_modes_of_kind_are_the_vacuum_frequencies_ascending(results_problem):
    modes = mode_table(results_problem, MODE_TYPES)
    assert modes_of_kind(modes, "flap") == [1.1, 2.8, 7.9]
    assert modes_of_kind(modes, "lag") == [0.7]
    assert modes_of_kind(modes, "torsion") == [4.5]
    assert modes_of_kind(modes, "axial") == []
    shuffled = [modes[i] for i in (4, 0, 2, 3, 1)]          # the order of the table does not matter
    assert modes_of_kind(shuffled, "flap") == [1.1, 2.8, 7.9]


def test_hub_load_amplitudes_are_the_harmonic_row_over_the_references(results_problem):
    """Row 4: forces (3, 4, 12) N over 2 N, moments (20, 50, 70) N*m over 10 N*m."""
    loads = hub_load_amplitudes(results_problem, 4, 2.0, 10.0)
    assert list(loads) == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    assert loads == {"Fx": 1.5, "Fy": 2.0, "Fz": 6.0, "Mx": 2.0, "My": 5.0, "Mz": 7.0}
    assert all(isinstance(value, float) for value in loads.values())
    assert np.hypot.reduce([loads[k] for k in ("Fx", "Fy", "Fz")]) == pytest.approx(13.0 / 2.0, rel=1e-15)
    unscaled = hub_load_amplitudes(results_problem, 1)
    assert list(unscaled.values()) == HUB_LOADS[1].tolist()                  # references default to 1
    assert list(hub_load_amplitudes(results_problem, 0, 3.0, 5.0).values()) == pytest.approx(
        [0.0, 1 / 3, 2 / 3, 3 / 5, 4 / 5, 1.0], rel=1e-15)


# -- a trimmed rotor with stability (about 3 s) --------------------------------------------------------

@pytest.fixture(scope="module")
def rotor_problem():
    from studies.murugan_ganguli_2005 import upper_level

    problem = upper_level.analysis_problem(quick=True)
    problem.run_model()
    return problem, upper_level


def test_hub_load_amplitudes_of_a_trimmed_rotor_make_up_j_v(rotor_problem):
    """Eq. 7 of Murugan & Ganguli (2005): J_v = |F_4|/(m0 Omega^2 R^2) + |M_4|/(m0 Omega^2 R^3), the
    Euclidean norm of the three 4/rev force and of the three moment amplitudes."""
    problem, upper_level = rotor_problem
    scales = upper_level.REFERENCE_SCALES
    loads = hub_load_amplitudes(problem, 4, scales["force"], scales["moment"])
    combined = np.hypot.reduce([loads[k] for k in ("Fx", "Fy", "Fz")]) + \
        np.hypot.reduce([loads[k] for k in ("Mx", "My", "Mz")])
    assert combined == pytest.approx(problem.get_val("J_v")[0], rel=1e-12)


def test_mode_table_of_a_trimmed_rotor(rotor_problem):
    """One entry per mode type, ascending; the first lag mode's damping is the model's
    ``lag_damping_percent`` (Eq. 4, -100 alpha/omega)."""
    problem, _ = rotor_problem
    types = problem.model.rotor.mode_types
    modes = mode_table(problem, types)
    assert len(modes) == len(types)
    frequencies = [mode["frequency_per_rev"] for mode in modes]
    assert frequencies == sorted(frequencies)
    assert [mode["mode_number"] for mode in modes] == list(range(1, len(types) + 1))
    assert sorted(mode["type"] for mode in modes) == sorted(types)
    for kind in set(types):
        expected = sorted(float(f) for f, t in zip(problem.get_val("frequencies_per_rev"), types) if t == kind)
        assert modes_of_kind(modes, kind) == expected
    first_lag = next(mode for mode in modes if mode["type"] == "lag")
    assert first_lag["damping_percent"] == pytest.approx(problem.get_val("lag_damping_percent")[0], rel=1e-12)


def test_mode_types_must_match_the_modes_and_the_harmonic_must_exist(results_problem):
    """One type per mode; a harmonic outside 0..max of ``hub_loads_nrev`` is an error, not the last row."""
    problem = results_problem
    with pytest.raises(ValueError, match="^mode_types: expected one type per mode"):
        mode_table(problem, MODE_TYPES[:-1])
    with pytest.raises(ValueError, match="^harmonic: expected an integer >= 0"):
        hub_load_amplitudes(problem, -1)
    with pytest.raises(ValueError, match="^harmonic: expected an integer >= 0"):
        hub_load_amplitudes(problem, 99)


def test_blade_load_selections_index_the_harmonic_tables():
    """(frame, component, n): the entry n * 6 + component of the frame's table, N for forces, N m for moments."""
    from mdo_rotor.api import blade_load_selections

    selections = blade_load_selections({"f_z": ("root", "Fz", 4), "m_z": ("axis", "Mz", 4)})
    assert selections == {"f_z": ("root_loads_nrev", 26, "N"), "m_z": ("axis_loads_nrev", 29, "N*m")}
    with pytest.raises(ValueError, match="m: expected \\(frame in \\('root', 'axis'\\)"):
        blade_load_selections({"m": ("hub", "Mz", 4)})
    with pytest.raises(ValueError, match="m harmonic: expected an integer >= 0"):
        blade_load_selections({"m": ("root", "Mz", -1)})
