"""The rough edges a new user hit (issue 15): each one gone, and kept gone."""

import json
import sys

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

SPHERE = ["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", "x^2 + y^2 + z^2 = 5"]


# ----- --plot without matplotlib (a plain `pip install .`) ------------------------------------

NO_MATPLOTLIB = (
    "raysolve: error: --plot needs matplotlib, which is not installed: "
    "pip install 'raysolve[plot]'\n"
)


def _without_matplotlib(monkeypatch):
    """As if matplotlib were not installed: every import of it fails."""

    for name in [n for n in sys.modules if n == "matplotlib" or n.startswith("matplotlib.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.delitem(sys.modules, "solver.render.plot", raising=False)
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib -> ImportError


@pytest.mark.parametrize(
    "args",
    [
        [*SPHERE, "--plot", "p.png"],
        [*SPHERE, "--plot", "p.png", "--json"],
        ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "z = 0", "--plot", "p.png"],
        ["normal", "--sphere", "x^2 + y^2 + z^2 = 25", "--point", "(0, 3, 4)", "--plot", "n.png"],
    ],
)
def test_plot_without_matplotlib_says_how_to_install_it(args, monkeypatch, tmp_path):
    _without_matplotlib(monkeypatch)
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2
    assert result.stderr.endswith(NO_MATPLOTLIB)
    assert "internal error" not in result.output
    if "--json" in args:  # the same message as a JSON error object on stdout
        message = NO_MATPLOTLIB.removeprefix("raysolve: error: ").rstrip("\n")
        assert json.loads(result.stdout) == {"error": {"message": message, "where": None}}
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_an_svg_plot_needs_no_matplotlib(monkeypatch, tmp_path):
    _without_matplotlib(monkeypatch)
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, [*SPHERE, "--plot", "p.svg"])
    assert result.exit_code == 0, result.output
    svg = (tmp_path / "p.svg").read_text(encoding="utf-8")
    assert svg.startswith('<?xml version="1.0" encoding="utf-8"?>\n<svg ')
    assert "<text" in svg and "t = 1: (−2, 1, 0)" in svg
    assert all(m is None for n, m in sys.modules.items() if n.partition(".")[0] == "matplotlib")


