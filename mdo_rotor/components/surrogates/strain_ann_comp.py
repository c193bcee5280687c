"""The neural-network strain surrogate (:mod:`strain_ann`) as an OpenMDAO component, a drop-in for
the ``max_strain`` output of ``SectionStrainComp`` (Schank 2008, section 5.4): a configuration of
:class:`~.surrogate_comp.SurrogateComp`."""

from __future__ import annotations

import openmdao.api as om

from ..structures.section_strain_comp import LOAD_INPUTS
from .strain_ann import NUM_RESPONSES, RESPONSES, StrainANN
from .surrogate_comp import InputSpec, OutputSpec, SurrogateComp, SurrogateLayout


class StrainANNComp(SurrogateComp):
    """Maximum section strains from the six beam loads by the trained networks of Schank (2008),
    Eqs. (5.1)-(5.2), one per response, with the networks' analytic partials.

    Inputs are the loads of ``SectionStrainComp`` (same names and units, one entry per load case,
    default the centre of the training ranges); the output ``max_strain`` (num_cases, 7) has its
    layout: ``[eps11, gamma12, gamma13, eps22, gamma23, eps33, von_mises]``, so the thesis'
    constraint on the maximum von Mises strain (Eq. 6.6) is column 6. Each case depends on its own
    loads only, so the partials are block diagonal (declared sparse).

    The networks are valid within the loads they were trained on; ``out_of_range`` chooses what a
    load outside them does: warn (``StrainSurrogateRangeWarning``), raise ``om.AnalysisError`` (so a
    driver can back off), or nothing.
    """

    def initialize(self):
        # Replaces SurrogateComp's options: the layout is built from the network.
        self.options.declare("surrogate", types=StrainANN, recordable=False,
                             desc="trained StrainANN (see strain_ann.train_strain_ann)")
        self.options.declare("num_cases", types=int, default=1, lower=1, desc="load cases")
        self.options.declare("out_of_range", default="warn", values=("warn", "raise", "ignore"),
                             desc="what loads outside the training ranges do")

    def _layout(self) -> SurrogateLayout:
        surrogate = self.options["surrogate"]
        if not surrogate.is_trained:
            raise ValueError(f"{self.msginfo}: the StrainANN given as 'surrogate' is not trained; train it with "
                             "StrainANN.fit or strain_ann.train_strain_ann first")
        n = self.options["num_cases"]
        inputs = {name: InputSpec(units=units, val=surrogate.center[j], desc=desc)
                  for j, (name, units, desc) in enumerate(LOAD_INPUTS)}
        output = OutputSpec(shape=(n, NUM_RESPONSES),
                            desc="surrogate maximum over the section of each |strain component| and of the von "
                                 f"Mises strain, columns {', '.join(RESPONSES)}")
        return SurrogateLayout({"max_strain": surrogate}, inputs, {"max_strain": output}, vec_size=n,
                               sparse_partials=True)

    def compute(self, inputs, outputs):
        if self.options["out_of_range"] == "raise":
            messages = self.options["surrogate"].out_of_range(self._points(inputs, "max_strain"))
            if messages:
                raise om.AnalysisError(f"{self.msginfo}: loads outside the surrogate's training ranges: "
                                       + "; ".join(messages))
        super().compute(inputs, outputs)

    def _predict_values(self, output, surrogate, points):
        return surrogate.predict_values(points, out_of_range=self.options["out_of_range"])

    def _predict_derivatives(self, output, surrogate, points, kx):
        # Range handling happened in compute at the same point.
        return surrogate.predict_derivatives(points, kx, out_of_range="ignore")


__all__ = ["StrainANNComp"]
