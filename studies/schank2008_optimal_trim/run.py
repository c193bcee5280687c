"""Optimal trim of the thesis' sample helicopter (Schank 2008, ch. 3, Tables 3-11).

Minimum main-rotor power of the helicopter in free flight (6 trim equations, the collective,
both cyclics, the tail-rotor thrust and the pitch and roll attitudes dependent) over the rotor
speed in hover and over flight speed and rotor speed in forward flight, by ``GRGDriver`` from
the thesis' starting points; the blade-loading limit (Eq. 3.26) by slack variables with the
rotor speed dependent and by exterior penalty with it independent; and SLSQP beside GRG,
nested (trimmed by Newton inside every evaluation) and all at once, with model-evaluation
counts.

``mdo-rotor study run schank2008_trim [--quick] [--out DIR]`` or ``python -m
studies.schank2008_optimal_trim.run [--quick] [--out DIR]`` (about fifteen minutes; ``--quick``
runs the hover cases on a coarser rotor model in about a minute). Prints the tables in Markdown
(docs/validation/optimal_trim.md) and writes ``results.json`` and every driver's recorded
iterations (``cases/*.sql``) to ``--out``.
"""

from __future__ import annotations

import functools
import re
import time
import warnings

import numpy as np
import openmdao.api as om

from mdo_rotor.api import (CT_SIGMA_MARGIN_REF, load, markdown_table, native_trim, optimal_trim_problem,
                           result_summary, study_arguments, study_output)

FT, HP = 0.3048, 745.7
VEHICLE = "schank2008_helicopter"
HOVER_BOUNDS = (28.0, 40.2)                       # Eq. 3.24 (rad/s), starting at the table's 40.2
FORWARD_BOUNDS = {"flight_speed": (0.0, 190.0 * FT), "rotor_speed": (35.0, 48.0)}     # Eq. 3.29
# Tables 6-8 (ft/s, rad/s). This model has no trim at the thesis' [135, 35.2] (retreating-blade
# stall at CT/sigma 0.12 with the NACA 0012 table below about 37 rad/s at 135 ft/s), so Table 7
# is also run from [135, 37].
FORWARD_STARTS = ((0.0, 40.2), (135.0, 35.2), (135.0, 37.0), (165.0, 48.0))
GRG_OPTIONS = {"step": 0.3, "objective_tol": 1e-7}                 # 0.1 W change on the 1e6 W scale
RADII = {"rotor_speed": 5.0, "flight_speed": 30.0 * FT}            # thesis section 3.3.3: 1-10 rad/s, 5-30 ft/s


def model_options(quick: bool) -> dict:
    base = {"inflow": "linear", "vibratory": False}
    return {**base, "num_radial": 6, "num_azimuth": 20} if quick else base


def run_case(vehicle, label, independents, start, formulation="grg", ct_sigma_limit=None, rotor_speed_dependent=False,
             quick=False, driver_options=None, record_dir=None):
    """One optimization from ``start`` (SI values of flight_speed, rotor_speed): the native trim,
    the run, and its history and counts; the driver's iterations recorded in
    ``record_dir/<label>.sql`` when ``record_dir`` is given."""
    options = model_options(quick)
    fixed = dict(start)
    recorder = None
    if record_dir is not None:
        record_dir.mkdir(parents=True, exist_ok=True)
        slug = re.sub(r"[^a-z0-9]+", "_", f"{label} {formulation}".lower()).strip("_")
        recorder = om.SqliteRecorder(str(record_dir / f"{slug}.sql"))
    problem = optimal_trim_problem(vehicle, independents, formulation, ct_sigma_limit=ct_sigma_limit,
                                   rotor_speed_dependent=rotor_speed_dependent, fixed=fixed,
                                   driver_options=driver_options, recorder=recorder, **options)
    if formulation != "slsqp_nested":
        try:
            trimmed = native_trim(vehicle, start, **options)
        except om.AnalysisError:
            return {"label": label, "formulation": formulation, "success": False, "iterations": 0,
                    "message": "no trim at the starting point", "model_evaluations": 0, "seconds": 0.0,
                    "start": {k: float(v) for k, v in start.items()}, **dict.fromkeys(
                        ("power", "flight_speed", "rotor_speed", "CT_sigma"), float("nan"))}
        for name, value in trimmed.items():
            problem.set_val(name, value)
    started = time.perf_counter()
    try:
        result = problem.run_driver()
        success, message = bool(result.success), getattr(problem.driver, "message", "")
    except om.AnalysisError as failure:                # a trim that SLSQP drove out of existence
        success, message = False, f"AnalysisError: {failure}"
    elapsed = time.perf_counter() - started
    summary = result_summary(problem)
    summary.update(label=label, formulation=formulation, success=success, message=message, seconds=elapsed,
                   start={k: float(v) for k, v in start.items()})
    if formulation == "grg":
        summary["history"] = problem.driver.history
        summary["iterations"] = len(problem.driver.history) - 1
    else:
        summary["iterations"] = int(problem.driver.iter_count)
        summary["gradient_evaluations"] = int(problem.driver.result.deriv_evals)
    if ct_sigma_limit is not None:
        summary["ct_sigma_margin"] = float(problem.get_val("ct_sigma_margin")[0])
    return summary


