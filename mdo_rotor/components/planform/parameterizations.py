"""Spanwise distributions of a blade's chord, twist and sweep from a few design parameters, with
their derivatives (pure numpy; the components are in ``parameterization_comps``).

Each function takes the stations ``x = r/R`` (0 < x < 1 for the aerodynamic stations, which are
annulus midpoints) and returns the values and a dict of derivatives with respect to each
parameter, shape (stations,) for a scalar parameter or (stations, parameters) for a vector one.
Equation numbers are those of Chattopadhyay and McCarthy's proprotor report (seed 001).
"""

from __future__ import annotations

import numpy as np

from ...utils.stationwise import linear_interpolation_matrix


def polynomial(x, coefficients, about: float = 0.0, scale: float = 1.0):
    """``f(x) = scale * sum_k c_k (x - about)^k``: the cubic chord and twist of Eqs. 27-28
    (about 0.75, the chord in units of R: ``scale = R``), a linear twist ``theta_0 + theta_tw x``
    (about 0), any degree."""
    x = np.asarray(x, dtype=float)
    powers = (x[:, None] - about) ** np.arange(len(coefficients))[None, :]
    return scale * powers @ np.asarray(coefficients), {"coefficients": scale * powers}


def tapered_chord(x, root, taper_ratio, tip_length, tip_shape):
    """Eq. 20: ``c = c_r [x (lambda - 1) + 1] (1 - x^(1/alpha))^p``, the linear taper of Eq. 7
    (``c_t/c_r = lambda``) times a tip shape that closes the chord at the tip: ``p = 0`` none,
    ``alpha`` the length of the tip region (small: a short tip). Stations inside (0, 1)."""
    x = np.asarray(x, dtype=float)
    taper = x * (taper_ratio - 1.0) + 1.0
    u = x ** (1.0 / tip_length)
    tip = (1.0 - u) ** tip_shape
    chord = root * taper * tip
    d_tip_length = root * taper * tip_shape * (1.0 - u) ** (tip_shape - 1.0) * u * np.log(x) / tip_length**2
    return chord, {"root": taper * tip, "taper_ratio": root * x * tip, "tip_length": d_tip_length,
                   "tip_shape": chord * np.log1p(-u)}


def power_twist(x, root, tip_ratio, exponent):
    """Eq. 21: ``theta = theta_r (1 + x^delta (tau - 1))`` with ``tau = theta_t/theta_r``:
    linear for ``delta = 1``, concave below, convex above."""
    x = np.asarray(x, dtype=float)
    xd = x**exponent
    return root * (1.0 + xd * (tip_ratio - 1.0)), {"root": 1.0 + xd * (tip_ratio - 1.0), "tip_ratio": root * xd,
                                                   "exponent": root * (tip_ratio - 1.0) * xd * np.log(x)}


def lifting_line_sweep(x, coefficients):
    """Eqs. 29-31: the quarter-chord line ``x_c/R = sum_k eps_k y^k`` (k = 1, 2, ...; Eq. 29 has
    two terms) swept by ``Lambda = atan(d x_c / d y)``, positive aft."""
    x = np.asarray(x, dtype=float)
    k = np.arange(1, len(coefficients) + 1)
    slope_rows = k[None, :] * x[:, None] ** (k[None, :] - 1)
    slope = slope_rows @ np.asarray(coefficients)
    return np.arctan(slope), {"coefficients": slope_rows / (1.0 + slope**2)[:, None]}


def piecewise_linear(x, control_points):
    """Values at ``control_points`` (r/R) joined by straight lines (and extended linearly beyond
    the first and last): the matrix from control values to station values."""
    return linear_interpolation_matrix(control_points, x)
