"""Grounding: from a lifted problem to a task of facts, bitset states and operator masks."""

from tamp.grounding.ground import ground, static_predicates
from tamp.grounding.task import Conjunction, CondEffect, GroundOp, GroundTask, atom_str, bits, mask

__all__ = ["CondEffect", "Conjunction", "GroundOp", "GroundTask", "atom_str", "bits", "ground", "mask", "static_predicates"]
