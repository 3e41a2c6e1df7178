"""The tutor at a terminal: a line's verdict, a hint, the working so far, the summary. Each is a
rich Text (colours as ``check --working`` shows them) or, with ``plain``, ASCII on one line."""

from __future__ import annotations

from typing import Any

from rich.text import Text

from ..words import ascii_text
from ..words import tutor_line as _say

_COLOURS = {"follows": "green", "wrong": "bold red", "unread": "yellow", "note": "dim"}
_MARKS = {"follows": "✓", "wrong": "✗", "unread": "?", "note": "·"}


def verdict(reply: Any, plain: bool) -> Text:
    """``3 wrong: 3t = 3 does not have the same solutions as line 2 …`` (one line)."""
    word = _say(f"verdict-{reply.verdict}", plain)
    why = ascii_text(reply.why) if plain else reply.why
    line = _say("verdict-line", plain, number=reply.line, verdict=word, why=why)
    if plain:
        return Text(line)
    out = Text(f"{_MARKS[reply.verdict]} ", style=_COLOURS[reply.verdict])
    out.append(line, style=_COLOURS[reply.verdict] if reply.verdict != "follows" else "")
    return out


def hint(h: Any, plain: bool) -> Text:
    if h.level == "none":
        return Text(_say("hint-none", plain))
    text = ascii_text(h.text) if plain else h.text
    line = _say(f"hint-{h.level}", plain, text=text)
    return Text(line) if plain else Text(line, style="cyan")


def working(rows: list[tuple[Any, bool]], plain: bool) -> list[Text]:
    """Every line so far: its number, mark, text and (for a given line) that a hint gave it."""
    if not rows:
        return [Text(_say("show-none", plain))]
    out = []
    for check, given in rows:
        word = _say(f"verdict-{check.verdict}", plain)
        text = ascii_text(check.text) if plain else check.text
        tail = f"  {_say('show-given', plain)}" if given else ""
        out.append(Text(f"{check.line:>3} {word:<8} {text}{tail}"))
    return out


def reveal(student: list[str], engine: list[str], plain: bool) -> list[Text]:
    """The engine's working beside the student's, a row each."""
    fix = ascii_text if plain else str
    out = [Text(_say("reveal", plain))]
    width = max((len(fix(s)) for s in engine), default=0)
    head = f"  {_say('reveal-engine', plain):<{width}}  {_say('reveal-student', plain)}"
    out.append(Text(head, style="" if plain else "bold"))
    for i in range(max(len(student), len(engine))):
        left = fix(engine[i]) if i < len(engine) else ""
        right = fix(student[i]) if i < len(student) else ""
        out.append(Text(f"  {left:<{width}}  {right}".rstrip()))
    return out


def summary(s: Any, plain: bool) -> list[Text]:
    from ..printing import fmt

    style = "ascii" if plain else "unicode"
    out = [Text(_say("summary-title", plain), style="" if plain else "bold")]
    out.append(Text(_say("summary-lines", plain, follows=s.follows, lines=s.lines)))
    if s.slips:
        where = ", ".join(str(n) for n in s.slips)
        out.append(Text(_say("summary-slips", plain, count=len(s.slips), where=where)))
    else:
        out.append(Text(_say("summary-slips-none", plain)))
    if s.unread:
        out.append(Text(_say("summary-unread", plain, count=s.unread)))
    h = s.hints
    out.append(
        Text(
            _say(
                "summary-hints",
                plain,
                pointing=h["pointing"],
                teaching=h["teaching"],
                bottom=h["bottom-out"],
            )
        )
    )
    if s.given:
        out.append(Text(_say("summary-given", plain, given=s.given)))
    if s.by_hints:
        out.append(Text(_say("summary-by-hints", plain)))
    if s.answer:
        answer = ascii_text(s.answer) if plain else s.answer
        out.append(Text(_say("summary-answer", plain, answer=answer)))
    else:
        out.append(Text(_say("summary-no-answer", plain)))
    score, answer_score, cost = (fmt(v, style) for v in (s.score, s.answer_score, s.cost))
    out.append(
        Text(_say("summary-score", plain, score=score, answer_score=answer_score, cost=cost))
    )
    if s.full_marks:
        out.append(Text(_say("summary-full", plain), style="" if plain else "bold green"))
    return out
