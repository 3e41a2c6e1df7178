"""Scenes, the review fixes: certified adaptive decisions (with exact fallback where floats get
the decision wrong), the surface just left excluded without a tolerance, --plain in ASCII,
shipped scenes by name, the view in solver/render, and bad numbers refused with their line."""

import json

import numpy as np
import pytest
import sympy as sp
import typer
from typer.testing import CliRunner

from solver.cli import trace as trace_cli
from solver.resources import exercises_dir
from solver.scene import SceneError, load_scene, parse_scene, trace_pixel, trace_ray, trace_scene
from solver.scene.tracer import Unsure

SCENES = exercises_dir() / "scenes"

TANGENT = """
ray = "(-1, 0.1, 0) + t(1, 0, 0)"
[[object]]
name = "ball"
sphere = "x^2 + y^2 + z^2 = 0.01"
"""
# leaving the top face at cos θi = 0.6 with n = 1.25: k = 1 − 1.5625(1 − 0.36) = 0 exactly
CRITICAL = """
ray = "(0, 0, 0) + t(0.8, 0.6, 0)"
[[object]]
name = "block"
box = "(-3, -1, -1) to (3, 2, 1)"
material = "glass"
ior = 1.25
[[object]]
name = "wall"
plane = "y = 5"
"""
TIE = """
ray = "(0, 0, -5) + t(0.1, 0.7, 1)"
[[object]]
name = "first"
plane = "0.1x + 0.7y + 0.3z = 0.3"
[[object]]
name = "second"
plane = "x + 7y + 3z = 3"
"""
BEAD = """
ray = "(-1, 0, 0) + t(1, 0, 0)"
[[object]]
name = "bead"
sphere = "centre (0, 0, 0) radius 0.00000001"
material = "glass"
"""


def path(result):
    return [(None if s.hit is None else s.hit.name, s.effect) for s in result.segments]


def unsure(sc, ray) -> tuple[int, str]:
    """The first decision the bounded tracer cannot make on this ray: (segment, in words)."""
    with pytest.raises(Unsure) as err:
        trace_ray(sc, ray, "adaptive")
    return err.value.segment, err.value.decision


@pytest.fixture()
def app():
    app = typer.Typer()

    @app.callback()
    def _main() -> None:
        pass

    trace_cli.register(app)
    return app


# --- adaptive: certified decisions, exact fallback ---------------------------------------


def test_a_tangent_floats_call_a_miss_is_sent_to_the_exact_tracer():
    sc = parse_scene(TANGENT)
    assert path(trace_scene(sc)) == [("ball", "matte")]  # exactly: it touches at (0, 1/10, 0)
    assert path(trace_ray(sc, sc.ray, "float")) == [(None, "leaves-scene")]  # 0.1² > 0.01
    assert unsure(sc, sc.ray) == (0, "whether the ray meets a sphere (tangent)")


def test_the_critical_angle_is_total_reflection_in_every_arithmetic():
    """cos θi = 0.6 leaving glass of index 1.25: k = 1 − 1.5625(1 − 0.36) = 0 exactly. The rule
    (core/refract.py) takes k = 0 as total internal reflection; floats, whose k comes out
    within rounding of 0, apply the same rule, and bounded floats cannot tell its sign."""
    sc = parse_scene(CRITICAL)
    exact, floats = trace_scene(sc), trace_ray(sc, sc.ray, "float")
    assert exact.segments[0].effect == "total-internal-reflection"
    assert [s.effect for s in floats.segments] == [s.effect for s in exact.segments]
    assert path(floats) == path(exact)
    keys = exact.derivation.keys()
    assert "refract-critical" in keys and "refract-tir" not in keys
    assert unsure(sc, sc.ray) == (0, "total internal reflection or not")


def test_an_exact_tie_is_not_decided_in_floats():
    sc = parse_scene(TIE)
    assert path(trace_scene(sc)) == [("first", "matte")]  # the first listed, on an exact tie
    assert unsure(sc, sc.ray) == (0, "which object is hit first")


