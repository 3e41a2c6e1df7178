"""The README and the documentation site stay true: every command is documented, every
transcript is real output, every page is in the site, and the site builds strictly."""

import doctest
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from solver.cli.app import app

ROOT = Path(__file__).parent.parent
DOCS = ROOT / "docs"
README = (ROOT / "README.md").read_text(encoding="utf-8")
PAGES = {"README.md": README} | {
    str(p.relative_to(ROOT)): p.read_text(encoding="utf-8") for p in sorted(DOCS.rglob("*.md"))
}
#: what a transcript runs: a raysolve command without pipes, redirections or a second command
RUNNABLE_COMMAND = re.compile(r"raysolve (?!.*(?:[|>;]|&&))")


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


def runnable(command: str) -> bool:
    return RUNNABLE_COMMAND.match(command) is not None


BLOCKS = [
    (page, block)
    for page, text in PAGES.items()
    for block in re.findall(r"```console\n(.*?)```", text, flags=re.S)
    if any(runnable(c) for c, _, _ in transcripts(block))
]


def _id(page: str, block: str) -> str:
    first = next(c for c, _, _ in transcripts(block) if runnable(c))
    return f"{page}: {first[:50]}"


def test_the_readme_and_the_pages_have_transcripts():
    pages = {page for page, _ in BLOCKS}
    assert len(BLOCKS) >= 20
    assert {"README.md", "docs/commands.md", "docs/checking.md", "docs/errors.md"} <= pages


@pytest.mark.parametrize(("page", "block"), BLOCKS, ids=[_id(p, b) for p, b in BLOCKS])
def test_transcripts_are_the_real_output(page, block, monkeypatch, tmp_path):
    """Each block runs in a fresh folder, its commands in order (a file written by one is there
    for the next); pipelines and other programs are not run."""
    monkeypatch.setenv("COLUMNS", "100")
    monkeypatch.chdir(tmp_path)
    for command, lines, code in transcripts(block):
        if not runnable(command):
            continue
        result = CliRunner().invoke(app, shlex.split(command)[1:])
        assert result.exit_code == code, f"{page}: {command}\n{result.output}"
        got = [line.rstrip() for line in result.output.rstrip("\n").splitlines()]
        assert got == lines, f"{page}: {command} (python tools/readme_transcripts.py updates it)"


def test_the_transcript_reader_skips_what_it_cannot_run():
    assert runnable('raysolve plane --ray "(1, 0, 0) + t(1, 0, -2)" --plane "z = 0"')
    assert not runnable("raysolve trace two-mirrors --json | jq -c '.segments[]'")
    assert not runnable("raysolve generate --all --format tex -o w.tex && pdflatex w.tex")
    assert not runnable("raysolve bench --json > results.json")
    assert not runnable("time raysolve render sample -o sample.png")
    assert not runnable("pip install . && raysolve exercise show plane-example")
    got = list(transcripts("$ raysolve x\nline 1\n(exit code 2)\n$ echo $?\n2\n"))
    assert got == [["raysolve x", ["line 1"], 2], ["echo $?", ["2"], 0]]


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
def test_every_command_is_documented(path):
    where = [page for page, text in PAGES.items() if f"raysolve {path}" in text]
    assert where, f"raysolve {path} is in neither the README nor a page of docs/"


# ----- the README: short, and its quick start is what CI runs ---------------------------------


def _quick_start() -> list[str]:
    part = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return [b.strip() for b in re.findall(r"```console\n(.*?)```", part, flags=re.S)]


def test_the_readme_is_a_five_minute_read():
    assert len(README.encode("utf-8")) <= 15_000


def test_the_quick_start_is_two_commands_and_ci_runs_the_second_verbatim():
    first, second, *transcript = _quick_start()
    assert first == "pip install . && raysolve exercise show plane-example"
    assert second == "pip install '.[test]' && pytest"
    ci = (ROOT / ".ci/run").read_text(encoding="utf-8").splitlines()
    assert second in ci
    assert "$ raysolve exercise show plane-example" in transcript[0].splitlines()[0]
    assert transcript[1].startswith("$ pytest")


def test_ci_builds_the_site_strictly_after_the_tests():
    ci = (ROOT / ".ci/run").read_text(encoding="utf-8").splitlines()
    tests = ci.index("pip install '.[test]' && pytest")
    builds = [i for i, line in enumerate(ci) if "mkdocs build --strict" in line]
    assert builds and builds[0] > tests


def test_the_readme_links_only_to_pages_that_exist():
    links = re.findall(r"\]\((docs/[^)#]+)", README)
    assert links
    assert [link for link in links if not (ROOT / link).is_file()] == []


# ----- the site ---------------------------------------------------------------------------------


def _nav_pages(nav) -> list[str]:
    out = []
    for entry in nav:
        value = next(iter(entry.values())) if isinstance(entry, dict) else entry
        out += _nav_pages(value) if isinstance(value, list) else [value]
    return out


CONFIG = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))


def test_every_page_is_in_the_navigation_once_and_every_entry_is_a_page():
    nav = _nav_pages(CONFIG["nav"])
    pages = sorted(str(p.relative_to(DOCS)) for p in DOCS.rglob("*.md"))
    assert sorted(nav) == pages
    assert len(nav) == len(set(nav))


def test_the_site_has_the_pages_each_topic_needs():
    nav = set(_nav_pages(CONFIG["nav"]))
    topics = {
        "checking.md", "working.md", "limits.md", "forms.md", "question.md", "number-rules.md",
        "diagnoses.md", "documents.md", "practice.md", "accuracy.md", "scenes.md",
        "scene-files.md", "json.md", "errors.md", "library.md", "adding-a-shape.md",
    }  # fmt: skip
    assert topics <= nav
    assert CONFIG["theme"]["name"] == "material"


@pytest.mark.parametrize("page", sorted(p for p in PAGES if p.startswith("docs/")))
def test_every_page_starts_with_its_heading(page):
    assert re.match(r"# \S", PAGES[page]), page


@pytest.mark.parametrize(
    "page", sorted(p for p, text in PAGES.items() if re.search(r"```python\n>>> ", text))
)
def test_the_python_examples_give_what_they_show(page, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    text = "\n".join(re.findall(r"```python\n(>>> .*?)```", PAGES[page], flags=re.S))
    test = doctest.DocTestParser().get_doctest(text, {}, page, page, 0)
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.summarize(verbose=False).failed == 0


def test_the_site_builds_strictly(tmp_path):
    """What CI runs: a broken link, a missing anchor or a page outside the nav fails it."""
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "-d", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env=os.environ | {"NO_MKDOCS_2_WARNING": "1"},
    )
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "index.html").is_file()
    assert (tmp_path / "checking" / "index.html").is_file()
