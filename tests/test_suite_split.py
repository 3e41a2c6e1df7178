"""The quick subset (``pytest -m "not slow"``): the names marked slow in conftest.py are real
tests, and every test file keeps quick tests of its own but the few named here."""

from __future__ import annotations

import re
from pathlib import Path

from conftest import SLOW

TESTS = Path(__file__).resolve().parent
#: files whose every test is slow (they run in the full suite only)
ALL_SLOW = {"test_practice_property.py", "test_reliability_load.py"}


def _tests_of(path: Path) -> set[str]:
    return set(re.findall(r"^(?:    )?def (test_\w+)\(", path.read_text("utf-8"), re.M))


def test_every_name_marked_slow_is_a_test_that_exists():
    for name in SLOW:
        file, func = name.split("::")
        assert func in _tests_of(TESTS / file), f"{name} in conftest.SLOW names no test"


def test_every_test_file_keeps_a_quick_test():
    slow: dict[str, set[str]] = {}
    for name in SLOW:
        file, func = name.split("::")
        slow.setdefault(file, set()).add(func)
    for path in sorted(TESTS.glob("test_*.py")):
        marked = set(
            re.findall(r"@pytest\.mark\.slow\s+(?:@.*\s+)*def (test_\w+)", path.read_text("utf-8"))
        )
        quick = _tests_of(path) - slow.get(path.name, set()) - marked
        assert bool(quick) != (path.name in ALL_SLOW), path.name
