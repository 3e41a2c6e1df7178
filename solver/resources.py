"""Find the data that ships with raysolve: ``templates/`` and ``exercises/``.

In a checkout they sit at the top of the repository; in an installed wheel they are the
packages ``solver.templates`` and ``solver.exercises``. Either way callers get a ``Path``.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

_REPO = Path(__file__).resolve().parent.parent


@cache
def data_dir(name: str) -> Path:
    """The folder ``templates`` or ``exercises``, wherever this copy of raysolve keeps it."""
    checkout = _REPO / name
    if (_REPO / "pyproject.toml").is_file() and checkout.is_dir():
        return checkout
    installed = Path(__file__).resolve().parent / name
    if installed.is_dir():
        return installed
    raise FileNotFoundError(f"raysolve's {name}/ folder is missing from this installation")


def templates_dir() -> Path:
    return data_dir("templates")


def exercises_dir() -> Path:
    return data_dir("exercises")
