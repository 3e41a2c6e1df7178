"""docs/question.md stays true: each transcript in it is the real output of raysolve."""

import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

PAGE = (Path(__file__).parent.parent / "docs" / "question.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```console\n(.*?)```", PAGE, flags=re.S)


def transcripts(block: str):
    """(command, expected lines, exit code) for each '$ raysolve …' that is not a pipeline."""
    current = None
    for line in block.splitlines():
        if line.startswith("$ "):
            if current:
                yield current
            current = [line[2:], [], 0]
        elif current is not None:
            m = re.fullmatch(r"\(exit code (\d+)\)", line)
            if m:
                current[2] = int(m.group(1))
            else:
                current[1].append(line.rstrip())
    if current:
        yield current


RUNS = [
    t
    for block in BLOCKS
    for t in transcripts(block)
    if t[0].startswith("raysolve ") and not re.search(r"[|<>;]|&&", t[0])
]


def test_the_page_has_transcripts():
    assert len(RUNS) >= 10


@pytest.mark.parametrize(("command", "lines", "code"), RUNS, ids=[r[0][15:60] for r in RUNS])
def test_each_transcript_is_the_real_output(command, lines, code, monkeypatch):
    monkeypatch.setenv("COLUMNS", "100")
    result = CliRunner().invoke(app, shlex.split(command)[1:])
    assert result.exit_code == code, result.output
    assert [line.rstrip() for line in result.output.rstrip("\n").splitlines()] == lines


def test_the_piped_example_is_the_real_output(monkeypatch):
    """The printf | raysolve solve - example, run with its text on standard input."""
    monkeypatch.setenv("COLUMNS", "100")
    block = next(b for b in BLOCKS if "| raysolve solve -" in b)
    command = block.splitlines()[0]
    text = re.search(r"printf '(.*?)' \|", command).group(1).replace("\\n", "\n")
    result = CliRunner().invoke(app, ["solve", "-", "--plain"], input=text)
    shown = [line for line in block.splitlines()[1:] if line != "…"]
    assert result.exit_code == 0
    assert result.output.splitlines()[: len(shown)] == shown
