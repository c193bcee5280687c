"""Planform parameterizations as OpenMDAO components: each outputs one planform field (``chord``
m, ``twist`` or ``sweep`` rad) at the stations of the analysis it feeds, from its parameters; a
chord parameterization also gives the chord at the beam elements, for the section models."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
import openmdao.api as om

from . import parameterizations as kernels

FIELD_UNITS = {"chord": "m", "twist": "rad", "sweep": "rad"}


class _DistributionComp(om.ExplicitComponent):
    """A field at stations ``r_over_R`` (set by the analysis group that adds it) from parameters
    ``PARAMETERS`` (name -> (units: ``"field"`` for the field's own, a unit string or None for
    nondimensional; description)); sizes from :meth:`parameter_sizes`.

    The parameters' starting values are the option ``values``; those it leaves out are fitted
    (:meth:`fit`, least squares) to ``reference``, the rotor file's field at the stations, which
    the analysis group sets, so that an unset parameterization starts from the rotor file's blade
    (exactly where the file's distribution has the parameterization's form). With
    ``element_r_over_R`` a chord parameterization also outputs ``element_chord`` there (the beam
    elements' midpoints), evaluated, not interpolated.
    """

    PARAMETERS: ClassVar[dict] = {}
    FIELDS: ClassVar[tuple] = tuple(FIELD_UNITS)           # the fields the form can describe

    def initialize(self):
        self.options.declare("field", default="chord", values=tuple(FIELD_UNITS), desc="planform field output")
        self.options.declare("r_over_R", types=np.ndarray, default=None, allow_none=True,
                             desc="stations (set by the analysis group)")
        self.options.declare("element_r_over_R", types=np.ndarray, default=None, allow_none=True,
                             desc="beam element midpoints for element_chord (set by the analysis group)")
        self.options.declare("reference", types=np.ndarray, default=None, allow_none=True,
                             desc="the field at the stations that unset parameters are fitted to")
        self.options.declare("values", types=dict, default={}, desc="parameter values (the inputs' defaults)")
        self.declare_parameter_options()

    def declare_parameter_options(self):
        """Options of the subclass (none here)."""

    def parameter_sizes(self) -> dict:
        """Size of each parameter (1 for scalars)."""
        return {name: 1 for name in self.PARAMETERS}

    def kernel(self, x, parameters: dict):
        """(values, {parameter: derivative (stations, size) or (stations,)}) at r/R ``x``."""
        raise NotImplementedError

    def fit(self, x, values) -> dict:
        """Parameters whose distribution fits ``values`` at ``x`` best (least squares)."""
        raise NotImplementedError

    def starting_values(self) -> dict:
        """The option ``values``, completed by the fit to ``reference`` (or an error naming the
        parameters that have neither)."""
        sizes, given = self.parameter_sizes(), dict(self.options["values"])
        unknown = set(given) - set(sizes)
        if unknown:
            raise ValueError(f"{self.msginfo}: unknown parameters {sorted(unknown)}; expected {sorted(sizes)}")
        missing = [name for name in sizes if name not in given]
        if missing:
            reference = self.options["reference"]
            if reference is None:
                raise ValueError(f"{self.msginfo}: no values for {missing} and no reference field to fit them to")
            fitted = self.fit(self.options["r_over_R"], np.asarray(reference, dtype=float))
            given.update({name: fitted[name] for name in missing})
        return {name: np.broadcast_to(np.asarray(given[name], dtype=float), (sizes[name],)).copy()
                for name in sizes}

    def setup(self):
        x = self.options["r_over_R"]
        field = self.options["field"]
        if x is None:
            raise ValueError(f"{self.msginfo}: no stations; add it to an analysis group or set r_over_R")
        if field not in self.FIELDS:
            raise ValueError(f"{self.msginfo}: {type(self).__name__} describes the {' or '.join(self.FIELDS)}, "
                             f"not the {field}")
        sizes = self.parameter_sizes()
        for name, value in self.starting_values().items():
            dimension, desc = self.PARAMETERS[name]
            units = FIELD_UNITS[field] if dimension == "field" else dimension
            self.add_input(name, val=value if sizes[name] > 1 else value[0], units=units, desc=desc)
        self.add_output(field, val=np.zeros(len(x)), units=FIELD_UNITS[field], desc=f"{field} at the stations")
        self.outputs_at = {field: x}
        elements = self.options["element_r_over_R"]
        if field == "chord" and elements is not None:
            self.add_output("element_chord", val=np.zeros(len(elements)), units="m",
                            desc="chord at the beam elements' midpoints")
            self.outputs_at["element_chord"] = elements
        for output, stations in self.outputs_at.items():
            for name, size in sizes.items():
                rows = np.repeat(np.arange(len(stations)), size)
                self.declare_partials(output, name, rows=rows, cols=np.tile(np.arange(size), len(stations)))

    def _parameters(self, inputs) -> dict:
        sizes = self.parameter_sizes()
        return {name: inputs[name] if sizes[name] > 1 else inputs[name][0] for name in sizes}

    def values_at(self, inputs) -> np.ndarray:
        """The field at the stations for parameter values ``inputs`` (name -> array)."""
        return self.kernel(self.options["r_over_R"], self._parameters(inputs))[0]

    def compute(self, inputs, outputs):
        for output, stations in self.outputs_at.items():
            outputs[output] = self.kernel(stations, self._parameters(inputs))[0]

    def compute_partials(self, inputs, partials):
        for output, stations in self.outputs_at.items():
            _, derivatives = self.kernel(stations, self._parameters(inputs))
            for name, value in derivatives.items():
                partials[output, name] = np.asarray(value).ravel()


def _least_squares(basis, values):
    return np.linalg.lstsq(basis, values, rcond=None)[0]


class PolynomialDistributionComp(_DistributionComp):
    """``field(x) = scale sum_k coefficients_k (x - about)^k`` (``parameterizations.polynomial``):
    seed 001's cubic chord (Eq. 27, c/R: ``scale = R``) and twist (Eq. 28, in the field's units,
    rad), or a linear twist with its twist rate (degree 1, ``about = 0``)."""

    PARAMETERS: ClassVar[dict] = {"coefficients": ("field", "polynomial coefficients, constant term first")}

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

    def kernel(self, x, parameters):
        return kernels.polynomial(x, parameters["coefficients"], self.options["about"], self.options["scale"])

    def fit(self, x, values):
        _, d = kernels.polynomial(x, np.zeros(self.options["degree"] + 1), self.options["about"], self.options["scale"])
        return {"coefficients": _least_squares(d["coefficients"], values)}


class TaperedChordComp(_DistributionComp):
    """Seed 001's chord: linear taper from the root chord (Eq. 7) times a tip shape (Eq. 20),
    ``parameterizations.tapered_chord``. Unset, the root chord and taper are the straight line
    that fits the rotor file's chord, with no tip shaping."""

    PARAMETERS: ClassVar[dict] = {"root": ("m", "chord at the rotation axis, c_r"),
                                  "taper_ratio": (None, "c_t/c_r of the taper"),
                                  "tip_length": (None, "alpha, the tip region's length parameter"),
                                  "tip_shape": (None, "p, the tip shape parameter (0: no tip shaping)")}
    FIELDS = ("chord",)

    def kernel(self, x, parameters):
        return kernels.tapered_chord(x, *(parameters[name] for name in self.PARAMETERS))

    def fit(self, x, values):
        a, b = _least_squares(np.stack([np.ones_like(x), x], axis=1), values)
        return {"root": a, "taper_ratio": 1.0 + b / a, "tip_length": 0.01, "tip_shape": 0.0}


