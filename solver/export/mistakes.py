"""The checker's sentence for each mistake a Moodle question can catch: the answer is typed as a
student would type it, with the one mistaken value in place, and ``check`` says what is wrong.
So a 0 % alternative's feedback is the checker's own, under the same course file."""

from __future__ import annotations

from typing import Any

from ..answer_forms import Ask
from ..check import check_exercise
from ..check.feedback import say
from ..check.settings import Course
from ..printing import fmt

#: how a part is typed in an answer ``check`` reads (a point alone by default)
TYPED = {
    "entry": "enters {}",
    "exit": "leaves {}",
    "hit": "hits at {}",
    "reflected": "R = {}",
    "unit_normal": "n = {}",
}
#: what a drop-down's word means typed as an answer
CHOICES = {
    "side-front": "front",
    "side-behind": "behind",
    "status-miss": "no intersection",
    "status-contained": "the line lies in the plane",
}
#: codes that only say a coordinate is wrong: the blank's own feedback says as much
PLAIN = ("coordinate", "rounding", "wrong-value")


def _typed(ask: Ask, value: Any) -> str | None:
    if ask.choices:
        return CHOICES.get(value)
    if ask.number is not None:
        return None  # t, n·v and the discriminant are asked alone: the number rule marks them
    return TYPED.get(ask.part, "{}").format(fmt(value, "ascii"))


def answer(asks: tuple[Ask, ...], swap: int | None = None, value: Any = None) -> str | None:
    """The answer the asks hold, typed, with ask ``swap`` given ``value`` instead."""
    parts = []
    for i, ask in enumerate(asks):
        if ask.number is not None:
            continue
        mine = value if i == swap else (ask.choices[0] if ask.choices else ask.vector)
        text = _typed(ask, mine)
        if text is None:
            return None
        parts.append(text)
    return ", ".join(parts) if parts else None


def _notes_forms(asks: tuple[Ask, ...], swap: int, value: Any) -> dict[str, str]:
    """Each vector (and coordinate) typed in an answer, as typed (``1/sqrt(3)``) → as the notes
    print it (``1/√3``): the checker's sentence quotes what was typed, and a student reads the
    notes' forms, as in the rest of the feedback."""
    forms: dict[str, str] = {}
    for i, ask in enumerate(asks):
        if ask.number is None and not ask.choices:
            vector = value if i == swap else ask.vector
            for v in (vector, *vector):
                forms[fmt(v, "ascii")] = fmt(v, "unicode")
    return forms


def _sentence(exercise_id: str, text: str, course: Course, forms: dict[str, str]) -> str | None:
    verdict = check_exercise(exercise_id, text, course=course)
    named = [d for d in verdict.diagnoses if d.code not in PLAIN]
    if verdict.correct or not named:
        return None
    return " ".join(
        dict.fromkeys(
            say(
                "diagnosis",
                d.key,
                {k: forms.get(v, v) if type(v) is str else v for k, v in d.values.items()},
            )
            for d in named
        )
    )


def why(exercise_id: str, asks: tuple[Ask, ...], course: Course) -> dict[int, dict]:
    """For each ask (by position): its mistaken vectors with the checker's sentences, and the
    sentence for each wrong choice of a drop-down."""
    out: dict[int, dict] = {}
    for i, ask in enumerate(asks):
        found: dict[str, Any] = {}
        vectors = []
        for m in ask.mistakes:
            text = answer(asks, i, m)
            sentence = text and _sentence(exercise_id, text, course, _notes_forms(asks, i, m))
            if sentence:
                vectors.append((m, sentence))
        if vectors:
            found["vector"] = tuple(vectors)
        choices = {}
        for c in ask.choices[1:]:
            text = answer(asks, i, c)
            sentence = text and _sentence(exercise_id, text, course, _notes_forms(asks, i, c))
            if sentence:
                choices[c] = sentence
        if choices:
            found["choices"] = choices
        if found:
            out[i] = found
    return out
