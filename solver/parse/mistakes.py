"""The errors for the slips students make most, each saying how to write it instead.

A mixin of :class:`~solver.parse.expr.Parser`: each method reads the parser's place in the text
(the token before, what is being read, how deep in brackets) and builds the ParseError.
"""

from __future__ import annotations

import re
from difflib import get_close_matches

import sympy as sp

from ..errors import ParseError
from .cursor import VARIABLES, Cursor, T, X, Y, Z
from .lookalike import explain_name
from .tokens import Token
from .values import Value, VecTerm

_FUNCTIONS = frozenset(
    {"sin", "cos", "tan", "exp", "log", "ln", "abs", "max", "min", "floor", "ceil", "norm"}
    | {"symbol", "lambda", "eval", "exec", "import", "print", "open", "dot", "cross"}
)
_GREEK = frozenset({"λ", "μ", "α", "β", "σ", "θ", "lambda", "mu", "alpha", "s", "k", "u"})

_VAR_DIGITS = re.compile(r"([xyzt])(\d+)\Z")


class Mistakes(Cursor):
    """The commonest slips, diagnosed: a missing operator, a missing ``=``, a known wrong name."""

    _depth: int  # how many brackets deep the expression being read is (the Parser counts)

    def _missing_operator(self, tok: Token) -> ParseError:
        """Two values side by side where the second is a number: ``1 6``, ``(1 0 -2)``, ``x 2``."""
        prev = self.previous
        b = self.source(tok)
        if prev is not None and prev.kind == "num":
            a = self.source(prev)
            if self._depth > 0:
                return self.error(
                    f"missing a comma between {a} and {b}",
                    tok,
                    "separate the components of a vector with commas, as in (1, 0, -2)",
                )
            return self.error(
                f"a space inside a number, or a missing operator: '{a} {b}'",
                tok,
                f"write {a}{b} (a number has no spaces in it), or {a}*{b} for a product",
            )
        if prev is not None and prev.kind == "name" and prev.text in VARIABLES:
            a = prev.text
            return self.error(
                f"missing '^' between {a} and {b}",
                tok,
                f"write {a}^{b} (or {a}{_superscript(b) if b.isdigit() else b}) for a power, "
                f"or {b}{a} for {b} times {a}",
            )
        return self.error(
            f"missing an operator before the number {b}",
            tok,
            "put an operator (+ − × /) between the parts",
        )

    def _no_equals(self, start: Token, lhs: Value) -> ParseError:
        """An expression where an equation was wanted: the missing ``= 0`` (or ``= r²``)."""
        end = self.peek().pos
        shown = self.text[start.pos : end].strip()
        if isinstance(lhs, VecTerm):
            has_t = any(T in c.expr.free_symbols for c in lhs.items)
            what = "a ray" if has_t else "a vector (a point or a normal)"
            return self.error(
                f"'{shown}' is {what}, not {self.what}: it has no '='", end, self.hint or None
            )
        if not lhs.expr.free_symbols & {X, Y, Z}:
            return self.error(
                f"'{shown}' has no '=' sign and no x, y or z, so it is not {self.what}",
                end,
                self.hint or None,
            )
        if self.what == "a sphere":
            poly = sp.Poly(lhs.expr, X, Y, Z) if lhs.expr.free_symbols <= {X, Y, Z} else None
            if poly is not None and poly.coeff_monomial(1) == 0:
                hint = f"write {shown} = 16: the right side is r², the radius squared"
            else:
                hint = f"write {shown} = 0"
        else:
            hint = f"write {shown} = 0"
        return self.error(f"'{shown}' has no '=' sign, so it is not an equation", end, hint)

    def _known_mistake(self, tok: Token) -> tuple[str, str] | None:
        """An unknown name that is a known slip: a look-alike letter, O for 0, NaN, r for r²,
        another letter for the ray's t, a function raysolve does not have."""
        name = tok.text
        low = name.lower()
        lookalike = explain_name(name)
        if lookalike is not None:
            return lookalike
        at = self.tokens.index(tok)
        prev = self.tokens[at - 1] if at > 0 else None
        in_words = _beside_words(self.tokens, at)
        if low == "e" and prev is not None and prev.kind == "num" and prev.end == tok.pos:
            return (
                f"'{self.source(prev)}e' has no digits after the e",
                "write a power of ten as in 2.5e-3, or leave out the e",
            )
        if low == "n" and self.what == "a plane":
            return (
                "a plane needs a point as well as its normal n",
                "write point (0, 0, 0) normal (1, 2, -1), or the plane's equation such as "
                "x + 2y - z = 3",
            )
        if name in ("O", "o") and not in_words:
            return f"'{name}' is the letter {name}, not the number 0", "type the digit 0"
        if name in ("l", "I") and not in_words:
            return f"'{name}' is the letter {name}, not the number 1", "type the digit 1"
        if low in ("pi", "π", "e", "tau"):
            return (
                f"'{name}' is not supported: raysolve's numbers are exact fractions and square "
                "roots",
                "write numbers such as 2, -1/2, 0.5 or 1/√6",
            )
        if low.startswith(("root", "sqr", "squareroot")) or low in ("rt", "surd"):
            digits = "".join(c for c in name if c.isdigit()) or "2"
            return f"unknown name '{name}'", f"write a square root as sqrt({digits}) or √{digits}"
        if low in _FUNCTIONS:
            return (
                f"'{name}' is a function raysolve does not have",
                "raysolve reads numbers, x, y, z, t, + − × / ^, sqrt and √",
            )
        if low == "r" and self.what == "a sphere":
            return (
                "r is not a number here: the right side of a sphere's equation is r² itself",
                "write x^2 + y^2 + z^2 = 16 for a radius of 4, or centre (0, 0, 0) radius 4",
            )
        if self.what == "a ray" and low not in self.words and (len(name) == 1 or low in _GREEK):
            fixed = self.text[: tok.pos] + "t" + self.text[tok.end :]
            return (
                f"unknown name '{name}': raysolve calls the ray's parameter t",
                f"write {fixed.strip()}",
            )
        return None

    def _not_three(self, count: int, commas: list[int], opener: Token) -> ParseError:
        """A bracket of ``count`` items with commas at token indices ``commas``, not 3."""
        tight = [index for index in commas if self.tight_comma(index)]
        if tight and count - len(tight) == 3:  # (0,5, 1, 2): 0,5 meant 0.5
            self.comma_decimal_error(tight[0])
        return self.error(
            f"a vector has 3 components (x, y, z), but this one has {count}",
            opener,
            "write a vector as (1, 0, -2)",
        )

    def _unknown_name(self, tok: Token) -> ParseError:
        """A name the grammar does not know: x2 (a power?), a variable not allowed here, a known
        slip (sin, λ …), a keyword out of place, or any other name."""
        name = tok.text
        match = _VAR_DIGITS.match(name)
        if match:
            v, n = match.groups()
            return self.error(
                f"unknown name '{name}'",
                tok,
                f"write {v}^{n} or {v}{_superscript(n)} for a power, or {n}{v} for {n} times {v}",
            )
        if name in VARIABLES or all(c in VARIABLES for c in name):
            allowed = ", ".join(self.variables) if self.variables else "no variables"
            return self.error(
                f"'{self.source(tok)}' is not allowed in {self.what}",
                tok,
                self.hint or f"this may contain {allowed}",
            )
        known = self._known_mistake(tok)
        if known is not None:
            return self.error(known[0], tok, known[1])
        if name.lower() in self.words:
            return self.error(f"unexpected word '{name}'", tok)
        if (
            self.what == "an answer"
            and name.isalpha()
            and (len(name) > 1 or _beside_words(self.tokens, self.tokens.index(tok)))
        ):
            low = name.lower()
            near = [
                w for w in get_close_matches(low, sorted(self.words), 3, 0.75) if w[0] == low[0]
            ]
            how = " ".join(filter(None, (f"did you mean '{near[0]}'?" if near else "", self.hint)))
            return self.error(f"unknown word '{name}' in an answer", tok, how or None)
        known = ", ".join(self.variables)
        return self.error(
            f"unknown name '{name}'",
            tok,
            f"raysolve knows {known + ', ' if known else ''}sqrt and √, and numbers such as "
            "1/2, 0.5 and 0·5",
        )


def _beside_words(tokens: list[Token], at: int) -> bool:
    """Whether the name at ``tokens[at]`` stands in words (a name before or after it: 'I dont
    know'), where a letter is a word, not a look-alike of a digit."""
    return any(0 <= k < len(tokens) and tokens[k].kind == "name" for k in (at - 1, at + 1))


def _superscript(digits: str) -> str:
    return "".join("⁰¹²³⁴⁵⁶⁷⁸⁹"[int(d)] for d in digits)
