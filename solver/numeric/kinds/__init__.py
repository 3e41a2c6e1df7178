"""The workload kinds of the accuracy study, each described once (:class:`.entry.StudyKind`)
in its kind's module here, and named by the registry (``Kind.study``, ``Kind.study_reflect``:
:func:`solver.registry.study_kinds`): the study, the bench and the near-tie workload look a kind
up in :func:`study_table` (also ``STUDY_KINDS``) instead of testing its name."""

from __future__ import annotations

from ...registry import study_kinds
from . import box, plane, reflect, sphere
from .entry import StudyKind

#: the modules an entry may be in ('module:NAME' in the registry), by their file's name
MODULES = {m.__name__.rsplit(".", 1)[-1]: m for m in (plane, box, sphere, reflect)}


def _entry(where: str | StudyKind) -> StudyKind:
    """A registry line's entry: 'module:NAME' here, or (a shape registered at run time) the
    StudyKind itself."""
    if isinstance(where, StudyKind):
        return where
    module, name = where.split(":")
    return getattr(MODULES[module], name)


def study_table() -> dict[str, StudyKind]:
    """Every kind of the study, in the bench's order, as the registry names them now."""
    return {k: _entry(w) for k, w in study_kinds().items()}


def __getattr__(name: str) -> dict[str, StudyKind]:
    if name == "STUDY_KINDS":  # the table as the registry has it now (:func:`study_table`)
        return study_table()
    raise AttributeError(name)


def study_kind(name: str) -> StudyKind:
    """The study's entry for ``name`` (ValueError for a kind the study does not have)."""
    try:
        return study_table()[name]
    except KeyError:
        raise ValueError(f"the accuracy study has no kind {name!r}") from None
