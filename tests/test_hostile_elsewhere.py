"""Hostile inputs that expose problems in modules other developers own (check, scene, numeric).

Each open one is marked xfail (strict) with the problem in its reason, so it turns into a failure
the moment the fix lands and the mark must come off. The unmarked ones were found here and have
been fixed by their owners; they stay as guards.
"""

from __future__ import annotations

import csv
import io
import time

import pytest
from hostile_support import assert_own_error, invoke

from solver.errors import RaysolveError


def _spin(cpu_seconds: float) -> None:
    """Use CPU time, as a slow answer does (a sleep would not count against a CPU budget)."""
    end = time.process_time() + cpu_seconds
    while time.process_time() < end:
        pass


BASE_SCENE = """\
name = "s"
{top}
ray = "(0, 1, 6) + t(0, 0, -1)"

[material.shiny]
kind = "{kind}"
{material}

[[object]]
name = "ball"
sphere = "x^2 + (y - 1)^2 + z^2 = 1"
material = "shiny"

[{light_open}light{light_close}]
name = "lamp"
position = "(3, 5, 5)"
"""


def _scene(top: str = "", kind: str = "mirror", material: str = "", array: bool = True) -> str:
    return BASE_SCENE.format(
        top=top,
        kind=kind,
        material=material,
        light_open="[" if array else "",
        light_close="]" if array else "",
    )


@pytest.mark.parametrize("answer", ["t = 2", "49"])
def test_a_bare_t_answer_to_a_box_exercise_is_checked(answer):
    result = invoke(["check", "box-example-1", answer])
    assert result.exit_code in (0, 1), result.output
    assert "internal error" not in result.output


@pytest.mark.parametrize(
    "text",
    [
        _scene(top="ambient = nan"),
        _scene(top="ambient = inf"),
        _scene(top="background = [nan, 0, 0]"),
        _scene(kind="glass", material="ior = nan"),
        _scene(kind="glass", material="ior = -inf"),
    ],
    ids=["ambient-nan", "ambient-inf", "background-nan", "ior-nan", "ior-inf"],
)
def test_nan_and_inf_in_a_scene_are_refused(text, tmp_path):
    from solver.scene.load import parse_scene

    with pytest.raises(RaysolveError, match="finite"):
        parse_scene(text, "scene.toml")
    path = tmp_path / "scene.toml"
    path.write_text(text, encoding="utf-8")
    assert_own_error(invoke(["trace", str(path)]))


def test_a_light_table_instead_of_an_array_says_so():
    from solver.scene.load import parse_scene

    with pytest.raises(RaysolveError) as info:
        parse_scene(_scene(array=False), "scene.toml")
    assert str(info.value) == (
        "scene.toml:14: each light is a [[light]] table (two brackets), with its position in it"
    )


def test_an_unquoted_answer_in_a_batch_says_to_quote_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a.csv").write_text(
        "student,exercise,answer\nada,plane-example,(5/3, 0, -4/3), behind\n", "utf-8"
    )
    invoke(["check", "--batch", "a.csv", "--report", "r.csv"])
    row = next(csv.DictReader(io.StringIO((tmp_path / "r.csv").read_text("utf-8"))))
    assert row["status"] == "bad"
    assert row["error"] == (
        "this row has more cells than the header: an answer with commas in it must be in "
        'double quotes, as in "(5/3, 0, -4/3), behind"'
    )


@pytest.mark.parametrize("sep", [";", "\t"])
def test_a_batch_with_another_delimiter_names_it(sep):
    from solver.classwork.batch import run_batch

    text = sep.join(["student", "exercise", "answer"]) + "\n"
    with pytest.raises(RaysolveError) as info:
        run_batch(text)
    name = "';'" if sep == ";" else "tabs"
    assert str(info.value).endswith(
        f"it has no student, exercise, answer column (its header is split by {name}: save the "
        "file as CSV with commas)"
    )


def test_a_long_batch_is_limited_per_answer_not_as_a_whole(tmp_path, monkeypatch):
    import solver.classwork.batch as batch

    real = batch.check_exercise

    def slow(*args, **kwargs):
        _spin(0.15)
        return real(*args, **kwargs)

    monkeypatch.setattr(batch, "check_exercise", slow)
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.5")
    monkeypatch.chdir(tmp_path)
    rows = "".join(f'ada,plane-example,"t = {n}/3"\n' for n in range(8))
    (tmp_path / "a.csv").write_text("student,exercise,answer\n" + rows, "utf-8")
    result = invoke(["check", "--batch", "a.csv", "--json"])
    assert "CPU time" not in result.output
    assert result.exit_code == 1  # every answer read and checked; all but t = 2/3 wrong


def test_one_slow_answer_in_a_batch_is_stopped_in_its_row(tmp_path, monkeypatch):
    import solver.classwork.batch as batch

    real = batch.check_exercise

    def slow_for_one(exercise, answer, *args, **kwargs):
        if answer == "t = 1/3":
            _spin(5)
        return real(exercise, answer, *args, **kwargs)

    monkeypatch.setattr(batch, "check_exercise", slow_for_one)
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.3")
    monkeypatch.chdir(tmp_path)
    rows = 'ada,plane-example,"t = 1/3"\nbob,plane-example,"t = 2/3"\n'
    (tmp_path / "a.csv").write_text("student,exercise,answer\n" + rows, "utf-8")
    start = time.process_time()
    invoke(["check", "--batch", "a.csv", "--report", "r.csv"])
    assert time.process_time() - start < 3
    report = list(csv.DictReader(io.StringIO((tmp_path / "r.csv").read_text("utf-8"))))
    assert [r["status"] for r in report] == ["over budget", "partly"]  # t alone: P(t), no side
    assert report[0]["error"] == (
        "this answer needed more than 0.3 s of CPU time, so raysolve stopped it; "
        "use smaller numbers or simpler expressions (or raise --row-budget SECONDS)"
    )