def hover_limit_at(vehicle, rotor_speed, quick):
    """(CT/sigma)_0 that puts the hover blade-loading limit at ``rotor_speed`` (the thesis used two
    unstated values; the boundary of its Table 5 is at 34.90 rad/s)."""
    trimmed = native_trim(vehicle, {"flight_speed": 0.0, "rotor_speed": rotor_speed}, outputs=("CT_sigma",),
                          **model_options(quick))
    return trimmed["CT_sigma"]


def hover_power_curve(vehicle, quick, rotor_speeds=np.arange(40.2, 29.9, -0.3)):
    """Hover main-rotor power (W) against rotor speed (rad/s), each point trimmed from the
    classical guess; None where the vehicle has no trim (the thesis' Fig. 12)."""
    curve = []
    for omega in rotor_speeds:
        try:
            trimmed = native_trim(vehicle, {"flight_speed": 0.0, "rotor_speed": float(omega)},
                                  outputs=("power", "CT_sigma"), **model_options(quick))
            curve.append((float(omega), trimmed["power"], trimmed["CT_sigma"]))
        except om.AnalysisError:
            curve.append((float(omega), None, None))
    return curve


def curve_markdown(curve) -> str:
    rows = [(f"{omega:.1f}", *(("no trim", "-") if power is None else (f"{power / HP:.1f}", f"{ct_sigma:.4f}")))
            for omega, power, ct_sigma in curve]
    return "\n".join(markdown_table(("Omega (rad/s)", "power (hp)", "CT/sigma"), rows))


def cases(vehicle, quick, record_dir=None):
    """Every case of the study (the hover cases only when ``quick``), in the order of the tables."""
    run = functools.partial(run_case, record_dir=record_dir)
    results = []
    hover = {"rotor_speed": HOVER_BOUNDS}
    results.append(run(vehicle, "hover (Table 3)", hover, {"flight_speed": 0.0, "rotor_speed": 40.2},
                            quick=quick, driver_options={**GRG_OPTIONS, "radius": {"rotor_speed": 10.0}}))
    # Table 4: a limit whose boundary lies below the optimum rotor speed (inactive at the optimum).
    # The thesis starts on it at 28.87 rad/s, where this model has no hover trim (stall), so the
    # run starts at 34 rad/s with a positive slack.  Table 5: the boundary at 34.90 rad/s, above
    # the optimum, started on (active at the optimum).
    for limit, omega, table in ((0.165, 34.0, "Table 4"), (hover_limit_at(vehicle, 34.90, quick), 34.90, "Table 5")):
        results.append(run(vehicle, f"hover, CT/sigma <= {limit:.4f}, slack, Omega dependent ({table})", {},
                                {"flight_speed": 0.0, "rotor_speed": omega}, ct_sigma_limit=limit,
                                rotor_speed_dependent=True, quick=quick, driver_options=GRG_OPTIONS))
    results.append(run(vehicle, "hover, SLSQP nested", hover, {"flight_speed": 0.0, "rotor_speed": 40.2},
                       formulation="slsqp_nested", quick=quick))
    # SLSQP's first step leaves the trim envelope (no hover trim below about 31.6 rad/s here);
    # with the lower bound inside the envelope it converges, for the evaluation count.
    results.append(run(vehicle, "hover, SLSQP nested, Omega >= 32", {"rotor_speed": (32.0, 40.2)},
                       {"flight_speed": 0.0, "rotor_speed": 40.2}, formulation="slsqp_nested", quick=quick))
    if quick:
        return results
    for speed, omega in FORWARD_STARTS:
        start = {"flight_speed": speed * FT, "rotor_speed": omega}
        results.append(run(vehicle, f"forward flight from [{speed:g}, {omega:g}] (Tables 6-8)", FORWARD_BOUNDS,
                                start, driver_options={**GRG_OPTIONS, "radius": RADII}))
    # Tables 9-11: the blade-loading limit from each start, by penalty with the rotor speed
    # independent (lower bound 28 rad/s) and by slack with it dependent (the thesis' Table 9
    # starts on the hover boundary at 34.11 rad/s; the other starts' rotor speeds are guesses
    # that the restoration moves onto the constraint or leaves with a positive slack).
    # (CT/sigma)_0 puts the hover boundary at 34.11 rad/s, where Table 9 starts with zero slack
    # (the thesis' 0.15 lies near 32.6 rad/s in this model; calibrated as the seed digest suggests).
    limit = hover_limit_at(vehicle, 34.11, quick)
    penalty_bounds = {"flight_speed": (0.0, 190.0 * FT), "rotor_speed": (28.0, 48.0)}
    for speed, omega in ((0.0, 40.2), (135.0, 37.0), (165.0, 48.0)):
        table = "Table 10" if speed == 0.0 else "Table 11"
        results.append(run(vehicle, f"forward flight from [{speed:g}, {omega:g}], CT/sigma limit, penalty, Omega "
                           f"independent ({table})", penalty_bounds, {"flight_speed": speed * FT, "rotor_speed": omega},
                           ct_sigma_limit=limit, driver_options={**GRG_OPTIONS, "radius": RADII, "penalty": 10.0}))
    for speed, omega in ((0.0, 34.11), (135.0, 37.0), (165.0, 48.0)):
        table = "Table 9" if speed == 0.0 else "Table 11"
        results.append(run(vehicle, f"forward flight from [{speed:g}, {omega:g}], CT/sigma limit, slack, Omega "
                           f"dependent ({table})", {"flight_speed": (0.0, 190.0 * FT)},
                           {"flight_speed": speed * FT, "rotor_speed": omega}, ct_sigma_limit=limit,
                           rotor_speed_dependent=True,
                           driver_options={**GRG_OPTIONS, "radius": {"flight_speed": 30.0 * FT}}))
    for formulation in ("slsqp_nested", "slsqp_all_at_once"):
        results.append(run(vehicle, f"forward flight from [0, 40.2], SLSQP {formulation.split('_', 1)[1]}",
                           FORWARD_BOUNDS, {"flight_speed": 0.0, "rotor_speed": 40.2}, formulation=formulation))
    return results


