"""What a teacher sets: a course file (TOML) read by ``check`` and ``check --batch``, and the
``[check]`` table of an exercise's data file (``exercises/*.toml``).

A course file::

    [numbers]                      # the number rule for the whole course
    rule = "figures"               # figures, places, relative or absolute
    at_least = 3                   # significant figures (or decimal places), at least
    truncation = false             # only rounding counts, not cutting short

    [feedback]                     # the teacher's own sentences, by diagnosis code or status
    wrong-side = "Revise §1.1: the sign of n·v tells the side."

    [exercises.plane-example]      # one exercise: the same keys as its [check] table
    numbers = { rule = "places", at_least = 2 }
    weights = { point = 2, side = 1 }
    feedback = { right = "Well done." }

The rule in force is found in layers, the last that sets it winning: the default (two
significant figures, rounding or truncation), the course's ``[numbers]``, the exercise's own
``[check] numbers``, the course's ``[exercises.ID] numbers``, and ``--tolerance`` on the command
line. Weights and feedback are merged the same way, key by key.
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache, lru_cache
from pathlib import Path
from typing import Any

import sympy as sp

from .. import problems
from ..errors import RaysolveError
from ..record import frozen
from ..resources import exercises_dir
from ..words import wording
from .rules import DIGITS, Rules, RulesError, from_table
from .verdict import CODES

#: the parts whose weights an exercise may set, by kind
STATUSES = ("right", "partly", "wrong")
EXERCISE_KEYS = ("numbers", "weights", "feedback")
COURSE_KEYS = ("numbers", "feedback", "exercises", "moodle", "batch", "tutor")
# [tutor]: solver/tutor/course.py
#: what a [moodle] table may hold (the export's), and what a [batch] table may (the class view's)
MOODLE_KEYS = ("guess",)
BATCH_KEYS = ("attempts",)
ATTEMPTS = ("best", "last", "first", "mean")


class CourseError(RaysolveError):
    """A course file (or an exercise's [check] table) that cannot be used."""


@frozen
class Settings:
    """The number rule, part weights and teacher's sentences in force for one exercise."""

    rules: Rules = DIGITS
    weights: Mapping[str, sp.Rational] = field(default_factory=dict)
    feedback: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class Course:
    """A course file: its rule, its feedback, and its per-exercise tables (already checked)."""

    path: str = ""
    numbers: Mapping[str, Any] | None = None
    feedback: Mapping[str, str] = field(default_factory=dict)
    exercises: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    #: the share of a Moodle question's marks a guess may win at most ([moodle] guess)
    guess: float = 0.25
    #: which of a student's attempts at an exercise counts in the class view ([batch] attempts)
    attempts: str = "best"


NO_COURSE = Course()


def load_course(path: str | Path) -> Course:
    """Read and check a course file; a bad one raises :class:`CourseError` (one line)."""
    name = str(path)
    from ..filein import InputFileError, read_regular
    from ..scene.reader import MAX_SCENE_BYTES, check_shape

    try:  # a FIFO is refused at once; the TOML bounded as a scene's is, before tomllib reads it
        raw = read_regular(path, MAX_SCENE_BYTES, "course file")
        if len(raw) > MAX_SCENE_BYTES:
            raise CourseError(f"{name} is larger than {MAX_SCENE_BYTES // 1024} KB")
        text = raw.decode("utf-8")
        check_shape(name, text)
        data = tomllib.loads(text)
    except InputFileError as err:
        raise CourseError(f"cannot read the course file {name}: {err.reason}") from None
    except UnicodeDecodeError:
        raise CourseError(f"{name} is not a UTF-8 text file") from None
    except OSError as err:
        raise CourseError(f"cannot read the course file {name}: {err.strerror or err}") from None
    except tomllib.TOMLDecodeError as err:
        raise CourseError(f"{name} is not a valid TOML file: {err}") from None
    except RecursionError:
        raise CourseError(f"{name} is nested too deeply to be a course file") from None
    except ValueError as err:  # Python's bound on int(): more than 4300 digits
        if isinstance(err, RaysolveError):
            raise
        raise CourseError(f"{name} has a number of more than 4300 digits") from None
    return course_from(data, name)


def course_from(data: Mapping[str, Any], name: str = "the course file") -> Course:
    """A course from its parsed TOML, every table checked."""
    _known(data, COURSE_KEYS, name)
    numbers = data.get("numbers")
    if numbers is not None:
        _rules(numbers, "course", f"{name}: [numbers]")
    feedback = _feedback(data.get("feedback", {}), f"{name}: [feedback]")
    exercises = data.get("exercises", {})
    if not isinstance(exercises, dict):
        raise CourseError(f"{name}: [exercises] must hold one table per exercise id")
    checked: dict[str, Mapping[str, Any]] = {}
    for ex_id, table in exercises.items():
        where = f"{name}: [exercises.{ex_id}]"
        kind = _kind_of(ex_id, where)
        checked[ex_id.lower()] = _exercise_table(table, kind, where)
    guess = _guess(data.get("moodle", {}), f"{name}: [moodle]")
    attempts = _attempts(data.get("batch", {}), f"{name}: [batch]")
    return Course(name, numbers, feedback, checked, guess, attempts)


def _guess(table: Any, where: str) -> float:
    _known(table, MOODLE_KEYS, where)
    value = table.get("guess", 0.25)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= 1:
        raise CourseError(f"{where} guess must be a number above 0 and at most 1, not {value!r}")
    return float(value)


def _attempts(table: Any, where: str) -> str:
    _known(table, BATCH_KEYS, where)
    value = table.get("attempts", "best")
    if value not in ATTEMPTS:
        raise CourseError(f"{where} attempts must be one of {', '.join(ATTEMPTS)}, not {value!r}")
    return value


def _known(table: Any, keys: tuple[str, ...], where: str) -> None:
    if not isinstance(table, dict):
        raise CourseError(f"{where} must be a table")
    unknown = sorted(set(table) - set(keys))
    if unknown:
        raise CourseError(f"{where} has no key {unknown[0]!r}; the keys are {', '.join(keys)}")


def _rules(table: Any, source: str, where: str, base: Rules = DIGITS) -> Rules:
    try:
        return from_table(table, source, base, where)
    except RulesError as err:
        raise CourseError(str(err)) from None


def _kind_of(exercise_id: str, where: str) -> str:
    from .. import catalogue

    try:
        return catalogue.get(exercise_id.lower()).kind
    except RaysolveError:
        raise CourseError(f"{where}: there is no exercise {exercise_id!r}") from None


def _exercise_table(table: Any, kind: str, where: str) -> dict[str, Any]:
    _known(table, EXERCISE_KEYS, where)
    if "numbers" in table:
        _rules(table["numbers"], "exercise", f"{where} numbers")
    if "weights" in table:
        _weights(table["weights"], kind, f"{where} weights")
    if "feedback" in table:
        _feedback(table["feedback"], f"{where} feedback")
    return dict(table)


def _weights(table: Any, kind: str, where: str) -> dict[str, sp.Rational]:
    if not isinstance(table, dict):
        raise CourseError(f"{where} must be a table such as {{ point = 2, side = 1 }}")
    allowed = problems.of(kind).answer.weighable
    out: dict[str, sp.Rational] = {}
    for name, value in table.items():
        if name not in allowed:
            raise CourseError(
                f"{where}: a {kind} question has no part {name!r}; its parts are "
                f"{', '.join(allowed)}"
            )
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0:
            raise CourseError(f"{where}: the weight of {name} must be a number ≥ 0, not {value!r}")
        out[name] = sp.Rational(str(value))
    if out and all(v == 0 for v in out.values()) and set(out) >= {allowed[0]}:
        raise CourseError(f"{where}: at least one part must weigh more than 0")
    return out


def _feedback(table: Any, where: str) -> dict[str, str]:
    if not isinstance(table, dict):
        raise CourseError(f'{where} must be a table such as {{ wrong-side = "…" }}')
    variants = set(wording()["diagnosis"])
    for name, text in table.items():
        if name not in STATUSES and name not in CODES and name not in variants:
            raise CourseError(
                f"{where}: {name!r} is not a diagnosis code (such as wrong-side or "
                f"rounding.few) nor right, partly or wrong"
            )
        if not isinstance(text, str) or not text.strip():
            raise CourseError(f"{where}: the sentence for {name} must be text")
    return dict(table)


@cache
def exercise_tables() -> dict[str, dict[str, Any]]:
    """The ``[check]`` table of each exercise file, by id (checked once)."""
    out: dict[str, dict[str, Any]] = {}
    for path in sorted(exercises_dir().glob("*.toml")):
        with open(path, "rb") as f:
            data = tomllib.load(f)
        if "check" in data:
            where = f"{path.name}: [check]"
            out[data["id"]] = _exercise_table(data["check"], data["kind"], where)
    return out


@lru_cache(maxsize=1024)
def settings_for(exercise_id: str | None, kind: str, course: Course = NO_COURSE) -> Settings:
    """The rule, weights and feedback in force for one exercise, layer by layer."""
    rules = DIGITS
    if course.numbers is not None:
        rules = _rules(course.numbers, "course", "[numbers]")
    weights: dict[str, sp.Rational] = {}
    feedback: dict[str, str] = dict(course.feedback)
    layers = []
    if exercise_id is not None:
        layers = [
            ("exercise", exercise_tables().get(exercise_id, {})),
            ("course", course.exercises.get(exercise_id, {})),
        ]
    for source, table in layers:
        if "numbers" in table:
            rules = _rules(table["numbers"], source, "numbers", rules)
        if "weights" in table:
            weights.update(_weights(table["weights"], kind, "weights"))
        feedback.update(table.get("feedback", {}))
    return Settings(rules, weights, feedback)


__all__ = ["NO_COURSE", "Course", "CourseError", "Settings", "load_course", "settings_for"]
