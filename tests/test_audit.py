"""The audit: no user text can reach eval, exec, sympify, parse_expr, pickle or a shell.

Two halves. Statically, every module under solver/ is read with :mod:`ast` (so comments and
strings do not count) and may not call or import any of the dangerous names below; the
allow-list is empty and must stay so. Dynamically, injections go through every input raysolve
reads (each solving command's options, ``check`` ids and answers, batch CSV cells, scene files,
document and practice options) under a tripwire (tests/hostile_support.py) that records any shell
command, process, pickle, compile of the payload, or any string reaching sympy's parser; each
must be refused with raysolve's own one-line error (exit 2) and leave no file behind.
"""

from __future__ import annotations

import ast
import csv
import io
from pathlib import Path

import pytest
from hostile_support import ROOT, assert_own_error, invoke, tripwire

SOLVER = ROOT / "solver"

#: called by name or as an attribute (``sp.sympify``), or imported from anywhere
BANNED_CALLS = {
    "eval",
    "exec",
    "compile",
    "__import__",
    "sympify",
    "parse_expr",
    "lambdify",
    "import_module",
    "system",
    "popen",
    "execv",
    "execvp",
    "execl",
    "spawnv",
    "spawnl",
    "loads",
    "load",
    "getstatusoutput",
    "getoutput",
    "breakpoint",
}
#: attribute calls that are fine though their last name is banned: (object, attribute)
SAFE_ATTRIBUTE_CALLS = {
    ("re", "compile"),
    ("json", "loads"),
    ("json", "load"),
    ("tomllib", "loads"),
    ("tomllib", "load"),
}
BANNED_MODULES = {
    "pickle",
    "cPickle",
    "dill",
    "marshal",
    "shelve",
    "subprocess",
    "pty",
    "code",
    "codeop",
    "ctypes",
    "sympy.parsing",
    "sympy.parsing.sympy_parser",
}
#: owners whose load/loads run code or build arbitrary objects
RISKY_LOADERS = ("pickle", "marshal", "yaml", "dill", "shelve", "np", "numpy", "torch", "joblib")
#: (path relative to solver/, name) pairs allowed on purpose; there are none, keep it that way
ALLOW: set[tuple[str, str]] = set()


def _modules() -> list[Path]:
    return sorted(p for p in SOLVER.rglob("*.py") if "__pycache__" not in p.parts)


def _dotted(node: ast.AST) -> str:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        inner = _dotted(node.value)
        return f"{inner}.{node.attr}" if inner else node.attr
    return ""


def findings(source: str, name: str = "<test>") -> list[str]:
    """Every dangerous call, import or attribute in ``source``, as 'line: what'."""
    tree = ast.parse(source, name)
    found: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if _banned_module(alias.name):
                    found.append(f"{node.lineno}: import {alias.name}")
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if _banned_module(module):
                found.append(f"{node.lineno}: from {module} import …")
            for alias in node.names:
                if alias.name in BANNED_CALLS - {"load", "loads", "system"} or _banned_module(
                    f"{module}.{alias.name}"
                ):
                    found.append(f"{node.lineno}: from {module} import {alias.name}")
        elif isinstance(node, ast.Call):
            found.extend(_call_findings(node))
        elif isinstance(node, ast.Attribute) and node.attr in ("sympify", "parse_expr"):
            found.append(f"{node.lineno}: {_dotted(node)}")
    return found


def _banned_module(module: str) -> bool:
    return any(module == m or module.startswith(m + ".") for m in BANNED_MODULES)


def _call_findings(node: ast.Call) -> list[str]:
    func = node.func
    where = f"{node.lineno}: "
    if isinstance(func, ast.Name) and func.id in BANNED_CALLS - {"load", "loads", "system"}:
        return [where + f"{func.id}(…)"]
    if isinstance(func, ast.Attribute):
        owner = _dotted(func.value)
        last = owner.rsplit(".", 1)[-1]
        if func.attr in BANNED_CALLS and (last, func.attr) not in SAFE_ATTRIBUTE_CALLS:
            if func.attr in ("load", "loads") and last not in RISKY_LOADERS:
                return []
            return [where + f"{owner}.{func.attr}(…)"]
        if func.attr == "S" and node.args and not _numeric_literal(node.args[0]):
            return [where + f"{owner}.S(…) of a non-number sympifies it"]
    if (
        isinstance(func, ast.Name)
        and func.id == "S"
        and node.args
        and not _numeric_literal(node.args[0])
    ):
        return [where + "S(…) of a non-number sympifies it"]
    for kw in node.keywords:
        if kw.arg == "shell" and not (isinstance(kw.value, ast.Constant) and not kw.value.value):
            return [where + "a call with shell=True"]
    return []


def _numeric_literal(node: ast.AST) -> bool:
    if isinstance(node, ast.UnaryOp):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, int | float)


