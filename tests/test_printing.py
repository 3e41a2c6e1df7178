"""The notes' forms, pinned as exact strings in every style."""

import pytest
import sympy as sp

from solver.core.vector import Vec3
from solver.core.working import (
    Applied,
    Approx,
    Dot,
    Eq,
    Implicit,
    Listing,
    Norm,
    Over,
    PlusMinus,
    Product,
    Range,
    Relation,
    Scaled,
    Squared,
    Sym,
    Terms,
)
from solver.printing import (
    decimal,
    decimal_vec,
    fmt,
    to_ascii,
    to_latex,
    to_mathml,
    to_sympy_str,
    to_unicode,
)

t = sp.Symbol("t")
r = sp.Rational
n, v, L = Sym("n", True), Sym("v", True), Sym("L", True)


def forms(value):
    return to_unicode(value), to_ascii(value), to_latex(value)


# Rationals and surds


@pytest.mark.parametrize(
    "value, uni, asc, tex",
    [
        (r(5, 3), "5/3", "5/3", r"\frac{5}{3}"),
        (r(-4, 3), "−4/3", "-4/3", r"-\frac{4}{3}"),
        (sp.Integer(-3), "−3", "-3", "-3"),
        (0, "0", "0", "0"),
    ],
)
def test_rationals(value, uni, asc, tex):
    assert forms(value) == (uni, asc, tex)


@pytest.mark.parametrize(
    "value, uni, asc, tex",
    [
        (1 / sp.sqrt(6), "1/√6", "1/sqrt(6)", r"\frac{1}{\sqrt{6}}"),
        (sp.sqrt(6) / 3, "2/√6", "2/sqrt(6)", r"\frac{2}{\sqrt{6}}"),
        (-sp.sqrt(2) / 2, "−1/√2", "-1/sqrt(2)", r"-\frac{1}{\sqrt{2}}"),
        (sp.sqrt(3) / 3, "1/√3", "1/sqrt(3)", r"\frac{1}{\sqrt{3}}"),
        (-2 * sp.sqrt(57) / 57, "−2/√57", "-2/sqrt(57)", r"-\frac{2}{\sqrt{57}}"),
        (2 * sp.sqrt(798) / 133, "12/√798", "12/sqrt(798)", r"\frac{12}{\sqrt{798}}"),
        (
            -27 * sp.sqrt(14) / 266,
            "−27/(19√14)",
            "-27/(19*sqrt(14))",
            r"-\frac{27}{19\sqrt{14}}",
        ),
        (2 * sp.sqrt(3), "2√3", "2*sqrt(3)", r"2 \sqrt{3}"),
        (sp.sqrt(5), "√5", "sqrt(5)", r"\sqrt{5}"),
    ],
)
def test_surds_the_notes_way(value, uni, asc, tex):
    assert forms(value) == (uni, asc, tex)


def test_a_number_with_a_surd_is_one_fraction():
    assert forms(10 - sp.sqrt(39) / 200) == (
        "(2000 − √39)/200",
        "(2000 - sqrt(39))/200",
        r"\frac{2000 - \sqrt{39}}{200}",
    )


# Polynomials in t


def test_quadratic_descending_powers():
    assert forms(2 * t**2 - 6 * t + 4) == ("2t² − 6t + 4", "2*t^2 - 6*t + 4", "2 t^{2} - 6 t + 4")
    assert to_unicode(3 * t**2 - 14 * t + 11) == "3t² − 14t + 11"


def test_line_in_t_keeps_the_constant_first():
    assert to_unicode(1 + t) == "1 + t"
    assert to_unicode(10 - 3 * t) == "10 − 3t"
    assert to_ascii(5 - t) == "5 - t"


