"""Running text for pdflatex: every character set the way pdflatex can set it, or refused.

* TeX's special characters are escaped, and the notes' symbols (·, −, ≤, √ …) written as
  commands;
* subscripts and superscripts (v₁, x²) and Greek letters (λ, Ω, ά) are maths: ``$v_{1}$``;
* a formula in the words (``t > 0``, ``n·v``, ``x² + y² + z² = 57``, ``P = (1, 3, 5) + t·v``,
  ``3/√14``) is one formula, in maths italic as the working sets it: ``$t > 0$``;
* Latin-1 letters stay as they are (``\\usepackage[utf8]{inputenc}`` reads them); every other
  Latin letter is its base letter with LaTeX's accent commands (``Ł`` → ``\\L{}``, ``ż`` →
  ``\\.{z}``, ``ą`` → ``\\k{a}``), which ``\\usepackage[T1]{fontenc}`` sets;
* a character that is not printable (a control, a bidi override) is written visibly, as the
  terminal writes it (``\\x1b``);
* anything else (Cyrillic, CJK, Arabic, emoji …) needs fonts or packages the documents do not
  load, so :class:`TexUnsupported` says so in one line: a document never loses a letter silently
  (a student's name, or a practice id that ``check`` must read back).
"""

from __future__ import annotations

import re
import unicodedata

from ...errors import RaysolveError, shown
from ...words import message
from .formulas import SUB, SUP, Token, formulas, is_root, script_run


class TexUnsupported(RaysolveError):
    """Text with a character pdflatex cannot set with the packages a document loads."""


# The notes' symbols in running text, as LaTeX (inline maths works in pdflatex and MathJax).
_SYMBOLS = {
    "·": r"$\cdot$",
    "⋅": r"$\cdot$",
    "−": r"$-$",
    "–": "--",
    "—": "---",
    "‐": "-",
    "‑": "-",
    "‖": r"$\|$",
    "≤": r"$\leq$",
    "≥": r"$\geq$",
    "≠": r"$\neq$",
    "≈": r"$\approx$",
    "√": r"$\surd$",
    "∈": r"$\in$",
    "±": r"$\pm$",
    "→": r"$\to$",
    "∞": r"$\infty$",
    "ℝ": r"$\mathbb{R}$",
    "…": r"\ldots{}",
    "§": r"\S{}",
    "×": r"$\times$",
    "′": r"$'$",
    "✓": r"$\checkmark$",
    "“": "``",
    "”": "''",
    "‘": "`",
    "’": "'",
    "\xa0": "~",
    "\xad": r"\-",
    "\u2009": r"\,",
    "\u202f": r"\,",
}
_SPECIAL = {
    "\\": r"\textbackslash{}",
    "{": r"\{",
    "}": r"\}",
    "$": r"\$",
    "&": r"\&",
    "#": r"\#",
    "^": r"\^{}",
    "_": r"\_",
    "%": r"\%",
    "~": r"\~{}",
    "<": r"$<$",
    ">": r"$>$",
}
#: a run of subscripts or of superscripts, with the one letter it belongs to (v₁, x²)
_SCRIPTS = re.compile(rf"(?:(?<!\w)([A-Za-z]))?([{''.join(SUB)}]+|[{''.join(SUP)}]+)")

#: Greek letters, as maths (Unicode's ε and φ are the open and loopy forms)
_GREEK_NAMES = (
    "alpha beta gamma delta varepsilon zeta eta theta iota kappa lambda mu nu xi o pi rho "
    "varsigma sigma tau upsilon varphi chi psi omega epsilon vartheta phi varpi varrho "
    "Gamma Delta Theta Lambda Xi Pi Sigma Upsilon Phi Psi Omega"
)
_GREEK = {
    c: name if name == "o" else f"\\{name}"
    for c, name in zip(
        "αβγδεζηθικλμνξοπρςστυφχψωϵϑϕϖϱΓΔΘΛΞΠΣΥΦΨΩ", _GREEK_NAMES.split(" "), strict=True
    )
}
_GREEK |= {
    c: rf"\mathrm{{{latin}}}" for c, latin in zip("ΑΒΕΖΗΙΚΜΝΟΡΤΧ", "ABEZHIKMNOPTX", strict=True)
}
_GREEK_MARKS = {"\u0301": r"\acute", "\u0308": r"\ddot", "\u0300": r"\grave"}

#: Latin letters that are not a letter and an accent, with the command T1 sets them with
_LETTERS = {
    "Ł": r"\L{}",
    "ł": r"\l{}",
    "Đ": r"\DJ{}",
    "đ": r"\dj{}",
    "ı": r"\i{}",
    "ȷ": r"\j{}",
    "Ŋ": r"\NG{}",
    "ŋ": r"\ng{}",
    "Œ": r"\OE{}",
    "œ": r"\oe{}",
    "Ĳ": r"\IJ{}",
    "ĳ": r"\ij{}",
}
#: combining accents and LaTeX's command for each
_ACCENTS = {
    "\u0300": "`",
    "\u0301": "'",
    "\u0302": "^",
    "\u0303": "~",
    "\u0304": "=",
    "\u0306": "u",
    "\u0307": ".",
    "\u0308": '"',
    "\u030a": "r",
    "\u030b": "H",
    "\u030c": "v",
    "\u0323": "d",
    "\u0326": "textcommabelow",
    "\u0327": "c",
    "\u0328": "k",
    "\u0331": "b",
}
_BELOW = {"\u0323", "\u0326", "\u0327", "\u0328", "\u0331"}
_CLUSTER = re.compile(r".[\u0300-\u036f]*", re.DOTALL)


