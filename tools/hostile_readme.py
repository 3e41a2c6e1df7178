"""Write the section "When you type it wrong" of docs/errors.md: the 20 commonest typing
mistakes and what raysolve says to each.

Every transcript is real: the command is run and its output pasted. tests/test_hostile.py re-runs
them and compares. Run ``python tools/hostile_readme.py`` after changing a message.
"""

from __future__ import annotations

import os
import shlex
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
#: the page of the documentation site that holds the section
PAGE = ROOT / "docs" / "errors.md"

from typer.testing import CliRunner  # noqa: E402

from solver.cli.app import app  # noqa: E402

R = "(1, 0, 0) + t(1, 0, -2)"
S = "x^2 + y^2 + z^2 = 16"

#: (the mistake, the command as a student types it)
MISTAKES: list[tuple[str, list[str]]] = [
    ("a missing `t`", ["plane", "--ray", "(1, 0, 0) + (1, 0, -2)", "--plane", "z = 0"]),
    ("`t` with no direction after it", ["plane", "--ray", "(1, 0, 0) + t", "--plane", "z = 0"]),
    ("`x2` for `x^2`", ["sphere", "--ray", R, "--sphere", "x2 + y2 + z2 = 16"]),
    ("a space for `^`", ["sphere", "--ray", R, "--sphere", "x 2 + y 2 + z 2 = 16"]),
    ("a comma for a decimal point", ["sphere", "--ray", R, "--sphere", "x^2 + y^2 + z^2 = 16,5"]),
    (
        "`0,5` in a vector",
        ["box", "--ray", "(9, 0, 0) + t(-1, 0,5, -0,5)", "--box", "(0,0,-2) to (5,4,0)"],
    ),
    ("a missing `= 0`", ["plane", "--ray", R, "--plane", "x + 2y - z - 3"]),
    ("a sphere with no right side", ["sphere", "--ray", R, "--sphere", "x^2 + y^2 + z^2"]),
    ("`r²` left as a letter", ["sphere", "--ray", R, "--sphere", "x^2 + y^2 + z^2 = r^2"]),
    ("a plane typed as a point", ["plane", "--ray", R, "--plane", "(1, 2, -1)"]),
    ("a plane typed where the ray goes", ["plane", "--ray", "x + 2y - z = 3", "--plane", "z = 0"]),
    ("spaces inside a number", ["plane", "--ray", R, "--plane", "x + 2y - z = 1 000"]),
    ("a vector without commas", ["plane", "--ray", "(1 0 0) + t(1 0 -2)", "--plane", "z = 0"]),
    ("semicolons in a vector", ["reflect", "--direction", "(1; 0; 0)", "--mirror", "z = 0"]),
    ("a vector without brackets", ["reflect", "--direction", "1, 0, -1", "--mirror", "z = 0"]),
    (
        "a vector with two components",
        ["plane", "--ray", "(1, 0) + t(1, 0, -2)", "--plane", "z = 0"],
    ),
    ("a bracket never closed", ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2", "--plane", "z = 0"]),
    (
        "a second parameter beside `t` (one other letter alone, as in `(1, 0, 0) + s(1, 0, -2)`,"
        " is read as t)",
        ["plane", "--ray", "(1, 0, 0) + s(1, 0, -2) + t(0, 1, 0)", "--plane", "z = 0"],
    ),
    ("the letter O for zero", ["plane", "--ray", R, "--plane", "x + 2y - z = O"]),
    ("a look-alike letter (Cyrillic х)", ["plane", "--ray", R, "--plane", "х + 2y - z = 3"]),
]
#: forms students try that raysolve reads as they meant
ACCEPTED: list[tuple[str, list[str]]] = [
    ("the direction first", ["plane", "--ray", "t(1, 0, -2) + (1, 0, 0)", "--plane", "z = 0"]),
    ("`**` for `^`", ["sphere", "--ray", R, "--sphere", "x**2 + y**2 + z**2 = 16"]),
    (
        "a box as ranges",
        [
            "box",
            "--ray",
            "(9, 0, 0) + t(-1, 0.5, -0.5)",
            "--box",
            "0 ≤ x ≤ 5, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
        ],
    ),
]


def quoted(args: list[str]) -> str:
    """``raysolve plane --ray "…"``: arguments with spaces in double quotes, as in the docs."""
    out = ["raysolve"]
    for a in args:
        out.append(f'"{a}"' if any(c in a for c in " ;()^*,≤") or not a else shlex.quote(a))
    return " ".join(out)


def run(args: list[str]) -> tuple[list[str], int]:
    """The output lines (as tests/test_docs.py makes them: 100 columns, trailing spaces cut)."""
    os.environ["COLUMNS"] = "100"
    result = CliRunner().invoke(app, args)
    return [line.rstrip() for line in result.output.rstrip("\n").splitlines()], result.exit_code


def transcript(args: list[str]) -> str:
    lines, code = run(args)
    if code:
        lines.append(f"(exit code {code})")
    return "\n".join([f"$ {quoted(args)}", *lines]) + "\n"


def first_paragraph(args: list[str]) -> str:
    lines, _ = run(args)
    end = lines.index("") if "" in lines else len(lines)
    return " ".join(lines[:end])


def render() -> str:
    parts = [
        "## When you type it wrong",
        "",
        "Whatever you type, raysolve either solves it or says in one line what is wrong, where "
        "(a caret under the spot) and how to write it, with exit code 2; it never runs what you "
        "type, never shows a traceback (unless `--debug`), and never hangs (input limits, and a "
        "limit of 20 s of CPU time per problem, `RAYSOLVE_TIME_LIMIT` to change it). These are the "
        "mistakes students make most, with what raysolve says to each:",
        "",
        "| # | the mistake | typed | raysolve says how to write it |",
        "| --- | --- | --- | --- |",
    ]
    blocks = []
    for n, (what, args) in enumerate(MISTAKES, 1):
        lines, _ = run(args)
        hint = lines[0].split("; ", 1)[-1] if "; " in lines[0] else ""
        parts.append(f"| {n} | {what} | `{_typed(args)}` | {_cell(hint)} |")
        blocks.append(transcript(args))
    parts += ["", "The real output, in full:", "", "```console"]
    parts += ["".join(blocks).rstrip("\n"), "```", ""]
    parts += [
        "Some forms students try are read as they meant, so they need no message:",
        "",
        "| typed | raysolve reads it as |",
        "| --- | --- |",
    ]
    for what, args in ACCEPTED:
        parts.append(f"| {what}: `{_typed(args)}` | {_cell(first_paragraph(args))} |")
    parts.append("")
    return "\n".join(parts)


def _typed(args: list[str]) -> str:
    """The one bad value among the command's arguments (the one that is not R, S or simple)."""
    values = [a for a in args[1:] if not a.startswith("--")]
    good = {R, S, "z = 0", "(0,0,-2) to (5,4,0)"}
    return [v for v in values if v not in good][-1]


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


START = "<!-- section: hostile (written by tools/hostile_readme.py) -->\n"
END = "<!-- end: hostile -->"


def section(page: str) -> str:
    """The part of the page (docs/errors.md) that this tool writes."""
    return page[page.index(START) + len(START) : page.index(END)]


if __name__ == "__main__":
    text = PAGE.read_text(encoding="utf-8")
    PAGE.write_text(text.replace(section(text), render()), encoding="utf-8")
    print(f"wrote the mistakes section of {PAGE.relative_to(ROOT)}")