def test_implicit_multiplication_and_powers():
    assert to_unicode(-2 * t) == "−2t"
    assert to_unicode(3 * t**2) == "3t²"
    assert to_unicode(2 * t / 3) == "2t/3"
    assert to_unicode(sp.sqrt(3) * t) == "√3·t"
    assert to_unicode((5 - t) ** 2) == "(5 − t)²"
    assert to_unicode(sp.sqrt(t + 1)) == "√(1 + t)"
    assert to_ascii(sp.sqrt(3) * t) == "sqrt(3)*t"


def test_subscripted_symbols():
    x0 = sp.Symbol("x0")
    assert forms(x0) == ("x₀", "x0", "x_{0}")


# Vectors


def test_vec3_and_tuples():
    p = Vec3(r(5, 3), 0, r(-4, 3))
    assert forms(p) == (
        "(5/3, 0, −4/3)",
        "(5/3, 0, -4/3)",
        r"\left(\frac{5}{3}, 0, -\frac{4}{3}\right)",
    )
    assert to_unicode((r(4, 3), r(-8, 3), r(-8, 3))) == "(4/3, −8/3, −8/3)"
    assert to_latex((1, 1, 1)) == "(1, 1, 1)"


def test_unit_vector_components():
    u = Vec3(1, -1, 2).unit()
    assert to_unicode(u) == "(1/√6, −1/√6, 2/√6)"
    assert to_latex(u) == (
        r"\left(\frac{1}{\sqrt{6}}, -\frac{1}{\sqrt{6}}, \frac{2}{\sqrt{6}}\right)"
    )


# Working classes


def test_sym():
    assert forms(Sym("t")) == ("t", "t", "t")
    assert forms(n) == ("n", "n", r"\vec{n}")
    assert forms(Sym("P0", vector=True)) == ("P₀", "P0", r"\vec{P}_0")


def test_norm():
    assert forms(Norm(v)) == ("‖v‖", "|v|", r"\|\vec{v}\|")
    assert forms(Norm(v, squared=True)) == ("‖v‖²", "|v|^2", r"\|\vec{v}\|^{2}")


def test_the_plane_example_terms():
    line = Terms((Scaled(1, 1 + t), Scaled(2, 0), Scaled(-1, -2 * t), -3))
    assert forms(line) == (
        "(1 + t) + 2(0) − (−2t) − 3",
        "(1 + t) + 2(0) - (-2*t) - 3",
        "(1 + t) + 2(0) - (-2 t) - 3",
    )
    assert to_unicode(Eq((line, 0))) == "(1 + t) + 2(0) − (−2t) − 3 = 0"


def test_sphere_quadratic_terms():
    line = Terms((Scaled(2, t**2), Scaled(Scaled(2, -3), t), 9, -5))
    assert to_unicode(line) == "2t² + 2(−3)t + 9 − 5"
    assert to_ascii(line) == "2*t^2 + 2(-3)*t + 9 - 5"


@pytest.mark.parametrize(
    "value, uni",
    [
        (Scaled(1, 1 + t), "(1 + t)"),
        (Scaled(1, t), "t"),
        (Scaled(1, 5), "5"),
        (Scaled(1, -2), "(−2)"),
        (Scaled(-1, -2 * t), "−(−2t)"),
        (Scaled(-1, t), "−t"),
        (Scaled(2, 0), "2(0)"),
        (Scaled(-2, r(2, 3)), "−2(2/3)"),
        (Scaled(2, t), "2t"),
        (Scaled(-1, v), "−v"),
    ],
)
def test_scaled_scalars(value, uni):
    assert to_unicode(value) == uni


def test_scaled_vectors():
    assert forms(Scaled(2 / sp.sqrt(3), Vec3(1, 0, 0))) == (
        "(2/√3)(1, 0, 0)",
        "(2/sqrt(3))(1, 0, 0)",
        r"\frac{2}{\sqrt{3}}(1, 0, 0)",
    )
    assert to_unicode(Scaled(r(11, 3), (-1, -1, -1))) == "(11/3)(−1, −1, −1)"
    assert to_unicode(Scaled(1, (1, 1, 0))) == "1(1, 1, 0)"
    assert to_unicode(Scaled(-1, (1, 1, 0))) == "−(1, 1, 0)"
    assert to_unicode(Scaled(Sym("t"), (-1, -1, -1))) == "t(−1, −1, −1)"


