"""Name -> plugin registries (planners, skills, predicate classifiers, LLM backends)."""

from __future__ import annotations

from typing import Callable, Generic, Iterator, TypeVar

from tamp.errors import TampError

T = TypeVar("T")


class Registry(Generic[T]):
    """A plugin registry: ``@registry.register("name")`` adds, ``registry.get("name")`` finds."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._items: dict[str, T] = {}

    def register(self, name: str) -> Callable[[T], T]:
        def decorator(item: T) -> T:
            key = name.lower()
            if key in self._items and self._items[key] is not item:
                raise ValueError(f"{self.kind} {name!r} is already registered")
            self._items[key] = item
            return item

        return decorator

    def get(self, name: str) -> T:
        try:
            return self._items[name.lower()]
        except KeyError:
            known = ", ".join(sorted(self._items)) or "none"
            raise TampError(f"unknown {self.kind} {name!r} (known: {known})") from None

    def __contains__(self, name: str) -> bool:
        return name.lower() in self._items

    def __iter__(self) -> Iterator[str]:
        return iter(sorted(self._items))

    def names(self) -> list[str]:
        return sorted(self._items)
