"""The workload kinds of the accuracy study, each described once (:class:`.entry.StudyKind`)
in its kind's module here, and named by the registry (``Kind.study``, ``Kind.study_reflect``:
:func:`solver.registry.study_kinds`): the study, the bench and the near-tie workload look a kind
up in :data:`STUDY_KINDS` instead of testing its name."""

from __future__ import annotations

from ...registry import study_kinds
from . import box, plane, reflect, sphere
from .entry import StudyKind

#: the modules an entry may be in ('module:NAME' in the registry), by their file's name
MODULES = {m.__name__.rsplit(".", 1)[-1]: m for m in (plane, box, sphere, reflect)}


def _entry(where: str) -> StudyKind:
    module, name = where.split(":")
    return getattr(MODULES[module], name)


#: every kind of the study, in the bench's order
STUDY_KINDS: dict[str, StudyKind] = {k: _entry(w) for k, w in study_kinds().items()}


def study_kind(name: str) -> StudyKind:
    """The study's entry for ``name`` (ValueError for a kind the study does not have)."""
    try:
        return STUDY_KINDS[name]
    except KeyError:
        raise ValueError(f"the accuracy study has no kind {name!r}") from None
