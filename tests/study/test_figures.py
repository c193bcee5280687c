"""Figures a study writes (mdo_rotor.study.figures): PNG files drawn without pyplot.

A PNG starts with the eight-byte signature 89 50 4E 47 0D 0A 1A 0A, and its IHDR chunk (bytes 16-24)
holds the width and height in pixels, big-endian: ``figsize * dpi`` (savefig without a tight bounding
box keeps the figure size)."""

import struct

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mdo_rotor.api import convergence_plot, figure_file, grouped_bars

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(path):
    """(width, height) in pixels of a PNG file, which must have the PNG signature."""
    data = path.read_bytes()
    assert len(data) > 0 and data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


@pytest.fixture(autouse=True)
def no_open_figures():
    """Every test starts and must end without pyplot figures."""
    plt.close("all")
    yield
    assert plt.get_fignums() == []


def test_figure_file_writes_a_png_of_figsize_times_dpi(tmp_path):
    path = tmp_path / "one.png"
    with figure_file(path, figsize=(5.0, 3.0), dpi=100) as (figure, axis):
        axis.plot([0, 1, 2], [1, 0, 1])
        assert not path.exists()                      # written when the block ends
    assert png_size(path) == (500, 300)
    assert figure.axes == [axis]


def test_figure_file_with_columns_gives_axes_side_by_side(tmp_path):
    path = tmp_path / "three.png"
    with figure_file(path, figsize=(9.0, 3.0), ncols=3, dpi=50) as (_, axes):
        assert len(axes) == 3
        for k, axis in enumerate(axes):
            axis.plot([0, 1], [0, k])
        lefts = [axis.get_position().x0 for axis in axes]
        assert lefts == sorted(lefts)
    assert png_size(path) == (450, 150)


def test_figure_file_writes_nothing_when_the_block_raises(tmp_path):
    path = tmp_path / "broken.png"
    with pytest.raises(RuntimeError, match="drawing failed"), figure_file(path) as (_, axis):
        axis.plot([0, 1], [0, 1])
        raise RuntimeError("drawing failed")
    assert not path.exists()


def test_grouped_bars_draws_one_bar_per_series_and_category(tmp_path):
    path = tmp_path / "bars.png"
    grouped_bars(path, ["flap", "lag", "torsion"], {"ours": [1.15, 0.74, 4.55], "paper": [1.146, 0.744, 4.551]},
                 "frequency (/rev)", "Table 3", figsize=(6.0, 4.0))
    assert png_size(path) == (720, 480)                # 6 x 4 in at the default 120 dpi


def test_grouped_bars_with_one_series(tmp_path):
    path = tmp_path / "single.png"
    grouped_bars(path, ("a", "b"), {"only": np.array([2.0, 3.0])}, "value", "one series")
    assert png_size(path) == (960, 480)                # default figsize (8, 4)


def test_convergence_plot_with_and_without_means(tmp_path):
    path = tmp_path / "convergence.png"
    best = np.array([1.0, 0.3, 0.1, 0.1, 0.02])
    convergence_plot(path, {"run 1": (best, best * 3.0), "run 2": (best * 0.5, None)}, "generation",
                     "objective J", "GA convergence")
    assert png_size(path) == (840, 480)                # default figsize (7, 4) at 120 dpi


def test_figure_file_with_rows_and_columns_gives_a_flat_array_of_axes(tmp_path):
    """nrows x ncols axes, as one flat array in row order, and no others on the figure."""
    path = tmp_path / "grid.png"
    with figure_file(path, figsize=(6.0, 4.0), ncols=2, nrows=2, dpi=50) as (figure, axes):
        assert len(axes) == 4 and len(figure.axes) == 4
        for axis in axes:
            axis.plot([0, 1], [1, 0])
    assert path.stat().st_size > 0


def test_objective_and_design_histories_write_their_figures(tmp_path):
    """Objective histories (a panel per objective) and design histories (a panel per run) write PNGs, a
    negative reference included (the ratio keeps its sign)."""
    from mdo_rotor.api import design_histories, objective_histories

    runs = {"A": [{"f": 2.0}, {"f": 1.0}], "B": [{"f": 2.0}, {"f": 1.5}, {"f": 1.2}]}
    objective_histories(tmp_path / "objectives.png", runs, {"f": 2.0}, {"f": "an objective"})
    design_histories(tmp_path / "designs.png", {"A": [{"x": [1.0, -2.0]}, {"x": [1.5, -2.0]}]}, {"x": [1.0, -2.0]})
    assert (tmp_path / "objectives.png").read_bytes().startswith(b"\x89PNG")
    assert (tmp_path / "designs.png").read_bytes().startswith(b"\x89PNG")
