"""Name -> plugin registries (planners, skills, predicate classifiers, LLM backends).

A plug-in comes either from an installed package's entry points (``tamp.planners``,
``tamp.skills``, ``tamp.predicates``, ...: its module registers the name when imported), or,
without packaging, from ``TAMP_PLUGINS``: comma-separated ``.py`` files or importable modules,
imported before a registry first misses a name (``TAMP_PLUGINS=./my_skills.py tamp plan ...``).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Generic, Iterator, TypeVar

from tamp.errors import TampError, did_you_mean

T = TypeVar("T")
PLUGINS_ENV = "TAMP_PLUGINS"
_imported: set[str] = set()  # the TAMP_PLUGINS entries already imported


def load_plugins() -> None:
    """Imports each entry of ``TAMP_PLUGINS`` once (a ``.py`` file, or a module name on the
    path): their ``register`` decorators add their names. A bad entry is one line naming it."""
    for entry in (e.strip() for e in os.environ.get(PLUGINS_ENV, "").split(",")):
        if not entry or entry in _imported:
            continue
        _imported.add(entry)
        try:
            if entry.endswith(".py"):
                path = Path(entry).expanduser().resolve()
                known = sys.modules.get(path.stem)
                if known is not None and Path(getattr(known, "__file__", None) or "/").resolve() == path:
                    continue  # imported already (``import my_skills`` in the user's script)
                spec = importlib.util.spec_from_file_location(path.stem, path)
                module = importlib.util.module_from_spec(spec)
                sys.modules[path.stem] = module
                spec.loader.exec_module(module)
            else:
                importlib.import_module(entry)
        except Exception as exc:  # a user's file: any error is bad input, named, not a traceback
            raise TampError(f"{PLUGINS_ENV}: cannot import {entry}: {type(exc).__name__}: {exc}") from None


class Registry(Generic[T]):
    """A plugin registry: ``@registry.register("name")`` adds, ``registry.get("name")`` finds."""

    def __init__(self, kind: str, entry_points: str | None = None) -> None:
        """``entry_points``: an entry-point group (``tamp.planners``) whose names are known
        without importing anything, each registered by importing its module on first use.
        A plugin package declares its names there (``setup.cfg``), so the engine names none."""
        self.kind = kind
        self._items: dict[str, T] = {}
        self._lazy: dict[str, str] = {}  # name -> module whose import registers it
        self._group = entry_points  # read on the first miss or listing, not at import: metadata scans cost ~40 ms

    def _discover(self) -> None:
        load_plugins()
        if self._group is None:
            return
        group, self._group = self._group, None
        from importlib.metadata import distributions

        # Every distribution on the path, not entry_points()'s first per name: a stale
        # tamp.egg-info in a source checkout would otherwise hide the installed metadata.
        for dist in distributions():
            for ep in dist.entry_points:
                if ep.group == group and ep.name.lower() not in self._items:
                    self.register_lazy(ep.name, ep.module)

    def register_lazy(self, name: str, module: str) -> None:
        """Know ``name`` now, register it by importing ``module`` on first :meth:`get`
        (so listing names in ``--help`` does not load a heavy stack such as torch)."""
        self._lazy[name.lower()] = module

    def register(self, name: str) -> Callable[[T], T]:
        def decorator(item: T) -> T:
            key = name.lower()
            if key in self._items and self._items[key] is not item:
                raise ValueError(f"{self.kind} {name!r} is already registered")
            self._items[key] = item
            return item

        return decorator

    @contextmanager
    def overridden(self, items: dict[str, T]) -> Iterator[None]:
        """Within the block, ``name`` finds ``items[name]`` (registered or not); the previous
        entries are back afterwards (e.g. learned execution policies in place of the
        hand-written ones for one run)."""
        keys = {name.lower(): item for name, item in items.items()}
        saved = {key: self._items.get(key) for key in keys}
        self._items.update(keys)
        try:
            yield
        finally:
            for key, item in saved.items():
                if item is None:
                    self._items.pop(key, None)
                else:
                    self._items[key] = item

    def get(self, name: str) -> T:
        key = name.lower()
        if key not in self._items:
            self._discover()
        if key not in self._items and key in self._lazy:
            try:
                importlib.import_module(self._lazy[key])
            except ImportError as exc:  # a missing optional stack is bad set-up, not a crash
                raise TampError(f"{self.kind} {name!r} is unavailable: cannot import {self._lazy[key]} ({exc})") from None
            if key not in self._items:  # the module does not register it after all: forget the name
                del self._lazy[key]
        try:
            return self._items[key]
        except KeyError:
            raise self.unknown(name) from None

    def unknown(self, name: str) -> TampError:
        """The error for a name that is not registered, listing the names and close ones."""
        known = ", ".join(self.names()) or "none"
        return TampError(f"unknown {self.kind} {name!r}{did_you_mean(name.lower(), self.names())}; {self.kind}s: {known}")

    def __contains__(self, name: str) -> bool:
        if name.lower() not in self._items:
            self._discover()
        return name.lower() in self._items or name.lower() in self._lazy

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def names(self) -> list[str]:
        """Registered and lazily registered names, sorted."""
        self._discover()
        return sorted({*self._items, *self._lazy})
