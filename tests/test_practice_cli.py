"""``raysolve practice``: exit codes, the terminal list, sheets, answer keys and JSON."""

from __future__ import annotations

import json

import pytest
import typer
from typer.testing import CliRunner

from solver.cli.practice import register


@pytest.fixture(scope="module")
def app() -> typer.Typer:
    app = typer.Typer()

    @app.callback()
    def _main() -> None:
        """raysolve (test)."""

    register(app)
    return app


@pytest.fixture()
def run(app, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("COLUMNS", "200")

    def invoke(*args: str):
        return CliRunner().invoke(app, ["practice", *args])

    return invoke


def test_terminal_list(run):
    res = run("sphere", "--count", "2", "--seed", "42", "--plain")
    assert res.exit_code == 0, res.output
    assert res.output == (
        "Practice set: a ray and a sphere, notes level, seed 42\n"
        "\n"
        "1. practice-sphere-notes-s42-1\n"
        "   Find where the ray P = (6, 2, -2) + t(-2, 1, 1) intersects the sphere "
        "x^2 + y^2 + z^2 = 20.\n"
        "\n"
        "2. practice-sphere-notes-s42-2\n"
        "   Find where the ray P = (-5, 3, -8) + t(1, -1, 1) intersects the sphere "
        "x^2 + y^2 + z^2 = 29.\n"
        "\n"
        "Check an answer with: raysolve check ID ANSWER\n"
    )


def test_student_variant_in_the_heading_and_ids(run):
    res = run("plane", "-n", "1", "--seed", "3", "--level", "easy", "--student", "Ada Byron")
    assert res.exit_code == 0, res.output
    assert "for Ada Byron" in res.output
    assert "practice-plane-easy-s3-1-ada-byron" in res.output


def test_json(run):
    res = run("reflect", "--count", "1", "--seed", "2024", "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.output)
    assert data["kind"] == "reflect" and data["seed"] == 2024 and data["student"] is None
    (item,) = data["problems"]
    assert item["id"] == "practice-reflect-notes-s2024-1"
    assert item["input"] == {
        "direction": "(1/sqrt(3), 1/sqrt(3), 1/sqrt(3))",
        "mirror": "y + z = 0",
    }
    assert set(item["answer"]) == {"normal", "reflected"}


def test_without_a_seed_the_seed_is_shown(run):
    res = run("box", "--count", "1", "--json")
    assert res.exit_code == 0
    data = json.loads(res.output)
    seed = data["seed"]
    assert data["problems"][0]["id"].startswith(f"practice-box-notes-s{seed}-1")


def test_plain_text_answer_key(run, tmp_path):
    res = run("plane", "--count", "2", "--seed", "42", "--answers", "key.txt")
    assert res.exit_code == 0, res.output
    text = (tmp_path / "key.txt").read_text(encoding="utf-8")
    assert text.startswith("Answer key: a ray and a plane, notes level, seed 42\n")
    assert "1. practice-plane-notes-s42-1" in text
    assert "t = 3\npoint = (10, 7, -10)\nside = behind" in text
    assert "Collect the terms in t:" in text


def test_existing_files_are_kept_without_force(run, tmp_path):
    (tmp_path / "key.txt").write_text("mine", encoding="utf-8")
    res = run("plane", "--seed", "1", "--answers", "key.txt")
    assert res.exit_code == 2
    assert "key.txt already exists; pass --force to overwrite it" in res.output
    assert (tmp_path / "key.txt").read_text(encoding="utf-8") == "mine"
    res = run("plane", "--seed", "1", "--answers", "key.txt", "--force")
    assert res.exit_code == 0
    assert (tmp_path / "key.txt").read_text(encoding="utf-8").startswith("Answer key")


@pytest.mark.parametrize("fmt", ["md", "tex", "html"])
def test_problem_sheet_formats(run, fmt):
    res = run("sphere", "--count", "1", "--seed", "42", "--format", fmt)
    assert res.exit_code == 0, res.output
    assert "practice-sphere-notes-s42-1" in res.output
    marker = {"md": "$x^{2} + y^{2} + z^{2} = 20$", "tex": "\\begin{enumerate}", "html": "<math"}
    assert marker[fmt] in res.output


def test_sheet_and_answer_key_documents(run, tmp_path):
    pytest.importorskip("solver.render.documents")
    res = run(
        "box", "-n", "2", "--seed", "1", "-o", "sheet.html", "--answers", "key.tex", "--no-diagrams"
    )
    assert res.exit_code == 0, res.output
    sheet = (tmp_path / "sheet.html").read_text(encoding="utf-8")
    key = (tmp_path / "key.tex").read_text(encoding="utf-8")
    assert sheet.startswith("<!DOCTYPE html>") and "practice-box-notes-s1-2" in sheet
    assert "\\documentclass" in key and "practice-box-notes-s1-2" in key


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("cone",), "'cone' is not one of"),
        (("plane", "--level", "medium"), "Invalid value for '--level'"),
        (("plane", "--count", "0"), "Invalid value for '--count'"),
        (("plane", "--seed", "-1"), "Invalid value for '--seed'"),
        (("plane", "--student", "!!"), "a student's name needs at least one letter or digit"),
        (("plane", "--json", "--format", "md"), "--json prints the set"),
        (("plane", "-o", "a.md", "--answers", "a.md"), "a.md would be written twice: rename -o"),
    ],
)
def test_bad_input_exits_2(run, args, message):
    res = run(*args)
    assert res.exit_code == 2
    assert message in res.output


