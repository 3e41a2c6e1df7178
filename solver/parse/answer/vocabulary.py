"""The words an answer may use: labels (``t =``, ``R =``, ``x =``), words that label the value
after them (``enters``), words with a meaning (``front``, ``tangent``, ``misses``), words that
start a reason (``since``), and filler that carries nothing (``the ray … at``); and
:func:`claims`, the one reader of what a run of them claims, negation and all."""

from __future__ import annotations

import re

#: the names of the t at which the line enters a box, and leaves it (t_in, t_out …): the one
#: place both readers take them from
T_ENTRY = frozenset({"t_in", "t_enter", "t_entry", "t_entering"})
T_EXIT = frozenset({"t_out", "t_exit", "t_leave", "t_leaving"})
#: label names that may stand before '=' or ':' (lower-cased), and the part each names.
LABELS = {
    "t": "t",
    "p": "point",
    "q": "point",
    "r": "reflected",
    "n": "normal",
    "l": "light",
    "v": "incoming",
    "x": "x",
    "y": "y",
    "z": "z",
    "point": "point",
    "entry": "entry",
    "exit": "exit",
    "first": "first",
    "normal": "normal",
    "reflected": "reflected",
    "direction": "reflected",
    # the t at which the line enters a box and leaves it, as the working reader names them
    **dict.fromkeys(T_ENTRY, "entry"),
    **dict.fromkeys(T_EXIT, "exit"),
}
T_INDEX = re.compile(r"(t|p|q|n|r)_?\d\Z")
#: labels of one coordinate (``x = 5/3, y = 0, z = -4/3`` is a point)
COORDINATES = ("x", "y", "z")
#: labels a vector may carry (a bare ``P = 5/3, 0, -4/3`` is a point with that label)
VECTOR_LABELS = (None, "point", "first", "entry", "exit", "reflected", "normal", "light")

#: words that label the value after them.
LABEL_WORDS = {
    "entry": {"enters", "enter", "entry", "entering", "in", "into", "entrance"},
    "exit": {"leaves", "leave", "exits", "exit", "leaving", "out", "leaves at"},
    "first": {"first", "nearest", "nearer", "closest"},
    "normal": {"normal"},
    "reflected": {"reflected"},
}
#: label words that label only the value after them (``(5/3, 0, -4/3) in front`` is no entry)
AHEAD_ONLY = {"in", "into", "out"}
#: words after 'in' that make it no entry: 'in the direction (…)', 'starts in the sphere and
#: meets it at (…)' (the notes' 'the reflected ray is in the direction …')
NOT_AN_ENTRY = {"direction", "directions", "and", "but", "so", "then", "meets", "meet", "hits"}
NOT_AN_ENTRY |= {"hit", "touches", "leaves", "exits", "is", "lies", "along", "of"}
#: words after a label word that say it labels the value before them: '(…) first, then (…)'
THEN = {"then", "and", "second", "next", "later", "afterwards", "after"}
#: words after a value that say it is not the first: '(…) first (…) second'
LATER = {"second", "later", "next"}
#: words that negate the claim after them (``not``, ``never``), and the words of a miss
NEGATORS = {"no", "not", "doesnt", "dont", "never", "none", "nothing", "cannot", "cant", "isnt"}
MISSES = {"miss", "misses", "missed"}
#: every word that says no (the working checker reads claims with it)
NEGATIVE = NEGATORS | MISSES
MEANINGS = {
    "miss": MISSES,
    "front": {"front"},
    "behind": {"behind", "back", "rear", "backside", "underneath"},
    "touch": {"tangent", "touch", "touches", "touching", "tangential", "grazes", "edge"},
    "cross": {"crosses", "cross", "crossing", "pierces", "cuts", "twice", "passes"},
    "contained": {"contained", "lies", "within", "every", "everywhere", "whole", "entirely"}
    | {"infinitely", "infinite"},  # 'every point of the ray is on the plane'
    "parallel": {"parallel"},
    # the weakest claim: it meets the shape somewhere (dropped beside any other claim or point)
    "meet": {"meets", "meet", "met", "hits", "hit", "intersects", "intersect", "intersection"}
    | {"intersections", "reaches", "roots", "root"},  # 'no real roots': no point of meeting
}
#: the words of the side a plane (or a triangle) is hit from, as an answer's pieces hold them
SIDES = ("front", "behind")
#: what a claim means when it is negated (``does not miss``: it meets; ``does not hit the
#: front``: from behind); None where the negation leaves it open (``not tangent``: it may miss
#: or cross), and a word's own entry before its meaning's
NEGATED = {
    "miss": "meet",
    "meet": "miss",
    "front": "behind",
    "behind": "front",
    "cross": "miss",
    "touch": "miss",
    "parallel": "meet",
    "contained": None,
}
NEGATED_WORDS = {"tangent": None, "tangential": None, "grazes": None, "edge": None}
#: ``does not just touch``: it goes through
ONLY = {"just", "only"}
#: the claim of a negation that leaves it open (``not tangent``): nothing to mark
UNSAID = "unsaid"
#: words that name the part of a shape a point is on (``side``, ``cap``); a run of words with
#: another meaning keeps that one (``the front side`` is the front)
PARTS = {
    "side": {"side", "curved", "lateral"},
    "base": {"base", "bottom"},
    "top": {"top"},
    "cap": {"cap", "caps", "end", "disc", "disk"},
}
_FILLER = """a an the at it its ray line hits hit meets meet and intersects intersect intersection
    intersections point points is are of on plane sphere box from then with side face to where
    reflected reflection direction so does do just only one two both there roots root when answer
    mirror vector surface second again by comes coming goes passes through all hence t p r n l v q
    x y z unit or therefore thus which this that these must will would be been can could just
    firsts outside inside positive negative π ω answer solution hence we find found gives
    next later afterwards after start starts started starting begins real discriminant beam
    travels travel travelling traveling along light complex imaginary lie lies outward outwards
    pointing corner vertex vertices many"""
