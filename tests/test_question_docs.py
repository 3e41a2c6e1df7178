"""docs/question.md's piped example is the real output of raysolve (its other transcripts are
run with every page's by tests/test_docs.py)."""

import re
from pathlib import Path

from typer.testing import CliRunner

from solver.cli.app import app

PAGE = (Path(__file__).parent.parent / "docs" / "question.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```console\n(.*?)```", PAGE, flags=re.S)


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
