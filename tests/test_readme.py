"""The README stays true: every command is documented, and every transcript is real output."""

import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

README = (Path(__file__).parent.parent / "README.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```console\n(.*?)```", README, flags=re.S)


def transcripts():
    """(command line, expected output lines, expected exit code) for each `$ raysolve …`."""
    for block in BLOCKS:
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


CASES = [c for c in transcripts() if c[0].startswith("raysolve ")]


def test_the_readme_has_transcripts():
    assert len(CASES) >= 10


@pytest.mark.parametrize(("command", "lines", "code"), CASES, ids=[c[0][:60] for c in CASES])
def test_transcript_is_the_real_output(command, lines, code, monkeypatch):
    monkeypatch.setenv("COLUMNS", "100")
    args = shlex.split(command)[1:]
    if any(a in (">", "|") for a in args):
        pytest.skip("a shell pipeline or redirection")
    result = CliRunner().invoke(app, args)
    assert result.exit_code == code, result.output
    got = [line.rstrip() for line in result.output.rstrip("\n").splitlines()]
    assert got == lines


def _command_paths():
    import typer.main

    stack = [((), typer.main.get_command(app))]
    while stack:
        path, cmd = stack.pop()
        subs = getattr(cmd, "commands", None)
        if subs:
            stack += [((*path, name), sub) for name, sub in subs.items()]
        else:
            yield " ".join(path)


@pytest.mark.parametrize("path", sorted(_command_paths()))
def test_every_command_is_documented_in_the_readme(path):
    assert f"raysolve {path}" in README