def _accented(cluster: str) -> str | None:
    """A Latin letter and its accents (``ż``, ``ệ``, ``x̂``) as LaTeX's accent commands, or None."""
    base, *marks = unicodedata.normalize("NFD", cluster)
    if not ("a" <= base.lower() <= "z") or any(m not in _ACCENTS for m in marks):
        return None
    out = base
    for mark in sorted(marks, key=lambda m: m in _BELOW):  # below the letter last: ệ = \d{\^{e}}
        if out in "ij" and mark not in _BELOW:
            out = rf"\{out}"  # an accent above i or j replaces its dot
        out = rf"\{_ACCENTS[mark]}{{{out}}}"
    return out


def _greek(cluster: str) -> str | None:
    """A Greek letter and its accents (``ά``) as maths, or None."""
    base, *marks = unicodedata.normalize("NFD", cluster)
    letter = _GREEK.get(base)
    if letter is None or any(m not in _GREEK_MARKS for m in marks):
        return None
    for mark in marks:
        letter = f"{_GREEK_MARKS[mark]}{{{letter}}}"
    return f"${letter}$"


def _cluster(cluster: str) -> str:
    """One character and its combining marks, as pdflatex sets it."""
    c = cluster[0]
    if len(cluster) == 1:
        if c in _SPECIAL:
            return _SPECIAL[c]
        if c in _SYMBOLS:
            return _SYMBOLS[c]
        if c in "\n\t" or (c.isprintable() and ord(c) < 0x100):
            return c  # ASCII, and Latin-1 through utf8 inputenc
        if c in _LETTERS:
            return _LETTERS[c]
        if not c.isprintable():
            return "".join(_SPECIAL.get(x, x) for x in shown(c))  # \x1b, \u202e, as typed
    done = _accented(cluster) or _greek(cluster)
    if done is None:
        raise TexUnsupported(message("tex-unsupported", char=repr(c), code=f"{ord(c):04X}"))
    return done


def _scripts(m: re.Match) -> str:
    """v₁ → $v_{1}$, x² → $x^{2}$, a run alone → $_{12}$."""
    where, run = script_run(m[2])
    return f"${m[1] or ''}{'_' if where == 'sub' else '^'}{{{run}}}$"


#: the notes' symbols inside a formula: their running-text forms (:data:`_SYMBOLS`) without
#: the ``$``, a command followed by a space (``\cdot v``)
_TEX_OP = {c: m + " " * m[1:].isalpha() for c in "−·⋅≤≥≠≈±‖" for m in [_SYMBOLS[c].strip("$")]}
#: an operator that ends a formula whose value follows it, or starts the rest of a value's
#: formula (``$t =$ $5$`` and ``$\frac{1}{2}$ $> 0$`` are one formula each)
TRAILING_OP = re.compile(
    r"([=<>+-]|\\leq|\\geq|\\neq|\\cdot)\$ \$|\$ \$(?=[=<>]|\\leq|\\geq|\\approx)"
)


def formula_tex(pieces: list[Token]) -> str:
    """A formula of the words (:mod:`.formulas`) as LaTeX maths, without its ``$``."""
    out = []
    for m in pieces:
        if m["letter"]:
            out.append(_scripts(_SCRIPTS.match(m[0]))[1:-1] if len(m[0]) > 1 else m[0])
        elif is_root(m):
            out.append(rf"\sqrt{{{m[0][1:]}}}")
        else:
            out.append(_TEX_OP.get(m[0], m[0]))
    return "".join(out)


def _joined(pieces: list[str]) -> str:
    """The pieces as one text, neighbouring maths in one ``$…$`` (λα → ``$\\lambda\\alpha$``)."""
    out: list[str] = []
    for piece in pieces:
        if out and _is_maths(piece) and _is_maths(out[-1]):
            out[-1] = out[-1][:-1] + piece[1:]
        else:
            out.append(piece)
    return "".join(out)


def _is_maths(piece: str) -> bool:
    return len(piece) > 2 and piece[0] == "$" and piece[-1] == "$"


def tex_text(text: str) -> str:
    """``text`` as LaTeX running text (see the module's docstring);
    :class:`TexUnsupported` for a character pdflatex cannot set."""
    text = unicodedata.normalize("NFC", text)
    pieces: list[str] = []
    pos = 0
    found = [(a, b, formula_tex(f)) for a, b, f in formulas(text)]
    for start, end, formula in [*found, (len(text), len(text), "")]:
        for m in _SCRIPTS.finditer(text, pos, start):
            pieces += [_cluster(c) for c in _CLUSTER.findall(text, pos, m.start())]
            pieces.append(_scripts(m))
            pos = m.end()
        pieces += [_cluster(c) for c in _CLUSTER.findall(text, pos, start)]
        pieces += [f"${formula}$"] if formula else []
        pos = end
    return _joined(pieces)
