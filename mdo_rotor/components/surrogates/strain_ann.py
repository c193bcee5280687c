"""Artificial-neural-network surrogate of the maximum cross-section strains (Schank 2008, ch. 5).

The thesis replaces VABS's 3-D strain recovery at the critical blade section (RSTA 69.75 in) by
feed-forward networks of the six 1-D beam loads ``x = [F1, F2, F3, M1, M2, M3]``, one network per
response: the maximum over the section of each strain component and of the von Mises strain,
Eq. (5.4). Each network has one hidden layer of ``N_H`` tanh nodes and a linear output,

    H_q = tanh(a_q + sum_n b_qn x_n)                                                  (5.1)
    R_k = e_k + sum_q g_kq H_q                                                         (5.2)

trained by minimizing the sum of squared errors ``E = sum (f(x) - R)^2`` (5.3). The procedure
(section 5.4) is: load ranges (Table 15), sampling by a 44-run central composite design plus
1,000 Latin-hypercube cases for training and 300 uniformly random cases for validation (5.4.2),
and goodness of fit as the standard deviation of the error on the training cases ("model fit")
and on the validation cases ("model overall", Table 16).

Here the exact recovery is :class:`~mdo_rotor.components.structures.section_strain_comp.SectionStrainComp`
(thin-walled composite box, strains at points along every wall) and the network is SMT's ``GENN``
(jenn: tanh hidden layer, linear output, least squares, Adam steps with a backtracking line
search). Because the recovery is linear in the loads, it also gives the exact gradient of every
maximum (that of the point attaining it), and GENN can fit values and gradients together
(``gradient_weight`` > 0, an addition to the thesis, which fitted values only).

Arrays: loads (n_cases, 6) in N and N*m, in the order of ``LOAD_NAMES``; maxima (n_cases, 7)
(strain, dimensionless) in the order of ``RESPONSES``, that of ``SectionStrainComp.max_strain``;
gradients (n_cases, 7, 6) in 1/N and 1/(N*m).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units
from smt.sampling_methods import LHS
from smt.surrogate_models import GENN

from ...specs import BoxBeamSection, load
from ...utils.experimental_designs import central_composite_design, coded_scale
from ..structures.recovery import STRAIN_COMPONENTS
from ..structures.section_strain_comp import LOAD_INPUTS, SectionStrainComp

LOAD_NAMES = tuple(name for name, _, _ in LOAD_INPUTS)
LOAD_UNITS = tuple(units for _, units, _ in LOAD_INPUTS)
RESPONSES = STRAIN_COMPONENTS + ("von_mises",)
NUM_LOADS, NUM_RESPONSES = len(LOAD_NAMES), len(RESPONSES)

# Table 15, final ranges after two refinements. The thesis gives no units; pounds and inch-pounds
# fit its blade (F1 = 4,000-50,000 is the centrifugal force of a ~200-lb, ~21-ft blade at 12-25 rad/s).
THESIS_LOAD_RANGES = {
    "axial_force": (4.0e3, 5.0e4, "lbf"),
    "chordwise_shear": (-1.0e4, 1.0e4, "lbf"),
    "flapwise_shear": (-3.0e3, 4.0e3, "lbf"),
    "torque": (-8.0e3, 8.0e3, "inch*lbf"),
    "flap_moment": (-5.0e4, 5.0e4, "inch*lbf"),
    "lag_moment": (-1.0e5, 1.0e5, "inch*lbf"),
}
# Section 5.4.2: a CCD in six variables (44 runs), 1,000 LHS cases, 300 random validation cases.
THESIS_CCD_CASES, THESIS_LHS_CASES, THESIS_VALIDATION_CASES = 44, 1000, 300
# Table 16: hidden nodes, model-fit error std and model-overall (validation) error std (microstrain).
THESIS_TABLE_16 = {
    "von_mises": (16, 38.39, 42.87),
    "eps11": (16, 0.644, 1.634),
    "gamma12": (17, 31.533, 35.601),
    "gamma13": (16, 61.701, 73.721),
    "eps22": (17, 17.299, 26.778),
    "gamma23": (17, 25.262, 28.424),
    "eps33": (17, 22.168, 29.448),
}
THESIS_HIDDEN_NODES = {response: row[0] for response, row in THESIS_TABLE_16.items()}
# Section 5.4.3: the text's von Mises fit std (the table prints 38.39) and its 95.4 % band.
THESIS_TEXT_VON_MISES_FIT_STD, THESIS_VON_MISES_BAND = 38.92, 86.0
RANGE_TOLERANCE = 1e-9          # relative slack on the training bounds (the CCD runs sit on them)
CONSTANT_TOLERANCE = 1e-12      # a response whose spread is below this share of the largest strain is constant


class StrainSurrogateRangeWarning(UserWarning):
    """Loads outside the ranges the strain surrogate was trained on (the thesis: "responses should
    not be extrapolated beyond this limit")."""


def thesis_load_ranges() -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds (6,) of Table 15 in N and N*m, in ``LOAD_NAMES`` order."""
    lower, upper = [], []
    for name, units in zip(LOAD_NAMES, LOAD_UNITS):
        low, high, thesis_units = THESIS_LOAD_RANGES[name]
        lower.append(convert_units(low, thesis_units, units))
        upper.append(convert_units(high, thesis_units, units))
    return np.array(lower), np.array(upper)


def schank2008_rsta69_section() -> BoxBeamSection:
    """The built-in stand-in (``schank2008_rsta69_standin``) for the thesis' RSTA 69.75 section
    (Table 14: IM7/BMI, 50 plies of +-30, +-20 and +-60 deg; the VABS mesh is not published): a
    6 x 2 in graphite/epoxy box of 50 plies per wall, its dimensions and ply split invented (see
    its assumptions: ``mdo-rotor check schank2008_rsta69_standin --json``)."""
    return load("schank2008_rsta69_standin", "section")


def _check_bounds(lower, upper) -> tuple[np.ndarray, np.ndarray]:
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    if lower.shape != (NUM_LOADS,) or upper.shape != (NUM_LOADS,):
        raise ValueError(f"load bounds must have {NUM_LOADS} entries ({', '.join(LOAD_NAMES)}), got shapes "
                         f"{lower.shape} and {upper.shape}")
    if not (np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))):
        raise ValueError("load bounds must be finite")
    bad = np.flatnonzero(upper <= lower)
    if bad.size:
        raise ValueError(f"upper load bound must exceed the lower one; '{LOAD_NAMES[bad[0]]}' has "
                         f"[{lower[bad[0]]:g}, {upper[bad[0]]:g}]")
    return lower, upper


def _check_count(name, value, minimum=1) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def as_loads(loads) -> np.ndarray:
    """Loads as an array (n_cases, 6); one case may be given as a vector of 6."""
    loads = np.asarray(loads, dtype=float)
    if loads.ndim == 1 and loads.size == NUM_LOADS:
        loads = loads[None, :]
    if loads.ndim != 2 or loads.shape[1] != NUM_LOADS:
        raise ValueError(f"loads must have shape (n_cases, {NUM_LOADS}) with columns {', '.join(LOAD_NAMES)}; "
                         f"got shape {loads.shape}")
    if not np.all(np.isfinite(loads)):
        raise ValueError("loads must be finite")
    return loads


def ccd_loads(lower, upper) -> np.ndarray:
    """The thesis' 44-run CCD over the load box (n = 44, 6): the resolution-V half fraction
    ``2^(6-1)`` of the corners and the 12 face-centred axial points, no centre run, so that every
    run lies on the bounds of the ranges."""
    lower, upper = _check_bounds(lower, upper)
    coded = central_composite_design(NUM_LOADS, alpha="face_centered", center_points=0, fraction="resolution_v")
    center, half_range = coded_scale(lower, upper, alpha=1.0, bounds_at="axial")
    return center + half_range * coded


def lhs_loads(lower, upper, num_cases: int = THESIS_LHS_CASES, seed: int = 0) -> np.ndarray:
    """Latin-hypercube loads (num_cases, 6), each range cut into ``num_cases`` equal bins with one
    case per bin, the spread improved by the maximin criterion (SMT ``LHS``; the thesis used
    MATLAB's distance-optimized design)."""
    lower, upper = _check_bounds(lower, upper)
    num_cases = _check_count("num_cases", num_cases)
    return LHS(xlimits=np.column_stack([lower, upper]), criterion="maximin", seed=seed)(num_cases)


def random_loads(lower, upper, num_cases: int = THESIS_VALIDATION_CASES, seed: int = 1) -> np.ndarray:
    """Uniformly random loads (num_cases, 6) within the ranges: the thesis' validation cases."""
    lower, upper = _check_bounds(lower, upper)
    num_cases = _check_count("num_cases", num_cases)
    return lower + (upper - lower) * np.random.default_rng(seed).random((num_cases, NUM_LOADS))


def training_loads(lower, upper, num_lhs: int = THESIS_LHS_CASES, seed: int = 0) -> np.ndarray:
    """CCD followed by LHS cases, (44 + num_lhs, 6)."""
    return np.vstack([ccd_loads(lower, upper), lhs_loads(lower, upper, num_lhs, seed)])


def exact_max_strains(section, loads, points_per_wall: int = 21) -> tuple[np.ndarray, np.ndarray]:
    """Maxima over the section of each |strain component| and of the von Mises strain (n, 7), and
    their gradients with respect to the loads (n, 7, 6), from ``SectionStrainComp`` (all cases in
    one vectorized evaluation; the gradients are its analytic partials)."""
    loads = as_loads(loads)
    num_cases = loads.shape[0]
    problem = om.Problem(reports=False)
    comp = problem.model.add_subsystem(
        "section", SectionStrainComp(section=section, num_cases=num_cases, points_per_wall=points_per_wall))
    problem.setup()
    for j, name in enumerate(LOAD_NAMES):
        problem.set_val(f"section.{name}", loads[:, j])
    problem.run_model()
    maxima = problem.get_val("section.max_strain").copy()
    # Each case's maxima depend on its own loads only: the partials are (n, 7) per load.
    partials = {}
    comp.compute_partials({name: loads[:, j] for j, name in enumerate(LOAD_NAMES)}, partials)
    gradients = np.stack([partials["max_strain", name].reshape(num_cases, NUM_RESPONSES) for name in LOAD_NAMES],
                         axis=-1)
    return maxima, gradients


class StrainANN:
    """One-hidden-layer networks (Eqs. 5.1-5.3) of the maximum section strains, one per response.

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

    @property
    def is_trained(self) -> bool:
        return self._networks is not None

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
        x = self.coded(loads)
        columns = [np.full(x.shape[0], net) if isinstance(net, float) else net.predict_values(x)[:, 0]
                   for net in (networks[r] for r in RESPONSES)]
        return np.column_stack(columns)

    def jacobian(self, loads, out_of_range: str = "warn") -> np.ndarray:
        """Gradients of the predicted maxima with respect to the loads (n, 7, 6), from the network."""
        networks = self._trained()
        loads = as_loads(loads)
        self._handle_range(loads, out_of_range)
        x = self.coded(loads)
        result = np.zeros((x.shape[0], NUM_RESPONSES, NUM_LOADS))
        for k, response in enumerate(RESPONSES):
            network = networks[response]
            if isinstance(network, float):
                continue
            for j in range(NUM_LOADS):
                result[:, k, j] = network.predict_derivatives(x, j)[:, 0] / self.half_range[j]
        return result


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
        Share with |error| <= 86 microstrain, the thesis' 95.4 % band of the von Mises error.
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
