"""Every verdict of the answer and working checkers on a broad corpus, as JSON, to compare two
commits (a refactor of the judge keeps them: issue #21).

    python benchmarks/verdicts.py record CALLS [TEST ...]   # the tests' checker calls, pickled
    python benchmarks/verdicts.py dump ROOT OUT.json [--calls CALLS] [--no-corpus]
    python benchmarks/verdicts.py compare A.json B.json [--most 40]

``dump`` imports ``solver`` from ROOT (a checkout, or ``git archive REV | tar -x -C ROOT``) and
checks, under the default rule and a rounding-only course: every catalogue exercise's notes
working (tests/data/working) and printed working (unicode and --plain), a practice problem's
printed working per kind and level, each also with every line dropped in turn, a wrong t, a
fraction rounded and cut to 2 places, a decimal shortened by a digit and a side swapped; the
answer each working reaches, typed as an answer; and, with ``--calls``, every outermost call of
``check_solution``, ``check_exercise``, ``check_working`` and ``check_exercise_working`` the tests
made (``record`` runs pytest with this file as a plugin, in the current checkout). Each result
is the ``--json`` object (lines, verdicts, why, score, parts, feedback), or the error raised.
"""

from __future__ import annotations

import functools
import glob
import hashlib
import json
import os
import pickle
import re
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

# ----- record: a pytest plugin ----------------------------------------------------------------

_CALLS = ("check_solution", "check_exercise", "check_working", "check_exercise_working")
_depth = [0]
_seen: set[str] = set()
_wrapped: dict[int, tuple] = {}


def _recorder(name, fn):
    @functools.wraps(fn)
    def inner(*a, **k):
        outer = _depth[0] == 0
        _depth[0] += 1
        try:
            return fn(*a, **k)
        finally:
            _depth[0] -= 1
            if outer:
                _keep(name, a, k)

    return inner


def _keep(name, a, k) -> None:
    try:
        blob = pickle.dumps((name, a, k))
    except Exception:  # noqa: BLE001 — an argument that does not pickle: not replayed
        return
    digest = hashlib.sha1(blob).hexdigest()
    if digest not in _seen:
        _seen.add(digest)
        with open(f"{os.environ['VERDICTS_CALLS']}/{os.getpid()}.pkl", "ab") as f:
            pickle.dump(blob, f)


def _rebind() -> None:
    """Every module's name for a checker bound to its recorder (``from … import`` included)."""
    for module in list(sys.modules.values()):
        names = getattr(module, "__dict__", None) or {}
        for key, value in list(names.items()):
            found = _wrapped.get(id(value))
            if found is not None and found[0] is value:
                names[key] = found[1]


def pytest_configure(config) -> None:
    import solver.check.engine as engine
    import solver.check.working.api as api

    os.makedirs(os.environ["VERDICTS_CALLS"], exist_ok=True)
    for module in (engine, api):
        for name in _CALLS:
            fn = getattr(module, name, None)
            if fn is not None:
                _wrapped[id(fn)] = (fn, _recorder(name, fn))
    _rebind()


def pytest_runtest_setup(item) -> None:
    _rebind()


# ----- dump: the corpus -----------------------------------------------------------------------

T_LINE = re.compile(r"(\bt\s*=\s*)(-?\d+(?:/\d+)?)")
FRACTION = re.compile(r"(?<![\d/.·])(-?\d+)/(\d+)(?![\d/.·√(])")
DECIMAL = re.compile(r"(\d+)[.·](\d{2,})")
SIDES = (("front", "back"), ("behind", "in front"))


def mutations(text: str) -> dict[str, str]:
    """The working with one slip each: a line dropped, a wrong t, a fraction rounded or cut to
    two places, a decimal shortened, a side swapped (by line)."""
    lines = text.split("\n")
    out = {}

    def put(name: str, i: int, line: str) -> None:
        out[f"{name}{i + 1}"] = "\n".join([*lines[:i], line, *lines[i + 1 :]])

    for i, line in enumerate(lines):
        if line.strip():
            out[f"drop{i + 1}"] = "\n".join(lines[:i] + lines[i + 1 :])
        if m := T_LINE.search(line):
            put("wrong-t", i, line[: m.start(2)] + str(Fraction(m.group(2)) + 1) + line[m.end(2) :])
        if (m := FRACTION.search(line)) and int(m.group(2)) != 0:
            v = Fraction(int(m.group(1)), int(m.group(2)))
            put("round", i, line[: m.start()] + f"{float(v):.2f}" + line[m.end() :])
            put("cut", i, line[: m.start()] + f"{int(v * 100) / 100:.2f}" + line[m.end() :])
        if m := DECIMAL.search(line):
            put(
                "shorter",
                i,
                line[: m.start()] + f"{m.group(1)}.{m.group(2)[:-1]}" + line[m.end() :],
            )
        for a, b in SIDES:
            if a in line.lower():
                j = line.lower().index(a)
                put("side", i, line[:j] + b + line[j + len(a) :])
                break
    return out


