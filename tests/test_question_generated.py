"""Typed questions, generated: a plane, a sphere or a box typed as students type them (spaces or
none, a leading minus, fractions and decimals, either order of the words), each in one of the
wordings below. Each is read as exactly the problem typed: the ray and the shape equal to what
the field readers make of the same text. It found 'x+2y-z-3=0' read as z − 3 = 0 and
'-y - 2x = 2' read as y − 2x = 2."""

from __future__ import annotations

import random

import pytest

from solver.errors import ParseError
from solver.parse import parse_box, parse_plane, parse_ray, parse_sphere
from solver.parse.question import QuestionError, read_question

PLANES = (
    "Find where the ray {r} meets the plane {s}.",
    "Where does the ray {r} meet the plane {s}?",
    "ray {r}, plane {s}: where do they meet, and which side is hit?",
    "The ray P = {r} hits the plane {s}. Find the point.",
    "Does the ray {r} intersect the plane {s}?",
    "Find the intersection of {r} with {s}",
    "Let the plane be {s} and the ray {r}. Find where they meet.",
)
SPHERES = (
    "Find where the ray {r} meets the sphere {s}.",
    "Where does the ray {r} hit the sphere {s}? Give every root.",
    "The sphere {s} and the ray {r}: find where they meet.",
)
BOXES = (
    "Find where the ray {r} enters and leaves the box {s}.",
    "Does the ray {r} hit the box {s}? Give the entry and exit faces.",
    "The box {s} and the ray {r}: where does the ray enter and leave?",
)


class Typist:
    """A student typing: a space here and there, numbers of every form."""

    def __init__(self, seed: int):
        self.rng = random.Random(seed)

    def space(self) -> str:
        return self.rng.choice(["", " "])

    def vector(self, nonzero: bool = False) -> str:
        while True:
            parts = [self.rng.randint(-5, 5) for _ in range(3)]
            if not nonzero or any(parts):
                return "(" + ("," + self.space()).join(map(str, parts)) + ")"

    def ray(self) -> str:
        return f"{self.vector()}{self.space()}+{self.space()}t{self.vector(nonzero=True)}"

    def plane(self) -> str:
        text = ""
        for i, axis in enumerate(self.rng.sample("xyz", self.rng.randint(1, 3))):
            sign = self.rng.choice(["+", "-", "−"]) if i else self.rng.choice(["", "-"])
            coefficient = self.rng.choice(["", "2", "3", "1/2", "0.5"])
            text += (self.space() + sign + self.space() if i else sign) + coefficient + axis
        return f"{text}{self.space()}={self.space()}{self.rng.randint(-9, 9)}"

    def sphere(self) -> str:
        squares = []
        for axis in "xyz":
            k = self.rng.randint(-3, 3)
            squares.append(f"{axis}^2" if k == 0 else f"({axis}{'-' if k > 0 else '+'}{abs(k)})^2")
        joined = (self.space() + "+" + self.space()).join(squares)
        return f"{joined}{self.space()}={self.space()}{self.rng.randint(1, 30)}"

    def box(self) -> str:
        lows = [self.rng.randint(-5, 0) for _ in range(3)]
        highs = [low + self.rng.randint(1, 6) for low in lows]
        sp, comma = self.space, "," + self.space()
        bounds = list(zip("xyz", lows, highs, strict=True))
        if self.rng.random() < 0.5:
            return comma.join(f"{a}{sp()}={sp()}{v}" for a, lo, hi in bounds for v in (lo, hi))
        return comma.join(f"{lo}{sp()}<={sp()}{a}{sp()}<={sp()}{hi}" for a, lo, hi in bounds)


SHAPES = {
    "plane": (PLANES, parse_plane),
    "sphere": (SPHERES, parse_sphere),
    "box": (BOXES, parse_box),
}


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_every_generated_question_is_read_as_typed(shape):
    """Read as the field readers read the same text; refused where they refuse it ('2,0' with
    no space after the comma is taken for a decimal comma, by both)."""
    wordings, parse = SHAPES[shape]
    typist = Typist(sorted(SHAPES).index(shape))
    read = 0
    for _ in range(250):
        ray, typed = typist.ray(), getattr(typist, shape)()
        question = typist.rng.choice(wordings).format(r=ray, s=typed)
        try:
            expected = parse(typed)
        except ParseError:
            with pytest.raises(QuestionError):
                read_question(question)
            continue
        reading = read_question(question)
        assert (reading.key, reading.values["ray"]) == (shape, parse_ray(ray)), question
        assert reading.values[shape] == expected, question
        read += 1
    assert read >= 200
