"""What the answer to each kind of problem consists of, said once per kind: its parts (the
names of :data:`solver.answers.READERS`), the one-line sentence that says what the ray does
(a key of ``[practice-answers]`` and its values), and the blanks of a Moodle question (keys of
``[moodle]``). A problem's form is ``problems.of(kind).answer``; a shape's is its registry
entry's ``Kind.answer``, any shape's :data:`SHAPE` (read from its :class:`Crossings`) unless the
notes set its answer out their own way (plane, box, sphere). The answer key, the one-line
answer, the answer checker's expected values and the Moodle export read it from here.

Only keys and values live here; the words are in ``templates/``, the printing elsewhere.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from .core.crossings import Crossing, Crossings, Line
from .core.exact import sign
from .core.results import Solution
from .core.working import Eq, Sym
from .moodle_asks import (
    Ask,
    crossing_asks,
    discriminant_ask,
    number_ask,
    roots_behind,
    status_ask,
    wrong_reflections,
)
from .record import frozen

Sentence = tuple[str, dict[str, Any]]


@frozen
class Noun:
    """A shape named in a sentence (``{shape}``): its word is ``[shape-nouns]`` of ``kind``."""

    kind: str


def _shape_of(problem: dict[str, Any]) -> Any:
    """The shape of a problem: the entity with crossings (the other is the ray)."""
    return next(v for v in problem.values() if hasattr(v, "crossings"))


class AnswerForm:
    """The answer of one kind of problem. ``unit_vectors``: its answers are unit vectors
    (1/√6 forms even at the easy level of practice)."""

    #: the parts a question of this kind asks for (the checker marks them even when missing)
    asked: frozenset[str] = frozenset()
    #: the parts a teacher may weigh (a course file's or an exercise's [check] weights)
    weighable: tuple[str, ...] = ()

    unit_vectors = False

    def fields(self, solution: Solution) -> tuple[str, ...]:
        """The parts of the answer, by what happened."""
        raise NotImplementedError

    def roots(self, solution: Solution) -> tuple[Crossing, ...]:
        """Every point where the line meets the shape (``roots``, ``points``)."""
        return solution.result.crossings.items

    def first(self, solution: Solution) -> Any:
        """The first point of the shape the ray itself reaches (``first``), or None."""
        return solution.result.crossings.first_hit

    def sentence(self, solution: Solution) -> Sentence:
        """The key of ``[practice-answers]`` that says what the ray does, and its values."""
        raise NotImplementedError

    def reaches(self, solution: Solution) -> bool:
        """Whether the ray itself (t ≥ 0) reaches the shape (else a key's status is 'miss')."""
        return solution.result.crossings.fate() not in ("misses", "parallel", "behind")

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        """The lines of a Moodle question asking for the answer."""
        raise ValueError(f"no Moodle layout for a {solution.kind} problem")


class ShapeAnswer(AnswerForm):
    """Any shape's answer, from its crossings: the status, every point where the line meets
    it and the first the ray reaches; a point for each crossing the ray reaches in Moodle.
    ``points`` are the ``[moodle]`` keys of the first, second and only point."""

    asked = frozenset({"points", "status"})
    weighable = ("points", "first", "t")

    points = ("first-crossing", "second-crossing", "only-crossing")

    @property
    def reflected(self) -> ReflectOff:
        """The answer of a ray reflected off this shape."""
        return REFLECT_OFF

    def fields(self, solution: Solution) -> tuple[str, ...]:
        if not solution.result.crossings.items:
            return ("status", "first")
        return ("status", "roots", "points", "first")

    def sentence(self, solution: Solution) -> Sentence:
        found: Crossings = solution.result.crossings
        shape = {"shape": Noun(_shape_of(solution.problem).kind)}
        fate = found.fate()
        if fate in ("misses", "parallel"):
            return "shape-misses", shape
        if fate == "behind":
            return "shape-behind", shape
        if fate == "starts-on":
            values = shape | {"start": solution.problem["ray"].origin}
            if found.line is Line.ALONG and found.along[1] == sp.oo:
                return "shape-starts-on-along-ever", values
            if found.line is Line.ALONG and sign(found.along[1]) > 0:
                end = next(c for c in found.items if c.t == found.along[1])
                return "shape-starts-on-along", values | {"point": end.point, "t": end.t}
            if found.next is None:
                return "shape-starts-on-only", values
            return "shape-starts-on", values | {"point": found.next.point, "t": found.next.t}
        c = found.next if fate == "starts-inside" else found.first_hit
        return f"shape-{fate}", shape | {"point": c.point, "t": c.t}

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        return crossing_asks(solution.result.crossings, self.points)


class PlaneAnswer(ShapeAnswer):
    """§1.1: t, the point and the side (front or behind); a status when n·v = 0."""

    asked = frozenset({"point", "status"})
    weighable = ("point", "side", "t")

    def fields(self, solution: Solution) -> tuple[str, ...]:
        return ("t", "point", "side") if solution.result.status == "hit" else ("status",)

    def reaches(self, solution: Solution) -> bool:
        r = solution.result
        return r.status == "contained" or (r.status == "hit" and r.hit.ahead)

    def sentence(self, solution: Solution) -> Sentence:
        r = solution.result
        if r.status != "hit":
            return f"plane-{r.status}", {}
        hit = r.hit
        values = {"point": hit.point, "t": hit.t}
        if not hit.ahead:
            return "plane-behind-start", values
        if sign(hit.t) == 0:
            return "plane-at-start", values
        return f"plane-{r.side}", values

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        r = solution.result
        if r.status != "hit":
            right = "status-contained" if r.status == "contained" else "status-miss"
            plane = ("status-miss", "status-meets", "status-contained")
            others = (k for k in plane if k != right)
            return (status_ask(right, *others), number_ask("n-dot-v", r.n_dot_v, "side"))
        if not r.hit.ahead:  # the line meets it behind the start: t < 0 says so
            return (status_ask(), number_ask("t-only", r.hit.t, "t"))
        out = [Ask("point", "point", r.hit.point, weight="point")]
        if ask_side:  # n·v decides the side: it shares the side's weight with the drop-down
            side = f"side-{r.side}"
            other = "side-behind" if r.side == "front" else "side-front"
            out.append(number_ask("n-dot-v", r.n_dot_v, "side", 2))
            out.append(Ask("side", "side", choices=(side, other), weight="side", share=2))
        return tuple(out)


def _faces(faces) -> tuple[Eq, ...]:
    return tuple(Eq((Sym(f.name), f.value)) for f in faces)


class BoxAnswer(ShapeAnswer):
    """§1.2: the line's status, where it enters and leaves and through which faces."""

    asked = frozenset({"entry", "exit", "point", "status"})
    weighable = ("entry", "exit", "point", "t")

    def fields(self, solution: Solution) -> tuple[str, ...]:
        if solution.result.status == "miss":
            return ("status",)
        return ("status", "entry_t", "entry", "entry_faces", "exit_t", "exit", "exit_faces")

    def reaches(self, solution: Solution) -> bool:
        r = solution.result
        return r.status != "miss" and r.exit.ahead

    def sentence(self, solution: Solution) -> Sentence:
        r = solution.result
        if r.status == "miss":
            return "box-miss", {}
        entry, exit_ = r.entry, r.exit
        values = {
            "entry": entry.point,
            "entry_t": entry.t,
            "entry_faces": _faces(entry.faces),
            "exit": exit_.point,
            "exit_t": exit_.t,
            "exit_faces": _faces(exit_.faces),
        }
        if r.status == "touch":
            values["faces"] = _faces(tuple(dict.fromkeys(entry.faces + exit_.faces)))
            if not entry.ahead:
                return "box-touch-behind", values
            return ("box-touch-at-start" if sign(entry.t) == 0 else "box-touch"), values
        if not exit_.ahead:
            return "box-behind", values
        if sign(exit_.t) == 0:
            return "box-leaves-at-start", values
        if r.crossings.line is Line.ALONG and not entry.ahead:  # along a face from its start
            return "box-starts-on-along", values
        if not entry.ahead:
            return "box-starts-inside", values
        return ("box-starts-on" if sign(entry.t) == 0 else "box-hit"), values

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        r = solution.result
        if r.status == "miss":
            return (status_ask(),)
        if not r.exit.ahead:  # the line is in the box only behind the start
            return (
                status_ask(),
                number_ask("t-entry", r.entry.t, "t", 2),
                number_ask("t-exit", r.exit.t, "t", 2),
            )
        if r.status == "touch":
            return (Ask("point", "touch", r.entry.point, weight="point"),)
        out = []
        if r.entry.ahead:
            out.append(
                Ask("entry", "entry", r.entry.point, weight="entry", mistakes=(r.exit.point,))
            )
        out.append(Ask("exit", "exit", r.exit.point, weight="exit", mistakes=(r.entry.point,)))
        return tuple(out)


class SphereAnswer(ShapeAnswer):
    """§1.3: every root and its point, and the first the ray meets (any shape's parts and
    blanks, in the sphere's words)."""

    points = ("first-point", "second-point", "only-point")

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        asks = super().blanks(solution, ask_side)
        return asks if solution.result.crossings.items else (*asks, discriminant_ask(solution))

    def reaches(self, solution: Solution) -> bool:
        return solution.result.first_hit is not None

    @property
    def reflected(self) -> ReflectOff:
        return REFLECT_OFF_SPHERE

    def sentence(self, solution: Solution) -> Sentence:
        r, start = solution.result, solution.problem["ray"].origin
        if r.status == "miss":
            return "sphere-miss", {}
        first = r.first_hit
        if r.status == "tangent":
            hit = r.roots[0]
            values = {"point": hit.point, "t": hit.t}
            if first is None:
                return "sphere-tangent-behind", values
            return ("sphere-tangent-at-start" if sign(hit.t) == 0 else "sphere-tangent"), values
        near, far = r.roots
        if first is None:
            return "sphere-behind", {"t1": near.t, "t2": far.t}
        if sign(first.t) == 0:
            if first is far:
                return "sphere-leaves-at-start", {"start": start}
            return "sphere-starts-on", {"start": start, "point": far.point, "t": far.t}
        if first is far:
            return "sphere-starts-inside", {"point": far.point, "t": far.t}
        return "sphere-two", {"point": near.point, "t": near.t, "point2": far.point, "t2": far.t}


class MirrorAnswer(AnswerForm):
    """§1.4: light off a mirror: the unit normal and R."""

    asked = frozenset({"reflected", "status"})
    weighable = ("reflected", "normal", "light")

    unit_vectors = True
    words = "reflect"  # the [practice-answers] keys: reflect, reflect-grazing

    def fields(self, solution: Solution) -> tuple[str, ...]:
        return ("normal", "reflected")

    def first(self, solution: Solution) -> Any:
        return solution.result.hit

    def reaches(self, solution: Solution) -> bool:
        return solution.result.status != "miss"

    def named(self, solution: Solution) -> dict[str, Noun]:
        """The shape the sentence names: none for a mirror."""
        return {}

    def sentence(self, solution: Solution) -> Sentence:
        r = solution.result
        if r.status == "miss":
            return f"{self.words}-miss", self.named(solution)
        values: dict[str, Any] = {"reflected": r.reflected}
        if r.hit is not None:
            values |= {"point": r.hit.point, "t": r.hit.t}
        values |= self.named(solution)
        return (f"{self.words}-grazing" if r.grazing else self.words), values

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        r = solution.result
        if r.status == "miss":
            return (status_ask(),)
        wrong = wrong_reflections(r)
        return (Ask("reflected", "reflected", r.reflected, weight="reflected", mistakes=wrong),)


class ReflectOff(MirrorAnswer):
    """A ray reflected off a shape: where it first hits it (every root on the way), the unit
    normal there and R. ``words`` is the stem of its ``[practice-answers]`` keys, ``hit`` the
    ``[moodle]`` key of the hit point."""

    asked = frozenset({"hit", "reflected", "status"})
    weighable = ("hit", "reflected", "normal", "light")

    def __init__(self, words: str = "reflect-shape", hit: str = "hit-shape") -> None:
        self.words = words
        self.hit = hit

    def named(self, solution: Solution) -> dict[str, Noun]:
        return {"shape": Noun(_shape_of(solution.problem).kind)}

    def roots(self, solution: Solution) -> tuple[Crossing, ...]:
        """The mirror's crossings, as the reflection keeps them (nothing solves it again)."""
        return solution.result.crossings.items

    def fields(self, solution: Solution) -> tuple[str, ...]:
        if solution.result.status == "miss":  # the ray never reaches the shape
            met = bool(self.roots(solution))  # the line meets it behind the ray's start
            return ("status", "roots", "points", "first") if met else ("status", "first")
        return ("roots", "points", "first", "normal", "reflected")

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        r = solution.result
        roots = self.roots(solution)
        if r.status == "miss":
            return (
                status_ask(),
                *roots_behind(_shape_of(solution.problem).crossings(solution.problem["ray"])),
            )
        others = tuple(c.point for c in roots if c.point != r.hit.point)
        hit = Ask("hit", self.hit, r.hit.point, weight="hit", mistakes=others)
        wrong = wrong_reflections(r, solution)
        return (hit, Ask("reflected", "reflected", r.reflected, weight="reflected", mistakes=wrong))


class NormalAnswer(AnswerForm):
    """§1.4: the outward normal P − C at a point of a sphere, and the unit normal."""

    asked = frozenset({"normal"})
    weighable = ("normal", "unit_normal")

    unit_vectors = True

    def fields(self, solution: Solution) -> tuple[str, ...]:
        return ("normal", "unit_normal")

    def first(self, solution: Solution) -> Any:
        return None

    def reaches(self, solution: Solution) -> bool:
        return True

    def sentence(self, solution: Solution) -> Sentence:
        r = solution.result
        return "normal", {"point": r.point, "normal": r.normal, "unit_normal": r.unit_normal}

    def blanks(self, solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
        r = solution.result
        wrong = (-r.unit_normal, r.normal)
        return (Ask("unit_normal", "unit-normal", r.unit_normal, mistakes=wrong),)


SHAPE = ShapeAnswer()
PLANE = PlaneAnswer()
BOX = BoxAnswer()
SPHERE = SphereAnswer()
MIRROR = MirrorAnswer()
REFLECT_OFF = ReflectOff()
REFLECT_OFF_SPHERE = ReflectOff("reflect-sphere", "hit")
NORMAL = NormalAnswer()
