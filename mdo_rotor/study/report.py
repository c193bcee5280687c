"""A study's report as a document: a title, sections of paragraphs, tables and figures, rendered
to Markdown (``report.md``). A study builds the content; the layout (headings, blank lines,
table syntax) is written here once.

Blocks of a :class:`Section`: a ``str`` is a paragraph, a :class:`Table` a table (with an
optional caption above it), a :class:`Figure` an image with its caption, a list of
:class:`~mdo_rotor.study.comparison.Comparison` rows the standard side-by-side table."""

from __future__ import annotations

from dataclasses import dataclass

from .comparison import Comparison, comparison_table, markdown_table


@dataclass(frozen=True)
class Table:
    """A table: column titles and rows of cells (formatted with ``str``); ``caption`` is a
    paragraph printed above it."""

    columns: tuple
    rows: list
    caption: str = ""


@dataclass(frozen=True)
class Figure:
    """An image file of the output folder (relative path) with its caption."""

    file: str
    caption: str


class Section:
    """A heading and its blocks, in order: ``Section(title, block, block, ...)``."""

    def __init__(self, title: str, *blocks):
        self.title, self.blocks = title, blocks


def _block_markdown(block) -> list:
    if isinstance(block, str):
        return [block]
    if isinstance(block, Table):
        return ([block.caption, ""] if block.caption else []) + markdown_table(block.columns, block.rows)
    if isinstance(block, Figure):
        return [f"![{block.caption}]({block.file})", "", f"*{block.caption}*"]
    if isinstance(block, list) and all(isinstance(row, Comparison) for row in block):
        return comparison_table(block)
    raise TypeError(f"a report block is a paragraph (str), a Table, a Figure or a list of Comparison rows; "
                    f"got {type(block).__name__}")


def run_preamble(results: dict, files=("`<method>_cases.sql` (every cycle and analysis)", "`n2.html`"),
                 quick: str = "coarser rotor model, fewer cycles") -> tuple:
    """The two opening paragraphs of a study's report: the run (quick or full, with ``quick``'s
    description) and its step times from ``results["seconds"]``, then its files
    (``results.json``, ``files``, and the figures of ``results["figures"]``)."""
    run = f"quick ({quick})" if results["quick"] else "full"
    return (f"Run: {run}; " + ", ".join(f"{k} {v:.0f} s" for k, v in results["seconds"].items()) + ".",
            "Files: " + ", ".join(["`results.json`", *files, *(f"`{name}`" for name in results["figures"])]) + ".")


def render_markdown(title: str, sections, preamble=()) -> str:
    """The Markdown text of a report: ``# title``, the ``preamble`` paragraphs, then each
    :class:`Section` as a ``##`` heading and its blocks, one blank line between blocks."""
    lines = [f"# {title}", ""]
    for paragraph in preamble:
        lines += [paragraph, ""]
    for section in sections:
        lines += [f"## {section.title}", ""]
        for block in section.blocks:
            lines += _block_markdown(block) + [""]
    return "\n".join(lines)
