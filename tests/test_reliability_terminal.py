"""Nothing from outside reaches the terminal raw (issue 26): escape sequences, C1 controls and
bidi overrides from a CSV, a scene, a working or a file name are shown as ``\\x1b``,
``\\u202e``…; rich markup in them is text; and a width of 0 or garbage prints as 80 columns.

Each test runs a command with a colour terminal forced (so rich writes its own styles) and reads
the bytes written: after rich's own colour codes are taken out, not one control character may be
left."""

from __future__ import annotations

import csv
import json
import re

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.cli.streams import FALLBACK_WIDTH, SafeConsole
from solver.errors import shown

runner = CliRunner()

#: what a hostile file holds: set the window title, clear the screen (7-bit and 8-bit CSI),
#: reverse the text, isolate and mark it, a carriage return and a backspace, then rich markup
#: (a closing tag with nothing open, a link)
CORPUS = [
    "\x1b]0;PWNED\x07",
    "\x1b[2J",
    "\x9b2J",
    "\x1bP1$r\x1b\\",
    "\u202e",
    "\u202a",
    "\u2066",
    "\u2069",
    "\u200e",
    "\u200f",
    "\u061c",
    "\r",
    "\x08",
    "\x7f",
    "\x85",
]
HOSTILE = "".join(CORPUS)
MARKUP = "[/][link=http://evil.example]click[/link][bold]"
_SGR = re.compile(r"\x1b\[[0-9;]*m")  # rich's own colours and styles
#: and the cursor moves of its progress bar (hide, show, to the line's start, clear, up)
_RICH = re.compile(r"\x1b\[[0-9;]*m|\x1b\[\?25[lh]|\r(?=\x1b\[)|\x1b\[2K|\x1b\[[0-9]*A")


def unsafe(data: bytes) -> list[str]:
    """The characters in ``data`` a terminal would act on, rich's own styles excepted."""
    text = _RICH.sub("", data.decode("utf-8"))
    return sorted({c for c in text if not c.isprintable() and c != "\n"})


def text(out: str) -> str:
    """What the terminal shows: the output without rich's styles."""
    return _SGR.sub("", out)


def run(args: list[str], **env: str):
    return runner.invoke(app, args, env={"FORCE_COLOR": "1", "COLUMNS": "100", **env})


def test_the_one_escaping_function_shows_every_control_and_bidi_character():
    assert shown("a\x1b[2Jb") == "a\\x1b[2Jb"
    assert shown("\u202eevil") == "\\u202eevil"
    assert shown("\x9b") == "\\x9b"
    assert shown("x\ny", keep="\n") == "x\ny"
    assert [shown(c) for c in ("\u2066", "\u200f", "\u061c", "\x85")] == [
        "\\u2066",
        "\\u200f",
        "\\u061c",
        "\\x85",
    ]
    assert shown(MARKUP) == MARKUP  # markup is harmless text once nothing interprets it


def test_the_console_escapes_whatever_reaches_it_and_never_reads_markup():
    import io

    out = io.StringIO()
    con = SafeConsole(file=out, force_terminal=True, width=60, _environ={})
    con.print(f"name {HOSTILE} {MARKUP}")
    written = out.getvalue()
    assert unsafe(written.encode()) == []
    # rich drops BEL, BS and CR itself; everything else is shown
    assert "\\x1b]0;PWNED\\x1b[2J\\x9b2J\\x1bP1$r\\x1b\\\\u202e" in written
    assert MARKUP in written.replace("\n", "")
    assert "\x1b]8;" not in written  # no hyperlink


@pytest.fixture
def hostile_batch(tmp_path):
    path = tmp_path / "class.csv"
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["student", "exercise", "answer"])
        w.writerow(["ann" + HOSTILE + MARKUP, "plane-example", "(5/3, 0, -4/3), behind"])
        w.writerow(["bob" + MARKUP, "plane-example", "(5/3, 0, -4/3)" + HOSTILE])
        w.writerow(["cy", "plane-ex" + HOSTILE + MARKUP, "(5/3, 0, -4/3)"])
    return path


@pytest.mark.parametrize("plain", [[], ["--plain"]])
def test_batch_tables_show_student_names_answers_and_ids_escaped(hostile_batch, plain):
    result = run(["check", "--batch", str(hostile_batch), *plain])
    assert result.exit_code == 2, result.output  # a row that is not marked
    assert unsafe(result.stdout_bytes) == []
    assert unsafe(result.stderr_bytes) == []
    out = text(result.stdout)
    assert "ann\\x1b]0;PWNED\\x07\\x1b[2J\\x9b2J" in out
    assert "[/][link=http://evil.example]" in out.replace("\n", "")
    assert "\x1b]8;" not in out


def test_batch_json_escapes_c1_and_bidi_characters_too(hostile_batch):
    result = run(["check", "--batch", str(hostile_batch), "--json"])
    assert unsafe(result.stdout_bytes) == []
    report = json.loads(result.stdout)
    names = {r["cells"]["student"] for r in report["rows"]}
    assert "ann" + HOSTILE + MARKUP in names  # the data itself is kept exactly


SCENE = """name = "mirrors {bad}"
max_bounces = 2
ray = "(0, 1, 0) + t(1, 1, 0)"

[[object]]
name = "lower {bad}"
plane = "y = 0"
material = "mirror"

[[object]]
name = "upper {markup}"
plane = "y = 4"
material = "mirror"

[[object]]
name = "[/]"
plane = "x = 12"
material = "matte"
colour = [0.5, 0.5, 0.5]
"""


