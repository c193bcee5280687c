"""The grammar of unit expressions in definition files, checked before OpenMDAO sees the text.

OpenMDAO evaluates a unit string as a Python expression, so malformed text (``ft ft``, ``m+m``,
``m[0]``, ``m/0``, ``m if m else m``) would end in a Python error or, worse, be accepted. Every
unit text is therefore parsed here first; only text of this grammar reaches OpenMDAO::

    expression := product
    product    := power (("*" | "/") power)*
    power      := atom ["**" exponent]
    atom       := NAME | NUMBER | "(" product ")"
    exponent   := ["+" | "-"] INTEGER | "(" ["+" | "-"] INTEGER ")"

``NAME`` is a unit OpenMDAO knows (with its prefixes: ``GPa``, ``mm``), ``NUMBER`` a positive
finite decimal (``1/s``, ``1000*N``), ``INTEGER`` a whole exponent of at most
:data:`MAX_EXPONENT` in size. Spaces are allowed between tokens. Text is at most
:data:`MAX_LENGTH` characters with parentheses nested at most :data:`MAX_DEPTH` deep.
"""

from __future__ import annotations

import math
import re

from openmdao.utils import units as om_units

MAX_LENGTH = 120
MAX_DEPTH = 8
MAX_EXPONENT = 12

_TOKEN = re.compile(r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
                    r"|(?P<op>\*\*|[*/()+-]))")


class UnitSyntaxError(ValueError):
    """Unit text outside the grammar; the message says where, without the text itself."""


def _tokens(text: str) -> list[tuple[str, str]]:
    tokens, position = [], 0
    while position < len(text):
        if text[position:].strip() == "":
            break
        match = _TOKEN.match(text, position)
        if not match:
            bad = text[position:].lstrip()[0]
            raise UnitSyntaxError(f"the character '{bad}' has no place in a unit expression (use names, "
                                  "numbers, '*', '/', '**' and parentheses)")
        kind = match.lastgroup
        tokens.append((kind, match.group(kind)))
        position = match.end()
    return tokens


class _Parser:
    """Recursive descent over the tokens; checks names and numbers as it meets them."""

    def __init__(self, tokens):
        self.tokens = tokens
        self.index = 0
        self.depth = 0

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.index] if self.index < len(self.tokens) else None

    def take(self) -> tuple[str, str]:
        token = self.peek()
        if token is None:
            raise UnitSyntaxError("the expression ends where a unit, a number or '(' should follow")
        self.index += 1
        return token

    def product(self) -> None:
        self.power()
        while (token := self.peek()) is not None and token[1] in ("*", "/"):
            self.take()
            self.power()

    def power(self) -> None:
        self.atom()
        token = self.peek()
        if token is not None and token[1] == "**":
            self.take()
            self.exponent()

    def atom(self) -> None:
        kind, value = self.take()
        if kind == "name":
            if not _is_unit_name(value):
                raise UnknownUnitName(value)
        elif kind == "number":
            number = float(value)
            if not (math.isfinite(number) and number > 0.0):
                raise UnitSyntaxError(f"the factor {value} must be a positive finite number")
        elif value == "(":
            self.depth += 1
            if self.depth > MAX_DEPTH:
                raise UnitSyntaxError(f"parentheses nested more than {MAX_DEPTH} deep")
            self.product()
            if self.peek() is None or self.take()[1] != ")":
                raise UnitSyntaxError("a '(' is not closed")
            self.depth -= 1
        else:
            raise UnitSyntaxError(f"'{value}' where a unit, a number or '(' should be")

    def exponent(self) -> None:
        parenthesized = self.peek() is not None and self.peek()[1] == "("
        if parenthesized:
            self.take()
        sign = 1
        if self.peek() is not None and self.peek()[1] in ("+", "-"):
            sign = -1 if self.take()[1] == "-" else 1
        kind, value = self.take()
        if kind != "number" or not value.isdigit():
            raise UnitSyntaxError(f"the exponent after '**' must be a whole number, got '{value}'")
        if int(value) > MAX_EXPONENT:
            raise UnitSyntaxError(f"the exponent {sign * int(value)} is beyond +-{MAX_EXPONENT}")
        if parenthesized and (self.peek() is None or self.take()[1] != ")"):
            raise UnitSyntaxError("the '(' of the exponent is not closed")


def _is_unit_name(name: str) -> bool:
    try:
        return bool(om_units.valid_units(name))
    except Exception:  # noqa: BLE001 - OpenMDAO evaluates the name; failing to is "not a unit"
        return False


class UnknownUnitName(UnitSyntaxError):
    """A well-formed expression names a unit OpenMDAO does not know."""

    def __init__(self, name: str):
        self.name = name
        super().__init__(f"'{name}' is not a known unit")


def check_unit_expression(text: str) -> None:
    """Raise :class:`UnitSyntaxError` unless ``text`` follows the module's grammar.

    The exception is :class:`UnknownUnitName` when the only problem is a name that is not a unit.
    """
    if not text.strip():
        raise UnitSyntaxError("the unit text is empty (leave 'units' out for SI)")
    if len(text) > MAX_LENGTH:
        raise UnitSyntaxError(f"longer than {MAX_LENGTH} characters")
    parser = _Parser(_tokens(text))
    parser.product()
    left = parser.peek()
    if left is not None:
        previous = parser.tokens[parser.index - 1][1]
        if left[0] in ("name", "number") or left[1] == "(":
            raise UnitSyntaxError(f"'{previous}' and '{left[1]}' must be joined by '*' or '/'")
        raise UnitSyntaxError(f"'{left[1]}' has no place after '{previous}'")