def dump(root: str, out_path: str, calls: str | None, corpus: bool) -> None:
    sys.path.insert(0, root)
    os.chdir(root)
    import solver

    assert solver.__file__.startswith(os.path.abspath(root)), solver.__file__
    from solver import catalogue
    from solver.check import check_exercise
    from solver.check.settings import Course
    from solver.check.working import check_exercise_working, working_json

    rounding = Course(numbers={"truncation": False})
    results: dict[str, object] = {}

    def working(check) -> dict:
        shown = {"answer_text": check.answer_text, "exit_code": check.exit_code}
        return _plain(working_json(check) | shown)

    for (ex, source), text in (_bases(catalogue) if corpus else {}).items():
        for name, t in {"base": text, **mutations(text)}.items():
            for course_name, course in (("default", None), ("rounding", rounding)):
                digits = name == "base" or name.startswith(("round", "cut", "shorter"))
                if course is not None and not digits:
                    continue
                kw = {"course": course} if course is not None else {}
                key = f"{ex}|{source}|{name}|{course_name}"
                found = _run(check_exercise_working, ex, t, **kw)
                results[f"W|{key}"] = working(found) if not isinstance(found, dict) else found
                if not isinstance(found, dict) and found.answer_text:
                    typed = _run(check_exercise, ex, found.answer_text, **kw)
                    results[f"A|{key}"] = typed if isinstance(typed, dict) else _shown(typed)
    if calls:
        _replay(calls, results, working)
    with open(out_path, "w", encoding="utf-8") as f:
        json.dump(results, f, ensure_ascii=False, indent=0, sort_keys=True)
    print(len(results), "results", file=sys.stderr)


def _bases(catalogue) -> dict[tuple[str, str], str]:
    from solver import practice

    bases = {}
    for ex in sorted(catalogue.catalogue()):
        bases[(ex, "notes")] = Path(f"tests/data/working/{ex}.txt").read_text(encoding="utf-8")
        for style in ((), ("--plain",)):
            if (text := _printed(ex, *style)) is not None:
                bases[(ex, "printed" + "".join(style))] = text
    for kind in practice.KINDS:
        for level in ("easy", "notes", "hard"):
            problem = practice.problem(kind, level, 7, 1).id
            if (text := _printed(problem)) is not None:
                bases[(problem, "printed")] = text
    return bases


def _printed(exercise: str, *style: str) -> str | None:
    """The working ``raysolve exercise show`` prints, as a student copies it (the lines after
    the question, without the decimals beside them, up to the errata panel)."""
    from typer.testing import CliRunner

    from solver.cli.app import app

    env = {"NO_COLOR": "1", "COLUMNS": "400"}
    out = CliRunner().invoke(app, ["exercise", "show", exercise, *style], env=env)
    if out.exit_code != 0:
        return None
    lines = []
    for line in out.output.split("\n\n", 2)[2].splitlines():
        if line.lstrip().startswith(("╭", "+-")):
            break
        lines.append(line.split("   ≈")[0].split("   ~")[0].strip())
    return "\n".join(lines)


def _replay(calls: str, results: dict, working) -> None:
    import solver.check.engine as engine
    import solver.check.working.api as api

    fns = {name: getattr(engine, name, None) or getattr(api, name) for name in _CALLS}
    for path in sorted(glob.glob(f"{calls}/*.pkl")):
        with open(path, "rb") as f:
            while True:
                try:
                    blob = pickle.load(f)
                except EOFError:
                    break
                name, a, k = pickle.loads(blob)
                key = f"R|{name}|{hashlib.sha1(blob).hexdigest()[:12]}"
                found = _run(fns[name], *a, **k)
                show = working if name.endswith("working") else _shown
                results[key] = found if isinstance(found, dict) else show(found)


def _shown(verdict) -> dict:
    from solver.check.jsonout import verdict_json

    return _plain(verdict_json(verdict))


def _plain(obj):
    return json.loads(json.dumps(obj, default=str, ensure_ascii=False))


def _run(fn, *args, **kw):
    """What ``fn`` returns, or the error it raises as a dict (the error is the result)."""
    try:
        return fn(*args, **kw)
    except Exception as err:  # noqa: BLE001 — the error is the result
        return {"raised": type(err).__name__, "message": str(err)}


# ----- compare --------------------------------------------------------------------------------


def compare(a_path: str, b_path: str, most: int) -> int:
    a, b = (json.loads(Path(p).read_text(encoding="utf-8")) for p in (a_path, b_path))
    keys = sorted(set(a) | set(b))
    differ = [k for k in keys if a.get(k) != b.get(k)]
    print(f"{len(keys)} results, {len(differ)} differ")
    for k in differ[:most]:
        print(k)
        _walk(a.get(k), b.get(k), "")
    return 1 if differ else 0


def _walk(x, y, path: str) -> None:
    if isinstance(x, dict) and isinstance(y, dict):
        for k in sorted(set(x) | set(y)):
            _walk(x.get(k), y.get(k), f"{path}.{k}")
    elif isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
        for i, (p, q) in enumerate(zip(x, y, strict=True)):
            _walk(p, q, f"{path}[{i}]")
    elif x != y:
        print(f"    {path}: {str(x)[:300]!r} -> {str(y)[:300]!r}")


def main(argv: list[str]) -> int:
    if argv[:1] == ["record"]:
        env = dict(os.environ, VERDICTS_CALLS=os.path.abspath(argv[1]))
        env["PYTHONPATH"] = os.pathsep.join([str(Path(__file__).parent), env.get("PYTHONPATH", "")])
        tests = argv[2:] or ["tests"]
        cmd = [sys.executable, "-m", "pytest", "-p", "verdicts", "-p", "no:cacheprovider", *tests]
        return subprocess.call(cmd, env=env)
    if argv[:1] == ["dump"]:
        calls = argv[argv.index("--calls") + 1] if "--calls" in argv else None
        dump(argv[1], argv[2], calls, "--no-corpus" not in argv)
        return 0
    if argv[:1] == ["compare"]:
        most = int(argv[argv.index("--most") + 1]) if "--most" in argv else 40
        return compare(argv[1], argv[2], most)
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
