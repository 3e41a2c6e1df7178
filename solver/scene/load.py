"""Scene files (TOML) → a :class:`~solver.scene.model.Scene`, every error with the file's line.

Each object is written the way the solving commands take it (``sphere = "x^2 + y^2 + z^2 = 16"``)
and parsed by :mod:`solver.parse`; nothing is evaluated. tomllib reports no positions, so a
small scan of the text finds the line of each table and key (:mod:`.reader`). The shapes'
values are read in :mod:`.geometry`; the tables (materials, objects, lights, ray, camera) here.
"""

from __future__ import annotations

import difflib
import re
import tomllib
from fractions import Fraction
from pathlib import Path
from typing import Any

import sympy as sp

from ..core.exact import sign
from ..errors import RaysolveError
from ..filein import InputFileError, read_regular
from ..parse import parse_ray, parse_vector
from ..registry import SHAPES  # the kinds a scene object can be
from .geometry import _shape
from .model import FRESNEL_METHODS, MATERIAL_KINDS, WHITE, Camera, Light, Material, Primitive, Scene
from .reader import MAX_SCENE_BYTES, SceneError, _make, _Reader, check_shape, too_many_digits

_TOP = {"name", "max_bounces", "background", "ambient", "size", "ray", "camera"}
_TOP |= {"object", "light", "material"}
_OBJECT = {"name", "material", "colour", "color", "ior", "fresnel"}  # and a kind of SHAPES
_MATERIAL = {"kind", "colour", "color", "ior", "fresnel"}
_LIGHT = {"name", "position", "colour", "color", "intensity"}
_CAMERA = {"eye", "look_at", "up", "width", "fov"}
MAX_BOUNCES = 64
MAX_OBJECTS = 1000
MAX_LIGHTS = 100
MAX_WIDTH = 1000  # the image plane one unit ahead: wider is a field of view within 0.12° of 180°
MAX_FOV = 179  # degrees


def find_scene(path: str | Path) -> Path:
    """The file itself, or, when there is no such file, the scene shipped with raysolve by that
    name: ``sample``, ``sample.toml`` or ``exercises/scenes/sample.toml`` from any folder."""
    path = Path(path)
    if path.exists() or not (path.parent == Path() or path.parent.as_posix() == "exercises/scenes"):
        return path
    from ..resources import exercises_dir

    shipped = exercises_dir() / "scenes" / (path.stem + ".toml")
    return shipped if path.suffix in ("", ".toml") and shipped.is_file() else path


def load_scene(path: str | Path) -> Scene:
    """Read a scene file (or a shipped scene by name, :func:`find_scene`); every problem is a
    :class:`SceneError` naming the file and line."""
    given = Path(path)
    path = find_scene(given)
    try:
        data = read_regular(path, MAX_SCENE_BYTES, "scene")  # a FIFO is refused, not waited on
    except InputFileError as err:
        raise SceneError(str(given), None, f"cannot read the scene file: {err.reason}") from None
    except OSError as err:
        raise SceneError(str(given), None, f"cannot read the scene file ({err.strerror})") from None
    if len(data) > MAX_SCENE_BYTES:
        raise SceneError(
            str(given),
            None,
            f"the file is larger than {MAX_SCENE_BYTES // 1024} KB: too big for a scene",
        )
    from .reader import scene_text  # UTF-8, a byte-order mark dropped

    return parse_scene(scene_text(data, path.name), path.name)


