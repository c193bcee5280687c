"""Artificial-neural-network surrogate of the maximum cross-section strains (Schank 2008, ch. 5).

The thesis replaces VABS's 3-D strain recovery at the critical blade section (RSTA 69.75 in) by
feed-forward networks of the six 1-D beam loads ``x = [F1, F2, F3, M1, M2, M3]``, one network per
response: the maximum over the section of each strain component and of the von Mises strain,
Eq. (5.4). Each network has one hidden layer of ``N_H`` tanh nodes and a linear output,

    H_q = tanh(a_q + sum_n b_qn x_n)                                                  (5.1)
    R_k = e_k + sum_q g_kq H_q                                                         (5.2)

trained by minimizing the sum of squared errors ``E = sum (f(x) - R)^2`` (5.3). The procedure
(section 5.4) is: load ranges (Table 15), sampling by a central composite design plus
Latin-hypercube cases for training and uniformly random cases for validation (5.4.2), and
goodness of fit as the standard deviation of the error on the training cases ("model fit") and
on the validation cases ("model overall", Table 16).

The thesis' numbers (Table 15 ranges, 5.4.2 sample sizes, Table 16, the 5.4.3 von Mises band) are
read from ``mdo_rotor/data/surrogates/schank2008_strain_surrogate.yaml``, which cites them
(:mod:`strain_ann_reference`); the ``THESIS_*`` names and the functions' defaults come from it.
Load names, sampling and the exact maxima live in :mod:`strain_ann_sampling` and are re-exported
here.

Here the exact recovery is :class:`~mdo_rotor.components.structures.section_strain_comp.SectionStrainComp`
(thin-walled composite box, strains at points along every wall) and the network is SMT's ``GENN``
(jenn: tanh hidden layer, linear output, least squares, Adam steps with a backtracking line
search). Because the recovery is linear in the loads, it also gives the exact gradient of every
maximum (that of the point attaining it), and GENN can fit values and gradients together
(``gradient_weight`` > 0, an addition to the thesis, which fitted values only).

Arrays: loads (n_cases, 6) in N and N*m, in the order of ``LOAD_NAMES``; maxima (n_cases, 7)
(strain, dimensionless) in the order of ``RESPONSES``, that of ``SectionStrainComp.max_strain``;
gradients (n_cases, 7, 6) in 1/N and 1/(N*m). :class:`StrainANN` has the surrogate interface
(:mod:`interface`) on the same arrays: ``predict_values`` (n, 6) -> (n, 7), ``predict_derivatives``
-> (n, 7), and SMT's training verbs.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from smt.surrogate_models import GENN

from ...utils.experimental_designs import coded_scale
from .interface import TrainableSurrogate
from .strain_ann_sampling import (  # noqa: F401  (re-exported: the module's public names)
    LOAD_NAMES, LOAD_UNITS, NUM_LOADS, NUM_RESPONSES, RESPONSES, SCHANK2008, THESIS_CCD_CASES, THESIS_HIDDEN_NODES,
    THESIS_LHS_CASES, THESIS_LOAD_RANGES, THESIS_TABLE_16, THESIS_TEXT_VON_MISES_FIT_STD, THESIS_VALIDATION_CASES,
    THESIS_VON_MISES_BAND, _check_bounds, _check_count, as_loads, ccd_loads, exact_max_strains,
    lhs_loads, random_loads, schank2008_rsta69_section, thesis_load_ranges, training_loads,
)

RANGE_TOLERANCE = 1e-9          # relative slack on the training bounds (the CCD runs sit on them)
CONSTANT_TOLERANCE = 1e-12      # a response whose spread is below this share of the largest strain is constant


class StrainSurrogateRangeWarning(UserWarning):
    """Loads outside the ranges the strain surrogate was trained on (the thesis: "responses should
    not be extrapolated beyond this limit")."""


class StrainANN(TrainableSurrogate):
    """One-hidden-layer networks (Eqs. 5.1-5.3) of the maximum section strains, one per response.

    Trained by :meth:`fit` (loads, maxima, gradients) or by SMT's verbs
    (``set_training_values(loads, maxima)``, ``set_training_derivatives(loads, column, kx)`` per
    load, ``train()``); predicts by :meth:`predict` / :meth:`jacobian` or the interface verbs
    ``predict_values`` / ``predict_derivatives`` (:mod:`interface`; points (n, 6) in N and N*m).

    Parameters
    ----------
    lower, upper : array_like, shape (6,)
        Training ranges of the loads (N, N*m), ``LOAD_NAMES`` order; inputs are coded to [-1, 1].
    hidden_nodes : int or dict
        Hidden nodes of every network, or per response name; default the thesis' Table 16.
    num_iterations : int
        Optimizer iterations per network.
    gradient_weight : float
        Weight of the gradient residuals in GENN's cost (``gamma``); 0 fits values only, Eq. (5.3).
    learning_rate : float
        Initial step of GENN's Adam optimizer (``alpha``; backtracked along each step).
    regularization : float
        Weight decay (``lambd``); 0 is the thesis' plain least squares.
    seed : int
        Seed of the weight initialization (network ``k`` uses ``seed + k``).
    """

    def __init__(self, lower, upper, hidden_nodes=None, num_iterations: int = 5000, gradient_weight: float = 1.0,
                 learning_rate: float = 0.05, regularization: float = 0.0, seed: int = 0):
        self.lower, self.upper = _check_bounds(lower, upper)
        self.center, self.half_range = coded_scale(self.lower, self.upper, alpha=1.0, bounds_at="axial")
        if hidden_nodes is None:
            hidden_nodes = THESIS_HIDDEN_NODES
        if isinstance(hidden_nodes, dict):
            unknown = set(hidden_nodes) - set(RESPONSES)
            if unknown:
                raise ValueError(f"hidden_nodes names unknown responses {sorted(unknown)}; responses are {RESPONSES}")
            missing = set(RESPONSES) - set(hidden_nodes)
            if missing:
                raise ValueError(f"hidden_nodes gives no node count for {sorted(missing)}")
            nodes = {r: _check_count(f"hidden_nodes['{r}']", hidden_nodes[r]) for r in RESPONSES}
        else:
            count = _check_count("hidden_nodes", hidden_nodes)
            nodes = dict.fromkeys(RESPONSES, count)
        self.hidden_nodes = nodes
        self.num_iterations = _check_count("num_iterations", num_iterations)
        for name, value in (("gradient_weight", gradient_weight), ("learning_rate", learning_rate),
                            ("regularization", regularization)):
            if not np.isfinite(value) or value < 0.0 or (name == "learning_rate" and value == 0.0):
                raise ValueError(f"{name} must be a finite number {'> 0' if name == 'learning_rate' else '>= 0'}, "
                                 f"got {value!r}")
        self.gradient_weight, self.learning_rate, self.regularization = gradient_weight, learning_rate, regularization
        self.seed = _check_count("seed", seed, minimum=0)
        self._networks: dict | None = None
        self._training: dict | None = None          # data of set_training_values / set_training_derivatives

    @property
    def is_trained(self) -> bool:
        return self._networks is not None

    @property
    def num_inputs(self) -> int:
        """The six loads, ``LOAD_NAMES`` order."""
        return NUM_LOADS

    @property
    def num_outputs(self) -> int:
        """The seven maxima, ``RESPONSES`` order."""
        return NUM_RESPONSES

    def coded(self, loads) -> np.ndarray:
        """Coded inputs ``(x - c)/h`` (n, 6), -1 and 1 on the training bounds."""
        return (as_loads(loads) - self.center) / self.half_range

    def fit(self, loads, max_strains, gradients=None) -> StrainANN:
        """Train the networks on loads (n, 6), maxima (n, 7) and, if ``gradient_weight`` > 0, their
        gradients (n, 7, 6). A response that is the same in every case (gamma23 of a box whose
        walls are parallel to the axes) is kept as that constant. Returns self."""
        loads = as_loads(loads)
        x = self.coded(loads)
        n = x.shape[0]
        y = np.asarray(max_strains, dtype=float)
        if y.shape != (n, NUM_RESPONSES):
            raise ValueError(f"max_strains must have shape ({n}, {NUM_RESPONSES}) for {n} load cases, got {y.shape}")
        if not np.all(np.isfinite(y)):
            raise ValueError("max_strains must be finite")
        if self.gradient_weight > 0.0:
            if gradients is None:
                raise ValueError("gradient_weight > 0 needs the training gradients (n, 7, 6); pass gradients or "
                                 "set gradient_weight=0")
            gradients = np.asarray(gradients, dtype=float)
            if gradients.shape != (n, NUM_RESPONSES, NUM_LOADS):
                raise ValueError(f"gradients must have shape ({n}, {NUM_RESPONSES}, {NUM_LOADS}), got "
                                 f"{gradients.shape}")
            if not np.all(np.isfinite(gradients)):
                raise ValueError("gradients must be finite")
        out_of_range = self.out_of_range(loads)
        if out_of_range:
            raise ValueError(f"training loads outside the surrogate's ranges: {out_of_range[0]}")
        if n <= NUM_LOADS:
            raise ValueError(f"{n} training cases cannot fit a network of {NUM_LOADS} inputs")
        scale = max(float(np.max(np.abs(y))), np.finfo(float).tiny)
        networks = {}
        for k, response in enumerate(RESPONSES):
            values = y[:, k]
            if np.ptp(values) <= CONSTANT_TOLERANCE * scale:
                networks[response] = float(np.mean(values))
                continue
            network = GENN(hidden_layer_sizes=[self.hidden_nodes[response]], num_iterations=self.num_iterations,
                           alpha=self.learning_rate, gamma=self.gradient_weight, lambd=self.regularization,
                           is_backtracking=True, is_normalize=True, seed=self.seed + k, print_global=False)
            network.set_training_values(x, values[:, None])
            if self.gradient_weight > 0.0:
                coded_gradient = gradients[:, k, :] * self.half_range      # d/dz = h d/dx
                for j in range(NUM_LOADS):
                    network.set_training_derivatives(x, coded_gradient[:, j:j + 1], j)
            network.train()
            networks[response] = network
        self._networks = networks
        return self

    def set_training_values(self, xt, yt) -> None:
        """Store training loads ``xt`` (n, 6) and exact maxima ``yt`` (n, 7) for :meth:`train`
        (forgetting earlier training derivatives)."""
        loads, maxima = as_loads(xt), np.asarray(yt, dtype=float)
        if maxima.shape != (loads.shape[0], NUM_RESPONSES):
            raise ValueError(f"training maxima must have shape ({loads.shape[0]}, {NUM_RESPONSES}) for "
                             f"{loads.shape[0]} load cases, got {maxima.shape}")
        self._training = {"loads": loads.copy(), "maxima": maxima.copy(), "derivatives": {}}

    def set_training_derivatives(self, xt, dyt_dxt, kx: int) -> None:
        """Store ``d(maxima)/d(load kx)`` (n, 7), in 1/N or 1/(N*m), at the loads ``xt`` (n, 6) of
        :meth:`set_training_values` (the networks fit values and gradients at the same cases)."""
        if self._training is None:
            raise ValueError("call set_training_values(xt, yt) before set_training_derivatives")
        kx = self._input_index(kx)
        if not np.array_equal(as_loads(xt), self._training["loads"]):
            raise ValueError("set_training_derivatives takes the training loads of set_training_values")
        column = np.asarray(dyt_dxt, dtype=float)
        if column.shape != self._training["maxima"].shape:
            raise ValueError(f"training derivatives must have shape {self._training['maxima'].shape}, "
                             f"got {column.shape}")
        self._training["derivatives"][kx] = column.copy()

    def train(self) -> None:
        """:meth:`fit` to the stored training values and, if ``gradient_weight`` > 0, the stored
        derivatives with respect to every load."""
        if self._training is None:
            raise ValueError("no training values: call set_training_values(xt, yt) (and set_training_derivatives "
                             "for each load if gradient_weight > 0) before train()")
        derivatives, gradients = self._training["derivatives"], None
        if self.gradient_weight > 0.0:
            missing = [LOAD_NAMES[j] for j in range(NUM_LOADS) if j not in derivatives]
            if missing:
                raise ValueError(f"gradient_weight > 0 needs the training derivatives of every load; none were "
                                 f"set for {missing} (set_training_derivatives, or set gradient_weight=0)")
            gradients = np.stack([derivatives[j] for j in range(NUM_LOADS)], axis=-1)
        self.fit(self._training["loads"], self._training["maxima"], gradients)

    def _trained(self) -> dict:
        if self._networks is None:
            raise RuntimeError("the strain surrogate is not trained: call StrainANN.fit (or train_strain_ann) first")
        return self._networks

    def out_of_range(self, loads) -> list[str]:
        """One message per load outside the training ranges (empty if all are inside)."""
        loads = as_loads(loads)
        slack = RANGE_TOLERANCE * (self.upper - self.lower)
        messages = []
        for j, name in enumerate(LOAD_NAMES):
            column = loads[:, j]
            low, high = column < self.lower[j] - slack[j], column > self.upper[j] + slack[j]
            if np.any(low | high):
                worst = column[low | high][np.argmax(np.abs(column[low | high] - self.center[j]))]
                messages.append(f"'{name}' = {worst:.6g} {LOAD_UNITS[j]} in {int(np.sum(low | high))} case(s), "
                                f"range [{self.lower[j]:.6g}, {self.upper[j]:.6g}]")
        return messages

    def _handle_range(self, loads, out_of_range: str):
        if out_of_range not in ("warn", "raise", "ignore"):
            raise ValueError(f"out_of_range must be 'warn', 'raise' or 'ignore', got {out_of_range!r}")
        if out_of_range == "ignore":
            return
        messages = self.out_of_range(loads)
        if not messages:
            return
        text = "strain surrogate extrapolates: " + "; ".join(messages)
        if out_of_range == "raise":
            raise ValueError(text)
        warnings.warn(text, StrainSurrogateRangeWarning, stacklevel=3)

    def predict(self, loads, out_of_range: str = "warn") -> np.ndarray:
        """Maximum strains (n, 7), ``RESPONSES`` order. Loads outside the training ranges warn
        (:class:`StrainSurrogateRangeWarning`), raise a ValueError, or pass (``out_of_range``)."""
        networks = self._trained()
        loads = as_loads(loads)
        self._handle_range(loads, out_of_range)
        return self._values(networks, self.coded(loads))

    def _values(self, networks, x) -> np.ndarray:
        columns = [np.full(x.shape[0], net) if isinstance(net, float) else net.predict_values(x)[:, 0]
                   for net in (networks[r] for r in RESPONSES)]
        return np.column_stack(columns)

    def _derivatives(self, networks, x, j: int) -> np.ndarray:
        """``d(maxima)/d(load j)`` (n, 7) at coded loads ``x``."""
        result = np.zeros((x.shape[0], NUM_RESPONSES))
        for k, response in enumerate(RESPONSES):
            network = networks[response]
            if not isinstance(network, float):
                result[:, k] = network.predict_derivatives(x, j)[:, 0] / self.half_range[j]
        return result

    def jacobian(self, loads, out_of_range: str = "warn") -> np.ndarray:
        """Gradients of the predicted maxima with respect to the loads (n, 7, 6), from the network."""
        networks = self._trained()
        loads = as_loads(loads)
        self._handle_range(loads, out_of_range)
        x = self.coded(loads)
        return np.stack([self._derivatives(networks, x, j) for j in range(NUM_LOADS)], axis=-1)

    def predict_values(self, x, out_of_range: str = "warn") -> np.ndarray:
        """Maximum strains (n, 7) at loads ``x`` (n, 6) (interface verb; :meth:`predict`)."""
        networks, loads = self._trained(), as_loads(self._interface_points(x))
        self._handle_range(loads, out_of_range)
        return self._values(networks, self.coded(loads))

    def predict_derivatives(self, x, kx: int, out_of_range: str = "warn") -> np.ndarray:
        """``d(maxima)/d(load kx)`` (n, 7) at loads ``x`` (n, 6) (interface verb; column ``kx`` of
        :meth:`jacobian`)."""
        networks, loads, kx = self._trained(), as_loads(self._interface_points(x)), self._input_index(kx)
        self._handle_range(loads, out_of_range)
        return self._derivatives(networks, self.coded(loads), kx)


def train_strain_ann(section=None, lower=None, upper=None, num_lhs: int = THESIS_LHS_CASES, seed: int = 0,
                     points_per_wall: int = 21, **network_options) -> tuple[StrainANN, np.ndarray, np.ndarray]:
    """The thesis' training step: CCD + LHS loads over the ranges (default Table 15), exact maxima
    from the section (default :func:`schank2008_rsta69_section`), networks fitted.

    Returns the trained :class:`StrainANN`, the training loads (n, 6) and exact maxima (n, 7).
    ``network_options`` go to :class:`StrainANN` (``seed`` seeds both the LHS and the networks).
    """
    section = schank2008_rsta69_section() if section is None else section
    if (lower is None) != (upper is None):
        raise ValueError("give both lower and upper load bounds, or neither (the thesis' Table 15)")
    if lower is None:
        lower, upper = thesis_load_ranges()
    loads = training_loads(lower, upper, num_lhs, seed)
    maxima, gradients = exact_max_strains(section, loads, points_per_wall)
    ann = StrainANN(lower, upper, seed=seed, **network_options).fit(loads, maxima, gradients)
    return ann, loads, maxima


@dataclass(frozen=True)
class ErrorStatistics:
    """Statistics of the errors ``predicted - exact`` of one response over a set of cases
    (microstrain, except the shares).

    Attributes
    ----------
    mean, std, max_abs : float
        Mean error, its standard deviation (the thesis' goodness-of-fit measure) and the largest
        |error|.
    within_two_std : float
        Share of the cases with |error - mean| <= 2 std (0.954 for a normal distribution).
    within_thesis_band : float
        Share with |error| <= ``THESIS_VON_MISES_BAND`` microstrain, the thesis' 95.4 % band of the
        von Mises error.
    exact_min, exact_max : float
        Range of the exact response over the cases.
    """

    mean: float
    std: float
    max_abs: float
    within_two_std: float
    within_thesis_band: float
    exact_min: float
    exact_max: float


def error_statistics(predicted, exact) -> dict[str, ErrorStatistics]:
    """Per-response :class:`ErrorStatistics` of predicted against exact maxima, both (n, 7) strains."""
    predicted, exact = np.asarray(predicted, dtype=float), np.asarray(exact, dtype=float)
    if predicted.shape != exact.shape or predicted.ndim != 2 or predicted.shape[1] != NUM_RESPONSES:
        raise ValueError(f"predicted and exact maxima must both have shape (n, {NUM_RESPONSES}); got "
                         f"{predicted.shape} and {exact.shape}")
    if predicted.shape[0] < 2:
        raise ValueError("error statistics need at least two cases")
    error = (predicted - exact) * 1e6
    stats = {}
    for k, response in enumerate(RESPONSES):
        e = error[:, k]
        std = float(np.std(e, ddof=1))
        stats[response] = ErrorStatistics(
            mean=float(np.mean(e)), std=std, max_abs=float(np.max(np.abs(e))),
            within_two_std=float(np.mean(np.abs(e - np.mean(e)) <= 2.0 * std)),
            within_thesis_band=float(np.mean(np.abs(e) <= THESIS_VON_MISES_BAND)),
            exact_min=float(np.min(exact[:, k]) * 1e6), exact_max=float(np.max(exact[:, k]) * 1e6))
    return stats


@dataclass(frozen=True)
class SurrogateValidation:
    """Goodness of fit of a trained surrogate, as in the thesis' section 5.4.3.

    Attributes
    ----------
    ann : StrainANN
    fit, validation : dict of ErrorStatistics
        On the training cases ("model fit") and the random validation cases ("model overall").
    training_loads, validation_loads : ndarray, shapes (n_train, 6), (n_val, 6)
    validation_exact, validation_predicted : ndarray, shape (n_val, 7)
    """

    ann: StrainANN
    fit: dict
    validation: dict
    training_loads: np.ndarray
    validation_loads: np.ndarray
    validation_exact: np.ndarray
    validation_predicted: np.ndarray


def validate_strain_ann(section=None, num_lhs: int = THESIS_LHS_CASES,
                        num_validation: int = THESIS_VALIDATION_CASES, seed: int = 0, points_per_wall: int = 21,
                        **network_options) -> SurrogateValidation:
    """The whole procedure of section 5.4 on the Table 15 ranges: train (:func:`train_strain_ann`),
    then compare with the exact recovery on the training cases and on ``num_validation`` uniformly
    random cases (seeded with ``seed + 1``)."""
    section = schank2008_rsta69_section() if section is None else section
    ann, loads, maxima = train_strain_ann(section, num_lhs=num_lhs, seed=seed, points_per_wall=points_per_wall,
                                          **network_options)
    validation_loads = random_loads(ann.lower, ann.upper, num_validation, seed + 1)
    exact, _ = exact_max_strains(section, validation_loads, points_per_wall)
    predicted = ann.predict(validation_loads)
    return SurrogateValidation(ann, error_statistics(ann.predict(loads), maxima), error_statistics(predicted, exact),
                               loads, validation_loads, exact, predicted)


__all__ = [
    "LOAD_NAMES", "LOAD_UNITS", "RESPONSES", "THESIS_CCD_CASES", "THESIS_HIDDEN_NODES", "THESIS_LHS_CASES",
    "THESIS_LOAD_RANGES", "THESIS_TABLE_16", "THESIS_VALIDATION_CASES", "ErrorStatistics", "StrainANN",
    "StrainSurrogateRangeWarning", "SurrogateValidation", "as_loads", "ccd_loads", "error_statistics",
    "exact_max_strains", "lhs_loads", "random_loads", "schank2008_rsta69_section", "thesis_load_ranges",
    "train_strain_ann", "training_loads", "validate_strain_ann",
]
