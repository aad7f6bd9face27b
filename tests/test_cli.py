"""The tamp command: exact forms, exit codes, output, and no tracebacks."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

import tamp
from conftest import ROOT, val_binary

BLOCKS = ROOT / "domains" / "blocks"
VAL = val_binary()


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


def test_plan_takes_planner_options_as_tamp_compare_does(tmp_path):
    """``--planner NAME:KEY=VALUE`` (``text2motion:beam=2``): the options reach the planner and
    the JSON; an option the planner lacks or a malformed one is one line and exit 2."""
    json_file = tmp_path / "p.json"
    domain, problem = BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl"
    out = tamp_cli("plan", domain, problem, "--planner", "gbfs:heuristic=hadd", "--json", json_file)
    assert out.returncode == 0, out.stderr
    data = json.loads(json_file.read_text())
    assert data["planner"] == "gbfs" and data["planner_options"]["heuristic"] == "hadd"
    for spec, says in [("bfs:beam=2", "unknown option beam for planner bfs"), ("bfs:beam", "expected name:key=value"),
                       ("text2motion:beam=x", "option beam of planner text2motion: expected int, got 'x'"),
                       ("text2motion:retry_beam=2.5", "option retry_beam of planner text2motion: expected int"),
                       ("text2motion:prune=all", "text2motion prune must be one of none, dead-ends, budget"),
                       ("llmp:copy_atoms=yes", "option copy_atoms of planner llmp: expected bool")]:
        out = tamp_cli("plan", domain, problem, "--planner", spec)
        assert out.returncode == 2 and says in out.stderr and "Traceback" not in out.stderr, out.stderr
        assert len(out.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("planner,heuristic", [("gbfs", "hff"), ("gbfs", "hadd"), ("astar", "hff"), ("astar", "hmax")])
@pytest.mark.parametrize("ipc", [False, True], ids=["tamp-blocks", "ipc-blocks"])
def test_plan_planners_and_heuristics(shared, tmp_path, planner, heuristic, ipc):
    if ipc:  # plain IPC PDDL, which VAL reads (it rejects tamp's :skill and :text extensions)
        domain, problem = shared / "blocks" / "domain.pddl", shared / "blocks" / "probBLOCKS-5-1.pddl"
    else:
        domain, problem = BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack4.pddl"
    out = tamp_cli("plan", domain, problem, "--planner", planner, "--heuristic", heuristic)
    assert out.returncode == 0, out.stderr
    # The printed plan itself must be right: tamp's validator, then VAL (independent of tamp).
    loaded = tamp.load_problem(problem, tamp.load_domain(domain))
    steps = tamp.parse_plan(out.stdout)
    assert steps and tamp.validate(loaded, steps).valid, out.stdout
    assert f"; planner {planner}: solved" in out.stderr and f"length {len(steps)}" in out.stderr
    if heuristic == "hmax":  # A* with an admissible heuristic: as short as breadth-first search
        assert len(steps) == len(tamp.plan(loaded, "bfs"))
    if ipc and VAL is not None:
        plan_file = tmp_path / "plan.txt"
        plan_file.write_text(out.stdout)
        val = subprocess.run([VAL, str(domain), str(problem), str(plan_file)], capture_output=True, text=True)
        assert val.returncode == 0 and "Plan valid" in val.stdout, val.stdout[-2000:]


HEAVY = ("torch", "transformers", "pybullet", "fcl", "trimesh", "matplotlib", "ompl", "tqdm")


def test_plan_without_scene_imports_no_heavy_module():
    """Cold start: a symbolic ``tamp plan`` (and ``import tamp``) loads none of the heavy stacks."""
    code = (
        "import sys\n"
        "from tamp.cli import main\n"
        f"rc = main(['plan', {str(BLOCKS / 'domain.pddl')!r}, {str(BLOCKS / 'problems' / 'stack3.pddl')!r}])\n"
        f"heavy = sorted(m for m in sys.modules if m.split('.')[0] in {HEAVY!r})\n"
        "print('RC', rc, 'HEAVY', heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "RC 0 HEAVY []" in out.stdout, out.stdout
    code = f"import sys, tamp; print(sorted(m for m in sys.modules if m.split('.')[0] in {HEAVY!r}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


def test_help_and_errors_list_every_registered_planner():
    # the names a fresh process knows (other tests register planners in this one)
    fresh = subprocess.run([sys.executable, "-c", "import tamp; print(','.join(tamp.PLANNERS.names()))"],
                           capture_output=True, text=True, check=True)  # fmt: skip
    names = fresh.stdout.strip().split(",")
    assert {"bfs", "gbfs", "astar", "saycan", "text2motion", "hierarchical"} <= set(names)
    help_text = " ".join(tamp_cli("plan", "--help").stdout.split())  # argparse wraps lines
    assert ", ".join(names) in help_text
    out = tamp_cli("plan", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", "--planner", "saycam")
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.splitlines() == [
        f"tamp: error: unknown planner 'saycam' (did you mean 'saycan'?); planners: {', '.join(names)}"
    ]


def test_lazily_registered_planners_are_the_ones_their_module_registers():
    """The plugin planners are the package's "tamp.planners" entry points: known without
    importing tamp.llm.planners, registered by importing it, and named nowhere in the engine."""
    code = (
        "import sys, tamp\n"
        "from importlib.metadata import distributions\n"
        "from tamp.planning import PLANNERS, PLANNER_ENTRY_POINTS\n"
        "declared = sorted({ep.name for d in distributions() for ep in d.entry_points if ep.group == PLANNER_ENTRY_POINTS})\n"
        "known, before = PLANNERS.names(), set(PLANNERS._items)\n"
        "cold = 'tamp.llm.planners' not in sys.modules\n"
        "import tamp.llm.planners\n"
        "print(len(declared) >= 4, set(declared) <= set(known), cold, sorted(set(PLANNERS._items) - before) == declared)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.split() == ["True"] * 4, out.stdout + out.stderr
    engine = (ROOT / "tamp" / "planning.py").read_text()
    assert not any(name in engine for name in ("saycan", "text2motion", "hierarchical", "llmp"))


def test_summary_reports_search_and_geometry_time_separately():
    tableenv = ROOT / "domains" / "tableenv"
    out = tamp_cli("plan", tableenv / "domain.pddl", tableenv / "problems" / "task1-all-on-rack.pddl")
    assert out.returncode == 0, out.stderr
    summary = out.stderr.splitlines()[-1]
    assert re.fullmatch(
        r"; planner bfs: solved, \d+ nodes expanded, \d+ candidate plans? verified, search \d+\.\d{3} s, "
        r"geometry \d+\.\d{3} s, length \d+", summary
    ), summary


def test_plan_and_validate_find_the_domain_beside_the_problem(tmp_path):
    """``tamp plan PROBLEM`` reads the domain file beside it or one folder up, as check and
    compare do; a problem without one is one error line naming the problem file."""
    problem = BLOCKS / "problems" / "stack3.pddl"
    out = tamp_cli("plan", problem, "--out", tmp_path / "p.plan")
    assert out.returncode == 0, out.stderr
    assert out.stdout == tamp_cli("plan", BLOCKS / "domain.pddl", problem).stdout
    valid = tamp_cli("validate", problem, tmp_path / "p.plan")
    assert valid.returncode == 0 and "plan valid" in valid.stdout, valid.stdout + valid.stderr
    alone = tmp_path / "alone.pddl"
    alone.write_text(problem.read_text())
    lost = tamp_cli("plan", alone)
    assert lost.returncode == 2 and lost.stderr.strip().splitlines() == [
        f"{alone}: error: no domain file found for this problem (it names domain blocks); pass the domain file before it"]
    many = tamp_cli("plan", BLOCKS / "domain.pddl", problem, problem)
    assert many.returncode == 2 and "expected [DOMAIN] PROBLEM, not 3 files" in many.stderr


def test_render_is_checked_before_planning():
    """A problem without a scene, or an output that is no .png/.gif, is rejected before any
    search: no plan is printed."""
    for render, why in (("x.png", "--render needs a problem with a :scene"), ("x.txt", "use a .png or .gif file name")):
        out = tamp_cli("plan", BLOCKS / "problems" / "stack3.pddl", "--render", render)
        assert out.returncode == 2 and why in out.stderr and out.stdout == "", out.stderr


def test_validate_invalid_plan_exits_1(tmp_path):
    plan_file = tmp_path / "p.plan"
    plan_file.write_text("(pick red)\n")
    out = tamp_cli("validate", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", plan_file)
    assert out.returncode == 1
    assert "step 1 (pick red): precondition not satisfied: (clear red)" in out.stdout


@pytest.mark.parametrize(
    "step,reason",
    [("(pikc red)", "unknown skill pikc (did you mean 'pick'?)"), ("(pick rde)", "unknown object rde (did you mean 'red'?)")],
)
def test_validate_suggests_close_names(tmp_path, step, reason):
    plan_file = tmp_path / "p.plan"
    plan_file.write_text(step + "\n")
    out = tamp_cli("validate", BLOCKS / "domain.pddl", BLOCKS / "problems" / "stack3.pddl", plan_file)
    assert out.returncode == 1 and out.stdout == f"plan invalid: step 1 {step}: {reason}\n"


def test_check_points_at_the_undefined_name_and_suggests(tmp_path):
    problem = tmp_path / "p.pddl"
    goal = "  (:goal (and (on red gren)))"
    problem.write_text("(define (problem p) (:domain blocks)\n  (:objects red green - block)\n"
                       f"  (:init (ontable red) (ontable green) (clear red) (clear green) (handempty))\n{goal})\n")
    out = tamp_cli("check", BLOCKS / "domain.pddl", problem)
    assert out.returncode == 2
    lines = out.stderr.splitlines()
    column = goal.index("gren") + 1
    assert lines[0] == f"{problem}:4:{column}: error: undefined object or constant gren in goal (did you mean 'green'?)"
    assert lines[2].index("^") == lines[1].index("gren")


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
        (["plan", BLOCKS / "domain.pddl"], "expected a problem, found a domain"),
        (["plan"], "the following arguments are required"),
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


def test_old_option_spellings_stay_as_hidden_aliases():
    """train-llm's options are spelt as train-predicates' (``--held-out``, ``--evaluate``);
    the old spellings still parse but are not shown."""
    from tamp.cli import _build_parser

    parser = _build_parser()
    for old, new in ((["--heldout", "3"], ["--held-out", "3"]), (["--evaluate-only"], ["--evaluate"])):
        assert parser.parse_args(["train-llm", "d", *old]) == parser.parse_args(["train-llm", "d", *new])
    assert parser.parse_args(["train-llm", "d"]).heldout == 40 and not parser.parse_args(["train-llm", "d"]).evaluate_only
    shown = tamp_cli("train-llm", "--help").stdout
    assert "--held-out" in shown and "--evaluate " in shown and "--heldout" not in shown and "--evaluate-only" not in shown


def test_validate_checks_the_geometry_of_a_scene_problem(tmp_path):
    """On a problem with a scene ``validate`` verifies the plan's geometry and says so: BFS's
    plan for task 4 (pull the red box into reach with the hook) verifies; the same plan without
    the pull is symbolically valid but has no IK solution, exit 1; ``--symbolic`` skips it."""
    task = ROOT / "domains" / "tableenv" / "problems" / "task4-out-of-reach.pddl"
    good, bad = tmp_path / "good.plan", tmp_path / "bad.plan"
    good.write_text("(pick hook)\n(pull red hook)\n(place hook table)\n(pick red)\n(place red rack)\n")
    bad.write_text("(pick hook)\n(place hook table)\n(pick red)\n(place red rack)\n")
    out = tamp_cli("validate", task, good)
    assert out.returncode == 0 and "plan valid: 5 steps reach the goal, and their geometry verifies" in out.stdout
    out = tamp_cli("validate", task, bad)
    assert out.returncode == 1, out.stdout + out.stderr
    assert "reach the goal symbolically, but no geometry for these steps: step 3 (pick red)" in out.stdout
    out = tamp_cli("validate", "--symbolic", task, bad)
    assert out.returncode == 0 and "geometry not checked (--symbolic)" in out.stdout
