"""Symbolic search: breadth-first, greedy best-first, A*, heuristics and plan enumeration."""

from tamp.search.best_first import astar, best_first, gbfs
from tamp.search.bfs import bfs
from tamp.search.enumerate import enumerate_plans
from tamp.search.heuristics import HEURISTICS
from tamp.search.result import SearchResult, SearchStats

__all__ = ["HEURISTICS", "SearchResult", "SearchStats", "astar", "best_first", "bfs", "enumerate_plans", "gbfs"]
