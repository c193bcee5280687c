"""One OpenMDAO component for every surrogate of the interface (:mod:`interface`): response
surfaces, the strain networks, SMT models, with analytic partials from ``predict_derivatives``.

Each output is one surrogate; its points (vec_size, k) are the values of its input variables, in
order, side by side: with vec_size points, an input of ``size`` values per point fills ``size``
columns. The partials are per point, so block diagonal over the points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import openmdao.api as om

from .interface import Surrogate


@dataclass(frozen=True, eq=False)
class InputSpec:
    """An input variable of a :class:`SurrogateComp`.

    Attributes
    ----------
    size : int
        Values per point: the columns of the surrogates' points it fills.
    units : str, optional
        Units (those of the surrogates' training data or coefficients).
    val : float or array_like
        Default: per point (scalar or (size,)), the same at every point, or the variable's shape.
    desc : str
    shape : tuple, optional
        Shape of the variable; default ``(vec_size,)`` for size 1, ``(size,)`` for vec_size 1,
        else ``(vec_size, size)``. Any shape of ``vec_size * size`` entries, read row-major as
        (vec_size, size).
    """

    size: int = 1
    units: str | None = None
    val: object = 0.0
    desc: str = ""
    shape: tuple | None = None


@dataclass(frozen=True, eq=False)
class OutputSpec:
    """An output variable of a :class:`SurrogateComp` (one surrogate's ``m`` responses per point).

    Attributes
    ----------
    inputs : sequence of str, optional
        Input variables, in order, whose values make the surrogate's points; default all inputs.
    units : str, optional
    desc : str
    shape : tuple, optional
        Default ``(vec_size,)`` for m = 1, ``(m,)`` for vec_size 1, else ``(vec_size, m)``; any
        shape of ``vec_size * m`` entries, filled row-major from the (vec_size, m) prediction.
    """

    inputs: tuple | None = None
    units: str | None = None
    desc: str = ""
    shape: tuple | None = None


@dataclass(frozen=True, eq=False)
class SurrogateLayout:
    """Everything a :class:`SurrogateComp` is built from (what its ``_layout`` returns).

    ``surrogates`` {output: surrogate}; ``inputs`` {name: size or InputSpec} or a list of names,
    ``(name, size)`` or ``(name, InputSpec)``; ``outputs`` {output: OutputSpec} (optional per
    output); ``vec_size`` points; ``sparse_partials`` None (sparse for vec_size > 1), True, False.
    """

    surrogates: dict
    inputs: object
    outputs: dict | None = None
    vec_size: int = 1
    sparse_partials: bool | None = None


def _default_shape(vec_size: int, size: int) -> tuple:
    return (vec_size,) if size == 1 else (size,) if vec_size == 1 else (vec_size, size)


class SurrogateComp(om.ExplicitComponent):
    """Surrogates of the interface (:mod:`interface`) as an explicit component.

    Options: ``surrogates`` {output name: surrogate} (trained, each predicting (n, m) from (n, k)
    points); ``inputs``: the input variables and their values per point, as ``["a", ("b", 2)]``,
    ``{"a": 1, "b": InputSpec(size=2, units="m")}`` or with ``(name, InputSpec)`` entries;
    ``outputs`` {output name: OutputSpec} (which inputs, units, shape); ``vec_size`` points
    evaluated together; ``sparse_partials``. The sizes of an output's inputs must add up to its
    surrogate's ``num_inputs``.

    Subclasses (:class:`ResponseSurfaceComp`, :class:`StrainANNComp`) declare their own options
    and build the layout from them by overriding ``_layout``; ``_predict_values`` and
    ``_predict_derivatives`` are the hooks through which every prediction passes.
    """

    def initialize(self):
        self.options.declare("surrogates", types=dict, recordable=False,
                             desc="{output name: surrogate of mdo_rotor.components.surrogates.interface}")
        self.options.declare("inputs", types=(list, tuple, dict),
                             desc="input variables: names, (name, size), (name, InputSpec) or {name: size|InputSpec}")
        self.options.declare("outputs", types=dict, default=None, allow_none=True, recordable=False,
                             desc="{output name: OutputSpec}: inputs, units, desc, shape of each output")
        self.options.declare("vec_size", types=int, default=1, lower=1, desc="points evaluated together")
        self.options.declare("sparse_partials", types=bool, default=None, allow_none=True,
                             desc="declare block-diagonal partials sparse (default: when vec_size > 1)")

    def _layout(self) -> SurrogateLayout:
        """The component's surrogates and variables (from the options; subclasses override)."""
        o = self.options
        return SurrogateLayout(o["surrogates"], o["inputs"], o["outputs"], o["vec_size"], o["sparse_partials"])

    # Layout checks

    def _input_specs(self, inputs) -> dict:
        items = inputs.items() if isinstance(inputs, dict) else inputs
        specs = {}
        for item in items:
            if isinstance(item, str):
                name, spec = item, InputSpec()
            elif isinstance(item, (tuple, list)) and len(item) == 2:
                name, spec = item
            else:
                raise ValueError(f"{self.msginfo}: an input is a name, (name, size) or (name, InputSpec), got {item!r}")
            if not isinstance(spec, InputSpec):
                spec = InputSpec(size=spec)
            if not isinstance(name, str) or not name.isidentifier():
                raise ValueError(f"{self.msginfo}: input name {name!r} is not a valid variable name")
            if name in specs:
                raise ValueError(f"{self.msginfo}: input '{name}' is given twice")
            if isinstance(spec.size, bool) or not isinstance(spec.size, (int, np.integer)) or spec.size < 1:
                raise ValueError(f"{self.msginfo}: input '{name}' must have a positive integer size, got {spec.size!r}")
            specs[name] = spec
        if not specs:
            raise ValueError(f"{self.msginfo}: a surrogate component needs at least one input")
        return specs

    def _shape(self, kind: str, name: str, shape, vec_size: int, size: int) -> tuple:
        if shape is None:
            return _default_shape(vec_size, size)
        shape = tuple(int(d) for d in np.atleast_1d(shape))
        if int(np.prod(shape)) != vec_size * size:
            raise ValueError(f"{self.msginfo}: {kind} '{name}' has shape {shape}, which does not hold vec_size x size "
                             f"= {vec_size} x {size} values")
        return shape

    def _check_layout(self, layout: SurrogateLayout):
        surrogates, n = layout.surrogates, layout.vec_size
        if not isinstance(surrogates, dict) or not surrogates:
            raise ValueError(f"{self.msginfo}: 'surrogates' must be a non-empty dict {{output name: surrogate}}")
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"{self.msginfo}: vec_size must be a positive integer, got {n!r}")
        inputs = self._input_specs(layout.inputs)
        output_specs = dict(layout.outputs or {})
        unknown = sorted(set(output_specs) - set(surrogates))
        if unknown:
            raise ValueError(f"{self.msginfo}: 'outputs' names {unknown}, which are not outputs of 'surrogates' "
                             f"({sorted(surrogates)})")
        outputs = {}
        for out, surrogate in surrogates.items():
            if not isinstance(out, str) or not out.isidentifier():
                raise ValueError(f"{self.msginfo}: output name {out!r} is not a valid variable name")
            if out in inputs:
                raise ValueError(f"{self.msginfo}: '{out}' names both an input and an output")
            if not isinstance(surrogate, Surrogate):
                raise ValueError(f"{self.msginfo}: the surrogate of output '{out}' is a {type(surrogate).__name__}, "
                                 "not a surrogate of mdo_rotor.components.surrogates.interface")
            if not surrogate.is_trained:
                raise ValueError(f"{self.msginfo}: the surrogate of output '{out}' is not trained; train it "
                                 "before setup")
            spec = output_specs.get(out, OutputSpec())
            if not isinstance(spec, OutputSpec):
                raise ValueError(f"{self.msginfo}: outputs['{out}'] must be an OutputSpec, got {type(spec).__name__}")
            names = tuple(inputs) if spec.inputs is None else tuple(spec.inputs)
            missing = [name for name in names if name not in inputs]
            if missing or len(set(names)) != len(names):
                raise ValueError(f"{self.msginfo}: output '{out}' takes inputs {list(names)}; "
                                 + (f"{missing} are not inputs ({list(inputs)})" if missing else "one repeats"))
            columns, offset = [], 0
            for name in names:
                columns.append((name, int(inputs[name].size), offset))
                offset += int(inputs[name].size)
            if offset != surrogate.num_inputs:
                raise ValueError(f"{self.msginfo}: output '{out}': its inputs {list(names)} give {offset} values per "
                                 f"point, its surrogate takes {surrogate.num_inputs}")
            m = int(surrogate.num_outputs)
            outputs[out] = (surrogate, spec, tuple(columns), m, self._shape("output", out, spec.shape, n, m))
        sparse = n > 1 if layout.sparse_partials is None else bool(layout.sparse_partials)
        return inputs, outputs, int(n), sparse

    # OpenMDAO

    def setup(self):
        inputs, self._outputs_info, self._vec_size, self._sparse = self._check_layout(self._layout())
        n = self._vec_size
        for name, spec in inputs.items():
            size = int(spec.size)
            shape = self._shape("input", name, spec.shape, n, size)
            val = np.asarray(spec.val, dtype=float)
            try:
                default = val.copy() if val.shape == shape else np.broadcast_to(val, (n, size)).reshape(shape)
            except ValueError:
                raise ValueError(f"{self.msginfo}: the default of input '{name}' has shape {val.shape}; give one "
                                 f"value, {size} per point, or shape {shape}") from None
            self.add_input(name, val=default, units=spec.units, desc=spec.desc)
        for out, (surrogate, spec, _, _, shape) in self._outputs_info.items():
            self.add_output(out, val=np.zeros(shape), units=spec.units,
                            desc=spec.desc or f"surrogate {type(surrogate).__name__}")

    def setup_partials(self):
        n = self._vec_size
        for out, (_, _, columns, m, _) in self._outputs_info.items():
            for name, size, _ in columns:
                if self._sparse:                     # entry (point i, response a, value b) of each block
                    i, a, b = np.meshgrid(np.arange(n), np.arange(m), np.arange(size), indexing="ij")
                    self.declare_partials(out, name, rows=(i * m + a).ravel(), cols=(i * size + b).ravel())
                else:
                    self.declare_partials(out, name)

    def _points(self, inputs, output: str) -> np.ndarray:
        """The points (vec_size, k) of ``output``'s surrogate at the current inputs."""
        n = self._vec_size
        return np.concatenate([np.reshape(inputs[name], (n, size)) for name, size, _ in self._outputs_info[output][2]],
                              axis=1)

    def _predict_values(self, output: str, surrogate, points) -> np.ndarray:
        """Hook: the surrogate's values (vec_size, m) at ``points``."""
        return surrogate.predict_values(points)

    def _predict_derivatives(self, output: str, surrogate, points, kx: int) -> np.ndarray:
        """Hook: the surrogate's derivatives (vec_size, m) with respect to column ``kx``."""
        return surrogate.predict_derivatives(points, kx)

    def _checked(self, output: str, array, what: str) -> np.ndarray:
        expected = (self._vec_size, self._outputs_info[output][3])
        array = np.asarray(array)
        if array.shape != expected:
            raise ValueError(f"{self.msginfo}: the surrogate of '{output}' returned {what} of shape {array.shape}, "
                             f"expected {expected}")
        return array

    def compute(self, inputs, outputs):
        for out, (surrogate, _, _, _, shape) in self._outputs_info.items():
            values = self._predict_values(out, surrogate, self._points(inputs, out))
            outputs[out] = self._checked(out, values, "values").reshape(shape)

    def compute_partials(self, inputs, partials):
        n = self._vec_size
        for out, (surrogate, _, columns, m, _) in self._outputs_info.items():
            points = self._points(inputs, out)
            for name, size, offset in columns:
                block = np.stack([self._checked(out, self._predict_derivatives(out, surrogate, points, offset + b),
                                                "derivatives") for b in range(size)], axis=-1)   # (n, m, size)
                if self._sparse:
                    partials[out, name] = block.ravel()
                else:
                    dense = np.zeros((n, m, n, size), dtype=block.dtype)
                    dense[np.arange(n), :, np.arange(n), :] = block
                    partials[out, name] = dense.reshape(n * m, n * size)


__all__ = ["InputSpec", "OutputSpec", "SurrogateComp", "SurrogateLayout"]
