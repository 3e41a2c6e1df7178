"""The data of a worked solution: steps that hold values, never formatted text.

A :class:`Step` names its wording by ``key`` (a sentence in ``templates/steps.toml`` with
``{placeholders}`` filled from ``values``) and carries the display lines the notes would set
below that sentence. Every output format renders the same steps, so they always agree.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import field
from typing import Any

from ..record import frozen
from .working import Math


@frozen
class Step:
    """One step of the working: a sentence (by ``key``) and the maths shown under it."""

    key: str
    values: Mapping[str, Any] = field(default_factory=dict)
    lines: tuple[Math, ...] = ()


@frozen
class Derivation:
    """A titled list of steps, in the order the notes take them."""

    key: str
    values: Mapping[str, Any] = field(default_factory=dict)
    steps: tuple[Step, ...] = ()

    def __iter__(self) -> Iterator[Step]:
        return iter(self.steps)

    def keys(self) -> list[str]:
        return [s.key for s in self.steps]


class Working:
    """Collects steps while a solver works; ``done()`` freezes them into a Derivation."""

    def __init__(self, key: str, **values: Any) -> None:
        self._key = key
        self._values = values
        self._steps: list[Step] = []

    def step(self, key: str, *lines: Math, **values: Any) -> None:
        self._steps.append(Step(key, values, tuple(lines)))

    def done(self) -> Derivation:
        return Derivation(self._key, self._values, tuple(self._steps))
