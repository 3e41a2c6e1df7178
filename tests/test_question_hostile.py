"""Hostile and arbitrary text as a question: never run, never a crash, never a file written."""

from __future__ import annotations

import contextlib

from hostile_support import assert_own_error, invoke, tripwire
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.errors import RaysolveError
from solver.parse.question import read_question

PAYLOADS = [
    "__import__('os').system('touch PWNED')",
    "().__class__.__bases__[0].__subclasses__()",
    "Symbol('x')",
    "lambda: 0",
    "x.__globals__",
    "$(touch PWNED)",
    "`touch PWNED`",
    "; touch PWNED",
    "exec(\"open('PWNED','w')\")",
]
SPHERE_Q = "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere x² + y² + z² = {}."


def test_payloads_as_the_question_or_inside_it_are_only_text(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with tripwire() as executed:
        for payload in PAYLOADS:
            assert_own_error(invoke(["solve", payload]))
            assert_own_error(invoke(["solve", SPHERE_Q.format(payload)]))
            inside = invoke(["solve", SPHERE_Q.format(5) + " " + payload])
            assert inside.exit_code == 0, inside.output  # the payload is prose around a question
    assert executed == []
    assert list(tmp_path.iterdir()) == []


MATHS = st.sampled_from(
    ["(", ")", ",", "=", "+", "−", "·", " · ", "t", "x", "y²", "z", "√", "2", "0.5", "P = ", "v⃗"]
)
WORDS = st.sampled_from(
    ["ray", "plane", "box", "sphere", "mirror", "normal", "at", "direction", "radius", "centred"]
)
PIECES = st.lists(st.one_of(MATHS, WORDS, st.text(max_size=3)), max_size=40)


@settings(max_examples=300, deadline=None)
@given(PIECES)
def test_any_text_is_read_or_refused_with_raysolves_own_error(parts):
    with contextlib.suppress(RaysolveError):
        read_question(" ".join(parts))


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=200))
def test_any_unicode_is_read_or_refused_with_raysolves_own_error(text):
    with contextlib.suppress(RaysolveError):
        read_question(text)
