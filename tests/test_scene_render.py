"""The float path of scenes: pictures against stored references, the pixel's exact derivation
against the pixel's colour, effect counts in the renderer, float/adaptive trace, the commands."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import typer
from typer.testing import CliRunner

from solver.cli import trace as trace_cli
from solver.resources import exercises_dir
from solver.scene import Counts, load_scene, parse_scene, trace_pixel, trace_ray
from solver.scene.picture import render, render_rgb8
from solver.scene.png import from_bytes, to_bytes, to_rgb8
from solver.scene.tracer import Unsure

SCENES = exercises_dir() / "scenes"
DATA = Path(__file__).parent / "data" / "scenes"


def scene(name):
    return load_scene(SCENES / f"{name}.toml")


def close(a: np.ndarray, b: np.ndarray) -> None:
    """Within 2 levels (of 255) on 99% of pixels and 1 level on average."""
    diff = np.abs(a.astype(int) - b.astype(int)).max(axis=2)
    assert a.shape == b.shape
    assert (diff <= 2).mean() >= 0.99 and diff.mean() <= 1.0


@pytest.mark.parametrize("name", ["sample", "shapes"])
def test_picture_matches_the_stored_reference(name):
    ref = from_bytes((DATA / f"{name}-64x48.png").read_bytes())
    close(render_rgb8(scene(name), (64, 48)), ref)


def test_png_round_trip():
    img = (np.arange(4 * 5 * 3) * 7 % 256).astype(np.uint8).reshape(4, 5, 3)
    data = to_bytes(img)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert (from_bytes(data) == img).all()


@pytest.mark.parametrize(
    ("x", "y", "path"),
    [
        (21, 30, ["mirror ball", "ground"]),
        (32, 30, ["red box"]),
        (10, 44, ["ground"]),
        (32, 10, [None]),
    ],
)
def test_pixel_derivation_agrees_with_the_pixel(x, y, path):
    sc = scene("sample")
    img = render_rgb8(sc, (64, 48))
    r = trace_pixel(sc, x, y, (64, 48))
    assert [s.hit.name if s.hit else None for s in r.segments] == path
    exact = to_rgb8(np.array([float(c) for c in r.colour]))
    assert np.abs(exact.astype(int) - img[y, x].astype(int)).max() <= 1


def test_renderer_runs_only_the_effects_called_for():
    matte = parse_scene(
        """
        [camera]
        eye = "(0, 1, 5)"
        look_at = "(0, 1, 0)"
        [[object]]
        plane = "y = 0"
        [[object]]
        sphere = "x^2 + (y - 1)^2 + z^2 = 1"
        """
    )
    c = Counts()
    render(matte, (32, 24), c)
    assert all(v == 0 for v in c.effects().values())
    mirror = scene("two-mirrors")
    assert mirror.camera is None
    c = Counts()
    lit = scene("sample")
    render(lit, (32, 24), c)
    assert c["reflection"] > 0 and c["fresnel-split"] > 0 and c["shadow-ray"] > 0
    assert c["fresnel-split"] == c["refraction"]  # every refraction split, and no more


def test_everything_mode_draws_the_same_picture_with_more_work():
    """Every effect at every hit (shading with shadow rays, reflection, refraction), but only
    the rays each material sends: the same picture, and more of every effect computed."""
    sc = scene("sample")
    lean, full = Counts(), Counts()
    a = render_rgb8(sc, (48, 36), counts=lean)
    b = render_rgb8(sc, (48, 36), counts=full, everything=True)
    assert (a == b).all()
    assert full["intersection"] > lean["intersection"]
    for effect in ("shadow-ray", "reflection", "refraction"):
        assert full[effect] > lean[effect]


def test_float_trace_follows_the_exact_path():
    for name in ("two-mirrors", "glass-slab", "tir-sphere", "box-shadow"):
        from solver.scene import trace_scene

        sc = scene(name)
        exact = trace_scene(sc)
        approx = trace_ray(sc, sc.ray, "adaptive")
        assert [s.effect for s in approx.segments] == [s.effect for s in exact.segments]
        for e, f in zip(exact.segments, approx.segments, strict=True):
            if e.point is not None:
                assert np.allclose([float(c) for c in e.point], f.point, atol=1e-9)
        assert np.allclose([float(c) for c in exact.colour], approx.colour, atol=1e-12)


def test_adaptive_falls_back_on_a_tangent():
    from solver.parse import parse_ray

    sc = scene("tir-sphere")
    with pytest.raises(Unsure) as err:  # it touches at (0, 2, 0)
        trace_ray(sc, parse_ray("(-5, 2, 0) + t(1, 0, 0)"), "adaptive")
    assert err.value.segment == 0


# --- the commands -------------------------------------------------------------------------


@pytest.fixture()
def app():
    app = typer.Typer()

    @app.callback()
    def _main() -> None:
        pass

    trace_cli.register(app)
    return app


def test_trace_command_prints_the_working(app):
    res = CliRunner().invoke(app, ["trace", str(SCENES / "tir-sphere.toml"), "--plain"])
    assert res.exit_code == 0, res.output
    assert "    k = 1 - eta^2*(1 - cos^2(theta_i)) = -11/25   ~ -0.44" in res.output.splitlines()
    assert "total internal reflection" in res.output
    assert "max_bounces = 2" in res.output


def test_trace_json_gives_the_path(app):
    res = CliRunner().invoke(app, ["trace", str(SCENES / "two-mirrors.toml"), "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.output)
    assert [s["point"] for s in out["segments"]] == [
        ["3", "4", "0"],
        ["7", "0", "0"],
        ["11", "4", "0"],
        ["12", "3", "0"],
    ]
    assert [s["effect"] for s in out["segments"]] == ["reflection"] * 3 + ["matte"]
    assert out["effects"] == ["reflection"]
    assert out["effect_counts"]["reflection"] == 3 and out["effect_counts"]["shadow-ray"] == 0
    assert out["segments"][1]["direction"] == ["sqrt(2)/2", "-sqrt(2)/2", "0"]


def test_trace_pixel_and_modes(app):
    sample = str(SCENES / "sample.toml")
    res = CliRunner().invoke(
        app, ["trace", sample, "--pixel", "10,44", "--size", "64x48", "--json"]
    )
    out = json.loads(res.output)
    assert out["pixel"] == [10, 44] and out["segments"][0]["hit"] == "ground"
    res = CliRunner().invoke(
        app, ["trace", sample, "--pixel", "10,44", "--size", "64x48", "--mode", "float", "--json"]
    )
    out_f = json.loads(res.output)
    assert out_f["mode"] == "float"
    assert np.allclose(out_f["colour_float"], out["colour_float"], atol=1e-12)
    res = CliRunner().invoke(app, ["trace", sample, "--pixel", "99,1", "--size", "64x48"])
    assert res.exit_code == 2 and "outside a 64x48 picture" in res.output


def test_render_command_writes_a_png_and_refuses_to_overwrite(app, tmp_path):
    out = tmp_path / "pic.png"
    args = ["render", str(SCENES / "sample.toml"), "-o", str(out), "--size", "64x48"]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "wrote" in res.output
    close(from_bytes(out.read_bytes()), from_bytes((DATA / "sample-64x48.png").read_bytes()))
    again = CliRunner().invoke(app, args)
    assert again.exit_code == 2 and "--force" in again.output
    assert CliRunner().invoke(app, [*args, "--force"]).exit_code == 0


def test_bad_scene_reports_the_line(app, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('ray = "(0,0,0) + t(1,0,0)"\n[[object]]\nplane = "y = 0"\nmaterial = "chrome"\n')
    res = CliRunner().invoke(app, ["trace", str(bad)])
    assert res.exit_code == 2 and "bad.toml:4: unknown material 'chrome'" in res.output


def test_plain_solving_does_not_import_numpy():
    code = "import sys, solver.api, solver.scene, solver.cli.trace; print('numpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
