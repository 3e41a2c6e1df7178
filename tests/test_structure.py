"""The shape of the code, held: no import circles in solver/, no module over 400 lines, and the
exact engine importing sympy alone (tests/test_core_solvers.py checks sys.modules)."""

from __future__ import annotations

import ast
from pathlib import Path

SOLVER = Path(__file__).parent.parent / "solver"


def _modules() -> dict[str, Path]:
    out = {}
    for path in SOLVER.rglob("*.py"):
        rel = path.relative_to(SOLVER.parent).with_suffix("")
        name = ".".join(rel.parts).removesuffix(".__init__")
        out[name] = path
    return out


def _graph() -> dict[str, set[str]]:
    """Every module → the solver modules it imports (anywhere in it, lazily or not)."""
    mods = _modules()
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, path in mods.items():
        pkg = m if path.name == "__init__.py" else m.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                    base = ".".join(parts + ([base] if base else []))
                for a in node.names:
                    for cand in (f"{base}.{a.name}", base):
                        if cand in mods and cand != m:
                            graph[m].add(cand)
                            break
            elif isinstance(node, ast.Import):
                graph[m] |= {a.name for a in node.names if a.name in mods and a.name != m}
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def test_no_import_circles_in_solver():
    assert _cycles(_graph()) == []


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_no_module_is_over_400_lines():
    long = {
        str(p.relative_to(SOLVER.parent)): n
        for p in SOLVER.rglob("*.py")
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > 400
    }
    assert long == {}


LEAVES = {"solver.errors", "solver.record"}  # modules that import nothing of raysolve


def test_core_imports_nothing_but_itself_sympy_the_errors_and_the_records():
    graph = _graph()
    core = [m for m in graph if m.startswith("solver.core")]
    outside = {(m, d) for m in core for d in graph[m] if not d.startswith("solver.core")}
    assert {d for _, d in outside} <= LEAVES
    assert ("solver.core.vector", "solver.record") in outside
    assert {leaf: graph[leaf] for leaf in LEAVES} == {leaf: set() for leaf in LEAVES}


#: every comparison of a string with a kind's name left in solver/ outside the registry and the
#: question reader's shape words (issue 21: at most five); none of them tells a problem's kind
#: apart: an option's name, or a label a student writes
NAME_COMPARES = {
    ("parse/objects.py", "kw.text.lower() == 'normal'"),  # the word 'normal' in a mirror
    ("check/reflect.py", "'normal' in labelled"),  # an answer's 'normal' label
    ("check/reflect.py", "name == 'normal'"),
}


def _name_compares(names: set[str], root: Path = SOLVER) -> set[tuple[str, str]]:
    """(module, comparison) of each comparison below ``root`` with a string that is a kind's
    name."""
    found = set()
    for path in root.rglob("*.py"):
        where = path.relative_to(root).as_posix()
        if where == "registry.py" or where.startswith("parse/question/"):
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.Compare):
                continue
            sides = [node.left, *node.comparators]
            flat = [e for s in sides for e in getattr(s, "elts", [s])]
            if any(isinstance(e, ast.Constant) and e.value in names for e in flat):
                found.add((where, ast.unparse(node)))
    return found


def test_kinds_are_told_apart_by_the_registry_not_by_their_names():
    from solver import problems

    assert _name_compares(set(problems.KINDS)) == NAME_COMPARES


def test_the_name_finder_finds_a_name_test(tmp_path):
    (tmp_path / "x.py").write_text(
        'if kind == "sphere" or k in ("box", "a") or k == "b":\n    pass\n'
    )
    assert _name_compares({"sphere", "box"}, tmp_path) == {
        ("x.py", "kind == 'sphere'"),
        ("x.py", "k in ('box', 'a')"),
    }
