"""The options every solving command shares: --mode, --check, --format/-o/--force, --plot."""

import json
from pathlib import Path

from typer.testing import CliRunner

from solver.cli.app import app

SPHERE = ["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", "x^2 + y^2 + z^2 = 5"]
TANGENT = ["sphere", "--ray", "(-3, 2, 1) + t(1, 0, 0)", "--sphere", "x^2 + y^2 + z^2 = 5"]
TENTH_TANGENT = [
    *("sphere", "--ray", "(-3, 0.1, 0) + t(1, 0, 0)"),
    *("--sphere", "x^2 + y^2 + z^2 = 0.01"),
]


def run(*args: str):
    return CliRunner().invoke(app, list(args))


def test_mode_float_gives_floats_and_says_so():
    out = json.loads(run(*SPHERE, "--mode", "float", "--json").output)
    assert out["mode"] == {
        "mode": "float",
        "fell_back": False,
        "reason": None,
        "bound": None,
        "uncertain": [],
    }
    assert [r["t_float"] for r in out["roots"]] == [1.0, 2.0]
    assert out["steps"][0]["key"] == "mode-float"


def test_mode_adaptive_falls_back_to_exact_on_a_tangent_no_interval_decides():
    # 0.1 is no binary fraction: at every precision the discriminant's interval holds 0
    out = json.loads(run(*TENTH_TANGENT, "--mode", "adaptive", "--json").output)
    assert out["mode"] == {
        "mode": "adaptive",
        "fell_back": True,
        "reason": "tangent",
        "bound": None,
    }
    assert (out["status"], out["roots"][0]["t"]) == ("tangent", "3")
    view = run(*TENTH_TANGENT, "--mode", "adaptive").output
    assert "too close to 0 to tell a tangent" in view


def test_mode_adaptive_decides_an_exact_tangent_in_intervals():
    # whole numbers: the 106-bit intervals compute the discriminant exactly, an exact 0
    out = json.loads(run(*TANGENT, "--mode", "adaptive", "--json").output)
    mode = out["mode"]
    assert (mode["fell_back"], mode["reason"], mode["rung"]) == (False, None, "interval-106")
    assert 0 < mode["bound"] < 1e-15
    assert (out["status"], out["roots"][0]["t"]) == ("tangent", "3.0000000000000000")
    view = run(*TANGENT, "--mode", "adaptive").output
    assert "so the ray was solved again in intervals\nof 106 bits" in view


def test_mode_adaptive_certain_case_has_a_bound():
    out = json.loads(run(*SPHERE, "--mode", "adaptive", "--json").output)
    assert out["mode"]["fell_back"] is False and 0 < out["mode"]["bound"] < 1e-12
    assert out["status"] == "two"


def test_check_right_and_wrong_exit_codes():
    right = run(*SPHERE, "--check", "(-1, 2, 0), (-2, 1, 0)", "--json")
    assert right.exit_code == 0
    verdict = json.loads(right.output)
    assert (verdict["correct"], verdict["score_exact"]) == (True, "1")
    wrong = run(*SPHERE, "--check", "(-1, 2, 0)")
    assert wrong.exit_code == 1
    assert "(−2, 1, 0) (t = 1) is missing" in wrong.output


def test_check_unreadable_answer_is_exit_2():
    result = run(*SPHERE, "--check", "(-1, 2")
    assert result.exit_code == 2
    assert result.output.startswith("raysolve: error: ")


def test_format_md_to_stdout_has_the_working_in_latex():
    result = run(*SPHERE, "--format", "md", "--no-diagrams")
    assert result.exit_code == 0
    assert "2 t^{2} - 6 t + 4 &= 0" in result.output
    assert "$$" in result.output


def test_output_without_format_is_refused(tmp_path):
    target = tmp_path / "x.md"
    result = run(*SPHERE, "-o", str(target))
    assert result.exit_code == 2
    assert "--output needs --format md, tex or html" in result.output
    assert not target.exists()


def test_format_to_a_file_never_overwrites_without_force(tmp_path):
    target = tmp_path / "sphere.html"
    assert run(*SPHERE, "--format", "html", "-o", str(target), "--no-diagrams").exit_code == 0
    first = target.read_text()
    assert "<math" in first
    target.write_text("my own notes")
    again = run(*SPHERE, "--format", "html", "-o", str(target))
    assert again.exit_code == 2
    assert "already exists; pass --force to overwrite it" in again.output
    assert target.read_text() == "my own notes"
    assert run(*SPHERE, "--format", "html", "-o", str(target), "--force").exit_code == 0
    assert target.read_text() != "my own notes"


def test_plot_writes_a_png(tmp_path):
    target = Path(tmp_path) / "sphere.png"
    result = run(*SPHERE, "--plot", str(target))
    assert result.exit_code == 0, result.output
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_normal_is_always_exact():
    result = run("normal", "--sphere", "x^2+y^2+z^2=25", "--point", "(0,3,4)", "--mode", "float")
    assert result.exit_code == 2
    assert "No such option: --mode" in result.output


def test_reflect_off_a_normal_in_every_mode():
    for mode in ("exact", "float", "adaptive"):
        result = run("reflect", "--direction", "(1, 1, 0)", "--normal", "(0, 1, 0)", "--mode", mode)
        assert result.exit_code == 0, result.output
        assert result.output.startswith(
            "Reflect light travelling along (1, 1, 0) off a mirror with normal (0, 1, 0)"
        )


def test_options_that_need_another_say_so():
    result = run(*SPHERE, "--tolerance", "0.01")
    assert (result.exit_code, result.output.strip()) == (
        2,
        "raysolve: error: --tolerance goes with --check ANSWER",
    )
    result = run(*SPHERE, "--no-diagrams")
    assert (result.exit_code, result.output.strip()) == (
        2,
        "raysolve: error: --no-diagrams goes with --format md, tex or html",
    )


def test_nothing_is_written_when_the_answer_cannot_be_read(tmp_path):
    picture = tmp_path / "z.png"
    result = run(*SPHERE, "--plot", str(picture), "--check", "t = 1, (")
    assert result.exit_code == 2
    assert not picture.exists()


def test_an_existing_output_is_refused_before_the_picture_is_drawn(tmp_path):
    picture, doc = tmp_path / "z.png", tmp_path / "doc.md"
    doc.write_text("mine")
    result = run(*SPHERE, "--plot", str(picture), "--format", "md", "-o", str(doc))
    assert result.exit_code == 2
    assert "doc.md already exists; pass --force to overwrite it" in result.output
    assert not picture.exists() and doc.read_text() == "mine"


def test_check_and_format_together_are_refused():
    result = run(*SPHERE, "--check", "(-2, 1, 0)", "--format", "md")
    assert result.exit_code == 2
    assert "--check prints a verdict; leave out --format" in result.output


def test_json_and_format_together_are_refused_with_one_json_error(tmp_path):
    doc = tmp_path / "doc.md"
    result = run(*SPHERE, "--json", "--format", "md", "-o", str(doc))
    assert result.exit_code == 2
    assert json.loads(result.stdout) == {
        "error": {
            "message": "--json prints the solution as JSON; leave out --format (or --json)",
            "where": None,
        }
    }
    assert not doc.exists()
