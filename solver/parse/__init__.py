"""Text → exact values and entities, through a small tokenizer and a recursive-descent grammar.

Nothing here evaluates text: numbers are built from their digits as sympy Rationals, square
roots with ``sp.sqrt`` of rationals, and only x, y, z, t become (real) Symbols.

Public API: :func:`parse_number`, :func:`parse_vector`, :func:`parse_ray`, :func:`parse_plane`,
:func:`parse_box`, :func:`parse_sphere`, :func:`parse_expression`, :func:`parse_equation`; and,
to build other grammars (answers) on the same rules, :class:`Parser` (on a :class:`Cursor`),
:func:`tokenize`, :class:`Token`, :class:`Equation`, :class:`Word`, :class:`Located`.
"""

from .cursor import Cursor
from .expr import (
    KEYWORDS,
    SYMBOLS,
    VARIABLES,
    Equation,
    Item,
    Located,
    Parser,
    Word,
    parse_equation,
    parse_expression,
)
from .objects import (
    parse_box,
    parse_number,
    parse_plane,
    parse_ray,
    parse_sphere,
    parse_vector,
)
from .tokens import MAX_DEPTH, MAX_DIGITS, MAX_LENGTH, Token, tokenize
from .values import MAX_DEGREE, MAX_POWER

__all__ = [
    "KEYWORDS",
    "MAX_DEGREE",
    "MAX_DEPTH",
    "MAX_DIGITS",
    "MAX_LENGTH",
    "MAX_POWER",
    "SYMBOLS",
    "VARIABLES",
    "Cursor",
    "Equation",
    "Item",
    "Located",
    "Parser",
    "Token",
    "Word",
    "parse_box",
    "parse_equation",
    "parse_expression",
    "parse_number",
    "parse_plane",
    "parse_ray",
    "parse_sphere",
    "parse_vector",
    "tokenize",
]
