"""Practice ids and the seeded draws behind them.

An id names everything a problem is built from, so ``lookup(id)`` rebuilds it anywhere::

    practice-{kind}-{level}-s{seed}-{index}[-{student}]
    practice-sphere-notes-s42-3            problem 3 of set 42, sphere, notes level
    practice-sphere-notes-s42-3-ada-byron  the same place in Ada Byron's own variant

The random numbers come from ``random.Random`` seeded with SHA-256 of those parts (never
Python's ``hash()``, which changes from run to run), and only ``Random.random()`` is used:
Python promises that sequence for a given seed on every platform and version, whereas
``randint``/``choice`` may change between versions.
"""

from __future__ import annotations

import hashlib
import random
import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TypeVar

from .. import registry
from ..exercise import UnknownExercise


def kinds() -> tuple[str, ...]:
    """Every kind a practice set can be drawn for, found through the registry (its generators)
    when asked, so a shape registered at run time (``problems.register_shape``) is one."""
    return tuple(registry.practice_kinds())


LEVELS = ("easy", "notes", "hard")
MAX_SEED = 10**12
MAX_INDEX = 1000
MAX_STUDENT = 40
# Part of every hash: changing it would change every set, so it never changes.
_SALT = "raysolve-practice-v1"


@lru_cache(maxsize=8)
def _pattern(names: tuple[str, ...]) -> re.Pattern[str]:
    """An id's form, for these kinds (the longest first, so reflect-sphere is not reflect)."""
    return re.compile(
        r"practice-(?P<kind>"
        + "|".join(re.escape(k) for k in sorted(names, key=len, reverse=True))
        + r")-(?P<level>easy|notes|hard)"
        r"-s(?P<seed>0|[1-9][0-9]*)-(?P<index>[1-9][0-9]*)(?:-(?P<student>[^\s-]+(?:-[^\s-]+)*))?"
    )


T = TypeVar("T")


def student_tag(name: str | None) -> str:
    """A name as it appears in ids: 'Ada Byron' → 'ada-byron' (case, spaces and punctuation
    are dropped, so 'ada byron' and 'Ada  Byron!' are the same student)."""
    if name is None:
        return ""
    text = unicodedata.normalize("NFC", name).casefold()
    words = re.findall(r"[^\W_]+", text)
    return "-".join(words)[:MAX_STUDENT].strip("-")


@dataclass(frozen=True)
class PracticeId:
    """The parts of a practice id; ``str()`` writes it, :func:`parse_id` reads it back."""

    kind: str
    level: str
    seed: int
    index: int
    student: str = ""

    def __post_init__(self) -> None:
        if self.kind not in kinds():
            known = ", ".join(kinds())
            raise UnknownExercise(f"no practice kind {self.kind!r}; use one of {known}")
        if self.level not in LEVELS:
            raise UnknownExercise(f"no level {self.level!r}; use one of {', '.join(LEVELS)}")
        if not 0 <= self.seed < MAX_SEED:
            raise UnknownExercise(f"a practice seed is a whole number from 0 to {MAX_SEED - 1}")
        if not 1 <= self.index <= MAX_INDEX:
            raise UnknownExercise(f"a practice problem number is from 1 to {MAX_INDEX}")
        if self.student != student_tag(self.student):
            raise UnknownExercise(f"{self.student!r} is not a student tag such as 'ada-byron'")

    def __str__(self) -> str:
        tail = f"-{self.student}" if self.student else ""
        return f"practice-{self.kind}-{self.level}-s{self.seed}-{self.index}{tail}"

    def rng(self, attempt: int = 0) -> Draw:
        """The draws for this problem (``attempt`` > 0 only when a whole draw is redone)."""
        key = "|".join(
            (_SALT, str(self.seed), self.kind, self.level, str(self.index), self.student)
        )
        if attempt:
            key += f"|{attempt}"
        digest = hashlib.sha256(key.encode("utf-8")).digest()
        return Draw(int.from_bytes(digest[:16], "big"))


def parse_id(text: str, typed: str | None = None) -> PracticeId:
    """The parts of a practice id; :class:`UnknownExercise` with the expected form if malformed,
    naming the id as ``typed`` when that is how someone typed it (before its case was folded)."""
    said = text if typed is None else typed
    m = _pattern(kinds()).fullmatch(text.strip())
    if m is None:
        raise UnknownExercise(
            f"{said!r} is not a practice id; they look like practice-sphere-notes-s42-3 "
            "(kind, level, seed, problem number) or practice-sphere-notes-s42-3-ada-byron"
        )
    try:
        seed, index = int(m["seed"]), int(m["index"])
    except ValueError:  # more digits than int() accepts
        raise UnknownExercise(f"{said!r}: the seed or problem number is too long") from None
    return PracticeId(m["kind"], m["level"], seed, index, m["student"] or "")


class Draw:
    """Seeded choices built on ``random.Random.random()`` alone (stable across Pythons)."""

    def __init__(self, seed: int):
        self._random = random.Random(seed)

    def below(self, n: int) -> int:
        """A whole number 0 ≤ k < n."""
        return min(int(self._random.random() * n), n - 1)

    def between(self, lo: int, hi: int) -> int:
        """A whole number lo ≤ k ≤ hi."""
        return lo + self.below(hi - lo + 1)

    def nonzero(self, lo: int, hi: int) -> int:
        return self.choice([k for k in range(lo, hi + 1) if k])

    def choice(self, items: Sequence[T]) -> T:
        return items[self.below(len(items))]

    def chance(self, p: float) -> bool:
        return self._random.random() < p

    def sign(self) -> int:
        return 1 if self.chance(0.5) else -1

    def shuffled(self, items: Sequence[T]) -> list[T]:
        """A Fisher–Yates shuffle of a copy of ``items``."""
        out = list(items)
        for i in range(len(out) - 1, 0, -1):
            j = self.below(i + 1)
            out[i], out[j] = out[j], out[i]
        return out
