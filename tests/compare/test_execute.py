"""``tamp compare --execute``: execution success in physics beside plan success."""

from __future__ import annotations

from pathlib import Path

from tamp.compare.report import columns, markdown, summarize, table
from tamp.compare.runner import Job, run_job

ROOT = Path(__file__).resolve().parents[2]
TABLE = ROOT / "domains" / "tableenv"


def test_a_verified_plan_is_executed_in_physics():
    job = Job(str(TABLE / "problems" / "task1-all-on-rack.pddl"), str(TABLE / "domain.pddl"), "bfs", 0, None, execute=True)
    row = run_job(job)
    assert row["success"] and row["executed"] and row["exec_success"], row
    assert row["exec_replans"] == 0 and row["exec_seconds"] > 0 and row["exec_reason"] == ""
    plain = run_job(Job(job.problem_path, job.domain_path, "bfs", 0, None))
    assert not plain["executed"] and not plain["exec_success"]


def _row(planner: str, success: bool, executed: bool, exec_success: bool) -> dict:
    return {"planner": planner, "problem": "p", "success": success, "subgoals": 1.0 if success else 0.0, "length": 3,
            "seconds": 1.0, "llm_calls": 0, "geo_samples": 1, "error": "", "executed": executed,
            "exec_success": exec_success}  # fmt: skip


def test_execution_success_is_the_mean_over_runs_and_shown_only_when_executed():
    rows = [_row("a", True, True, True), _row("a", True, True, False), _row("a", False, True, False),
            _row("a", True, True, True)]  # fmt: skip
    (s,) = summarize(rows)
    assert s["success"] == 0.75 and s["exec_success"] == 0.5
    assert "execution success" in table([s]) and "exec_success" in columns([s])
    assert "Execution success:" in markdown([s], rows)
    (plain,) = summarize([_row("b", True, False, False)])
    assert plain["exec_success"] is None and "execution success" not in table([plain])


def test_learned_skill_variants_are_rows_of_their_own(tmp_path):
    import subprocess
    import sys

    from tamp.compare.stream import job_key, run_key

    base = Job(str(TABLE / "problems" / "task1-all-on-rack.pddl"), str(TABLE / "domain.pddl"), "bfs", 0, None, execute=True)
    learned = Job(base.problem_path, base.domain_path, "bfs", 0, None, execute=True, skills="learned-ft")
    row = run_job(learned)
    assert row["planner"] == "bfs+learned-pi+fT" and row["executed"] and row["error"] == "", row
    assert row["success"]  # planning is the same; execution ran with the committed learned π and f_T
    assert job_key(learned) == run_key(row) != job_key(base)  # --resume tells the variants apart
    # a domain without a learned checkpoint: an error row naming it, not a crash
    blocks = ROOT / "domains" / "blocks"
    (tmp_path / "problems").mkdir()
    (tmp_path / "domain.pddl").write_text((blocks / "domain.pddl").read_text())
    (tmp_path / "problems" / "tower3.pddl").write_text((blocks / "problems" / "tower3.pddl").read_text())
    missing = Job(str(tmp_path / "problems" / "tower3.pddl"), str(tmp_path / "domain.pddl"), "bfs", 0, None,
                  execute=True, skills="learned")  # fmt: skip
    row = run_job(missing)
    assert "TampError" in row["error"] and "learned" in row["error"], row
    r = subprocess.run([sys.executable, "-m", "tamp.cli", "compare", base.problem_path, "--execute", "--skills", "neural",
                        "--out", str(tmp_path / "out")], capture_output=True, text=True, cwd=ROOT, timeout=120)  # fmt: skip
    assert r.returncode == 2 and "unknown variant 'neural'" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_learned_predicates_are_a_row_of_their_own():
    from tamp.compare.stream import job_key, run_key

    job = Job(str(TABLE / "problems" / "task1-all-on-rack.pddl"), str(TABLE / "domain.pddl"), "bfs", 0, None,
              execute=True, predicates="learned")  # fmt: skip
    row = run_job(job)
    assert row["planner"] == "bfs+learned-predicates" and row["executed"] and row["exec_success"], row
    assert job_key(job) == run_key(row)