def test_ray_at_t():
    line = Eq((Applied(Sym("P", True), 1), Terms(((5, 1, 1), Scaled(1, (-1, -1, -1)))), (4, 0, 0)))
    assert to_unicode(line) == "P(1) = (5, 1, 1) + 1(−1, −1, −1) = (4, 0, 0)"
    assert to_latex(Applied(Sym("P", True), r(11, 3))) == r"\vec{P}\left(\frac{11}{3}\right)"


def test_reflection_formula():
    r_eq = Terms((Scaled(Scaled(2, Dot(n, L)), n), Scaled(-1, L)))
    assert to_unicode(r_eq) == "2(n·L)n − L"
    assert to_latex(r_eq) == r"2(\vec{n} \cdot \vec{L})\vec{n} - \vec{L}"


def test_squared():
    assert forms(Squared(5 - t)) == ("(5 − t)²", "(5 - t)^2", "(5 - t)^{2}")
    assert to_unicode(Squared(-3)) == "(−3)²"
    assert to_unicode(Squared(Sym("t"))) == "t²"


def test_dot():
    d = Dot(Vec3(1, 2, -1), Vec3(1, 0, -2))
    assert forms(d) == (
        "(1, 2, −1)·(1, 0, −2)",
        "(1, 2, -1).(1, 0, -2)",
        r"(1, 2, -1) \cdot (1, 0, -2)",
    )
    assert to_unicode(Dot(n, v)) == "n·v"


def test_product_and_over():
    p = Product((sp.sqrt(14), sp.sqrt(57)))
    assert forms(p) == ("√14·√57", "sqrt(14)*sqrt(57)", r"\sqrt{14} \cdot \sqrt{57}")
    assert to_unicode(Over(12, p)) == "12/(√14·√57)"
    assert to_latex(Over(12, p)) == r"\frac{12}{\sqrt{14} \cdot \sqrt{57}}"
    unit = Over((1, 1, 1), Norm(v))
    assert forms(unit) == ("(1, 1, 1)/‖v‖", "(1, 1, 1)/|v|", r"\frac{(1, 1, 1)}{\|\vec{v}\|}")
    assert to_unicode(Over(1 + t, 2 * sp.sqrt(3))) == "(1 + t)/(2√3)"


def test_eq_and_relations():
    assert to_unicode(Eq((Sym("x"), Terms((1, r(2, 3))), r(5, 3)))) == "x = 1 + 2/3 = 5/3"
    assert forms(Relation(Sym("t"), "<", 3)) == ("t < 3", "t < 3", "t < 3")
    assert forms(Relation(Sym("t"), "≥", 0)) == ("t ≥ 0", "t >= 0", r"t \geq 0")
    assert forms(Relation(Dot(n, v), "≠", 0)) == (
        "n·v ≠ 0",
        "n.v != 0",
        r"\vec{n} \cdot \vec{v} \neq 0",
    )
    assert to_ascii(Relation(Sym("t"), "≤", 8)) == "t <= 8"
    with pytest.raises(ValueError):
        to_unicode(Relation(Sym("t"), "~", 0))


def test_ranges():
    assert forms(Range(3, 8)) == ("[3, 8]", "[3, 8]", "[3, 8]")
    assert forms(Range(-sp.oo, 8)) == ("(−∞, 8]", "(-oo, 8]", r"(-\infty, 8]")
    assert to_unicode(Relation(Sym("t"), "∈", Range(0, sp.oo))) == "t ∈ [0, ∞)"
    assert to_latex(Range(r(1, 2), 3)) == r"\left[\frac{1}{2}, 3\right]"


