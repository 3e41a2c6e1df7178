"""The one table of shapes: how each kind is named, read from text and offered on the command
line. Everything else about a shape (its crossings, normal, working, float and bounded forms)
is its own module's, in :mod:`solver.core.shapes`; the CLI, the API, the checker, practice,
documents, plots, JSON and scenes find a kind here, and nothing else tests a kind's name.

Adding a shape: its module in ``solver/core/shapes/``, its words in ``templates/``, a reader
in ``solver/parse/`` if it needs a new syntax, and one line in :data:`SHAPES` below (or, at run
time, ``problems.register_shape(Kind(...))``). Its solution graph, marking and working checks
come from its crossings (``Kind.graph`` adds quantities of its own); see docs/adding-a-shape.md.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from .errors import RaysolveError
from .record import frozen


class _Later:
    """A class or function imported the first time it is used: called, asked for an attribute,
    or the class in an isinstance test. So the table itself loads no sympy, and a command line
    that only lists the kinds (``raysolve --help``) stays fast."""

    def __init__(self, name: str, find: Callable[[], Any]) -> None:
        self._name = name
        self._find = find
        self._target: Any = None

    def _get(self) -> Any:
        if self._target is None:
            self._target = self._find()
        return self._target

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self._get()(*args, **kwargs)

    def __getattr__(self, name: str) -> Any:
        if name in ("_name", "_find", "_target"):  # not yet set (a copy being made)
            raise AttributeError(name)
        return getattr(self._get(), name)

    def __instancecheck__(self, obj: object) -> bool:
        return isinstance(obj, self._get())

    def __subclasscheck__(self, cls: type) -> bool:
        return issubclass(cls, self._get())

    def __eq__(self, other: object) -> bool:
        target = other._get() if isinstance(other, _Later) else other
        return self._get() == target

    def __hash__(self) -> int:
        return hash(self._get())

    def __repr__(self) -> str:
        return f"<{self._name}, imported when used>"


def _classes() -> dict[str, Any]:
    from .core.shapes import Box, Cylinder, Plane, Sphere, Triangle

    return {
        "Plane": Plane,
        "Box": Box,
        "Sphere": Sphere,
        "Cylinder": Cylinder,
        "Triangle": Triangle,
    }


def _readers() -> dict[str, Any]:
    from .parse import parse_box, parse_plane, parse_sphere
    from .parse.solids import parse_cylinder, parse_triangle

    return {
        "plane": parse_plane,
        "box": parse_box,
        "sphere": parse_sphere,
        "cylinder": parse_cylinder,
        "triangle": parse_triangle,
    }


def _modules() -> dict[str, Any]:
    from .core.shapes import box_working, cylinder_working, plane, sphere_working, triangle

    return {
        "plane": plane,
        "box": box_working,
        "sphere": sphere_working,
        "cylinder": cylinder_working,
        "triangle": triangle,
    }


def _markers() -> dict[str, Any]:
    from .check import kindhooks
    from .check.anyshape import mark_any

    return {"any": mark_any, "box-entry-exit": kindhooks.ENTRY_EXIT, "plane-side": kindhooks.side}


def _form(name: str) -> _Later:
    def find() -> Any:
        from . import answer_forms

        return getattr(answer_forms, name)

    return _Later(f"the answer form {name}", find)


def _marker(name: str) -> _Later:
    return _Later(f"the checker's {name} marker", lambda: _markers()[name])


def _class(name: str) -> _Later:
    return _Later(f"solver.core.shapes.{name}", lambda: _classes()[name])


def _reader(kind: str) -> _Later:
    return _Later(f"the {kind} reader", lambda: _readers()[kind])


def _of(kind: str, name: str) -> _Later:
    return _Later(f"{kind}'s {name}", lambda: getattr(_modules()[kind], name))


@frozen
class Kind:
    """One kind of shape: ``name`` (the command, the option, the JSON kind and the scene
    file's key), its class, its reader, the help a student sees, and how the checker marks an
    answer to it (``mark``: any shape's marker, from its crossings, unless it has its own), and
    what its answer consists of (``answer``: any shape's form, from its crossings, unless the
    notes set it out their own way; see :mod:`solver.answer_forms`), and (``graph``, optional)
    the quantities it adds to its problems' solution graph (:mod:`solver.check.graph`)."""

    name: str
    shape: type  # the class (imported when first used, as are the functions below)
    read: Callable[[str], Any]
    solve: Callable[[Any, Any], Any]  # (ray, shape) → Solution: the notes' working, exactly
    conclude: Callable[..., None]  # (working, ray, shape, result): what the ray itself does
    example: str  # the shape as typed, for --help
    ray: str  # a ray that meets it, for the command's example
    summary: str  # what the command finds
    section: str = ""  # where the notes teach it
    mark: Callable[..., Any] = _marker("any")  # (answer, Context) → readings' marks
    answer: Any = _form("SHAPE")  # an AnswerForm: its parts, its sentence, its Moodle blanks
    graph: Callable[[Any], None] | None = None  # adds its own quantities to the solution graph
    #: (optional) the parts of its answer the any-shape marker leaves to it, marked from the
    #: solution graph after the points: ``(marked, answer, Context)`` (the plane's side)
    own_marks: Callable[..., None] | None = None
    #: (optional) how its points are told apart where they are not a set (the box's entry and
    #: exit: ``pair`` and ``misplaced``, see :mod:`solver.check.kindhooks`)
    apart: Any = None
    #: the variants of the checker's sentences about it (``object``, ``line``, ``first`` in
    #: templates/steps-check.toml), where it has its own; else any shape's, with its name
    words: Mapping[str, str] | None = None
    #: its practice generators, 'module:function' in solver/practice (a ray and the shape; a
    #: ray reflected off it), or "" for none: data, read by solver.practice, never imported here;
    #: a shape registered at run time (a plug-in, a test) gives the function ``draw(d, level)``
    practice: str | Callable[..., Any] = ""
    practice_reflect: str | Callable[..., Any] = ""
    #: its entries in the accuracy study, 'module:NAME' in solver/numeric/kinds (a ray and the
    #: shape; a ray reflected off it), or "" for none: data, read by solver.numeric.kinds; a
    #: shape registered at run time gives its StudyKind itself
    study: Any = ""
    study_reflect: Any = ""
    #: (optional) its form in a scene file other than a string, by name in solver/scene/geometry
    #: (``FORMS``: a triangle's corners as a list, a cylinder as a table): data, never imported
    scene: str = ""

    @property
    def option(self) -> str:
        return f"--{self.name}"


SHAPES: dict[str, Kind] = {
    k.name: k
    for k in (
        Kind(
            "plane",
            _class("Plane"),
            _reader("plane"),
            _of("plane", "solve_plane"),
            _of("plane", "conclude"),
            "x + 2y - z - 3 = 0",
            "(1, 0, 0) + t(1, 0, -2)",
            "Where a ray meets a plane, and whether it hits the front or the back",
            "§1.1",
            answer=_form("PLANE"),
            own_marks=_marker("plane-side"),
            words={"object": "plane", "line": "plane", "first": "plane", "t": "plane-t"},
            practice="plane:draw",
            study="plane:PLANE",
        ),
        Kind(
            "box",
            _class("Box"),
            _reader("box"),
            _of("box", "solve_box"),
            _of("box", "conclude"),
            "x=0, x=5, y=0, y=4, z=0, z=-2",
            "(9, 0, 0) + t(-1, 0.5, -0.5)",
            "Which faces of an axis-aligned box a ray crosses: entry and exit",
            "§1.2",
            answer=_form("BOX"),
            apart=_marker("box-entry-exit"),
            words={
                "object": "box",
                "line": "box",
                "first": "box",
                "touch": "touch",  # the ray only touches it
                "off": "box-plane",  # on a face's plane, outside the box
                "behind": "shape",  # one point more, behind the start
                "inside": "box-inside",  # the ray starts inside: it only leaves
            },
            graph=_of("box", "graph"),
            practice="box:draw",
            study="box:BOX",
        ),
        Kind(
            "sphere",
            _class("Sphere"),
            _reader("sphere"),
            _of("sphere", "solve_sphere"),
            _of("sphere", "conclude"),
            "x^2 + y^2 + z^2 = 5",
            "(-3, 0, 0) + t(1, 1, 0)",
            "Every point where a ray meets a sphere, and which it meets first",
            "§1.3",
            answer=_form("SPHERE"),
            words={"object": "sphere", "line": "line", "first": "first"},
            practice="sphere:draw",
            practice_reflect="sphere:draw_reflect",
            study="sphere:SPHERE",
            study_reflect="reflect:REFLECT_SPHERE",
        ),
        Kind(
            "cylinder",
            _class("Cylinder"),
            _reader("cylinder"),
            _of("cylinder", "solve_cylinder"),
            _of("cylinder", "conclude"),
            "from (0, 0, 0) to (0, 2, 0) radius 1",
            "(-5, 1, 0) + t(1, 0, 0)",
            "Every point where a ray meets a cylinder (its side and caps), and which comes first",
            graph=_of("cylinder", "graph"),
            practice="cylinder:draw",
            scene="table",
        ),
        Kind(
            "triangle",
            _class("Triangle"),
            _reader("triangle"),
            _of("triangle", "solve_triangle"),
            _of("triangle", "conclude"),
            "(0, 0, 0), (1, 0, 0), (0, 1, 0)",
            "(1/4, 1/4, 5) + t(0, 0, -1)",
            "Where a ray meets a triangle: its plane, then inside or outside",
            graph=_of("triangle", "graph"),
            practice="triangle:draw",
            scene="corners",
        ),
    )
}


#: the mirror's practice generator (light off a plane mirror, §1.4), and its section
MIRROR_PRACTICE = "reflect:draw"


def practice_kinds() -> dict[str, tuple[Any, str]]:
    """Every kind of problem a practice set can be drawn for: (its generator, 'module:function'
    in solver/practice or the function, and the notes' section). A shape's come from its
    registration, a reflection off it from ``practice_reflect``; the mirror is §1.4's."""
    out = {k: (s.practice, s.section.lstrip("§")) for k, s in SHAPES.items() if s.practice}
    out["reflect"] = (MIRROR_PRACTICE, "1.4")
    out |= {
        f"reflect-{k}": (s.practice_reflect, "1.4") for k, s in SHAPES.items() if s.practice_reflect
    }
    return out


#: the accuracy study's light along a direction off a mirror plane (§1.4)
MIRROR_STUDY = "reflect:REFLECT"


def study_kinds() -> dict[str, Any]:
    """Every kind the accuracy study measures, in the bench's order, with its entry
    ('module:NAME' in solver/numeric/kinds): the shapes', the mirror's, the reflections'."""
    out = {k: s.study for k, s in SHAPES.items() if s.study}
    out["reflect"] = MIRROR_STUDY
    out |= {f"reflect-{k}": s.study_reflect for k, s in SHAPES.items() if s.study_reflect}
    return out


def kind(name: str) -> Kind:
    """The kind called ``name``; an unknown name gets the list of the known ones."""
    try:
        return SHAPES[name]
    except KeyError:
        known = ", ".join(SHAPES)
        raise RaysolveError(f"no kind of shape {name!r}; the kinds are {known}") from None


def of(shape: object) -> Kind:
    """The kind of a shape object."""
    return SHAPES[shape.kind]  # type: ignore[attr-defined]


def solve(ray, shape):
    """The shape's exact Solution for the ray, with the notes' working."""
    return of(shape).solve(ray, shape)


def shape_in(problem: dict) -> object | None:
    """The shape of a problem (``Solution.problem``), whichever kind it is."""
    return next((problem[k] for k in SHAPES if problem.get(k) is not None), None)
