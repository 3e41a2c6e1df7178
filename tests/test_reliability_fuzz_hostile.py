"""The fuzz of issue 26's classes: escape sequences in every output place, widths, branching
scenes, oversized workings, broken CSV quoting and mixed encodings, special files as outputs.
Each example is drawn by hypothesis; each promise is checked on what the command wrote."""

from __future__ import annotations

import csv
import io
import os
import re
import stat
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from solver.classwork.batch import run_batch
from solver.cli.app import app
from solver.limits import MAX_WORKING_BYTES

runner = CliRunner()
FUZZ = settings(
    max_examples=10,
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
#: what a terminal acts on: C0 and C1 controls, escape sequences, bidi and invisible marks
CONTROLS = (
    [chr(c) for c in range(32) if chr(c) not in "\n\t"]
    + [chr(c) for c in range(0x7F, 0xA0)]
    + list("\u061c\u200b\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069")
    + ["\x1b[2J", "\x1b]0;T\x07", "\x1b]8;;http://x\x1b\\", "\x9b31m", "[/]", "[link=x]"]
)
_RICH = re.compile(r"\x1b\[[0-9;]*m|\x1b\[\?25[lh]|\r(?=\x1b\[)|\x1b\[2K|\x1b\[[0-9]*A")


def unsafe(data: bytes) -> set[str]:
    text = _RICH.sub("", data.decode("utf-8", "replace"))
    return {c for c in text if not c.isprintable() and c != "\n"}


def hostile(base: str) -> st.SearchStrategy[str]:
    return st.lists(st.sampled_from(CONTROLS), min_size=1, max_size=4).map(
        lambda parts: base + "".join(parts)
    )


def _in(folder: str):
    class Here:
        def __enter__(self):
            self.old = os.getcwd()
            os.chdir(folder)

        def __exit__(self, *exc):
            os.chdir(self.old)

    return Here()


def _ran(result) -> None:
    assert result.exit_code in (0, 1, 2), (result.exit_code, result.output[-800:])
    assert "internal error" not in result.stderr and "Traceback" not in result.output


@FUZZ
@given(name=hostile("ann"), answer=hostile("(5/3, 0, -4/3)"), ex=hostile("plane-ex"))
def test_control_characters_in_a_batch_never_reach_the_terminal(name, answer, ex):
    with tempfile.TemporaryDirectory() as folder, _in(folder):
        out = io.StringIO()
        w = csv.writer(out)
        w.writerows([["student", "exercise", "answer"], [name, "plane-example", answer]])
        w.writerow([name, ex, answer])
        Path("a.csv").write_text(out.getvalue(), "utf-8")
        for plain in ([], ["--plain"], ["--json"]):
            result = runner.invoke(
                app, ["check", "--batch", "a.csv", *plain], env={"FORCE_COLOR": "1"}
            )
            _ran(result)
            assert unsafe(result.stdout_bytes) == set() and unsafe(result.stderr_bytes) == set()


@FUZZ
@given(
    scene_name=hostile("s"), object_name=hostile("wall"), mode=st.sampled_from(["exact", "float"])
)
def test_control_characters_in_a_scene_never_reach_the_terminal(scene_name, object_name, mode):
    def toml(text: str) -> str:
        return "".join(
            c if c.isprintable() and c not in '"\\' else f"\\u{ord(c):04x}" for c in text
        )

    scene = (
        f'name = "{toml(scene_name)}"\nray = "(0, 1, 0) + t(1, 1, 0)"\nmax_bounces = 2\n'
        '[[object]]\nplane = "y = 4"\nmaterial = "mirror"\n'
        f'[[object]]\nname = "{toml(object_name)}"\nplane = "x = 12"\n'
    )
    with tempfile.TemporaryDirectory() as folder, _in(folder):
        Path("s.toml").write_text(scene, "utf-8")
        result = runner.invoke(app, ["trace", "s.toml", "--mode", mode], env={"FORCE_COLOR": "1"})
        _ran(result)
        assert unsafe(result.stdout_bytes) == set() and unsafe(result.stderr_bytes) == set()


@FUZZ
@given(line=hostile("t = 2/3"), file_name=hostile("out"))
def test_control_characters_in_a_working_or_a_file_name_never_reach_the_terminal(line, file_name):
    file_name = file_name.replace("/", "").replace("\x00", "")
    with tempfile.TemporaryDirectory() as folder, _in(folder):
        Path("w.txt").write_text(line.replace("\x00", "") + "\nP = (5/3, 0, -4/3)\n", "utf-8")
        result = runner.invoke(
            app, ["check", "plane-example", "--working", "w.txt"], env={"FORCE_COLOR": "1"}
        )
        _ran(result)
        assert unsafe(result.stdout_bytes) == set() and unsafe(result.stderr_bytes) == set()
        result = runner.invoke(
            app, ["check", "--sample", f"{file_name}.csv"], env={"FORCE_COLOR": "1"}
        )
        _ran(result)
        assert unsafe(result.stdout_bytes) == set() and unsafe(result.stderr_bytes) == set()


@FUZZ
@given(columns=st.one_of(st.integers(-10, 10**9).map(str), st.text(max_size=6)))
def test_any_width_prints_the_working(columns):
    columns = columns.replace("\x00", "")
    args = ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0", "--plain"]
    result = runner.invoke(app, args, env={"COLUMNS": columns})
    assert result.exit_code == 0
    assert "t = 2/3" in result.stdout


@FUZZ
@given(
    bounces=st.integers(0, 40),
    walls=st.lists(
        st.sampled_from(["x = 1", "x = -1", "y = 1", "y = -1", "z = 3"]), min_size=1, max_size=5
    ),
    kinds=st.lists(st.sampled_from(["glass", "mirror", "matte"]), min_size=5, max_size=5),
    limit=st.sampled_from(["20000", "200000", "inf", "0"]),
)
def test_branching_scenes_end_inside_their_budget(bounces, walls, kinds, limit):
    scene = (
        f'name = "b"\nmax_bounces = {bounces}\n[camera]\neye = "(0, 0, 0)"\n'
        'look_at = "(1, 0.3, 0.2)"\nfov = 90\n[material.g]\nkind = "glass"\nfresnel = true\n'
    )
    for wall, kind in zip(walls, kinds, strict=False):
        scene += f'[[object]]\nplane = "{wall}"\nmaterial = "{"g" if kind == "glass" else kind}"\n'
    with tempfile.TemporaryDirectory() as folder, _in(folder):
        Path("s.toml").write_text(scene, "utf-8")
        result = runner.invoke(
            app,
            ["render", "s.toml", "-o", "p.png", "--size", "12x9"],
            env={"RAYSOLVE_RENDER_LIMIT": limit},
        )
        _ran(result)
        names = sorted(os.listdir("."))
        assert names == (["p.png", "s.toml"] if result.exit_code == 0 else ["s.toml"])


@FUZZ
@given(
    size=st.integers(MAX_WORKING_BYTES - 50, MAX_WORKING_BYTES + 50), fill=st.sampled_from("x (\n√")
)
def test_workings_round_the_size_limit_end_cleanly(size, fill):
    body = ("t = 2/3\n" + fill * size).encode("utf-8")[:size]
    body = body.decode("utf-8", "ignore").encode("utf-8")
    with tempfile.TemporaryDirectory() as folder, _in(folder):
        Path("w.txt").write_bytes(body)
        result = runner.invoke(app, ["check", "plane-example", "--working", "w.txt"])
        _ran(result)
        if len(body) > MAX_WORKING_BYTES:
            assert "the working is more than" in result.stderr


ROWS = [f's{i},plane-example,"(5/3, 0, -4/3), behind"' for i in range(30)]


@FUZZ
@given(line=st.integers(0, len(ROWS) - 1), at=st.integers(0, 60))
def test_one_stray_double_quote_never_costs_more_than_its_row(line, at):
    rows = list(ROWS)
    rows[line] = rows[line][:at] + '"' + rows[line][at:]
    batch = run_batch("student,exercise,answer\n" + "\n".join(rows) + "\n")
    assert len(batch.rows) == len(ROWS)
    others = [r for i, r in enumerate(batch.rows) if i != line]
    assert all(r.status == "right" for r in others), [(r.line, r.status) for r in others]


NAMES = ["jörg", "änne", "zoë", "josé", "núria", "søren"]


@FUZZ
@given(codecs=st.lists(st.sampled_from(["utf-8", "latin-1"]), min_size=2, max_size=8))
def test_mixed_encodings_keep_the_file_s_and_report_the_others(codecs):
    data = b"student,exercise,answer\n"
    for i, codec in enumerate(codecs):
        data += f'{NAMES[i % len(NAMES)]},plane-example,"(5/3, 0, -4/3), behind"\n'.encode(codec)
    batch = run_batch(data)
    if "utf-8" in codecs:
        assert batch.encoding == "UTF-8"
        for i, (codec, row) in enumerate(zip(codecs, batch.rows, strict=True)):
            if codec == "utf-8":
                assert (row.student, row.status) == (NAMES[i % len(NAMES)], "right")
            else:
                assert row.status == "bad" and "not UTF-8 like the rest" in row.error
    else:
        assert batch.encoding == "Windows-1252 (cp1252)"
        assert [r.student for r in batch.rows] == [
            NAMES[i % len(NAMES)] for i in range(len(codecs))
        ]


@FUZZ
@given(
    target=st.sampled_from(["fifo", "null", "link", "folder", "slash", "file", "new"]),
    force=st.booleans(),
)
def test_special_files_as_outputs_are_never_replaced(target, force):
    with tempfile.TemporaryDirectory() as folder, _in(folder):
        paths = {
            "fifo": "pipe.html",
            "null": "/dev/null",
            "link": "link.html",
            "folder": "dir.html",
            "slash": "new.html/",
            "file": "old.html",
            "new": "new.html",
        }
        os.mkfifo("pipe.html")
        os.symlink("/dev/null", "link.html")
        os.mkdir("dir.html")
        Path("old.html").write_text("old", "utf-8")
        args = ["generate", "plane-example", "--format", "html", "-o", paths[target]]
        result = runner.invoke(app, args + (["--force"] if force else []))
        _ran(result)
        assert stat.S_ISFIFO(os.stat("pipe.html").st_mode)
        assert os.path.islink("link.html") and stat.S_ISCHR(os.stat("/dev/null").st_mode)
        assert os.path.isdir("dir.html")
        ok = target == "new" or (target == "file" and force)
        assert result.exit_code == (0 if ok else 2), result.output
        replaced = target == "file" and force
        assert Path("old.html").read_text("utf-8").startswith("<!DOCTYPE" if replaced else "old")
        assert not [n for n in os.listdir(".") if n.startswith(".")]