def parse_scene(text: str, source: str = "scene.toml") -> Scene:
    text = text.removeprefix("\ufeff")  # a byte-order mark, as Windows editors write one
    if len(text) > MAX_SCENE_BYTES:
        raise SceneError(source, None, f"the text is longer than {MAX_SCENE_BYTES // 1024} KB")
    check_shape(source, text)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        m = re.search(r"\(at line (\d+), column (\d+)\)", str(err))
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", str(err))
        line = int(m[1]) if m else None
        raise SceneError(source, line, f"this is not valid TOML: {message}") from None
    except (RecursionError, MemoryError):  # check_shape should have stopped it; in case not
        raise SceneError(source, None, "this TOML is nested too deeply to read") from None
    except ValueError:  # Python's own bound on int(): an integer of more than 4300 digits
        raise too_many_digits(source, text) from None
    r = _Reader(source, text)
    _check_tables(r, data)
    r.check_keys(data, _TOP, "a scene", "")
    materials = _materials(r, data.get("material", {}))
    objects = data.get("object", [])
    if isinstance(objects, dict):
        raise r.fail("each object is an [[object]] table (two brackets)", "object")
    if not isinstance(objects, list) or not objects:
        raise r.fail("the scene has no objects: add [[object]] tables", "")
    if len(objects) > MAX_OBJECTS:
        raise r.fail(
            f"the scene has {len(objects)} objects; raysolve takes at most {MAX_OBJECTS}",
            "object",
            MAX_OBJECTS,
        )
    prims = tuple(_object(r, i, obj, materials) for i, obj in enumerate(objects))
    names = [p.name for p in prims]
    for i, n in enumerate(names):
        if names.index(n) != i:
            raise r.fail(
                f"two objects are called {n!r}: give each its own name", "object", i, "name"
            )
    light_tables = data.get("light", [])
    if not isinstance(light_tables, list) or not all(isinstance(t, dict) for t in light_tables):
        raise r.fail(
            "each light is a [[light]] table (two brackets), with its position in it", "light"
        )
    if len(light_tables) > MAX_LIGHTS:
        raise r.fail(
            f"the scene has {len(light_tables)} lights; raysolve takes at most {MAX_LIGHTS}",
            "light",
            MAX_LIGHTS,
        )
    lights = tuple(_light(r, i, lt) for i, lt in enumerate(light_tables))
    ray = _ray(r, data.get("ray"))
    camera = _camera(r, data.get("camera"))
    if ray is None and camera is None:
        raise r.fail('the scene needs a ray (ray = "(0, 1, 5) + t(0, 0, -1)") or a [camera]', "")
    bounces = data.get("max_bounces", 4)
    if not isinstance(bounces, int) or isinstance(bounces, bool) or not 0 <= bounces <= MAX_BOUNCES:
        raise r.fail(
            f"max_bounces must be a whole number from 0 to {MAX_BOUNCES}", "", None, "max_bounces"
        )
    ambient = r.number(data.get("ambient", "1/10"), "ambient", "", None, "ambient")
    if sign(ambient) < 0:
        raise r.fail("ambient cannot be negative", "", None, "ambient")
    background = r.colour(data.get("background", [0, 0, 0]), "background", "", None, "background")
    return Scene(
        primitives=prims,
        lights=lights,
        ray=ray,
        camera=camera,
        max_bounces=bounces,
        background=background,
        ambient=ambient,
        size=_size(r, data.get("size", "320x240")),
        name=str(data.get("name", Path(source).stem)),
        source=source,
        materials=materials,
    )


_TABLES = {"object": "[[object]]", "light": "[[light]]", "material": "[material.NAME]"}
_TABLES |= {"camera": "[camera]", "ray": "[ray]"}


def _check_tables(r: _Reader, data: dict) -> None:
    """A table the scene does not have ([[objects]], [camara]) named with its line, and the
    table it most likely meant."""
    for key, value in data.items():
        many = isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)
        if key in _TOP or not (isinstance(value, dict) or many):
            continue  # a plain setting: check_keys names it
        close = difflib.get_close_matches(key, sorted(_TABLES), n=1, cutoff=0.5)
        brackets = "[[{}]]" if many else "[{}]"
        guess = f"did you mean {_TABLES[close[0]]}? " if close else ""
        raise r.fail(
            f"a scene has no {brackets.format(key)} table ({guess}it has "
            f"{', '.join(_TABLES.values())})",
            "",
            None,
            key,
        )


def parse_size(text: str) -> tuple[int, int]:
    """'320x240' → (320, 240)."""
    m = re.fullmatch(r"\s*(\d+)\s*[x×X,]\s*(\d+)\s*", text)
    if not m or not (0 < int(m[1]) <= 8192 and 0 < int(m[2]) <= 8192):
        raise RaysolveError(
            f"a size is written WIDTHxHEIGHT, such as 320x240 (each 1 to 8192), not {text!r}"
        )
    return int(m[1]), int(m[2])


def _size(r: _Reader, value: Any) -> tuple[int, int]:
    if isinstance(value, list) and len(value) == 2 and all(isinstance(v, int) for v in value):
        value = f"{value[0]}x{value[1]}"
    if not isinstance(value, str):
        raise r.fail('size is written "320x240"', "", None, "size")
    try:
        return parse_size(value)
    except RaysolveError as err:
        raise r.fail(str(err), "", None, "size") from None


