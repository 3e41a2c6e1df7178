"""docs/development.md maps every folder of the repository and names no path that is not
there; docs/adding-a-shape.md names only modules that exist."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
SKIP = {"__pycache__", ".git", ".hypothesis", ".ruff_cache", ".benchmarks", "site"}


def _folders() -> set[str]:
    """The repository's folders, at every depth: those git tracks a file in, and the folders
    holding them (a clone's build/, egg-info or a venv are not the project's)."""
    done = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip("not a git checkout: the tracked folders are unknown")
    out: set[str] = set()
    for name in done.stdout.splitlines():
        parts = Path(name).parts[:-1]
        if parts and parts[0] not in SKIP:
            out |= {"/".join(parts[:k]) for k in range(1, len(parts) + 1)}
    return out


#: what a page names as a file: a path with a slash, or a name with one of these endings
ENDINGS = "py|md|toml|j2|css|json|jsonl|csv|txt|yml|yaml|svg|png|sh|cfg"


def _named(page: str) -> set[str]:
    text = (ROOT / "docs" / page).read_text(encoding="utf-8")
    return {
        m.rstrip("/") for m in re.findall(rf"`([\w./-]+/[\w./-]*|[\w.-]+\.(?:{ENDINGS}))`", text)
    }


def test_every_folder_is_mapped():
    text = (ROOT / "docs" / "development.md").read_text(encoding="utf-8")
    missing = sorted(f for f in _folders() if f"`{f}/`" not in text)
    assert missing == []


def test_every_path_named_is_there():
    for page in ("development.md", "adding-a-shape.md"):
        for name in _named(page):
            if "…" in name or "<" in name or "wedge" in name or name.startswith((".", "/")):
                continue
            found = (
                (ROOT / name).exists()
                or any(
                    (base / name).exists() for base in (ROOT / "solver", ROOT / "solver" / "core")
                )
                or list(ROOT.rglob(name))
            )
            assert found, (page, name)
