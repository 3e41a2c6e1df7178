"""The workload kinds of the accuracy study, each described once (:class:`.entry.StudyKind`)
and collected here: the study, the bench and the near-tie workload look a kind up in
:data:`STUDY_KINDS` instead of testing its name."""

from __future__ import annotations

from .box import BOX
from .entry import StudyKind
from .plane import PLANE
from .reflect import REFLECT, REFLECT_SPHERE
from .sphere import SPHERE

#: every kind of the study, in the bench's order
STUDY_KINDS: dict[str, StudyKind] = {
    k.name: k for k in (PLANE, BOX, SPHERE, REFLECT, REFLECT_SPHERE)
}


def study_kind(name: str) -> StudyKind:
    """The study's entry for ``name`` (ValueError for a kind the study does not have)."""
    try:
        return STUDY_KINDS[name]
    except KeyError:
        raise ValueError(f"the accuracy study has no kind {name!r}") from None
