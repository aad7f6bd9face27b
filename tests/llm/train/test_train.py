"""LoRA training on tiny data (the code path only), loading the adapter, and adapters that do not match."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tamp.errors import TampError
from tamp.llm.backends.local import MODEL_ID, LocalModel, cached_folder
from tamp.llm.train.data import generate
from tamp.llm.train.evaluate import evaluate
from tamp.llm.train.train import TrainConfig, base_model, encode, save_adapter, train

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """A few blocks instructions (BFS labels) and an adapter trained on them for a few steps."""
    data = generate(ROOT / "domains" / "blocks", 3, 1, seed=7, log=None)
    tokenizer, model = base_model(cached_folder())
    peft_model, result = train(model, tokenizer, data.train, TrainConfig(steps=3, batch=1, lr=5e-3, warmup=1), log=None)
    out = save_adapter(peft_model, tmp_path_factory.mktemp("adapter") / "adapter", MODEL_ID)
    return data, tokenizer, result, out


def test_labels_cover_exactly_the_target(tiny):
    data, tokenizer, _, _ = tiny
    example = next(e for e in data.train if e.kind == "next")
    ids, labels = encode(tokenizer, example, 4096)
    target_ids = [i for i, l in zip(ids, labels) if l != -100]
    text = tokenizer.decode(target_ids)
    assert example.target.strip() in text and len(text) - len(example.target) <= 2
    assert labels[0] == -100 and labels[-1] == ids[-1]


def trained_on_gpt2(adapter: Path, copy: Path) -> tuple[Path, dict]:
    """A copy of ``adapter`` whose config names another base model; (the copy, its own config)."""
    shutil.copytree(adapter, copy)
    config = json.loads((copy / "adapter_config.json").read_text())
    (copy / "adapter_config.json").write_text(json.dumps({**config, "base_model_name_or_path": "gpt2"}))
    return copy, config


def test_a_few_steps_train_and_the_adapter_loads(tiny):
    data, _, result, out = tiny
    assert result.steps == 3 and result.target_tokens > 0 and all(l > 0 for l in result.losses)
    config = json.loads((out / "adapter_config.json").read_text())
    assert config["base_model_name_or_path"] == MODEL_ID and config["r"] == 8
    assert (out / "adapter_model.safetensors").stat().st_size < 5_000_000
    adapted = LocalModel(adapter=out, dtype="float32")
    base = LocalModel(adapter="none", dtype="float32")
    assert adapted.adapter == str(out) and base.adapter is None
    assert "+adapter:adapter:" in adapted.model_id and adapted.model_id != base.model_id
    e = next(e for e in data.heldout if e.kind == "next")
    a, b = adapted.score(e.prompt, e.options), base.score(e.prompt, e.options)
    assert [s.logprob for s in a.scores] != [s.logprob for s in b.scores]  # the merge changed the weights
    one_each = [next(e for e in data.heldout if e.kind == kind) for kind in ("goals", "next")]  # CI's budget
    metrics = evaluate(adapted, one_each)
    assert metrics.goal_n == 1 and metrics.next_n > 0 and 0.0 <= metrics.next_accuracy <= 1.0


def test_the_environment_variable_disables_the_adapter(tiny, monkeypatch):
    _, _, _, out = tiny
    monkeypatch.setenv("TAMP_LLM_ADAPTER", "none")
    assert LocalModel(adapter=out, dtype="float32").adapter is None
    monkeypatch.setenv("TAMP_LLM_ADAPTER", str(out))
    assert LocalModel(dtype="float32").adapter == str(out)


def test_adapters_that_do_not_match_the_model_are_refused(tiny, tmp_path):
    from safetensors.torch import load_file, save_file

    _, _, _, out = tiny
    other, config = trained_on_gpt2(out, tmp_path / "other")
    with pytest.raises(TampError, match=f"adapter {other} does not match model {MODEL_ID}: it was trained on gpt2"):
        LocalModel(adapter=other, dtype="float32")
    (other / "adapter_config.json").write_text(json.dumps({**config, "r": 4}))  # the tensors are rank 8
    with pytest.raises(TampError, match="does not match model .*has shape"):
        LocalModel(adapter=other, dtype="float32")
    tensors = load_file(str(out / "adapter_model.safetensors"))
    name = next(iter(tensors))
    save_file({**tensors, name.replace("layers.0.", "layers.99."): tensors[name].clone()}, str(other / "adapter_model.safetensors"))
    (other / "adapter_config.json").write_text(json.dumps(config))
    with pytest.raises(TampError, match="does not match model .*unknown tensors"):
        LocalModel(adapter=other, dtype="float32")
    with pytest.raises(TampError, match="not an adapter folder"):
        LocalModel(adapter=tmp_path / "missing", dtype="float32")


def test_cli_reports_a_bad_adapter_in_one_line(tiny, tmp_path):
    _, _, _, out = tiny
    bad, _ = trained_on_gpt2(out, tmp_path / "bad")
    env = {**__import__("os").environ, "TAMP_LLM_ADAPTER": str(bad)}
    r = subprocess.run([sys.executable, "-m", "tamp.cli", "plan", "domains/blocks/domain.pddl", "domains/blocks/problems/stack3.pddl",
                        "--planner", "saycan"], capture_output=True, text=True, cwd=ROOT, env=env)  # fmt: skip
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert "does not match model" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_continued_training_starts_from_the_given_adapter(tiny, tmp_path):
    from safetensors.torch import load_file

    from tamp.llm.train.train import lora_model

    data, tokenizer, _, out = tiny
    with pytest.raises(TampError, match="its LoRA rank is 8, not --rank 4"):
        lora_model(None, TrainConfig(rank=4), init=out)
    with pytest.raises(TampError, match="not an adapter folder"):
        lora_model(None, TrainConfig(), init=tmp_path / "missing")
    _, model = base_model(cached_folder())
    # at learning rate 0 the continued adapter is the one it started from, tensor for tensor
    peft_model, result = train(model, tokenizer, data.train, TrainConfig(steps=1, batch=2, lr=0.0), log=None, init=out)
    again = save_adapter(peft_model, tmp_path / "again", MODEL_ID)
    before, after = load_file(str(out / "adapter_model.safetensors")), load_file(str(again / "adapter_model.safetensors"))
    assert result.steps == 1 and before.keys() == after.keys()
    assert all(bool((before[k] == after[k]).all()) for k in before)


def test_planners_show_goal_sets_only_to_adapters_trained_with_them(tmp_path):
    from tamp.llm.adapters import adapter_shows_goals

    assert not adapter_shows_goals(None) and not adapter_shows_goals(tmp_path)  # no training.json
    (tmp_path / "training.json").write_text(json.dumps({"data": {"goal_shown": 0.0}}))
    assert not adapter_shows_goals(tmp_path)
    (tmp_path / "training.json").write_text(json.dumps({"data": {"goal_shown": 0.48}}))
    assert adapter_shows_goals(tmp_path)
    (tmp_path / "training.json").write_text("{broken")
    assert not adapter_shows_goals(tmp_path)


def test_a_replayed_model_finds_the_domain_adapter_by_its_hash():
    import tamp
    from tamp.llm.adapters import adapter_folder, adapter_sha

    table = ROOT / "domains" / "tableenv"
    problem = tamp.load_problem(table / "problems" / "task1-all-on-rack.pddl", tamp.load_domain(table / "domain.pddl"))
    own = table / "llm" / "adapter"
    assert adapter_folder(problem, f"adapter:{adapter_sha(own)[:12]}") == own.resolve()
    assert adapter_folder(problem, "adapter:000000000000") is None  # another adapter's hash
    assert adapter_folder(problem, str(own)) == own and adapter_folder(problem, None) is None


def test_training_returns_freed_memory_where_glibc_runs_it():
    """glibc's mallopt accepts the thresholds (a training run otherwise grew to 13 GB)."""
    import platform

    from tamp.llm.train.train import return_freed_memory

    assert return_freed_memory() is (platform.libc_ver()[0] == "glibc")
