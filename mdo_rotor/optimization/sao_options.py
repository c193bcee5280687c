"""The options of :class:`~mdo_rotor.optimization.sao.SAODriver` (docs/theory/optimization_sao.md):
the approximations, the move-limit schedule, the convergence tests, the subproblem solver, the
cycle callback and composite objective of the multiobjective formulations, recording."""

from . import approximations
from .driver_core import check_fraction_in_unit_interval, check_fraction_up_to_one, check_non_negative, check_positive


def _callable_or_none(name, value):
    if value is not None and not callable(value):
        raise ValueError(f"option '{name}' must be callable (it is called with the problem); got {value!r}")


def _composite_or_none(name, value):
    if value is not None and not (hasattr(value, "responses") and callable(getattr(value, "compose", None))):
        raise ValueError(f"option '{name}' needs an object with 'responses' (output names) and 'compose(values)' "
                         f"(objective and its gradient); got {value!r}")


def _exponent_bounds(name, value):
    try:
        approximations.exponent_bounds(value)
    except ValueError as error:
        raise ValueError(f"option '{name}': {error}") from None


def declare_sao_options(options) -> None:
    """Declare the SAO driver's options on an OpenMDAO ``OptionsDictionary``."""
    declare = options.declare
    number = (int, float)
    declare("maxiter", types=int, default=50, lower=1, desc="cycles (analysis with derivatives) at most")
    declare("max_analyses", types=int, default=None, allow_none=True, lower=1,
            desc="exact analyses at most (rejected and failed candidates included)")
    declare("approximation", default="exponential", values=approximations.KINDS,
            desc="linear (Eqs. 17-18), two-point exponential (Eqs. 32-33), reciprocal or conservative "
                 "(Starnes-Haftka)")
    declare("exponent_bounds", default=(-1.0, 1.0), check_valid=_exponent_bounds,
            desc="clipping range of the two-point exponents (the seed's [-1, 1])")
    declare("move_limit", types=number, default=0.2, check_valid=check_positive,
            desc="initial move limit (fraction of the variable or of its range; the seed: 10-25 %)")
    declare("move_limit_type", default="fractional", values=("fractional", "range"),
            desc="move limits as a fraction of max(|x|, move_limit_floor) or of upper - lower")
    declare("move_limit_floor", types=number, default=0.1, check_valid=check_positive,
            desc="fractional move limits of variables near zero use this magnitude (driver scaling)")
    declare("move_limit_shrink", types=number, default=0.5, check_valid=check_fraction_in_unit_interval,
            desc="factor on the move limits after a rejected candidate, a failed analysis or an oscillation")
    declare("move_limit_decay", types=number, default=1.0, check_valid=check_fraction_up_to_one,
            desc="factor on every move limit after every cycle (a fixed schedule; 1: none)")
    declare("move_limit_min", types=number, default=1e-3, check_valid=check_positive,
            desc="smallest move limit (the seed went down to 0.1 %)")
    declare("tol", types=number, default=1e-6, check_valid=check_non_negative,
            desc="objective change per cycle, relative to max(|f|, 1) (driver scaling), for convergence")
    declare("converge_cycles", types=int, default=3, lower=1,
            desc="consecutive feasible cycles within tol for convergence")
    declare("kkt_tol", types=number, default=1e-6, check_valid=check_non_negative,
            desc="relative KKT residual of a feasible design at which the approximate problem does not move")
    declare("feasibility_tol", types=number, default=1e-6, check_valid=check_non_negative,
            desc="largest constraint violation of a feasible design (driver scaling)")
    declare("subproblem", default="auto", values=("auto", "SLSQP", "linprog"),
            desc="approximate-problem solver; auto: linprog when every approximation is linear")
    declare("subproblem_maxiter", types=int, default=200, lower=1, desc="SLSQP iterations per subproblem")
    declare("subproblem_tol", types=number, default=1e-14, check_valid=check_positive,
            desc="SLSQP ftol (the subproblem's objective is scaled to its change across the box)")
    declare("cycle_callback", default=None, allow_none=True, recordable=False, check_valid=_callable_or_none,
            desc="called with the problem at the start of every cycle (after its analysis); the "
                 "analysis is then repeated")
    declare("composite_objective", default=None, allow_none=True, recordable=False, check_valid=_composite_or_none,
            desc="the objective as compose(responses): the responses are approximated and composed exactly in "
                 "the subproblem (the K-S envelope and the global criterion of optimization.multiobjective)")
    declare("record_analyses", types=bool, default=True,
            desc="record every exact analysis, not only the cycle points")
    declare("disp", types=bool, default=False, desc="print one line per cycle")
