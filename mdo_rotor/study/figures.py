"""What a study's figures share: a response surface over two coded variables (for contour plots)
and the N2 diagram of an analysis model."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import openmdao.api as om


def surface_slice(surface, centre, i: int, j: int, bound: float, num: int = 61):
    """``X, Y, Z`` (num, num) of a surface of coded points over variables ``i`` and ``j`` in
    ``[-bound, bound]``, the others held at ``centre``: the arrays ``contourf`` takes."""
    grid = np.linspace(-bound, bound, num)
    X, Y = np.meshgrid(grid, grid)
    points = np.tile(np.asarray(centre, dtype=float), (X.size, 1))
    points[:, i], points[:, j] = X.ravel(), Y.ravel()
    return X, Y, np.array([float(surface(p)) for p in points]).reshape(X.shape)


def write_n2(problem: om.Problem, path, title: str | None = None) -> Path:
    """The N2 diagram of the set-up ``problem`` as a self-contained HTML page at ``path``."""
    problem.final_setup()
    om.n2(problem, outfile=str(path), show_browser=False, display_in_notebook=False, title=title)
    return Path(path)
