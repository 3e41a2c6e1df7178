"""raysolve tutor from the command line: piped lines get their verdicts as they are read, the
commands work, --plain is ASCII, --transcript writes JSON lines, bad input is one line, exit 2."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.registry import SHAPES

PLANE = ["tutor", "--ray", SHAPES["plane"].ray, "--plane", SHAPES["plane"].example]


def run(*args: str, input: str = ""):
    return CliRunner().invoke(app, list(args), input=input)


def test_piped_lines_get_a_verdict_each_and_the_session_ends_with_the_answer():
    lines = [
        "x = 1 + t, y = 0, z = -2t",
        "(1 + t) + 2(0) - (-2t) - 3 = 0",
        "t = 2/3",
        "P = (5/3, 0, -4/3)",
        "n.v = 3",
        "so it hits from behind",
        "this line is never read",
    ]
    result = run("tutor", "plane-example", "--plain", input="\n".join(lines) + "\n")
    assert result.exit_code == 0, result.output
    out = result.output.splitlines()
    verdicts = [ln for ln in out if ln[:1].isdigit()]
    right = "follows: Right: this is true of the problem."
    assert verdicts == [f"1 {right}", f"2 {right}", "3 follows: Same solutions as line 2."] + [
        f"{n} {right}" for n in (4, 5, 6)
    ]
    assert "Your working states the answer." in out
    assert "Lines that follow: 6 of 6." in out
    assert "Score: 1 (the answer 1, hints cost 0)." in out
    assert out[-1] == "Full marks."
    assert result.output.isascii()


def test_the_commands_hint_why_show_and_quit():
    result = run("tutor", "plane-example", "--plain", input="3t = 3\nwhy\nhint\nhint\nshow\nquit\n")
    assert result.exit_code == 1  # ended before the answer
    out = result.output.splitlines()
    assert "1 wrong: 3t = 3 is not where the ray meets the plane: that is -2 + 3t = 0." in out
    assert "Line 1: 3t = 3 is not where the ray meets the plane: that is -2 + 3t = 0." in out
    assert any(ln.startswith("Hint (what to do): ") for ln in out)
    assert any(ln.startswith("Hint (how): ") for ln in out)
    assert "  1 wrong    3t = 3" in out
    assert "Session ended before the answer." in out
    assert "Slips: 1, at line 1." in out


def test_answer_shows_the_solution_beside_the_students_working():
    result = run("tutor", "plane-example", "--plain", input="x = 1 + t\nanswer\n")
    out = result.output.splitlines()
    assert result.exit_code == 1
    assert "The solution, beside your working:" in out
    row = next(ln for ln in out if ln.strip().startswith("x = 1 + t ") or ln.strip() == "x = 1 + t")
    assert row.split() == ["x", "=", "1", "+", "t", "x", "=", "1", "+", "t"]


def test_only_hints_end_the_session_and_the_summary_says_so():
    result = run("tutor", "normal-example-1", "--plain", input="hint\n" * 30)
    assert result.exit_code == 0
    assert "The answer was reached by bottom-out hints." in result.output.splitlines()


def test_a_typed_problem_and_a_question_start_sessions():
    typed = run(*PLANE, "--plain", input="x = 1 + t, y = 0, z = -2t\n")
    assert typed.output.splitlines()[0] == (
        "Where does the ray P = (1, 0, 0) + t(1, 0, -2) meet the plane x + 2y - z - 3 = 0?"
    )
    assert "1 follows: Right: this is true of the problem." in typed.output.splitlines()
    question = "Find where the ray P = (-3, 0, 0) + t(1, 1, 0) meets the sphere x^2+y^2+z^2 = 5."
    asked = run("tutor", question, "--plain", input="(-3 + t)^2 + t^2 = 5\n")
    assert "1 follows: Right: this is true of the problem." in asked.output.splitlines()


def test_reflect_and_normal_sessions_from_options():
    off = run(
        "tutor", "--ray", "(5, 1, 1) + t(-1, -1, -1)", "--sphere", "x^2 + y^2 + z^2 = 16",
        "--reflect", "--plain", input="(5 - t)^2 + (1 - t)^2 + (1 - t)^2 = 16\n",
    )  # fmt: skip
    assert "1 follows: Right: this is true of the problem." in off.output.splitlines()
    normal = run(
        "tutor", "--sphere", "x^2 + y^2 + z^2 = 25", "--point", "(0, 3, 4)", "--plain",
        input="n = (0, 3, 4)\nn = (0, 3/5, 4/5)\n",
    )  # fmt: skip
    assert normal.exit_code == 0, normal.output


def test_the_transcript_is_json_lines_in_the_words_of_check_working_json(tmp_path):
    path = tmp_path / "session.jsonl"
    run("tutor", "plane-example", "--transcript", str(path), input="x = 1 + t\nhint\n3t = 3\n")
    events = [json.loads(line) for line in path.read_text("utf-8").splitlines()]
    assert [e["event"] for e in events] == ["line", "hint", "line", "summary"]
    assert events[0] == {
        "event": "line",
        "line": 1,
        "text": "x = 1 + t",
        "verdict": "follows",
        "why": "Right: this is true of the problem.",
        "step": "parametric",
        "mistakes": [],
    }
    assert events[1]["level"] == "pointing"
    assert events[2]["verdict"] == "wrong" and len(events[2]["mistakes"]) == 1
    assert events[3]["slips"] == [2] and events[3]["done"] is False


def test_a_course_file_sets_what_hints_cost(tmp_path):
    course = tmp_path / "course.toml"
    course.write_text("[tutor]\nhints = { pointing = 0.25 }\n", encoding="utf-8")
    lines = "hint\nx = 1 + t, y = 0, z = -2t\nt = 2/3\nP = (5/3, 0, -4/3)\nso it hits from behind\n"
    result = run("tutor", "plane-example", "--plain", "--course", str(course), input=lines)
    assert "Score: 3/4 (the answer 1, hints cost 1/4)." in result.output.splitlines()
    checked = run("check", "plane-example", "(5/3, 0, -4/3), behind", "--course", str(course))
    assert checked.exit_code == 0  # check reads the same file


def _one_line_error(result, message: str) -> None:
    assert result.exit_code == 2
    assert result.output.splitlines() == [f"raysolve: error: {message}"]


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    _one_line_error(
        run("tutor", "--ray", "(0, 0, 0) + t(0, 0, 0)", "--plane", "z = 1"),
        "--ray: the ray's direction is the zero vector (0, 0, 0): it goes nowhere",
    )
    _one_line_error(
        run("tutor"),
        "give the tutor a problem: an exercise id (raysolve exercise list), a question in "
        "quotes, or --ray with a shape",
    )
    _one_line_error(
        run("tutor", "plane-example", "--ray", "(0, 0, 0) + t(1, 0, 0)"),
        "give the tutor one problem: an id or a question, or the options, not both",
    )
    bad = tmp_path / "bad.toml"
    bad.write_text("[tutor]\nhints = { hard = 1 }\n", encoding="utf-8")
    _one_line_error(
        run("tutor", "plane-example", "--course", str(bad)),
        f"{bad}: [tutor]: there is no hint level 'hard'; the levels are pointing, teaching, "
        "bottom-out",
    )
    _one_line_error(
        run("tutor", "plane-example", "--transcript", str(tmp_path / "no" / "s.jsonl")),
        f"cannot write {tmp_path / 'no' / 's.jsonl'}: the folder {tmp_path / 'no'} does not exist",
    )
    result = run("tutor", "nosuch-exercise")
    assert result.exit_code == 2 and len(result.output.splitlines()) == 1


def test_the_help_shows_an_example():
    result = run("tutor", "--help")
    assert result.exit_code == 0
    assert "Examples: printf" in result.output


def _piped_transcripts():
    """(printf's text, the raysolve command, expected lines, exit code) of docs/tutor.md."""
    import re
    import shlex
    from pathlib import Path

    page = (Path(__file__).parent.parent / "docs" / "tutor.md").read_text("utf-8")
    for block in re.findall(r"```console\n(.*?)```", page, flags=re.S):
        lines = block.rstrip("\n").splitlines()
        printf, command = lines[0].removeprefix("$ ").split(" | ", 1)
        code = 0
        if re.fullmatch(r"\(exit code \d+\)", lines[-1]):
            code = int(lines[-1][11:-1])
            lines = lines[:-1]
        text = shlex.split(printf)[1].replace("\\n", "\n")
        yield text, shlex.split(command)[1:], [ln.rstrip() for ln in lines[1:]], code


def test_the_transcripts_of_docs_tutor_are_the_real_output(monkeypatch):
    monkeypatch.setenv("COLUMNS", "100")
    found = list(_piped_transcripts())
    assert len(found) == 4
    for text, args, expected, code in found:
        result = run(*args, input=text)
        assert result.exit_code == code, args
        assert [ln.rstrip() for ln in result.output.rstrip("\n").splitlines()] == expected, args


def test_check_marks_a_transcript_as_the_working_it_holds(tmp_path):
    path = tmp_path / "session.jsonl"
    typed = "x = 1 + t, y = 0, z = -2t\n3t = 3\nhint\nt = 1\nP = (2, 0, -2)\nso it hits from behind"
    run("tutor", "plane-example", "--transcript", str(path), input=typed)
    events = [json.loads(line) for line in path.read_text("utf-8").splitlines()]
    lines = [e for e in events if e["event"] == "line"]
    checked = run("check", "plane-example", "--working", str(path), "--json")
    got = json.loads(checked.output)["lines"]
    assert got == [
        {k: e[k] for k in ("line", "text", "verdict", "why", "step", "mistakes")} for e in lines
    ]
    assert json.loads(checked.output)["first_wrong"] == 2
    batch = tmp_path / "class.csv"
    cell = path.read_text("utf-8").replace('"', '""')
    batch.write_text(
        f'student,exercise,answer,working\nada,plane-example,"(2, 0, -2), behind","{cell}"\n',
        encoding="utf-8",
    )
    report = run("check", "--batch", str(batch), "--json")
    row = json.loads(report.output)["rows"][0]
    assert row["working"]["first_wrong"] == 2, row


def test_hostile_lines_are_not_read_and_the_session_goes_on():
    lines = ["HINT", "x" * 5000, "\x00\x01", "1/0 = t", "t = 10^10^10", "(" * 40 + "t" + ")" * 40]
    result = run("tutor", "plane-example", "--plain", input="\n".join([*lines, "x = 1 + t"]) + "\n")
    assert result.exit_code == 1
    out = result.output.splitlines()
    assert out[2].startswith("Hint (what to do): ")  # commands in any case
    verdicts = [ln.split(":", 1)[0] for ln in out if ln[:1].isdigit()]
    assert verdicts == [f"{n} not read" for n in range(1, 6)] + ["6 follows"]
    assert "Lines not read: 5." in out


def test_a_session_left_with_a_wrong_answer_says_the_answer_is_not_yet_right():
    lines = ["hint", "hint", "hint", "n = (0, 1, 0)", "L = (1, 1, 1)/sqrt3", "n.L = 1/sqrt3"]
    lines.append("R = (-1/sqrt3, 1/sqrt3, -1/sqrt3)")
    result = run("tutor", "reflect-example", "--plain", input="\n".join(lines) + "\n")
    out = result.output.splitlines()
    assert result.exit_code == 1
    assert "Session ended: the answer your working states is not yet right." in out
    assert "Session ended before the answer." not in out
    assert "Answer: R = (-1/sqrt3, 1/sqrt3, -1/sqrt3)." in out


@pytest.mark.parametrize(
    ("typed", "starts"),
    [
        ("Hint?", "Hint (what to do): "),
        ("hint!", "Hint (what to do): "),
        ("HINT.", "Hint (what to do): "),
        (" hint ? ", "Hint (what to do): "),
        ("Stuck?!", "Hint (what to do): "),
        ("hint please?", "Hint (what to do): "),
        ("Help?", "Commands"),
        ("??", "Commands"),
    ],
)
def test_a_short_request_with_punctuation_is_the_command_not_a_note(typed, starts):
    result = run("tutor", "plane-example", "--plain", input=typed + "\n")
    out = result.output.splitlines()
    assert out[2].startswith(starts), out
    assert not any("A note" in ln for ln in out)
