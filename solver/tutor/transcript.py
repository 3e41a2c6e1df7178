"""A session's transcript (``raysolve tutor --transcript FILE``: JSON lines, one event a line) read
back as a working, so that ``check ID --working FILE`` and ``check --batch`` (its working column)
mark a tutoring session as they mark a working typed on paper."""

from __future__ import annotations

import json


def working_of(text: str) -> str:
    """The working lines of a transcript, in order (a line a hint gave among them, as it stood
    in the student's working); any other text as it is."""
    rows = [line for line in text.splitlines() if line.strip()]
    if not rows or not rows[0].lstrip().startswith('{"event"'):
        return text
    lines = []
    for row in rows:
        try:
            event = json.loads(row)
        except ValueError:
            return text
        if not isinstance(event, dict) or "event" not in event:
            return text
        if event["event"] == "line" and isinstance(event.get("text"), str):
            lines.append(event["text"])
    return "\n".join(lines) + "\n" if lines else text


__all__ = ["working_of"]