@pytest.mark.parametrize(
    ("sheet", "key", "twice"),
    [
        ("a.md", "a.md", "a.md"),
        ("a.md", "./sub/../a.md", "sub/../a.md"),
        ("x-fig1.png", "x.md", "x-fig1.png"),  # the key's diagram, found as it is written
        ("k.txt", "k.txt", "k.txt"),
    ],
)
def test_one_file_named_twice_is_one_sentence_and_nothing_is_written(
    run, tmp_path, sheet, key, twice
):
    (tmp_path / "sub").mkdir()
    res = run("sphere", "-n", "2", "--seed", "1", "-o", sheet, "--answers", key)
    assert (res.exit_code, res.output) == (
        2,
        f"raysolve: error: {twice} would be written twice: rename -o or --answers\n",
    )
    assert [p.name for p in tmp_path.iterdir()] == ["sub"]


def test_one_file_named_twice_is_said_before_it_is_said_to_exist(run, tmp_path):
    (tmp_path / "a.md").write_text("mine", encoding="utf-8")
    res = run("plane", "-o", "a.md", "--answers", "a.md", "--force")
    assert res.output == "raysolve: error: a.md would be written twice: rename -o or --answers\n"
    assert (tmp_path / "a.md").read_text(encoding="utf-8") == "mine"


def test_a_students_sheet_and_key_say_whose_they_are(run, tmp_path):
    res = run(
        "sphere", "-n", "1", "--seed", "42", "--student", "Ada Byron",
        "-o", "sheet.md", "--answers", "key.tex", "--no-diagrams",
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    sheet = (tmp_path / "sheet.md").read_text(encoding="utf-8")
    key = (tmp_path / "key.tex").read_text(encoding="utf-8")
    assert sheet.startswith("# Practice: a ray and a sphere, notes level, seed 42, for Ada Byron\n")
    assert "\\section*{Answer key: a ray and a sphere, notes level, seed 42, for Ada Byron}" in key
    res = run("sphere", "-n", "1", "--seed", "42", "--format", "md")
    assert res.output.startswith("# Practice: a ray and a sphere, notes level, seed 42\n")


def test_a_format_that_contradicts_the_files_ending_is_refused_before_anything_is_written(
    run, tmp_path
):
    res = run("plane", "--seed", "1", "--format", "md", "-o", "sheet.tex", "--answers", "k.md")
    assert res.exit_code == 2
    assert res.stderr == (
        "raysolve: error: --format md does not match the file sheet.tex, whose ending .tex means "
        "LaTeX: leave out --format or change the ending\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == []
    res = run("plane", "--seed", "1", "--format", "tex", "-o", "sheet.tex")
    assert res.exit_code == 0 and (tmp_path / "sheet.tex").read_text("utf-8").startswith("\\")


def test_a_long_question_wraps_under_itself_and_never_inside_its_maths():
    from solver.practice.sheet import _wrapped

    text = (
        "Determine if the ray P = (11, 3, −5) + t(0, 3/2, 2/3) intersects the box defined by "
        "the planes x = 0, x = 8, y = 0, y = 8, z = 0, z = −7, and if so, determine the points."
    )
    assert _wrapped(text, 40) == [
        "Determine if the ray",
        "P = (11, 3, −5) + t(0, 3/2, 2/3)",
        "intersects the box defined by the planes",
        "x = 0, x = 8, y = 0, y = 8, z = 0,",
        "z = −7, and if so, determine the points.",
    ]
    assert " ".join(_wrapped(text, 40)) == text