def _material(r: _Reader, data: dict, name: str, table: str, index=None) -> Material:
    kind = data.get("kind", name)
    if kind not in MATERIAL_KINDS:
        raise r.fail(
            f"unknown material {kind!r}: a material is matte, mirror or glass "
            "(or a name defined in a [material.NAME] table)",
            table,
            index,
            "kind" if "kind" in data else "material",
        )
    key = r.one_of(data, ("colour", "color"), table, index)
    colour = data.get(key)
    col = WHITE if colour is None else r.colour(colour, "the colour", table, index, key)
    if colour is None and kind == "matte":
        col = (sp.Rational(4, 5),) * 3
    if kind != "matte":  # a mirror or glass passes light on: more than all of it never fades
        r.a_share(col, kind, table, index, key)
    ior, fresnel = None, None
    if kind == "glass":
        ior = r.number(data.get("ior", "3/2"), "the index of refraction", table, index, "ior")
        if sign(ior) <= 0:
            raise r.fail(
                f"the index of refraction must be positive, not {ior}", table, index, "ior"
            )
        fresnel = _fresnel(r, data.get("fresnel", False), table, index)
    else:
        for key in ("ior", "fresnel"):
            if key in data:
                raise r.fail(f"{key} belongs to glass, not to a {kind} material", table, index, key)
    return Material(kind, name, col, ior, fresnel)


def _fresnel(r: _Reader, value: Any, table: str, index) -> str | None:
    if value is False:
        return None
    if value is True:
        return "schlick"
    if value in FRESNEL_METHODS:
        return value
    raise r.fail(
        'fresnel is true (Schlick\'s weights), "schlick", "fresnel" or false',
        table,
        index,
        "fresnel",
    )


def _materials(r: _Reader, data: Any) -> dict[str, Material]:
    if not isinstance(data, dict):
        raise r.fail("materials are tables [material.NAME]", "")
    out = {}
    for name, table in data.items():
        if not isinstance(table, dict):
            raise r.fail(f"material {name!r} must be a table [material.{name}]", f"material.{name}")
        r.check_keys(table, _MATERIAL, f"material {name!r}", f"material.{name}")
        if "kind" not in table:
            raise r.fail(
                f'material {name!r} needs kind = "matte", "mirror" or "glass"', f"material.{name}"
            )
        out[name] = _material(r, table, name, f"material.{name}")
    return out


def _object(r: _Reader, i: int, obj: dict, materials: dict[str, Material]) -> Primitive:
    r.check_keys(obj, _OBJECT | set(SHAPES), f"object {i + 1}", "object", i)
    kinds = [k for k in SHAPES if k in obj]
    if len(kinds) != 1:
        said = ", ".join(kinds) if kinds else "none"
        *most, last = SHAPES
        raise r.fail(
            f"object {i + 1} must be exactly one of {', '.join(most)} or {last} (it has {said})",
            "object",
            i,
        )
    kind = kinds[0]
    name = str(obj.get("name", f"{kind} {i + 1}"))
    shape = _shape(r, kind, obj[kind], i)
    mat_name = obj.get("material", "matte")
    if not isinstance(mat_name, str):
        raise r.fail(
            "material is a name: matte, mirror, glass or a [material.NAME]", "object", i, "material"
        )
    if mat_name not in materials and mat_name not in MATERIAL_KINDS:
        known = ", ".join([*MATERIAL_KINDS, *materials])
        raise r.fail(
            f"unknown material {mat_name!r}: the materials here are {known}",
            "object",
            i,
            "material",
        )
    extra = {k: obj[k] for k in ("colour", "color", "ior", "fresnel") if k in obj}
    if mat_name in materials and not extra:
        material = materials[mat_name]
    elif mat_name in materials:
        raise r.fail(
            f"the material {mat_name!r} is defined in its own table: "
            "set its colour, ior and fresnel there",
            "object",
            i,
            next(iter(extra)),
        )
    else:
        material = _material(r, {"kind": mat_name, **extra}, mat_name, "object", i)
    line = r.lines.line("object", i, kind) or 0
    return Primitive(name, shape, material, line)