@pytest.mark.parametrize("name", ["two-mirrors", "glass-slab", "tir-sphere", "box-shadow"])
def test_certified_path_is_the_exact_path_and_every_point_is_within_its_bound(name):
    sc = load_scene(SCENES / f"{name}.toml")
    exact, adaptive = trace_scene(sc), trace_ray(sc, sc.ray, "adaptive")
    assert path(adaptive) == path(exact)
    assert adaptive.counts.effects() == exact.counts.effects()
    for e, f in zip(exact.segments, adaptive.segments, strict=True):
        if e.point is not None:
            pairs = zip(e.point, f.point, strict=True)
            err = max(abs(sp.N(c, 30) - sp.Rational(float(x))) for c, x in pairs)
            assert f.point_bound is not None and err <= f.point_bound < 1e-10
    assert np.allclose([float(c) for c in exact.colour], adaptive.colour, atol=1e-12)


def test_a_pixel_certified_matches_its_exact_trace():
    sc = load_scene(SCENES / "sample.toml")
    ray = sc.camera.pixel_ray(21, 30, 64, 48)
    adaptive, exact = trace_ray(sc, ray, "adaptive"), trace_pixel(sc, 21, 30, (64, 48))
    assert path(adaptive) == path(exact) == [("mirror ball", "reflection"), ("ground", "matte")]
    assert np.allclose([float(c) for c in exact.colour], adaptive.colour, atol=1e-12)


def test_adaptive_command_says_why_it_falls_back(app, tmp_path):
    f = tmp_path / "tangent.toml"
    f.write_text(TANGENT)
    res = CliRunner().invoke(app, ["trace", str(f), "--mode", "adaptive", "--json"])
    out = json.loads(res.stdout)
    assert res.exit_code == 0 and out["mode"] == "adaptive"
    assert out["fallback"] == [
        {"segment": 0, "decision": "whether the ray meets a sphere (tangent)"}
    ]
    assert [s["effect"] for s in out["segments"]] == ["matte"]
    res = CliRunner().invoke(app, ["trace", str(f), "--mode", "adaptive", "--plain"])
    assert " ".join(res.stderr.split()) == (
        "adaptive: the error bounds cannot certify whether the ray meets a sphere (tangent) on "
        "segment 1, so the path is traced exactly"
    )
    res = CliRunner().invoke(app, ["trace", "tir-sphere", "--mode", "adaptive", "--plain"])
    assert res.exit_code == 0
    assert res.output.splitlines()[-1] == (
        "every decision was certified by rigorous error bounds: no exact fallback needed"
    )


# --- the float path: the surface just left, without a tolerance -------------------------


def test_float_path_finds_a_crossing_closer_than_any_tolerance():
    """A bead 2e-8 across: the old t ≥ 1e-7 skipped its far side."""
    sc = parse_scene(BEAD)
    exact, approx = trace_scene(sc), trace_ray(sc, sc.ray, "float")
    assert (
        path(approx)
        == path(exact)
        == [
            ("bead", "refraction"),
            ("bead", "refraction"),
            (None, "leaves-scene"),
        ]
    )
    assert exact.segments[1].t == sp.Rational(1, 50000000)
    assert abs(approx.segments[1].t - 2e-8) < 1e-15


def test_the_tracer_has_no_t_tolerance():
    from solver.scene import picture, tracer

    assert not hasattr(tracer, "T_MIN") and not hasattr(picture, "T_MIN")


# --- --plain is ASCII ------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["glass-slab", "tir-sphere", "box-shadow", "shapes"])
def test_plain_trace_is_ascii(app, name):
    res = CliRunner().invoke(app, ["trace", name, "--plain"], terminal_width=100)
    assert res.exit_code == 0
    assert [c for c in res.output if ord(c) > 127] == []


def test_plain_and_unicode_refraction_lines(app):
    plain = CliRunner().invoke(app, ["trace", "glass-slab", "--plain"], terminal_width=100)
    lines = [line.rstrip() for line in plain.output.splitlines()]
    assert "    eta = n1/n2 = 1/(3/2) = 2/3   ~ 0.6667" in lines
    assert "Snell's law gives cos^2(theta_t) = k where" in lines
    assert "    k = 1 - eta^2*(1 - cos^2(theta_i)) = 7/9   ~ 0.7778" in lines
    fancy = CliRunner().invoke(app, ["trace", "glass-slab"], terminal_width=100)
    lines = [line.rstrip() for line in fancy.output.splitlines()]
    assert "    η = n₁/n₂ = 1/(3/2) = 2/3   ≈ 0.6667" in lines
    assert "Snell's law gives cos²θt = k where" in lines
    assert "    k = 1 − η²(1 − cos²θi) = 7/9   ≈ 0.7778" in lines


