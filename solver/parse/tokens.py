"""The tokenizer: text → a list of :class:`Token`, with 0-based columns into the original text.

It knows the notes' typography: ``·`` between two digits is a decimal point (``16·5`` is 33/2)
and elsewhere means times; ``−`` and the other dashes are minus; ``×``, ``⋅`` and ``*`` are times;
``²``, ``³`` are powers; ``√`` is a square root. Numbers become exact sympy Rationals, built from
their digits (never through a float). The input limits that need no grammar are enforced here:
length, digits in a number, and bracket depth.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import replace
from fractions import Fraction

import sympy as sp

from ..errors import LimitError, ParseError
from .front import Plain, is_marked_up, plain
from .lexeme import MAX_DEPTH, MAX_DIGITS, Token, quick_tokens
from .lexeme import number as _number
from .lookalike import CAPITAL_AXES, VULGAR, explain_char
from .semicolons import semicolon_vectors

MAX_LENGTH = 1000

DIGITS = "0123456789"
#: - − ‐ ‑ ‒ – — ― ﹣ － ˗ ➖
MINUS = "-\u2212\u2010\u2011\u2012\u2013\u2014\u2015\ufe63\uff0d\u02d7\u2796"
DOTS = "\u00b7\u22c5\u2219"  # · ⋅ ∙ : decimal point between digits, times elsewhere
TIMES = "*\u00d7" + DOTS  # * ×
DIVIDE = "/\u00f7\u2215"  # / ÷ ∕
SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉"
SUPERSCRIPTS = {c: i for i, c in enumerate("⁰¹²³⁴⁵⁶⁷⁸⁹")}
OPENERS = {"(": ")", "[": "]", "{": "}"}
_SPACED_DOT = re.compile(r"(?<![\d.·⋅∙])(\d+)(?: +[·⋅∙] *| *[·⋅∙] +)(?=\d+(?![\d.·⋅∙]))")
CLOSERS = {v: k for k, v in OPENERS.items()}
_DIGIT_RUN = re.compile("[0-9]*")  # DIGITS: ASCII digits only
_RECURRING = re.compile(r"\(([0-9]+)\)")  # 1.(6): the digits that recur
_ASCII_NAME = re.compile("[A-Za-z_][A-Za-z0-9_]*")


def _in_name(c: str) -> bool:
    """Whether ``c`` goes on a name: a letter, '_', a digit, a subscript or a combining mark
    (the arrow of P⃗)."""
    return c.isalpha() or c in _NAME_MARKS or bool(unicodedata.combining(c))


_NAME_MARKS = "_" + DIGITS + SUBSCRIPTS
_AFTER_WHOLE = "." + DOTS + "eE"  # what may follow a number's whole digits within it
#: characters that are a token of their own, kind by character ('-' and '/' as typed)
_SINGLE = {",": ",", ";": ";", ":": ":", "+": "op", "^": "op", "-": "op", "/": "op"}


def unexpected(c: str) -> tuple[str, str]:
    """What a character the tokenizer cannot read is, and what to type (message, hint)."""
    known = explain_char(c)
    if known is not None:
        return known
    return f"unexpected character '{c}'", "use digits, x, y, z, t, + − × / ^ √ and brackets"


def check_length(text: str) -> None:
    """Refuse input longer than :data:`MAX_LENGTH` characters."""
    if len(text) > MAX_LENGTH:
        raise LimitError(
            f"the input is {len(text)} characters long; raysolve reads at most {MAX_LENGTH}"
        )


def tokenize(text: str) -> list[Token]:
    """Split ``text`` into tokens, ending with an ``end`` token. Raises ParseError/LimitError."""
    check_length(text)
    return semicolon_vectors(_tokens(text), text)


def _tokens(text: str) -> list[Token]:
    quick = quick_tokens(text)  # the commonest text: plain ASCII, read by one pattern
    if quick is not None:
        return quick
    if not is_marked_up(text):  # nothing for the front end to do
        return _Lexer(text).run()
    front = plain(text)
    if not front.changed:
        return _Lexer(text).run()
    try:
        tokens = _Lexer(front.text).run()
    except ParseError as err:
        column = None if err.column is None else front.column(err.column)
        raise ParseError(err.message, text, column, err.hint) from None
    return [_moved(tok, front) for tok in tokens]


def _moved(tok: Token, front: Plain) -> Token:
    """A token of the plain text placed at the columns of the text as typed."""
    if tok.kind == "end":
        return replace(tok, pos=len(front.original), end=len(front.original))
    start = front.column(tok.pos)
    end = max(front.column(tok.end - 1) + 1, start + 1)
    typed = front.original[start:end]
    return replace(tok, pos=start, end=end, typed="" if typed == tok.text else typed)


class _Lexer:
    def __init__(self, text: str) -> None:
        self.text = text
        self.i = 0
        self.tokens: list[Token] = []
        self.stack: list[Token] = []
        self.newline = False

    def error(self, message: str, column: int, hint: str = "") -> ParseError:
        return ParseError(message, self.text, column, hint)

    def add(self, kind: str, text: str, start: int, end: int, **kw: object) -> Token:
        tok = Token(kind, text, start, end, newline=self.newline, **kw)  # type: ignore[arg-type]
        self.newline = False
        self.tokens.append(tok)
        return tok

    def run(self) -> list[Token]:
        text = self.text
        tokens = self.tokens
        while self.i < len(text):
            c = text[self.i]
            start = self.i
            if c == " ":
                self.i += 1
                continue
            single = _SINGLE.get(c)
            if single is not None:  # the commonest punctuation: one character, one token
                self.i += 1
                tokens.append(Token(single, c, start, start + 1, None, False, self.newline))
                self.newline = False
            elif c.isspace():
                if c in "\n\r":
                    self.newline = True
                self.i += 1
            elif c in DIGITS or (c == "." and self._digit_at(self.i + 1)):
                self.number()
            elif c.isalpha() or c == "_":
                self.name()
            elif c in SUPERSCRIPTS:
                self.superscript()
            elif c in DOTS:
                self.check_spaced_dot(start)
                self.i += 1
                self.add("op", "*", start, self.i, typed=c)
            elif c == "*" and text.startswith("**", start):
                self.i += 2
                self.add("op", "^", start, self.i, typed="**")
            elif c in TIMES or c == ".":  # a lone '.' is the notes' "t.v"
                self.i += 1
                self.add("op", "*", start, self.i, typed="" if c == "*" else c)
            elif c in MINUS:
                self.i += 1
                self.add("op", "-", start, self.i, typed="" if c == "-" else c)
            elif c in DIVIDE:
                self.i += 1
                self.add("op", "/", start, self.i, typed="" if c == "/" else c)
            elif c in "+^":
                self.i += 1
                self.add("op", c, start, self.i)
            elif c == "\u221a":  # √
                self.i += 1
                self.add("sqrt", c, start, self.i)
            elif c in "\u221b\u221c":
                raise self.error(
                    f"'{c}' is not supported: raysolve works with square roots only",
                    start,
                    "write sqrt(2) or √2",
                )
            elif c in OPENERS:
                self.open(start)
            elif c in CLOSERS:
                self.close(start)
            elif c in ",;:":
                self.i += 1
                self.add(c, c, start, self.i)
            elif c == "=":
                self.i += 2 if text.startswith("==", start) else 1
                self.add("=", "=", start, self.i)
            elif c in "<>≤≥":
                self.relation(start)
            elif c == "∈":
                self.i += 1
                self.add("name", c, start, self.i)
            elif c in VULGAR:
                self.vulgar(c, start)
            else:
                raise self._unexpected(c, start)
        if self.stack:
            tok = self.stack[-1]
            raise self.error(
                f"unbalanced brackets: '{tok.text}' is never closed",
                tok.pos,
                f"add the closing '{OPENERS[tok.text]}'",
            )
        self.tokens.append(Token("end", "", len(text), len(text), newline=self.newline))
        return self.tokens

    def _beside_number(self, at: int) -> bool:
        """A digit (or a decimal point) next to ``at``, or one space away: 2½ and 2 ½ could be a
        mixed number or a product, so the fraction character is refused there."""
        text, number = self.text, DIGITS + "." + DOTS
        before = text[max(0, at - 2) : at].replace(" ", "")[-1:]
        after = text[at + 1 : at + 3].lstrip(" ")[:1]
        return (before != "" and before in number) or (after != "" and after in number)

    def vulgar(self, c: str, start: int) -> None:
        """½, ⅔ …: the exact fraction the character is, one number (as 1/2 in brackets)."""
        num, _, den = unicodedata.normalize("NFKC", c).partition("\u2044")
        if self._beside_number(start):
            raise self.error(
                unexpected(c)[0],
                start,
                f"a number beside it could be added to it or multiplied by it: "
                f"type it as {num}/{den} with the + or * you mean",
            )
        exact = Fraction(int(num), int(den))
        value = sp.Rational(exact.numerator, exact.denominator)
        self.i += 1
        self.add("num", f"{num}/{den}", start, self.i, value=value, typed=c, exact=exact)

    def _digit_at(self, i: int) -> bool:
        return i < len(self.text) and self.text[i] in DIGITS

    def digits(self) -> str:
        start = self.i
        self.i = _DIGIT_RUN.match(self.text, start).end()  # type: ignore[union-attr]
        return self.text[start : self.i]

    def number(self) -> None:
        """digits [(. | · between digits) digits] [e [sign] digits] → an exact Rational."""
        text, start = self.text, self.i
        whole = self.digits()
        if (self.i == len(text) or text[self.i] not in _AFTER_WHOLE) and len(whole) <= MAX_DIGITS:
            exact, value = _number(int(whole), 0, 0)  # bare digits, the commonest number
            self.add("num", whole, start, self.i, value=value, plain=True, exact=exact)
            return
        frac = ""
        pointed = False
        if self.i < len(text) and (
            text[self.i] == "." or (text[self.i] in DOTS and self._digit_at(self.i + 1))
        ):
            pointed = True
            self.i += 1
            frac = self.digits()
            self._recurring(start, whole, frac)
            if self.i < len(text) and text[self.i] in "." + DOTS and self._digit_at(self.i + 1):
                raise self.error(
                    "a number with two decimal points",
                    self.i,
                    "write one decimal point, as in 2.5 (or the notes' 2·5)",
                )
        exponent = 0
        j = self.i
        if j < len(text) and text[j] in "eE":
            k = j + 1
            sign = 1
            if k < len(text) and (text[k] == "+" or text[k] in MINUS):
                sign = -1 if text[k] in MINUS else 1
                k += 1
            if self._digit_at(k):
                self.i = k
                exp_digits = self.digits()
                if len(exp_digits) > 3 or int(exp_digits) > MAX_DIGITS:
                    raise LimitError(
                        f"the exponent in {text[start : self.i]} is too large: "
                        f"raysolve allows at most e±{MAX_DIGITS}"
                    )
                exponent = sign * int(exp_digits)
        mantissa = whole + frac
        if len(mantissa) > MAX_DIGITS:
            raise LimitError(
                f"the number starting '{text[start : start + 12]}…' has {len(mantissa)} digits; "
                f"raysolve allows at most {MAX_DIGITS}"
            )
        exact, value = _number(int(mantissa), len(frac), exponent)
        plain = not pointed and j == self.i
        self.add("num", text[start : self.i], start, self.i, value=value, plain=plain, exact=exact)

    def _recurring(self, start: int, whole: str, frac: str) -> None:
        """``1.(6)``, ``0.1(23)``: a recurring decimal's notation, or a product (1. × 6): refused,
        naming the fraction the recurring decimal is, never read as either."""
        m = _RECURRING.match(self.text, self.i)
        if m is None:
            return
        rep = m.group(1)
        whole = whole or "0"
        value = Fraction(
            int(whole + frac + rep) - int(whole + frac), 10 ** len(frac) * (10 ** len(rep) - 1)
        )
        typed = self.text[start : m.end()]
        raise self.error(
            f"'{typed}' may be a recurring decimal ({value}) or a product: raysolve reads neither",
            start,
            f"write the fraction {value} (or a decimal to the digits you mean), or put × "
            "between for a product",
        )

    def name(self) -> None:
        text, start = self.text, self.i
        m = _ASCII_NAME.match(text, start)
        end = m.end() if m is not None else start
        if m is not None and (end == len(text) or not _in_name(text[end])):  # x, t, sqrt, front
            typed = text[start:end]
            self.i = end
            shown = CAPITAL_AXES.get(typed, typed)
            self.add("name", shown, start, end, typed="" if shown == typed else typed)
            return
        while self.i < len(text) and _in_name(text[self.i]):
            self.i += 1
        typed = text[start : self.i]
        name = "".join(c for c in typed if not unicodedata.combining(c))
        shown = CAPITAL_AXES.get(name, name)
        self.add("name", shown, start, self.i, typed="" if shown == typed else typed)

    def relation(self, start: int) -> None:
        """``<``, ``>``, ``≤``, ``≥``, ``<=``, ``>=`` (only a ray's ``t ≥ 0`` uses them)."""
        c = self.text[start]
        op = {"≤": "<=", "≥": ">="}.get(c, c)
        self.i += 1
        if c in "<>" and self.text.startswith("=", self.i):
            op += "="
            self.i += 1
        typed = self.text[start : self.i]
        self.add("rel", op, start, self.i, typed="" if op == typed else typed)  # '≤' as typed

    def superscript(self) -> None:
        start = self.i
        while self.i < len(self.text) and self.text[self.i] in SUPERSCRIPTS:
            self.i += 1
        run = self.text[start : self.i]
        value = int("".join(str(SUPERSCRIPTS[c]) for c in run)) if len(run) <= 3 else 10**4
        self.add("sup", run, start, self.i, value=value)

    def check_spaced_dot(self, at: int) -> None:
        """``16 · 5`` (spaces around a middle dot between plain digits) is ambiguous."""
        prev = self.tokens[-1] if self.tokens else None
        j = at + 1
        while j < len(self.text) and self.text[j] in " \t":
            j += 1
        spaced = prev is not None and (prev.end != at or j != at + 1)
        if spaced and prev.kind == "num" and prev.plain and self._digit_at(j):
            k = j
            while self._digit_at(k):
                k += 1
            if k < len(self.text) and self.text[k] in "." + DOTS:
                return  # 2 · 3.5 can only be a product
            a, b = prev.text, self.text[j:k]
            hint = (
                f"write {a}.{b} (or {a}·{b} with no spaces) for a decimal, "
                f"or {a} × {b} for a product"
            )
            fixed, count = _SPACED_DOT.subn(r"\1.", self.text)
            if count > 1 and not re.search(r"\d\.\d+\.\d", fixed):  # (−1, 0 · 5, −0 · 5)
                hint += f"; with decimals throughout, type {fixed.strip()}"
            raise self.error(
                f"'{self.text[prev.pos : k]}' is ambiguous: a decimal or a product?", at, hint
            )

    def open(self, start: int) -> None:
        self.i += 1
        tok = self.add("(", self.text[start], start, self.i)
        self.stack.append(tok)
        if len(self.stack) > MAX_DEPTH:
            raise LimitError(
                f"brackets are nested more than {MAX_DEPTH} deep (at column {start + 1})"
            )

    def close(self, start: int) -> None:
        c = self.text[start]
        if not self.stack:
            raise self.error(
                f"unbalanced brackets: '{c}' has no matching '{CLOSERS[c]}'",
                start,
                f"remove the '{c}' or add a '{CLOSERS[c]}' before it",
            )
        opener = self.stack.pop()
        if OPENERS[opener.text] != c:
            raise self.error(
                f"mismatched brackets: '{opener.text}' at column {opener.pos + 1} "
                f"is closed by '{c}'",
                start,
                f"close '{opener.text}' with '{OPENERS[opener.text]}'",
            )
        self.i += 1
        self.add(")", c, start, self.i)

    def _unexpected(self, c: str, start: int) -> ParseError:
        """An unreadable character: say what it is (a look-alike, invisible …) and what to type."""
        message, hint = unexpected(c)
        return self.error(message, start, hint)
