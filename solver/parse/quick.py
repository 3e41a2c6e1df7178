"""The grammar's quick reading of an expression alone: a number, minus a number, or a variable,
followed by what ends an expression, as in ``(1, 0, -2)``, ``x = -5`` or ``t ∈ ℝ``.

:meth:`~solver.parse.expr.Parser.expression` asks :func:`alone` first (where its subclass reads
atoms as the Parser does) and reads the rest by its rules; what :func:`alone` returns is the
value those rules make of the same tokens (``tests/test_parse_quick_paths.py`` compares both on
generated text)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from . import values as V
from .cursor import VARIABLES

if TYPE_CHECKING:
    from .cursor import Cursor

#: the kinds of token after which a number or a name is an expression alone: none of them
#: continues a term, a power or a sum
AFTER_ALONE = frozenset({",", ")", "end", "=", ";", ":", "rel"})


def alone(p: Cursor) -> V.Value | None:
    """The value of the expression at ``p`` when it is a number, minus a number or one of
    ``p.variables`` alone (the cursor moved past it), else None (the cursor left as it is)."""
    tokens, i = p.tokens, p.i
    tok = tokens[i]
    kind = tok.kind
    if kind == "num":
        if tok.exact is not None and tokens[i + 1].kind in AFTER_ALONE:
            p.i = i + 1  # what _atom makes of it
            return V.number(tok.exact, tok.value)  # type: ignore[arg-type]
    elif kind == "op":
        if tok.text == "-":
            num = tokens[i + 1]
            if num.exact is not None and tokens[i + 2].kind in AFTER_ALONE:
                p.i = i + 2  # what _unary makes of it
                return V.neg(V.number(num.exact, num.value))  # type: ignore[arg-type]
    elif kind == "name" and tok.text in p.variables and tokens[i + 1].kind in AFTER_ALONE:
        p.i = i + 1  # what _name makes of a variable
        return V.variable(VARIABLES.index(tok.text))
    return None
