"""Response surfaces (:mod:`response_surface`) as an OpenMDAO component that any driver can
optimise: a configuration of :class:`~.surrogate_comp.SurrogateComp`."""

from __future__ import annotations

from .recorded_cases import ResponseSurfaceFit
from .response_surface import QuadraticResponseSurface
from .surrogate_comp import InputSpec, OutputSpec, SurrogateComp, SurrogateLayout


class ResponseSurfaceComp(SurrogateComp):
    """Response surfaces, Eq. (1), as an explicit component with analytic partials
    ``dy/dx = (b + 2Bz)/h``.

    ``surfaces`` is a dict ``{output name: QuadraticResponseSurface}``, a list of surfaces (each
    output named by ``surface.name``) or a :class:`ResponseSurfaceFit`. Inputs are the union of the
    surfaces' inputs (a shared input must have one size and units), with the first surface's
    coding centre as default value (the baseline of a CCD) and the surfaces' ``input_units``;
    outputs are scalars in the surfaces' ``units``. One point (``vec_size`` 1), dense partials.
    """

    def initialize(self):
        # Replaces SurrogateComp's options: the layout is built from the surfaces.
        self.options.declare("surfaces", recordable=False,
                             desc="dict {output: QuadraticResponseSurface}, list of surfaces, or ResponseSurfaceFit")

    def _named_surfaces(self) -> dict:
        surfaces = self.options["surfaces"]
        if isinstance(surfaces, ResponseSurfaceFit):
            surfaces = surfaces.surfaces
        elif isinstance(surfaces, QuadraticResponseSurface):
            surfaces = [surfaces]
        if not isinstance(surfaces, dict):
            surfaces = {s.name: s for s in surfaces} if all(
                isinstance(s, QuadraticResponseSurface) for s in surfaces) else None
        if not surfaces or not all(isinstance(s, QuadraticResponseSurface) for s in surfaces.values()):
            raise ValueError(f"{self.msginfo}: 'surfaces' must be a non-empty dict or list of "
                             "QuadraticResponseSurface, or a ResponseSurfaceFit")
        return surfaces

    def _layout(self) -> SurrogateLayout:
        surfaces = self._named_surfaces()
        inputs = {}                                   # name -> InputSpec
        for out, surface in surfaces.items():
            if not out.isidentifier():
                raise ValueError(f"{self.msginfo}: output name '{out}' is not a valid variable name; pass "
                                 "surfaces as a dict {output_name: surface}")
            offset = 0
            for name, size in surface.inputs:
                declared = (size, surface.input_units.get(name))
                known = (inputs[name].size, inputs[name].units) if name in inputs else declared
                if known != declared:
                    raise ValueError(f"{self.msginfo}: input '{name}' has size/units {known} in one surface and "
                                     f"{declared} in '{out}'")
                inputs.setdefault(name, InputSpec(size=size, units=declared[1], desc="response surface input",
                                                  val=surface.center[offset:offset + size].copy()))
                offset += size
        outputs = {out: OutputSpec(inputs=tuple(name for name, _ in surface.inputs), units=surface.units,
                                   desc=f"response surface of {surface.name}") for out, surface in surfaces.items()}
        return SurrogateLayout(surfaces, inputs, outputs, vec_size=1, sparse_partials=False)


__all__ = ["ResponseSurfaceComp"]
