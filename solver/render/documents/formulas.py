"""The formulas in a document's words, found once for every format: ``(t > 0)``, ``when t =``,
``n·v``, ``x² + y² + z² = 57``, ``P = (1, 3, 5) + t·(0.5, 1, −1)``, the errata's ``3/√14``.
A sentence of ``templates/steps*.toml`` and a question or erratum typed in the notes' symbols
hold them as text; each format sets them as the working's maths (LaTeX in ``$…$`` for tex and
md, MathML for html), so a letter of the notes is never upright beside its own formula.

A formula is a run of letters standing alone (with their scripts: t, x², v₁), numbers (``√14``
too), the notes' operators, brackets and commas within brackets, holding a letter and an
operator, or a square root; it is cut at a bracket that closes nothing or is never closed and
at a comma outside brackets, and trimmed of spaces.
"""

from __future__ import annotations

import re

#: the subscripts and superscripts of the notes (v₁, x²), and what each stands for
SUB = dict(zip("₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₒₓₕₖₗₘₙₚₛₜ", "0123456789+-=()aeoxhklmnpst", strict=True))
SUP = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁱⁿ", "0123456789+-=()in", strict=True)) | {
    "¹": "1",
    "²": "2",
    "³": "3",
}
_SCRIPT_RUN = rf"(?:[{''.join(SUB)}]+|[{''.join(SUP)}]+)"

#: the pieces of a formula: a letter standing alone with its scripts, a number, an operator of
#: the notes, a bracket, spaces, a comma, the bars of a length
_TOKEN = re.compile(
    rf"(?P<letter>(?<![A-Za-z'’])[A-Za-z]{_SCRIPT_RUN}?(?![A-Za-z'’]))"
    r"|(?P<num>√?\d+(?:\.\d+)?)|(?P<op>[=<>≤≥≠≈·⋅+−/±])|(?P<paren>[()])|(?P<space> +)"
    r"|(?P<comma>, ?)|(?P<bars>‖)"
)

#: what a piece of a formula is: letter, num, op, paren, space, comma or bars
Token = re.Match


def formulas(text: str) -> list[tuple[int, int, list[Token]]]:
    """Each formula in ``text``: where it starts and ends, and its pieces (no spaces at its
    ends)."""
    out, i = [], 0
    while i < len(text):
        run, j = [], i
        while (m := _TOKEN.match(text, j)) and m.end() > j:
            run.append(m)
            j = m.end()
        i = j if run else i + 1
        for piece in _apart(run):
            while piece and piece[0]["space"]:
                piece = piece[1:]
            while piece and piece[-1]["space"]:
                piece = piece[:-1]
            if _is_formula(piece) or _is_relation_after_value(piece):
                out.append((piece[0].start(), piece[-1].end(), piece))
    return out


def _apart(run: list[Token]) -> list[list[Token]]:
    """The run cut into the pieces that may each be a formula: at a bracket that closes nothing
    or is never closed (``P₀ = (2, 10`` gives ``P₀ =``, ``t = −3)`` gives ``t = −3``), and at
    a comma outside brackets (``x = 0, x = 5`` are two; ``(1, 3, 5)`` is one)."""
    depth, opened, first = 0, [], None
    for k, m in enumerate(run):
        if m[0] == "(":
            opened.append(k)
        elif m[0] == ")":
            if not opened:
                first = k
                break
            opened.pop()
    if first is None and opened:
        first = opened[0]
    if first is not None:
        return _apart(run[:first]) + _apart(run[first + 1 :])
    pieces, start = [], 0
    for k, m in enumerate(run):
        depth += (m[0] == "(") - (m[0] == ")")
        if m["comma"] and depth == 0:
            pieces.append(run[start:k])
            start = k + 1
    return [*pieces, run[start:]]


def _is_formula(run: list[Token]) -> bool:
    """A run that holds a letter and an operator, or a square root (``√57``, ``3/√14``), and
    starts and ends with neither a comma nor an operator other than =, < or > (``t =`` is
    one: its value follows), its < and > with a space each side."""
    root = any(is_root(m) for m in run)
    if not root and not (any(m["op"] for m in run) and any(m["letter"] for m in run)):
        return False
    for k, m in enumerate(run):  # < and > stand between spaces: '<b>' is markup, not maths
        spaced = 0 < k < len(run) - 1 and run[k - 1]["space"] and run[k + 1]["space"]
        if m[0] in "<>" and not spaced:
            return False
    return not run[0]["comma"] and not run[-1]["comma"] and run[0][0] not in "=<>≈·⋅/"


def _is_relation_after_value(run: list[Token]) -> bool:
    """``> 0`` right at the start of the words after a value (``vₓ = {value} > 0``): the rest of
    that value's formula."""
    return bool(run) and run[0].start() <= 1 and run[0][0] in "<>≤≥=≈" and len(run) > 1


def is_root(m: Token) -> bool:
    return bool(m["num"]) and m[0][0] == "√"


def script_run(run: str) -> tuple[str, str]:
    """A run of subscripts or superscripts as ("sub" or "sup", what it stands for: ₁₂ → 12)."""
    table = SUB if run[0] in SUB else SUP
    return "sub" if table is SUB else "sup", "".join(table[c] for c in run)


def scripts(m: Token) -> tuple[str, str, str]:
    """A letter's piece as (its letter, "sub", "sup" or "", what its scripts stand for)."""
    letter, run = m[0][0], m[0][1:]
    return (letter, *script_run(run)) if run else (letter, "", "")