# ----- the static audit -------------------------------------------------------------------------


def test_the_audit_sees_every_module():
    names = {p.relative_to(SOLVER).as_posix() for p in _modules()}
    assert {"parse/tokens.py", "parse/expr.py", "api.py", "cli/common.py"} <= names
    assert len(names) >= 40


@pytest.mark.parametrize("path", _modules(), ids=lambda p: p.relative_to(SOLVER).as_posix())
def test_no_module_can_run_text(path):
    rel = path.relative_to(SOLVER).as_posix()
    found = [f for f in findings(path.read_text(encoding="utf-8"), rel) if (rel, f) not in ALLOW]
    assert found == [], f"solver/{rel} uses something that could run text: {found}"


def test_the_allow_list_is_empty():
    assert not ALLOW


@pytest.mark.parametrize(
    ("source", "what"),
    [
        ("eval(text)", "1: eval(…)"),
        ("x = exec(code)", "1: exec(…)"),
        ("compile(s, 'f', 'eval')", "1: compile(…)"),
        ("__import__('os')", "1: __import__(…)"),
        ("import sympy as sp\nsp.sympify(text)", "2: sp.sympify(…)"),
        ("from sympy import sympify", "1: from sympy import sympify"),
        ("from sympy.parsing.sympy_parser import parse_expr", "1: from sympy.parsing"),
        ("import pickle", "1: import pickle"),
        ("import os\nos.system('ls')", "2: os.system(…)"),
        ("import os\nos.popen('ls')", "2: os.popen(…)"),
        ("import subprocess", "1: import subprocess"),
        ("run(cmd, shell=True)", "1: a call with shell=True"),
        ("sp.S(text)", "1: sp.S(…) of a non-number"),
        ("f = sp.sympify", "1: sp.sympify"),
        ("from importlib import import_module", "1: from importlib import import_module"),
        ("importlib.import_module(name)", "1: importlib.import_module(…)"),
        ("sp.lambdify(x, e)", "1: sp.lambdify(…)"),
        ("pickle.loads(b)", "1: pickle.loads(…)"),
        ("np.load(path)", "1: np.load(…)"),
    ],
)
def test_the_audit_catches_each_danger(source, what):
    found = findings(source)
    assert any(f.startswith(what) for f in found), found


@pytest.mark.parametrize(
    "source",
    [
        "# eval(text) in a comment",
        "'''sympify in a docstring, eval(x), os.system'''",
        "re.compile(r'x')",
        "json.loads(text)",
        "tomllib.loads(text)",
        "sp.S(1) / 2",
        "sp.S.Zero",
        "message = 'never eval( or exec( or pickle'",
        "run(cmd, shell=False)",
    ],
)
def test_the_audit_ignores_comments_strings_and_safe_calls(source):
    assert findings(source) == []


# ----- injections through every input -----------------------------------------------------------

PAYLOADS = [
    "__import__('os').system('touch PWNED')",
    "lambda: 0",
    "().__class__",
    "().__class__.__bases__[0].__subclasses__()",
    "Symbol('x')",
    "__class__",
    "__import__",
    "x.__globals__",
    "$(touch PWNED)",
    "`touch PWNED`",
    "; touch PWNED",
    "exec(\"open('PWNED','w')\")",
    "eval('1')",
    "{{ config.items() }}",
    "%(x)s",
]
RAY, PLANE, BOX = "(1, 0, 0) + t(1, 0, -2)", "x + 2y - z - 3 = 0", "x=0, x=5, y=0, y=4, z=0, z=-2"
SPHERE, DIRECTION = "x^2 + y^2 + z^2 = 16", "(1/2, -1/√2, 1/2)"

#: every option of every solving command, with the others valid; ``{}`` is the payload
SOLVING = [
    ["plane", "--ray", "{}", "--plane", PLANE],
    ["plane", "--ray", RAY, "--plane", "{}"],
    ["box", "--ray", "{}", "--box", BOX],
    ["box", "--ray", RAY, "--box", "{}"],
    ["sphere", "--ray", "{}", "--sphere", SPHERE],
    ["sphere", "--ray", RAY, "--sphere", "{}"],
    ["reflect", "--direction", "{}", "--mirror", "2x - z = -2"],
    ["reflect", "--direction", DIRECTION, "--mirror", "{}"],
    ["reflect", "--direction", DIRECTION, "--normal", "{}"],
    ["reflect", "--ray", "{}", "--sphere", SPHERE],
    ["reflect", "--ray", "(5, 1, 1) + t(-1, -1, -1)", "--sphere", "{}"],
    ["normal", "--sphere", "{}", "--point", "(0, 0, 4)"],
    ["normal", "--sphere", SPHERE, "--point", "{}"],
    ["plane", "--ray", RAY, "--plane", PLANE, "--check", "{}"],
    [
        "sphere",
        "--ray",
        "(-3, 0, 0) + t(1, 1, 0)",
        "--sphere",
        "x^2 + y^2 + z^2 = 5",
        "--check",
        "{}",
    ],
]
CHECKING = [
    ["check", "plane-example", "{}"],
    ["check", "sphere-example", "{}"],
    ["check", "box-example-1", "{}"],
    ["check", "reflect-example", "{}"],
    ["check", "{}", "(5/3, 0, -4/3)"],
    ["exercise", "show", "{}"],
    ["generate", "{}"],
    ["trace", "{}"],
]
#: these build a practice problem from the payload (an id or a student's name)
PRACTICE = [["check", "practice-plane-notes-s1-1", "{}"]]


