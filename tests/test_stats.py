"""Plan statistics are typed records: fields for code, ``to_dict()`` for JSON, mapping reads kept."""

from __future__ import annotations

import json
from pathlib import Path

import tamp
from tamp.plan_json import plan_document
from tamp.stats import GroundingStats, LLMUsage, PlanStats, SearchStats, StepFailure, VerificationStats

BLOCKS = Path(__file__).resolve().parents[1] / "domains" / "blocks"


def test_dict_form_keeps_the_search_counters_at_the_top():
    stats = PlanStats(SearchStats(expanded=4, seconds=2.0), GroundingStats(3, 5, 0.1),
                      VerificationStats(2, last_failure=StepFailure(1, "(pick a)", "no IK")))  # fmt: skip
    d = stats.to_dict()
    assert d["expanded"] == 4 and d["expanded_per_second"] == 2.0 and "search" not in d
    assert d["grounding"] == {"facts": 3, "operators": 5, "seconds": 0.1}
    assert d["geometry"]["last_failure"] == {"step": 1, "skill": "(pick a)", "reason": "no IK"}
    assert "llm" not in d and "llm" not in stats and stats.llm is None
    assert stats["geometry"] is stats.geometry and stats["expanded"] == 4  # reads as the old dicts
    json.dumps(d)  # plain JSON types only


def test_llm_usage_merges_planner_details_and_counts_tokens():
    usage = LLMUsage(prompt_tokens=7, completion_tokens=3, details={"trace": [{"step": 1}]})
    assert usage.tokens == 10
    d = usage.to_dict()
    assert d["trace"] == [{"step": 1}] and "details" not in d and usage["trace"] == [{"step": 1}]


def test_a_plan_reports_typed_statistics():
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    problem = tamp.load_problem(BLOCKS / "problems" / "stack3.pddl", domain)
    plan = tamp.plan(problem, "bfs")
    assert isinstance(plan.stats.search, SearchStats) and plan.stats.search.expanded > 0
    assert plan.stats.grounding.operators > 0 and plan.stats.geometry is None  # no scene
    assert plan_document(plan, problem)["stats"] == json.loads(json.dumps(plan.stats.to_dict()))
    assert plan.to_dict()["stats"]["expanded"] == plan.stats.search.expanded


def test_the_dict_form_reads_back_and_a_plugin_dict_is_kept():
    stats = PlanStats(SearchStats(expanded=4, seconds=2.0), GroundingStats(3, 5, 0.1),
                      VerificationStats(2, last_failure=StepFailure(1, "(pick a)", "no IK")),
                      LLMUsage(calls=2, details={"trace": []}))  # fmt: skip
    assert PlanStats.from_mapping(stats.to_dict()) == stats
    plugin = tamp.Plan([], "mine", False, "failed", stats={"h_init": 3.0, "expanded": 7})
    assert plugin.stats.search is None and plugin.stats.to_dict() == {"h_init": 3.0, "expanded": 7}


def test_statuses_are_an_enum_that_reads_as_text():
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    problem = tamp.load_problem(BLOCKS / "problems" / "stack3.pddl", domain)
    plan = tamp.plan(problem, "bfs")
    assert plan.status is tamp.PlanStatus.SOLVED and plan.status == "solved"
    assert tamp.plan(problem, "bfs", node_limit=1).status is tamp.PlanStatus.NODE_LIMIT
    assert json.loads(json.dumps(plan.to_dict()))["status"] == "solved"
    assert tamp.Plan([], "mine", False, "exhausted").status is tamp.PlanStatus.EXHAUSTED
    assert tamp.Plan([], "mine", False, "gave-up").status == "gave-up"  # a plugin's own status stays text
