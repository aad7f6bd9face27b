"""LoRA fine-tuning of the embedded model on prompt/target pairs, with the loss on the target only.

The base model is loaded as :mod:`tamp.llm.backends.local` loads it (float32 weights); the LoRA
matrices (rank ``r`` on the attention projections) are the only trained parameters. Steps
run under bfloat16 autocast where the CPU computes bfloat16 natively. The learning rate
warms up, then decays linearly with progress, which is the larger of the step fraction and
the time fraction (``max_minutes``), so a time-capped run still ends at a small rate.

Target tokens follow the scoring boundary of ``LocalModel.score``: ``prompt + target`` is
tokenised as one text and a token belongs to the target when it holds any of its characters.
"""

from __future__ import annotations

import dataclasses
import json
import math
import random
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

from tamp.errors import TampError
from tamp.llm.train.data import Example
from tamp.progress import tick

TARGET_MODULES = ("q_proj", "k_proj", "v_proj", "o_proj")


@dataclass
class TrainConfig:
    steps: int = 200
    batch: int = 8
    lr: float = 1e-3
    warmup: int = 10
    rank: int = 8
    alpha: int = 16
    dropout: float = 0.05
    seed: int = 0
    max_minutes: float | None = None
    max_tokens: int = 640  # longer examples are dropped (none are near this)
    threads: int = 2
    dtype: str = "auto"  # autocast: auto | bfloat16 | float32
    bucket: bool = False  # batches of similar lengths (less padding: see _next_batch)


@dataclass
class TrainResult:
    steps: int
    seconds: float
    tokens: int
    target_tokens: int
    losses: list[float] = field(default_factory=list)  # mean loss per logged window
    capped: bool = False
    autocast: str = "float32"
    dropped_long: int = 0


def encode(tokenizer, example: Example, max_tokens: int) -> tuple[list[int], list[int]] | None:
    """(input ids, labels with -100 outside the target) or None when too long."""
    text = example.prompt + example.target
    enc = tokenizer(text, add_special_tokens=False, return_offsets_mapping=True)
    ids = list(enc["input_ids"])
    if len(ids) > max_tokens:
        return None
    cut = len(example.prompt)
    labels = [i if end > cut else -100 for i, (_, end) in zip(ids, enc["offset_mapping"])]
    return ids, labels


def base_model(folder: Path):
    """(tokenizer, model): a private float32 copy of the converted base model (peft edits the
    model it wraps, so the copy :mod:`tamp.llm.backends.local` shares within the process is not used)."""
    from tamp.llm.backends.local import import_transformers

    torch, transformers = import_transformers()
    tokenizer = transformers.AutoTokenizer.from_pretrained(str(folder))
    model = transformers.AutoModelForCausalLM.from_pretrained(str(folder), dtype=torch.float32)
    return tokenizer, model


def lora_model(model, config: TrainConfig, init: str | Path | None = None):
    """``model`` wrapped with fresh LoRA matrices, or with those of the adapter ``init``
    (continued training; its rank must be ``config.rank``)."""
    from peft import LoraConfig, PeftModel, get_peft_model

    if init is None:
        lora = LoraConfig(r=config.rank, lora_alpha=config.alpha, lora_dropout=config.dropout,
                          target_modules=list(TARGET_MODULES), bias="none", task_type="CAUSAL_LM")  # fmt: skip
        return get_peft_model(model, lora)
    from tamp.llm.adapters import resolve_adapter

    folder = resolve_adapter(str(init))  # a folder that is not an adapter is a clear error
    if folder is None:
        raise TampError(f"--init {init}: no adapter to start from")
    saved = json.loads((folder / "adapter_config.json").read_text())
    if saved.get("r") != config.rank:
        raise TampError(f"--init {folder}: its LoRA rank is {saved.get('r')}, not --rank {config.rank}")
    try:
        return PeftModel.from_pretrained(model, str(folder), is_trainable=True)
    except (ValueError, RuntimeError, KeyError) as exc:  # tensors of another base model
        raise TampError(f"--init {folder}: does not fit the base model ({exc})") from None


def return_freed_memory() -> bool:
    """Make glibc's malloc hand freed tensor memory back to the system (``mallopt``).

    Each step allocates and frees activations and logits of another size (the batch width
    varies). glibc keeps freed blocks below its dynamic mmap threshold in the heap, and the
    heap only grows: a training run went from 4 to 13 GB resident over 40 minutes, and two at
    once ran out of memory. With a fixed 64 KiB mmap threshold and no trim threshold, 20
    steps of the blocks run peaked at 4.7 GB instead of 7.6 GB, with identical losses
    (measured 2026-12-15; the same as ``MALLOC_MMAP_THRESHOLD_=65536 MALLOC_TRIM_THRESHOLD_=0``).
    False where there is no glibc (nothing changes there)."""
    import ctypes
    import ctypes.util

    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3  # malloc.h
    return bool(mallopt(M_MMAP_THRESHOLD, 64 * 1024)) and bool(mallopt(M_TRIM_THRESHOLD, 0))


BUCKET_POOL = 16  # batches drawn at once and cut by length when bucketing


