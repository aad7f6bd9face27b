"""``tamp compare --suite``: scoring against the formal goal, rates per family, bad suite files.

The planners below are real planners registered with ``tamp.register_planner``: they plan
with bfs and geometric verification, but one misreads the instruction (a verified plan to
another goal, claimed solved), one drops the verified geometry (claimed solved), one is
right on even seeds only. They run on real small problems (tower3 with its scene, stack3
without) in this process, so compare's own checks decide every run.
"""

from __future__ import annotations

import csv
import dataclasses
import subprocess
import sys
from pathlib import Path

import pytest

import tamp
from tamp.compare.report import ALL, summarize, summarize_families
from tamp.compare.runner import Verdict, judge, run_all
from tamp.compare.suite import read_suite, suite_jobs
from tamp.planning import PLANNERS

ROOT = Path(__file__).resolve().parents[2]
BLOCKS = ROOT / "domains" / "blocks"
TOWER3, STACK3 = BLOCKS / "problems" / "tower3.pddl", BLOCKS / "problems" / "stack3.pddl"

ROWS = [  # id, family, scene, instruction, goal
    ("a", "primitive", TOWER3, "Pick up the red block.", "(inhand red)"),
    ("b", "long-horizon", TOWER3, "Red on green on blue.", "(and (on red green) (on green blue))"),
    ("c", "state", STACK3, "Put the block that is on the red block on the table.", "(ontable blue)"),
]
# What the misreading planner plans to, keyed by the instruction it reads.
MISREAD = {
    "Pick up the red block.": "(inhand green)",  # sub-goals 0/1
    "Red on green on blue.": "(on green blue)",  # sub-goals 1/2
    "Put the block that is on the red block on the table.": "(on blue green)",  # sub-goals 0/1
}


