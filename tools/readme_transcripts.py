"""Re-run every `$ raysolve …` transcript in README.md and docs/*.md and write its real output back.

    python tools/readme_transcripts.py                  # README.md and every page, in place
    python tools/readme_transcripts.py docs/checking.md # only the pages named
    python tools/readme_transcripts.py --check          # exit 1 if any transcript is stale

Each ```console block runs in a fresh folder, its commands in order, at 100 columns, as
tests/test_docs.py runs them. Pipelines (`| jq …`), redirections and other programs are shown,
not run, and their lines are left as they are.
"""

from __future__ import annotations

import os
import re
import shlex
import sys
import tempfile
from pathlib import Path

from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

#: a command a transcript runs: raysolve without pipes, redirections or a second command
RUNNABLE = re.compile(r"raysolve (?!.*(?:[|>;]|&&))")


def pages() -> list[Path]:
    """README.md and every page of the documentation site."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]


def run(command: str) -> list[str]:
    from solver.cli.app import app

    os.environ["COLUMNS"] = "100"
    result = CliRunner().invoke(app, shlex.split(command)[1:])
    lines = [line.rstrip() for line in result.output.rstrip("\n").splitlines()]
    if result.exit_code:
        lines.append(f"(exit code {result.exit_code})")
    return lines


def refresh(block: str) -> str:
    """The block with each runnable command's output replaced, run in a fresh folder."""
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as folder:
        os.chdir(folder)
        try:
            return _refresh(block)
        finally:
            os.chdir(here)


def _refresh(block: str) -> str:
    out, skipping = [], False
    for line in block.splitlines():
        if line.startswith("$ "):
            out.append(line)
            skipping = RUNNABLE.match(line[2:]) is not None
            if skipping:
                out += run(line[2:])
        elif not skipping:
            out.append(line)
    return "\n".join(out) + "\n"


def refreshed(text: str) -> str:
    """A page's text with every transcript refreshed."""
    return re.sub(
        r"```console\n(.*?)```", lambda m: f"```console\n{refresh(m.group(1))}```", text, flags=re.S
    )


def main(argv: list[str]) -> int:
    check = "--check" in argv
    named = [Path(a).resolve() for a in argv if a != "--check"]
    stale = []
    for page in named or pages():
        text = page.read_text(encoding="utf-8")
        new = refreshed(text)
        if new == text:
            continue
        stale.append(page.relative_to(ROOT))
        if not check:
            page.write_text(new, encoding="utf-8")
    verb = "stale" if check else "rewritten"
    for page in stale:
        print(f"{verb}: {page}")
    return int(check and bool(stale))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
