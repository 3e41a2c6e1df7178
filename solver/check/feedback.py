"""The feedback sentences of a verdict, in the words of ``templates/steps-check.toml``."""

from __future__ import annotations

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
    sentence met again (an exercise's headline, the rule in force) is filled once; one that
    quotes the answer (``given``) is met once, and is not kept."""
    if "given" in values:
        return _say(section, key, values, style)
    try:
        found = _said(section, key, _typed(values), style)
    except TypeError:  # an unhashable value (a working's)
        return _say(section, key, values, style)
    return found


def _typed(values: dict[str, Any]) -> tuple:
    """The values as a key that tells 1 from 1.0 and 2 from Integer(2), item by item."""
    out = []
    for name, value in values.items():
        kinds = tuple(map(type, value)) if isinstance(value, tuple) else ()
        out.append((name, type(value), kinds, value))
    return tuple(out)


@lru_cache(maxsize=16384)
def _said(section: str, key: str, typed: tuple, style: str) -> str:
    return _say(section, key, {name: value for name, _, _, value in typed}, style)


def _say(section: str, key: str, values: dict[str, Any], style: str) -> str:
    template = wording()[section][key]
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
    text = fill(template, full, shower(style))
    return ascii_text(text) if style == "ascii" else text


def expected_text(verdict: Verdict, style: str = "unicode") -> str:
    """The exact answer, part by part: '(5/3, 0, −4/3), t = 2/3, it hits from behind'."""
    return _expected(verdict.expected, style)


def _expected(items, style: str) -> str:
    key = tuple((name, tuple(v) if isinstance(v, list) else v) for name, v in items)
    try:
        return _expected_cached(key, style)
    except TypeError:  # an unhashable value
        return _expected_text(key, style)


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


def headline(verdict: Verdict, style: str = "unicode") -> str:
    key = verdict.status
    values = {"expected": expected_text(verdict, style), "score": verdict.score}
    return say("check", key, values, style)


def sentences(verdict: Verdict, style: str = "unicode") -> list[str]:
    """The headline, a sentence per mistake recognised, the remarks (digits, reading, the rule
    in force), then the teacher's own sentences."""
    out = [headline(verdict, style)]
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
