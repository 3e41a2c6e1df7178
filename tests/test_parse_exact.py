"""The reader's exact arithmetic (solver/parse/exact.py) gives, value for value and node for node,
what the grammar built with sympy's arithmetic before it (issue 24).

The oracle below is that earlier arithmetic, operation for operation (sympy's ``+ - * / **``,
then a constant expanded, with the same degree and size bounds): each random expression is
written as text, read by the parser, and its value compared with the oracle's by ``srepr`` (the
same tree, so everything printed from it is the same), its bounds and its coefficients too.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction
from math import comb

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.errors import LimitError, ParseError, RaysolveError
from solver.limits import check_expression
from solver.parse import Parser, parse_expression, parse_number
from solver.parse.coeffs import coefficients, of_term
from solver.parse.cursor import SYMBOLS
from solver.parse.tokens import tokenize
from solver.parse.values import Term

GENS = (SYMBOLS["x"], SYMBOLS["y"], SYMBOLS["z"])
SOME = settings(max_examples=300, deadline=None)


# ----- the oracle: the grammar's arithmetic as it was, in sympy ---------------------------------


@dataclass(frozen=True)
class Old:
    expr: sp.Expr
    degree: int = 0
    size: int = 1


def _checked(expr: sp.Expr, degree: int, size: int) -> Old:
    if not expr.is_Atom and not expr.is_Add and (degree == 0 or not expr.free_symbols):
        expr = sp.expand(expr)
        size = len(expr.args) if expr.is_Add else 1
    return Old(expr, degree, size)


def old_add(a: Old, b: Old, sign: int) -> Old:
    expr = a.expr + b.expr if sign > 0 else a.expr - b.expr
    size = a.size + b.size
    if a.degree == b.degree == 0 or not expr.free_symbols:
        size = len(expr.args) if expr.is_Add else 1
    return _checked(expr, max(a.degree, b.degree), size)


def old_mul(a: Old, b: Old) -> Old:
    return _checked(a.expr * b.expr, a.degree + b.degree, a.size * b.size)


def old_div(a: Old, b: Old) -> Old:
    return _checked(a.expr / b.expr, a.degree, a.size)


def old_pow(a: Old, n: int) -> Old:
    size = comb(a.size + n - 1, n) if a.size > 1 else 1
    return _checked(a.expr**n, a.degree * n, size)


def old_zero(expr: sp.Expr) -> bool:
    if expr.is_Rational:
        return expr == 0
    if expr.is_zero is not None:
        return bool(expr.is_zero)
    return sp.expand(sp.radsimp(expr)) == 0


# ----- random expressions: (text, oracle value) --------------------------------------------------


def _number(draw: st.DrawFn) -> tuple[str, Old]:
    form = draw(st.sampled_from(["int", "decimal", "dot", "exponent", "fraction", "root"]))
    if form == "int":
        n = draw(st.integers(0, 10**6))
        return str(n), Old(sp.Integer(n))
    if form in ("decimal", "dot"):
        whole, frac = draw(st.integers(0, 999)), draw(st.integers(0, 9999))
        places = draw(st.integers(1, 4))
        digits = str(frac).rjust(places, "0")[-places:]
        point = "." if form == "decimal" else "·"
        return f"{whole}{point}{digits}", Old(sp.Rational(int(f"{whole}{digits}"), 10**places))
    if form == "exponent":
        m, e = draw(st.integers(1, 999)), draw(st.integers(-6, 6))
        return f"{m}e{e}", Old(sp.Rational(m) * sp.Rational(10) ** e)
    if form == "fraction":
        p, q = draw(st.integers(0, 99)), draw(st.integers(1, 99))
        return f"({p}/{q})", old_div(Old(sp.Integer(p)), Old(sp.Integer(q)))
    p, q = draw(st.integers(0, 300)), draw(st.integers(1, 12))
    if q == 1:
        return f"√{p}", Old(sp.sqrt(sp.Integer(p)))
    return f"√({p}/{q})", Old(sp.sqrt(sp.Rational(p, q)))


@st.composite
def expressions(draw: st.DrawFn, depth: int = 3, variables: bool = True) -> tuple[str, Old]:
    leaf = depth == 0 or draw(st.integers(0, 3)) == 0
    if leaf:
        if variables and draw(st.booleans()):
            name = draw(st.sampled_from("xyzt"))
            return name, Old(SYMBOLS[name], 1)
        return _number(draw)
    op = draw(st.sampled_from(["+", "-", "*", "juxt", "/", "^", "neg"]))
    a_text, a = draw(expressions(depth - 1, variables))
    if op == "neg":
        return f"-({a_text})", Old(-a.expr, a.degree, a.size)
    if op == "^":
        n = draw(st.integers(0, 3))
        if a.degree * n > 4:
            n = 1
        return f"({a_text})^{n}", old_pow(a, n)
    if op == "/":
        b_text, b = draw(expressions(depth - 1, variables=False))
        if old_zero(b.expr):
            b_text, b = "3", Old(sp.Integer(3))
        return f"({a_text})/({b_text})", old_div(a, b)
    b_text, b = draw(expressions(depth - 1, variables))
    if op in ("*", "juxt"):
        if a.degree + b.degree > 4:
            return f"({a_text}) + ({b_text})", old_add(a, b, 1)
        joined = f"({a_text})*({b_text})" if op == "*" else f"({a_text})({b_text})"
        return joined, old_mul(a, b)
    return f"({a_text}) {op} ({b_text})", old_add(a, b, 1 if op == "+" else -1)


def refused_as_typed(text: str) -> bool:
    """Whether the input's own limits (how many roots, how many digits) refuse it, before any
    arithmetic: the oracle does only the arithmetic."""
    try:
        check_expression(tokenize(text))
    except LimitError:
        return True
    return False


def read(text: str) -> Term:
    p = Parser(text)
    value = p.expression()
    p.expect_end()
    assert isinstance(value, Term)
    return value


def same(term: Term, old: Old) -> None:
    assert sp.srepr(term.expr) == sp.srepr(old.expr)
    assert (term.degree, term.size) == (old.degree, old.size)


# ----- the tests ---------------------------------------------------------------------------------


@SOME
@given(expressions())
def test_values_are_sympys_own(case: tuple[str, Old]) -> None:
    text, old = case
    try:
        term = read(text)
    except RaysolveError as err:  # a limit of the reader: the oracle's bounds say so too
        limited = old.size > 1000 or old.degree > 4 or "200 digits" in str(err)
        assert limited or refused_as_typed(text), (text, err)
        return
    same(term, old)


@SOME
@given(expressions(depth=4, variables=False))
def test_constants_are_sympys_own(case: tuple[str, Old]) -> None:
    text, old = case
    try:
        term = read(text)
    except RaysolveError as err:
        limited = "200 digits" in str(err) or old.size > 1000
        assert limited or refused_as_typed(text), (text, err)
        return
    same(term, old)
    assert parse_number(text) == old.expr


@SOME
@given(expressions())
def test_coefficients_are_polys(case: tuple[str, Old]) -> None:
    """The coefficients read off the polynomial are what the tree walk (or Poly) reads off the
    tree: the same keys and the same sympy values, node for node."""
    text, old = case
    try:
        term = read(text)
    except RaysolveError:
        return
    if SYMBOLS["t"] in old.expr.free_symbols:
        return  # not a polynomial in x, y, z alone: both readings leave it to Poly
    got, want = of_term(term, GENS), coefficients(old.expr, GENS)
    assert {k: sp.srepr(v) for k, v in got.items()} == {k: sp.srepr(v) for k, v in want.items()}


@pytest.mark.parametrize(
    "text",
    [
        "16·5",
        "0.5",
        ".5",
        "2.5e-3",
        "1E+2",
        "007",
        "1/√6",
        "√8",
        "√(1/6)",
        "√(8/9)",
        "2√3 + √12",
        "√6·√10",
        "√2·√2",
        "(1 + √2)^2",
        "(1 + √2)(1 - √2)",
        "0(1 + √2)",
        "(1 + √3)/√2",
        "1/(1 + √2)",
        "(1 + √2)/(1 + √2)",
        "√1000000000001",
        "√1000000007·√1000000009",
        "3/√2 - √2",
    ],
)
def test_number_forms(text: str) -> None:
    """Typed numbers, surds and their arithmetic: the value and its tree as sympy gives them."""
    got = parse_number(text) if "," not in text else None
    if got is None:
        return
    assert sp.srepr(got) == sp.srepr(_old_number(text))


def _old_number(text: str) -> sp.Expr:
    """The same numbers built with sympy's operations directly (the old arithmetic)."""
    r2, r3, r6 = sp.sqrt(2), sp.sqrt(3), sp.sqrt(6)
    e = sp.expand
    table = {
        "16·5": sp.Rational(33, 2),
        "0.5": sp.Rational(1, 2),
        ".5": sp.Rational(1, 2),
        "2.5e-3": sp.Rational(1, 400),
        "1E+2": sp.Integer(100),
        "007": sp.Integer(7),
        "1/√6": 1 / r6,
        "√8": sp.sqrt(8),
        "√(1/6)": sp.sqrt(sp.Rational(1, 6)),
        "√(8/9)": sp.sqrt(sp.Rational(8, 9)),
        "2√3 + √12": 2 * r3 + sp.sqrt(12),
        "√6·√10": e(r6 * sp.sqrt(10)),
        "√2·√2": r2 * r2,
        "(1 + √2)^2": e((1 + r2) ** 2),
        "(1 + √2)(1 - √2)": e((1 + r2) * (1 - r2)),
        "0(1 + √2)": 0 * (1 + r2),
        "(1 + √3)/√2": e((1 + r3) / r2),
        "1/(1 + √2)": e(1 / (1 + r2)),
        "(1 + √2)/(1 + √2)": (1 + r2) / (1 + r2),
        "√1000000000001": sp.sqrt(sp.Integer(10**12 + 1)),
        "√1000000007·√1000000009": e(sp.sqrt(1000000007) * sp.sqrt(1000000009)),
        "3/√2 - √2": e(3 / r2) - r2,
    }
    return table[text]


