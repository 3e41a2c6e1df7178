"""Shared test setup: the terminal's colour settings never leak into exact-string tests."""

import pytest


@pytest.fixture(autouse=True)
def _clean_colour_env(monkeypatch):
    for name in ("NO_COLOR", "FORCE_COLOR", "COLUMNS", "TERM"):
        monkeypatch.delenv(name, raising=False)
