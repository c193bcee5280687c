"""Our numbers beside the source's: Markdown tables and agreement with printed digits.

A study's report puts every published table beside ours. :func:`markdown_table` writes any
table; :func:`comparison_table` the standard "quantity / ours / paper / difference / reason"
layout; :func:`paired_cells` interleaves ours and the paper's in one row; :func:`trend_agreement`
says which of a paper's trends ours share; :func:`printed_agreement` tells whether a found design
rounds to the digits a paper printed (``"0.0050"`` has four decimals: a match is within half a
unit of the fourth).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def number(value, digits: int = 2, signed: bool = False) -> str:
    """``value`` with ``digits`` decimals (``+`` shown when ``signed``); ``-`` for None or NaN."""
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    return f"{value:+.{digits}f}" if signed else f"{value:.{digits}f}"


def markdown_table(header, rows) -> list:
    """Lines of a Markdown table: ``header`` (column titles) and ``rows`` (sequences of cells,
    formatted with ``str``)."""
    header = list(header)
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [str(cell) for cell in row]
        if len(cells) != len(header):
            raise ValueError(f"a table row has {len(cells)} cells for {len(header)} columns: {cells}")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


@dataclass(frozen=True)
class Comparison:
    """One row of a side-by-side table: ``ours`` and ``paper`` (numbers, None when missing, or
    preformatted strings) and the ``reason`` for a difference."""

    quantity: str
    ours: object
    paper: object
    reason: str = ""
    digits: int = 2

    def cells(self) -> list:
        both = all(isinstance(v, int | float) and not isinstance(v, bool) for v in (self.ours, self.paper))
        difference = number(self.ours - self.paper, self.digits, signed=True) if both else "-"
        shown = [v if isinstance(v, str) else number(v, self.digits) for v in (self.ours, self.paper)]
        return [self.quantity, *shown, difference, self.reason]


def comparison_table(rows) -> list:
    """Markdown lines of :class:`Comparison` rows: quantity, ours, paper, difference, reason."""
    return markdown_table(("quantity", "ours", "paper", "difference", "reason for the difference"),
                          (row.cells() for row in rows))


def paired_cells(ours: dict, paper: dict, keys, template: str = "{:+.2f}") -> list:
    """Table cells ``ours[k], paper[k]`` for each of ``keys`` in turn, each formatted with
    ``template`` (``-`` for a missing or None value): the "ours / paper" column pairs of a
    published table reproduced."""
    def cell(values, key):
        value = values.get(key)
        return "-" if value is None or (isinstance(value, float) and not np.isfinite(value)) \
            else template.format(value)
    return [cell(values, key) for key in keys for values in (ours, paper)]


def methods_beside_published(rows: dict, methods: dict, ours, published: dict, first=None, *,
                             row_title: str = "quantity", source: str = "paper") -> tuple:
    """A table of several methods, each ours beside the source's: ``rows`` are ``{key: (label,
    digits)}``, ``methods`` ``{method: label}``; ``ours(method, key)`` gives our value and
    ``published[key][method]`` the source's (missing: ``-``). ``first`` is an optional
    ``(title, cell(key, digits))`` column after the label (the bounds, the reference);
    ``row_title`` heads the labels and ``source`` names the source's columns. Returns
    ``(columns, rows)`` for a :class:`~mdo_rotor.study.report.Table`."""
    columns = [row_title] + ([first[0]] if first else []) + [
        f"{label}, {who}" for label in methods.values() for who in ("ours", source)]
    table = []
    for key, (label, digits) in rows.items():
        cells = [label] + ([first[1](key, digits)] if first else [])
        for method in methods:
            cells += [number(ours(method, key), digits), number(published.get(key, {}).get(method), digits)]
        table.append(cells)
    return columns, table


def nondecreasing(values) -> bool:
    """Whether ``values`` never fall from one entry to the next (a trend that rises, or holds)."""
    return all(later >= earlier for earlier, later in zip(values, values[1:]))


def trend_agreement(trends, source: str = "the source") -> str:
    """One phrase on a paper's trends: ``trends`` are ``(holds, as_in_the_paper, otherwise)``
    triples (whether ours shows the trend, and the two phrasings); returns "as in <source>: ...;
    unlike <source>: ..." with each phrase where it belongs."""
    same = [yes for holds, yes, _ in trends if holds]
    differ = [no for holds, _, no in trends if not holds]
    return (f"as in {source}: {', '.join(same) or 'none of its trends'}; "
            f"unlike {source}: {', '.join(differ) or 'nothing'}")


def printed_digits(values) -> tuple[np.ndarray, list[int]]:
    """Values and numbers of printed decimals of printed strings such as ``"0.0050"``."""
    return (np.array([float(v) for v in values]), [len(v.split(".")[1]) if "." in v else 0 for v in values])


def printed_agreement(found, printed, names) -> dict:
    """Compare values ``found`` with printed strings ``printed`` (one per name of ``names``).

    Per name: ``found``, ``rounded`` (to the printed decimals), ``printed``, ``decimals``,
    ``printed_units_off`` (``found - printed`` in units of the last printed digit), ``matches``
    (rounds to the printed value) and ``within_one_unit`` (the rounded value is at most one unit
    of the last digit away); and ``all_match``, ``all_within_one_unit``."""
    values, decimals = printed_digits(printed)
    rows = {}
    for name, value, target, digits in zip(names, np.asarray(found, dtype=float), values, decimals):
        unit = 10.0 ** -digits
        rounded = round(float(value), digits)
        rows[name] = {"found": float(value), "rounded": rounded, "printed": float(target), "decimals": digits,
                      "printed_units_off": float((value - target) / unit),
                      "matches": bool(abs(rounded - target) < 0.5 * unit),
                      "within_one_unit": bool(abs(rounded - target) < 1.5 * unit)}
    return {"variables": rows, "all_match": all(row["matches"] for row in rows.values()),
            "all_within_one_unit": all(row["within_one_unit"] for row in rows.values())}
