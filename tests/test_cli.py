"""The tamp command: exact forms, exit codes, output, and no tracebacks."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import ROOT

BLOCKS = ROOT / "domains" / "blocks"


def tamp_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "tamp.cli", *map(str, args)], capture_output=True, text=True, cwd=cwd)


def test_check_ok_and_problem_finds_its_domain(shared):
    out = tamp_cli("check", shared / "depot" / "domain.pddl", shared / "depot" / "instance-1.pddl")
    assert out.returncode == 0 and "ok (problem depotprob1818" in out.stdout
    out = tamp_cli("check", shared / "gripper" / "prob01.pddl")  # domain.pddl found beside it
    assert out.returncode == 0, out.stderr


def test_check_reports_errors_with_caret(tmp_path):
    bad = tmp_path / "bad.pddl"
    source_line = "  (:action a :parameters (?x) :precondition (p ?x ?x)))"
    bad.write_text(f"(define (domain d)\n  (:predicates (p ?x))\n{source_line}\n")
    out = tamp_cli("check", bad)
    assert out.returncode == 2
    lines = out.stderr.splitlines()
    column = source_line.index("(p ?x ?x)") + 1
    assert lines[0] == f"{bad}:3:{column}: error: predicate p takes 1 argument, got 2 in skill a"
    assert lines[1].strip().startswith("(:action a") and lines[2].strip() == "^"
    assert lines[2].index("^") == lines[1].index("(p ?x ?x)")
    assert "Traceback" not in out.stderr


def test_plan_prints_ipc_and_writes_json_and_plan(tmp_path):
    plan_file, json_file = tmp_path / "p.plan", tmp_path / "p.json"
    out = tamp_cli("plan", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", "--out", plan_file, "--json", json_file)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0] == "(unstack blue red)" and len(lines) == 6
    assert plan_file.read_text().splitlines() == lines
    data = json.loads(json_file.read_text())
    assert data["solved"] is True and data["planner"] == "bfs" and data["plan"] == lines
    assert {"expanded", "generated", "seconds", "peak_memory_bytes"} <= set(data["stats"])
    out = tamp_cli("validate", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", plan_file)
    assert out.returncode == 0 and "plan valid" in out.stdout


@pytest.mark.parametrize("planner,heuristic", [("gbfs", "hff"), ("gbfs", "hadd"), ("astar", "hff"), ("astar", "hmax")])
def test_plan_planners_and_heuristics(planner, heuristic):
    out = tamp_cli("plan", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack4.pddl", "--planner", planner, "--heuristic", heuristic)
    assert out.returncode == 0 and out.stdout.count("\n") >= 10


def test_validate_invalid_plan_exits_1(tmp_path):
    plan_file = tmp_path / "p.plan"
    plan_file.write_text("(pick red)\n")
    out = tamp_cli("validate", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", plan_file)
    assert out.returncode == 1
    assert "step 1 (pick red): precondition not satisfied: (clear red)" in out.stdout


def test_no_plan_exits_1_and_says_why(tmp_path):
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem p) (:domain blocks) (:objects a b - block) (:init (ontable a) (clear a) (handempty)) (:goal (on a b)))")
    out = tamp_cli("plan", BLOCKS / "domain.pddl", problem)
    assert out.returncode == 1 and "goal unreachable in the delete relaxation" in out.stderr and out.stdout == ""
    problem.write_text("(define (problem p) (:domain blocks) (:objects a b - block) (:init (ontable a) (clear a) (ontable b) (clear b) (handempty)) (:goal (and (on a b) (on b a))))")
    out = tamp_cli("plan", BLOCKS / "domain.pddl", problem)
    assert out.returncode == 1 and "search space exhausted" in out.stderr


def test_time_limit_exits_1(shared):
    out = tamp_cli("plan", shared / "blocks" / "domain.pddl", shared / "blocks" / "probBLOCKS-8-0.pddl", "--time-limit", "0.3")
    assert out.returncode == 1 and "time limit of 0.3 s reached" in out.stderr


@pytest.mark.parametrize(
    "args,message",
    [
        (["plan", "missing.pddl", "also-missing.pddl"], "missing.pddl: error: cannot read file"),
        (["plan", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", "--planner", "nope"], "unknown planner 'nope'"),
        (["plan", BLOCKS / "problems" / "stack3.pddl", BLOCKS / "domain.pddl"], "expected a domain, found a problem"),
        (["plan", BLOCKS / "domain.pddl"], "the following arguments are required"),
        (["frobnicate"], "invalid choice"),
        (["validate", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", BLOCKS / "domain.pddl"], "expected a step"),
    ],
)
def test_bad_input_exits_2_without_traceback(args, message):
    out = tamp_cli(*args)
    assert out.returncode == 2, (out.stdout, out.stderr)
    assert message in out.stderr and "Traceback" not in out.stderr


def test_console_script_is_installed():
    import shutil

    exe = shutil.which("tamp", path=str(__import__("pathlib").Path(sys.executable).parent))
    assert exe is not None
    out = subprocess.run([exe, "--help"], capture_output=True, text=True)
    assert out.returncode == 0 and "check" in out.stdout and "validate" in out.stdout
