"""The words are read a section at a time (solver/words.py, issue 24): the header lines name
every section a template file holds, a solving command parses only the files it needs, and
the sections read so are the ones reading every file gives."""

from __future__ import annotations

import subprocess
import sys
import tomllib

import pytest

from solver import words
from solver.resources import templates_dir

FILES = sorted(templates_dir().glob("steps*.toml"))


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_a_files_header_lines_name_every_section_it_holds(path):
    text = path.read_text(encoding="utf-8")
    assert list(dict.fromkeys(words._HEADER.findall(text))) == list(tomllib.loads(text))


def test_each_section_is_every_files_part_of_it_merged_and_no_key_twice():
    whole: dict[str, dict[str, str]] = {}
    for path in FILES:
        for section, table in tomllib.loads(path.read_text(encoding="utf-8")).items():
            assert not set(whole.get(section, {})) & set(table), (path.name, section)
            whole.setdefault(section, {}).update(table)
    fresh = words.Wording({p.name: p.read_text(encoding="utf-8") for p in FILES})
    assert fresh["steps"] == whole["steps"]  # one section, read alone
    assert fresh.get("messages") == whole["messages"]
    assert "tutor" in fresh and "no-such-section" not in fresh
    assert fresh.get("no-such-section", 7) == 7
    assert dict(fresh.items()) == whole  # and everything
    with pytest.raises(KeyError):
        fresh["no-such-section"]


def test_a_key_defined_twice_in_a_section_is_an_error():
    table = words.Wording({"a.toml": '[steps]\nx = "one"\n', "b.toml": '[steps]\nx = "two"\n'})
    with pytest.raises(KeyError, match=r"b.toml defines \['x'\] again"):
        table["steps"]


def test_a_solving_command_parses_only_the_files_it_uses():
    probe = (
        "import sys, tomllib\n"
        "read = []\n"
        "real = tomllib.loads\n"
        "tomllib.loads = lambda text, **k: read.append(text[:40]) or real(text, **k)\n"
        "from solver.cli.app import app\n"
        "try:\n"
        "    app(['plane', '--ray', '(1, 0, 0) + t(1, 0, -2)', '--plane', 'z = -1', '--plain'])\n"
        "except SystemExit as done:\n"
        "    print(done.code, len(read))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    code, parsed = done.stdout.split("\n")[-2].split()
    assert code == "0"
    assert 1 <= int(parsed) < len(FILES)
