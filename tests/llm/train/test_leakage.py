"""No leakage: no training instruction (exactly or nearly) repeats a task's or the benchmark's instruction.

Training instructions come only from the template files, so every instruction training can
produce is enumerated here: each phrasing with every role binding in every scene template.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

import tamp
from tamp.llm.train.data import object_names, scene_templates
from tamp.llm.train.leakage import find_leaks, normalise, protected_instructions
from tamp.llm.train.templates import _FIELD, bindings, load_templates

ROOT = Path(__file__).resolve().parents[3]
DOMAINS = ["tableenv", "blocks"]


def every_instruction(domain_dir: Path) -> set[str]:
    t = load_templates(domain_dir)
    domain = tamp.load_domain(domain_dir / "domain.pddl")
    out = set()
    for path in scene_templates(domain_dir):
        problem = tamp.load_problem(path, domain, seed=1000)
        for family in t.families:
            if not family.fits_scene(path.stem):
                continue
            for binding in itertools.islice(bindings(family, problem, t.classes), 30):
                objs = {k: v for k, v in binding.items() if isinstance(v, str)}
                for phrasing in family.phrasings + family.heldout:
                    out.add(_FIELD.sub(lambda m: objs[m.group(1)], phrasing))
    return out


def test_protected_instructions_include_the_tasks_and_any_eval_suite():
    table = protected_instructions(ROOT / "domains" / "tableenv")
    assert "Put two boxes of primary colours on the rack." in table
    assert len(table) >= 6
    for name in DOMAINS:
        suite = ROOT / "domains" / name / "eval" / "instructions.tsv"
        if suite.exists():
            assert len(protected_instructions(ROOT / "domains" / name)) > len(list((ROOT / "domains" / name).glob("problems/*.pddl")))


@pytest.mark.parametrize("name", DOMAINS)
def test_no_training_instruction_repeats_a_protected_one(name):
    domain_dir = ROOT / "domains" / name
    names = object_names(domain_dir, load_templates(domain_dir))
    texts = every_instruction(domain_dir)
    assert len(texts) > 100
    protected = protected_instructions(domain_dir)
    leaks = find_leaks(texts, protected, names)
    assert not leaks, "\n".join(f"{l.text!r} ~ {l.protected!r} (ratio {l.ratio}, jaccard {l.jaccard})" for l in leaks[:10])


def test_the_check_catches_copies_and_near_copies():
    names = {"red", "green", "blue", "yellow", "cyan"}
    protected = ["Put two boxes of primary colours on the rack.",
                 "Move the yellow and the blue box from the rack to the table."]
    assert normalise("Move the Cyan box!", names) == "move the X box"
    caught = find_leaks(["put two boxes of primary colours on the rack",  # exact after normalising
                         "Put two boxes of primary colors on the rack.",  # spelling variant
                         "Move the red and the green box from the rack to the table.",  # other objects
                         "Move the cyan and the blue box from the rack to the table.",  # the same once masked
                         "Put the {x} box on the rack."], protected, names)  # fmt: skip
    assert [l.text for l in caught] == ["put two boxes of primary colours on the rack",
                                        "Put two boxes of primary colors on the rack.",
                                        "Move the red and the green box from the rack to the table.",
                                        "Move the cyan and the blue box from the rack to the table."]


@pytest.mark.parametrize("name", DOMAINS)
def test_committed_adapter_was_trained_on_no_protected_instruction(name):
    """The instructions the shipped adapter saw (training.json lists them) against today's protected set."""
    import json

    domain_dir = ROOT / "domains" / name
    manifest = domain_dir / "llm" / "adapter" / "training.json"
    if not manifest.exists():
        pytest.skip(f"{name} has no trained adapter")
    data = json.loads(manifest.read_text())["data"]
    assert min(data["train_seeds"]) >= 1000 and min(data["heldout_seeds"]) >= 1000  # benchmark seeds are 0-9
    assert not set(data["train_seeds"]) & set(data["heldout_seeds"])
    texts = data["train_instructions"]
    assert len(texts) >= 20
    names = object_names(domain_dir, load_templates(domain_dir))
    leaks = find_leaks(texts, protected_instructions(domain_dir), names)
    assert not leaks, leaks[:5]
    heldout = {normalise(p, names) for f in load_templates(domain_dir).families for p in f.heldout}
    assert not [t for t in texts if normalise(t, names) in heldout]  # held-out phrasings were never trained on
