"""Characters that look like what a student meant but are not: say which they are and what to type.

Cyrillic х and Greek χ for x, fullwidth digits, mathematical italic letters, a vulgar ½, curly
quotes, and invisible characters copied from a web page or a PDF (zero-width spaces, soft
hyphens). :func:`explain_char` and :func:`explain_name` return a (message, hint) pair, or None
when the text is not a look-alike.
"""

from __future__ import annotations

import unicodedata

#: letters from other scripts that look like the Latin letters raysolve reads
CONFUSABLES = {
    "х": "x",  # Cyrillic ha
    "Х": "X",
    "у": "y",  # Cyrillic u
    "У": "Y",
    "ѕ": "s",
    "т": "t",
    "Т": "T",
    "о": "o",
    "О": "O",
    "а": "a",
    "е": "e",
    "р": "p",
    "Р": "P",
    "с": "c",
    "ο": "o",  # Greek omicron
    "Ο": "O",
    "χ": "x",  # Greek chi
    "Χ": "X",
    "τ": "t",  # Greek tau
    "Τ": "T",
    "γ": "y",
    "υ": "u",
    "ν": "v",
    "Ζ": "Z",
    "ⅹ": "x",  # small roman numeral ten
}
#: X, Y, Z in capitals (as a problem sheet or a PDF may print them) are the axes x, y, z
CAPITAL_AXES = {"X": "x", "Y": "y", "Z": "z"}
QUOTES = "'\"`\u2018\u2019\u201a\u201b\u201c\u201d\u201e\u00b4\u2032\u2033"
VULGAR = "¼½¾⅐⅑⅒⅓⅔⅕⅖⅗⅘⅙⅚⅛⅜⅝⅞"
NOT_NUMBERS = {"nan", "inf", "infinity", "infty", "oo"}


def _describe(c: str) -> str:
    name = unicodedata.name(c, "")
    code = f"U+{ord(c):04X}"
    return f"{name.lower()}, {code}" if name else code


def plain(text: str) -> str:
    """``text`` with look-alikes replaced by what they look like (NFKC, then the table)."""
    out = []
    for c in text:
        if c in CONFUSABLES:
            out.append(CONFUSABLES[c])
            continue
        n = unicodedata.normalize("NFKC", c)
        out.append(n if n.isascii() else c)
    return "".join(out)


def invisible(c: str) -> bool:
    """A character that shows nothing: zero-width spaces and joiners, soft hyphens, BOMs …"""
    return unicodedata.category(c) in ("Cf", "Cc", "Zl", "Zp") or c in "\u115f\u1160\u3164"


def explain_char(c: str) -> tuple[str, str] | None:
    """Why a character the tokenizer cannot read is there, and what to type instead."""
    if c == "\x00":
        return "a NUL character (a zero byte)", "the text is not plain text: retype it"
    if unicodedata.category(c) == "Cc":
        return (
            f"a control character ({_describe(c)})",
            "delete it: it is not part of any number, letter or sign",
        )
    if invisible(c):
        return (
            f"an invisible character ({_describe(c)})",
            "delete it: it often comes with text copied from a web page or a PDF",
        )
    if c in VULGAR:
        num = unicodedata.numeric(c)
        frac = unicodedata.normalize("NFKC", c).replace("\u2044", "/")
        return f"'{c}' is a single fraction character (= {num:g})", f"type it as {frac}"
    if c in QUOTES:
        return f"unexpected quote {c}", "leave out quotes: type the maths itself"
    if c in "≈≃≅~":
        return (
            f"'{c}' (approximately) cannot stand for '='",
            "write = and the value, as in t = 0.67; raysolve judges a decimal by its digits",
        )
    if c == "∞":
        return (
            "'∞' is not a number raysolve can use",
            "every value must be a finite number, such as 2, -1/2 or 0.5",
        )
    if c in "\u2044\u29f8":
        return f"'{c}' is a fraction slash ({_describe(c)})", "type the ordinary slash /"
    looks = plain(c)
    if looks != c and looks.isascii():
        return (
            f"'{c}' is not the character {looks!r}: it is the {_describe(c)}",
            f"type the ordinary {looks}",
        )
    return None


def explain_name(name: str) -> tuple[str, str] | None:
    """Why a name is unknown when it is a look-alike of one raysolve knows (or NaN/∞)."""
    if name.lower() in NOT_NUMBERS:
        return (
            f"'{name}' is not a number raysolve can use",
            "every value must be a finite number, such as 2, -1/2 or 0.5",
        )
    odd = [c for c in name if not c.isascii()]
    if not odd:
        return None
    looks = plain(name)
    if looks == name or not looks.isascii():
        return None
    c = odd[0]
    return (
        f"'{name}' is not {looks!r}: '{c}' is the {_describe(c)}, which only looks like "
        f"'{plain(c)}'",
        f"retype it as {looks} on an ordinary keyboard",
    )
