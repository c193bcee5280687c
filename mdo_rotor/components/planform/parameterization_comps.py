"""Planform parameterizations as OpenMDAO components: each outputs one planform field (``chord``
m, ``twist`` or ``sweep`` rad) at the stations of the analysis it feeds, from its parameters."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
import openmdao.api as om

from . import parameterizations as kernels

FIELD_UNITS = {"chord": "m", "twist": "rad", "sweep": "rad"}


class _DistributionComp(om.ExplicitComponent):
    """A field at stations ``r_over_R`` (set by the analysis group that adds it) from parameters
    ``PARAMETERS`` (name -> (units: ``"field"`` for the field's own, a unit string or None for
    nondimensional; description)), with ``DEFAULTS`` overridden by the option ``values``; sizes
    from :meth:`parameter_sizes`."""

    PARAMETERS: ClassVar[dict] = {}
    DEFAULTS: ClassVar[dict] = {}

    def initialize(self):
        self.options.declare("field", default="chord", values=tuple(FIELD_UNITS), desc="planform field output")
        self.options.declare("r_over_R", types=np.ndarray, default=None, allow_none=True,
                             desc="stations (set by the analysis group)")
        self.options.declare("values", types=dict, default={}, desc="parameter values (the inputs' defaults)")
        self.declare_parameter_options()

    def declare_parameter_options(self):
        """Options of the subclass (none here)."""

    def parameter_sizes(self) -> dict:
        """Size of each parameter (1 for scalars)."""
        return {name: 1 for name in self.PARAMETERS}

    def setup(self):
        x = self.options["r_over_R"]
        if x is None:
            raise ValueError(f"{self.msginfo}: no stations; add it to an analysis group or set r_over_R")
        field = self.options["field"]
        sizes = self.parameter_sizes()
        unknown = set(self.options["values"]) - set(sizes)
        if unknown:
            raise ValueError(f"{self.msginfo}: unknown parameters {sorted(unknown)}; expected {sorted(sizes)}")
        for name, (dimension, desc) in self.PARAMETERS.items():
            units = FIELD_UNITS[field] if dimension == "field" else dimension
            value = self.options["values"].get(name, self.DEFAULTS.get(name, 0.0))
            self.add_input(name, val=np.broadcast_to(np.asarray(value, dtype=float), (sizes[name],)).copy()
                           if sizes[name] > 1 else value, units=units, desc=desc)
        self.add_output(field, val=np.zeros(len(x)), units=FIELD_UNITS[field], desc=f"{field} at the stations")
        self.declare_field_partials(field, sizes, len(x))

    def declare_field_partials(self, field, sizes, num_stations):
        """Each station depends on every parameter: dense columns, analytic values."""
        for name, size in sizes.items():
            rows, cols = np.repeat(np.arange(num_stations), size), np.tile(np.arange(size), num_stations)
            self.declare_partials(field, name, rows=rows, cols=cols)

    def evaluate(self, inputs):
        """(values, {parameter: derivative}) at the stations."""
        raise NotImplementedError

    def compute(self, inputs, outputs):
        outputs[self.options["field"]] = self.evaluate(inputs)[0]

    def compute_partials(self, inputs, partials):
        _, derivatives = self.evaluate(inputs)
        for name, value in derivatives.items():
            partials[self.options["field"], name] = np.asarray(value).ravel()


class PolynomialDistributionComp(_DistributionComp):
    """``field(x) = scale sum_k coefficients_k (x - about)^k`` (``parameterizations.polynomial``):
    seed 001's cubic chord (Eq. 27, c/R: ``scale = R``) and twist (Eq. 28, in the field's units,
    rad), or a linear twist with its twist rate (degree 1, ``about = 0``)."""

    PARAMETERS: ClassVar[dict] = {"coefficients": ("field", "polynomial coefficients, constant term first")}
    DEFAULTS: ClassVar[dict] = {}

    def declare_parameter_options(self):
        self.options.declare("degree", types=int, default=3, lower=0, desc="polynomial degree")
        self.options.declare("about", types=float, default=0.0, desc="r/R of the expansion point")
        self.options.declare("scale", types=float, default=1.0, desc="factor on the polynomial (R for c/R)")

    def parameter_sizes(self):
        return {"coefficients": self.options["degree"] + 1}

    def setup(self):
        if self.options["scale"] != 1.0 and self.options["field"] == "chord":
            # the coefficients are then in units of the scale (chord over R), not metres
            self.PARAMETERS = {"coefficients": (None, "polynomial coefficients of chord/scale, constant first")}
        super().setup()

    def evaluate(self, inputs):
        return kernels.polynomial(self.options["r_over_R"], inputs["coefficients"], self.options["about"],
                                  self.options["scale"])


class TaperedChordComp(_DistributionComp):
    """Seed 001's chord: linear taper from the root chord (Eq. 7) times a tip shape (Eq. 20),
    ``parameterizations.tapered_chord``. The defaults give a rectangular blade of the root chord."""

    PARAMETERS: ClassVar[dict] = {"root": ("m", "chord at the rotation axis, c_r"), "taper_ratio": (None, "c_t/c_r of the taper"),
                  "tip_length": (None, "alpha, the tip region's length parameter"),
                  "tip_shape": (None, "p, the tip shape parameter (0: no tip shaping)")}
    DEFAULTS: ClassVar[dict] = {"root": 0.1, "taper_ratio": 1.0, "tip_length": 0.01, "tip_shape": 0.0}

    def setup(self):
        if self.options["field"] != "chord":
            raise ValueError(f"{self.msginfo}: a taper parameterizes the chord, not the {self.options['field']}")
        super().setup()

    def evaluate(self, inputs):
        return kernels.tapered_chord(self.options["r_over_R"], *(inputs[name][0] for name in self.PARAMETERS))


class PowerTwistComp(_DistributionComp):
    """Seed 001's twist, Eq. 21: ``theta_r (1 + x^delta (tau - 1))`` (``parameterizations.power_twist``)."""

    PARAMETERS: ClassVar[dict] = {"root": ("rad", "twist at the rotation axis, theta_r"),
                  "tip_ratio": (None, "tau = theta_t/theta_r"), "exponent": (None, "delta: 1 linear")}
    DEFAULTS: ClassVar[dict] = {"root": 0.0, "tip_ratio": 0.0, "exponent": 1.0}

    def setup(self):
        if self.options["field"] == "chord":
            raise ValueError(f"{self.msginfo}: Eq. 21 parameterizes an angle (twist or sweep), not the chord")
        super().setup()

    def evaluate(self, inputs):
        return kernels.power_twist(self.options["r_over_R"], *(inputs[name][0] for name in self.PARAMETERS))


