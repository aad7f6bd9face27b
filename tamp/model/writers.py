"""The registry of text writers for model objects: ``Domain.to_pddl`` and ``Problem.to_pddl``
call the writer registered here, so the model does not import the language layer above it.

``tamp.lang.writer`` registers ``domain`` and ``problem`` when imported; they are declared
lazily below so the first ``to_pddl()`` loads it.
"""

from __future__ import annotations

from typing import Any, Callable

from tamp.registry import Registry

WRITERS: Registry[Callable[[Any], str]] = Registry("PDDL writer")
WRITERS.register_lazy("domain", "tamp.lang.writer")
WRITERS.register_lazy("problem", "tamp.lang.writer")