def test_approx_and_plus_minus():
    assert forms(Approx(r(2, 3))) == ("≈ 0.6667", "~ 0.6667", r"\approx 0.6667")
    assert to_unicode(Approx(-1 / sp.sqrt(6))) == "≈ −0.4082"
    assert to_unicode(Approx(Vec3(1, -1, 2).unit())) == "≈ (0.4082, −0.4082, 0.8165)"
    pm = PlusMinus(r(14, 6), sp.sqrt(13))
    assert forms(pm) == ("7/3 ± √13", "7/3 +/- sqrt(13)", r"\frac{7}{3} \pm \sqrt{13}")
    assert to_unicode(PlusMinus(1, -2)) == "1 ± (−2)"


# MathML


def test_mathml_numbers():
    assert fmt(r(5, 3), "mathml") == "<mfrac><mn>5</mn><mn>3</mn></mfrac>"
    assert fmt(1 / sp.sqrt(6), "mathml") == "<mfrac><mn>1</mn><msqrt><mn>6</mn></msqrt></mfrac>"
    assert fmt(-27 * sp.sqrt(14) / 266, "mathml") == (
        "<mrow><mo>−</mo><mfrac><mn>27</mn><mrow><mn>19</mn><mo>\u2062</mo>"
        "<msqrt><mn>14</mn></msqrt></mrow></mfrac></mrow>"
    )


def test_mathml_vector_has_no_mfenced():
    out = fmt(Vec3(r(5, 3), 0, r(-4, 3)), "mathml")
    assert "mfenced" not in out
    assert out.startswith("<mrow><mo>(</mo>") and out.endswith("<mo>)</mo></mrow>")
    assert "<mo>,</mo><mn>0</mn><mo>,</mo>" in out


def test_mathml_vector_symbols():
    assert fmt(n, "mathml") == "<mover><mi>n</mi><mo>→</mo></mover>"
    assert fmt(Sym("P0", True), "mathml") == (
        "<msub><mover><mi>P</mi><mo>→</mo></mover><mn>0</mn></msub>"
    )
    assert fmt(Norm(v), "mathml") == (
        "<mrow><mo>‖</mo><mover><mi>v</mi><mo>→</mo></mover><mo>‖</mo></mrow>"
    )


def test_mathml_relation_is_escaped():
    assert fmt(Relation(Sym("t"), "<", 3), "mathml") == (
        "<mrow><mi>t</mi><mo>&lt;</mo><mn>3</mn></mrow>"
    )


def test_to_mathml_wrapper():
    ns = 'xmlns="http://www.w3.org/1998/Math/MathML"'
    assert to_mathml(Sym("t")) == f"<math {ns}><mi>t</mi></math>"
    assert to_mathml(Sym("t"), display=True) == f'<math {ns} display="block"><mi>t</mi></math>'


# JSON and decimals


@pytest.mark.parametrize(
    "value, text",
    [
        (r(5, 3), "5/3"),
        (-sp.sqrt(2) / 2, "-sqrt(2)/2"),
        (1 / sp.sqrt(6), "sqrt(6)/6"),
        (3, "3"),
        (2 * t**2 - 6 * t + 4, "2*t**2 - 6*t + 4"),
    ],
)
def test_to_sympy_str_round_trips(value, text):
    assert to_sympy_str(value) == text
    assert sp.sympify(text) == sp.sympify(value)


def test_to_sympy_str_vector():
    u = Vec3(1, -1, 2).unit()
    out = to_sympy_str(u)
    assert out == ["sqrt(6)/6", "-sqrt(6)/6", "sqrt(6)/3"]
    assert Vec3(*(sp.sympify(s) for s in out)) == u
    assert to_sympy_str((r(5, 3), 0, r(-4, 3))) == ["5/3", "0", "-4/3"]


