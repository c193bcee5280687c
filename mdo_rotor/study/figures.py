"""What a study's figures share: a figure file, grouped bars (ours beside the paper's), optimizer
or genetic-algorithm convergence histories, objective and design-variable histories, a response surface over
two coded variables (for contour plots) and the N2 diagram of an analysis model.

Figures are drawn on :class:`matplotlib.figure.Figure` objects, without pyplot, so a study sets
no backend and leaves no open figures."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import numpy as np
import openmdao.api as om
from matplotlib.figure import Figure


@contextmanager
def figure_file(path, figsize=(8.0, 4.0), ncols: int = 1, dpi: int = 120, nrows: int = 1):
    """``(figure, axes)`` with ``nrows`` x ``ncols`` axes (one axis for 1 x 1, a flat array
    otherwise), written to ``path`` (PNG at ``dpi``, tight layout) when the block ends without an
    error."""
    figure = Figure(figsize=figsize)
    axes = figure.subplots(nrows, ncols)
    yield figure, axes if nrows * ncols == 1 else axes.ravel()
    figure.tight_layout()
    figure.savefig(path, dpi=dpi)


def grouped_bars(path, categories, series: dict, ylabel: str, title: str, figsize=(8.0, 4.0)) -> None:
    """One group of bars per category, one bar per entry of ``series`` (``{label: values}``, one
    value per category), written to ``path``."""
    with figure_file(path, figsize) as (_, axis):
        width, x = 0.8 / len(series), np.arange(len(categories))
        for k, (label, values) in enumerate(series.items()):
            axis.bar(x + (k - 0.5 * (len(series) - 1)) * width, values, width, label=label)
        axis.set_xticks(x, list(categories))
        axis.set(ylabel=ylabel, title=title)
        axis.legend(fontsize=8)


def convergence_plot(path, histories: dict, xlabel: str, ylabel: str, title: str, figsize=(7.0, 4.0)) -> None:
    """Convergence histories on a log scale: ``{label: (best, mean)}`` draws each label's best
    value per iteration or generation as a line and, when ``mean`` is not None, its population
    mean dotted in the same colour; written to ``path``."""
    with figure_file(path, figsize) as (_, axis):
        for label, (best, mean) in histories.items():
            line, = axis.semilogy(best, label=f"{label}, best")
            if mean is not None:
                axis.semilogy(mean, ":", color=line.get_color(), label=f"{label}, population mean")
        axis.set(xlabel=xlabel, ylabel=ylabel, title=title)
        axis.legend(fontsize=8)


def objective_histories(path, runs: dict, reference: dict, titles: dict) -> None:
    """Objectives cycle by cycle over their ``reference`` values: one panel per objective of
    ``titles`` (``{name: title}``), one line per entry of ``runs`` (``{label: [cycle, ...]}``,
    each cycle a mapping with the objectives' values, as :func:`~mdo_rotor.api.recorded_cycles`
    gives them), written to ``path``."""
    with figure_file(path, (5.5 * len(titles), 4.2), ncols=len(titles)) as (_, axes):
        for axis, (name, title) in zip(np.atleast_1d(axes), titles.items()):
            for label, cycles in runs.items():
                axis.plot([cycle[name] / reference[name] for cycle in cycles], "o-", markersize=3, label=label)
            axis.axhline(1.0, color="grey", linewidth=0.8)
            axis.set(xlabel="cycle", ylabel=f"{name} / reference", title=title)
            axis.legend(fontsize=8)


def design_histories(path, runs: dict, reference: dict, labels: dict | None = None) -> None:
    """The design variables cycle by cycle, over their ``reference`` values (a vector variable by
    the mean of its entries' ratios): one panel per entry of ``runs`` (``{title: [design, ...]}``,
    each design ``{name: values}`` as :func:`~mdo_rotor.api.recorded_cycles` gives them), one line
    per variable (``labels`` names them), written to ``path``."""
    labels = labels or {}
    with figure_file(path, (5.5 * len(runs), 4.2), ncols=len(runs)) as (_, axes):
        for axis, (title, designs) in zip(np.atleast_1d(axes), runs.items()):
            for name, value in reference.items():
                base = np.where(np.asarray(value, dtype=float) == 0.0, 1.0, np.asarray(value, dtype=float))
                ratios = [float(np.mean(np.asarray(design[name], dtype=float) / base)) for design in designs]
                axis.plot(ratios, label=labels.get(name, name))
            axis.axhline(1.0, color="grey", linewidth=0.8)
            axis.set(xlabel="cycle", ylabel="design variable / reference (vectors: mean)", title=title)
            axis.legend(fontsize=7)


def surface_slice(surface, centre, i: int, j: int, bound: float, num: int = 61):
    """``X, Y, Z`` (num, num) of a surface of coded points over variables ``i`` and ``j`` in
    ``[-bound, bound]``, the others held at ``centre``: the arrays ``contourf`` takes."""
    grid = np.linspace(-bound, bound, num)
    X, Y = np.meshgrid(grid, grid)
    points = np.tile(np.asarray(centre, dtype=float), (X.size, 1))
    points[:, i], points[:, j] = X.ravel(), Y.ravel()
    return X, Y, np.array([float(surface(p)) for p in points]).reshape(X.shape)


def draw_figures(results: dict, out, drawers: dict) -> list:
    """Each ``drawers`` entry ``{file name: draw(results, path)}`` drawn into the folder ``out``;
    returns the file names, for the results and the report."""
    for name, draw in drawers.items():
        draw(results, Path(out) / name)
    return list(drawers)


def write_n2(problem: om.Problem, path, title: str | None = None) -> Path:
    """The N2 diagram of the set-up ``problem`` as a self-contained HTML page at ``path``."""
    problem.final_setup()
    om.n2(problem, outfile=str(path), show_browser=False, display_in_notebook=False, title=title)
    return Path(path)
