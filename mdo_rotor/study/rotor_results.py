"""Rotor results a study reports, read from a run trimmed-rotor or trimmed-vehicle model (the
promoted outputs of :class:`~mdo_rotor.api.TrimmedRotorGroup`): the modes with their vacuum and
Floquet frequencies and damping, and the fixed-frame hub load amplitudes of one harmonic."""

from __future__ import annotations

import numpy as np

from ..utils.checks import count

HUB_LOAD_NAMES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")      # X aft, Y to the advancing side, Z up
# One blade's load harmonic tables (harmonic x [Fx, Fy, Fz, Mx, My, Mz] in the blade frame: x
# radial, y lead, z up; N and N m, without units): at its root and at the rotation axis
BLADE_LOAD_TABLES = {"root": "root_loads_nrev", "axis": "axis_loads_nrev"}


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


def blade_load_selections(loads: dict) -> dict:
    """Selections for :func:`~mdo_rotor.api.add_selected_outputs` of one blade's load harmonics:
    ``{name: (frame, component, harmonic)}`` with ``frame`` ``"root"`` (``root_loads_nrev``) or
    ``"axis"`` (``axis_loads_nrev``, :class:`~mdo_rotor.api.BladeLoadsAtAxisComp`), ``component``
    one of ``Fx, Fy, Fz`` (N) or ``Mx, My, Mz`` (N m) of the blade frame (x radial, y lead, z up),
    ``harmonic`` the n of n/rev. Pass ``unitless_sources=BLADE_LOAD_TABLES.values()``."""
    selections = {}
    for name, (frame, component, harmonic) in loads.items():
        if frame not in BLADE_LOAD_TABLES or component not in HUB_LOAD_NAMES:
            raise ValueError(f"{name}: expected (frame in {tuple(BLADE_LOAD_TABLES)}, component in {HUB_LOAD_NAMES}, "
                             f"harmonic), got {(frame, component, harmonic)!r}")
        index = HUB_LOAD_NAMES.index(component)
        selections[name] = (BLADE_LOAD_TABLES[frame], count(harmonic, f"{name} harmonic") * 6 + index,
                            "N" if index < 3 else "N*m")
    return selections
