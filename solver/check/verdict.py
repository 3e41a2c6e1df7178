"""What a check finds: each part marked, the mistakes recognised, and the score.

A :class:`Verdict` holds values, not sentences: the feedback is written from its diagnoses and
remarks by :mod:`solver.check.feedback`, in the words of ``templates/steps-check.toml``.
"""

from __future__ import annotations

from dataclasses import field
from typing import Any

import sympy as sp

from ..record import frozen, once
from .rules import DIGITS, Rules

#: every diagnosis code, stable: a code is never renamed or given a new meaning (STACK's answer
#: notes); docs/checking.md says what each means
CODES = (
    "far-root",
    "behind-start",
    "behind-only",
    "missing-root",
    "extra-root",
    "wrong-side",
    "reflected-sign",
    "incoming-not-reflected",
    "not-unit",
    "normal-not-unit",
    "wrong-divisor",
    "inward-normal",
    "not-on-object",
    "not-on-ray",
    "entry-exit-swapped",
    "miss-claimed",
    "hit-claimed",
    "touch-claimed",
    "cross-claimed",
    "coordinate",
    "rounding",
    "wrong-value",
    "missing-part",
    "follow-through",
)


@frozen
class Diagnosis:
    """A recognised mistake: its stable ``code``, the ``part`` it is in, values for its sentence.

    ``variant`` picks one of the code's sentences (``[diagnosis]`` key ``code`` or
    ``code.variant``).
    """

    code: str
    part: str | None = None
    values: dict[str, Any] = field(default_factory=dict, compare=False)
    variant: str = ""

    @property
    def key(self) -> str:
        return f"{self.code}.{self.variant}" if self.variant else self.code


@frozen
class Remark:
    """Something worth saying about a right answer (a decimal accepted, the reading used)."""

    key: str
    values: dict[str, Any] = field(default_factory=dict, compare=False)


@frozen
class Part:
    """One marked part: its ``name`` (point, side, t, entry, exit, point 1, reflected …).

    ``how`` is 'exact', 'digits', 'truncated', 'zero' or 'tolerance' for a right part;
    'follow-through' for a wrong value that is right from the student's own earlier wrong
    value (it earns its marks); 'wrong', 'missing' (the answer has no such part) or 'extra'
    (the answer has a part the question has not). ``asked`` is False for a part the question
    does not ask for (t beside the point, n beside R, a point too many): right, it weighs
    nothing; wrong, it weighs as much as one asked part (see :mod:`solver.check.scoring`).
    """

    name: str
    expected: Any
    given: str | None
    correct: bool
    how: str
    weight: sp.Rational = sp.Integer(1)
    asked: bool = True

    @property
    def credit(self) -> bool:
        """Whether the part earns its marks: right, or right by follow-through."""
        return self.correct or self.how == "follow-through"


@frozen
class Verdict:
    kind: str
    answer: str
    parts: tuple[Part, ...]
    diagnoses: tuple[Diagnosis, ...]
    expected: tuple[tuple[str, Any], ...]
    remarks: tuple[Remark, ...] = ()
    reading: str | None = None
    rules: Rules = DIGITS
    exercise: str | None = None
    readings: tuple[tuple[str | None, tuple[tuple[str, Any], ...]], ...] = ()
    teacher: tuple[str, ...] = ()
    marks: sp.Rational | None = field(default=None, compare=False, repr=False)

    @once
    def score(self) -> sp.Rational:
        """The credited parts' share of all the parts' weight (an extra part counts against)."""
        if self.marks is not None:
            return self.marks
        total = sum((p.weight for p in self.parts), sp.Integer(0))
        if total == 0:
            return sp.Integer(0)
        return sum((p.weight for p in self.parts if p.credit), sp.Integer(0)) / total

    @property
    def correct(self) -> bool:
        return bool(self.parts) and all(p.correct for p in self.parts)

    @property
    def follow_through(self) -> bool:
        """Whether some part earned its marks by follow-through."""
        return any(p.how == "follow-through" for p in self.parts)

    @once
    def status(self) -> str:
        """'right', 'partly' (some marks) or 'wrong': the headline, the batch row, the colour."""
        score = self.score  # a Rational's numerator: sympy's own != builds a comparison
        zero = score.p == 0 if isinstance(score, sp.Rational) else score == 0
        return "right" if self.correct else "wrong" if zero else "partly"

    @once
    def share(self) -> float:
        """The score as a float (``float(score)``, worked out once: a class's report and tally
        read it for every row)."""
        return as_float(self.score)

    @property
    def codes(self) -> list[str]:
        """The diagnosis codes, each once, in the order found."""
        return list(dict.fromkeys(d.code for d in self.diagnoses))


def as_float(value: sp.Rational) -> float:
    """``float(value)``: for a Rational, its numerator over its denominator in Python's own
    division, which is correctly rounded as sympy's is (the same float), without sympy's."""
    if isinstance(value, sp.Rational):
        return value.p / value.q
    return float(value)
