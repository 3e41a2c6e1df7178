"""A view written without rich (:func:`solver.cli.streams.print_view`) is byte for byte what
rich prints of it on a console without colour: the working of every exercise of the notes and
the verdict on each exercise's answer, at widths from narrow to wide; and the cases where rich
would change a character (a tab, a control character) or stdout is a terminal go to rich."""

from __future__ import annotations

import io

import pytest

from solver import catalogue
from solver.check import check_exercise
from solver.cli import streams
from solver.cli.consoles import SafeConsole
from solver.cli.terminal import piped_width
from solver.errors import ParseError
from solver.render.terminal import DerivationView
from solver.render.verdict import VerdictView

WIDTHS = (12, 30, 57, 80, 131)
EXERCISES = list(catalogue.catalogue().values())


def _rich(view, width: int, crop: bool) -> str:
    out = io.StringIO()
    SafeConsole(file=out, width=width, color_system=None).print(view, crop=crop)
    return out.getvalue()


def _plain(view, width: int) -> str | None:
    lines = view.printed(width)
    return None if lines is None else "".join(line + "\n" for line in lines)


@pytest.mark.parametrize("plain", [False, True])
@pytest.mark.parametrize("width", WIDTHS)
def test_every_exercises_working_is_what_rich_prints(width, plain):
    for ex in EXERCISES:
        view = DerivationView(ex.solve().derivation, plain=plain)
        assert _plain(view, width) == _rich(view, width, crop=False), ex.id


def _answers(ex) -> list[str]:
    """Each value of the exercise's answer alone, and all of them together."""
    values = [str(v) for v in ex.answer.values() if v not in (None, "")]
    return [*values, ", ".join(values), "(1, 2, 3)"]


def _verdicts(plain: bool) -> list[VerdictView]:
    views = []
    for ex in EXERCISES:
        for answer in _answers(ex):
            try:
                views.append(VerdictView(check_exercise(ex.id, answer), plain))
            except ParseError:
                continue
    return views


@pytest.mark.parametrize("plain", [False, True])
def test_a_right_verdict_is_what_rich_prints_and_a_wrong_one_goes_to_rich(plain):
    views = _verdicts(plain)
    for width in WIDTHS:
        right = 0
        for view in views:
            got = _plain(view, width)
            if got is None:  # a wrong answer's table, or a line rich would cut
                assert not view.verdict.correct or width < 30, view.verdict.given
                continue
            right += 1
            assert got == _rich(view, width, crop=True), view.verdict.given
        assert right >= 10 if width >= 30 else right >= 0


def test_what_rich_would_change_is_left_to_rich():
    """A tab rich expands and a carriage return it drops: no plain lines for those."""
    ex = catalogue.catalogue()["plane-example"]
    view = DerivationView(ex.solve().derivation)
    assert view.printed(80) is not None
    view._words = lambda text: text.replace("ray", "ray\t\r")  # type: ignore[method-assign]
    assert view.printed(80) is None


@pytest.mark.parametrize(
    ("env", "width"),
    [
        ({}, 80),
        ({"COLUMNS": "57"}, 57),
        ({"COLUMNS": "zero"}, 80),
        ({"FORCE_COLOR": ""}, 80),
        ({"FORCE_COLOR": "1"}, None),
        ({"TTY_COMPATIBLE": "1"}, None),
        ({"TTY_COMPATIBLE": "0", "FORCE_COLOR": "1", "COLUMNS": "40"}, 40),
    ],
)
def test_the_width_is_richs_and_a_terminal_gets_none(monkeypatch, env, width):
    for name in ("COLUMNS", "FORCE_COLOR", "TTY_COMPATIBLE"):
        monkeypatch.delenv(name, raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    monkeypatch.setattr("sys.stdout", io.StringIO())
    monkeypatch.setattr("os.get_terminal_size", _no_terminal)
    assert piped_width() == width
    if width is not None:  # rich, asked the same, agrees
        console = SafeConsole(file=io.StringIO())
        assert (console.is_terminal, console.width) == (False, width)


def _no_terminal(fd: int = 1):
    raise OSError("not a terminal")


def test_print_view_writes_the_plain_lines_on_a_pipe(monkeypatch, capsys):
    for name in ("COLUMNS", "FORCE_COLOR", "TTY_COMPATIBLE"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setattr("os.get_terminal_size", _no_terminal)
    ex = catalogue.catalogue()["sphere-example"]
    view = DerivationView(ex.solve().derivation)
    streams.print_view(view, crop=False)
    assert capsys.readouterr().out == _rich(view, 80, crop=False)
    streams.print_line("Read as: a ray\t and a sphere")  # a tab: rich's own printing
    assert capsys.readouterr().out == "Read as: a ray   and a sphere\n"  # to column 16
