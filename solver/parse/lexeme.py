"""The token the tokenizer makes, a number's exact value, and the tokenizer's quick lane.

The quick lane (:func:`quick_tokens`) is the tokenizer's own loop for the commonest text —
printable ASCII digits, letters, spaces, ``+ - * / ^ ( ) , ; : =`` — done by one regular
expression instead of a character at a time. It gives exactly the tokens the loop in
:mod:`.tokens` gives (tests/test_parse_tokens_fast.py compares the two on generated text), and
it hands anything else to that loop: a character outside that set, a number followed by ``e``
(an exponent, perhaps), ``**``, ``==``, a number of more than :data:`MAX_DIGITS` digits, or
brackets that do not balance (whose errors the loop words).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from .lookalike import CAPITAL_AXES

MAX_DIGITS = 40
MAX_DEPTH = 30


@dataclass(frozen=True, init=False)
class Token:
    """One token.

    ``kind`` is one of ``num``, ``name`` (also ``∈``), ``op`` (``text`` is ``+ - * / ^``),
    ``sup`` (a superscript power, ``value`` the int), ``sqrt`` (√), ``rel`` (``text`` is
    ``< > <= >=``), ``(``, ``)``, ``,``, ``;``, ``=``, ``:`` or ``end``; ``text`` is normalised
    (``−`` is ``-``) while ``pos``/``end`` are columns into the original text. ``plain`` marks a
    number written as bare digits (no point, no exponent). ``newline``: a line break precedes it.
    """

    kind: str
    text: str
    pos: int
    end: int
    value: object = None
    plain: bool = False
    newline: bool = False
    typed: str = ""  # the characters as typed, where they differ from ``text`` ('.' for '*')
    #: a number's value as an exact Python fraction (``value`` is the same as a sympy Rational)
    exact: int | Fraction | None = field(default=None, compare=False, repr=False)

    def __init__(
        self,
        kind: str,
        text: str,
        pos: int,
        end: int,
        value: object = None,
        plain: bool = False,
        newline: bool = False,
        typed: str = "",
        exact: int | Fraction | None = None,
    ) -> None:
        # the dataclass's own __init__ of a frozen class sets each field through
        # object.__setattr__: half of tokenizing went there
        d = self.__dict__
        d["kind"], d["text"], d["pos"], d["end"], d["value"] = kind, text, pos, end, value
        d["plain"], d["newline"], d["typed"], d["exact"] = plain, newline, typed, exact

    def __str__(self) -> str:
        return "the end of the input" if self.kind == "end" else f"'{self.typed or self.text}'"


@lru_cache(maxsize=4096)
def number(mantissa: int, places: int, exponent: int) -> tuple[int | Fraction, sp.Rational]:
    """mantissa · 10^(exponent − places), exactly, as a Python int or Fraction and as a sympy
    Rational."""
    shift = exponent - places
    if shift >= 0:
        whole = mantissa * 10**shift
        return whole, sp.Integer(whole)
    exact = Fraction(mantissa, 10**-shift)
    if exact.denominator == 1:
        return exact.numerator, sp.Integer(exact.numerator)
    return exact, sp.Rational(exact.numerator, exact.denominator)


#: the text the quick lane reads: nothing else in it, and none of what it leaves to the loop
_QUICK_TEXT = re.compile(r"[0-9A-Za-z_ +\-*/^(),;:=]*\Z")
_LEFT_TO_LOOP = re.compile(rf"[0-9][eE]|\*\*|==|[0-9]{{{MAX_DIGITS + 1}}}")
#: one token after any spaces: digits, an ASCII name, or one character of its own
_QUICK_TOKEN = re.compile(r"( *)([0-9]+|[A-Za-z_][A-Za-z0-9_]*|[-+*/^,;:=()])")
_KIND = {"+": "op", "-": "op", "*": "op", "/": "op", "^": "op", ",": ",", ";": ";", ":": ":"}
_KIND.update({"=": "=", "(": "(", ")": ")"})
#: the tokens made before, by (text, column): a token is a frozen value, so one made for the
#: same characters at the same column is the same token (bounded: cleared when full)
_MADE: dict[tuple[str, int], Token] = {}
_MADE_MOST = 8192


def quick_tokens(text: str) -> list[Token] | None:
    """The tokens of ``text`` (ending with ``end``) when the quick lane reads it, else None."""
    if _QUICK_TEXT.match(text) is None or _LEFT_TO_LOOP.search(text) is not None:
        return None
    tokens: list[Token] = []
    append = tokens.append
    made = _MADE
    depth = end = 0
    for spaces, word in _QUICK_TOKEN.findall(text):  # each match starts where the last ended
        start = end + len(spaces)
        end = start + len(word)
        tok = made.get((word, start))
        if tok is None:
            tok = _token(word, start, end)
            if len(made) >= _MADE_MOST:
                made.clear()
            made[(word, start)] = tok
        append(tok)
        if word == "(":
            depth += 1
            if depth > MAX_DEPTH:
                return None
        elif word == ")":
            depth -= 1
            if depth < 0:
                return None
    if depth:
        return None
    tok = made.get(("", end := len(text)))
    append(tok if tok is not None else made.setdefault(("", end), Token("end", "", end, end)))
    return tokens


def _token(word: str, start: int, end: int) -> Token:
    """The token the loop in :mod:`.tokens` makes of ``word`` at ``start``."""
    c = word[0]
    if c in "0123456789":
        exact, value = number(int(word), 0, 0)
        return Token("num", word, start, end, value, True, False, "", exact)
    if c.isalpha() or c == "_":
        shown = CAPITAL_AXES.get(word)
        if shown is None:
            return Token("name", word, start, end)
        return Token("name", shown, start, end, None, False, False, word)
    return Token(_KIND[c], c, start, end)
