"""raysolve: the maths of ray tracing, solved exactly, with the working shown as the notes show it.

Library first: everything the CLI prints comes from these functions.

>>> from solver import solve_text
>>> solve_text("plane", ray="(1, 0, 0) + t(1, 0, -2)", plane="x + 2y - z - 3 = 0").result.hit.t
2/3

The names below are imported on first use (a module ``__getattr__``), so that ``import solver``
and the commands that solve nothing (``raysolve --version``, ``--help``) never load sympy.
"""

from __future__ import annotations

import sys
from importlib.machinery import PathFinder

#: typing is not imported here (it and re are most of what this package's first lines would
#: cost): ``python -m solver`` runs these lines before solver/__main__.py can catch a Ctrl-C
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any

__version__ = "0.1.0"

# name -> the module that defines it (relative to this package)
_LAZY = {
    "solve_text": ".api",
    "Box": ".core",
    "Plane": ".core",
    "Ray": ".core",
    "Solution": ".core",
    "Sphere": ".core",
    "Vec3": ".core",
    "reflect_direction": ".core",
    "reflect_off_sphere": ".core",
    "solve_box": ".core",
    "solve_plane": ".core",
    "solve_sphere": ".core",
    "sphere_normal": ".core",
    "Tutor": ".tutor",
}

__all__ = [
    "Box",
    "Plane",
    "Ray",
    "Solution",
    "Sphere",
    "Tutor",
    "Vec3",
    "__version__",
    "reflect_direction",
    "reflect_off_sphere",
    "solve_box",
    "solve_plane",
    "solve_sphere",
    "solve_text",
    "sphere_normal",
]

if TYPE_CHECKING:
    from .api import solve_text
    from .core import (
        Box,
        Plane,
        Ray,
        Solution,
        Sphere,
        Vec3,
        reflect_direction,
        reflect_off_sphere,
        solve_box,
        solve_plane,
        solve_sphere,
        sphere_normal,
    )
    from .tutor import Tutor


class _ReprsWithSolution:
    """Attaches the Jupyter reprs of a Solution (:mod:`.notebook`) right after
    ``solver.core.results`` is first imported, however it is reached (``from solver.api import
    solve_text`` included), as importing them here did before this package became lazy."""

    @staticmethod
    def find_spec(name: str, path: Any = None, target: Any = None) -> Any:
        if name != f"{__name__}.core.results":
            return None
        sys.meta_path.remove(_ReprsWithSolution)
        spec = PathFinder.find_spec(name, path)
        if spec is not None and spec.loader is not None:
            run = spec.loader.exec_module

            def exec_module(module: Any) -> None:
                run(module)
                from . import notebook as _notebook  # noqa: F401

            spec.loader.exec_module = exec_module  # type: ignore[method-assign]
        return spec


if f"{__name__}.core.results" not in sys.modules:
    sys.meta_path.insert(0, _ReprsWithSolution)  # type: ignore[arg-type]


def __getattr__(name: str) -> Any:
    """Import an API name the first time it is asked for, and keep it (PEP 562)."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    if name == "solve_text":
        from .api import solve_text as value
    elif name == "Tutor":
        from .tutor import Tutor as value
    else:
        from . import core

        value = getattr(core, name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
