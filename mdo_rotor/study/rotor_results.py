"""Rotor results a study reports, read from a run trimmed-rotor or trimmed-vehicle model (the
promoted outputs of :class:`~mdo_rotor.api.TrimmedRotorGroup`): the modes with their vacuum and
Floquet frequencies and damping, and the fixed-frame hub load amplitudes of one harmonic."""

from __future__ import annotations

import numpy as np

from ..utils.checks import count

HUB_LOAD_NAMES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")      # X aft, Y to the advancing side, Z up


def mode_table(problem, mode_types) -> list:
    """One dict per mode of the modal basis, ascending in vacuum frequency: ``mode_number``
    (from 1), ``type`` (of ``mode_types``, the group's ``mode_types``), ``frequency_per_rev``
    (vacuum), and the Floquet ``floquet_frequency_per_rev``, ``real_part_per_rev`` and
    ``damping_percent`` (``-100 alpha/omega``; None for a real root)."""
    vacuum = problem.get_val("frequencies_per_rev")
    sigma, omega = problem.get_val("real_part_per_rev"), problem.get_val("frequency_per_rev")
    if len(mode_types) != len(vacuum):
        raise ValueError(f"mode_types: expected one type per mode ({len(vacuum)}), got {len(mode_types)}")
    return [{"mode_number": rank + 1, "type": mode_types[k], "frequency_per_rev": float(vacuum[k]),
             "floquet_frequency_per_rev": float(omega[k]), "real_part_per_rev": float(sigma[k]),
             "damping_percent": float(-100.0 * sigma[k] / omega[k]) if omega[k] > 0 else None}
            for rank, k in enumerate(np.argsort(vacuum))]


def modes_of_kind(modes, kind: str) -> list:
    """Vacuum frequencies (per rev) of the ``kind`` modes of a :func:`mode_table`, ascending."""
    return sorted(mode["frequency_per_rev"] for mode in modes if mode["type"] == kind)


def hub_load_amplitudes(problem, harmonic: int, force_reference: float = 1.0,
                        moment_reference: float = 1.0) -> dict:
    """The ``harmonic``/rev fixed-frame hub load amplitudes ``Fx, Fy, Fz`` over
    ``force_reference`` (N) and ``Mx, My, Mz`` over ``moment_reference`` (N*m), from the
    model's ``hub_loads_nrev`` (N and N*m; X aft, Y to the advancing side, Z up)."""
    loads = problem.get_val("hub_loads_nrev")
    amplitudes = loads[count(harmonic, "harmonic", 0, len(loads) - 1)]
    scales = (force_reference,) * 3 + (moment_reference,) * 3
    return {name: float(a / scale) for name, a, scale in zip(HUB_LOAD_NAMES, amplitudes, scales)}
