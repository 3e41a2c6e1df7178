"""The letters a student writes that the grammar spells otherwise: a ray's parameter written
with λ, μ, s or k instead of the notes' t, and vectors written with i, j, k (``3i − j + 2k``)."""

from __future__ import annotations

import re

#: the letters besides t a ray's parameter is written with (k only where i and j are not used)
PARAMETERS = "sλμuk"
_STANDALONE = "(?<![^\\W\\d_]){}(?![^\\W\\d_₀-₉0-9])"
_T_ALONE = re.compile(_STANDALONE.format("t"))
_BASIS = re.compile(_STANDALONE.format("[ij]"))
_BEFORE = set("+-−=*·×,0123456789/")
_AFTER = set("([⟨<·*")


def uses_basis(text: str) -> bool:
    """Whether ``text`` writes vectors with i, j, k (``3i − j + 2k``): a standalone i or j."""
    return _BASIS.search(text) is not None


_WRITTEN_BASIS = re.compile(
    r"(?<![^\W\d_])[ijk](?![^\W\d_])\s*[-+−]\s*(?:[\d./]+\s*|\([^()]*\)\s*)?[ijk](?![^\W\d_])"
    r"|(?:[-−]|\d)\s*[ijk](?![^\W\d_])"  # −k, 5k: one unit vector with a sign or a number
)


def writes_basis(text: str) -> bool:
    """Whether prose ``text`` writes a vector with i, j, k: two of them in a sum (i + 2j,
    (1/√6)i − (1/√6)j: a coefficient in brackets too, as the answer reader reads it)."""
    return _WRITTEN_BASIS.search(text) is not None


def parameter_of(text: str, loose: bool = False) -> str:
    """The letter a ray's parameter is written with when it is not t ('' when it is t or there
    is no other): λ in ``(1, 0, 0) + λ(1, 0, −2)``, s in ``x = 1 + s, y = 0, z = −2s``. A letter
    counts when it multiplies a bracket or stands in a sum; ``loose`` (a line of working) also
    takes ``s = 2/3``. Two candidate letters, or a t as well, give ''."""
    if _T_ALONE.search(text):
        return ""
    found = []
    for letter in PARAMETERS:
        if letter == "k" and uses_basis(text):
            continue
        for m in re.finditer(_STANDALONE.format(letter), text):
            before = text[: m.start()].rstrip()[-1:]
            after = text[m.end() :].lstrip()[:1]
            if letter == "k" and after not in _AFTER:  # −k, 5k: the unit vector; k(…): a parameter
                continue
            if (
                after in _AFTER
                and after
                or (before in _BEFORE and before and after not in ("=", "'", "’"))
                or (loose and after == "=" and (not before or before in _BEFORE))
            ):
                found.append(letter)
                break
    return found[0] if len(found) == 1 else ""


def respelled(text: str, letter: str) -> str:
    """``text`` with the parameter ``letter`` written t (the same columns: one character each)."""
    if not letter:
        return text
    return re.sub(_STANDALONE.format(re.escape(letter)), "t", text)
