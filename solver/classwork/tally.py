"""A batch's marks kept as they come: per student, per exercise and per (student, exercise)
aggregates fed one row at a time, so a batch's summary and gradebook need no row kept and its
memory grows with the students and exercises, not with the rows."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Any

#: the rows not marked that are kept for the terminal's table (it shows the first 200)
KEPT_UNMARKED = 200


@dataclass(slots=True)
class Group:
    """One student's or one exercise's rows (bad rows left out)."""

    answers: int = 0
    missing: int = 0
    not_read: int = 0
    right: int = 0
    codes: Counter[str] = field(default_factory=Counter)
    pairs: list[tuple[str, str]] = field(default_factory=list)  # the pairs counted, in order


@dataclass(slots=True)
class Tries:
    """A student's answers to one exercise: what each attempts rule needs."""

    first: float
    last: float
    best: float
    total: float
    n: int = 1

    def add(self, score: float) -> None:
        self.last = score
        self.best = max(self.best, score)
        self.total += score
        self.n += 1

    def pick(self, rule: str) -> float:
        if rule == "mean":
            return self.total / self.n
        return {"best": self.best, "last": self.last, "first": self.first}[rule]


@dataclass(slots=True)
class Pupil:
    """A student's gradebook line: the exercises met (in order), answered, missing, not read."""

    seen: dict[str, None] = field(default_factory=dict)
    answered: set[str] = field(default_factory=set)
    not_read: int = 0
    missing: int = 0


class Tally:
    """Everything the summary, the gradebook, the exit code and the terminal need of the rows."""

    def __init__(self) -> None:
        self.rows = 0
        self.marked = 0
        self.statuses: Counter[str] = Counter()
        self.mistakes: Counter[str] = Counter()
        self.groups: tuple[dict[str, Group], dict[str, Group]] = ({}, {})
        self.tries: dict[tuple[str, str], Tries] = {}
        self.exercises: dict[str, None] = {}  # the gradebook's columns, in the order first met
        self.pupils: dict[str, Pupil] = {}
        self.unmarked: list[Any] = []  # the first rows not marked (for the terminal's table)

    def add(self, row: Any) -> None:
        """Count one checked row in (each count as the rows' own properties say; the groups
        and the student made where first met, in the order the rows meet them)."""
        self.rows += 1
        status, marked = row.status, row.marked  # properties: each read once
        self.statuses[status] += 1
        verdict = row.verdict
        codes = verdict.codes if marked and verdict else ()
        if marked:
            self.marked += 1
            _count(self.mistakes, codes)
        elif len(self.unmarked) < KEPT_UNMARKED:
            self.unmarked.append(row)
        if status == "bad":
            return
        student, ex = row.student, row.exercise.lower()
        pair = (student, ex)
        by_student, by_exercise = self.groups
        g, h = by_student.get(student), by_exercise.get(ex)
        if g is None:
            g = by_student[student] = Group()
        if h is None:
            h = by_exercise[ex] = Group()
        missing = status == "missing"
        if marked or missing:  # row.counts
            tries = self.tries.get(pair)
            if tries is not None:
                tries.add(row.score)
            else:
                s = row.score
                self.tries[pair] = Tries(s, s, s, s)
                g.pairs.append(pair)
                h.pairs.append(pair)
        not_read, right = status == "not read", status == "right"
        for group in (g, h):
            group.answers += marked
            group.missing += missing
            group.not_read += not_read
            group.right += right
            _count(group.codes, codes)
        if student:
            self._pupil(student, ex, marked, missing)

    def _pupil(self, student: str, ex: str, marked: bool, missing: bool) -> None:
        self.exercises.setdefault(ex)
        p = self.pupils.get(student)
        if p is None:
            p = self.pupils[student] = Pupil()
        p.seen.setdefault(ex)
        if marked:
            p.answered.add(ex)
        elif missing:
            p.missing += 1
        else:
            p.not_read += 1

    def counted(self, rule: str) -> dict[tuple[str, str], float]:
        """One score per (student, exercise) answered, by the attempts rule."""
        return {k: t.pick(rule) for k, t in self.tries.items()}

    @property
    def repeated(self) -> int:
        return sum(1 for t in self.tries.values() if t.n > 1)

    @property
    def exit_code(self) -> int:
        """2 when a row was bad, else 1 when an answer was not right, else 0."""
        if self.statuses["bad"]:
            return 2
        return 0 if self.statuses["right"] == self.rows else 1


def _count(counter: Counter[str], codes) -> None:
    """``counter.update(codes)`` for a few codes: the same counts, in the same order."""
    for code in codes:
        counter[code] = counter.get(code, 0) + 1
