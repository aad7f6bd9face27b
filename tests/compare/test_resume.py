"""``tamp compare``: rows streamed into results.csv as runs finish; ``--resume`` after an interruption."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tamp.compare.report import summarize
from tamp.compare.runner import Job, run_job
from tamp.compare.stream import Sweep, job_key, read_rows, run_key

ROOT = Path(__file__).resolve().parents[2]
BLOCKS = ROOT / "domains" / "blocks"
PROBLEMS = [str(BLOCKS / "problems" / "tower3.pddl"), str(BLOCKS / "problems" / "stack3.pddl")]
ARGS = [*PROBLEMS, "--planners", "bfs,gbfs", "--seeds", "2", "--time-limit", "30"]
RUNS = {(p, pl, s) for p in ("tower3", "stack3") for pl in ("bfs", "gbfs") for s in ("0", "1")}


def _cli(*args) -> list[str]:
    return [sys.executable, "-m", "tamp.compare.cli", *args]


def _lines(path: Path) -> list[str]:
    return path.read_text().splitlines()


def _untimed(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k != "seconds"} for r in rows]


def _summary(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in s.items() if k != "time_s"} for s in summarize(rows)]


@pytest.fixture(scope="module")
def full(tmp_path_factory) -> Path:
    """A whole sweep's results.csv, to compare resumed ones with."""
    out = tmp_path_factory.mktemp("full")
    done = subprocess.run(_cli(*ARGS, "--workers", "2", "--out", str(out)), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return out / "results.csv"


def _resume(out: Path) -> subprocess.CompletedProcess:
    done = subprocess.run(_cli(*ARGS, "--workers", "2", "--out", str(out), "--resume"), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done


def test_resume_after_a_kill_runs_each_missing_run_once(tmp_path, full):
    out = tmp_path / "killed"
    csv_path = out / "results.csv"
    # One worker, the slow tower3 (geometric verification) runs first: killed after its first row.
    sweep = subprocess.Popen(_cli(*ARGS, "--workers", "1", "--out", str(out)), start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not (csv_path.is_file() and len(_lines(csv_path)) >= 2):
            time.sleep(0.02)
    finally:
        os.killpg(sweep.pid, signal.SIGKILL)  # the CLI and its worker: no chance to write more
        sweep.wait(timeout=30)
    kept = _lines(csv_path)
    assert 2 <= len(kept) < 1 + len(RUNS)  # the header and the finished runs only
    done = _resume(out)
    assert f"resuming: {len(kept) - 1} of {len(RUNS)} runs already in" in done.stderr
    lines = _lines(csv_path)
    assert lines[0] == kept[0] and sorted(lines[1:]) == sorted({*lines[1:]})
    assert set(kept[1:]) <= set(lines[1:])  # the kept rows as they were (times too): not run again
    rows = list(csv.DictReader(open(csv_path)))
    assert len(rows) == len(RUNS) and {(r["problem"], r["planner"], r["seed"]) for r in rows} == RUNS
    assert _untimed(read_rows(csv_path)) == _untimed(read_rows(full))  # job order, as a full run
    assert _summary(read_rows(csv_path)) == _summary(read_rows(full))
    assert "| bfs | tower3 | 2 | 100% |" in (out / "results.md").read_text()


def test_resume_of_a_file_cut_mid_row(tmp_path, full):
    lines = full.read_bytes().splitlines(keepends=True)
    out = tmp_path / "cut"
    out.mkdir()
    (out / "results.csv").write_bytes(b"".join(lines[:4]) + lines[4][:10])  # 3 rows, then half a row
    assert len(read_rows(out / "results.csv")) == 3
    done = _resume(out)
    assert "resuming: 3 of 8 runs" in done.stderr
    rows = read_rows(out / "results.csv")
    assert len(list(csv.DictReader(open(out / "results.csv")))) == len(rows) == len(RUNS)
    assert _untimed(rows) == _untimed(read_rows(full)) and _summary(rows) == _summary(read_rows(full))
    # resumed again with nothing left to run: the same rows
    assert "resuming: 8 of 8 runs" in _resume(out).stderr and read_rows(out / "results.csv") == rows


def test_rows_are_on_disk_as_each_run_finishes(tmp_path):
    domain = str(BLOCKS / "domain.pddl")
    jobs = [Job(PROBLEMS[1], domain, planner, seed, 30.0) for planner in ("bfs", "nosuch") for seed in (0, 1)]
    sweep = Sweep(jobs, tmp_path)
    seen: list[int] = []  # progress comes after the row is written: the file holds it already
    rows = sweep.run(workers=0, progress=lambda _: seen.append(len(_lines(sweep.path)) - 1))
    assert seen == [1, 2, 3, 4] and len(rows) == 4
    assert [r["error"] == "" for r in read_rows(sweep.path)] == [True, True, False, False]
    assert read_rows(sweep.path)[0]["success"] is True and read_rows(sweep.path)[0]["length"] == 6


def test_run_keys_name_suite_rows_by_instruction(tmp_path):
    domain = str(BLOCKS / "domain.pddl")
    plain = Job(PROBLEMS[1], domain, "nosuch", 3, None)
    row_a = Job(PROBLEMS[1], domain, "nosuch", 3, None, label="a", family="state", instruction="x", goal="(ontable blue)")
    row_b = Job(PROBLEMS[1], domain, "nosuch", 3, None, label="b", family="state", instruction="y", goal="(ontable red)")
    keys = [job_key(j) for j in (plain, row_a, row_b)]
    assert len(set(keys)) == 3
    assert keys == [run_key(run_job(j)) for j in (plain, row_a, row_b)]
    sweep = Sweep([plain, row_a, row_b], tmp_path)
    sweep.run(workers=0, progress=lambda _: None)
    again = Sweep([plain, row_a, row_b], tmp_path, resume=True)
    assert again.todo == [] and [run_key(r) for r in again.done.values()] == keys
