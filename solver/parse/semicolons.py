"""Vectors written where the comma is the decimal point: '(9; 0; 0) + t(−1; 0,5; −0,5)'.

Inside brackets whose three components are parted by two ';' and nothing else, a comma tight
between two runs of digits can only be a decimal comma: it is read as one, and each ';' as the
separator ','. An input is read so only when it has such a decimal comma: '(1; 2; 3)' alone
stays refused with its hint (nothing in it says the ';' is a locale's separator rather than a
slip), and so does a comma between digits anywhere else ('z = 2,5', '(0,6, 0,8, 0)'), where it
could be a decimal point or a separator (see :meth:`cursor.Cursor.comma_decimal_error`).
"""

from __future__ import annotations

import re

from .lexeme import Token
from .lexeme import number as _number

#: a bracketed group with a ';' in it, nothing bracketed inside: where to look at all
_GROUP = re.compile(r"[(\[][^()\[\]]*;[^()\[\]]*[)\]]")


def semicolon_vectors(tokens: list[Token], text: str) -> list[Token]:
    """``tokens`` with each group parted by semicolons read: its ';' as ',', and each comma
    tight between two bare runs of digits ('0,5') as a decimal point, the number exact."""
    if ";" not in text or not _GROUP.search(text):
        return tokens
    groups = []
    for k, tok in enumerate(tokens):
        end = _close(tokens, k) if tok.kind == "(" else None
        if end is not None and _semicolons(tokens, k, end):
            groups.append((k, end))
    if not any(t.kind == "," for k, end in groups for t in tokens[k:end]):
        return tokens  # '(1; 2; 3)' alone: no decimal comma says the ';' is the separator
    out = list(tokens)
    for k, end in reversed(groups):
        out[k : end + 1] = _read(out[k : end + 1])
    return out


def _close(tokens: list[Token], k: int) -> int | None:
    """The index of the bracket closing ``tokens[k]`` when nothing is bracketed inside."""
    for j in range(k + 1, len(tokens)):
        if tokens[j].kind == "(":
            return None
        if tokens[j].kind == ")":
            return j
    return None


def _semicolons(tokens: list[Token], k: int, end: int) -> bool:
    """Whether the group's components are parted by ';' alone: two of them, and each comma in
    it a decimal comma."""
    inside = tokens[k + 1 : end]
    if sum(t.kind == ";" for t in inside) != 2:
        return False
    return all(_decimal(inside, i) for i, t in enumerate(inside) if t.kind == ",")


def _decimal(tokens: list[Token], i: int) -> bool:
    if i == 0 or i + 1 >= len(tokens):
        return False
    before, comma, after = tokens[i - 1], tokens[i], tokens[i + 1]
    tight = before.end == comma.pos and comma.end == after.pos
    return tight and before.kind == after.kind == "num" and before.plain and after.plain


def _read(group: list[Token]) -> list[Token]:
    out: list[Token] = []
    i = 0
    while i < len(group):
        tok = group[i]
        if tok.kind == ";":
            out.append(Token(",", ",", tok.pos, tok.end, newline=tok.newline, typed=";"))
        elif i + 2 < len(group) and group[i + 1].kind == "," and _decimal(group, i + 1):
            after = group[i + 2]
            exact, value = _number(int(tok.text + after.text), len(after.text), 0)
            typed = f"{tok.text},{after.text}"
            text = f"{tok.text}.{after.text}"
            out.append(
                Token("num", text, tok.pos, after.end, value, False, tok.newline, typed, exact)
            )
            i += 2
        else:
            out.append(tok)
        i += 1
    return out


def decimal_commas(text: str) -> tuple[tuple[str, str], ...]:
    """Each decimal comma read in a semicolon vector of ``text``: ('0,5', '0.5'), once each."""
    found = []
    for m in _GROUP.finditer(text):
        group = m[0]
        if group.count(";") == 2:
            found += [
                (d, d.replace(",", ".")) for d in re.findall(r"(?<![\d,])\d+,\d+(?![\d,])", group)
            ]
    return tuple(dict.fromkeys(found))
