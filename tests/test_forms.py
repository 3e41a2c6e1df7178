"""The form policy of docs/forms.md: each rule pinned as exact strings in every style (Unicode,
ASCII, LaTeX, MathML), the page's own examples checked against the printer, and the rules seen
in real commands (terminal, --plain, Markdown, LaTeX, HTML, JSON)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver import parse
from solver.cli.app import app
from solver.core.vector import Vec3
from solver.core.working import Approx, Eq, Implicit, Scaled, Sym, Terms
from solver.printing import decimal, fmt, to_ascii, to_latex, to_sympy_str, to_unicode

DOC = Path(__file__).resolve().parent.parent / "docs" / "forms.md"
runner = CliRunner()
r = sp.Rational
t = sp.Symbol("t")


def styles(value) -> tuple[str, str, str, str]:
    return tuple(fmt(value, s) for s in ("unicode", "ascii", "latex", "mathml"))


def run(*args: str) -> str:
    result = runner.invoke(app, list(args))
    assert result.exit_code == 0, result.output
    return result.output


def lines(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines()]


# The page's examples, as every style prints them


def _doc_examples() -> list[tuple[str, str, str, str]]:
    text = DOC.read_text(encoding="utf-8").split("## Examples, as every style prints them")[1]
    rows = []
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0].startswith("`"):
            rows.append((cells[0].strip("`"), cells[1], cells[2].strip("`"), cells[3].strip("`")))
    return rows


def _typed(text: str):
    if text.startswith("("):
        return parse.parse_vector(text)
    if "t" in text.replace("sqrt", ""):
        return parse.parse_expression(text, variables=("t",))
    return parse.parse_number(text)


def test_the_page_has_its_examples():
    assert len(_doc_examples()) >= 15


@pytest.mark.parametrize("typed, uni, asc, tex", _doc_examples())
def test_every_example_of_the_page_is_what_the_printer_prints(typed, uni, asc, tex):
    value = _typed(typed)
    assert (to_unicode(value), to_ascii(value), to_latex(value)) == (uni, asc, tex)


# Rule 3: a number with surds is one fraction, its rational part first


@pytest.mark.parametrize(
    "value, expected",
    [
        (
            r(3, 2) - sp.sqrt(5) / 2,
            (
                "(3 − √5)/2",
                "(3 - sqrt(5))/2",
                r"\frac{3 - \sqrt{5}}{2}",
                "<mfrac><mrow><mn>3</mn><mo>−</mo><msqrt><mn>5</mn></msqrt></mrow><mn>2</mn></mfrac>",
            ),
        ),
        (
            -1 - sp.sqrt(7),
            (
                "−1 − √7",
                "-1 - sqrt(7)",
                r"-1 - \sqrt{7}",
                "<mrow><mrow><mo>−</mo><mn>1</mn></mrow><mo>−</mo><msqrt><mn>7</mn></msqrt></mrow>",
            ),
        ),
        (
            sp.sqrt(7) - 1,
            (
                "−1 + √7",
                "-1 + sqrt(7)",
                r"-1 + \sqrt{7}",
                "<mrow><mrow><mo>−</mo><mn>1</mn></mrow><mo>+</mo><msqrt><mn>7</mn></msqrt></mrow>",
            ),
        ),
    ],
)
def test_a_number_with_surds_in_every_style(value, expected):
    assert styles(value) == expected


def test_the_surds_of_a_number_go_by_radicand_after_the_rational_part():
    assert to_unicode(sp.sqrt(7) - sp.sqrt(2)) == "−√2 + √7"
    assert to_unicode(sp.sqrt(3) / 3 + sp.sqrt(2) / 2 + r(1, 6)) == "(1 + 3√2 + 2√3)/6"
    assert to_unicode(r(1, 2) + sp.sqrt(6) / 6) == "(3 + √6)/6"


def test_terms_whose_denominators_do_not_nest_stay_apart_each_in_its_own_form():
    assert styles(r(1, 10) + 5 / sp.sqrt(41))[:3] == (
        "1/10 + 5/√41",
        "1/10 + 5/sqrt(41)",
        r"\frac{1}{10} + \frac{5}{\sqrt{41}}",
    )
    assert to_unicode(sp.sqrt(2) / 2 + sp.sqrt(3) / 3) == "1/√2 + 1/√3"
    assert to_sympy_str(r(3, 2) - sp.sqrt(5) / 2) == "3/2 - sqrt(5)/2"  # JSON: sympy syntax


def test_a_number_with_surds_stays_one_term_in_a_line_of_working():
    line = Terms((4 * t**2, r(3, 2) - sp.sqrt(5) / 2, -5))
    assert styles(line)[:3] == (
        "4t² + (3 − √5)/2 − 5",
        "4*t^2 + (3 - sqrt(5))/2 - 5",
        r"4 t^{2} + \frac{3 - \sqrt{5}}{2} - 5",
    )


# Rule 4: a vector's components share one form


def test_a_vectors_components_share_the_surd_form():
    r_vec = Vec3(-4 * sp.sqrt(14) / 133, -4 * sp.sqrt(14) / 133, 2 * sp.sqrt(14) / 19)
    uni, asc, tex, mml = styles(r_vec)
    assert uni == "(−8/(19√14), −8/(19√14), 28/(19√14))"
    assert asc == "(-8/(19*sqrt(14)), -8/(19*sqrt(14)), 28/(19*sqrt(14)))"
    assert tex == (
        r"\left(-\frac{8}{19\sqrt{14}}, -\frac{8}{19\sqrt{14}}, \frac{28}{19\sqrt{14}}\right)"
    )
    assert mml.count("<msqrt><mn>14</mn></msqrt>") == 3 and "<mn>28</mn>" in mml
    # the same component alone keeps its own form: the rule is about the vector
    assert to_unicode(2 * sp.sqrt(14) / 19) == "2√14/19"


def test_the_vectors_of_one_line_share_the_surd_form():
    r2 = sp.sqrt(2)
    line = Eq(
        (
            Terms((Vec3(-r2 / 5, -2 * r2 / 5, 0), Scaled(-1, Vec3(-1 / r2, 0, -1 / r2)))),
            Vec3(3 * r2 / 10, -2 * r2 / 5, 1 / r2),
        )
    )
    uni, asc, tex, _ = styles(line)
    assert uni == "(−2/(5√2), −4/(5√2), 0) − (−1/√2, 0, −1/√2) = (3/(5√2), −4/(5√2), 1/√2)"
    assert asc.startswith("(-2/(5*sqrt(2)), -4/(5*sqrt(2)), 0) - ")
    assert tex.startswith(r"\left(-\frac{2}{5\sqrt{2}}, -\frac{4}{5\sqrt{2}}, 0\right)")
    assert to_unicode(Vec3(-r2 / 5, -2 * r2 / 5, 0)) == "(−√2/5, −2√2/5, 0)"  # alone: rule 2
    assert to_unicode(Eq((Sym("t"), -2 * r2 / 5))) == "t = −2√2/5"  # scalars keep their form


def test_a_vector_with_no_component_over_a_root_is_left_alone():
    assert to_unicode(Vec3(sp.sqrt(6) / 5, 0, -2 * sp.sqrt(6) / 5)) == "(√6/5, 0, −2√6/5)"
    assert to_unicode(Vec3(r(1, 2), -1 / sp.sqrt(2), r(1, 2))) == "(1/2, −1/√2, 1/2)"
    # another radicand keeps its own form
    assert to_unicode(Vec3(1 / sp.sqrt(6), sp.sqrt(3) / 2, 0)) == "(1/√6, √3/2, 0)"


# Rule 6: brackets where a sign or a product would read two ways


def test_a_number_negated_alone_keeps_its_brackets():
    line = Eq((Sym("y"), Scaled(-1, r(1, 2)), r(-1, 2)))
    assert styles(line)[:3] == (
        "y = −(1/2) = −1/2",
        "y = -(1/2) = -1/2",
        r"y = -\left(\frac{1}{2}\right) = -\frac{1}{2}",
    )
    assert styles(line)[3].startswith(
        "<mrow><mi>y</mi><mo>=</mo><mrow><mo>−</mo><mrow><mo>(</mo><mfrac>"
    )
    assert to_unicode(Scaled(-1, 2)) == "−(2)"
    assert to_unicode(Terms((9, Scaled(-1, r(1, 2))))) == "9 − 1/2"  # in a sum: subtraction
    assert to_unicode(Scaled(-1, t)) == "−t"


def test_a_fraction_before_its_factor_is_bracketed_on_a_line():
    assert styles(Scaled(r(1, 2), r(3, 2))) == (
        "(1/2)(3/2)",
        "(1/2)(3/2)",
        r"\frac{1}{2}\left(\frac{3}{2}\right)",
        "<mrow><mfrac><mn>1</mn><mn>2</mn></mfrac><mrow><mo>(</mo><mfrac><mn>3</mn><mn>2</mn>"
        "</mfrac><mo>)</mo></mrow></mrow>",
    )
    assert styles(Scaled(r(-2, 3), Vec3(1, 0, 0)))[:3] == (
        "−(2/3)(1, 0, 0)",
        "-(2/3)(1, 0, 0)",
        r"-\frac{2}{3}(1, 0, 0)",
    )
    assert styles(Implicit((r(2, 3), t)))[:3] == ("(2/3)t", "(2/3)*t", r"\frac{2}{3}t")
    coef = Scaled(r(3, 2) - sp.sqrt(5) / 2, Vec3(2, 0, 0))
    assert to_unicode(coef) == "((3 − √5)/2)(2, 0, 0)"
    assert to_unicode(Scaled(2, Vec3(1, 0, 0))) == "2(1, 0, 0)"  # a whole number needs none


def test_a_root_is_followed_by_a_dot():
    assert styles(2 * sp.sqrt(2) * t)[:3] == ("2√2·t", "2*sqrt(2)*t", r"2 \sqrt{2} t")
    assert to_unicode(t**2 - 2 * sp.sqrt(2) * t + 1) == "t² − 2√2·t + 1"
    assert to_unicode(sp.sqrt(3) * t) == "√3·t"
    assert to_unicode(sp.sqrt(3) * sp.sqrt(t)) == "√3·√t"
    assert to_unicode(2 * sp.sqrt(t + 1)) == "2√(1 + t)"
    assert to_unicode(3 * t) == "3t"


# Rule 7: decimals a student knows


@pytest.mark.parametrize(
    "value, uni, asc, tex",
    [
        (10**6, "1000000", "1000000", "1000000"),
        (r(999997, 6), "1.667 × 10⁵", "1.667*10^5", r"1.667 \times 10^{5}"),
        (r(999999, 2), "5.0 × 10⁵", "5.0*10^5", r"5.0 \times 10^{5}"),
        (r(1, 10**12), "1.0 × 10⁻¹²", "1.0*10^-12", r"1.0 \times 10^{-12}"),
        (r(-1, 3 * 10**7), "−3.333 × 10⁻⁸", "-3.333*10^-8", r"-3.333 \times 10^{-8}"),
        (r(1, 10**6), "0.000001", "0.000001", "0.000001"),
        (r(2, 3), "0.6667", "0.6667", "0.6667"),
        (r(1666, 1), "1666", "1666", "1666"),
        (r(16661, 10), "1666", "1666", "1666"),
    ],
)
def test_decimals_in_every_text_style(value, uni, asc, tex):
    assert (decimal(value, style="unicode"), decimal(value), decimal(value, style="latex")) == (
        uni,
        asc,
        tex,
    )


def test_approx_in_every_style():
    assert styles(Approx(r(999997, 6))) == (
        "≈ 1.667 × 10⁵",
        "~ 1.667*10^5",
        r"\approx 1.667 \times 10^{5}",
        "<mrow><mo>≈</mo><mrow><mn>1.667</mn><mo>×</mo><msup><mn>10</mn><mn>5</mn></msup>"
        "</mrow></mrow>",
    )
    assert to_unicode(Approx(Vec3(10**6, r(1, 3), 0))) == "≈ (1000000, 0.3333, 0)"


def test_floats_keep_their_digits_and_write_exponents_like_decimals():
    assert styles(sp.Float(3.4e-15))[:3] == ("3.4 × 10⁻¹⁵", "3.4*10^-15", r"3.4 \times 10^{-15}")
    assert styles(sp.Float(0.4082482904638631))[:3] == ("0.4082482904638631",) * 3
    assert to_unicode(sp.Float(-1.0)) == "−1.0"
    assert to_ascii(sp.Float(0.0)) == "0.0"


# The rules in real commands


def test_the_roots_of_one_quadratic_in_one_form_and_in_order():
    args = ["sphere", "--ray", "(-3, 0, 0) + t(2, 0, 0)", "--sphere", "x^2 + y^2 + z^2 = 5"]
    out = lines(run(*args))
    i = out.index("Using the quadratic formula,")
    assert out[i + 1 : i + 4] == [
        "t = (3 ± √5)/2",
        "t = (3 − √5)/2   ≈ 0.382",
        "t = (3 + √5)/2   ≈ 2.618",
    ]
    plain = lines(run(*args, "--plain"))
    i = plain.index("Using the quadratic formula,")
    assert plain[i + 2] == "t = (3 - sqrt(5))/2   ~ 0.382"
    data = json.loads(run(*args, "--json"))
    assert data["roots"][0]["t"] == "3/2 - sqrt(5)/2"  # JSON stays sympy syntax


def test_a_root_and_its_point_share_the_form():
    out = run("sphere", "--ray", "(0, 1, 0) + t(1, 1, 1)", "--sphere", "x^2 + y^2 + z^2 = 3")
    assert "    t = (−1 − √7)/3   ≈ −1.215\n    t = (−1 + √7)/3   ≈ 0.5486" in out
    assert "P((−1 + √7)/3) = (0, 1, 0) + ((−1 + √7)/3)(1, 1, 1)" in out
    assert "((−1 + √7)/3, (2 + √7)/3, (−1 + √7)/3)" in out


def test_the_reflected_vector_in_one_form_in_every_format(tmp_path):
    args = ["reflect", "--ray", "(2, 10, 15) + t(-1, -3, -2)", "--sphere", "x^2 + y^2 + z^2 = 57"]
    out = run(*args)
    assert "= (−8/(19√14), −8/(19√14), 28/(19√14)) − (1/√14, 3/√14, 2/√14)" in out
    assert "(12/√798)(−2/√57, −2/√57, 7/√57)" in out
    md = run(*args, "--format", "md", "--no-diagrams")
    vector = r"\left(-\frac{8}{19\sqrt{14}}, -\frac{8}{19\sqrt{14}}, \frac{28}{19\sqrt{14}}\right)"
    assert vector in md
    html = run(*args, "--format", "html", "--no-diagrams")
    assert "<mn>28</mn><mrow><mn>19</mn><mo>\u2062</mo><msqrt><mn>14</mn></msqrt>" in html


def test_a_negated_substitution_and_a_fraction_times_a_fraction():
    out = run("plane", "--ray", "(1, 0, 0) + t(0.5, -1, 1)", "--plane", "z = 3/2")
    assert "    x = 1 + (1/2)(3/2) = 7/4   ≈ 1.75\n    y = −(3/2) = −3/2   ≈ −1.5\n" in out
    problem = ("plane", "--ray", "(1, 0, 0) + t(0.5, -1, 1)", "--plane", "z = 3/2")
    assert "    y = -(3/2) = -3/2   ~ -1.5\n" in run(*problem, "--plain")
    tex = run(*problem, "--format", "tex")
    assert r"y &= -\left(\frac{3}{2}\right) = -\frac{3}{2}" in tex


def test_a_root_times_t_in_the_sphere_working():
    out = run("sphere", "--ray", "(1, 0, 0) + t(sqrt(2), 0, 0)", "--sphere", "x^2 + y^2 + z^2 = 4")
    assert "    2t² + 2√2·t − 3 = 0\n" in out


def test_dividing_and_multiplying_the_quadratic():
    tiny = run("sphere", "--ray", "(0, 0, 0) + t(0.000001, 0, 0)", "--sphere", "x^2+y^2+z^2=1")
    assert "Multiplying by 1000000000000:\n    t² − 1000000000000 = 0\n" in tiny
    assert "Dividing by 1/" not in tiny
    assert "    ‖v‖² = 1/1000000000000   ≈ 1.0 × 10⁻¹²\n" in tiny
    half = run("sphere", "--ray", "(0, 0, -3) + t(1, 1, 2)", "--sphere", "x^2 + y^2 + z^2 = 16.5")
    assert "Multiplying by 2/3:\n    4t² − 8t − 5 = 0\n" in half
    whole = run("sphere", "--ray", "(2, 10, 15) + t(-1, -3, -2)", "--sphere", "x^2+y^2+z^2=57")
    assert "Dividing by 2:\n    7t² − 62t + 136 = 0\n" in whole


def test_big_numbers_beside_exact_values():
    out = run("plane", "--ray", "(1000000, 0, 0) + t(0, 3, 0)", "--plane", "y = 1")
    assert "P(1/3) = (1000000, 1, 0)\n" in out
    out = run("plane", "--ray", "(1000000, 0, 0) + t(0, 1, 0)", "--plane", "y = 1/3")
    assert "P(1/3) = (1000000, 1/3, 0)   ≈ (1000000, 0.3333, 0)\n" in out
    big = run("plane", "--ray", "(1, 1, 1) + t(1, 2, 3)", "--plane", "x + y + z = 1000000")
    assert "    t = 999997/6   ≈ 1.667 × 10⁵\n" in big
    assert not re.search(r"\de[+-]\d", big)


def test_scene_decimals_use_the_unicode_minus():
    out = run("trace", "two-mirrors")
    assert "≈ (0.7071, −0.7071, 0)" in out and "≈ (0.7071, -0.7071" not in out


def test_the_vectors_of_a_reflection_share_the_form_in_the_terminal():
    out = run("reflect", "--direction", "(1/sqrt(2), 0, 1/sqrt(2))", "--mirror", "x + 2y = -5")
    assert (
        "      = (−2/(5√2), −4/(5√2), 0) − (−1/√2, 0, −1/√2)\n"
        "      = (3/(5√2), −4/(5√2), 1/√2)   ≈ (0.4243, −0.5657, 0.7071)\n"
    ) in out
