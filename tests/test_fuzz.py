"""Grammar-aware fuzzing: near-valid inputs either parse or raise raysolve's own error, quickly.

Valid rays, planes, boxes, spheres, vectors and answers are generated from the grammar, then
mutated the way hands and copy-paste do: a token dropped or doubled, brackets swapped, a huge
number or exponent put in, a look-alike or invisible character, a comma for a point. Whatever
comes out must parse or raise a :class:`~solver.errors.RaysolveError` (never another exception),
within the deadline, with no traceback on the command line.
"""

from __future__ import annotations

import re
import time

from hostile_cases import run_case
from hostile_support import invoke
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver.errors import RaysolveError

SETTINGS = settings(
    max_examples=400,
    deadline=2000,  # ms per example
    suppress_health_check=[HealthCheck.too_slow],
    derandomize=True,
)

# ----- valid inputs from the grammar --------------------------------------------------------------

_small = st.integers(-9, 9)
_number = st.one_of(
    _small.map(str),
    st.tuples(_small, st.integers(1, 9)).map(lambda p: f"{p[0]}/{p[1]}"),
    st.tuples(st.integers(0, 9), st.integers(0, 99)).map(lambda p: f"{p[0]}.{p[1]}"),
    st.tuples(st.integers(0, 9), st.integers(0, 9)).map(lambda p: f"{p[0]}·{p[1]}"),
    st.integers(1, 9).map(lambda n: f"1/√{n}"),
    st.integers(1, 9).map(lambda n: f"sqrt({n})"),
)
_vector = st.tuples(_number, _number, _number).map(lambda v: f"({v[0]}, {v[1]}, {v[2]})")
_ray = st.one_of(
    st.tuples(_vector, _vector).map(lambda r: f"{r[0]} + t{r[1]}"),
    st.tuples(_number, _number, _number).map(lambda c: f"x = {c[0]} + {c[1]}t, y = {c[2]}, z = -t"),
    st.tuples(_vector, _vector).map(lambda r: f"origin {r[0]} direction {r[1]}"),
)
_plane = st.one_of(
    st.tuples(st.integers(1, 9), _small, _small, _small).map(
        lambda c: f"{c[0]}x + {c[1]}y - {c[2]}z - {c[3]} = 0"
    ),
    st.tuples(st.sampled_from("xyz"), _number).map(lambda p: f"{p[0]} = {p[1]}"),
    st.tuples(_vector, _vector).map(lambda p: f"point {p[0]} normal {p[1]}"),
)
_box = st.tuples(_small, _small, _small).map(
    lambda c: f"x = {c[0]}, x = {c[0] + 2}, y = {c[1]}, y = {c[1] + 3}, z = {c[2]}, z = {c[2] - 1}"
)
_sphere = st.one_of(
    st.integers(1, 99).map(lambda r2: f"x^2 + y^2 + z^2 = {r2}"),
    st.tuples(_small, _small, st.integers(1, 9)).map(
        lambda c: f"(x - {c[0]})^2 + (y + {c[1]})^2 + z² = {c[2]}"
    ),
    st.tuples(_vector, st.integers(1, 9)).map(lambda c: f"centre {c[0]} radius {c[1]}"),
)
_answer = st.one_of(
    _vector.map(lambda v: f"{v}, behind"),
    _number.map(lambda n: f"t = {n}"),
    st.tuples(_vector, _vector).map(lambda p: f"{p[0]} and {p[1]}"),
    st.sampled_from(["front", "behind", "no intersection", "tangent", "miss"]),
)
VALID = {
    "vector": _vector,
    "number": _number,
    "ray": _ray,
    "plane": _plane,
    "box": _box,
    "sphere": _sphere,
    "answer": _answer,
}

# ----- mutations ------------------------------------------------------------------------------

_TOKEN = re.compile(r"\d+(?:[.·]\d+)?|[A-Za-z_]+|\S")
SWAPS = {"(": "[", ")": "]", "[": ")", "]": "(", "{": ")", ",": ";", ".": ","}
JUNK = [
    "9" * 45,
    "1e999",
    "^9^9^9",
    "**10**10",
    "((((((((((((((((((((((((((((((((",
    "))",
    "х",
    "ο",
    "１",
    "\u200b",
    "\ufeff",
    "\x00",
    "½",
    "∞",
    "nan",
    "__class__",
    "'",
    '"',
    "=",
    ",,",
    "√√",
    "sqrt(sqrt(2))",
    "0,5",
    "t",
    "x2",
    " ",
    "\n",
    "≈",
    "≤",
    "/0",
]


@st.composite
def mutated(draw, kind: str) -> str:
    text = draw(VALID[kind])
    tokens = _TOKEN.findall(text)
    for _ in range(draw(st.integers(1, 3))):
        if not tokens:
            break
        i = draw(st.integers(0, len(tokens) - 1))
        how = draw(st.sampled_from(["drop", "double", "swap", "insert", "replace", "spaces"]))
        if how == "drop":
            del tokens[i]
        elif how == "double":
            tokens.insert(i, tokens[i])
        elif how == "swap":
            tokens[i] = SWAPS.get(tokens[i], tokens[i])
        elif how == "insert":
            tokens.insert(i, draw(st.sampled_from(JUNK)))
        elif how == "replace":
            tokens[i] = draw(st.sampled_from(JUNK))
        else:
            tokens[i] = " ".join(tokens[i])  # spaces inside a number or a name
    return " ".join(tokens)


def _outcome(kind: str, text: str) -> str:
    start = time.perf_counter()
    try:
        run_case(kind, text)
        outcome = "parsed"
    except RaysolveError as err:
        assert str(err), "an error with no message"
        assert "\n" not in str(err), "a message must be one line"
        outcome = "refused"
    assert time.perf_counter() - start < 2.0, text
    return outcome


@SETTINGS
@given(st.data())
def test_valid_inputs_from_the_grammar_parse(data):
    kind = data.draw(st.sampled_from(sorted(VALID)))
    text = data.draw(VALID[kind])
    try:
        run_case(kind, text)
    except RaysolveError as err:  # only geometry may refuse a well-formed input (zero direction…)
        assert type(err).__name__ in ("GeometryError", "InputError"), (text, str(err))


@SETTINGS
@given(st.data())
def test_near_valid_inputs_parse_or_raise_our_own_error(data):
    kind = data.draw(st.sampled_from(sorted(VALID)))
    text = data.draw(mutated(kind))
    _outcome(kind, text)


@settings(max_examples=25, deadline=3000, derandomize=True)
@given(
    st.sampled_from(["ray", "plane", "sphere"]).flatmap(lambda k: st.tuples(st.just(k), mutated(k)))
)
def test_near_valid_inputs_on_the_command_line_never_show_a_traceback(case):
    kind, text = case
    if "\x00" in text:
        text = text.replace("\x00", "")  # a command line cannot hold a NUL
    args = {
        "ray": ["plane", "--ray", text, "--plane", "z = 0"],
        "plane": ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", text],
        "sphere": ["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", text],
    }[kind]
    result = invoke(args)
    assert result.exit_code in (0, 2), (text, result.output)
    assert "Traceback" not in result.output and "internal error" not in result.output, text
    if result.exit_code == 2:
        assert result.stderr.startswith("raysolve: error: "), result.stderr