def test_an_import_hook_that_refuses_matplotlib_gives_the_same_line(monkeypatch, tmp_path):
    import importlib.abc

    class NoMatplotlib(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name == "matplotlib" or name.startswith("matplotlib."):
                raise ModuleNotFoundError(f"No module named {name!r}", name=name)
            return None

    for name in [n for n in sys.modules if n == "matplotlib" or n.startswith("matplotlib.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setattr(sys, "meta_path", [NoMatplotlib(), *sys.meta_path])
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, [*SPHERE, "--plot", "p.png"])
    assert (result.exit_code, result.output) == (2, NO_MATPLOTLIB)


def test_plot_with_matplotlib_still_draws(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, [*SPHERE, "--plot", "p.png"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ----- generate: the format follows the file's ending -----------------------------------------


@pytest.mark.parametrize(
    ("name", "start"),
    [
        ("x.tex", "\\documentclass"),
        ("x.TEX", "\\documentclass"),
        ("x.html", "<!DOCTYPE html>"),
        ("x.htm", "<!DOCTYPE html>"),
        ("x.md", "## §1.1 A ray and a plane"),
        ("x.markdown", "## §1.1 A ray and a plane"),
    ],
)
def test_generate_writes_the_format_its_file_ending_names(name, start, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["generate", "plane-example", "--no-diagrams", "-o", name])
    assert result.exit_code == 0, result.output
    assert (tmp_path / name).read_text(encoding="utf-8").startswith(start)


def test_generate_format_given_agrees_with_the_ending_or_names_a_file_with_none(tmp_path):
    tex = tmp_path / "agree.tex"
    other = tmp_path / "notes.txt"
    for args in (["--format", "tex", "-o", str(tex)], ["--format", "md", "-o", str(other)]):
        result = CliRunner().invoke(app, ["generate", "plane-example", "--no-diagrams", *args])
        assert result.exit_code == 0, result.output
    assert tex.read_text(encoding="utf-8").startswith("\\documentclass")
    assert other.read_text(encoding="utf-8").startswith("## §1.1 A ray and a plane")


def test_generate_without_a_file_is_html_unless_told():
    html = CliRunner().invoke(app, ["generate", "plane-example", "--no-diagrams"])
    md = CliRunner().invoke(app, ["generate", "plane-example", "--no-diagrams", "-f", "md"])
    assert html.output.startswith("<!DOCTYPE html>")
    assert md.output.startswith("## §1.1 A ray and a plane")


@pytest.mark.parametrize(
    ("args", "line"),
    [
        (
            ["--format", "html", "-o", "x.tex"],
            "raysolve: error: --format html does not match the file x.tex, whose ending .tex "
            "means LaTeX: leave out --format or change the ending",
        ),
        (
            ["-f", "tex", "-o", "x.md"],
            "raysolve: error: --format tex does not match the file x.md, whose ending .md "
            "means Markdown: leave out --format or change the ending",
        ),
        (
            ["-o", "x.txt"],
            "raysolve: error: the file x.txt has no ending raysolve writes (.md, .markdown, "
            ".tex, .html, .htm): give --format md, tex or html, or one of those endings",
        ),
        (
            ["-o", "worked"],
            "raysolve: error: the file worked has no ending raysolve writes (.md, .markdown, "
            ".tex, .html, .htm): give --format md, tex or html, or one of those endings",
        ),
    ],
)
def test_generate_refuses_a_format_the_file_contradicts(args, line, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["generate", "plane-example", *args])
    assert (result.exit_code, result.output) == (2, line + "\n")
    assert list(tmp_path.iterdir()) == []


# ----- render: the picture is the format its name says ----------------------------------------

RENDER = ["render", "sample", "--size", "16x12", "-o"]


def _pixels_of_png(path):
    from solver.scene.png import from_bytes

    return from_bytes(path.read_bytes())


def test_render_writes_png_ppm_and_jpeg_by_the_ending(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for name in ("a.png", "a.ppm", "a.jpg", "a.JPEG", "a.bmp"):
        result = CliRunner().invoke(app, [*RENDER, name])
        assert result.exit_code == 0, result.output
    png = _pixels_of_png(tmp_path / "a.png")
    ppm = (tmp_path / "a.ppm").read_bytes()
    assert ppm.startswith(b"P6\n16 12\n255\n")
    assert ppm[len(b"P6\n16 12\n255\n") :] == png.tobytes()
    assert (tmp_path / "a.jpg").read_bytes()[:3] == b"\xff\xd8\xff"  # JPEG, not PNG bytes
    assert (tmp_path / "a.JPEG").read_bytes()[:3] == b"\xff\xd8\xff"
    assert (tmp_path / "a.bmp").read_bytes()[:2] == b"BM"
    from PIL import Image

    with Image.open(tmp_path / "a.bmp") as bmp:
        assert bmp.size == (16, 12)
        assert bytes(bmp.convert("RGB").tobytes()) == png.tobytes()


@pytest.mark.parametrize("name", ["a.xyz", "a", "a.svg"])
def test_render_refuses_an_ending_it_cannot_write(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, [*RENDER, name])
    assert result.exit_code == 2
    assert result.output == (
        "raysolve: error: render writes .png, .ppm, .jpg, .jpeg, .webp, .bmp, .tif, .tiff, "
        f".gif, not {name}: give the file one of those endings\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_render_without_pillow_refuses_a_jpeg_in_one_line(tmp_path, monkeypatch):
    for name in [n for n in sys.modules if n == "PIL" or n.startswith("PIL.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "PIL", None)
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, [*RENDER, "a.jpg"])
    assert (result.exit_code, result.output) == (
        2,
        "raysolve: error: render -o a.jpg needs Pillow for .jpg pictures (pip install "
        "'raysolve[plot]' brings it), or write a .png\n",
    )
    assert list(tmp_path.iterdir()) == []
    assert CliRunner().invoke(app, [*RENDER, "a.png"]).exit_code == 0  # PNG needs nothing


# ----- shell completion ---------------------------------------------------------------------

RAYSOLVE = "import sys; sys.argv[0] = 'raysolve'; from solver.cli.app import main; main()"


def _raysolve(args, env, cwd):
    import os
    import subprocess

    return subprocess.run(
        [sys.executable, "-c", RAYSOLVE, *args],
        env=os.environ | env,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_the_help_offers_completion():
    out = CliRunner().invoke(app, ["--help"], env={"COLUMNS": "100"}).output
    assert "--install-completion" in out
    assert "--show-completion" in out


def test_install_completion_writes_the_script_and_sources_it(tmp_path):
    done = _raysolve(
        ["--install-completion", "bash"],
        {"HOME": str(tmp_path), "_TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION": "1"},
        tmp_path,
    )
    assert done.returncode == 0, done.stderr
    script = tmp_path / ".bash_completions" / "raysolve.sh"
    assert "_RAYSOLVE_COMPLETE=complete_bash" in script.read_text()
    assert f"source '{script}'" in (tmp_path / ".bashrc").read_text()


@pytest.mark.parametrize(
    ("words", "cword", "expected"),
    [
        ("raysolve exer", "1", ["exercise"]),
        ("raysolve sphere --r", "2", ["--ray"]),
        ("raysolve exercise s", "2", ["show"]),
    ],
)
def test_completion_completes_commands_and_options(words, cword, expected, tmp_path):
    env = {"_RAYSOLVE_COMPLETE": "complete_bash", "COMP_WORDS": words, "COMP_CWORD": cword}
    done = _raysolve([], env, tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == expected


# ----- progress bars: on a terminal, never when piped or with --json ---------------------------

BATCH = ["check", "--batch", "answers.csv"]


def _sample(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert CliRunner().invoke(app, ["check", "--sample", "answers.csv"]).exit_code == 0


def test_piped_long_commands_print_no_progress_bar(tmp_path, monkeypatch):
    _sample(tmp_path, monkeypatch)
    batch = CliRunner().invoke(app, BATCH)
    assert batch.exit_code == 2  # the sample has a bad row
    assert batch.stderr == ""
    generated = CliRunner().invoke(app, ["generate", "plane-example", "box-exercise", "-o", "w.md"])
    assert (generated.exit_code, generated.stderr) == (0, "wrote w.md\n")
    render = CliRunner().invoke(app, [*RENDER, "p.png"])
    assert render.exit_code == 0
    assert render.stderr == ""
    assert render.stdout.startswith("wrote p.png (16x12) in ")


def test_on_a_terminal_the_long_commands_show_a_bar_on_stderr(tmp_path, monkeypatch):
    _sample(tmp_path, monkeypatch)
    monkeypatch.setenv("FORCE_COLOR", "1")  # rich treats stderr as a terminal
    batch = CliRunner().invoke(app, BATCH)
    assert "checking" in batch.stderr and "9/9 answers" in batch.stderr
    assert "checking" not in batch.stdout
    generated = CliRunner().invoke(app, ["generate", "plane-example", "box-exercise", "-o", "w.md"])
    assert "2/2 solutions" in generated.stderr
    render = CliRunner().invoke(app, [*RENDER, "p.png"])
    assert "rendering" in render.stderr and "12/12 rows" in render.stderr


def test_json_output_has_no_bar_even_on_a_terminal(tmp_path, monkeypatch):
    import json

    _sample(tmp_path, monkeypatch)
    monkeypatch.setenv("FORCE_COLOR", "1")
    batch = CliRunner().invoke(app, [*BATCH, "--json"])
    assert batch.stderr == ""
    assert json.loads(batch.stdout)["summary"]["rows"] == 9
    render = CliRunner().invoke(app, [*RENDER, "p2.png", "--json"])
    assert render.stderr == ""
    assert json.loads(render.stdout)["size"] == [16, 12]


@pytest.mark.parametrize(
    ("terminal", "as_json", "shown"),
    [(True, False, True), (False, False, False), (True, True, False)],
)
def test_bench_shows_its_bar_only_on_a_terminal_without_json(terminal, as_json, shown, monkeypatch):
    import solver.cli.bench as bench

    seen = []

    def fake_run(plan, seed, progress=None):
        seen.append(not progress.disable)
        return []

    monkeypatch.setattr(bench, "run", fake_run)
    if terminal:
        monkeypatch.setenv("FORCE_COLOR", "1")
    args = ["bench", "--problems", "100", "--rays", "1", *(["--json"] if as_json else [])]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    assert seen == [shown]
