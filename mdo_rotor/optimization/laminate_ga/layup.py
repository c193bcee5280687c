"""Ply coding and wall layups of the laminate genetic algorithm (Murugan & Ganguli 2005, Eq. 25).

Every wall is laid up as ``[theta_1, (+-theta_2), ..., (+-theta_(n+1))]_s`` with ``theta_1 = 0``
fixed and each ply group ``(+-theta)`` chosen from {0, +-45, 90} (deg). A group is coded as an
integer index into :data:`PLY_ANGLE_CHOICES`; :data:`PLY_GROUPS` holds the two plies of each code,
a ``+-0`` or ``+-90`` group being two identical plies.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

FIXED_OUTER_PLIES = (0.0,)                      # theta_1 = 0 deg, Eq. (25)

# Integer code -> ply angle theta (deg) of a group (theta, -theta). Four codes fill two bits, so no
# code is wasted; +45 and -45 give the same balanced group in two stacking orders.
PLY_ANGLE_CHOICES = (0.0, 45.0, -45.0, 90.0)
PLY_GROUPS = tuple((theta, theta) if theta in (0.0, 90.0) else (theta, -theta) for theta in PLY_ANGLE_CHOICES)

ANGLE_TOLERANCE = 1e-9                          # deg, to match a given angle with a choice


def num_groups_for(plies_per_wall) -> int:
    """Number of chosen ply groups ``n`` in a wall of ``plies_per_wall`` plies laid up as Eq. (25),
    ``[0, (+-theta_2), ..., (+-theta_(n+1))]_s``: ``plies_per_wall = 2 (1 + 2 n)``, i.e. 6, 10,
    14, ..., 26 (seed 002, n = 6), ..."""
    if isinstance(plies_per_wall, bool) or not isinstance(plies_per_wall, int | np.integer) \
            or plies_per_wall < 6 or (plies_per_wall - 2) % 4 != 0:
        raise ValueError("plies_per_wall: an Eq. (25) wall [0, (+-theta_2), ..., (+-theta_(n+1))]_s has "
                         f"2*(1 + 2*n) plies with n >= 1 (6, 10, 14, ..., 26, ...), got {plies_per_wall!r}")
    return (int(plies_per_wall) - 2) // 4


def ply_codes(group_angles, plies_per_wall=None) -> np.ndarray:
    """Integer codes (indices into :data:`PLY_ANGLE_CHOICES`) of the group angles
    ``theta_2..theta_(n+1)`` (deg) of Eq. (25).

    Parameters
    ----------
    group_angles : sequence of float
        One angle per ply group, each one of 0, 45, -45, 90 deg.
    plies_per_wall : int, optional
        When given, the number of groups must be :func:`num_groups_for` of it.

    Returns
    -------
    ndarray of int, shape (n,)
    """
    try:
        angles = np.asarray(group_angles, dtype=float) if is_sequence(group_angles) else None
    except (TypeError, ValueError):
        angles = None
    if angles is None or angles.ndim != 1 or angles.size == 0:
        raise ValueError(f"group_angles: expected a sequence of ply-group angles (deg), got {group_angles!r}")
    if plies_per_wall is not None and angles.size != num_groups_for(plies_per_wall):
        raise ValueError(f"group_angles: a {plies_per_wall}-ply wall has {num_groups_for(plies_per_wall)} ply "
                         f"groups, got {angles.size}")
    choices = np.array(PLY_ANGLE_CHOICES)
    match = np.abs(angles[:, None] - choices[None, :]) <= ANGLE_TOLERANCE
    unknown = ~match.any(axis=1)
    if np.any(unknown):
        raise ValueError(f"group_angles: unknown ply angle {float(angles[unknown][0]):g} deg; the choices are "
                         f"{PLY_ANGLE_CHOICES} deg")
    return np.argmax(match, axis=1)


def wall_layup(group_angles) -> tuple:
    """The whole wall of Eq. (25), outer to inner (deg): ``[0, (+-theta_2), ..., (+-theta_(n+1))]_s``
    with ``(+-theta)`` the pair ``(theta, -theta)`` and ``+-0``, ``+-90`` two identical plies;
    ``2 (1 + 2 n)`` plies for ``n`` groups."""
    half = list(FIXED_OUTER_PLIES)
    for code in ply_codes(group_angles):
        half.extend(PLY_GROUPS[code])
    return tuple(half + half[::-1])


def group_counts(group_angles) -> dict:
    """Ply groups of each kind, ``{0.0: n_0, 45.0: n_45, 90.0: n_90}`` (a +-45 pair in either
    order is a 45 group): what the stiffness of balanced membrane walls depends on, since the
    stacking order and the sign order of a +-45 pair do not change it. Unknown angles are
    refused as by :func:`ply_codes`."""
    angles = [abs(PLY_ANGLE_CHOICES[code]) for code in ply_codes(group_angles)]
    return {kind: angles.count(kind) for kind in (0.0, 45.0, 90.0)}


def ply_counts(ply_angles) -> dict:
    """Plies of each angle in a wall, ``{0.0: n, 45.0: n, -45.0: n, 90.0: n}`` (unknown angles
    are refused as by :func:`ply_codes`)."""
    angles = [PLY_ANGLE_CHOICES[code] for code in ply_codes(ply_angles)]
    return {kind: angles.count(kind) for kind in PLY_ANGLE_CHOICES}


def is_sequence(value) -> bool:
    """Whether ``value`` is a sequence or an array (a string is not)."""
    return not isinstance(value, str) and isinstance(value, Sequence | np.ndarray)
