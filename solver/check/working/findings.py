"""What a checked working holds: a verdict per line with the reason as values (never sentences),
and the sentences themselves, written from ``templates/steps-working.toml`` in any style."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .. import feedback
from ..numbers import rounded_to
from ..values import Miss
from ..verdict import Verdict

VERDICTS = ("follows", "wrong", "unread", "note")


@dataclass(frozen=True)
class Finding:
    """One judgement in a line: ``ok`` or not, the sentence ``key`` and its ``values``, the
    ``step`` of the working it is about (a stable code: 'expand', 'quadratic-formula' …) and,
    for a slip, its ``mistake`` code."""

    ok: bool
    key: str
    values: dict[str, Any] = field(default_factory=dict, compare=False)
    step: str = ""
    code: str = field(default="", compare=False)  # the catalogue's, for a mistake it names

    @property
    def mistake(self) -> str:
        """The slip's stable code: the answer checker's for the same mistake (the catalogue's,
        :mod:`solver.check.mistakes`), else the sentence key itself."""
        from ..mistakes import CODES

        return self.code or CODES.get(self.key, self.key)


#: the key of a decimal slip in a line: the prefix, then the answer checker's reason (its
#: [diagnosis] rounding.<reason> sentence says it: 'decimal-last-digit', 'decimal-truncated')
_DECIMAL = "decimal-"


def right(key: str, step: str, **values: Any) -> Finding:
    return Finding(True, key, values, step)


def wrong(key: str, step: str, code: str = "", **values: Any) -> Finding:
    return Finding(False, key, values, step, code)


def decimal_slip(d: Miss, step: str, given: str) -> Finding:
    """The finding for a decimal that nearly passes the rule: why, in the answer checker's
    terms (cut short, off in its last digit, too few figures …), with the exact value rounded
    at the decimal's last place."""
    values = dict(d.reason)
    why = values.pop("why")
    return wrong(
        _DECIMAL + why,
        step,
        given=given,
        exact=d.exact,
        places=d.places,
        rounded=rounded_to(d.exact, d.places),
        **{k: v for k, v in values.items() if k not in ("exact", "given", "places")},
    )


@dataclass(frozen=True)
class LineCheck:
    """One line of the file: its number (from 1, blank lines counted), text and verdict."""

    line: int
    text: str
    verdict: str
    findings: tuple[Finding, ...] = ()

    @property
    def step(self) -> str | None:
        """The step this line is about; for a wrong line, the step of its first slip."""
        pick = [f for f in self.findings if not f.ok] or list(self.findings)
        return pick[0].step if pick and pick[0].step else None

    @property
    def mistakes(self) -> list[str]:
        """The codes of a wrong line's slips, each once, in order (none for any other line)."""
        if self.verdict != "wrong":
            return []
        return list(dict.fromkeys(f.mistake for f in self.findings if not f.ok))

    @property
    def noted(self) -> bool:
        """Whether the reason is shown beside the line: a slip, an unread line, or a line that
        follows from the student's own values or from a value rounded as the rule allows."""
        return self.verdict in ("wrong", "unread") or any(_noted(f.key) for f in self.findings)

    def why(self, style: str = "unicode") -> str:
        """The reason, in words: every slip for a wrong line; for a line that follows, where it
        follows from the student's own values if any part of it does (a line with one true
        point and one from their own slip is not 'true of the problem'), else the first."""
        if self.verdict == "wrong":
            chosen = [f for f in self.findings if not f.ok]
        else:
            own = [f for f in self.findings if _noted(f.key)]
            chosen = own or list(self.findings[:1])
        return " ".join(dict.fromkeys(say(f.key, f.values, style) for f in chosen))


def _noted(key: str) -> bool:
    return key.startswith("follows-own") or key.endswith("-rounded")


@dataclass(frozen=True)
class WorkingCheck:
    """A checked working: each line, and the final answer marked as ``raysolve check`` marks it
    (``answer`` None, with ``answer_error`` saying why, when there is none to mark)."""

    kind: str
    lines: tuple[LineCheck, ...]
    answer: Verdict | None = None
    answer_text: str | None = None
    answer_error: str | None = None
    exercise: str | None = None

    @property
    def first_wrong(self) -> int | None:
        return next((c.line for c in self.lines if c.verdict == "wrong"), None)

    @property
    def every_line_follows(self) -> bool:
        return all(c.verdict in ("follows", "note") for c in self.lines)

    @property
    def exit_code(self) -> int:
        """0: every line follows and the answer is right; 1 otherwise."""
        answer_right = self.answer is not None and self.answer.correct
        return 0 if self.every_line_follows and answer_right else 1


def say(key: str, values: dict[str, Any], style: str = "unicode") -> str:
    """One sentence of [working], filled as the answer's sentences are
    (:func:`solver.check.feedback.say`): ``{name_approx}`` is the value's decimal. A decimal
    slip is said in the answer checker's own sentence for it ([diagnosis] rounding.*): one
    diagnosis, one sentence, in a line and in an answer. The answer's last line, marked as
    ``raysolve check`` marks it, is said in check's own sentences."""
    if key == "answer-marked":
        values = {"check": " ".join(feedback.sentences(values["verdict"], style))}
    if key.startswith(_DECIMAL):
        key, section = "rounding." + key.removeprefix(_DECIMAL), "diagnosis"
        return feedback.say(section=section, key=key, values=values, style=style)
    return feedback.say(section="working", key=key, values=values, style=style)
