"""The same batch gets the same marks on a busy machine: each answer's budget is CPU time,
which other processes cannot use up (a wall-clock budget marked a slow answer 'unreadable'
or not depending on the load)."""

from __future__ import annotations

import csv
import io
import subprocess
import sys
import time

from typer.testing import CliRunner

from solver.cli.app import app

ROWS = [
    ("ada", "plane-example", "(5/3, 0, -4/3), behind"),
    ("bob", "plane-example", "(5/3, 0, -4/3), front"),
    ("cy", "sphere-example", "(-1, 2, 0), (-2, 1, 0)"),
    ("dee", "plane-example", "(1, 2"),
    ("eve", "plane-example", "(5/3, 0, -4/3),  behind"),  # the slow one: right, but thought over
]
SLOW = ROWS[-1][2]
SPIN = 0.45  # CPU seconds the slow answer takes, against a budget of 0.8


def _spin(cpu_seconds: float) -> None:
    end = time.process_time() + cpu_seconds
    while time.process_time() < end:
        pass


def _marks(folder, name: str) -> list[tuple[str, str, str]]:
    result = CliRunner().invoke(app, ["check", "--batch", "class.csv", "--report", name])
    assert result.exit_code in (1, 2), result.output
    rows = csv.DictReader(io.StringIO((folder / name).read_text("utf-8")))
    return [(r["student"], r["status"], r["score"]) for r in rows]


def test_the_same_batch_gets_the_same_marks_with_both_cores_busy(tmp_path, monkeypatch):
    import solver.classwork.batch as batch

    real = batch.check_exercise

    def thoughtful(exercise, answer, *args, **kwargs):
        if answer == SLOW:
            _spin(SPIN)
        return real(exercise, answer, *args, **kwargs)

    monkeypatch.setattr(batch, "check_exercise", thoughtful)
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.8")
    monkeypatch.chdir(tmp_path)
    text = "student,exercise,answer\n" + "".join(f'{s},{e},"{a}"\n' for s, e, a in ROWS)
    (tmp_path / "class.csv").write_text(text, "utf-8")
    idle = _marks(tmp_path, "idle.csv")
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        time.sleep(0.2)  # let them take the cores
        wall, cpu = time.perf_counter(), time.process_time()
        busy = _marks(tmp_path, "busy.csv")
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    finally:
        for hog in hogs:
            hog.kill()
            hog.wait()
    assert busy == idle
    assert [status for _, status, _ in idle] == ["right", "partly", "right", "not read", "right"]
    assert cpu >= SPIN  # the slow answer really ran, and within its CPU budget
    print(f"busy batch: {wall:.2f} s wall for {cpu:.2f} s CPU")
