"""The options of :class:`~mdo_rotor.optimization.grg.GRGDriver` (docs/theory/optimization_grg.md):
the partition, the inequality handling and its penalty continuation, the radii of convergence,
the line search, the Newton restoration and the termination tolerances."""


def declare_grg_options(options) -> None:
    """Declare the GRG driver's options on an OpenMDAO ``OptionsDictionary``."""
    declare = options.declare
    declare("dependent", default=None, allow_none=True,
            desc="dependent design variables: names or (name, index) pairs, one per equality (and slack); "
                 "None: chosen automatically")
    declare("inequality", default="penalty", values=("penalty", "slack"),
            desc="inequality constraints by exterior penalty (Eq. 3.15) or slack variables (Eq. 3.13)")
    declare("penalty", types=float, default=10.0, lower=0.0, desc="initial penalty weight r_p")
    declare("penalty_growth", types=float, default=10.0, lower=1.0, desc="r_p factor per continuation")
    declare("penalty_increases", types=int, default=6, lower=0, desc="continuations of r_p at most")
    declare("slack_restoration", types=bool, default=True,
            desc="penalty: when two successive r_p leave the same inequalities violated, or after the last "
                 "continuation, give those slack variables (g + s = 0, s >= 0) and iterate on")
    declare("radius", types=dict, default={},
            desc="radius of convergence per independent design variable (its units; scalar or per entry); "
                 "default: a fifth of its span")
    declare("step", types=float, default=0.1, lower=1e-12,
            desc="line-search step of the leading variable, as a fraction of its span")
    declare("max_step_cuts", types=int, default=4, lower=0,
            desc="restoration failures (each halving the step) before a line search ends")
    declare("max_line_steps", types=int, default=50, lower=1, desc="finite steps per line search at most")
    declare("refine", types=bool, default=True,
            desc="try the minimum of a parabola through the bracketing steps of a line search")
    declare("gradient", default="totals", values=("totals", "fd"),
            desc="gradients: the model's total derivatives, or forward differences by the driver")
    declare("fd_step", types=float, default=1e-6, lower=0.0,
            desc="relative forward-difference step with gradient='fd' (of max(|x|, span))")
    declare("newton_maxiter", types=int, default=20, lower=1, desc="restoration Newton iterations")
    declare("jacobian_reuse", types=int, default=1, lower=1,
            desc="restoration Newton iterations per Jacobian J_D")
    declare("feasibility_tol", types=float, default=1e-8, lower=0.0,
            desc="largest scaled constraint violation: equality residual of every trimmed point, "
                 "inequality excess of a successful result")
    declare("gradient_tol", types=float, default=1e-6, lower=0.0,
            desc="stop when every span-scaled reduced-gradient component is below this (objective units)")
    declare("step_tol", types=float, default=1e-8, lower=0.0,
            desc="stop when the accepted step is below this fraction of every span")
    declare("objective_tol", types=float, default=1e-8, lower=0.0,
            desc="stop when the scaled objective changes less than this between iterations")
    declare("maxiter", types=int, default=100, lower=1, desc="outer iterations (line searches)")
    declare("repartition_ratio", types=float, default=0.1, lower=0.0, upper=1.0,
            desc="automatic partition: swap variables when the smallest singular value of the span-scaled "
                 "J_D falls below this fraction of the best available partition's")
    declare("phase_one", types=bool, default=True,
            desc="when the dependents alone cannot restore the start, first reach the equalities with all "
                 "variables")
    declare("disp", types=bool, default=False, desc="print one line per iteration")
