"""A case generator that runs central composite designs (``utils.experimental_designs``: the
designs, their alpha rules and the coded-to-physical mappings) under OpenMDAO's ``DOEDriver`` on
any problem's design variables, and a DOE driver that records failed cases with their status."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.drivers.doe_generators import DOEGenerator

from ..utils.experimental_designs import (  # noqa: F401 - the designs are part of this module's interface
    ALPHA_RULES,
    BOUND_MAPPINGS,
    FRACTIONS,
    axial_distance,
    central_composite_design,
    check_center_points,
    coded_scale,
    two_level_factorial,
)


class CentralCompositeGenerator(DOEGenerator):
    """Case generator of a central composite design for ``om.DOEDriver``.

    Every entry of every design variable (vector variables included, in the driver's order) is one
    factor. The coded design of :func:`central_composite_design` is mapped to each entry's
    ``[lower, upper]`` range by :func:`coded_scale`. The bounds are those the driver sees (scaled
    by ``ref``/``scaler`` if given); the map is linear, so the physical points are the same. Both
    bounds must be finite.

    Parameters
    ----------
    alpha : float or str
        Axial distance or rule ("rotatable", "face_centered", "orthogonal", "spherical").
    center_points : int
        Number of centre runs.
    fraction : {"full", "resolution_v"}
        Factorial part.
    bounds_at : {"factorial", "axial"}
        Which coded level the bounds are: +-1 (the seed's mapping; axial points outside the
        bounds when ``alpha > 1``) or +-alpha (the design stays inside the bounds).
    """

    def __init__(self, alpha="rotatable", center_points: int = 1, fraction: str = "full",
                 bounds_at: str = "factorial"):
        super().__init__()
        check_center_points(center_points)
        if fraction not in FRACTIONS:
            raise ValueError(f"fraction must be one of {FRACTIONS}, got {fraction!r}")
        if bounds_at not in BOUND_MAPPINGS:
            raise ValueError(f"bounds_at must be one of {BOUND_MAPPINGS}, got {bounds_at!r}")
        axial_distance(1, alpha)        # reject a bad alpha now rather than at run time
        self.alpha, self.center_points, self.fraction, self.bounds_at = alpha, center_points, fraction, bounds_at

    def __call__(self, design_vars, model=None):
        """Yield ``[(name, values), ...]`` for every run of the design."""
        names, sizes, lower, upper = [], [], [], []
        for name, meta in design_vars.items():
            size = meta["global_size"] if meta.get("distributed") else meta["size"]
            for key, store in (("lower", lower), ("upper", upper)):
                bound = meta[key]
                if bound is None or not np.all(np.isfinite(bound)) or np.any(np.abs(bound) >= self._inf_bound):
                    raise ValueError(f"design variable '{name}' has no finite {key} bound; a central composite "
                                     "design maps its coded levels onto the bounds")
                store.append(np.broadcast_to(np.asarray(bound, dtype=float).ravel(), (size,)))
            names.append(name)
            sizes.append(size)
        if not names:
            raise ValueError("the problem has no design variables to build a central composite design on")
        num_factors = sum(sizes)
        distance = axial_distance(num_factors, self.alpha, self.center_points, self.fraction)
        try:
            center, half_range = coded_scale(np.concatenate(lower), np.concatenate(upper), distance, self.bounds_at)
        except ValueError as error:
            raise ValueError(f"design variables {names}: {error}") from None
        coded = central_composite_design(num_factors, distance, self.center_points, self.fraction)
        offsets = np.cumsum([0] + sizes)
        for row in center + half_range * coded:
            yield [(name, row[offsets[i]:offsets[i + 1]].copy()) for i, name in enumerate(names)]


class CaseStatusDOEDriver(om.DOEDriver):
    """``om.DOEDriver`` that records each case's success flag and error message.

    OpenMDAO 3.45.1's ``DOEDriver`` catches an ``AnalysisError`` (or any exception) of a case and
    stores ``success = 0`` and the traceback in ``self._metadata``, but it does not hand that
    metadata to the recorder (it lacks ``AnalysisDriver``'s ``_get_recorder_metadata``): the
    recorder writes ``success = 1`` and the outputs left over from the previous case. This driver
    passes the case metadata on, so that a failed case is recorded as failed and a response
    surface fit can skip it.
    """

    def _get_recorder_metadata(self, case_name):
        metadata = dict(getattr(self, "_metadata", None) or {"success": 1, "msg": ""})
        metadata.setdefault("timestamp", None)
        metadata["name"] = case_name
        return metadata


__all__ = ["CaseStatusDOEDriver", "CentralCompositeGenerator", "axial_distance", "central_composite_design",
           "coded_scale", "two_level_factorial"]