def markdown(results) -> str:
    rows = []
    for r in results:
        status = ("yes" if r["success"] else "no") + (f": {r['message']}" if r["message"] else "")
        if r["message"].startswith("AnalysisError") or not np.isfinite(r["power"]):   # no valid point
            values = ("-",) * 4
        else:
            values = (f"{r['power'] / HP:.1f}", f"{r['flight_speed'] / FT:.1f}", f"{r['rotor_speed']:.2f}",
                      f"{r['CT_sigma']:.4f}")
        rows.append((r["label"], status, *values, r["iterations"], r["model_evaluations"], f"{r['seconds']:.0f}"))
    lines = markdown_table(("case", "success: termination", "power (hp)", "V (ft/s)", "Omega (rad/s)", "CT/sigma",
                            "iterations", "model evaluations", "time (s)"), rows)
    for r in results:
        if "history" not in r:
            continue
        lines += ["", f"### {r['label']}", "", history_table(r["history"])]
    return "\n".join(lines)


def history_table(history) -> str:
    """GRG history in the thesis' layout, in its units (hp, ft/s, rad/s, deg; attitudes in rad)."""
    first = history[0]
    names = list(first["independents"]) + list(first["dependents"])
    rows = []
    for row in history:
        values = {**row["independents"], **row["dependents"]}
        delta = "" if row["delta"] is None else f"{row['delta'] / HP:.2f}"
        rows.append((row["iteration"], f"{row['objective'] / HP:.2f}", *(display(name, values[name]) for name in names),
                     delta, row["function_calls"]))
    header = ("Iteration", "Power (hp)", *(HEADERS.get(n, n) for n in names), "delta (hp)", "Function")
    return "\n".join(markdown_table(header, rows))


HEADERS = {"slack[0]": "slack (CT/sigma)", "flight_speed": "V (ft/s)", "rotor_speed": "Omega (rad/s)",
           "collective": "theta_0 (deg)", "cyclic_cos": "theta_1c (deg)", "cyclic_sin": "theta_1s (deg)",
           "tail_rotor_thrust": "T_tr (lb)", "pitch_attitude": "pitch (rad)", "roll_attitude": "roll (rad)"}


def display(name, value):
    if name in ("collective", "cyclic_cos", "cyclic_sin"):
        return f"{np.degrees(value):.2f}"
    if name == "flight_speed":
        return f"{value / FT:.2f}"
    if name.endswith("thrust"):
        return f"{value / 4.44822:.0f}"
    if name.startswith("slack"):                       # the CT/sigma margin, as the thesis prints it
        return f"{value * CT_SIGMA_MARGIN_REF:.4f}"
    return f"{value:.4f}" if "attitude" in name else f"{value:.2f}"


def main(argv=None):
    args = study_arguments(argv, __doc__.splitlines()[0], None, "hover cases on a coarser rotor model")
    # OpenMDAO notes on every set-up that the vehicle's Newton group is atomic for relevance
    warnings.filterwarnings("ignore", message="The following groups have a nonlinear solver")
    vehicle = load(VEHICLE)
    if args.out is None:
        results = cases(vehicle, args.quick, None)
        curve = hover_power_curve(vehicle, args.quick)
    else:
        with study_output(args.out) as output:
            results = cases(vehicle, args.quick, args.out / "cases")
            output.partial["cases"] = results
            curve = hover_power_curve(vehicle, args.quick)
            output.complete({"cases": results, "hover_power_curve": [
                dict(zip(("rotor_speed", "power", "CT_sigma"), point)) for point in curve]})
    print(markdown(results))
    print("\n### Hover power against rotor speed (Fig. 12)\n")
    print(curve_markdown(curve))
    return results, curve


if __name__ == "__main__":
    main()
