"""Fan plot: blade frequencies against rotor speed with the per-rev lines."""

from __future__ import annotations

import numpy as np

from .modes import MODE_TYPES, rigid_blade_frequencies, rotor_modes

COLORS = {"flap": "tab:blue", "lag": "tab:red", "torsion": "tab:green"}
PLOT_FORMATS = {"png": "PNG image", "pdf": "PDF document", "svg": "SVG drawing"}


def fan_data(rotor, speeds, num_modes: int = 6, num_elements: int = 20, collective: float = 0.0):
    """Frequencies (rad/s) and types of the lowest modes at each rotor speed (rad/s).

    Returns
    -------
    frequencies : ndarray, shape (n_speeds, num_modes)
    types : list of tuple
        Mode types at each speed.
    """
    speeds = np.asarray(speeds, dtype=float)
    if rotor.blade is not None and rotor.blade.rigid:
        rows = [rigid_blade_frequencies(rotor, s) for s in speeds]
        kinds = [k for k in ("flap", "lag") if np.isfinite(rows[0][k])]
        return np.array([[row[k] for k in kinds] for row in rows]), [tuple(kinds)] * speeds.size
    frequencies, types = [], []
    for speed in speeds:
        modes = rotor_modes(rotor, speed, num_elements, num_modes, collective)
        frequencies.append(modes.frequencies)
        types.append(modes.types)
    return np.array(frequencies), types


def plot_fan(rotor, path, speed_range=(0.0, 1.2), num_modes: int = 6, num_elements: int = 20,
             collective: float = 0.0, points: int = 25):
    """Write the fan plot of ``rotor`` (PNG, PDF or SVG by the suffix of ``path``): frequency against rotor speed from
    ``speed_range[0]`` to ``speed_range[1]`` times the nominal rotor speed, modes coloured by
    their dominant motion, per-rev lines 1..N, the nominal speed marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nominal = rotor.rotor_speed
    speeds = np.linspace(speed_range[0] * nominal, speed_range[1] * nominal, points)
    frequencies, types = fan_data(rotor, speeds, num_modes, num_elements, collective)
    rpm = speeds * 60.0 / (2.0 * np.pi)
    figure, axes = plt.subplots(figsize=(7.0, 5.5))
    top = np.nanmax(frequencies[np.isfinite(frequencies)]) * 1.05
    for n in range(1, min(int(top / speeds[-1]) + 2, 13)):   # at most 12 per-rev lines
        axes.plot(rpm, n * speeds / (2.0 * np.pi), color="0.75", lw=0.8, zorder=0)
        axes.text(rpm[-1], n * speeds[-1] / (2.0 * np.pi), f" {n}/rev", color="0.5", fontsize=8, va="center")
    for j in range(frequencies.shape[1]):
        axes.plot(rpm, frequencies[:, j] / (2.0 * np.pi), color="0.3", lw=0.8)
        for kind in MODE_TYPES:
            mask = np.array([t[j] == kind for t in types])
            if mask.any():
                axes.plot(rpm[mask], frequencies[mask, j] / (2.0 * np.pi), "o", ms=3.5, color=COLORS[kind],
                          label=kind)
    axes.axvline(nominal * 60.0 / (2.0 * np.pi), color="k", ls="--", lw=0.8)
    handles, labels = axes.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    axes.legend(unique.values(), unique.keys(), loc="upper left")
    axes.set_xlabel("rotor speed (rpm)")
    axes.set_ylabel("frequency (Hz)")
    axes.set_ylim(0.0, top / (2.0 * np.pi))
    axes.set_title(f"Fan plot: {rotor.name}")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return frequencies, types
