"""A value worked out from the student's own earlier values follows from them, for every shape
where it applies, so one slip is marked once: a cylinder's b² − 4ac from their own quadratic, a
box's t_in and t_out from their own ranges of t (and judged, and read in a comparison, when the
ray misses), a triangle's t = n·(A − P0)/(n·v) from their own n·v and n·(A − P0)."""

from __future__ import annotations

import json
import subprocess
import sys

OWN = "Follows from your line {} (judged on your own values from there)."
BOX_MISS = ["--ray", "(10, 0, 1) + t(-1, 1, 0)", "--box", "x=0, x=5, y=0, y=4, z=0, z=2"]
CYLINDER = ["--ray", "(-4, 1, -1) + t(2, 0, 1)", "--cylinder", "from (0,0,0) to (0,0,4) radius 2"]
TRIANGLE = ["--ray", "(2, 2, 2) + t(-1, -1, -1)", "--triangle", "(1, 0, 0), (0, 2, 0), (0, 0, 3)"]


def run(args: list[str], working: str) -> tuple[dict, int]:
    done = subprocess.run(
        [sys.executable, "-m", "solver", *args, "--working", "-", "--plain", "--json"],
        input=working,
        capture_output=True,
        text=True,
        check=False,
    )
    return json.loads(done.stdout), done.returncode


def verdicts(out: dict) -> list[str]:
    return [line["verdict"] for line in out["lines"]]


def why(out: dict, number: int) -> str:
    return out["lines"][number - 1]["why"]


SLIPPED_CYLINDER = "(-4 + 2t)^2 + 1 = 4\n16 - 8t + 4t^2 + 1 = 4\n4t^2 - 8t + 13 = 0\n"


def test_a_cylinders_discriminant_follows_from_the_students_own_quadratic():
    text = SLIPPED_CYLINDER + (
        "b^2 - 4ac = 64 - 208 = -144\nthe discriminant is negative so the ray misses the cylinder\n"
    )
    out, rc = run(["cylinder", *CYLINDER], text)
    assert verdicts(out) == ["follows", "wrong", "follows", "follows", "follows"]
    assert out["first_wrong"] == 2
    assert why(out, 4) == "Follows from the values you worked out earlier."
    assert why(out, 5) == OWN.format(3)
    assert rc == 1


def test_a_cylinders_formula_follows_from_the_students_own_quadratic():
    text = SLIPPED_CYLINDER + (
        "t = (8 +/- sqrt(64 - 208))/8\nno real roots, so it misses the cylinder\n"
    )
    out, _ = run(["cylinder", *CYLINDER], text)
    assert verdicts(out) == ["follows", "wrong", "follows", "follows", "follows"]
    assert why(out, 4) == OWN.format(3)


def test_a_wrong_discriminant_of_the_students_own_quadratic_is_still_wrong():
    out, _ = run(["cylinder", *CYLINDER], SLIPPED_CYLINDER + "b^2 - 4ac = 64 - 200 = -136\n")
    assert verdicts(out) == ["follows", "wrong", "follows", "wrong"]


SLABS = (
    "P(t) = (1 + 0.5t, 3 + t, 5 - t)\n0 <= x <= 5, t in [-2, 8]\n0 <= y <= 10, t in [-3, 7]\n"
    "-3 <= z <= 0, t in [2, 5]\n"
)


def test_t_in_and_t_out_follow_from_the_students_own_ranges_of_t():
    text = SLABS + (
        "t_in = 2\nt_out = 5\nP(2) = (2, 5, 3)\nP(5) = (3.5, 8, 0)\n"
        "enters (2, 5, 3), leaves (3.5, 8, 0)\n"
    )
    out, rc = run(["check", "box-example-2"], text)
    assert verdicts(out) == ["follows", "follows", "follows", "wrong", *["follows"] * 5]
    assert out["first_wrong"] == 4
    assert why(out, 5) == OWN.format(4)
    assert why(out, 6) == OWN.format(4)
    assert rc == 1


def test_a_t_in_that_is_not_the_largest_of_the_students_ranges_is_wrong():
    out, _ = run(["check", "box-example-2"], SLABS + "t_in = -2\n")
    assert verdicts(out)[-1] == "wrong"
    assert why(out, 5) == (
        "t_in is where the line enters the box, the largest t at which it enters a pair of "
        "faces: 5, not −2."
    )


def test_a_box_miss_judges_t_in_and_t_out():
    text = "P(t) = (10 - t, t, 1)\nt_in = 2\nt_out = 9\n"
    out, rc = run(["box", *BOX_MISS], text)
    assert verdicts(out) == ["follows", "wrong", "wrong"]
    assert why(out, 2) == (
        "t_in is where the line enters the box, the largest t at which it enters a pair of "
        "faces: 5, not 2."
    )
    assert why(out, 3) == (
        "t_out is where the line leaves the box, the smallest t at which it leaves a pair of "
        "faces: 4, not 9."
    )
    assert rc == 1


def test_a_box_miss_read_from_t_in_and_t_out_reaches_no_intersection():
    text = "P(t) = (10 - t, t, 1)\nt_in = 5\nt_out = 4\nt_in > t_out, so it misses the box\n"
    out, rc = run(["box", *BOX_MISS], text)
    assert verdicts(out) == ["follows"] * 4
    assert out["answer"]["answer"] == "no intersection"
    assert rc == 0


def test_a_hit_claimed_from_t_in_and_t_out_on_a_miss_is_wrong():
    text = "P(t) = (10 - t, t, 1)\nt_in < t_out, so it hits the box\n"
    out, rc = run(["box", *BOX_MISS], text)
    assert verdicts(out) == ["follows", "wrong"]
    assert why(out, 2) == "5 < 4 is not true."
    assert rc == 1


def test_a_triangles_t_follows_from_the_students_own_products():
    text = (
        "n = (B - A) x (C - A) = (6, -3, 2)\nn.v = -6 + 3 - 2 = -5\n"
        "n.(A - P0) = -6 + 6 - 4 = -4\nt = -4/-5 = 4/5\n"
        "P = (2 - 0.8, 2 - 0.8, 2 - 0.8) = (1.2, 1.2, 1.2)\n"
    )
    out, rc = run(["triangle", *TRIANGLE], text)
    assert verdicts(out) == ["wrong", "follows", "follows", "follows", "follows"]
    assert why(out, 4) == OWN.format(1)
    assert why(out, 5) == OWN.format(4)
    assert rc == 1


def test_a_triangles_t_that_its_own_products_do_not_give_is_wrong():
    text = (
        "n = (B - A) x (C - A) = (6, -3, 2)\nn.v = -6 + 3 - 2 = -5\n"
        "n.(A - P0) = -6 + 6 - 4 = -4\nt = 5/4\n"
    )
    out, _ = run(["triangle", *TRIANGLE], text)
    assert verdicts(out)[3] == "wrong"
