"""Text copied from a PDF: every kind of damage the copy does is read as the clean question."""

import pytest

from solver.catalogue import catalogue
from solver.parse.question import clean, read_question

Q = {e.id: e.question for e in catalogue().values()}


def arrows(text: str) -> str:
    """P⃗ and v⃗ as the PDF copies them: the letter, then U+20D7 COMBINING RIGHT ARROW ABOVE."""
    return text.replace("P =", "P\u20d7 =").replace("v =", "v\u20d7 =")


def spaced_dots(text: str) -> str:
    return text.replace("·5", " · 5").replace("t·(", "t · (")


def odd_minus(text: str) -> str:
    signs = iter("\u2212\u2013\u2012\u2212\u2014" * 10)
    return "".join(next(signs) if c in "-−" else c for c in text)


def ligatures(text: str) -> str:
    return text.replace("fi", "\ufb01").replace("fl", "\ufb02").replace("ff", "\ufb00")


def line_breaks(text: str) -> str:
    words = text.split(" ")
    return "\n".join("  ".join(words[i : i + 4]) for i in range(0, len(words), 4)) + "\n"


def hyphenated(text: str) -> str:
    return text.replace("intersects", "inter-\nsects").replace("direction", "direc-\ntion")


def lost_superscripts(text: str) -> str:
    return text.replace("²", "2")


def carets(text: str) -> str:
    return text.replace("²", "^2")


def t_dot(text: str) -> str:
    return text.replace("t·(", "t.(")


def no_dot(text: str) -> str:
    return text.replace("t·(", "t(")


def italic(text: str) -> str:
    """Mathematical italic letters (U+1D465 …) for x, y, z and t, as some PDFs carry them."""
    table = {"x": "\U0001d465", "y": "\U0001d466", "z": "\U0001d467", "t": "\U0001d461"}
    out, prev = [], " "
    for i, c in enumerate(text):
        nxt = text[i + 1] if i + 1 < len(text) else " "
        alone = not prev.isalpha() and not nxt.isalpha()
        out.append(table[c] if c in table and alone else c)
        prev = c
    return "".join(out)


def invisible(text: str) -> str:
    """No-break and thin spaces, zero-width spaces and soft hyphens."""
    return (
        text.replace(" = ", "\u00a0=\u2009")
        .replace("(", "(\u200b")
        .replace("sphere", "sph\u00adere")
    )


def capitals(text: str) -> str:
    return text.replace("x =", "X =").replace("y =", "Y =").replace("z =", "Z =")


DAMAGE = [
    arrows,
    spaced_dots,
    odd_minus,
    ligatures,
    line_breaks,
    hyphenated,
    lost_superscripts,
    carets,
    t_dot,
    no_dot,
    italic,
    invisible,
    capitals,
]
QUESTIONS = [
    "plane-example",
    "plane-exercise-1",
    "box-example-1",
    "box-example-2",
    "sphere-example",
    "sphere-exercise-i",
    "reflect-example",
    "reflect-exercise",
    "reflect-sphere-example-1",
    "normal-example-2",
]


@pytest.mark.parametrize("damage", DAMAGE, ids=[d.__name__ for d in DAMAGE])
@pytest.mark.parametrize("exercise_id", QUESTIONS)
def test_a_damaged_copy_reads_as_the_clean_question(exercise_id, damage):
    question = Q[exercise_id]
    damaged = damage(question)
    clean_reading, reading = read_question(question), read_question(damaged)
    assert reading.key == clean_reading.key
    assert reading.values == clean_reading.values


def test_every_damage_changes_some_question():
    for damage in DAMAGE:
        assert any(damage(Q[i]) != Q[i] for i in QUESTIONS), damage.__name__


@pytest.mark.parametrize(
    ("pasted", "plain"),
    [
        ("P\u20d7 = (1, 0, 0)", "P = (1, 0, 0)"),
        ("n\u0302 = (0, 1, 0)", "n = (0, 1, 0)"),
        ("(\u22120 · 5, 16 · 5)", "(-0·5, 16·5)"),
        ("\u2013 4 \u2014 1 \u2012 2", "- 4 - 1 - 2"),
        ("\ufb01nd the re\ufb02ected", "find the reflected"),
        ("x\u00b2 + y\u00b2", "x² + y²"),
        ("x2 + y2 + z2 = 5", "x² + y² + z² = 5"),
        ("(x \u2212 1)2 + (y + 2)2 + z2 = 9", "(x - 1)² + (y + 2)² + z² = 9"),
        ("\U0001d465 + \U0001d466", "x + y"),
        ("\uff58 = \uff15", "x = 5"),
        ("a\u00a0b\u2009c\u200bd\u00ade\ufeff", "a b cde"),
        ("inter-\n  sects the\n\n plane", "intersects the plane"),
        ("t \u22c5 v and t \u2219 v", "t · v and t · v"),
        ("\u27e81, 2, 3\u27e9", "(1, 2, 3)"),
        ("where t \u2208 \u211d.", "."),
        (", t \u2265 0, meets", ", meets"),
        ("+ t(1, 0, 0) (t \u2265 0) meets", "+ t(1, 0, 0) meets"),
        ("(1, 0, 0), for t in R.", "(1, 0, 0)."),
        ("2 · 3.5", "2 · 3.5"),
        ("x-\nplane", "x- plane"),
    ],
)
def test_clean_makes_each_kind_of_damage_plain(pasted, plain):
    assert clean(pasted) == plain