# --- shipped scenes by name; the view's new home ---------------------------------------------


def test_a_shipped_scene_by_name_from_any_folder(app, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert load_scene("two-mirrors").name == load_scene("exercises/scenes/two-mirrors.toml").name
    res = CliRunner().invoke(app, ["trace", "two-mirrors", "--json"])
    assert res.exit_code == 0
    assert [s["effect"] for s in json.loads(res.output)["segments"]] == ["reflection"] * 3 + [
        "matte"
    ]
    res = CliRunner().invoke(app, ["trace", "no-such-scene"])
    assert res.exit_code == 2
    assert "no-such-scene: cannot read the scene file (No such file or directory)" in res.output


# --- bad files -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            'ray = "(0,0,0) + t(1,0,0)"\nambient = inf\n[[object]]\nplane = "y = 0"\n',
            "bad.toml:2: ambient must be a finite number, not inf",
        ),
        (
            'ray = "(0,0,0) + t(1,0,0)"\n[[object]]\nplane = "y = 0"\nmaterial = "glass"\n'
            "ior = nan\n",
            "bad.toml:5: the index of refraction must be a finite number, not nan",
        ),
    ],
)
def test_nan_and_infinity_are_refused_with_the_line(text, message):
    with pytest.raises(SceneError) as err:
        parse_scene(text, "bad.toml")
    assert str(err.value) == message


def test_a_binary_file_is_refused(app, tmp_path):
    f = tmp_path / "picture.toml"
    f.write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    res = CliRunner().invoke(app, ["trace", str(f)])
    assert res.exit_code == 2
    assert "this is not a text file (a scene is TOML)" in res.output


def test_readme_bad_scene_example_gives_the_message_shown():
    """The README shows a bad scene file and its message; both must stay true."""
    from pathlib import Path

    readme = (Path(__file__).parent.parent / "docs/scene-files.md").read_text(encoding="utf-8")
    part = readme.split("A file with an error is refused")[1]
    text = part.split("```toml\n")[1].split("```")[0]
    shown = part.split("```text\n")[1].split("```")[0].strip()
    with pytest.raises(SceneError) as err:
        parse_scene(text, "bad.toml")
    assert f"raysolve: error: {err.value}" == shown


def test_readme_json_lines_are_the_real_output(app):
    """The README's `trace two-mirrors --json | jq -c …` lines, computed here without jq."""
    from pathlib import Path

    readme = (Path(__file__).parent.parent / "docs/scenes.md").read_text(encoding="utf-8")
    block = readme.split("$ raysolve trace two-mirrors --json | jq -c '.segments[]")[1]
    shown = block.split("```")[0].splitlines()[1:]
    out = json.loads(CliRunner().invoke(app, ["trace", "two-mirrors", "--json"]).output)
    lines = [
        json.dumps([s["hit"], s["point"], s["effect"]], separators=(",", ":"))
        for s in out["segments"]
    ]
    lines.append("$ raysolve trace two-mirrors --json | jq -c '[.effects, .effect_counts]'")
    lines.append(json.dumps([out["effects"], out["effect_counts"]], separators=(",", ":")))
    assert shown == lines


# a ball of radius 1 about (−1, 0, 0) and the wall x = −2 touching it: the ray along x meets
# both at t = 3 exactly
BALL = """
[[object]]
name = "ball"
sphere = "centre (-1, 0, 0) radius 1"
"""
WALL = """
[[object]]
name = "wall"
plane = "x = -2"
"""


@pytest.mark.parametrize("mode", ["exact", "float"])
def test_a_tie_between_objects_goes_to_the_one_listed_first(mode):
    """Two objects met at the same t: whichever is listed first is hit, in exact and float."""
    ray = 'ray = "(-5, 0, 0) + t(1, 0, 0)"\n'
    for objects, first in ((BALL + WALL, "ball"), (WALL + BALL, "wall")):
        sc = parse_scene(ray + objects)
        got = trace_ray(sc, sc.ray, mode)
        assert got.segments[0].hit.name == first
        assert got.segments[0].t == 3
        if mode == "float":  # and float says the two were within the rounding
            assert (0, f"nearest:{'wall' if first == 'ball' else 'ball'}") in got.uncertain


