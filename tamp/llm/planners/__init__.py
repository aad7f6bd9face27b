"""LLM planners over the same ``tamp.plan`` call: SayCan, Text2Motion, hierarchical and LLM+P.

Importing this package registers the planners ``saycan``, ``text2motion``,
``hierarchical`` and ``llmp``. They take ``backend="local"`` (a name for ``tamp.llm.backends.factory.make_backend``)
or a :class:`tamp.llm.LanguageModel` instance, ``seed``, ``time_limit``, ``max_steps`` and,
where they apply, ``top_k`` and ``beam``. Few-shot examples are read from
``<domain folder>/llm/fewshot.json`` (or ``examples=PATH``).
"""

from tamp.llm.planners.hierarchical import hierarchical
from tamp.llm.planners.llmp import llmp
from tamp.llm.planners.parsing import DONE, Parsed, Rejection, Vocabulary, split_items, split_sets
from tamp.llm.planners.saycan import saycan
from tamp.llm.planners.text2motion import text2motion

__all__ = ["DONE", "Parsed", "Rejection", "Vocabulary", "hierarchical", "llmp", "saycan", "split_items", "split_sets", "text2motion"]
