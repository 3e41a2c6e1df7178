"""Build tests/data/hostile/inputs.toml: each bad input with the message raysolve gives today.

Run it after changing a message on purpose, read the diff of the TOML file (every message is
the one a student will see), and commit both: ``python tools/hostile_corpus.py CASES.py``.
CASES.py defines ``CASES``, a list of (kind, text) pairs.
"""

from __future__ import annotations

import runpy
import sys
import unicodedata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from solver.errors import RaysolveError  # noqa: E402
from tests.hostile_cases import run_case  # noqa: E402


def toml_string(text: str) -> str:
    """A TOML basic string; invisible and control characters escaped so the file shows them."""
    out = ['"']
    for c in text:
        if c in '"\\':
            out.append("\\" + c)
        elif c == "\n":
            out.append("\\n")
        elif c == "\t":
            out.append("\\t")
        elif unicodedata.category(c) in ("Cc", "Cf", "Zl", "Zp", "Zs") and c != " ":
            out.append(f"\\u{ord(c):04X}" if ord(c) <= 0xFFFF else f"\\U{ord(c):08X}")
        else:
            out.append(c)
    out.append('"')
    return "".join(out)


def main(cases_file: str) -> None:
    cases = runpy.run_path(cases_file)["CASES"]
    seen: set[tuple[str, str]] = set()
    lines = [
        "# Bad inputs and the exact message raysolve must give for each (tests/test_hostile.py).",
        "# Built by tools/hostile_corpus.py; every message was read before it was committed.",
        "",
    ]
    parsed, bugs = [], []
    for kind, text in cases:
        if (kind, text) in seen:
            continue
        try:
            run_case(kind, text)
        except RaysolveError as err:
            message = str(err)
        except Exception as err:  # a bug in raysolve: report it, keep it out of the corpus
            bugs.append(f"{kind} {text!r}: {type(err).__name__}: {err}")
            continue
        else:
            parsed.append(f"{kind} {text!r}")
            continue
        seen.add((kind, text))
        lines += [
            "[[case]]",
            f"kind = {toml_string(kind)}",
            f"text = {toml_string(text)}",
            f"message = {toml_string(message)}",
            "",
        ]
    out = ROOT / "tests" / "data" / "hostile" / "inputs.toml"
    out.write_text("\n".join(lines), encoding="utf-8")
    print(f"{len(seen)} cases written to {out.relative_to(ROOT)}")
    for case in parsed:
        print(f"left out (it parses): {case}")
    for bug in bugs:
        print(f"left out (not raysolve's own error, a bug): {bug}")


if __name__ == "__main__":
    main(sys.argv[1])
