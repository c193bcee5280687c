"""Property: every command line of every verb ends in exit status 0, 1 or 2, with no traceback;
0 and 1 print one strict JSON object (with --json), 2 prints one line on stderr and nothing on
stdout."""

import contextlib
import io
import os
import tempfile

from fuzz_strategies import BUILTIN_NAMES, examples
from hypothesis import given, settings
from hypothesis import strategies as st
from test_fuzz_definitions import exits_cleanly

# Numbers as a user might type them, good and bad.
NUMBER_TEXT = st.one_of(
    st.sampled_from(["0", "1", "-1", "2", "8", "0.07", "0.3", "0.31", "-0.1", "60", "61", "-90", "90", "100",
                     "383", "1e6", "1e400", "-1e400", "nan", "inf", "-inf", "abc", "", "5", "6", "12", "0x10"]),
    st.floats(allow_nan=False, min_value=-1e4, max_value=1e4).map(lambda x: f"{x:.4g}"),
)
COUNT_TEXT = st.one_of(st.sampled_from(["0", "1", "2", "3", "4", "-2", "1000000", "2.5", "x", "8", "12", "16"]),
                       st.integers(-5, 50).map(str))
ROTORS = [name for name in BUILTIN_NAMES if "rotor" in name] + ["murugan2005_helicopter", "schank2008_vpm_m16"]
TARGETS = st.one_of(st.sampled_from(ROTORS), st.sampled_from(ROTORS), st.sampled_from(BUILTIN_NAMES),
                    st.sampled_from(["no_such_rotor", "missing.yaml", ".", "/dev/null", ""]))



def plausible(low: float, high: float):
    """Mostly a value in the flag's useful range, sometimes a wild one."""
    useful = st.floats(low, high).map(lambda x: f"{x:.4g}")
    return st.one_of(useful, useful, useful, NUMBER_TEXT)


def counts(low: int, high: int):
    return st.one_of(st.integers(low, high).map(str), st.integers(low, high).map(str), COUNT_TEXT)


FLIGHT = {"--rpm": plausible(200, 700), "--rotor-speed": plausible(20, 120), "--altitude": plausible(-500, 8000),
          "--density": plausible(0.3, 1.3), "--speed-of-sound": plausible(290, 345), "--no-tip-loss": None,
          "--json": None}
PERFORMANCE = {**FLIGHT, "--thrust": plausible(100, 60000), "--ct-sigma": plausible(0.01, 0.15),
               "--cp-sigma": plausible(0.001, 0.02), "--collective": plausible(-5, 30), "--root-loss": None,
               "--small-angle": None, "--no-swirl-drag": None, "--radial": counts(2, 30),
               "--solidity": plausible(0.03, 0.2)}
TRIM = {**FLIGHT, "--climb-angle": plausible(-10, 10), "--thrust": plausible(100, 60000),
        "--ct-sigma": plausible(0.02, 0.12), "--collective": plausible(-2, 15), "--shaft-angle": plausible(-10, 10),
        "--free-rotor-speed": None, "--trim-moments": None,
        "--inflow": st.sampled_from(["uniform", "linear", "pitt_peters", "pitt"]),
        "--modes": counts(1, 3), "--azimuth": counts(8, 24), "--radial": counts(2, 5), "--elements": counts(1, 4)}
VERBS = {
    "list": {"--json": None},
    "check": {"--all": None, "--json": None},
    "section": {"--json": None},
    "modes": {"--rpm": plausible(0, 700), "--rotor-speed": plausible(0, 120), "--n-modes": counts(1, 8),
              "--elements": counts(1, 20), "--collective": plausible(-10, 20), "--json": None,
              "--plot": st.sampled_from(["fan.png", "fan", "fan.svg", "fan.bmp", "missing/fan.png", ".", "out/"])},
    "hover": PERFORMANCE,
    "axial": PERFORMANCE,
    "trim": {**TRIM, "--unsteady": None},
    "stability": {**TRIM, "--quasi-steady": None},
}
# What a verb needs to get past its usage check: the speed, and a trim target of a rotor.
REQUIRED = {"axial": {"--speed": plausible(0, 150)}, "trim": {"--speed": plausible(0, 90)},
            "stability": {"--speed": plausible(0, 90)}}
TARGET_FLAGS = {"hover": ("--thrust", "--ct-sigma", "--cp-sigma", "--collective"),
                "axial": ("--thrust", "--ct-sigma", "--cp-sigma", "--collective"),
                "trim": ("--ct-sigma", "--thrust", "--collective"),
                "stability": ("--ct-sigma", "--thrust", "--collective")}
# Small discretizations unless the case picks its own, so that each trim takes about a second.
SMALL = {"--modes": "2", "--radial": "4", "--elements": "3", "--n-modes": "3"}


@st.composite
def command_line(draw, verbs):
    """A command line of one of ``verbs``: mostly its required parts and a few optional flags,
    with values mostly in range, sometimes wild; sometimes missing a required part."""
    verb = draw(st.sampled_from(verbs))
    argv = [verb]
    if verb != "list" and draw(st.integers(0, 9)):
        argv.append(draw(TARGETS))
    flags = VERBS[verb]
    chosen = []
    for flag, value in REQUIRED.get(verb, {}).items():
        if draw(st.integers(0, 9)):
            chosen.append(flag)
            argv += [flag, draw(value)]
    if verb in TARGET_FLAGS and draw(st.integers(0, 9)):
        flag = draw(st.sampled_from(TARGET_FLAGS[verb]))
        chosen.append(flag)
        argv += [flag, draw(flags[flag])]
    for flag in draw(st.lists(st.sampled_from(sorted(set(flags) - set(chosen))), max_size=3, unique=True)):
        chosen.append(flag)
        argv.append(flag)
        if flags[flag] is not None:
            argv.append(draw(flags[flag]))
    for flag, value in SMALL.items():
        if flag in flags and flag not in chosen and draw(st.integers(0, 7)):
            argv += [flag, value]
    return argv


def run_in_a_scratch_folder(argv):
    """Run in an empty folder, so that --plot and the like write nowhere else."""
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as folder:
        os.chdir(folder)
        try:
            exits_cleanly(argv)
        finally:
            os.chdir(here)


@settings(max_examples=examples(40))
@given(argv=command_line(["list", "check", "section", "modes", "hover", "axial"]))
def test_quick_verbs_end_cleanly(argv):
    run_in_a_scratch_folder(argv)


@settings(max_examples=examples(12))
@given(argv=command_line(["trim", "stability"]))
def test_trim_and_stability_end_cleanly(argv):
    run_in_a_scratch_folder(argv)


def test_a_reader_that_stops_early_is_no_traceback():
    """`mdo-rotor list | head -1`: the closed pipe ends the command quietly."""

    class ClosedPipe(io.StringIO):
        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

    from mdo_rotor.cli import main

    err = io.StringIO()
    with contextlib.redirect_stdout(ClosedPipe()), contextlib.redirect_stderr(err):
        status = main(["list"])
    assert status == 1 and err.getvalue() == ""
