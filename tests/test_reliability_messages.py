"""Every error is one line on stderr with exit code 2 — typer's usage errors, output paths the
OS refuses, bytes that are not UTF-8, control characters — and with --json also one JSON
error object on stdout. ``--debug`` is taken anywhere on the line."""

from __future__ import annotations

import json
import os

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

runner = CliRunner()
RAY, PLANE = "(1, 0, 0) + t(1, 0, -2)", "x + 2y - z - 3 = 0"


def run(*args: str):
    return runner.invoke(app, list(args))


def one_line(result, message: str) -> None:
    assert result.exit_code == 2, (result.exit_code, result.output)
    assert result.stderr == f"raysolve: error: {message}\n"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["plane", "--ray", RAY, "--plane", PLANE, "--check", "t=1", "--tolerance", "abc"],
            "Invalid value for '--tolerance': 'abc' is not a valid float. "
            "(raysolve plane --help shows what it takes)",
        ),
        (
            ["plane", "--ray", RAY, "--plane", PLANE, "--mode", "fast"],
            "Invalid value for '--mode': 'fast' is not one of 'exact', 'float', 'adaptive'. "
            "(raysolve plane --help shows what it takes)",
        ),
        (
            ["plane", "--ray", RAY],
            "Missing option '--plane'. (raysolve plane --help shows what it takes)",
        ),
        (
            ["plane", "--ray", RAY, "--plane", PLANE, "--colour"],
            "No such option: --colour (raysolve plane --help shows what it takes)",
        ),
        (
            ["plne"],
            "No such command 'plne'. Did you mean 'plane'? (raysolve --help shows what it takes)",
        ),
        (
            ["exercise", "shw", "x"],
            "No such command 'shw'. Did you mean 'show'? (raysolve exercise --help shows what it "
            "takes)",
        ),
    ],
)
def test_typer_usage_errors_are_one_line_and_exit_2(args, message):
    one_line(run(*args), message)


def test_a_usage_error_with_json_is_also_a_json_error_object():
    result = run("plane", "--ray", RAY, "--plane", PLANE, "--mode", "fast", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout) == {
        "error": {
            "message": "Invalid value for '--mode': 'fast' is not one of 'exact', 'float', "
            "'adaptive'. (raysolve plane --help shows what it takes)",
            "where": {"input": "--mode"},
        }
    }


def test_a_parse_error_with_json_says_where():
    result = run("plane", "--ray", "(1, 0, 0) + t(1, 0, -2", "--plane", PLANE, "--json")
    assert result.exit_code == 2
    error = json.loads(result.stdout)["error"]
    assert error["where"] == {"input": "--ray", "column": 14}
    assert error["message"].startswith("--ray: unbalanced brackets")
    assert result.stderr.startswith(f"raysolve: error: {error['message']}\n")


