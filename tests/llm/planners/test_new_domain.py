"""LLM planning on a domain written as a new user would (IPC style, no :text, no adapter of
its own): the general adapter by default, train-llm with no templates, input errors and
failure messages, through the tamp command."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

from tamp.llm.planners.common import understood
from tamp.llm.adapters import GENERAL_ADAPTER

ROOT = Path(__file__).resolve().parents[3]
COURIER = Path(__file__).resolve().parents[1] / "train" / "data" / "courier"


def tamp_cli(*args):
    return subprocess.run([sys.executable, "-m", "tamp.cli", *map(str, args)], capture_output=True, text=True)


def problem(tmp_path: Path, instruction: str | None, goal: str) -> Path:
    line = f'(:instruction "{instruction}")' if instruction is not None else ""
    path = tmp_path / "problems" / "task.pddl"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"""(define (problem task) (:domain courier) {line}
  (:objects rooma roomb - room parcel1 parcel2 - parcel)
  (:init (robot-at rooma) (parcel-at parcel1 rooma) (parcel-at parcel2 roomb) (hand-free)
         (linked rooma roomb) (linked roomb rooma))
  (:goal {goal}))""")
    shutil.copy(COURIER / "domain.pddl", tmp_path / "domain.pddl")
    return path


def test_zero_shot_llmp_uses_the_general_adapter_and_says_so(tmp_path):
    task = problem(tmp_path, "Take parcel 1 to room b.", "(parcel-at parcel1 roomb)")
    out = tamp_cli("plan", tmp_path / "domain.pddl", task, "--planner", "llmp", "--json", tmp_path / "p.json")
    assert out.returncode in (0, 1), out.stderr  # solved or not, never an error
    llm = json.loads((tmp_path / "p.json").read_text())["stats"]["llm"]
    assert llm["adapter_kind"] == "general" and llm["adapter"] == str(GENERAL_ADAPTER)
    assert llm["prompt"] == "zero-shot" and "general adapter" in out.stderr
    assert llm["normalize"] == "pmi"  # auto: no adapter of the domain's own
    assert llm["predicted_goals"] and all(isinstance(a, str) for s in llm["predicted_goals"] for a in s)


def test_a_written_out_goal_is_planned_on_a_new_domain(tmp_path):
    task = problem(tmp_path, "parcel-at(parcel1, roomb)", "(parcel-at parcel1 roomb)")
    out = tamp_cli("plan", tmp_path / "domain.pddl", task, "--planner", "llmp")
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == ["(grab parcel1 rooma)", "(walk rooma roomb)", "(drop parcel1 roomb)"]


def test_missing_instruction_is_an_input_error_for_llm_planners(tmp_path):
    task = problem(tmp_path, None, "(parcel-at parcel1 roomb)")
    for planner in ("llmp", "saycan"):
        out = tamp_cli("plan", tmp_path / "domain.pddl", task, "--planner", planner)
        assert out.returncode == 2, out.stderr
        assert len(out.stderr.strip().splitlines()) == 1 and "no (:instruction" in out.stderr
        assert "Traceback" not in out.stderr
    assert tamp_cli("plan", tmp_path / "domain.pddl", task).returncode == 0  # bfs reads the formal goal


def test_a_failure_names_the_goal_it_decoded(tmp_path):
    # the instruction asks for something else than the formal goal: the plan reaches what was decoded
    task = problem(tmp_path, "Walk to room b.", "(parcel-at parcel1 roomb)")
    out = tamp_cli("plan", tmp_path / "domain.pddl", task, "--planner", "llmp")
    assert out.returncode == 1
    first = out.stderr.splitlines()[0]
    assert first.startswith("tamp: no plan: decoded the goal as (and (") and "the plan does not reach the goal" in first


def test_understood_writes_the_first_set_in_pddl():
    extra = {"predicted_goals": [["on(red, rack)", "handempty()"], ["on(red, table)"]], "forbidden": ["on(blue, rack)"]}
    assert understood(extra) == "decoded the goal as (and (on red rack) (handempty) (not (on blue rack))) (and 1 more); "
    assert understood({"predicted_goals": [["not on(red, rack)"]]}) == "decoded the goal as (and (not (on red rack))); "
    assert understood({}) == "" and understood(None) == ""


def test_compare_rows_carry_the_instruction_the_decoded_goal_and_the_reason(tmp_path):
    """A failure is explained by its CSV row, without rerunning it."""
    import csv

    task = problem(tmp_path, "Walk to room b.", "(parcel-at parcel1 roomb)")
    out = tamp_cli("compare", task, "--planners", "bfs,llmp", "--seeds", "1", "--out", tmp_path / "out")
    assert out.returncode in (0, 1), out.stderr
    rows = {r["planner"]: r for r in csv.DictReader(open(tmp_path / "out" / "results.csv"))}
    assert rows["llmp"]["instruction"] == "Walk to room b." == rows["bfs"]["instruction"]
    assert rows["llmp"]["decoded_goal"].startswith("(and (") and rows["bfs"]["decoded_goal"] == ""
    assert rows["llmp"]["success"] == "False" and "does not reach the goal" in rows["llmp"]["reason"]


def test_train_llm_without_templates_then_plan_with_the_adapter(tmp_path):
    shutil.copytree(COURIER, tmp_path / "courier")
    domain = tmp_path / "courier"
    out = tamp_cli("train-llm", domain, "--examples", "4", "--held-out", "1", "--steps", "1", "--phrasings", "0",
                   )
    assert out.returncode == 0, out.stderr
    adapter = domain / "llm" / "adapter"
    record = json.loads((adapter / "training.json").read_text())
    assert record["data"]["templates"].startswith("sampled goals") and record["data"]["train_examples"] > 4
    assert record["init"]["adapter_sha"]
    out = tamp_cli("plan", domain / "domain.pddl", domain / "problems" / "two-rooms.pddl", "--planner", "llmp",
                   "--json", tmp_path / "p.json")
    llm = json.loads((tmp_path / "p.json").read_text())["stats"]["llm"]
    assert llm["adapter_kind"] == "domain" and llm["adapter"] == str(adapter.resolve())


def _plan_json(tmp_path: Path, task: Path, planner: str, *options: str) -> tuple[subprocess.CompletedProcess, dict]:
    out = tamp_cli("plan", tmp_path / "domain.pddl", task, "--planner", planner, *options, "--json", tmp_path / "p.json")
    assert out.returncode in (0, 1), out.stderr
    return out, json.loads((tmp_path / "p.json").read_text())


def test_saycan_ends_only_where_a_decoded_goal_holds(tmp_path):
    """done()'s value is the decoded goal sets' mass held in the scene: never 0 when chosen,
    and 0 wherever no set holds (the model alone picked done() mid-task on new domains)."""
    task = problem(tmp_path, "parcel-at(parcel1, roomb)", "(parcel-at parcel1 roomb)")
    out, record = _plan_json(tmp_path, task, "saycan")
    llm = record["stats"]["llm"]
    assert llm["done_value"] == "goals" and llm["normalize"] == "pmi" and llm["predicted_goals"]
    assert llm["predicted_goals"][0] and 1 + 4 <= llm["max_steps"] < 12  # the set's distance and the slack
    for step in llm["trace"]:
        value = (step["affordance"] or {}).get("done()")
        assert value is None or 0.0 <= value <= 1.0
        if step["chosen"] == "done()":
            assert value > 0.0, step
    # the budget pruner keeps the written-out set within reach, and saycan commits where it holds
    assert llm["prune"] == "budget" and set(llm["pruned"]) == {"undo", "dead-end", "budget"}
    assert out.returncode == 0, out.stderr
    off = _plan_json(tmp_path, task, "saycan:done_value=model:prune=none")[1]["stats"]["llm"]
    assert off["done_value"] == "model" and "predicted_goals" not in off and "pruned" not in off


def test_hierarchical_proposals_end_where_a_decoded_goal_holds(tmp_path):
    import tamp
    from tamp.llm.planners.decoding import holds
    from tamp.llm.planners.state import Symbolic

    task = problem(tmp_path, "parcel-at(parcel1, roomb)", "(parcel-at parcel1 roomb)")
    out, record = _plan_json(tmp_path, task, "hierarchical")
    llm = record["stats"]["llm"]
    assert llm["done_value"] == "goals" and llm["prune"] == "budget" and llm["candidates"], out.stderr
    domain = tamp.load_domain(tmp_path / "domain.pddl")
    symbolic = Symbolic(tamp.load_problem(task, domain))
    wanted = {("parcel-at", "parcel1", "roomb")}
    for candidate in llm["candidates"]:  # each proposal ends where the (written-out) decoded set holds
        state = symbolic.init
        for text in candidate["steps"]:
            name, *args = text.strip("()").split()
            state = symbolic.apply(state, tamp.Step(name, tuple(args)))
        assert holds(frozenset(wanted), frozenset(), set(symbolic.atoms(state))), candidate
    assert out.returncode == 0, out.stderr


def test_an_adapter_trained_on_this_domain_alone_counts_as_its_own(tmp_path):
    """``auto`` scoring (sum under the domain's own adapter) must not depend on where
    ``tamp train-llm --out`` put the adapter; the general adapter is never a domain's own."""
    import tamp
    from tamp.llm.adapters import trained_here

    task = problem(tmp_path, "Walk to room b.", "(robot-at roomb)")
    loaded = tamp.load_problem(task, tamp.load_domain(tmp_path / "domain.pddl"))
    for name, domains, expected in (("one", [str(tmp_path)], True), ("two", [str(tmp_path), "domains/blocks"], False),
                                    ("other", ["domains/blocks"], False)):  # fmt: skip
        folder = tmp_path / name
        folder.mkdir()
        (folder / "training.json").write_text(json.dumps({"data": {"domains": domains}}))
        assert trained_here(loaded, str(folder)) is expected, name
    assert not trained_here(loaded, str(GENERAL_ADAPTER)) and not trained_here(loaded, None)


def test_auto_scores_by_sum_only_under_an_adapter_trained_on_the_domains_templates():
    """``auto`` goal scoring: ``sum`` under the shipped domains' adapters (trained on their
    ``llm/instructions.json``), ``pmi`` under one ``tamp train-llm`` made from sampled goals."""
    from tamp.llm.adapters import trained_on_templates
    from tamp.llm.planners.decoding import resolve_normalize

    assert trained_on_templates(ROOT / "domains" / "tableenv" / "llm" / "adapter")
    assert trained_on_templates(ROOT / "domains" / "blocks" / "llm" / "adapter")
    assert not trained_on_templates(GENERAL_ADAPTER) and not trained_on_templates(None)
    sampled = json.loads((GENERAL_ADAPTER / "training.json").read_text())["data"]["templates"]
    assert "sampled" in sampled
    assert resolve_normalize("auto", True) == "sum" and resolve_normalize("auto", False) == "pmi"
    assert resolve_normalize("mean", True) == "mean"


def test_hierarchical_out_of_time_says_so(tmp_path):
    """A beam that has not ended a plan when the clock runs out is a time limit, and says so."""
    task = problem(tmp_path, "Take parcel 1 to room b.", "(parcel-at parcel1 roomb)")
    out = tamp_cli("plan", tmp_path / "domain.pddl", task, "--planner", "hierarchical", "--time-limit", "0.01")
    assert out.returncode == 1, out.stderr
    assert "proposed no plan: time limit of 0.01 s reached before a decoded plan ended with done()" in out.stderr
