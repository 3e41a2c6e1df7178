"""The feedback sentences of a verdict, in the words of ``templates/steps-check.toml``."""

from __future__ import annotations

import operator
import string
from collections.abc import Callable
from functools import lru_cache
from typing import Any

import sympy as sp

from ..core.vector import Vec3
from ..printing import decimal, decimal_vec, fmt
from ..words import ascii_text, fill, wording
from .rules import Rules
from .verdict import Verdict


@lru_cache(maxsize=65536)
def _fmt(value: Any, style: str) -> str:
    return fmt(value, style)


def shower(style: str) -> Callable[[Any], str]:
    """How a value is written in a sentence: words as they are, maths the notes' way."""

    def show(value: Any) -> str:
        if isinstance(value, str):
            return value
        if isinstance(value, int):
            return str(value)
        try:
            return _fmt(value, style)
        except TypeError:  # unhashable working value
            return fmt(value, style)

    return show


@lru_cache(maxsize=65536, typed=True)
def _cached_approx(value: Any, style: str) -> str | None:
    return _approx(value, style)


def _approx(value: Any, style: str) -> str | None:
    try:
        if isinstance(value, Vec3):
            return decimal_vec(value, 4, style)
        if isinstance(value, sp.Expr) and value.is_number:
            return decimal(value, 4, style)
    except (TypeError, ValueError):  # a working's value with no decimal (a complex root)
        return None
    return None


def say(section: str, key: str, values: dict[str, Any], style: str = "unicode") -> str:
    """One sentence of [section] key, filled; {name_approx} is the decimal of value name. A
    sentence met again (an exercise's headline, the rule in force) is filled once; so is the
    rest of one that quotes the answer: its words and every value that is not text are filled
    once (:func:`_chunks`), and the texts it quotes (``given``, as typed) are put in each time."""
    texts, objects, ids = {}, [], [section, key, style]
    for name, value in values.items():
        if type(value) is str:
            texts[name] = value
            ids.append(name)
        else:
            objects.append(value)
            ids.append((name, id(value)))
    front = tuple(ids)  # the sentence by its values' objects: no hash of a sympy value
    kept = _SAID.get(front)
    if kept is not None and all(map(operator.is_, kept[0], objects)):
        chunks = kept[1]
    else:
        rest = []
        for name, value in values.items():
            if type(value) is not str:
                kinds = tuple(map(type, value)) if isinstance(value, tuple) else ()
                rest.append((name, type(value), kinds, value))
        try:
            chunks = _chunks(section, key, tuple(rest), tuple(texts), style)
        except TypeError:  # an unhashable value (a working's)
            return _say(section, key, values, style)
        if len(_SAID) >= 4096:
            _SAID.clear()
        _SAID[front] = (tuple(objects), chunks)  # the objects kept: their ids stay theirs
    text = "".join([c if type(c) is str else texts[c[0]] for c in chunks])  # a list: no generator
    return ascii_text(text) if style == "ascii" else text


#: each sentence's chunks by its section, key, style, text names and its other values' ids,
#: with those values (:func:`say`)
_SAID: dict[tuple, tuple] = {}


@lru_cache(maxsize=16384)
def _chunks(section: str, key: str, typed: tuple, texts: tuple, style: str) -> tuple:
    """The sentence in pieces: each a filled str, or (name,) for a text value of ``texts``,
    which a sentence shows as it is (:func:`~solver.words.fill` shows a str unchanged)."""
    values = {name: value for name, _, _, value in typed}
    template = wording()[section][key]
    full = _with_approx(values, style)
    show = shower(style)
    out: list = []
    for literal_text, name, _spec, _conv in string.Formatter().parse(template):
        out.append(literal_text)
        if name is None:
            continue
        if name in texts:
            out.append((name,))
        else:
            out.append(fill("{v}", {"v": full[name]}, show))  # as fill shows it
    return tuple(c for c in out if c != "")


def _with_approx(values: dict[str, Any], style: str) -> dict[str, Any]:
    full = dict(values)
    for name, value in values.items():
        if not isinstance(value, (sp.Basic, Vec3)):
            continue
        try:
            approx = _cached_approx(value, style)
        except TypeError:  # unhashable
            approx = _approx(value, style)
        if approx is not None:
            full[f"{name}_approx"] = approx
    return full