def test_the_refracted_branch_says_k_above_zero_and_k_zero_is_total_internal_reflection():
    """k ≤ 0 is total internal reflection in every mode and every sentence: the refracted
    branch's text says k > 0 (it said k ≥ 0), and k = 0 takes the critical-angle step."""
    from solver.core.derivation import Step
    from solver.words import step_sentence

    assert step_sentence(Step("refract-cos-t"), str).startswith("k > 0, so a refracted ray")
    from solver.scene.trace import trace

    sc = parse_scene(CRITICAL)
    for mode in ("exact", "float", "adaptive"):
        assert trace(sc, sc.ray, mode).segments[0].effect == "total-internal-reflection"


def test_float_and_adaptive_trace_json_carry_the_documented_fields(app):
    """colour (strings) and colour_float, effects, intersection_tests and steps, as the
    exact trace's JSON has them (docs/scenes.md); float's uncertain lists its near decisions."""
    for mode in ("float", "adaptive"):
        res = CliRunner().invoke(app, ["trace", "glass-slab", "--mode", mode, "--json"])
        assert res.exit_code == 0
        out = json.loads(res.stdout)
        exact = json.loads(CliRunner().invoke(app, ["trace", "glass-slab", "--json"]).stdout)
        assert out["effects"] == exact["effects"] == ["refraction", "total-internal-reflection"]
        assert out["intersection_tests"] == exact["intersection_tests"]
        assert [float(c) for c in out["colour"]] == out["colour_float"]
        assert out["colour_float"] == pytest.approx(exact["colour_float"], abs=1e-12)
        assert out["steps"][0]["key"] == f"mode-{mode}"
        assert out["uncertain"] == []


def test_a_float_trace_reports_a_rim_it_met_within_the_rounding():
    """A ray through a glass drum's rim (side and top at t = 1): float takes it as the exact
    engine does and says the decision was within the rounding."""
    text = """
ray = "(0, 2, 2) + t(0, -1, -1)"
[[object]]
name = "drum"
cylinder = { from = "(0, 0, 0)", to = "(0, 1, 0)", radius = "1" }
material = "glass"
"""
    sc = parse_scene(text)
    got = trace_ray(sc, sc.ray, "float")
    assert got.uncertain[0] == (0, "rim:drum")
    exact = trace_ray(sc, sc.ray, "exact")
    assert got.segments[0].part == 1 | 4 and exact.segments[0].part == ("side", "top")


NEAR_CRITICAL = CRITICAL.replace("t(0.8, 0.6, 0)", "t(0.8, 0.6000000001, 0)").replace(
    "ior = 1.25", 'ior = 1.25\nfresnel = "schlick"'
)


def test_adaptive_does_not_certify_a_fresnel_split_its_bounds_cannot_carry():
    """Just inside the critical angle (k ≈ 2·10⁻¹⁰): cos θt = √k is known to ±10⁻¹⁰ only, so
    the split's weights are not certain to the colour's precision; adaptive used to certify a
    colour 4.5·10⁻¹² (relative) from the exact one with no bound, and now hands the ray up the
    ladder: the 106-bit intervals carry the split, and give the exact colour's double."""
    from solver.scene.trace import trace

    sc = parse_scene(NEAR_CRITICAL)
    block = next(p for p in sc.primitives if p.name == "block")
    assert block.material.fresnel == "schlick"
    exact = trace_ray(sc, sc.ray, "exact")
    assert exact.segments[0].effect == "fresnel-split"
    got = trace(sc, sc.ray, "adaptive")
    assert [(r, e.code) for r, e in got.ladder] == [("float64", "tir")]
    assert got.rung == "interval-106"
    assert [s.effect for s in got.segments] == [s.effect for s in exact.segments]
    for a, b in zip(got.colour, exact.colour, strict=True):
        assert abs(a - float(b)) <= 2.0**-40 * float(b)
