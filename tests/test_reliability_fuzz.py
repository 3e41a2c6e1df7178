"""A fuzz of every command's every input, under a CPU and memory cap.

Each command gets inputs drawn from a corpus kept in the repo (tests/data/reliability/corpus.toml,
with the catalogue's inputs), mutated character by character, or made up from an alphabet of
maths signs, look-alikes, control characters and undecodable bytes. Whatever it is given, a
command must end inside its budget with exit 0, 1 (a wrong answer) or 2, never a traceback or an
"internal error"; an error is one line on stderr (and a caret display), with no raw control
character; with --json, stdout is one JSON object; a written file leaves no temporary file.
A command line the fuzz once found failing goes in the corpus's ``regressions`` and is run on
every run (test_the_fuzz_s_past_findings_stay_fixed).
"""

from __future__ import annotations

import json
import os
import tempfile
import time
import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from solver import catalogue
from solver.cli.app import app
from solver.limits import memory_limit, time_limit

DATA = Path(__file__).resolve().parent / "data" / "reliability"
CORPUS = tomllib.loads((DATA / "corpus.toml").read_text("utf-8"))
REGRESSIONS: list[list[str]] = CORPUS.pop("regressions")
SEEDS: dict[str, list[str]] = CORPUS
for _ex in catalogue.catalogue().values():
    for _field, _text in _ex.input.items():
        _kind = {"direction": "vector", "point": "vector", "normal": "vector"}.get(_field, _field)
        _kind = "plane" if _kind == "mirror" else _kind
        SEEDS.setdefault(_kind, []).append(_text)
    SEEDS["answer"].extend(str(v) for v in _ex.answer.values())

ALPHABET = (
    "0123456789 ()[]{},.;:=+-*/^xyzt"
    "−·×√²³⁴ₓπ∞≤≥∈ℝ"  # the notes' typography
    "хОоΙ"  # look-alike letters (Cyrillic, Greek)
    "\t\n\x00\x1b\x7f\u200b\u202e\ufeff"  # control and invisible characters
    "\udcff\ud800"  # an undecodable byte as Python carries it; a lone surrogate
    "é名🙂"
)
LIMITS = {  # small budgets, so that the fuzz is quick and the limits themselves are fuzzed
    "RAYSOLVE_TIME_LIMIT": "3",
    "RAYSOLVE_COMMAND_LIMIT": "10",
    "RAYSOLVE_RENDER_LIMIT": "3000000",
    "RAYSOLVE_MEMORY_LIMIT": "1024",
}
CPU_CAP, MEMORY_CAP = 15.0, 1536  # the fuzz's own cap around each command


@st.composite
def mutated(draw, seeds: list[str]) -> str:
    text = draw(st.sampled_from(seeds))
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        op = draw(st.sampled_from(["insert", "delete", "replace", "repeat", "cut"]))
        if op == "insert":
            text = text[:i] + draw(st.text(ALPHABET, min_size=1, max_size=4)) + text[i:]
        elif op == "delete":
            text = text[:i] + text[i + 1 :]
        elif op == "replace":
            text = text[:i] + draw(st.sampled_from(ALPHABET)) + text[i + 1 :]
        elif op == "repeat":
            text = text[:i] + text[i : i + 20] * draw(st.integers(2, 60)) + text[i + 20 :]
        else:
            text = text[:i]
    return text


def value(kind: str) -> st.SearchStrategy[str]:
    seeds = SEEDS[kind]
    return st.one_of(st.sampled_from(seeds), mutated(seeds), st.text(ALPHABET, max_size=40))


def optional(flag: str, kind: str | None = None) -> st.SearchStrategy[list[str]]:
    present = st.just([flag]) if kind is None else value(kind).map(lambda v: [flag, v])
    return st.one_of(st.just([]), present)


def command(*parts: st.SearchStrategy[list[str]]) -> st.SearchStrategy[list[str]]:
    return st.tuples(*parts).map(lambda lists: [a for part in lists for a in part])


def fixed(*args: str) -> st.SearchStrategy[list[str]]:
    return st.just(list(args))


def option(flag: str, kind: str) -> st.SearchStrategy[list[str]]:
    return value(kind).map(lambda v: [flag, v])


def positional(kind: str) -> st.SearchStrategy[list[str]]:
    return value(kind).map(lambda v: [v])


