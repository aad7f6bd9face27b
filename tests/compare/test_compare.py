"""``tamp compare``: runs in worker processes, scoring, CSV / Markdown / PNG, planner errors."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import tamp
from tamp.compare.runner import Job, goal_scores, run_job

ROOT = Path(__file__).resolve().parents[2]
BLOCKS = ROOT / "domains" / "blocks"
PROBLEMS = [str(BLOCKS / "problems" / "tower3.pddl"), str(BLOCKS / "problems" / "stack3.pddl")]


def _compare(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "tamp.compare.cli", *args], capture_output=True, text=True, timeout=120, cwd=cwd)


def test_piped_progress_is_a_line_per_finished_run_naming_the_running_ones(tmp_path):
    done = _compare(*PROBLEMS, "--planners", "bfs", "--seeds", "2", "--workers", "2", "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    lines = [line.strip() for line in done.stderr.splitlines() if line.strip().startswith("[")]
    assert len(lines) == 4 and lines[-1].startswith("[4/4] ")
    assert all(": solved in " in line for line in lines)
    assert "; running bfs " in lines[0]  # two workers: the other job is still running when the first ends


def test_compare_blocks(tmp_path):
    out = tmp_path / "out"
    done = _compare(*PROBLEMS, "--planners", "bfs,astar,nosuch", "--seeds", "2", "--workers", "2",
                    "--out", str(out), "--time-limit", "30")  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and "Traceback" not in done.stdout
    for name in ("results.csv", "results.md", "results.png"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 2 * 3 * 2
    keys = {(r["problem"], r["planner"], r["seed"]) for r in rows}
    assert keys == {(p, pl, s) for p in ("tower3", "stack3") for pl in ("bfs", "astar", "nosuch") for s in ("0", "1")}
    for r in rows:
        if r["planner"] == "nosuch":
            assert r["success"] == "False" and "unknown planner" in r["error"]
        else:
            assert r["success"] == "True" and r["subgoals"] == "1.0" and r["error"] == ""
            assert int(r["length"]) == (4 if r["problem"] == "tower3" else 6)
    tower = [r for r in rows if r["problem"] == "tower3" and r["planner"] == "bfs"]
    assert all(int(r["geo_samples"]) > 0 for r in tower)  # verified geometrically
    md = (out / "results.md").read_text()
    assert "| bfs | tower3 | 2 | 100% |" in md and "| nosuch | stack3 | 2 | 0% |" in md and "unknown planner" in md
    assert "success rate" in done.stdout and "unknown planner" in done.stdout
    assert (out / "results.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_input(tmp_path):
    assert _compare(str(tmp_path / "missing.pddl"), "--planners", "bfs", "--out", str(tmp_path)).returncode == 2
    assert _compare(PROBLEMS[1], "--planners", "bfs", "--seeds", "0", "--out", str(tmp_path)).returncode == 2
    broken = tmp_path / "broken.pddl"
    broken.write_text("(define (problem p) (:domain blocks) (:objects a - block) (:init (nosuch a)) (:goal (clear a)))")
    done = _compare(str(broken), "--domain", str(BLOCKS / "domain.pddl"), "--planners", "bfs", "--out", str(tmp_path))
    assert done.returncode == 2 and "Traceback" not in done.stderr


def test_subgoal_completion():
    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(PROBLEMS[1], domain)  # goal (and (on red green) (on green blue))
    init = {(a.predicate, *a.args) for a in problem.init}
    assert goal_scores(problem, init) == (False, 0.0)
    assert goal_scores(problem, init | {("on", "red", "green")}) == (False, 0.5)
    assert goal_scores(problem, init | {("on", "red", "green"), ("on", "green", "blue")}) == (True, 1.0)
    problem.goal = tamp.parse_formula("(or (and (on red green) (on green blue)) (on blue red))")
    assert goal_scores(problem, init)[1] == 1.0  # stack3 starts with blue on red: the second disjunct


def test_run_job_in_process_errors_are_rows():
    job = Job(PROBLEMS[1], str(BLOCKS / "domain.pddl"), "nosuch", 0, 5.0)
    row = run_job(job)
    assert row["success"] is False and row["status"] == "error" and "unknown planner" in row["error"]


def test_the_chart_title_gives_its_n():
    from tamp.compare.report import _chart_title

    rows = [{"problem": p, "planner": pl, "seed": s} for p in ("a", "b") for pl in ("bfs", "llmp") for s in (0, 1, 2)]
    assert _chart_title(rows, "problem").endswith(": 2 problems x 2 planners x 3 seeds (12 runs)")
    assert _chart_title(rows[:1], "family").endswith(": 1 instruction x 1 planner x 1 seed (1 runs)")
