"""The feedback sentences of a verdict, in the words of ``templates/steps-check.toml``."""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

import sympy as sp

from ..core.vector import Vec3
from ..printing import decimal, decimal_vec, fmt
from ..words import ascii_text, fill, wording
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
    if isinstance(value, Vec3):
        return decimal_vec(value, 4, style)
    if isinstance(value, sp.Expr) and value.is_number:
        return decimal(value, 4, style)
    return None


def say(section: str, key: str, values: dict[str, Any], style: str = "unicode") -> str:
    """One sentence of [section] key, filled; {name_approx} is the decimal of value name."""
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
    """The headline, a sentence per mistake recognised, then the remarks (digits, reading)."""
    out = [headline(verdict, style)]
    for d in verdict.diagnoses:
        out.append(say("diagnosis", d.key, d.values, style))
    for r in verdict.remarks:
        values = r.values
        if "items" in values:  # an expected answer, written in this output's style
            values = {"expected": _expected(values["items"], style)}
        out.append(say("check", r.key, values, style))
    return list(dict.fromkeys(out))
