"""Where a question pasted with its worked solution stops being the question.

The notes print each example with its working after it ('*Solution:* The ray hits …', 'we
determine the value of t where …', 'P(1) = (8, 0·5, −0·5) which is outside the box'), and
students paste both. :func:`worked` finds the first place the text starts working or stating
results — the notes' own solution labels, the sentences that open their working, and sentences
that state a result (a value of t, a point P(1) = …, 'the ray hits … at (…)', an equation in t
alone, a norm ‖v‖, 'the answer is') — and returns the question before it and the working from
it. The reader reads only the question and says that the rest was not read; nothing here reads
the maths.
"""

from __future__ import annotations

import re

from .scan import Piece, scan

#: the notes' labels: 'Solution:', 'Solutions:', 'Answer:' (cut at the label)
_LABEL = re.compile(r"\b(?:worked )?(?:solutions?|answers?|working)\s*:", re.IGNORECASE)
#: a label that starts a sentence with a full stop or a dash after it, or none ('Solution. The
#: ray …', 'Soln - …', '**Solution** The ray …' once its bold is gone); a bare 'Answer' is not
#: one ('Answer the following'), and 'Give your answer.' does not start a sentence
_OPENING_LABEL = re.compile(
    r"(?:^|(?<=[.?!] ))(?:(?:worked |model )?(?:solutions?|answers?|working)|soln|sol|ans)"
    r"\s*(?:[.:]|[-—–…](?= ))"
    r"|(?:^|(?<=[.?!] ))(?:worked solutions?|model answers?|solutions?|soln)(?= [A-Za-z(])",
    re.IGNORECASE,
)
#: phrases that open the notes' working (cut at the phrase)
_OPENS = re.compile(
    r"\bnow,? to (?:calculate|find|determine|work out)\b"
    r"|\bwe (?:determine|find|solve|substitute|obtain)\b"
    r"|\bto (?:determine|find|see) (?:if|whether|where) it\b"
    r"|\bto (?:find|determine|calculate)\b[^.?!]{0,80}?\bfirst (?:notice|note)\b"
    r"|\bthe (?:parametric )?equations? (?:for|of) the (?:ray|line|beam(?: of light)?)"
    r" (?:is|are)\b"
    r"|\b(?:solving|substituting|rearranging|expanding)\b"
    r"|\b(?:the|my|our) answer (?:is|should be|will be|was)\b",
    re.IGNORECASE,
)
#: 'The normal vector to the surface at the point (5, 0, 0) is given as': the notes' answer
#: follows ('n = (5, 0, 0)'); not 'the plane's normal is given as (0, 0, −1)', which is data
_GIVEN_AS = re.compile(r"\bat the point \([^()]*\) is given as\b", re.IGNORECASE)
#: sentences that state a result (cut at the start of the sentence)
_STATES = re.compile(
    r"(?<![\w])P\s*\(\s*-?[\d.·/]+\s*\)\s*="  # P(1) = (8, 0·5, −0·5)
    r"|‖\s*\w₀?\s*‖"  # ‖v‖² = 2, ‖P₀‖² = 9
    r"|\b(?:the (?:ray|line|beam)|it)(?: first| then| also)?"
    r" (?:hits|meets|intersects|enters|leaves|touches|exits)\b[^.?!]*?\bat (?:the point )?\("
    r"|\b(?:the (?:ray|line|beam)(?: [^.?!]*?)?|it)(?: first| then| also)?"  # '… at t = 2'
    r" (?:hits|meets|intersects|enters|leaves|touches|exits)\b[^.?!]*?\bat t ?= ?-?[\d.·/]",
    re.IGNORECASE,
)
#: the words before 't = 3' that make it a restriction asked for, not a result ('when t = 3')
_RESTRICTS = re.compile(r"\b(?:for|when|at|with|if|where|until|after|before|while)\s*$", re.I)
_SENTENCE_END = re.compile(r"(?<!\bi\.e)(?<!\be\.g)[.?!]\s")
_AXIS = re.compile(r"[xyzXYZ]")
_EQUALS = re.compile(r"(?<![<>!=])=(?!=)")


def worked(text: str) -> tuple[str, str]:
    """``text`` cut where its worked solution starts: (the question, the working), or
    (``text``, '') when nothing in it is working."""
    pieces = scan(text)
    cuts = [m.start() for m in _LABEL.finditer(text)]
    cuts += [m.start() for m in _OPENING_LABEL.finditer(text)]
    cuts += [m.start() for m in _OPENS.finditer(text)]
    cuts += [m.end() for m in _GIVEN_AS.finditer(text)]
    cuts += [_sentence(text, m.start(), pieces) for m in _STATES.finditer(text)]
    cuts += [_sentence(text, p.start, pieces) for p in pieces if _in_t(text, p)]
    cut = min(cuts, default=len(text))
    question, working = text[:cut].rstrip(" ,;:-"), text[cut:].strip()
    if not working or not question:
        return text, ""
    return question, working


def _in_t(text: str, piece: Piece) -> bool:
    """Whether a piece of maths is an equation in t alone ('3t = 2', '2t² − 6t + 4 = 0',
    't = 1'), a step of the working — but not 't = 3' asked for ('when t = 3')."""
    maths = piece.text
    if not _EQUALS.search(maths) or not re.search(r"(?<![A-Za-z])t(?![A-Za-z])", maths):
        return False
    if _AXIS.search(maths) or re.search(r"\([^()]*,[^()]*\)", maths) or piece.label:
        return False
    alone = re.fullmatch(r"t\s*=\s*-?[\d.·/]+", maths.strip())
    return not (alone and _RESTRICTS.search(text[: piece.start]))


def _sentence(text: str, at: int, pieces: list[Piece]) -> int:
    """Where the sentence holding ``at`` starts, but not before the end of the maths before it
    (a displayed equation has no full stop before the next line)."""
    start = max((m.end() for m in _SENTENCE_END.finditer(text, 0, at)), default=0)
    before = [p.end for p in pieces if p.end <= at]
    return max(start, max(before, default=0))
