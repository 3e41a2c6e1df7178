"""The working's final answer as ``raysolve check`` reads it: when its last lines hold only
answer claims (points, t values, labels, a side, "no intersection"), their own text, read by
the answer reader — so a working ending ``(−2, 1, 0) first, then (−1, 2, 0)`` is marked as
``raysolve check ID '(−2, 1, 0) first, then (−1, 2, 0)'`` is, by construction."""

from __future__ import annotations

from ...parse.answer.grammar import Answer, parse_answer

#: the pieces that make a line an answer's claim (a side or a word alone leans on the lines
#: before it: "behind", "so it meets the cylinder at")
_CLAIMS = ("point", "number")


def answer_lines(texts: list[str], how: str) -> Answer | None:
    """The answer the last of the lines ``texts`` gives, read by the answer reader; None when
    it is maths the reader cannot read, or holds no point or t of its own (then the working's
    own claims are its answer). One line: a line of maths above it is no claim."""
    return _read(texts[-1], how) if texts else None


def _read(text: str, how: str) -> Answer | None:
    if "\\\\" in text:  # rows of LaTeX (an aligned block): steps, each judged as a line's
        return None
    try:
        answer = parse_answer(text, how)
    except (ValueError, TypeError):  # ParseError: maths, or words the answer reader has not
        return None
    if not any(p.kind in _CLAIMS for p in answer.pieces):
        return None
    if any(p.kind == "number" and p.label is None for p in answer.pieces):
        return None  # a bare number: maths read as numbers ("3t = 2"), not a t given
    points = [p for p in answer.pieces if p.kind == "point"]
    if points and all(p.label == "outside" for p in points):
        return None  # a point said to be off the shape: a step, not the answer
    return answer