@pytest.mark.parametrize("template", PRACTICE, ids=lambda t: " ".join(t))
def test_injection_through_practice_problems(template, empty_cwd):
    with tripwire() as executed:
        for payload in PAYLOADS:
            assert_own_error(invoke(_fill(template, payload)))
    assert executed == []
    assert _no_files(empty_cwd) == []


def test_injection_as_a_student_name_is_only_text(empty_cwd):
    with tripwire() as executed:
        for payload in PAYLOADS:
            result = invoke(["practice", "plane", "--student", payload, "-n", "1", "--seed", "1"])
            assert result.exit_code == 0, result.output
            assert "Traceback" not in result.output
    assert executed == []
    assert _no_files(empty_cwd) == []


def _fill(template: list[str], payload: str) -> list[str]:
    return [payload if a == "{}" else a for a in template]


def _no_files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


@pytest.fixture
def empty_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.parametrize("template", SOLVING + CHECKING, ids=lambda t: " ".join(t))
def test_injection_through_every_option(template, empty_cwd):
    with tripwire() as executed:
        for payload in PAYLOADS:
            result = invoke(_fill(template, payload))
            assert_own_error(result)
    assert executed == []
    assert _no_files(empty_cwd) == []


def _batch(rows: list[tuple[str, str, str]]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["student", "exercise", "answer"])
    writer.writerows(rows)
    return out.getvalue()


def test_injection_through_batch_cells(empty_cwd):
    rows = [(p, "plane-example", p) for p in PAYLOADS] + [("ada", p, "(1, 2, 3)") for p in PAYLOADS]
    (empty_cwd / "answers.csv").write_text(_batch(rows), encoding="utf-8")
    with tripwire() as executed:
        result = invoke(["check", "--batch", "answers.csv", "--report", "report.csv"])
    assert executed == []
    assert result.exit_code == 2, result.output  # unknown exercises are bad rows
    assert "internal error" not in result.output
    report = list(csv.DictReader(io.StringIO((empty_cwd / "report.csv").read_text("utf-8"))))
    assert len(report) == len(rows)
    statuses = [r["status"] for r in report]
    assert statuses == ["not read"] * len(PAYLOADS) + ["bad"] * len(PAYLOADS)
    assert all(r["error"] for r in report)
    assert _no_files(empty_cwd) == ["answers.csv", "report.csv"]


SCENE = """\
name = "hostile"
ray = "{ray}"

[material.shiny]
kind = "mirror"

[[object]]
name = "ball"
sphere = "{sphere}"
material = "shiny"

[[light]]
name = "lamp"
position = "{light}"
"""


@pytest.mark.parametrize("field", ["ray", "sphere", "light"])
def test_injection_through_scene_files(field, empty_cwd):
    good = {"ray": RAY, "sphere": SPHERE, "light": "(3, 5, 5)"}
    with tripwire() as executed:
        for n, payload in enumerate(PAYLOADS):
            text = SCENE.format(**(good | {field: payload.replace('"', "'")}))
            path = empty_cwd / f"scene{n}.toml"
            path.write_text(text, encoding="utf-8")
            assert_own_error(invoke(["trace", str(path)]))
            path.unlink()
    assert executed == []
    assert _no_files(empty_cwd) == []


def test_injection_as_a_scene_material_and_key(empty_cwd):
    text = SCENE.format(ray=RAY, sphere=SPHERE, light="(3, 5, 5)")
    path = empty_cwd / "scene.toml"
    with tripwire() as executed:
        for bad in (
            text.replace('material = "shiny"', 'material = "__class__"'),
            text.replace('kind = "mirror"', "kind = \"__import__('os')\""),
            text.replace('name = "ball"', 'name = "ball"\n__class__ = "x"'),
        ):
            path.write_text(bad, encoding="utf-8")
            assert_own_error(invoke(["trace", str(path)]))
    assert executed == []
    assert _no_files(empty_cwd) == ["scene.toml"]


def test_sympy_parser_tripwire_really_fires():
    import sympy as sp

    with tripwire() as executed, pytest.raises(Exception, match="user text reached"):
        sp.sympify("1 + 1")
    assert executed[0][0] == "sympy.parse_expr"