def _light(r: _Reader, i: int, data: dict) -> Light:
    r.check_keys(data, _LIGHT, f"light {i + 1}", "light", i)
    if "position" not in data:
        raise r.fail(f'light {i + 1} needs a position, e.g. position = "(4, 6, 6)"', "light", i)
    pos = r.parsed(parse_vector, data["position"], "the light's position", "light", i, "position")
    key = r.one_of(data, ("colour", "color"), "light", i)
    col = r.colour(data.get(key, [1, 1, 1]), "the light's colour", "light", i, key)
    intensity = r.number(data.get("intensity", 1), "the intensity", "light", i, "intensity")
    if sign(intensity) < 0:
        raise r.fail("a light's intensity cannot be negative", "light", i, "intensity")
    line = r.lines.line("light", i) or 0
    return Light(str(data.get("name", f"light {i + 1}")), pos, col, intensity, line)


def _ray(r: _Reader, value: Any):
    from ..core import Ray

    if value is None:
        return None
    if isinstance(value, str):
        return r.parsed(parse_ray, value, "the ray", "", None, "ray")
    if isinstance(value, dict):
        r.check_keys(value, {"origin", "direction"}, "the ray", "ray")
        if set(value) != {"origin", "direction"}:
            raise r.fail("[ray] needs origin and direction", "ray")
        o = r.parsed(parse_vector, value["origin"], "the ray's origin", "ray", None, "origin")
        d = r.parsed(
            parse_vector, value["direction"], "the ray's direction", "ray", None, "direction"
        )
        return _make(r, Ray, [o, d], ("ray", None, "direction"))
    raise r.fail('the ray is a string "(0, 1, 5) + t(0, 0, -1)" or a [ray] table', "", None, "ray")


def _camera(r: _Reader, data: Any):
    if data is None:
        return None
    if not isinstance(data, dict):
        raise r.fail("the camera is a [camera] table", "camera")
    r.check_keys(data, _CAMERA, "the camera", "camera")
    for key in ("eye", "look_at"):
        if key not in data:
            raise r.fail(f"the camera needs {key}", "camera")
    eye = r.parsed(parse_vector, data["eye"], "the eye", "camera", None, "eye")
    at = r.parsed(parse_vector, data["look_at"], "look_at", "camera", None, "look_at")
    up = r.parsed(parse_vector, data.get("up", "(0, 1, 0)"), "up", "camera", None, "up")
    width = _width(r, data)
    if (at - eye).is_zero():
        raise r.fail(
            "the camera looks at its own eye: look_at must differ from eye",
            "camera",
            None,
            "look_at",
        )
    if (at - eye).cross(up).is_zero():
        raise r.fail(
            "up is along the line of sight: choose an up the camera is not looking along",
            "camera",
            None,
            "up",
        )
    return Camera(eye, at, up, width)


def _width(r: _Reader, data: dict) -> sp.Expr:
    """The image plane's width one unit ahead of the eye: ``width``, or ``fov`` (the horizontal
    field of view in degrees) as width = 2·tan(fov/2) — exact when that is a plain surd (60° is
    2/√3), else the nearest fraction with a denominator up to a million."""
    if "fov" in data and "width" in data:
        raise r.fail("give the camera's fov or its width, not both", "camera", None, "fov")
    if "fov" not in data:
        width = r.number(data.get("width", 1), "the width", "camera", None, "width")
        if sign(width) <= 0 or sign(width - MAX_WIDTH) > 0:
            raise r.fail(
                f"the image plane's width must be more than 0 and at most {MAX_WIDTH} "
                "(one unit ahead of the eye)",
                "camera",
                None,
                "width",
            )
        return width
    fov = r.number(data["fov"], "the field of view", "camera", None, "fov")
    if sign(fov) <= 0 or sign(fov - MAX_FOV) > 0:
        raise r.fail(
            f"fov is the field of view in degrees, more than 0 and at most {MAX_FOV}, not {fov}",
            "camera",
            None,
            "fov",
        )
    width = 2 * sp.tan(sp.pi * fov / 360) if fov.is_Rational else None
    plain = width is not None and not width.has(sp.tan, sp.pi)
    if plain and all(p.base.is_Rational for p in width.atoms(sp.Pow)):
        return width
    near = Fraction(float(2 * sp.tan(sp.pi * fov / 360))).limit_denominator(10**6)
    return sp.Rational(near.numerator, near.denominator)
