"""The general adapter: committed and small, used for any domain without its own, and never
trained on the benchmark's domains, problems or instructions (benchmarks/llm_new_domains.py)."""

from __future__ import annotations

import json
from pathlib import Path

import tamp
from tamp.llm.adapters import GENERAL_ADAPTER, adapter_kind, adapter_path, own_adapter
from tamp.llm.train.leakage import find_leaks, protected_instructions

ROOT = Path(__file__).resolve().parents[3]
BENCHMARK = [ROOT / "benchmarks" / name for name in ("new_domains", "heldout_domains", "heldout2_domains", "heldout3_domains",
                                                   "heldout4_domains", "heldout5_domains", "heldout6_domains",
                                                   "heldout7_domains", "heldout8_domains",
                                                   "heldout9_domains")]  # dev, held-out
COURIER = Path(__file__).parent / "data" / "courier"


def manifest() -> dict:
    return json.loads((GENERAL_ADAPTER / "training.json").read_text())


def benchmark_domains() -> list[Path]:
    found = sorted(p.parent for folder in BENCHMARK for p in folder.glob("*/domain.pddl"))
    assert len(found) >= 33
    return found


def test_general_adapter_is_committed_small_and_records_its_command():
    files = {p.name: p.stat().st_size for p in GENERAL_ADAPTER.iterdir()}
    assert {"adapter_config.json", "adapter_model.safetensors", "training.json"} <= set(files)
    assert sum(files.values()) <= 10 * 1024 * 1024
    record = manifest()
    assert record["command"].startswith("tamp train-llm ") and "--renamed" in record["command"]
    assert record["data"]["train_examples"] > 1000


def test_a_domain_without_its_own_adapter_gets_the_general_one():
    domain = tamp.load_domain(COURIER / "domain.pddl")
    problem = tamp.load_problem(COURIER / "problems" / "two-rooms.pddl", domain)
    assert own_adapter(problem) is None and adapter_path(problem) == GENERAL_ADAPTER
    assert adapter_kind(problem, str(GENERAL_ADAPTER)) == "general" and adapter_kind(problem, None) == "none"
    blocks = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    stack = tamp.load_problem(ROOT / "domains" / "blocks" / "problems" / "stack3.pddl", blocks)
    assert adapter_kind(stack, str(adapter_path(stack))) == "domain"


def test_no_benchmark_domain_or_problem_in_the_training_data():
    trained_on = [ROOT / d for d in manifest()["data"]["domains"]]
    assert trained_on
    texts = {" ".join(p.read_text().split()) for d in trained_on for p in [d / "domain.pddl", *d.glob("problems/*.pddl")]}
    names = set()
    for d in trained_on:
        domain = tamp.load_domain(d / "domain.pddl")
        names.add(domain.name)
        names |= {frozenset(domain.predicates)}
    for bench in benchmark_domains():
        assert not any(bench.resolve() == d.resolve() or bench.resolve() in d.resolve().parents for d in trained_on)
        domain = tamp.load_domain(bench / "domain.pddl")
        assert domain.name not in names and frozenset(domain.predicates) not in names
        for path in [bench / "domain.pddl", *bench.glob("problems/*.pddl")]:
            assert " ".join(path.read_text().split()) not in texts, path


def test_no_benchmark_instruction_in_the_training_data():
    trained = manifest()["data"]["train_instructions"]
    protected, objects = [], set()
    for bench in benchmark_domains():
        protected += protected_instructions(bench)
        domain = tamp.load_domain(bench / "domain.pddl")
        for path in bench.glob("problems/*.pddl"):
            objects |= {o.lower() for o in tamp.load_problem(path, domain).all_objects()}
    assert len(protected) >= 9 * 8
    assert not set(trained) & set(protected)
    assert find_leaks(trained, protected, objects) == []
