"""What a generator hands back: the problem as typed text, and the answer it was built from."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ..answers import equal
from ..core.vector import Vec3, exact

Check = Callable[[Any], bool]


@dataclass(frozen=True)
class Draft:
    """``expect`` maps answer parts (the names of :data:`solver.answers.READERS`) to the exact
    value the problem was built to have, or to a test of the engine's value (``t < 0``)."""

    case: str
    input: dict[str, str]
    expect: dict[str, Any] = field(default_factory=dict)
    surds: bool | None = None  # None: the level's rule; True: surd answers are the point


def agrees(expect: dict[str, Any], found: dict[str, Any]) -> bool:
    """True when the engine found what the problem was built to have."""
    for name, want in expect.items():
        if name not in found:
            return False
        got = found[name]
        if callable(want):
            if not want(got):
                return False
        elif not equal(got, want):
            return False
    return True


def vec(*xs: Any) -> Vec3:
    return Vec3(*(exact(x) for x in xs))


def negative(value: sp.Expr) -> bool:
    return bool(value < 0)


def positive(value: sp.Expr) -> bool:
    return bool(value > 0)


def by_case(
    d: Any, cases: list[str] | tuple[str, ...], build: Callable[[Any, str], Draft | None]
) -> Draft | None:
    """A draft of one of ``cases``: the case is drawn first, then built up to 20 times, so a case
    that is harder to build is not drawn less often than its level says (None: draw again)."""
    case = d.choice(cases)
    for _ in range(20):
        draft = build(d, case)
        if draft is not None:
            return draft
    return None
