"""What a session gives back: a line's verdict (:class:`Reply`), a hint (:class:`Hint`) and the
summary at the end (:class:`Summary`), each with the JSON the transcript writes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Reply:
    """The verdict of one line: its number, text, verdict (follows, wrong, unread, note), the
    reason in the words of ``check --working``, and whether the session is over."""

    line: int
    text: str
    verdict: str
    why: str
    step: str | None
    done: bool = False

    def json(self) -> dict[str, Any]:
        return {"line": self.line, "text": self.text, "verdict": self.verdict}


@dataclass(frozen=True)
class Hint:
    """One hint: its level (pointing, teaching, bottom-out), its sentence, and the step."""

    level: str
    text: str
    step: str
    line: str = ""  # the bottom-out line, given to the working


@dataclass(frozen=True)
class Summary:
    """How the session went: every line's verdict, the slips, the hints at each level, the
    answer marked as ``check`` marks it and the score after the course's hint costs."""

    lines: int
    follows: int
    slips: tuple[int, ...]
    unread: int
    hints: dict[str, int]
    given: int
    answer: str | None
    answer_score: Any
    cost: Any
    score: Any
    done: bool
    by_hints: bool = False  # every line stating the answer was given by a bottom-out hint

    @property
    def full_marks(self) -> bool:
        """The student's own working reached the answer: no slip, score 1, not by hints."""
        return self.done and self.score == 1 and not self.slips and not self.by_hints

    def json(self) -> dict[str, Any]:
        return {
            "lines": self.lines,
            "follows": self.follows,
            "slips": list(self.slips),
            "unread": self.unread,
            "hints": dict(self.hints),
            "given": self.given,
            "answer": self.answer,
            "answer_score": str(self.answer_score),
            "hint_cost": str(self.cost),
            "score": str(self.score),
            "done": self.done,
            "by_hints": self.by_hints,
        }
