"""The published numbers of the strain surrogate of Schank (2008), ch. 5 (Table 15 load ranges,
section 5.4.2 sample sizes, Table 16 network sizes and errors, section 5.4.3 von Mises band),
read from the package data file ``mdo_rotor/data/surrogates/schank2008_strain_surrogate.yaml``,
which cites them; no published number is typed here.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import resources

import yaml

DATA_FOLDER, DATA_FILE = "surrogates", "schank2008_strain_surrogate.yaml"


@dataclass(frozen=True)
class StrainSurrogateReference:
    """What the thesis publishes about its strain surrogate.

    Attributes
    ----------
    load_ranges : dict
        Table 15: load name -> ``(lower, upper, units)``, in the thesis' (assumed) units.
    ccd_cases, lhs_cases, validation_cases : int
        Section 5.4.2: central-composite runs, Latin-hypercube and random validation cases.
    table_16 : dict
        Response name -> ``(hidden nodes, model-fit error std, model-overall error std)``, the
        stds in microstrain, in Table 16's row order.
    text_von_mises_fit_std, von_mises_band : float
        Section 5.4.3: the text's von Mises fit std and the band of 95.4 % of the von Mises
        validation errors (microstrain).
    sources : tuple of str
    assumptions : dict
    """

    load_ranges: dict
    ccd_cases: int
    lhs_cases: int
    validation_cases: int
    table_16: dict
    text_von_mises_fit_std: float
    von_mises_band: float
    sources: tuple
    assumptions: dict

    @property
    def hidden_nodes(self) -> dict:
        """Response name -> hidden nodes of its network (Table 16)."""
        return {response: row[0] for response, row in self.table_16.items()}


def _where(*keys) -> str:
    return f"{DATA_FOLDER}/{DATA_FILE}: '{'.'.join(keys)}'"


def _mapping(document, *keys) -> dict:
    value = document
    for key in keys:
        value = value.get(key) if isinstance(value, dict) else None
    if not isinstance(value, dict) or not value:
        raise ValueError(f"{_where(*keys)} must be a non-empty mapping")
    return value


def _number(mapping: dict, key: str, *where, integer: bool = False):
    value = mapping.get(key)
    kinds = (int,) if integer else (int, float)
    if isinstance(value, bool) or not isinstance(value, kinds):
        raise ValueError(f"{_where(*where, key)} must be {'an integer' if integer else 'a number'} "
                         f"(plain decimal, e.g. 4000.0), got {value!r}")
    return value if integer else float(value)


def _check_names(found, expected, *where):
    if expected is not None and set(found) != set(expected):
        raise ValueError(f"{_where(*where)} must name exactly {sorted(expected)}, got {sorted(found)}")


@cache
def _document() -> dict:
    text = (resources.files("mdo_rotor.data") / DATA_FOLDER / DATA_FILE).read_text(encoding="utf-8")
    document = yaml.safe_load(text)
    if not isinstance(document, dict):
        raise ValueError(f"{DATA_FOLDER}/{DATA_FILE} must hold a mapping")
    return document


def read_strain_surrogate_reference(load_names=None, responses=None) -> StrainSurrogateReference:
    """The data file's numbers, checked (types; with ``load_names`` / ``responses`` given, that the
    file names exactly those loads and responses). Raises ValueError naming a malformed entry."""
    document = _document()
    ranges = _mapping(document, "load_ranges")
    _check_names(ranges, load_names, "load_ranges")
    load_ranges = {}
    for name in ranges:
        entry = _mapping(document, "load_ranges", name)
        units = entry.get("units")
        if not isinstance(units, str) or not units:
            raise ValueError(f"{_where('load_ranges', name, 'units')} must be a units string, got {units!r}")
        load_ranges[name] = (_number(entry, "lower", "load_ranges", name),
                             _number(entry, "upper", "load_ranges", name), units)
    rows = _mapping(document, "table_16")
    _check_names(rows, responses, "table_16")
    table_16 = {}
    for response in rows:
        entry = _mapping(document, "table_16", response)
        table_16[response] = (_number(entry, "hidden_nodes", "table_16", response, integer=True),
                              _number(entry, "fit_std", "table_16", response),
                              _number(entry, "overall_std", "table_16", response))
    sizes, text = _mapping(document, "sample_sizes"), _mapping(document, "von_mises_text")
    sources = document.get("sources")
    if not isinstance(sources, list) or not sources or not all(isinstance(s, str) for s in sources):
        raise ValueError(f"{_where('sources')} must be a non-empty list of citations")
    return StrainSurrogateReference(
        load_ranges=load_ranges,
        ccd_cases=_number(sizes, "ccd_cases", "sample_sizes", integer=True),
        lhs_cases=_number(sizes, "lhs_cases", "sample_sizes", integer=True),
        validation_cases=_number(sizes, "validation_cases", "sample_sizes", integer=True),
        table_16=table_16,
        text_von_mises_fit_std=_number(text, "fit_std", "von_mises_text"),
        von_mises_band=_number(text, "band", "von_mises_text"),
        sources=tuple(sources), assumptions=dict(document.get("assumptions") or {}))


__all__ = ["StrainSurrogateReference", "read_strain_surrogate_reference"]
