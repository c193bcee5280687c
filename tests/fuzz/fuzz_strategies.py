"""Hypothesis strategies for the fuzz tests: malformed definition files made by mutating the
built-ins, and command lines of every verb.

Two profiles: ``default`` (derandomized, few examples: the default test run stays fast and
gives the same cases on every machine) and ``explore`` (random, many examples; select it with
``HYPOTHESIS_PROFILE=explore`` for the ``slow`` run or a long search).
"""

from __future__ import annotations

import os

import yaml
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from mdo_rotor import data as builtin_data
from mdo_rotor.specs import KINDS

settings.register_profile("default", max_examples=30, derandomize=True, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("explore", max_examples=400, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "default")
settings.load_profile(PROFILE)


def examples(count: int) -> int:
    """A test's number of examples: ``count`` in the default profile, 20 times more when exploring."""
    return count * (20 if PROFILE == "explore" else 1)

BUILTINS = [(kind, name) for kind in KINDS for name in builtin_data.names(kind)]
BUILTIN_NAMES = [name for _, name in BUILTINS]

# Unit text users write, well and badly.
UNIT_TEXTS = ["m", "ft", "inch", "in", "lbf", "slug/ft**3", "rpm", "deg", "GPa", "N*m**2", "kg/m", "kt",
              "ft ft", "m/0", "m+m", "m[0]", "m**m", "", " ", "m if m else m", "R", "m**100", "(m", "m)",
              "1e999*m", "__import__", "kg*", "µm", "m**-2", "(ft*lbf)/inch**2", "rad/s", "1/rad", "%", "degC"]

NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-10**12, max_value=10**12),
    st.sampled_from([0, -1, 1e-300, 1e300, 0.5, 2.0, 1e6, -1e-9]),
)

SCALARS = st.one_of(
    NUMBERS,
    st.booleans(),
    st.none(),
    st.text(max_size=12),
    st.builds(lambda number, units: f"{number} {units}", NUMBERS, st.sampled_from(UNIT_TEXTS)),
    st.builds(lambda number, units: {"value": number, "units": units}, NUMBERS, st.sampled_from(UNIT_TEXTS)),
    st.sampled_from(BUILTIN_NAMES + ["./missing.yaml", "/dev/null", ".", "../", "no_such_thing"]),
)

VALUES = st.recursive(SCALARS, lambda children: st.one_of(
    st.lists(children, max_size=4), st.dictionaries(st.text(max_size=6), children, max_size=3)), max_leaves=8)


def builtin_document(kind: str, name: str):
    return yaml.safe_load(builtin_data.read_text(kind, name))


def paths_of(node, prefix=()):
    """Every path (tuple of keys and indices) into a parsed document."""
    found = [prefix] if prefix else []
    if isinstance(node, dict):
        for key, value in node.items():
            found += paths_of(value, prefix + (key,))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            found += paths_of(value, prefix + (index,))
    return found


def _parent(document, path):
    node = document
    for key in path[:-1]:
        node = node[key]
    return node


FACTORS = st.sampled_from([0.0, -1.0, 1e-6, 1e-3, 0.1, 0.5, 2.0, 10.0, 1e3, 1e6, float("nan"), float("inf")])


def _perturbed(value, factor):
    """``value`` with its numbers (a number, a {value, units} mapping or a list) scaled by ``factor``."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, (int, float)):
        return value * factor
    if isinstance(value, dict) and "value" in value:
        return {**value, "value": _perturbed(value["value"], factor)}
    if isinstance(value, list):
        return [_perturbed(item, factor) for item in value]
    return value


def _typo(key) -> str:
    text = str(key)
    return text[1:] + text[:1] if len(text) > 1 else text + "x"


@st.composite
def mutated_definition(draw) -> str:
    """The YAML text of a built-in definition with one to three mutations (a number scaled to an
    extreme or non-physical value, a field removed, replaced by a random value, misspelt or
    added), and in one case of four the text itself damaged."""
    kind, name = draw(st.sampled_from(BUILTINS))
    document = builtin_document(kind, name)
    for _ in range(draw(st.integers(1, 2))):
        paths = paths_of(document)
        operation = draw(st.sampled_from(["perturb", "perturb", "perturb", "delete", "replace", "typo", "add"]))
        if not paths or not isinstance(document, dict):
            break
        path = draw(st.sampled_from(paths))
        parent = _parent(document, path)
        key = path[-1]
        if operation == "perturb":          # a plausible file with an extreme or non-physical number
            parent[key] = _perturbed(parent[key], draw(FACTORS))
        elif operation == "delete":
            del parent[key]
        elif operation == "replace":
            parent[key] = draw(VALUES)
        elif operation == "typo" and isinstance(parent, dict):
            parent[_typo(key)] = parent.pop(key)
        elif operation == "add" and isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=8))] = draw(VALUES)
    text = yaml.safe_dump(document, allow_unicode=True, sort_keys=False)
    if draw(st.integers(0, 3)):
        return text
    position = draw(st.integers(0, len(text)))
    damage = draw(st.one_of(st.text(max_size=4), st.sampled_from(["\x00", ":", "- ", "{", "&a", "*a", "\t",
                                                                  "\n  x: 1", "\nkind: rotor"])))
    return text[:position] + damage + text[position + draw(st.integers(0, 3)):]