class PowerTwistComp(_DistributionComp):
    """Seed 001's twist, Eq. 21: ``theta_r (1 + x^delta (tau - 1))`` (``parameterizations.power_twist``).
    Unset, the linear form (``delta = 1``) that fits the rotor file's twist."""

    PARAMETERS: ClassVar[dict] = {"root": ("rad", "twist at the rotation axis, theta_r"),
                                  "tip_ratio": (None, "tau = theta_t/theta_r"), "exponent": (None, "delta: 1 linear")}
    FIELDS = ("twist", "sweep")

    def kernel(self, x, parameters):
        return kernels.power_twist(x, *(parameters[name] for name in self.PARAMETERS))

    def fit(self, x, values):
        a, b = _least_squares(np.stack([np.ones_like(x), x], axis=1), values)
        if abs(a) < 1e-9:
            raise ValueError(f"{self.msginfo}: the rotor file's {self.options['field']} is zero at r = 0, where Eq. 21 "
                             "scales from; give the parameters in values")
        return {"root": a, "tip_ratio": 1.0 + b / a, "exponent": 1.0}


class LiftingLineSweepComp(_DistributionComp):
    """Sweep of a polynomial quarter-chord line, seed 001 Eqs. 29-31
    (``parameterizations.lifting_line_sweep``): ``coefficients`` are eps_1, eps_2, ... Unset, the
    line whose slope fits the tangent of the rotor file's sweep. With ``radius`` (m; the analysis
    group sets it) the line itself is an output too, ``quarter_chord_offset`` (m, aft of the pitch
    axis) at the same stations: the offsets of the swept sections
    (``structures.swept_sections``)."""

    PARAMETERS: ClassVar[dict] = {"coefficients": (None, "eps_k of x_c/R = sum_k eps_k (r/R)^k, k from 1")}
    FIELDS = ("sweep",)

    def declare_parameter_options(self):
        self.options.declare("degree", types=int, default=2, lower=1, desc="degree of the quarter-chord line")
        self.options.declare("radius", types=float, default=None, allow_none=True,
                             desc="rotor radius (m): output the quarter-chord line too")

    def parameter_sizes(self):
        return {"coefficients": self.options["degree"]}

    def kernel(self, x, parameters):
        return kernels.lifting_line_sweep(x, parameters["coefficients"])

    def fit(self, x, values):
        k = np.arange(1, self.options["degree"] + 1)
        return {"coefficients": _least_squares(k[None, :] * x[:, None] ** (k[None, :] - 1), np.tan(values))}

    def setup(self):
        super().setup()
        if self.options["radius"] is not None:
            x = self.options["r_over_R"]
            self.add_output("quarter_chord_offset", val=np.zeros(len(x)), units="m",
                            desc="quarter-chord line aft of the pitch axis at the stations")
            self.declare_partials("quarter_chord_offset", "coefficients", val=self._offset_rows(x))

    def _offset_rows(self, x):
        """d offset / d eps_k = R x^k (stations, degree)."""
        k = np.arange(1, self.options["degree"] + 1)
        return self.options["radius"] * x[:, None] ** k[None, :]

    def compute(self, inputs, outputs):
        super().compute(inputs, outputs)
        if self.options["radius"] is not None:
            outputs["quarter_chord_offset"] = self._offset_rows(self.options["r_over_R"]) @ inputs["coefficients"]


