"""Language-model backends by name (:data:`tamp.llm.backends.base.BACKENDS`): the embedded
local model (SmolLM2, Gemma), OpenAI-compatible servers, a replay cache, and what their
scores depend on (``platform``)."""