def _say(section: str, key: str, values: dict[str, Any], style: str) -> str:
    template = wording()[section][key]
    text = fill(template, _with_approx(values, style), shower(style))
    return ascii_text(text) if style == "ascii" else text


def expected_text(verdict: Verdict, style: str = "unicode") -> str:
    """The exact answer, part by part: '(5/3, 0, −4/3), t = 2/3, it hits from behind'."""
    return _expected(verdict.expected, style)


def _expected(items, style: str) -> str:
    values = tuple(v for name, v in items)  # the exercise's own objects, answer after answer
    ids = (style, *((name, _ids(v)) for name, v in items))
    kept = _EXPECTED.get(ids)
    if kept is not None and all(map(_same, kept[0], values)):
        return kept[1]
    key = tuple((name, tuple(v) if isinstance(v, list) else v) for name, v in items)
    try:
        text = _expected_cached(key, style)
    except TypeError:  # an unhashable value
        return _expected_text(key, style)
    if len(_EXPECTED) >= 4096:
        _EXPECTED.clear()
    _EXPECTED[ids] = (tuple(list(v) if isinstance(v, list) else v for v in values), text)
    return text


def _ids(value: Any):
    return tuple(map(id, value)) if isinstance(value, list) else id(value)


def _same(kept: Any, value: Any) -> bool:
    """The same objects: the value itself, or each of a list's."""
    if isinstance(value, list):
        return len(kept) == len(value) and all(a is b for a, b in zip(kept, value, strict=True))
    return kept is value


#: each expected answer's text by its values' objects (their hash is Python's, a vector's three
#: sympy hashes): an exercise's expected answer is the same objects for every answer to it
_EXPECTED: dict[tuple, tuple] = {}


@lru_cache(maxsize=4096)
def _expected_cached(items, style: str) -> str:
    return _expected_text(items, style)


def _expected_text(items, style: str) -> str:
    out = []
    for name, value in items:
        if name in ("side", "status"):
            out.append(say("expected", f"{name}-{value}", {}, style))
        elif name == "first" and value == "none":
            out.append(say("expected", "status-miss", {}, style))
        else:
            shown = tuple(value) if isinstance(value, list) else value
            out.append(say("expected", name, {"value": shown}, style))
    return ", ".join(out)


def headline(verdict: Verdict, style: str = "unicode", expected: str | None = None) -> str:
    """The verdict's first sentence (``expected``: its :func:`expected_text` in ``style``, when
    the caller has it)."""
    key = verdict.status
    if expected is None:
        expected = expected_text(verdict, style)
    values = {"expected": expected, "score": verdict.score}
    return say("check", key, values, style)


def sentences(verdict: Verdict, style: str = "unicode", expected: str | None = None) -> list[str]:
    """The headline, a sentence per mistake recognised, the remarks (digits, reading, the rule
    in force), then the teacher's own sentences (``expected``: as :func:`headline` takes it)."""
    out = [headline(verdict, style, expected)]
    for d in verdict.diagnoses:
        out.append(say("diagnosis", d.key, d.values, style))
    for r in verdict.remarks:
        values = r.values
        if "items" in values:  # an expected answer, written in this output's style
            values = {"expected": _expected(values["items"], style)}
        elif "rules" in values:
            values = {"rule": rule_sentence(values["rules"], style)}
        out.append(say("check", r.key, values, style))
    out.extend(ascii_text(t) if style == "ascii" else t for t in verdict.teacher)
    return list(dict.fromkeys(out))


@lru_cache(maxsize=256)
def rule_sentence(rules: Rules, style: str = "unicode", section: str = "rules") -> str:
    """The number rule in force in a sentence: 'Rule for numbers (the default): …' (or in the
    words of another ``section`` that has the same keys, such as Moodle's)."""
    words = wording()["rules"]
    values: dict[str, Any] = {"source": words[f"source-{rules.source}"]}
    if rules.by_digits:
        noun = "figure" if rules.digits == "figures" else "place"
        plural = noun if rules.at_least == 1 else f"{rules.digits}-plural"
        values["at_least"] = f"{rules.at_least} {words[plural]}"
        values["how"] = words["rounded-or-cut" if rules.truncation else "rounded"]
    else:
        tol = rules.tolerance or 0.0
        values["tolerance"] = f"{tol:g}"
        values["percent"] = f"{tol * 100:g}%"
    text = fill(wording()[section][rules.kind], values, shower(style))
    return ascii_text(text) if style == "ascii" else text
