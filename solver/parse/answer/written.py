"""How a number was written: its exact value and, for a literal, its digits (its significant
figures, the place of its last digit, its exact decimal). The reader records it with each number
of an answer or a line of working; the number rule (:mod:`solver.check.numbers`) reads it."""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import Decimal
from functools import lru_cache

import sympy as sp

from ..tokens import Token

#: how many of the distinct numbers met are kept read (here, and in the number rule's caches):
#: a class of answers that each hold numbers of their own would otherwise keep every one
KEPT = 4096

_NUMBER = re.compile(r"(\d*)(?:[.\u00b7\u22c5\u2219](\d*))?(?:[eE]([+\-\u2212]?)(\d+))?\Z")


@dataclass(frozen=True, eq=True)
class Written:
    """A number as the student wrote it: its exact ``value`` and, for a literal, its digits.

    ``literal`` is 'decimal' (a point or an exponent), 'integer' (bare digits) or None (an
    expression such as 1/√2). ``figures`` are its significant figures, ``place`` the value of
    its last digit (0.01 for 0.50), ``decimal`` its value as an exact Decimal (literals only).
    """

    value: sp.Expr
    text: str = ""
    literal: str | None = None
    figures: int = 0
    place: Decimal | None = None
    decimal: Decimal | None = None

    def __hash__(self) -> int:
        # Hashed on every comparison (the comparisons are cached): its text and kind decide it.
        cached = self.__dict__.get("_hash")
        if cached is None:
            cached = hash((self.text, self.literal, self.value if self.literal is None else 0))
            object.__setattr__(self, "_hash", cached)
        return cached

    @property
    def places(self) -> int:
        """Decimal places written: 2 for 0.50, 0 for 7, −1 for 120 (written to the tens)."""
        return -int(self.place.as_tuple().exponent) if self.place is not None else 0

    def negated(self) -> Written:
        """The same digits with the other sign (to tell a sign slip from a wrong value), made
        once and kept with the number (no cache to hash it in)."""
        found = self.__dict__.get("_negated")
        if found is None:
            found = _negated(self)
            object.__setattr__(self, "_negated", found)
        return found


def _negated(w: Written) -> Written:
    text = w.text[1:] if w.text.startswith("-") else "-" + w.text
    d = None if w.decimal is None else -w.decimal
    return Written(-w.value, text, w.literal, w.figures, w.place, d)


def written(value: sp.Expr, tokens: list[Token]) -> Written:
    """What the tokens of one number say about how it was written."""
    text = "".join(t.text for t in tokens)
    rest = list(tokens)
    negative = False
    while rest and rest[0].kind == "op" and rest[0].text in "+-":
        negative ^= rest.pop(0).text == "-"
    if len(rest) != 1 or rest[0].kind != "num":
        return Written(value, text)
    return literal(value, rest[0].text, rest[0].plain, negative)


@lru_cache(maxsize=KEPT)
def literal(value: sp.Expr, digits_text: str, plain: bool, negative: bool) -> Written:
    """A number literal (``1.667``, ``0·5``, ``2e-3``, ``120``) with its sign."""
    m = _NUMBER.match(digits_text)
    if m is None:
        return Written(value, ("-" if negative else "") + digits_text)
    whole, frac, esign, exp = m.groups()
    frac = frac or ""
    exponent = int(exp or 0) * (-1 if esign in ("-", "\u2212") else 1)
    raw = (whole + frac) or "0"
    exact = Decimal(f"{'-' if negative else ''}{raw}E{exponent - len(frac)}")  # the digits as typed
    digits = raw.lstrip("0")
    kind = "integer" if plain else "decimal"
    if kind == "integer" and digits.rstrip("0"):
        exponent += len(digits) - len(digits.rstrip("0"))  # 120 is written to the tens
        digits = digits.rstrip("0")
    place = Decimal(1).scaleb(exponent - len(frac))
    text = ("-" if negative else "") + digits_text
    return Written(value, text, kind, len(digits), place, exact)
