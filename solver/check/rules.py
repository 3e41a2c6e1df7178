"""The number rule a teacher chooses: how a decimal the student wrote is judged against the exact
value. One small value, read from a course file or an exercise's data, shown in the feedback and
the JSON so that a student and a teacher always know which rule marked an answer.

* ``figures``: a decimal passes when it is the exact value rounded (or, with ``truncation``, cut
  short) at its last digit written, and has at least ``at_least`` significant figures (WeBWorK's
  "digits"; the default, with two figures and truncation allowed).
* ``places``: the same, counting decimal places instead of significant figures.
* ``relative``: any number within ``tolerance`` × |exact| (STACK's NumRelative).
* ``absolute``: any number within ± ``tolerance`` (STACK's NumAbsolute, Moodle's numerical).

Exact forms (1/√6, 5/3) always compare exactly, whatever the rule.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import RaysolveError
from ..record import frozen

KINDS = ("figures", "places", "relative", "absolute")
#: the keys a [numbers] table may hold, and what each must be
KEYS = {
    "rule": "one of figures, places, relative, absolute",
    "at_least": "a whole number from 0 to 15",
    "truncation": "true or false",
    "tolerance": "a positive number",
}


class RulesError(RaysolveError):
    """A number rule that cannot be used (an unknown key, a tolerance of 0 …)."""


@frozen
class Rules:
    """How numbers are compared. ``Rules(relative=0.01)`` is a relative tolerance of 1 %.

    ``source`` says where the rule came from: 'default', 'course', 'exercise' or 'option'.
    """

    relative: float | None = None
    absolute: float | None = None
    digits: str = "figures"
    at_least: int = 2
    truncation: bool = True
    source: str = "default"

    def __hash__(self) -> int:
        cached = self.__dict__.get("_hash")
        if cached is None:
            cached = hash(
                (self.relative, self.absolute, self.digits, self.at_least, self.truncation)
            )
            object.__setattr__(self, "_hash", cached)
        return cached

    @property
    def kind(self) -> str:
        """'figures', 'places', 'relative' or 'absolute'."""
        if self.relative is not None:
            return "relative"
        if self.absolute is not None:
            return "absolute"
        return self.digits

    @property
    def mode(self) -> str:
        """'digits', 'relative' or 'absolute' (the JSON ``tolerance.mode`` of earlier releases)."""
        return self.kind if self.kind in ("relative", "absolute") else "digits"

    @property
    def tolerance(self) -> float | None:
        return self.relative if self.relative is not None else self.absolute

    @property
    def by_digits(self) -> bool:
        """True for the figures and places rules, which read the digits written."""
        return self.relative is None and self.absolute is None

    def as_json(self) -> dict[str, Any]:
        """The rule in force, for ``--json`` and the reports."""
        return {
            "rule": self.kind,
            "at_least": self.at_least if self.by_digits else None,
            "truncation": self.truncation if self.by_digits else None,
            "tolerance": self.tolerance,
            "source": self.source,
        }


DIGITS = Rules()


def from_table(table: Any, source: str, base: Rules = DIGITS, where: str = "[numbers]") -> Rules:
    """``base`` changed by a TOML table such as ``{rule = "places", at_least = 2}``.

    Raises :class:`RulesError` (one line, naming ``where``) for an unknown key or a bad value.
    """
    if not isinstance(table, dict):
        raise RulesError(f'{where} must be a table such as {{ rule = "figures", at_least = 2 }}')
    unknown = sorted(set(table) - set(KEYS))
    if unknown:
        raise RulesError(f"{where} has no key {unknown[0]!r}; the keys are {', '.join(KEYS)}")
    kind = table.get("rule", base.kind)
    if kind not in KINDS:
        raise RulesError(f"{where} rule must be {KEYS['rule']}, not {kind!r}")
    at_least = table.get("at_least", base.at_least)
    if isinstance(at_least, bool) or not isinstance(at_least, int) or not 0 <= at_least <= 15:
        raise RulesError(f"{where} at_least must be {KEYS['at_least']}, not {at_least!r}")
    truncation = table.get("truncation", base.truncation)
    if not isinstance(truncation, bool):
        raise RulesError(f"{where} truncation must be {KEYS['truncation']}, not {truncation!r}")
    tolerance = table.get("tolerance", base.tolerance if kind == base.kind else None)
    if kind in ("relative", "absolute"):
        tolerance = _tolerance(tolerance, kind, where)
        return Rules(
            relative=tolerance if kind == "relative" else None,
            absolute=tolerance if kind == "absolute" else None,
            source=source,
        )
    if "tolerance" in table:
        raise RulesError(f'{where} tolerance goes with rule = "relative" or "absolute"')
    return Rules(digits=kind, at_least=at_least, truncation=truncation, source=source)


def _tolerance(value: Any, kind: str, where: str) -> float:
    if value is None:
        raise RulesError(f"{where} rule = {kind!r} needs a tolerance, such as tolerance = 0.01")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise RulesError(f"{where} tolerance must be {KEYS['tolerance']}, not {value!r}")
    value = float(value)
    if not (math.isfinite(value) and value > 0) or (kind == "relative" and value >= 1):
        limit = "between 0 and 1 (such as 0.01)" if kind == "relative" else "positive"
        raise RulesError(f"{where} tolerance must be {limit}, not {value:g}")
    return value


def relative_option(tolerance: float | None, base: Rules = DIGITS) -> Rules:
    """``--tolerance REL`` on the command line: a relative tolerance over any other rule."""
    if tolerance is None:
        return base
    if not (0 < tolerance < 1):
        raise RulesError(f"--tolerance must be between 0 and 1 (such as 0.01), not {tolerance}")
    return Rules(relative=float(tolerance), source="option")


__all__ = ["DIGITS", "KINDS", "Rules", "RulesError", "from_table", "relative_option"]
