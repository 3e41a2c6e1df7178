"""The batch's shortcuts give what the long way gives: a plain number (or ``t = 2.5``) read
from its digits is the piece the tokenizer and the reader make; the number rule's caches stay
bounded; an exercise's marking setup follows its settings; a verdict's status and float score
are sympy's own."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from solver.check import check_exercise, parse_answer
from solver.check import numbers as nums
from solver.check.verdict import as_float
from solver.errors import LimitError, ParseError
from solver.parse import tokenize
from solver.parse.answer import byparts
from solver.parse.answer.reader import read_pieces
from solver.parse.answer.vocabulary import LABELS
from solver.parse.answer.written import KEPT, literal, written

R = sp.Rational


def _tokenizer_piece(text: str):
    """The piece the tokenizer's reading of one number gives (``_plain_number``'s long way)."""
    tokens = tokenize(text)[:-1]
    signs, num = tokens[:-1], tokens[-1]
    value = -num.value if sum(t.text == "-" for t in signs) % 2 else num.value
    source = text[tokens[0].pos : num.end]
    return byparts.Piece("number", value, source, tokens[0].pos, None, (written(value, tokens),))


def _same(a, b) -> None:
    assert a == b
    assert type(a.value) is type(b.value)
    wa, wb = a.comps[0], b.comps[0]
    fields = ("value", "text", "literal", "figures", "place", "decimal")
    assert [getattr(wa, f) for f in fields] == [getattr(wb, f) for f in fields]
    assert (str(wa.place), str(wa.decimal)) == (str(wb.place), str(wb.decimal))  # 0.10, not 0.1


NUMBERS = ["0", "-0", "5", "-5", "+5", " 7 ", "  -1.3333", "1.0", "1.50", "-0.0", "0.000"]
NUMBERS += ["007.10", "1.6612345", "120", "9" * 40, "9" * 20 + "." + "9" * 20, "+0.5 "]


@pytest.mark.parametrize("text", NUMBERS)
def test_a_plain_number_read_from_its_digits_is_the_tokenizers(text):
    fast = byparts._ascii_number(text)
    assert fast is not None
    _same(fast, _tokenizer_piece(text))


def test_random_plain_numbers_read_from_their_digits_are_the_tokenizers():
    rng = random.Random(24)
    for _ in range(500):
        whole = "".join(rng.choice("0123456789") for _ in range(rng.randint(1, 9)))
        frac = "".join(rng.choice("0123456789") for _ in range(rng.randint(0, 9)))
        text = rng.choice(["", " "]) + rng.choice(["", "-", "+"]) + whole
        text += ("." + frac if frac else "") + rng.choice(["", "  "])
        _same(byparts._ascii_number(text), _tokenizer_piece(text))


@pytest.mark.parametrize("text", ["5.", ".5", "1e3", "0·5", "- 5", "--5", "1,5", "9" * 41, "x"])
def test_anything_else_is_left_to_the_tokenizer(text):
    assert byparts._ascii_number(text) is None


def test_a_labelled_number_is_the_readers_piece():
    labels = [*LABELS, *(k.upper() for k in LABELS), "T", "Entry"]
    checked = 0
    for label in labels:
        for number in ("0", "-0.5", "+5", "12.0000123", "1.50", "9" * 40):
            for sep in ("=", ":", " = ", "  :  "):
                text = f" {label}{sep}{number} "
                fast = byparts._labelled_number(text)
                assert fast is not None, text
                (slow,) = read_pieces(text, "how")
                _same(fast, slow)
                assert fast.label == slow.label == LABELS[label.lower()]
                checked += 1
    assert checked == len(labels) * 6 * 4


@pytest.mark.parametrize("text", ["t1 = 5", "foo = 5", "t = 5.", "t = 1/2", "t = 9" + "9" * 40])
def test_other_labelled_values_are_left_to_the_reader(text):
    assert byparts._labelled_number(text) is None


def test_too_many_digits_is_still_the_tokenizers_own_error():
    with pytest.raises(LimitError, match="41 digits"):
        parse_answer("t = " + "9" * 41)
    with pytest.raises((LimitError, ParseError)):
        parse_answer("(" + "9" * 41 + ", 0, 0)")


def test_the_number_rules_caches_stay_bounded():
    for i in range(KEPT + 50):
        w = literal(R(10**6 + i, 10**6), f"1.{i:06d}", False, False)
        nums.agree(w, R(1))
        nums.approx(R(i, 7))
    assert 0 < len(nums._AGREE) <= KEPT
    assert 0 < len(nums._APPROX) <= KEPT


def test_the_number_rule_keys_tell_values_apart_exactly():
    w = literal(R(1, 2), "0.50", False, False)
    assert nums.agree(w, R(1, 2)) == "exact"
    assert nums.agree(w, R(50001, 100000)) == "digits"  # 0.50001 to two places
    assert nums.agree(w, R(1, 2) + R(1, 10**30)) == "digits"
    assert nums.agree(w, R(1, 3)) is None
    assert nums.agree(w, sp.sqrt(2) / 2) is None
    assert nums.same(R(2), sp.Integer(2)) and not nums.same(R(2, 3), R(3, 2))
    assert nums.same(sp.sqrt(2) / 2, 1 / sp.sqrt(2))
    assert nums.approx(sp.Integer(2)) == nums.approx(R(4, 2))


def test_a_verdicts_float_score_is_sympys():
    for value in (R(0), R(1), R(1, 3), R(2, 3), R(-5, 7), R(10**30 + 1, 3)):
        assert repr(as_float(value)) == repr(float(value))
    v = check_exercise("plane-example", "(5/3, 0, -4/3), front")
    assert (v.score, v.share, v.status) == (R(1, 2), 0.5, "partly")
    v = check_exercise("plane-example", "(1, 1, 1), front")
    assert (v.score, v.share, v.status) == (R(0), 0.0, "wrong")


def test_an_exercises_setup_follows_the_tolerance_and_the_settings(monkeypatch):
    from solver.check import settings as settings_module

    text = "(1.7, 0, -1.3), behind"
    assert check_exercise("plane-example", text).rules.source == "default"
    assert check_exercise("plane-example", text, 0.05).rules.source == "option"
    tables = {"plane-example": {"numbers": {"rule": "places", "at_least": 3}}}
    monkeypatch.setattr(settings_module, "exercise_tables", lambda: tables)
    settings_module.settings_for.cache_clear()
    try:
        v = check_exercise("plane-example", text)
        assert (v.rules.source, v.rules.kind, v.status) == ("exercise", "places", "partly")
    finally:
        monkeypatch.undo()
        settings_module.settings_for.cache_clear()
    assert check_exercise("plane-example", text).rules.source == "default"