class PiecewiseLinearComp(_DistributionComp):
    """Values at ``control_points`` (r/R) joined by straight lines, extended linearly beyond the
    first and last (``parameterizations.piecewise_linear``); constant partials. Unset, the
    control values that fit the rotor file's field."""

    PARAMETERS: ClassVar[dict] = {"control_values": ("field", "values at the control points")}

    def declare_parameter_options(self):
        self.options.declare("control_points", types=np.ndarray, desc="r/R of the control points, increasing")

    def parameter_sizes(self):
        return {"control_values": len(self.options["control_points"])}

    def kernel(self, x, parameters):
        matrix = kernels.piecewise_linear(x, self.options["control_points"])
        return matrix @ parameters["control_values"], {"control_values": matrix}

    def fit(self, x, values):
        return {"control_values": _least_squares(kernels.piecewise_linear(x, self.options["control_points"]), values)}


def claim(component, group, what: str) -> None:
    """Mark ``component`` as configured by ``group`` (a component belongs to one model and one
    analysis group sets its stations): another group's claim is an error that says so."""
    owner = getattr(component, "_configured_by", None)
    if owner is not None and owner is not group:
        raise ValueError(f"{what}: this {type(component).__name__} already belongs to another analysis group; "
                         "give each group its own component")
    component._configured_by = group


PARAMETERIZATIONS = (PolynomialDistributionComp, TaperedChordComp, PowerTwistComp, LiftingLineSweepComp,
                     PiecewiseLinearComp)


def add_parameterizations(group, planform: dict, r_over_R, reference: dict, element_r_over_R=None,
                          radius=None) -> set:
    """Add one parameterization per planform field (``planform``: field -> component) to
    ``group`` at the stations ``r_over_R``, each as ``<field>_parameterization`` with its
    parameters promoted as ``<field>_<parameter>`` (``chord_taper_ratio``, ``twist_coefficients``
    ...), its output as the field, and unset parameters fitted to ``reference`` (field -> the
    rotor file's values at the stations); a chord parameterization also gives ``element_chord``
    at ``element_r_over_R`` when given, and with ``radius`` (m) a lifting-line sweep gives its
    ``quarter_chord_offset``. Returns the parameterized fields (and ``quarter_chord_offset``)."""
    for field, comp in planform.items():
        if field not in FIELD_UNITS:
            raise ValueError(f"planform field '{field}' is not one of {', '.join(FIELD_UNITS)}")
        if not isinstance(comp, PARAMETERIZATIONS):
            raise ValueError(f"planform '{field}': {type(comp).__name__} is not a planform parameterization")
        claim(comp, group, f"planform '{field}'")
        comp.options["field"] = field
        comp.options["r_over_R"] = np.asarray(r_over_R, dtype=float)
        comp.options["reference"] = np.asarray(reference[field], dtype=float)
        outputs = [field]
        if field == "chord" and element_r_over_R is not None:
            comp.options["element_r_over_R"] = np.asarray(element_r_over_R, dtype=float)
            outputs.append("element_chord")
        if isinstance(comp, LiftingLineSweepComp) and radius is not None:
            comp.options["radius"] = float(radius)
            outputs.append("quarter_chord_offset")
        group.add_subsystem(f"{field}_parameterization", comp,
                            promotes_inputs=[(name, f"{field}_{name}") for name in comp.PARAMETERS],
                            promotes_outputs=outputs)
    given = set(planform)
    if any(isinstance(comp, LiftingLineSweepComp) and radius is not None for comp in planform.values()):
        given.add("quarter_chord_offset")
    return given