def test_a_scene_error_with_json_gives_the_file_and_line(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text('ray = "(0, 1, 5) + t(0, 0, -1)"\n[[objects]]\nplane = "y = 0"\n', "utf-8")
    result = run("trace", str(scene), "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout) == {
        "error": {
            "message": "s.toml:2: a scene has no [[objects]] table (did you mean [[object]]? it "
            "has [[object]], [[light]], [material.NAME], [camera], [ray])",
            "where": {"file": "s.toml", "line": 2},
        }
    }


def test_a_command_that_prints_its_own_json_error_prints_only_that():
    result = run("check", "plane-example", "(1, 2", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout)["error"].startswith("unbalanced brackets")  # one object


def test_debug_is_taken_anywhere_on_the_line(tmp_path):
    missing = str(tmp_path / "deep.toml")
    for args in (["trace", missing, "--debug"], ["--debug", "trace", missing]):
        one_line(run(*args), f"{missing}: cannot read the scene file (No such file or directory)")


def test_debug_after_the_command_shows_an_internal_error_s_traceback(monkeypatch):
    from solver.cli import solve

    def broken(*args, **kwargs):
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(solve, "solve_text", broken)
    plain = run("plane", "--ray", RAY, "--plane", PLANE)
    one_line(plain, "internal error (ZeroDivisionError: a bug); run with --debug for the details")
    debug = run("plane", "--ray", RAY, "--plane", PLANE, "--debug")
    assert isinstance(debug.exception, ZeroDivisionError)


def test_control_characters_from_the_input_are_shown_escaped():
    result = run("plane", "--ray", "(1, 0, 0) + t(1, 0, \x1b[31m)", "--plane", PLANE)
    assert result.exit_code == 2
    assert "\x1b" not in result.output
    assert result.stderr == (
        "raysolve: error: --ray: a control character (U+001B) at column 21; delete it: it is not "
        "part of any number, letter or sign\n"
        "  (1, 0, 0) + t(1, 0, \\x1b[31m)\n"
        "                      ^\n"
    )


def test_a_line_break_and_a_bidi_override_cannot_break_or_reorder_the_message():
    result = run("exercise", "show", "plane\n-example\u202e")
    assert result.exit_code == 2
    assert result.stderr.count("\n") == 1 and "\u202e" not in result.stderr
    assert "plane\\n-example\\u202e" in result.stderr


def test_bytes_that_are_not_utf8_are_refused_in_one_line():
    undecodable = b"Ada \xff".decode("utf-8", "surrogateescape")  # as Python gets it from argv
    one_line(
        run("generate", "plane-example", "--title", undecodable),
        "the text Ada \\xff given for --title has the byte 0xff at character 5, which is not "
        "UTF-8: raysolve reads UTF-8 text",
    )


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_output_to_a_folder_says_it_is_a_folder_even_with_force(here):
    (here / "adir").mkdir()
    for force in ([], ["--force"]):
        one_line(
            run(
                "generate",
                "plane-example",
                "--format",
                "html",
                "--no-diagrams",
                "-o",
                "adir",
                *force,
            ),
            "adir is a folder, not a file: give a file name such as adir/out.html",
        )


@pytest.mark.parametrize(
    ("target", "message"),
    [
        ("/proc/x.html", "cannot write /proc/x.html: /proc does not take new files"),
        ("nowhere/x.html", "cannot write nowhere/x.html: the folder nowhere does not exist"),
        (
            "n" * 300 + ".html",
            f"cannot write {'n' * 60}…{'n' * 35}.html: the file name is too long",
        ),
    ],
)
def test_an_output_path_the_system_refuses_is_one_line(here, target, message):
    one_line(run("generate", "plane-example", "--format", "html", "-o", target), message)
    assert [p.name for p in here.iterdir()] == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write into a read-only folder")
def test_a_folder_that_cannot_be_written_is_one_line(here):
    locked = here / "locked"
    locked.mkdir(mode=0o555)
    one_line(
        run("generate", "plane-example", "--format", "html", "-o", "locked/x.html"),
        "cannot write locked/x.html: the folder locked cannot be written to",
    )


def test_a_terminal_that_cannot_show_the_maths_is_told_what_to_do():
    ascii_runner = CliRunner(charset="ascii")
    result = ascii_runner.invoke(app, ["plane", "--ray", RAY, "--plane", PLANE])
    assert result.exit_code == 2
    assert result.stderr.startswith(
        "raysolve: error: this terminal's encoding (ascii) cannot show "
    )
    assert result.stderr.endswith(
        ": use --plain for plain ASCII, write a file with -o, or set PYTHONIOENCODING=utf-8\n"
    )
    plain = ascii_runner.invoke(app, ["plane", "--ray", RAY, "--plane", PLANE, "--plain"])
    assert plain.exit_code == 0, plain.output
    as_json = ascii_runner.invoke(app, ["plane", "--ray", RAY, "--plane", PLANE, "--json"])
    assert as_json.exit_code == 0 and json.loads(as_json.stdout)["kind"] == "plane"


def test_raysolve_alone_shows_the_help_and_exits_2():
    result = run()
    assert result.exit_code == 2
    assert "Usage: raysolve [OPTIONS] COMMAND [ARGS]..." in result.stdout
    assert result.stderr == ""
