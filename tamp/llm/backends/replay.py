"""The ``replay`` backend: record a backend's answers into a JSON file, replay them later.

``ReplayModel(inner, path, mode="record")`` calls ``inner`` and stores every answer;
``ReplayModel(None, path, mode="replay")`` answers only from the file and raises
:class:`TampError` naming the request on a miss. An entry's key is the sha256 of the
canonical JSON (sorted keys, no spaces) of the whole request: backend name, model, method
(``score`` / ``generate``), prompt and the options or generation parameters. The file is
rewritten atomically (a temporary file in the same folder, then ``os.replace``) after each
new answer.

In replay mode the backend and model of the key are ``backend=`` / ``model=`` when given,
else the inner model's, else the single (backend, model) pair recorded in the file.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import tempfile
import threading
from pathlib import Path

from tamp.errors import TampError
from tamp.llm.backends.base import Generation, LanguageModel, OptionScore, ScoreResult, register_backend

FORMAT = "tamp-llm-replay/1"


def request_key(request: dict) -> str:
    canonical = json.dumps(request, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()


def _model_of(inner: LanguageModel) -> str:
    return str(getattr(inner, "model_id", None) or getattr(inner, "model", None) or "")


@register_backend("replay")
class ReplayModel(LanguageModel):
    name = "replay"

    def __init__(self, inner: LanguageModel | str | None = None, path: str | os.PathLike | None = None,
                 mode: str = "record", *, backend: str | None = None, model: str | None = None,
                 **inner_options) -> None:  # fmt: skip
        super().__init__()
        if mode not in ("record", "replay"):
            raise TampError(f"replay mode must be 'record' or 'replay', not {mode!r}")
        path = path or os.environ.get("TAMP_LLM_REPLAY")
        if not path:
            raise TampError("the replay backend needs a path (path= or TAMP_LLM_REPLAY)")
        if isinstance(inner, str):
            from tamp.llm.backends.factory import make_backend

            inner = make_backend(inner, **inner_options)
        if mode == "record" and inner is None:
            raise TampError("replay mode 'record' needs an inner backend to call")
        self.inner = inner
        self.path = Path(path)
        self.mode = mode
        self._lock = threading.Lock()
        self.entries: dict[str, dict] = self._read()
        self.backend_name = backend or (inner.name if inner is not None else None)
        self.model_id = model or (_model_of(inner) if inner is not None else None)
        if self.backend_name is None or self.model_id is None:
            pairs = {(e["request"]["backend"], e["request"]["model"]) for e in self.entries.values()}
            if len(pairs) == 1:
                only = next(iter(pairs))
                self.backend_name = self.backend_name or only[0]
                self.model_id = self.model_id if self.model_id is not None else only[1]
            elif mode == "replay":
                raise TampError(f"{self.path}: holds answers of {len(pairs)} backends/models; "
                                "pass backend= and model= to choose")  # fmt: skip
        # the inner model's LoRA adapter; when replaying, the one its model id names
        # (``...+adapter:<folder>:<sha>``), so planners prompt as they did when recording
        recorded = (self.model_id or "").partition("+adapter:")[2]
        self.adapter = getattr(inner, "adapter", None) if inner is not None else (recorded or None)
        self.stats.extra.update(hits=0, misses=0, recorded=0)

    def _read(self) -> dict[str, dict]:
        if not self.path.exists():
            if self.mode == "replay":
                raise TampError(f"replay file {self.path} does not exist (record it first with mode='record')")
            return {}
        try:
            data = json.loads(self.path.read_text(encoding="utf-8"))
        except ValueError as exc:
            raise TampError(f"replay file {self.path} is not valid JSON: {exc}") from None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise TampError(f"replay file {self.path} is not a {FORMAT} file")
        return dict(data.get("entries") or {})

    def _write(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        payload = json.dumps({"format": FORMAT, "entries": self.entries}, indent=1, sort_keys=True, ensure_ascii=False)
        fd, tmp = tempfile.mkstemp(prefix=self.path.name + ".", suffix=".tmp", dir=self.path.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as handle:
                handle.write(payload)
                handle.flush()
                os.fsync(handle.fileno())
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise

    def _request(self, method: str, prompt: str, **params) -> dict:
        return {"backend": self.backend_name, "model": self.model_id, "method": method, "prompt": prompt, **params}

    def _answer(self, request: dict, call) -> dict:
        key = request_key(request)
        with self._lock:
            if self.mode == "replay":
                entry = self.entries.get(key)
                if entry is None:
                    self.stats.extra["misses"] += 1
                    shown = {k: (v[:80] + "..." if isinstance(v, str) and len(v) > 80 else v)
                             for k, v in request.items()}  # fmt: skip
                    raise TampError(f"replay miss in {self.path}: no recorded answer for {json.dumps(shown)} "
                                    f"(key {key[:12]}); record it with mode='record'")  # fmt: skip
                self.stats.extra["hits"] += 1
                return entry["response"]
        response = call()
        with self._lock:
            self.entries[key] = {"request": request, "response": response}
            self.stats.extra["recorded"] += 1
            self._write()
        return response

    def score(self, prompt: str, options: list[str]) -> ScoreResult:
        request = self._request("score", prompt, options=list(options))
        data = self._answer(request, lambda: dataclasses.asdict(self.inner.score(prompt, list(options))))
        result = ScoreResult(**{**data, "scores": [OptionScore(**s) for s in data["scores"]]})
        self.stats.calls += 1
        self.stats.prompt_tokens += result.prompt_tokens
        return result

    def generate(self, prompt: str, *, max_tokens: int = 128, stop: list[str] | None = None, temperature: float = 0.0,
                 seed: int | None = None) -> Generation:  # fmt: skip
        request = self._request("generate", prompt, max_tokens=int(max_tokens), stop=list(stop or []),
                                temperature=float(temperature), seed=seed)  # fmt: skip
        data = self._answer(request, lambda: dataclasses.asdict(self.inner.generate(
            prompt, max_tokens=max_tokens, stop=stop, temperature=temperature, seed=seed)))  # fmt: skip
        result = Generation(**data)
        self.stats.calls += 1
        self.stats.prompt_tokens += result.prompt_tokens
        self.stats.completion_tokens += result.completion_tokens
        return result

    def __getattr__(self, name: str):
        # chat_prompt and the like come from the inner backend when there is one.
        inner = self.__dict__.get("inner")
        if inner is not None and name in ("chat_prompt", "chat_messages_prompt", "count_tokens"):
            return getattr(inner, name)
        raise AttributeError(name)


__all__ = ["ReplayModel", "request_key"]