def _toml_escaped(text: str) -> str:
    return "".join(c if c.isprintable() and c not in '"\\' else f"\\u{ord(c):04x}" for c in text)


@pytest.mark.parametrize("mode", ["exact", "float", "adaptive"])
@pytest.mark.parametrize("plain", [[], ["--plain"]])
def test_trace_shows_scene_and_object_names_escaped_and_markup_as_text(tmp_path, mode, plain):
    scene = tmp_path / "s.toml"
    scene.write_text(
        SCENE.format(bad=_toml_escaped(HOSTILE), markup=_toml_escaped(MARKUP)), "utf-8"
    )
    result = run(["trace", str(scene), "--mode", mode, *plain])
    assert result.exit_code == 0, result.output
    assert unsafe(result.stdout_bytes) == []
    out = text(result.stdout)
    assert "\\x1b]0;PWNED\\x07\\x1b[2J\\x9b2J" in out
    assert "[/]" in out
    assert "\x1b]8;" not in result.stdout


def test_a_working_s_lines_are_shown_escaped(tmp_path):
    working = tmp_path / "w.txt"
    working.write_text(f"t = 2/3{HOSTILE}\nP = (5/3, 0, -4/3) {MARKUP}\n", "utf-8")
    result = run(["check", "plane-example", "--working", str(working)])
    assert unsafe(result.stdout_bytes) == []
    assert "t = 2/3\\x1b]0;PWNED\\x07" in text(result.stdout)
    assert "[/][link=http://evil.example]click[/link]" in text(result.stdout)


@pytest.mark.parametrize(
    "args",
    [
        ["generate", "plane-example", "--format", "md", "-o", "{name}.md"],
        ["check", "--sample", "{name}.csv"],
        ["export", "moodle", "plane-example", "-o", "{name}.xml"],
    ],
)
def test_output_names_in_wrote_messages_are_escaped(tmp_path, monkeypatch, args):
    monkeypatch.chdir(tmp_path)
    name = "out\x1b]0;PWNED\x07\u202e[b]"
    result = run([a.format(name=name) for a in args])
    assert result.exit_code == 0, result.output
    both = result.stdout_bytes + result.stderr_bytes
    assert unsafe(both) == []
    assert "out\\x1b]0;PWNED\\x07\\u202e[b]" in text(result.stdout + result.stderr)


@pytest.mark.parametrize("columns", ["0", "-5", "abc", "", " ", "99999999", "1e3", "٣"])
def test_a_width_of_zero_or_garbage_prints_at_80_columns(columns):
    result = run(["plane", "--ray", "(1, 0", "--plane", "z = 0"], COLUMNS=columns)
    assert result.exit_code == 2
    assert result.stderr.startswith("raysolve: error: --ray: unbalanced brackets")
    solved = run(
        ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0", "--plain"],
        COLUMNS=columns,
    )
    assert solved.exit_code == 0
    assert "t = 2/3" in text(solved.stdout)
    assert max(len(line) for line in solved.stdout.splitlines()) <= FALLBACK_WIDTH


def test_lines_of_zero_changes_nothing():
    result = run(
        ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"], LINES="0"
    )
    assert result.exit_code == 0 and "t = 2/3" in text(result.stdout)


def test_the_progress_bar_never_says_none_while_the_total_is_unknown(tmp_path):
    path = tmp_path / "class.csv"
    path.write_text('student,exercise,answer\nada,plane-example,"(5/3, 0, -4/3), behind"\n')
    result = run(["check", "--batch", str(path)])
    counts = set(re.findall(r"[0-9]+(?:/[0-9A-Za-z]+)? answers", text(result.stderr)))
    assert "None" not in result.stderr
    assert counts <= {"0 answers", "1 answers", "1/1 answers"} and counts


def test_xml_safe_leaves_a_document_that_xml_parses_and_shows_what_was_there():
    import xml.etree.ElementTree as ET

    from solver.errors import xml_safe

    every_c0 = "".join(chr(i) for i in range(32))
    text = f"a{every_c0}{HOSTILE}\ufffe\uffff\ud800z ≈ √2 \u2062"
    node = ET.fromstring(f"<p>{xml_safe(text)}</p>")
    assert node.text.startswith("a\\x00\\x01")
    assert "\\x1b]0;PWNED\\x07" in node.text and "\\u202e" in node.text
    assert "\\ufffe\\uffff\\ud800z ≈ √2 \u2062" in node.text  # maths and MathML's ⁢ kept
    assert "\t\n" in node.text  # XML allows them


def test_an_html_document_with_a_hostile_working_has_no_control_character(tmp_path):
    working = tmp_path / "w.txt"
    working.write_text(f"t = 2/3{HOSTILE}\x01\x02\nP = (5/3, 0, -4/3)\n", "utf-8")
    out = tmp_path / "doc.html"
    result = run(["generate", "plane-example", "--working", str(working), "-o", str(out)])
    assert result.exit_code == 0, result.output
    html = out.read_text("utf-8")
    assert [c for c in set(html) if not c.isprintable() and c not in "\n\t\u2062"] == []
    assert "t = 2/3\\x1b]0;PWNED\\x07\\x1b[2J\\x9b2J" in html


@pytest.mark.parametrize("columns", ["0", "abc", "-1"])
def test_help_at_a_width_of_zero_or_garbage_is_printed_at_80_columns(columns):
    # no FORCE_COLOR here: typer reads it once, when its help module is first imported
    result = runner.invoke(app, ["plane", "--help"], env={"COLUMNS": columns})
    assert result.exit_code == 0
    assert "--ray" in text(result.stdout)
    assert max(len(line) for line in text(result.stdout).splitlines()) == FALLBACK_WIDTH
