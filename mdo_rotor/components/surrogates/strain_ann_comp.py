"""The neural-network strain surrogate (:mod:`strain_ann`) as an OpenMDAO component, a drop-in for
the ``max_strain`` output of ``SectionStrainComp`` (Schank 2008, section 5.4)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..structures.section_strain_comp import LOAD_INPUTS
from .strain_ann import NUM_RESPONSES, RESPONSES, StrainANN


class StrainANNComp(om.ExplicitComponent):
    """Maximum section strains from the six beam loads by the trained networks of Schank (2008),
    Eqs. (5.1)-(5.2), one per response, with the networks' analytic partials.

    Inputs are the loads of ``SectionStrainComp`` (same names and units, one entry per load case,
    default the centre of the training ranges); the output ``max_strain`` (num_cases, 7) has its
    layout: ``[eps11, gamma12, gamma13, eps22, gamma23, eps33, von_mises]``, so the thesis'
    constraint on the maximum von Mises strain (Eq. 6.6) is column 6. Each case depends on its own
    loads only, so the partials are block diagonal.

    The networks are valid within the loads they were trained on; ``out_of_range`` chooses what a
    load outside them does: warn (``StrainSurrogateRangeWarning``), raise ``om.AnalysisError`` (so a
    driver can back off), or nothing.
    """

    def initialize(self):
        self.options.declare("surrogate", types=StrainANN, recordable=False,
                             desc="trained StrainANN (see strain_ann.train_strain_ann)")
        self.options.declare("num_cases", types=int, default=1, lower=1, desc="load cases")
        self.options.declare("out_of_range", default="warn", values=("warn", "raise", "ignore"),
                             desc="what loads outside the training ranges do")

    def setup(self):
        surrogate = self.options["surrogate"]
        if not surrogate.is_trained:
            raise ValueError(f"{self.msginfo}: the StrainANN given as 'surrogate' is not trained; train it with "
                             "StrainANN.fit or strain_ann.train_strain_ann first")
        n = self.options["num_cases"]
        for j, (name, units, desc) in enumerate(LOAD_INPUTS):
            self.add_input(name, val=np.full(n, surrogate.center[j]), units=units, desc=desc)
        self.add_output("max_strain", val=np.zeros((n, NUM_RESPONSES)),
                        desc="surrogate maximum over the section of each |strain component| and of the von "
                             f"Mises strain, columns {', '.join(RESPONSES)}")

    def setup_partials(self):
        n = self.options["num_cases"]
        rows = np.arange(n * NUM_RESPONSES)
        cols = np.repeat(np.arange(n), NUM_RESPONSES)        # entry (case, response) depends on load[case]
        for name, _, _ in LOAD_INPUTS:
            self.declare_partials("max_strain", name, rows=rows, cols=cols)

    def _loads(self, inputs) -> np.ndarray:
        return np.stack([inputs[name] for name, _, _ in LOAD_INPUTS], axis=-1)

    def compute(self, inputs, outputs):
        loads = self._loads(inputs)
        surrogate, policy = self.options["surrogate"], self.options["out_of_range"]
        if policy == "raise":
            messages = surrogate.out_of_range(loads)
            if messages:
                raise om.AnalysisError(f"{self.msginfo}: loads outside the surrogate's training ranges: "
                                       + "; ".join(messages))
        outputs["max_strain"] = surrogate.predict(loads, out_of_range=policy)

    def compute_partials(self, inputs, partials):
        # Range handling happened in compute at the same point.
        jacobian = self.options["surrogate"].jacobian(self._loads(inputs), out_of_range="ignore")
        for j, (name, _, _) in enumerate(LOAD_INPUTS):
            partials["max_strain", name] = jacobian[:, :, j].ravel()


__all__ = ["StrainANNComp"]
