"""Words and maths for one document format: sentences filled with that format's maths, and
plain text (questions, errata) made safe for it.

A sentence from ``templates/steps*.toml`` is filled through :func:`solver.words.fill`
with a ``show`` that leaves a marker for each value; the words are then escaped for the format
and the markers replaced by the printed maths, so words are escaped and maths never is.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from markupsafe import Markup, escape

from ...core.derivation import Derivation, Step
from ...printing import to_latex, to_mathml
from ...words import fill, step_sentence, title

FORMATS = ("md", "tex", "html")

# The notes' symbols in running text, as LaTeX (inline maths works in pdflatex and MathJax).
_TEX_SYMBOLS = {
    "·": r"$\cdot$",
    "−": r"$-$",
    "–": "--",
    "—": "---",
    "‖": r"$\|$",
    "≤": r"$\leq$",
    "≥": r"$\geq$",
    "≠": r"$\neq$",
    "≈": r"$\approx$",
    "²": r"$^{2}$",
    "³": r"$^{3}$",
    "√": r"$\surd$",
    "∈": r"$\in$",
    "±": r"$\pm$",
    "→": r"$\to$",
    "∞": r"$\infty$",
    "₀": r"$_0$",
    "ℝ": r"$\mathbb{R}$",
    "…": r"\ldots{}",
    "§": r"\S{}",
    "Ω": r"$\Omega$",
    "Π": r"$\Pi$",
    "α": r"$\alpha$",
    "θ": r"$\theta$",
    "π": r"$\pi$",
    "×": r"$\times$",
    "“": "``",
    "”": "''",
    "‘": "`",
    "’": "'",
}
_TEX_SPECIAL = {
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
_TEX = str.maketrans(_TEX_SPECIAL | _TEX_SYMBOLS)
_MD_SPECIAL = re.compile(r"([\\`*_\[\]$<])")


def tex_text(text: str) -> str:
    """Running text for LaTeX: its special characters escaped, the notes' symbols as commands.

    Any other character outside Latin-1 (which pdflatex's utf8 input cannot typeset) becomes a
    ``?`` rather than breaking the document.
    """
    out = text.translate(_TEX)
    return "".join(c if ord(c) < 256 else "?" for c in out)


def md_text(text: str) -> str:
    """Running text for Markdown: characters that would start markup or maths escaped; the
    notes' symbols (·, −, ‖, √ …) stay as they are."""
    return _MD_SPECIAL.sub(r"\\\1", text)


def html_text(text: str) -> Markup:
    """Running text for HTML, escaped (as Markup, so the autoescaping templates keep it)."""
    return escape(text)


TEXT: dict[str, Callable[[str], str]] = {"md": md_text, "tex": tex_text, "html": html_text}


def md_latex(value: Any) -> str:
    r"""LaTeX for Markdown maths: ``\|`` spelt ``\Vert`` so no Markdown renderer reads it as an
    escaped ``|``."""
    s = to_latex(value)
    return (
        s.replace(r"\left\|", r"\left\Vert ")
        .replace(r"\right\|", r"\right\Vert ")
        .replace(r"\|", r"\Vert ")
    )


def inline_math(value: Any, fmt: str) -> str:
    """A value inside a sentence: ``$…$`` for tex and md, an inline <math> for html."""
    if fmt == "html":
        return to_mathml(value)
    if fmt == "md":
        return f"${md_latex(value)}$"
    return f"${to_latex(value)}$"


def _sentence(fmt: str, render: Callable[[Callable[[Any], str]], str]) -> str:
    """Fill a sentence with markers, escape its words, then put the maths in the markers."""
    maths: list[str] = []

    def show(value: Any) -> str:
        maths.append(inline_math(value, fmt))
        return f"\x00{len(maths) - 1}\x00"

    words = str(TEXT[fmt](render(show)))
    out = re.sub("\x00([0-9]+)\x00", lambda m: maths[int(m[1])], words)
    return Markup(out) if fmt == "html" else out


def sentence(step: Step, fmt: str) -> str:
    """The step's sentence, as the terminal says it, in this format."""
    return _sentence(fmt, lambda show: step_sentence(step, show))


def filled(template: str, values: dict[str, Any], fmt: str) -> str:
    """A sentence template filled with ``values`` (a practice key's one-line answer)."""
    return _sentence(fmt, lambda show: fill(template, values, show))


def heading(derivation: Derivation, fmt: str) -> str:
    """The derivation's title sentence in this format."""
    return _sentence(fmt, lambda show: title(derivation, show))