def write_suite(path: Path, rows=ROWS) -> Path:
    lines = ["# a test suite", "id\tfamily\tscene\tinstruction\tgoal"]
    lines += ["\t".join(str(v) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def _misread(problem, seed):
    wrong = dataclasses.replace(problem, goal=tamp.parse_formula(MISREAD[problem.instruction]))
    return tamp.plan(wrong, "bfs", seed=seed)  # verified, solved=True, but for another goal


def misreads(problem, seed=None, time_limit=None):
    return _misread(problem, seed)


def unverified(problem, seed=None, time_limit=None):
    plan = tamp.plan(problem, "bfs", seed=seed)
    plan.geometry = None  # still claims solved
    return plan


def even_seeds(problem, seed=None, time_limit=None):
    seed = problem.planning_seed(seed)  # the runner loads the problem with the job's seed and passes no other
    return tamp.plan(problem, "bfs", seed=seed) if seed % 2 == 0 else _misread(problem, seed)


TEST_PLANNERS = {"test-misreads": misreads, "test-unverified": unverified, "test-even-seeds": even_seeds}


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    for name, fn in TEST_PLANNERS.items():
        tamp.register_planner(name)(fn)
    try:
        suite = read_suite(write_suite(tmp_path_factory.mktemp("suite") / "suite.tsv"))
        jobs = suite_jobs(suite, ["bfs", *TEST_PLANNERS], [0, 1], None)
        yield run_all(jobs, workers=0, progress=lambda _: None)  # in this process: it sees the planners
    finally:
        for name in TEST_PLANNERS:
            PLANNERS._items.pop(name, None)


def _family(families, planner, family):
    (found,) = [f for f in families if f.planner == planner and f.family == family]
    return found


def test_verdicts_do_not_trust_the_planners_solved(rows):
    by = {(r["planner"], r["problem"], r["seed"]): r for r in rows}
    assert len(rows) == 3 * 4 * 2 and all(r["error"] == "" for r in rows)
    for seed in (0, 1):
        for ident in "abc":
            assert by["bfs", ident, seed]["verdict"] == "success"
            wrong = by["test-misreads", ident, seed]
            assert wrong["solved"] is True and wrong["success"] is False and wrong["verdict"] == "goal-missed"
        for ident in "ab":  # tower3 has a scene: a plan without verified geometry is no success
            r = by["test-unverified", ident, seed]
            assert r["solved"] is True and r["success"] is False and r["verdict"] == "unverified"
        assert by["test-unverified", "c", seed]["success"] is True  # stack3 has no scene
    assert {r["family"] for r in rows} == {"primitive", "long-horizon", "state"}
    assert {r["scene"] for r in rows} == {"tower3", "stack3"}


def test_family_rates_lengths_and_subgoals(rows):
    families = summarize_families(rows)
    assert [f.family for f in families if f.planner == "bfs"] == ["primitive", "state", "long-horizon", ALL]
    expected = {  # planner, family: success rate, mean length over successes, mean sub-goals
        ("bfs", "primitive"): (1.0, 1.0, 1.0),
        ("bfs", "long-horizon"): (1.0, 4.0, 1.0),
        ("bfs", "state"): (1.0, 2.0, 1.0),
        ("bfs", ALL): (1.0, 14 / 6, 1.0),
        ("test-misreads", "primitive"): (0.0, None, 0.0),
        ("test-misreads", "long-horizon"): (0.0, None, 0.5),
        ("test-misreads", ALL): (0.0, None, 1 / 6),
        ("test-unverified", "primitive"): (0.0, None, 1.0),  # sub-goals of the simulated steps
        ("test-unverified", "state"): (1.0, 2.0, 1.0),
        ("test-unverified", ALL): (1 / 3, 2.0, 1.0),
        ("test-even-seeds", "primitive"): (0.5, 1.0, 0.5),  # the mean over seeds, not any()
        ("test-even-seeds", "long-horizon"): (0.5, 4.0, 0.75),
        ("test-even-seeds", "state"): (0.5, 2.0, 0.5),
        ("test-even-seeds", ALL): (0.5, 7 / 3, 3.5 / 6),
    }
    for (planner, family), (rate, length, subgoals) in expected.items():
        f = _family(families, planner, family)
        assert f.success == pytest.approx(rate), (planner, family)
        assert (f.length is None) if length is None else f.length == pytest.approx(length), (planner, family)
        assert f.subgoals == pytest.approx(subgoals), (planner, family)
    assert _family(families, "test-misreads", ALL).failures == "goal-missed 6"
    assert _family(families, "test-unverified", ALL).failures == "unverified 4"
    assert _family(families, "test-even-seeds", "state").instructions == 1
    assert _family(families, "bfs", ALL).instructions == 3 and _family(families, "bfs", ALL).runs == 6
    per_task = {(s["planner"], s["problem"]): s for s in summarize(rows)}
    assert per_task["test-even-seeds", "b"]["success"] == 0.5 and per_task["test-even-seeds", "b"]["subgoals"] == 0.75


def test_judge_geometry_for_other_steps_and_unsolved():
    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(str(TOWER3), domain, seed=0)
    problem = dataclasses.replace(problem, goal=tamp.parse_formula("(inhand green)"))
    other = tamp.plan(dataclasses.replace(problem, goal=tamp.parse_formula("(inhand red)")), "bfs", seed=0)
    good = tamp.plan(problem, "bfs", seed=0)
    assert judge(problem, good).verdict is Verdict.SUCCESS
    borrowed = dataclasses.replace(good, geometry=other.geometry)  # verified, but for (pick red)
    assert judge(problem, borrowed).verdict is Verdict.UNVERIFIED
    assert judge(problem, dataclasses.replace(good, solved=False)).verdict is Verdict.UNSOLVED
    bad = dataclasses.replace(good, steps=[tamp.Step("stack", ("green", "red"))], geometry=None)
    assert judge(problem, bad).verdict is Verdict.INAPPLICABLE


# ---------------------------------------------------------------------- the command


def _compare(*args):
    return subprocess.run([sys.executable, "-m", "tamp.compare.cli", *args], capture_output=True, text=True, timeout=180)


def test_compare_suite_command(tmp_path):
    suite = write_suite(tmp_path / "suite.tsv", ROWS[1:])
    out = tmp_path / "out"
    done = _compare("--suite", str(suite), "--planners", "bfs,nosuch", "--seeds", "2", "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr + done.stdout
    families = list(csv.DictReader(open(out / "families.csv")))
    got = {(f["planner"], f["family"]): (float(f["success"]), f["runs"]) for f in families}
    assert got == {("bfs", "state"): (1.0, "2"), ("bfs", "long-horizon"): (1.0, "2"), ("bfs", "all"): (1.0, "4"),
                   ("nosuch", "state"): (0.0, "2"), ("nosuch", "long-horizon"): (0.0, "2"), ("nosuch", "all"): (0.0, "4")}  # fmt: skip
    runs = list(csv.DictReader(open(out / "results.csv")))
    assert {(r["problem"], r["family"], r["scene"]) for r in runs} == {("b", "long-horizon", "tower3"), ("c", "state", "stack3")}
    md = (out / "results.md").read_text()
    assert "## Success per instruction family" in md and "| bfs | long-horizon | 1 | 2 | 100% |" in md
    assert "| bfs | c | 2 | 100% |" in md  # the per-instruction table
    assert "family" in done.stdout and "long-horizon" in done.stdout and "unknown planner" in done.stdout


BAD_ROWS = [  # a row, the line:col it must be reported at, a word of the message
    ("x\tstate\tstack3.pddl\tno goal here", "3:1", "expected 5 tab-separated fields"),
    ("x\tstates\tstack3.pddl\tDo it.\t(ontable blue)", "3:3", "unknown family 'states'"),
    ("x\tstate\tnosuch.pddl\tDo it.\t(ontable blue)", "3:9", "no problem file nosuch.pddl"),
    ("x\tstate\tstack3.pddl\tDo it.\t(ontable blue", "3:41", "unclosed"),
    ("x\tstate\tstack3.pddl\tDo it.\t(and (ontable purple))", "3:42", "purple"),
    ("x\tstate\tstack3.pddl\tDo it.\t(onTop blue)", "3:29", "ontop"),
]


@pytest.mark.parametrize("row,where,message", BAD_ROWS)
def test_bad_suite_rows(tmp_path, row, where, message):
    eval_dir = tmp_path / "eval"
    eval_dir.mkdir()
    (tmp_path / "problems").mkdir()
    (tmp_path / "problems" / "stack3.pddl").write_text(STACK3.read_text())
    (tmp_path / "domain.pddl").write_text((BLOCKS / "domain.pddl").read_text())
    suite = eval_dir / "suite.tsv"
    suite.write_text(f"# comment\nid\tfamily\tscene\tinstruction\tgoal\n{row}\n")
    done = _compare("--suite", str(suite), "--planners", "bfs", "--out", str(tmp_path / "out"))
    assert done.returncode == 2 and "Traceback" not in done.stderr
    first = done.stderr.splitlines()[0]
    assert first.startswith(f"{suite}:{where}: error:") and message in first.lower(), done.stderr
    assert not (tmp_path / "out").exists()  # nothing ran


def test_suite_usage_errors(tmp_path):
    missing = _compare("--suite", str(tmp_path / "missing.tsv"), "--planners", "bfs", "--out", str(tmp_path))
    assert missing.returncode == 2 and "missing.tsv: no such suite file" in missing.stderr
    both = _compare(str(STACK3), "--suite", str(write_suite(tmp_path / "s.tsv")), "--out", str(tmp_path))
    assert both.returncode == 2 and "one of the two" in both.stderr
    duplicate = write_suite(tmp_path / "dup.tsv", [ROWS[2], ROWS[2]])
    done = _compare("--suite", str(duplicate), "--planners", "bfs", "--out", str(tmp_path))
    assert done.returncode == 2 and f"{duplicate}:4:1: error: duplicate id 'c'" in done.stderr
    for out in (missing, both, done):
        assert "Traceback" not in out.stderr
