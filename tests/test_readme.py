"""The README stays true: every command is documented, and every transcript is real output."""

import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

README = (Path(__file__).parent.parent / "README.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```console\n(.*?)```", README, flags=re.S)


def transcripts(block: str):
    """(command line, expected output lines, expected exit code) for each `$ …` in a block."""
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


RUNNABLE = [
    block
    for block in BLOCKS
    if any(
        c.startswith("raysolve ") and not re.search(r"[|>;]|&&", c)
        for c, _, _ in transcripts(block)
    )
]


def test_the_readme_has_transcripts():
    assert len(RUNNABLE) >= 10


@pytest.mark.parametrize("block", RUNNABLE, ids=[b.splitlines()[0][2:50] for b in RUNNABLE])
def test_transcripts_are_the_real_output(block, monkeypatch, tmp_path):
    """Each block runs in a fresh folder, its commands in order (a file written by one is there
    for the next); pipelines and other programs are not run."""
    monkeypatch.setenv("COLUMNS", "100")
    monkeypatch.chdir(tmp_path)
    for command, lines, code in transcripts(block):
        if not command.startswith("raysolve ") or re.search(r"[|>;]|&&", command):
            continue
        result = CliRunner().invoke(app, shlex.split(command)[1:])
        assert result.exit_code == code, f"{command}\n{result.output}"
        got = [line.rstrip() for line in result.output.rstrip("\n").splitlines()]
        assert got == lines, command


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
