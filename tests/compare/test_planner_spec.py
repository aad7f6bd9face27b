"""Planner specs with options (``name:key=value``) in compare runs."""

from __future__ import annotations

from pathlib import Path

import pytest

import tamp
from tamp.compare.runner import Job, planner_spec, run_job

BLOCKS = Path(__file__).resolve().parents[2] / "domains" / "blocks"


def test_planner_spec_reads_literals_and_strings():
    assert planner_spec("bfs") == ("bfs", {})
    assert planner_spec("text2motion:normalize=pmi:top_k=4:beam=2") == ("text2motion", {"normalize": "pmi", "top_k": 4, "beam": 2})
    with pytest.raises(tamp.TampError, match="expected name:key=value"):
        planner_spec("saycan:normalize")


def test_a_run_passes_the_options_and_names_the_planner_as_written():
    problem = str(BLOCKS / "problems" / "stack3.pddl")
    row = run_job(Job(problem, str(BLOCKS / "domain.pddl"), "gbfs:heuristic='hadd'", 0, 30.0))
    assert row["planner"] == "gbfs:heuristic='hadd'" and row["success"] and not row["error"]
    bad = run_job(Job(problem, str(BLOCKS / "domain.pddl"), "gbfs:heuristic='nope'", 0, 30.0))
    assert not bad["success"] and bad["verdict"] == "error" and "nope" in bad["error"]