SOLVE_FLAGS = (
    optional("--mode", "mode"),
    optional("--check", "answer"),
    optional("--tolerance", "number"),
    optional("--json"),
    optional("--plain"),
    optional("--format", "format"),
)
COMMANDS: dict[str, st.SearchStrategy[list[str]]] = {
    "plane": command(
        fixed("plane"), option("--ray", "ray"), option("--plane", "plane"), *SOLVE_FLAGS
    ),
    "box": command(fixed("box"), option("--ray", "ray"), option("--box", "box"), *SOLVE_FLAGS),
    "sphere": command(
        fixed("sphere"), option("--ray", "ray"), option("--sphere", "sphere"), *SOLVE_FLAGS
    ),
    "reflect": command(
        fixed("reflect"),
        optional("--direction", "vector"),
        optional("--mirror", "plane"),
        optional("--normal", "vector"),
        optional("--ray", "ray"),
        optional("--sphere", "sphere"),
        *SOLVE_FLAGS,
    ),
    "normal": command(
        fixed("normal"), option("--sphere", "sphere"), option("--point", "vector"), *SOLVE_FLAGS[1:]
    ),
    "check": command(
        fixed("check"),
        positional("id"),
        positional("answer"),
        optional("--tolerance", "number"),
        optional("--json"),
    ),
    "exercise": command(fixed("exercise", "show"), positional("id"), optional("--json")),
    "generate": command(
        fixed("generate"),
        positional("id"),
        optional("--format", "format"),
        optional("--title", "text"),
        st.sampled_from([["--no-diagrams"]] * 3 + [[]]),  # a diagram costs a second: fewer
        st.one_of(st.just([]), st.just(["-o", "out.html"]), st.just(["-o", "out.md"])),
    ),
    "practice": command(
        fixed("practice"),
        positional("kind"),
        optional("--seed", "int"),
        optional("--count", "int"),
        optional("--level", "mode"),
        optional("--student", "text"),
        optional("--json"),
    ),
    "trace": command(
        fixed("trace", "scene.toml"),
        optional("--pixel", "pixel"),
        optional("--size", "size"),
        optional("--mode", "mode"),
        optional("--json"),
    ),
    "render": command(
        fixed("render", "scene.toml", "-o", "out.png"),
        optional("--size", "size"),
        optional("--json"),
    ),
    "bench": command(
        fixed("bench"),
        # a valid bench runs for many seconds even at its smallest: only bad values here
        st.sampled_from([["--problems", "99"], ["--problems", "-1"], ["--problems", "x"]]),
        st.sampled_from([["--rays", "1"], ["--rays", "0"], ["--rays", "1e9"], ["--seed", "s"]]),
        optional("--json"),
    ),
}


@pytest.fixture(scope="module", autouse=True)
def _small_limits():
    saved = {k: os.environ.get(k) for k in LIMITS}
    os.environ.update(LIMITS)
    yield
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


def _printable(text: str) -> bool:
    return all(c.isprintable() or c == "\n" for c in text)


def check_run(args: list[str], scene: str) -> None:
    """Run one fuzzed command line in a fresh folder and check everything the promise says."""
    with tempfile.TemporaryDirectory() as folder:
        old = os.getcwd()
        os.chdir(folder)
        try:
            try:  # an undecodable byte as the byte itself; a lone surrogate as CESU bytes
                data = scene.encode("utf-8", "surrogateescape")
            except UnicodeEncodeError:
                data = scene.encode("utf-8", "surrogatepass")
            Path("scene.toml").write_bytes(data)
            start = time.process_time()
            with time_limit(CPU_CAP, "fuzz example"), memory_limit(MEMORY_CAP, "fuzz example"):
                result = CliRunner().invoke(app, args)
            used = time.process_time() - start
            leftovers = [p.name for p in Path(folder).iterdir() if p.name.startswith(".")]
        finally:
            os.chdir(old)
    shown = f"{args!r}\n--- stdout\n{result.stdout[-1500:]}\n--- stderr\n{result.stderr[-1500:]}"
    assert result.exception is None or isinstance(result.exception, SystemExit), (
        shown,
        result.exception,
    )
    assert result.exit_code in (0, 1, 2), shown
    assert "Traceback" not in result.output and "internal error" not in result.stderr, shown
    assert used < CPU_CAP, shown
    assert leftovers == [], shown
    assert _printable(result.stderr), shown
    if result.exit_code == 2:
        lines = result.stderr.splitlines()
        assert lines and lines[0].startswith("raysolve: error: "), shown
        assert len(lines) <= 3, shown  # the message, and the text with a caret under it
    if "--json" in args and args[0] not in ("generate",):
        json.loads(result.stdout)  # one JSON object, also on an error


FUZZ = settings(
    max_examples=8,
    deadline=None,
    database=None,  # what it finds goes in the corpus, by hand: the repo stays as it was
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_every_command_ends_cleanly_within_its_budget_whatever_it_is_given(name):
    @FUZZ
    @given(args=COMMANDS[name], scene=value("scene"))
    def run(args: list[str], scene: str) -> None:
        check_run(args, scene)

    run()


def _unescaped(arg: str) -> str:
    return (
        arg.encode("latin-1", "backslashreplace").decode("unicode_escape") if "\\" in arg else arg
    )


@pytest.mark.parametrize("args", REGRESSIONS, ids=lambda a: " ".join(a)[:50])
def test_the_fuzz_s_past_findings_stay_fixed(args):
    check_run([_unescaped(a) for a in args], SEEDS["scene"][0])
