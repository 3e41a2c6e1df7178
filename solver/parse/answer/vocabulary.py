"""The words an answer may use: labels (``t =``, ``R =``, ``x =``), words that label the value
after them (``enters``), words with a meaning (``front``, ``tangent``, ``misses``), words that
start a reason (``since``), and filler that carries nothing (``the ray hits … at``)."""

from __future__ import annotations

import re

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
NEGATIVE = {"no", "not", "doesnt", "dont", "never", "none", "miss", "misses", "missed"}
NEGATIVE |= {"nothing", "cannot", "cant", "isnt"}
MEANINGS = {
    "front": {"front"},
    "behind": {"behind", "back", "rear", "backside", "underneath"},
    "touch": {"tangent", "touch", "touches", "touching", "tangential", "grazes", "edge"},
    "cross": {"crosses", "cross", "crossing", "pierces", "cuts", "twice"},
    "contained": {"contained", "lies", "within"},
    "parallel": {"parallel"},
}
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
    firsts outside inside positive negative π ω answer solution hence we find found gives"""
FILLER = set(_FILLER.split())
#: words that start a reason, which runs to the next top-level ',' or ';' and is not marked
REASONS = re.compile(r"(?i)(?<![\w])(since|because|as|given|due to|which is|∵)(?![\w])")
#: what says a point of the answer is not on the box (the notes list the planes' points too)
OUTSIDE = re.compile(r"(?i)\boutside (?:of )?(?:the )?(?:box|cube|cuboid)\b")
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