@pytest.mark.parametrize(
    ("text", "old"),
    [
        ("2(x + 1)", lambda x: 2 * (x + 1)),
        ("√2(x + 1)", lambda x: sp.sqrt(2) * (x + 1)),
        ("(x + 1)/√2", lambda x: (x + 1) / sp.sqrt(2)),
        ("(x - 1)^2 + x", lambda x: (x - 1) ** 2 + x),
        ("x(x + 1) - x^2", lambda x: x * (x + 1) - x**2),
        ("(x + 1)^2 - (x + 1)^2", lambda x: (x + 1) ** 2 - (x + 1) ** 2),
        ("√2 x + x", lambda x: sp.sqrt(2) * x + x),
        ("(1 + √2)x", lambda x: (1 + sp.sqrt(2)) * x),
        ("x/(1 + √2)", lambda x: x / (1 + sp.sqrt(2))),
        ("-(x - 3)", lambda x: -(x - 3)),
        ("(2x)^3", lambda x: (2 * x) ** 3),
        ("x - x", lambda x: x - x),
    ],
)
def test_unexpanded_forms_are_kept(text: str, old: object) -> None:
    """Where sympy leaves a product or power of a sum unexpanded, the value is sympy's own."""
    x = SYMBOLS["x"]
    assert sp.srepr(parse_expression(text)) == sp.srepr(old(x))  # type: ignore[operator]