@pytest.mark.parametrize(
    "value, text",
    [
        (r(2, 3), "0.6667"),
        (r(5, 3), "1.667"),
        (0, "0"),
        (1, "1"),
        (r(1, 2), "0.5"),
        (-1 / sp.sqrt(6), "-0.4082"),
        (10**7 - sp.sqrt(39) / 200, "1.0*10^7"),
        (10**6, "1000000"),
        (r(999997, 6), "1.667*10^5"),
        (r(1, 10**12), "1.0*10^-12"),
        (r(1, 10**6), "0.000001"),
        (r(-1, 3 * 10**7), "-3.333*10^-8"),
        (r(1, 8), "0.125"),
        (r(99999, 10000), "10"),
    ],
)
def test_decimal(value, text):
    assert decimal(value) == text


def test_decimal_digits_rounding_and_style():
    assert decimal(r(1, 8), digits=2) == "0.13"  # half up, as students round
    assert decimal(-1 / sp.sqrt(6), style="unicode") == "−0.4082"
    assert decimal(r(1, 3), digits=6) == "0.333333"
    assert decimal(sp.oo) == "oo"
    with pytest.raises(ValueError):
        decimal(sp.I)


def test_decimal_vec():
    assert decimal_vec(Vec3(1, -1, 2).unit()) == "(0.4082, -0.4082, 0.8165)"
    assert decimal_vec((r(5, 3), 0, r(-4, 3)), digits=3) == "(1.67, 0, -1.33)"


def test_bad_style_and_strings():
    with pytest.raises(ValueError):
        fmt(1, "rtf")
    with pytest.raises(TypeError):
        fmt("1/2", "unicode")


def test_eq_with_an_approx_at_the_end():
    line = Eq((Sym("t"), r(2, 3), Approx(r(2, 3))))
    assert forms(line) == (
        "t = 2/3 ≈ 0.6667",
        "t = 2/3 ~ 0.6667",
        r"t = \frac{2}{3} \approx 0.6667",
    )


def test_vector_of_lines_in_t():
    assert to_unicode((5 - t, 1 - t, 1 - t)) == "(5 − t, 1 − t, 1 − t)"
    assert to_ascii(Vec3(1 + t, 0, -2 * t)) == "(1 + t, 0, -2*t)"


def test_mathml_is_well_formed_xml():
    from xml.dom.minidom import parseString

    for value in (
        2 * t**2 - 6 * t + 4,
        Range(-sp.oo, 8),
        Terms((Scaled(1, 1 + t), Scaled(2, 0), Scaled(-1, -2 * t), -3)),
        Eq((Sym("t"), r(2, 3), Approx(r(2, 3)))),
    ):
        parseString(to_mathml(value))
    assert fmt(sp.oo, "mathml") == "<mi>∞</mi>"
    assert fmt(2 * t, "mathml") == "<mrow><mn>2</mn><mo>\u2062</mo><mi>t</mi></mrow>"


def test_only_values_print():
    with pytest.raises(TypeError):
        fmt(object(), "unicode")
    with pytest.raises(TypeError):
        to_sympy_str(Sym("t"))


def test_implicit_products():
    p0 = Sym("P0", True)
    assert forms(Implicit((Norm(v, True), t**2))) == (
        "‖v‖²t²",
        "|v|^2*t^2",
        r"\|\vec{v}\|^{2}t^{2}",
    )
    assert to_unicode(Implicit((Scaled(2, Dot(p0, v)), t))) == "2(P₀·v)t"
    assert to_unicode(Implicit((Sym("t"), (1, 0, -2)))) == "t(1, 0, −2)"
    assert to_unicode(Implicit((2, -3))) == "2(−3)"
    line = Terms((2 * t**2, Implicit((Scaled(2, -3), t)), 9, -5))
    assert to_unicode(line) == "2t² + 2(−3)t + 9 − 5"
    assert to_unicode(Terms((1, Implicit((Scaled(-2, 3), t))))) == "1 − 2(3)t"


def test_listing():
    faces = Listing((Eq((Sym("x"), 0)), Eq((Sym("x"), 5)), Eq((Sym("z"), -2))))
    assert forms(faces) == ("x = 0, x = 5, z = −2", "x = 0, x = 5, z = -2", "x = 0, x = 5, z = -2")
