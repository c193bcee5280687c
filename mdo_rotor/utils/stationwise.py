"""Partial derivatives of components whose stations are independent (one cross-section per
spanwise station, one load case per row): block-diagonal sparsity and a complex step that
perturbs one input entry at every station at once.

For an output of ``m`` values and an input of ``n`` values per station, the Jacobian is block
diagonal with ``num_stations`` blocks of ``m x n``. Perturbing entry ``b`` of the input at all
stations together by ``i h`` and reading ``Im(output) / h`` fills column ``b`` of every block in
one evaluation, so a linearization costs ``n`` (not ``num_stations * n``) kernel calls and is
exact to machine precision (Martins, Sturdza & Alonso, ACM TOMS 29(3), 2003).
"""

from __future__ import annotations

import numpy as np

COMPLEX_STEP = 1e-30


def block_pattern(num_stations: int, rows_per_station: int, cols_per_station: int):
    """rows, cols of a block-diagonal Jacobian, ordered (station, row, col)."""
    station = np.arange(num_stations)[:, None, None]
    row = np.arange(rows_per_station)[None, :, None]
    col = np.arange(cols_per_station)[None, None, :]
    rows = np.broadcast_to(station * rows_per_station + row,
                           (num_stations, rows_per_station, cols_per_station))
    cols = np.broadcast_to(station * cols_per_station + col,
                           (num_stations, rows_per_station, cols_per_station))
    return rows.ravel(), cols.ravel()


def declare_block_partials(component, outputs: dict, inputs: dict, num_stations: int):
    """Declare block-diagonal partials of every output (name -> per-station size) with respect to
    every input (name -> per-station size)."""
    for out, m in outputs.items():
        for inp, n in inputs.items():
            rows, cols = block_pattern(num_stations, m, n)
            component.declare_partials(out, inp, rows=rows, cols=cols)


def complex_step_blocks(evaluate, inputs: dict, outputs: list, num_stations: int, step=COMPLEX_STEP):
    """Partials of ``evaluate(inputs) -> {output: array (num_stations, ...)}`` by station-wise
    complex step.

    Parameters
    ----------
    evaluate : callable
        Complex-step safe kernel taking ``{name: array (num_stations, ...)}``.
    inputs : dict
        Real input arrays, each with leading axis ``num_stations``.
    outputs : list
        Names of the outputs to differentiate.

    Returns
    -------
    dict
        ``(output, input) -> flat array`` in the order of :func:`block_pattern`.
    """
    base = {name: np.asarray(value, dtype=complex) for name, value in inputs.items()}
    partials = {}
    for name, value in base.items():
        per_station = value.reshape(num_stations, -1)
        blocks = {out: [] for out in outputs}
        for b in range(per_station.shape[1]):
            perturbed = per_station.copy()
            perturbed[:, b] += 1j * step
            result = evaluate({**base, name: perturbed.reshape(value.shape)})
            for out in outputs:
                blocks[out].append(np.imag(result[out]).reshape(num_stations, -1) / step)
        for out in outputs:
            partials[out, name] = np.stack(blocks[out], axis=-1).ravel()  # (station, row, col)
    return partials


def declare_pointwise_partials(component, outputs, pointwise_inputs, scalar_inputs, size: int):
    """Diagonal partials of pointwise outputs with respect to pointwise inputs (same size) and
    dense columns with respect to scalar inputs."""
    points = np.arange(size)
    for out in outputs:
        if pointwise_inputs:
            component.declare_partials(out, list(pointwise_inputs), rows=points, cols=points)
        if scalar_inputs:
            component.declare_partials(out, list(scalar_inputs), rows=points, cols=np.zeros(size, dtype=int))


def pointwise_complex_step(evaluate, pointwise: dict, scalars: dict, outputs, step=COMPLEX_STEP):
    """Partials of a pointwise kernel (each output point depends only on the same point of the
    pointwise inputs, and on the scalars): one complex evaluation per input.

    Returns ``(output, input) -> flat array`` matching :func:`declare_pointwise_partials`.
    """
    base = {**{k: np.asarray(v, dtype=complex) for k, v in pointwise.items()},
            **{k: complex(np.asarray(v).ravel()[0]) for k, v in scalars.items()}}
    partials = {}
    for name in list(pointwise) + list(scalars):
        result = evaluate({**base, name: base[name] + 1j * step})
        for out in outputs:
            partials[out, name] = (np.imag(result[out]) / step).ravel()
    return partials


def linear_interpolation_matrix(x_from, x_to) -> np.ndarray:
    """Matrix ``A`` (len(x_to), len(x_from)) with ``A @ f(x_from)`` the piecewise-linear
    interpolant of station values at ``x_to``, extrapolated linearly beyond the first and last
    stations (so a linear distribution is reproduced exactly everywhere). A single station gives
    a constant."""
    x_from = np.asarray(x_from, dtype=float)
    x_to = np.atleast_1d(np.asarray(x_to, dtype=float))
    A = np.zeros((x_to.size, x_from.size))
    if x_from.size == 1:
        A[:, 0] = 1.0
        return A
    if np.any(np.diff(x_from) <= 0.0):
        raise ValueError("interpolation stations must increase strictly")
    left = np.clip(np.searchsorted(x_from, x_to, side="right") - 1, 0, x_from.size - 2)
    t = (x_to - x_from[left]) / (x_from[left + 1] - x_from[left])
    rows = np.arange(x_to.size)
    A[rows, left] = 1.0 - t
    A[rows, left + 1] = t
    return A