FILLER = set(_FILLER.split())
#: words that start a reason, which runs to the next top-level ',' or ';' and is not marked
REASONS = re.compile(r"(?i)(?<![\w])(since|because|as|given|due to|which is|∵)(?![\w])")
#: what says a point of the answer is not on the shape (the notes list the planes' points too:
#: "(5, 11, −3) outside the box", "(2, 2, 0) which is outside the triangle"), or denies it is
#: on it ("(2.5, 2.5, 2) which is not on the sphere", "… does not lie on the plane")
OUTSIDE = re.compile(
    r"(?i)\b(?:outside\s+(?:of\s+)?|(?:(?:is|are)\s*n[o']?t|not|never)\s+(?:on|in|a point of)\s+|"
    r"(?:does|do)\s*n[o']?t\s+(?:lie|sit)\s+(?:on|in)\s+)"
    r"(?:the\s+)?(?:box|cube|cuboid|triangle|sphere|ball|cylinder|plane|mirror|surface|shape)\b"
)
#: what may stand between a point and the words saying it is outside: "(…) which is outside",
#: "(…), when t = 7, which is outside" (the notes' own way: that t is the outside point's too)
OUTSIDE_LEAD = re.compile(
    r"(?i)[\s,]*(?:(?:when|at|for)\s+t\s*=\s*[^,;()]+,)?[\s,]*(?:(?:which|that|it)\s+)?"
    r"(?:is|lies|are)?\s*"
)
#: a word after a reason that starts the verdict again: 'n·v > 0 so behind'
CONCLUSION = re.compile(r"(?i)(?<![\w])(so|hence|therefore|thus|meaning|∴|⇒|=>)(?![\w])")
#: a segment that is working, not an answer: an inequality or a dot product such as n·v
DOT = re.compile(r"(?<![\w])[nvlNVL]\s*[·⋅.*]\s*[nvlNVL](?![\w])")
WORKING = re.compile(r"[<>≤≥]|" + DOT.pattern)
WORDS = (
    set(FILLER)
    | NEGATIVE
    | set().union(*MEANINGS.values())
    | set().union(*PARTS.values())
    | set().union(*LABEL_WORDS.values())
    | set(LABELS)
)
#: the ways of writing plus-or-minus, each with its plus and minus spelling (same length)
PLUS_MINUS = (("±", "+", "-"), ("∓", "-", "+"), ("+/-", "+  ", "-  "), ("+-", "+ ", "- "))

#: each word's claim (the meanings above, word by word)
_CLAIM = {w: m for m, ws in reversed(MEANINGS.items()) for w in ws}


def claims(words: list[str]) -> list[str | None]:
    """The claims a run of (lower-cased) words makes, negation applied: the one place that
    reads it. A negator (``not``, ``never``, ``no``) negates the claims after it, up to the next
    negator: the strong ones where there are any (``does not hit the front``: behind), else the
    meet (``does not meet``, ``no intersection``: a miss; ``does not miss``: it meets). With
    no claim after it, it negates the one before (``hits nothing``), and with none at all it is
    a miss (``none``). A claim negated into nothing definite (``not tangent``) is None."""
    said = {k: _CLAIM[w] for k, w in enumerate(words) if w in _CLAIM}
    negators = [k for k, w in enumerate(words) if w in NEGATORS]
    if not said:
        return ["miss"] if negators else []
    flipped: set[int] = set()
    for i, k in enumerate(negators):
        end = negators[i + 1] if i + 1 < len(negators) else len(words)
        scope = [j for j in said if k < j < end]
        targets = [j for j in scope if said[j] != "meet"] or scope
        flipped ^= set(targets or [j for j in said if j < k][-1:])
    out: list[str | None] = []
    for j, claim in said.items():
        if j in flipped:
            claim = NEGATED_WORDS.get(words[j], NEGATED[claim])
            if said[j] == "touch" and ONLY & set(words):
                claim = "cross"  # 'does not just touch it': it goes through
        out.append(claim)
    return out