class LiftingLineSweepComp(_DistributionComp):
    """Sweep of a polynomial quarter-chord line, seed 001 Eqs. 29-31
    (``parameterizations.lifting_line_sweep``): ``coefficients`` are eps_1, eps_2, ..."""

    PARAMETERS: ClassVar[dict] = {"coefficients": (None, "eps_k of x_c/R = sum_k eps_k (r/R)^k, k from 1")}
    DEFAULTS: ClassVar[dict] = {}

    def declare_parameter_options(self):
        self.options.declare("degree", types=int, default=2, lower=1, desc="degree of the quarter-chord line")

    def parameter_sizes(self):
        return {"coefficients": self.options["degree"]}

    def setup(self):
        if self.options["field"] != "sweep":
            raise ValueError(f"{self.msginfo}: a lifting line gives the sweep, not the {self.options['field']}")
        super().setup()

    def evaluate(self, inputs):
        return kernels.lifting_line_sweep(self.options["r_over_R"], inputs["coefficients"])


class PiecewiseLinearComp(_DistributionComp):
    """Values at ``control_points`` (r/R) joined by straight lines, extended linearly beyond the
    first and last (``parameterizations.piecewise_linear``); constant partials."""

    PARAMETERS: ClassVar[dict] = {"control_values": ("field", "values at the control points")}
    DEFAULTS: ClassVar[dict] = {}

    def declare_parameter_options(self):
        self.options.declare("control_points", types=np.ndarray, desc="r/R of the control points, increasing")

    def parameter_sizes(self):
        return {"control_values": len(self.options["control_points"])}

    def setup(self):
        self.matrix = kernels.piecewise_linear(self.options["r_over_R"], self.options["control_points"])
        super().setup()

    def declare_field_partials(self, field, sizes, num_stations):
        rows, cols = np.nonzero(self.matrix)
        self.declare_partials(field, "control_values", rows=rows, cols=cols, val=self.matrix[rows, cols])

    def evaluate(self, inputs):
        return self.matrix @ inputs["control_values"], {}


PARAMETERIZATIONS = (PolynomialDistributionComp, TaperedChordComp, PowerTwistComp, LiftingLineSweepComp,
                     PiecewiseLinearComp)


def add_parameterizations(group, planform: dict, r_over_R) -> set:
    """Add one parameterization per planform field (``planform``: field -> component) to
    ``group`` at the stations ``r_over_R``, each as ``<field>_parameterization`` with its
    parameters promoted as ``<field>_<parameter>`` (``chord_taper_ratio``, ``twist_coefficients``
    ...) and its output as the field. Returns the parameterized fields."""
    for field, comp in planform.items():
        if field not in FIELD_UNITS:
            raise ValueError(f"planform field '{field}' is not one of {', '.join(FIELD_UNITS)}")
        if not isinstance(comp, PARAMETERIZATIONS):
            raise ValueError(f"planform '{field}': {type(comp).__name__} is not a planform parameterization")
        comp.options["field"] = field
        comp.options["r_over_R"] = np.asarray(r_over_R, dtype=float)
        names = list(comp.PARAMETERS)
        group.add_subsystem(f"{field}_parameterization", comp,
                            promotes_inputs=[(name, f"{field}_{name}") for name in names], promotes_outputs=[field])
    return set(planform)