def test_a_zero_divisor_is_still_refused() -> None:
    with pytest.raises(ParseError, match="division by zero"):
        parse_number("1/(√2 - √2)")


def test_fractions_in_the_tokens() -> None:
    """Each number token carries its exact Fraction beside its sympy Rational, equal."""
    p = Parser("2.5e-3 + 16·5 - 7")
    nums = [t for t in p.tokens if t.kind == "num"]
    assert [t.exact for t in nums] == [Fraction(1, 400), Fraction(33, 2), Fraction(7)]
    assert [t.value for t in nums] == [sp.Rational(1, 400), sp.Rational(33, 2), sp.Integer(7)]


# ----- hostile numbers on the exact path ---------------------------------------------------------

BIG = "1" + "0" * 39  # 40 digits, the most a number may have
HOSTILE = [
    ("9^4^4", "the exponent 256 (column 2) is too large: raysolve allows powers up to 4"),
    ("2^99999999", "the exponent 99999999 (column 2) is too large"),
    ("1e99999", "the exponent in 1e99999 is too large: raysolve allows at most e±40"),
    ("7" * 10_000, "the input is 10000 characters long; raysolve reads at most 1000"),
    ("1" * 41, "has 41 digits; raysolve allows at most 40"),
    ("(" * 31 + "1" + ")" * 31, "brackets are nested more than 30 deep"),
    (f"({BIG}+√2)^4 · ({BIG}+√3)^4", "more than 200 digits"),
    ("(2e40)^4 (3e40)^4", "more than 200 digits"),
    ("√2 √3 √5 √7 √11 √13 √17", "more than 6 different square roots"),
    ("(x + 1)^4 (y + 1)", "degree 5 in the variables: raysolve allows at most degree 4"),
    ("√(√2)", "a surd inside a surd"),
    ("√(-3)", "is not a real number"),
    ("(1 + √2)^(1/2)", "the exponent 1/2 is a fraction"),
]


@pytest.mark.parametrize(("text", "message"), HOSTILE, ids=[m[:30] for _, m in HOSTILE])
def test_hostile_numbers_fail_with_one_line_quickly(text: str, message: str) -> None:
    start = time.process_time()
    with pytest.raises(RaysolveError) as info:
        parse_expression(text)
    assert time.process_time() - start < 1.0
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_a_root_too_big_to_split_is_left_to_sympy() -> None:
    """A radicand past 2**30 is not split by the reader's own table: sympy's √ gives the form."""
    n = 10**30 + 57
    assert sp.srepr(parse_number(f"√{n} · √{n + 2}")) == sp.srepr(
        sp.expand(sp.sqrt(n) * sp.sqrt(n + 2))
    )


def test_the_command_line_refuses_a_hostile_number_in_one_line() -> None:
    from hostile_support import assert_own_error, invoke

    result = invoke(["plane", "--ray", "(0, 0, 0) + t(1, 1, 1)", "--plane", "x = 9^4^4"])
    assert_own_error(result, "too large")
    assert result.stderr.count("raysolve: error:") == 1


def test_a_variable_that_cancels_in_a_deferred_value_is_asked_of_sympy() -> None:
    """(x + t)² − ((x + t)² + x) is −x: its operands had t, its value has not, as sympy says."""
    from solver.parse import parse_plane

    assert parse_plane("(x + t)^2 - ((x + t)^2 + x) = 1") == parse_plane("-x = 1")
    with pytest.raises(ParseError, match="an equation with t in it is not a plane"):
        parse_plane("(x + t)^2 - ((x + t)^2 + x) + t = 1")
