"""The reader's own messages, from [working-read] in templates/steps-working.toml."""

from __future__ import annotations

from typing import Any

from ...words import wording


def phrase(key: str, **values: Any) -> str:
    """A message of the working's reader, its {names} filled with plain text."""
    return wording()["working-read"][key].format(**values)
