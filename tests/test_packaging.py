"""The wheel carries every package and the data the code reads (templates/, exercises/)."""

import tomllib
from pathlib import Path

ROOT = Path(__file__).parent.parent


def _config() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_python_package_under_solver_is_listed_for_the_wheel():
    found = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for p in (ROOT / "solver").rglob("__init__.py")
        if "__pycache__" not in p.parts
    }
    assert found <= set(_config()["packages"]), "add the new package to pyproject.toml"


def test_data_files_the_code_reads_are_shipped():
    data = _config()["package-data"]
    patterns = {
        "solver.templates": data["solver.templates"],
        "solver.exercises": data["solver.exercises"],
    }
    for package, folder in (("solver.templates", "templates"), ("solver.exercises", "exercises")):
        shipped = {p for pattern in patterns[package] for p in (ROOT / folder).glob(pattern)}
        every = {
            p for p in (ROOT / folder).rglob("*") if p.is_file() and "__pycache__" not in p.parts
        }
        assert every <= shipped, (
            f"files in {folder}/ that the wheel would leave out: {every - shipped}"
        )
