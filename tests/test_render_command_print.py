"""The render command's summary line and its progress bar, written without rich on a pipe
(issue 24: rich's import was a tenth of the command), must be what rich writes."""

from __future__ import annotations

import io
import random
import sys

import pytest

from solver.cli import progress
from solver.cli.consoles import SafeConsole
from solver.cli.streams import folded, print_wrapped


def rich_lines(text: str, width: int) -> list[str]:
    out = io.StringIO()
    SafeConsole(file=out, width=width).print(text, markup=False)
    return out.getvalue().split("\n")[:-1]


def messages(rng: random.Random):
    words = ["wrote", "/tmp/a.png", "(128x96)", "in", "0.13", "s;", "effects", "computed:"]
    words += ["lambert", "8678,", "shadow-ray", "x" * 30, "/very/long/" + "path" * 25 + ".png"]
    for _ in range(400):
        parts = [rng.choice(words) for _ in range(rng.randint(1, 14))]
        spaces = [" " * rng.choice([1, 1, 1, 2, 3]) for _ in parts]
        yield "".join(w + s for w, s in zip(parts, spaces, strict=True)).rstrip(
            "" if rng.random() < 0.3 else " "
        )


@pytest.mark.parametrize("width", [1, 2, 5, 7, 12, 20, 33, 40, 79, 80, 81, 120])
def test_folded_is_what_rich_prints(width):
    rng = random.Random(width)
    for text in messages(rng):
        assert folded(text, width) == rich_lines(text, width), (text, width)


@pytest.mark.parametrize("columns", ["50", "80", "0"])
def test_the_summary_line_is_printed_as_rich_prints_it(capsys, monkeypatch, columns):
    monkeypatch.setenv("COLUMNS", columns)
    width = 80 if columns == "0" else int(columns)
    for text in (
        "wrote /tmp/raysolve-speed-abc/out.png (128x96) in 0.13 s; effects computed: "
        "lambert 8678, shadow-ray 8832, reflection 17",
        "wrote " + "/long" * 30 + ".png (8x6) in 0.00 s; effects computed: none",
        "wrote caf\u00e9.png (8x6) in 0.00 s; effects computed: none",  # not ASCII: rich prints
    ):
        print_wrapped(text)
        assert capsys.readouterr().out.split("\n")[:-1] == rich_lines(text, width)


def stderr_is(monkeypatch, tty: bool) -> None:
    stream = io.StringIO()
    stream.isatty = lambda: tty  # type: ignore[method-assign]
    monkeypatch.setattr(sys, "stderr", stream)


@pytest.mark.parametrize("tty", [True, False])
@pytest.mark.parametrize(
    "env",
    [{}, {"TTY_COMPATIBLE": "0"}, {"TTY_COMPATIBLE": "1"}, {"FORCE_COLOR": "1"}]
    + [{"FORCE_COLOR": ""}, {"TTY_COMPATIBLE": "2", "FORCE_COLOR": "1"}],
)
def test_shows_decides_as_rich_does(monkeypatch, tty, env):
    from rich.console import Console

    for name in ("TTY_COMPATIBLE", "FORCE_COLOR"):
        monkeypatch.delenv(name, raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    stderr_is(monkeypatch, tty)
    assert progress.shows() == Console(stderr=True).is_terminal
    assert progress.shows(quiet=True) is False