def _next_batch(encoded: list, order: list[int], config: TrainConfig, rng: random.Random) -> tuple[list, list[int]]:
    """The next batch of shuffled epochs, and the indices still to come. With ``bucket``, the
    next ``BUCKET_POOL`` batches' examples are sorted by length and cut into batches in a
    shuffled order: data whose lengths vary (sampled data across domains: 60 to 600 tokens)
    pads each batch to far fewer tokens, for the same examples in each pool."""
    if not order:
        order = list(range(len(encoded)))
        rng.shuffle(order)
        if config.bucket:
            pools = [order[i : i + config.batch * BUCKET_POOL] for i in range(0, len(order), config.batch * BUCKET_POOL)]
            order = []
            for pool in pools:
                pool.sort(key=lambda i: len(encoded[i][0]))
                cuts = [pool[i : i + config.batch] for i in range(0, len(pool), config.batch)]
                rng.shuffle(cuts)
                order += [i for cut in cuts for i in cut]
            order.reverse()  # popped from the end
    batch = []
    while len(batch) < config.batch:
        if not order:
            break
        batch.append(encoded[order.pop()])
    if len(batch) < config.batch:  # an epoch's last, short batch: filled from the next epoch
        more, order = _next_batch(encoded, [], dataclasses.replace(config, batch=config.batch - len(batch)), rng)
        batch += more
    return batch, order


def train(model, tokenizer, examples: list[Example], config: TrainConfig, log=sys.stderr,
          init: str | Path | None = None) -> tuple[object, TrainResult]:  # fmt: skip
    """Train LoRA on ``examples`` (from the adapter ``init`` when given); returns (the peft model, the result)."""
    import torch

    from tamp.llm.backends.local import resolve_dtype

    if not examples:
        raise TampError("no training examples")
    torch.manual_seed(config.seed)
    torch.set_num_threads(config.threads)
    return_freed_memory()
    rng = random.Random(config.seed)
    encoded, dropped = [], 0
    for e in examples:
        pair = encode(tokenizer, e, config.max_tokens)
        if pair is None or all(l == -100 for l in pair[1]):
            dropped += 1
        else:
            encoded.append(pair)
    if not encoded:
        raise TampError("every training example is longer than the token limit")
    with warnings.catch_warnings():  # peft's and transformers' deprecation notices are not the user's concern
        warnings.simplefilter("ignore")
        peft_model = lora_model(model, config, init)
    peft_model.train()
    params = [p for p in peft_model.parameters() if p.requires_grad]
    optim = torch.optim.AdamW(params, lr=config.lr, weight_decay=0.0)
    autocast = resolve_dtype(config.dtype)
    pad = tokenizer.pad_token_id if tokenizer.pad_token_id is not None else 0
    started = time.perf_counter()
    budget = config.max_minutes * 60 if config.max_minutes else None
    order: list[int] = []
    result = TrainResult(0, 0.0, 0, 0, autocast=autocast, dropped_long=dropped)
    window: list[float] = []
    for step in range(config.steps):
        elapsed = time.perf_counter() - started
        progress = max(step / config.steps, elapsed / budget if budget else 0.0)
        if progress >= 1.0:
            result.capped = True
            break
        batch, order = _next_batch(encoded, order, config, rng)
        width = max(len(ids) for ids, _ in batch)
        ids = torch.full((len(batch), width), pad, dtype=torch.long)
        labels = torch.full((len(batch), width), -100, dtype=torch.long)
        mask = torch.zeros((len(batch), width), dtype=torch.long)
        for row, (i, l) in enumerate(batch):
            ids[row, : len(i)] = torch.tensor(i)
            labels[row, : len(l)] = torch.tensor(l)
            mask[row, : len(i)] = 1
        lr = config.lr * min(1.0, (step + 1) / max(config.warmup, 1)) * max(0.0, 1.0 - progress)
        for group in optim.param_groups:
            group["lr"] = lr
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=autocast == "bfloat16"):
            out = peft_model(input_ids=ids, attention_mask=mask, labels=labels)
        loss = out.loss
        value = float(loss.detach())
        if not math.isfinite(value):
            raise TampError(f"training diverged at step {step + 1} (loss {value})")
        optim.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(params, 1.0)
        optim.step()
        result.steps = step + 1
        result.tokens += int(mask.sum())
        result.target_tokens += int((labels != -100).sum())
        window.append(value)
        tick(f"loss {value:.3f}")
        if log is not None and (result.steps % 10 == 0 or result.steps == 1):
            mean = sum(window) / len(window)
            result.losses.append(round(mean, 4))
            window = []
            print(f"train: step {result.steps}/{config.steps} loss {mean:.4f} lr {lr:.2e} "
                  f"{time.perf_counter() - started:.0f} s", file=log, flush=True)  # fmt: skip
    if window:
        result.losses.append(round(sum(window) / len(window), 4))
    result.seconds = round(time.perf_counter() - started, 1)
    peft_model.eval()
    return peft_model, result


def save_adapter(peft_model, out: str | Path, base_model_id: str) -> Path:
    """peft's ``save_pretrained`` into ``out``, with the base recorded as ``base_model_id``
    (a name, not this machine's cache path, so the adapter is portable)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    for config in peft_model.peft_config.values():
        config.base_model_name_or_path = base_model_id
    with warnings.catch_warnings():  # "no config file in <name>": the name is not a hub id, by design
        warnings.simplefilter("ignore")
        peft_model.save_pretrained(str(out))
    config_file = out / "adapter_config.json"
    data = json.loads(config_file.read_text())
    data["base_model_name_or_path"] = base_model_id
    config_file.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    readme = out / "README.md"
    if readme.exists():  # peft's model-card boilerplate says nothing about this adapter
        readme.unlink()
    return out


__all__ = ["TARGET_MODULES", "TrainConfig", "TrainResult", "base_model", "encode", "lora_model", "save_adapter", "train"]
