"""Property test: whatever text the parser is given, it either succeeds or raises
:class:`tamp.TampError` with a position inside the text -- never any other exception.

Seeds are the valid IPC files in ``../shared/pddl`` (``TAMP_SHARED_DIR`` names another
``shared`` folder). Each example mutates one seed a few times (delete, duplicate, insert,
swap tokens, truncate, change case); domain text goes through :func:`tamp.load_domain`,
problem text through :func:`tamp.load_problem` with the seed's real domain. Runs are
deterministic (``derandomize=True``); ``TAMP_FUZZ_EXAMPLES`` raises the example count.
"""

from __future__ import annotations

import os
import re
from functools import cache
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tamp
from tamp import TampError
from tamp.lang.checker import check_domain, check_problem
from tamp.lang.parser import parse_domain, parse_problem

SHARED = Path(os.environ.get("TAMP_SHARED_DIR", Path(__file__).resolve().parents[2] / "shared")) / "pddl"
ALPHABET = "()?-:;\"\n\t abcxyz019="
TOKENS = re.compile(r"[()]|[^\s()]+")
EXAMPLES = int(os.environ.get("TAMP_FUZZ_EXAMPLES", "300"))

FUZZ = settings(
    max_examples=EXAMPLES,
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)


@cache
def _seeds() -> tuple[tuple[str, Path, Path | None], ...]:
    """(text kind, file, its domain file for problems) for every seed file."""
    if not SHARED.is_dir():
        pytest.fail(f"the IPC benchmark folder {SHARED} is missing (set TAMP_SHARED_DIR)")
    out = []
    for domain in sorted(SHARED.glob("*/domain.pddl")):
        out.append(("domain", domain, None))
        out.extend(("problem", p, domain) for p in sorted(domain.parent.glob("*.pddl")) if p != domain)
    assert out, f"no PDDL files in {SHARED}"
    return tuple(out)


@cache
def _domain(path: Path) -> tamp.Domain:
    return tamp.load_domain(path)


def _load_domain(text: str) -> None:
    # Text without "(" would be read as a file name by load_domain; parse it as text.
    if "(" in text:
        tamp.load_domain(text)
    else:
        domain = parse_domain(text)
        domain.source = text
        check_domain(domain)


def _load_problem(text: str, domain: tamp.Domain) -> None:
    if "(" in text:
        tamp.load_problem(text, domain)
    else:
        problem = parse_problem(text, domain)
        problem.source = text
        check_problem(problem)


def _assert_parses_or_tamp_error(load, text: str) -> None:
    """``load(text)`` succeeds or raises TampError positioned inside ``text``; any other
    exception propagates and fails the test."""
    try:
        load(text)
    except TampError as err:
        assert err.message
        if text:
            lines = text.split("\n")
            assert err.line is not None and err.column is not None, f"no position: {err}"
            assert 1 <= err.line <= len(lines), f"line out of range: {err}"
            assert 1 <= err.column <= len(lines[err.line - 1]) + 1, f"column out of range: {err}"
            assert str(err).startswith(f"<input>:{err.line}:{err.column}: error: ")
            # The rendering quotes the line the position refers to.
            assert err.render().split("\n")[1] == "    " + lines[err.line - 1].rstrip()
        else:
            err.render()


# ---------------------------------------------------------------------- mutations


def _span(draw, text: str) -> tuple[int, int]:
    start = draw(st.integers(0, len(text)))
    return start, min(len(text), start + draw(st.integers(1, 40)))


def _mutate(draw, text: str) -> str:
    op = draw(st.sampled_from(["delete", "duplicate", "insert", "swap", "truncate", "case"]))
    if op == "delete":
        i, j = _span(draw, text)
        return text[:i] + text[j:]
    if op == "duplicate":
        i, j = _span(draw, text)
        return text[:j] + text[i:j] + text[j:]
    if op == "insert":
        i = draw(st.integers(0, len(text)))
        return text[:i] + draw(st.sampled_from(ALPHABET)) + text[i:]
    if op == "swap":
        tokens = list(TOKENS.finditer(text))
        if len(tokens) < 2:
            return text
        a, b = sorted(draw(st.lists(st.integers(0, len(tokens) - 1), min_size=2, max_size=2, unique=True)))
        ta, tb = tokens[a], tokens[b]
        return text[: ta.start()] + tb.group() + text[ta.end() : tb.start()] + ta.group() + text[tb.end() :]
    if op == "truncate":
        return text[: draw(st.integers(0, len(text)))]
    i, j = _span(draw, text)
    change = draw(st.sampled_from([str.upper, str.lower, str.swapcase]))
    return text[:i] + change(text[i:j]) + text[j:]


@st.composite
def mutated_seeds(draw):
    kind, path, domain = draw(st.sampled_from(_seeds()))
    text = path.read_text()
    for _ in range(draw(st.integers(1, 3))):
        text = _mutate(draw, text)
    return kind, text, domain


# ---------------------------------------------------------------------- tests


def test_seeds_are_valid():
    for kind, path, domain in _seeds():
        if kind == "domain":
            _domain(path)
        else:
            tamp.load_problem(path, _domain(domain))


@FUZZ
@given(mutated_seeds())
def test_mutated_ipc_files(case):
    kind, text, domain = case
    if kind == "domain":
        _assert_parses_or_tamp_error(_load_domain, text)
    else:
        _assert_parses_or_tamp_error(lambda t: _load_problem(t, _domain(domain)), text)


@FUZZ
@given(st.text(alphabet=ALPHABET, max_size=300))
def test_random_text(text):
    _assert_parses_or_tamp_error(_load_domain, text)
    _assert_parses_or_tamp_error(lambda t: _load_problem(t, _domain(_seeds()[0][1])), text)


_WORDS = [
    "(", ")", "(", ")", "define", "domain", "problem", "d", ":domain", ":requirements", ":strips", ":typing",
    ":types", ":constants", ":predicates", ":action", ":parameters", ":precondition", ":effect", ":text",
    ":objects", ":init", ":goal", "and", "or", "not", "imply", "exists", "forall", "when", "either", "=", "-",
    "?x", "?y", "p", "q", "a", "b", "object", '"{?x}"', '"{?z}"', ";c\n", "\n",
]


@FUZZ
@given(st.lists(st.sampled_from(_WORDS), max_size=60))
def test_random_token_soup(words):
    text = " ".join(words)
    _assert_parses_or_tamp_error(_load_domain, text)
    _assert_parses_or_tamp_error(lambda t: _load_problem(t, _domain(_seeds()[0][1])), text)
