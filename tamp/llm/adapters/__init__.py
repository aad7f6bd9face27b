"""Which LoRA adapter a run loads, and what it was trained on: the one place that decides.

A ``local`` backend loads, in order: the ``adapter=`` a caller gives (a folder, or ``False``
for none); ``TAMP_LLM_ADAPTER`` (a folder, or ``none``); the domain's own adapter
(``<domain folder>/llm/adapter``, made by ``tamp train-llm``); else the general adapter
shipped in this folder (``general/``, trained across many domains; its ``training.json``
holds the command). A run then asks what it got (:func:`adapter_kind`, :func:`trained_here`,
:func:`trained_on_templates`, :func:`adapter_shows_goals`): that decides the prompts and the
goal scoring.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING

from tamp.errors import TampError

if TYPE_CHECKING:
    from tamp.model import Problem

ADAPTER_ENV = "TAMP_LLM_ADAPTER"
_OFF = ("none", "off", "0", "false")  # what turns the adapter off, in an argument or in the environment


def _off(value) -> bool:
    return str(value).strip().lower() in _OFF


def resolve_adapter(adapter: str | os.PathLike | None = None) -> Path | None:
    """The adapter folder to use: ``adapter``, else ``TAMP_LLM_ADAPTER``; None when either says ``none``."""
    env = os.environ.get(ADAPTER_ENV) or None  # set but empty: unset
    if env is not None and _off(env):
        return None
    value = adapter if adapter is not None else env
    if value is None or not str(value).strip() or _off(value):
        return None
    path = Path(value).expanduser()
    if not (path / "adapter_config.json").is_file() or not (path / "adapter_model.safetensors").is_file():
        raise TampError(f"adapter {path}: not an adapter folder (it needs adapter_config.json and "
                        "adapter_model.safetensors, as tamp train-llm writes them)")  # fmt: skip
    return path


def adapter_sha(path: Path) -> str:
    import hashlib

    return hashlib.sha256((Path(path) / "adapter_model.safetensors").read_bytes()).hexdigest()


def adapter_option(problem: Problem, backend, adapter: str | bool | None) -> dict:
    """``{"adapter": path}`` for a ``local`` backend made here, else nothing."""
    if not isinstance(backend, str) or (backend or os.environ.get("TAMP_LLM_BACKEND") or "local") != "local":
        return {}
    if adapter is False:
        return {"adapter": "none"}
    if adapter is None:
        if os.environ.get(ADAPTER_ENV) and _off(os.environ[ADAPTER_ENV]):
            return {"adapter": "none"}
        if os.environ.get(ADAPTER_ENV):
            return {}  # the backend reads the path from the environment itself
        found = adapter_path(problem)
        return {"adapter": str(found)} if found is not None else {}
    return {"adapter": str(adapter)}


# The adapter shipped with the package, trained across many domains with sampled goals and
# renamed copies (its training.json holds the command): used for any domain without its own.
GENERAL_ADAPTER = Path(__file__).resolve().parent / "general"


def own_adapter(problem: Problem) -> Path | None:
    """The domain's trained LoRA adapter (``<domain folder>/llm/adapter``, made by ``tamp train-llm``), if any."""
    file = getattr(problem.domain, "file", None)
    if not file:
        return None
    path = Path(file).resolve().parent / "llm" / "adapter"
    return path if (path / "adapter_config.json").is_file() else None


def general_adapter() -> Path | None:
    return GENERAL_ADAPTER if (GENERAL_ADAPTER / "adapter_config.json").is_file() else None


def adapter_path(problem: Problem) -> Path | None:
    """The adapter a local model uses for ``problem`` by default: the domain's own, else the general one."""
    return own_adapter(problem) or general_adapter()


def adapter_kind(problem: Problem, adapter: str | None) -> str:
    """``domain``, ``general`` or ``given`` (a path chosen by the caller), or ``none``."""
    if not adapter:
        return "none"
    here = Path(adapter).resolve() if Path(adapter).is_dir() else None
    if here is not None and here == (own_adapter(problem) or Path("/nonexistent")).resolve():
        return "domain"
    if here is not None and here == GENERAL_ADAPTER.resolve():
        return "general"
    return "given"


def trained_here(problem: Problem, adapter: str | None) -> bool:
    """Whether ``adapter`` (a model's attribute, live or replayed) is the domain's own: its
    ``llm/adapter``, or one whose ``training.json`` names this domain's folder as its only
    domain (``tamp train-llm DOMAIN --out ELSEWHERE``)."""
    own, folder = own_adapter(problem), adapter_folder(problem, adapter) if adapter else None
    if folder is None:
        return False
    if own is not None and Path(folder).resolve() == own.resolve():
        return True
    file = getattr(problem.domain, "file", None)
    return bool(file) and trained_on(Path(folder)) == [Path(file).resolve().parent.name]


def training_data(folder: Path | str | None) -> dict:
    """The ``data`` section of an adapter's ``training.json`` (what it was trained on), or {}
    when there is no readable one."""
    if not folder:
        return {}
    try:
        data = json.loads((Path(folder) / "training.json").read_text())
    except (OSError, ValueError):
        return {}
    data = data.get("data") if isinstance(data, dict) else None
    return data if isinstance(data, dict) else {}


def trained_on(folder: Path) -> list[str]:
    """The names of the domain folders an adapter was trained on (its ``training.json``), or []."""
    domains = training_data(folder).get("domains")
    return [Path(d).name for d in domains] if isinstance(domains, list) else []


def trained_on_templates(folder: Path | str | None) -> bool:
    """Whether an adapter was trained on a domain's hand-written instruction templates
    (``llm/instructions.json``, its ``training.json``'s ``data.templates``) rather than on
    sampled goals with generic phrasings, as ``tamp train-llm`` makes without them."""
    templates = training_data(folder).get("templates")
    return isinstance(templates, str) and templates.endswith("instructions.json")


def adapter_folder(problem: Problem, adapter: str | None) -> Path | None:
    """The folder of a model's ``adapter``: the attribute itself when it is one, else (a
    replayed model names its adapter ``<folder>:<sha256 prefix>``) the domain's own adapter
    when its weights have that hash."""
    if not adapter:
        return None
    if Path(adapter).is_dir():
        return Path(adapter)
    own = adapter_path(problem)
    if own is None or ":" not in adapter:
        return None
    return own if adapter_sha(own).startswith(adapter.rpartition(":")[2]) else None


def adapter_shows_goals(adapter: str | Path | None) -> bool:
    """Whether the adapter was also trained on next-skill prompts that show a goal set
    (``training.json``'s ``data.goal_shown`` > 0, see :mod:`tamp.llm.train.data`)."""
    shown = training_data(adapter).get("goal_shown", 0)
    return isinstance(shown, (int, float)) and shown > 0
