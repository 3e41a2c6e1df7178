"""Re-run every `$ raysolve …` transcript in README.md and write its real output back.

    python tools/readme_transcripts.py          # rewrite README.md in place
    python tools/readme_transcripts.py --check  # exit 1 if any transcript is stale

Pipelines (`| jq …`) are left alone; tests/test_readme.py checks the rest on every run.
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
README = ROOT / "README.md"
sys.path.insert(0, str(ROOT))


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
            command = line[2:]
            skipping = command.startswith("raysolve ") and not re.search(r"[|>;]|&&", command)
            if skipping:
                out += run(command)
        elif not skipping:
            out.append(line)
    return "\n".join(out) + "\n"


def main() -> int:
    text = README.read_text(encoding="utf-8")
    new = re.sub(
        r"```console\n(.*?)```", lambda m: f"```console\n{refresh(m.group(1))}```", text, flags=re.S
    )
    if "--check" in sys.argv:
        return int(new != text)
    README.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
