"""The LLM planners end to end on TableEnv with SmolLM2-135M (tamp's ``local`` backend).

The replay tests answer from ``data/task5_seed0.json``, recorded once from the real local
model in float32 without an adapter (``python tests/llm/planners/test_planners.py record``; re-record after a prompt or decoding change,
a replay miss fails the test). One live test runs the real model, skipped only when the
model package is missing. A 135M model mostly fails these tasks: the tests assert honest
properties (a solved plan validates and verifies, rejections are recorded, stats are
present, nothing crashes), not success.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

import tamp
import tamp.llm.planners  # noqa: F401  (registers saycan, text2motion, hierarchical)
from tamp.llm.backends.replay import ReplayModel

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"
REPLAY = Path(__file__).resolve().parent / "data" / "task5_seed0.json"
TASK = "task5-two-to-rack.pddl"
CASES = {  # id: (planner, options)
    "saycan": ("saycan", dict(max_steps=6)),
    "text2motion": ("text2motion", dict(max_steps=6, top_k=2, beam=1)),
    "hierarchical": ("hierarchical", dict(top_k=2, max_steps=8)),
    "llmp": ("llmp", dict(top_k=2, time_limit=60)),
    # the search alone (no shooting) with goal sets given (the 135M model rarely predicts a valid set)
    "text2motion-given-goals": ("text2motion", dict(max_steps=4, top_k=2, beam=2, shooting="none",
                                                    goals="[['on(red, rack)', 'on(green, rack)']]")),
    # two steps cannot reach the set: without pruning, the generated proposals are still verified
    "text2motion-generate": ("text2motion", dict(max_steps=2, top_k=2, proposal="generate", shooting="none",
                                                 prune="none", goals="[['on(red, rack)', 'on(green, rack)']]")),
}


def load(task: str = TASK, seed: int = 0):
    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    return tamp.load_problem(TABLEENV / "problems" / task, domain, seed=seed)


def check_honest(problem, plan, planner: str) -> None:
    llm = plan.stats["llm"]
    for key in ("calls", "prompt_tokens", "completion_tokens", "seconds", "rejected", "rejections"):
        assert key in llm
    assert llm["calls"] >= 1 and llm["prompt_tokens"] > 0
    assert llm["rejected"] >= len(llm["rejections"])
    for r in llm["rejections"]:
        assert r["kind"] and r["reason"]
    assert plan.planner == planner
    assert "geometry" in plan.stats and plan.stats["geometry"]["candidates_verified"] >= 0
    if plan.solved:  # every exit path of every planner: solved means the one verdict accepts the plan
        from tamp.verify.verdict import check

        assert tamp.validate(problem, plan).valid and check(problem, plan).success
        assert plan.geometry is not None and len(plan.geometry["steps"]) == len(plan)
        from tamp.verify.context import GeometryContext
        from tamp.verify.verifier import verify

        assert verify(GeometryContext(problem.initial_scene, seed=1), problem.initial_scene, plan.steps).ok
    else:
        assert plan.reason


@pytest.fixture(scope="module")
def replay():
    if not REPLAY.exists():
        pytest.skip("no replay file: record it with python tests/llm/planners/test_planners.py record")
    return ReplayModel(None, REPLAY, mode="replay")


@pytest.mark.parametrize("case", sorted(CASES))
def test_replayed_planner(replay, case):
    planner, options = CASES[case]
    problem = load()
    plan = tamp.plan(problem, planner, backend=replay, seed=0, **options)
    assert plan.stats["llm"]["errors"] == [], "replay miss: re-record the replay file"
    check_honest(problem, plan, planner)
    if case.startswith("text2motion-"):  # the search ran: proposals were verified or rejected with reasons
        llm = plan.stats["llm"]
        assert llm["calls"] >= 1 and (plan.stats["geometry"]["candidates_verified"] >= 1 or llm["rejected"] >= 1)
        assert llm["predicted_goals"] == [["on(green, rack)", "on(red, rack)"]]


def test_replayed_proposals_are_structured(replay):
    """Structured decoding: hierarchical's plans and llmp's goal sets are made of grounded,
    applicable choices only, so nothing is rejected for form."""
    problem = load()
    plan = tamp.plan(problem, "hierarchical", backend=replay, seed=0, **CASES["hierarchical"][1])
    llm = plan.stats["llm"]
    assert llm["generate_calls"] == 0 and 1 <= len(llm["candidates"]) <= 2
    assert llm["rejected_by_kind"].get("precondition", 0) == 0 and llm["rejected"] == sum(llm["rejected_by_kind"].values())
    for c in llm["candidates"]:  # every step of every proposed plan is applicable: at most the goal is unmet
        steps = tamp.parse_plan("\n".join(c["steps"]))
        result = tamp.validate(problem, steps)
        assert result.valid or result.failed_step == len(steps) + 1, result.message()
    plan = tamp.plan(problem, "llmp", backend=replay, seed=0, **CASES["llmp"][1])
    assert plan.stats["llm"]["rejected"] == 0 and plan.stats["llm"]["predicted_goals"]


def test_backend_failure_does_not_crash(tmp_path):
    problem = load()
    empty = tmp_path / "empty.json"
    empty.write_text('{"format": "tamp-llm-replay/1", "entries": {}}')
    model = ReplayModel(None, empty, mode="replay", backend="local", model="none")
    for planner, options in CASES.values():
        plan = tamp.plan(problem, planner, backend=model, seed=0, **options)
        assert not plan.solved and plan.stats["llm"]["errors"] and plan.reason


def test_learned_affordance_hook(replay):
    problem = load()
    seen = []

    def affordance(problem, scene, step):
        seen.append(step)
        return 0.0 if step.skill == "pick" and step.args == ("hook",) else 1.0

    plan = tamp.plan(problem, "saycan", backend=replay, seed=0, max_steps=2, affordance=affordance, prune="none")
    assert plan.stats["llm"]["errors"] == [], "replay miss: re-record the replay file"
    assert seen and all(s.skill != "done" for s in seen)
    assert "(pick hook)" not in [str(s) for s in plan.steps]
    check_honest(problem, plan, "saycan")


def test_final_check_verifies_and_validates(replay):
    """The path every planner returns through: solved only when verified and the goal holds."""
    from tamp.llm.planners.common import Run
    from tamp.plan import Step

    problem = load()
    run = Run(problem, "saycan", replay, 0, 60)
    good = [Step("pick", ("red",)), Step("place", ("red", "rack")), Step("pick", ("green",)), Step("place", ("green", "rack"))]
    node = run.root()
    for step in good:
        node = run.extend(node, step)
        assert not isinstance(node, tamp.llm.planners.Rejection), node
    plan = run.finish(node.steps)
    assert plan.solved and plan.status == "solved"
    check_honest_stats = plan.stats["llm"]
    assert check_honest_stats["calls"] == 0 and plan.geometry is not None
    assert tamp.validate(problem, plan).valid
    short = run.finish(good[:2])
    assert not short.solved and short.status == "goal-not-reached" and short.geometry is None
    rejected = run.extend(run.root(), Step("place", ("red", "rack")))
    assert isinstance(rejected, tamp.llm.planners.Rejection) and rejected.kind == "precondition"


def test_options_are_checked():
    with pytest.raises(tamp.TampError):
        tamp.plan(load(), "saycan", beam=2)  # saycan has no beam


def test_live_saycan_with_the_local_model():
    problem = load()
    plan = tamp.plan(problem, "saycan", backend="local", seed=0, max_steps=2, time_limit=60)
    check_honest(problem, plan, "saycan")
    assert plan.stats["llm"]["score_calls"] >= 1
    assert plan.stats["llm"]["trace"][0]["p_llm"]  # the model scored the options


def test_saycan_rules_out_a_learned_choice_that_fails_verification():
    # task4: red and blue are out of reach; an over-confident "learned" affordance rates
    # them 1.0, everything else 0.5. Each is chosen, fails exact verification, is ruled
    # out, and the step goes to the one feasible option.
    problem = load("task4-out-of-reach.pddl")
    wrong = {"(pick red)", "(pick blue)"}
    plan = tamp.plan(problem, "saycan", backend="local", seed=0, max_steps=1, normalize="mean", adapter=False,
                     prune="none", affordance=lambda p, s, step: 1.0 if str(step) in wrong else 0.5)  # fmt: skip
    llm = plan.stats["llm"]
    assert [str(s) for s in plan.steps] == ["(pick hook)"]
    assert {r["text"] for r in llm["rejections"] if r["where"] == "step 1: execution"} == {"pick(red)", "pick(blue)"}
    assert llm["trace"][0]["affordance"] == {"pick(hook)": 0.5, "pick(red)": 0.0, "pick(blue)": 0.0}
    assert llm["trace"][0]["chosen"] == "pick(hook)"


def record() -> None:
    from tamp.llm.backends.factory import make_backend

    model = ReplayModel(make_backend("local", dtype="float32"), REPLAY, mode="record")
    for case, (planner, options) in CASES.items():
        problem = load()
        plan = tamp.plan(problem, planner, backend=model, seed=0, **options)
        print(case, plan.solved, plan.status, plan.reason[:200], plan.stats["llm"]["calls"])
    plan = tamp.plan(load(), "saycan", backend=model, seed=0, max_steps=2, prune="none",
                     affordance=lambda p, s, step: 0.0 if str(step) == "(pick hook)" else 1.0)  # fmt: skip
    print("saycan+affordance", plan.status, [str(s) for s in plan.steps])


if __name__ == "__main__" and sys.argv[1:] == ["record"]:
    record()


def test_text2motion_with_a_learned_geometric_score(replay):
    """A learned S_geo ranks the proposals; a uniform one must not change the outcome."""
    problem = load()
    planner, options = CASES["text2motion-given-goals"]
    reference = tamp.plan(problem, planner, backend=replay, seed=0, **options)
    calls = []

    def feasibility(problem, scene, step):
        calls.append(step)
        return 0.5

    plan = tamp.plan(problem, planner, backend=replay, seed=0, feasibility=feasibility, **options)
    assert plan.stats["llm"]["errors"] == [], "replay miss: re-record the replay file"
    assert calls and plan.steps == reference.steps and plan.solved == reference.solved
    check_honest(problem, plan, planner)


def test_a_broken_learned_model_cannot_crash_a_planner(replay):
    def broken(problem, scene, step):
        raise RuntimeError("checkpoint corrupt")

    problem = load()
    planner, options = CASES["text2motion-given-goals"]
    for name, extra in ((planner, dict(options, feasibility=broken)), ("saycan", dict(max_steps=1, affordance=broken, prune="none"))):
        plan = tamp.plan(problem, name, backend=replay, seed=0, **extra)
        errors = plan.stats["llm"]["errors"]
        assert not plan.solved and errors and all("learned feasibility: RuntimeError" in e for e in errors), errors
        assert plan.steps == [] and plan.reason  # every option scored 0: nothing was executed


def test_cli_reports_llm_accounting():
    import subprocess

    cmd = [sys.executable, "-m", "tamp.cli", "plan", str(TABLEENV / "domain.pddl"), str(TABLEENV / "problems" / TASK),
           "--planner", "hierarchical", "--time-limit", "60"]  # fmt: skip
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert done.returncode in (0, 1) and "Traceback" not in done.stderr, done.stderr
    summary = [line for line in done.stderr.splitlines() if line.startswith("; planner hierarchical:")]
    assert summary and " LLM calls, " in summary[0] and " tokens, " in summary[0], done.stderr
    if done.returncode == 1:
        assert done.stderr.startswith("tamp: no plan: ")
