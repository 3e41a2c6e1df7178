"""--plain is ASCII only: every sentence of the templates and every exercise's text, spelt
for --plain, has no character outside ASCII (the class of the notes' v₁ that once leaked)."""

from __future__ import annotations

import pathlib
import tomllib

from solver.words import ascii_text, wording

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _strings(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for v in value.values():
            yield from _strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from _strings(v)


def test_every_template_sentence_spelt_for_plain_is_ascii():
    bad = [
        (section, key, ch)
        for section, table in wording().items()
        for key, text in table.items()
        if isinstance(text, str)
        for ch in ascii_text(text)
        if not ch.isascii()
    ]
    assert bad == []


def test_every_exercise_text_spelt_for_plain_is_ascii():
    files = sorted((ROOT / "exercises").glob("*.toml"))
    assert len(files) == 16
    bad = [
        (path.name, ch)
        for path in files
        for text in _strings(tomllib.loads(path.read_text("utf-8")))
        for ch in ascii_text(text)
        if not ch.isascii()
    ]
    assert bad == []


def test_subscripts_are_spelt_as_digits():
    assert ascii_text("P₀ + t·v, v₁ < 0, x₂₃") == "P0 + t.v, v1 < 0, x23"


def test_a_students_therefore_and_the_discriminant_are_spelt_in_ascii():
    assert ascii_text("n·v = 3 > 0 ∴ behind; Δ = 324 ⇒ two roots, t = 3 ∓ 1") == (
        "n.v = 3 > 0 so behind; D = 324 => two roots, t = 3 -/+ 1"
    )
    from hostile_support import runner

    from solver.cli.app import app

    args = ["check", "plane-example", "--working", "-", "--plain"]
    result = runner.invoke(app, args, input="n·v = 3 > 0 ∴ behind\n")
    assert result.stdout.splitlines()[0].split() == [
        "1",
        "ok",
        "n.v",
        "=",
        "3",
        ">",
        "0",
        "so",
        "behind",
    ]
    assert [ch for ch in result.stdout if not ch.isascii()] == []
