"""The render budget counts the rays actually traced (issue 26): glass that splits every ray
(Fresnel) makes far more rays than pixels × bounces × objects foresees, so the drawing is stopped
cleanly, in one line and with no file, once the tests made pass the limit; and a mirror or
glass that would pass on more light than it gets (a colour above 1) is refused."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.errors import LimitError
from solver.limits import RENDER_ENV_VAR, counted_render
from solver.scene import parse_scene
from solver.scene.effects import Counts
from solver.scene.picture import render

runner = CliRunner()
#: four glass walls round the camera: every hit splits, and the parts go on bouncing
CORRIDOR = (Path(__file__).parent / "data" / "scenes" / "glass-corridor.toml").read_text("utf-8")


def test_a_branching_scene_traces_more_rays_than_foreseen():
    scene = parse_scene(CORRIDOR)
    counts = Counts()
    render(scene, (16, 12), counts)
    foreseen = 16 * 12 * (scene.max_bounces + 1) * len(scene.primitives)
    assert counts["intersection"] > foreseen  # why the budget has to count as it goes


def test_the_counted_budget_stops_the_drawing_where_it_runs_out(monkeypatch):
    monkeypatch.setenv(RENDER_ENV_VAR, "20000")
    scene = parse_scene(CORRIDOR)
    counts = counted_render(Counts(), scene, (16, 12))
    with pytest.raises(LimitError) as err:
        render(scene, (16, 12), counts)
    assert 20000 - 16 * 12 * 4 * 4 <= counts["intersection"] <= 20000
    assert str(err.value).startswith("drawing 16x12 pixels stopped after 20,000 ray tests")


def test_render_stops_cleanly_in_one_line_and_writes_nothing(tmp_path, monkeypatch):
    scene = tmp_path / "corridor.toml"
    scene.write_text(CORRIDOR, "utf-8")
    picture = tmp_path / "p.png"
    monkeypatch.setenv(RENDER_ENV_VAR, "30000")  # above the 23,808 foreseen: the count stops it
    start = time.process_time()
    result = runner.invoke(app, ["render", str(scene), "-o", str(picture), "--size", "16x12"])
    assert time.process_time() - start < 10
    assert result.exit_code == 2
    assert result.stderr == (
        "raysolve: error: drawing 16x12 pixels stopped after 30,000 ray tests: the rays split at "
        "glass and bounce (max_bounces = 30) more than pixels x bounces x objects foresaw; choose "
        "a smaller --size or fewer bounces (or raise RAYSOLVE_RENDER_LIMIT)\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["corridor.toml"]
    monkeypatch.setenv(RENDER_ENV_VAR, "1e9")
    result = runner.invoke(app, ["render", str(scene), "-o", str(picture), "--size", "16x12"])
    assert result.exit_code == 0, result.output
    assert picture.read_bytes().startswith(b"\x89PNG")


@pytest.mark.parametrize(
    ("material", "colour", "line", "said"),
    [
        (
            "mirror",
            "[5, 1, 0.5]",
            9,
            "a mirror's colour is the share of light it passes on, each part from 0 to 1, not 5",
        ),
        (
            "glass",
            '"(1, 1, 1.25)"',
            9,
            "a glass's colour is the share of light it passes on, each part from 0 to 1, not 5/4",
        ),
    ],
)
def test_a_mirror_or_glass_passing_on_more_light_than_it_gets_is_refused(
    tmp_path, material, colour, line, said
):
    scene = tmp_path / "s.toml"
    scene.write_text(
        'name = "x"\nray = "(0, 1, 0) + t(1, 1, 0)"\n[camera]\neye = "(0, 0, 5)"\n'
        f'look_at = "(0, 0, 0)"\n[[object]]\nplane = "y = 0"\nmaterial = "{material}"\n'
        f"colour = {colour}\n",
        "utf-8",
    )
    result = runner.invoke(app, ["render", str(scene), "-o", str(tmp_path / "p.png")])
    assert result.exit_code == 2
    assert result.stderr == f"raysolve: error: s.toml:{line}: {said}\n"


def test_a_matte_colour_above_1_is_still_allowed():
    text = 'name = "x"\nray = "(0, 1, 0) + t(1, 1, 0)"\n'
    scene = parse_scene(text + '[[object]]\nplane = "y = 0"\ncolour = [2, 1, 1]\n')
    assert scene.primitives[0].material.colour[0] == 2
