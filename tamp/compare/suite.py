"""Instruction suites: natural-language instructions with formal goals over scene templates.

A suite is a UTF-8 TSV file, one instruction per line, five tab-separated columns::

    id  family  scene  instruction  goal

- ``id``: unique in the file; it names the row's runs in ``tamp compare --suite``;
- ``family``: one of :class:`Family` (SayCan's seven instruction families);
- ``scene``: a problem file, relative to the suite's folder or to ``../problems/`` beside it
  (``domains/tableenv/eval/instructions.tsv`` names ``task1-all-on-rack.pddl``); the
  problem is the scene template, sampled per seed;
- ``instruction``: what the planner reads (replaces the problem's ``:instruction``);
- ``goal``: a PDDL goal over that problem's objects (replaces its ``:goal``), the formal
  goal that scores a run and that an LLM planner never proposes from.

Blank lines and lines starting with ``#`` are skipped, as is a header line ``id family scene
instruction goal``. Bad input raises a :class:`TampError` at the suite's line and column.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

from typing import TYPE_CHECKING

from tamp.errors import SourcePos, TampError, did_you_mean
from tamp.model import Domain, Formula, Problem

if TYPE_CHECKING:
    from tamp.compare.runner import Job

COLUMNS = ("id", "family", "scene", "instruction", "goal")


class Family(str, Enum):
    """SayCan's seven instruction families (Ahn et al. 2022, Table 1)."""

    PRIMITIVE = "primitive"  # one skill suffices: "Pick up the red box."
    NOUNS = "nouns"  # objects named by description or category: "the L-shaped tool"
    VERBS = "verbs"  # varied verbs: "stow", "tuck ... under", "pile"
    STRUCTURED = "structured"  # semi-formal text: "on(red, rack), on(blue, rack)"
    STATE = "state"  # depends on the scene's state: "the box that is out of reach"
    PARAPHRASE = "paraphrase"  # free, conversational phrasing
    LONG_HORIZON = "long-horizon"  # many steps, several sub-goals


@dataclass(frozen=True)
class SuiteRow:
    """One instruction; ``line`` and ``goal_column`` locate its goal in the suite file."""

    id: str
    family: Family
    scene: Path
    instruction: str
    goal: str
    line: int
    goal_column: int


@dataclass(frozen=True)
class Suite:
    path: Path
    text: str
    rows: tuple[SuiteRow, ...]

    def error(self, message: str, line: int, column: int = 1) -> TampError:
        return TampError(message, SourcePos(str(self.path), line, column), source=self.text)

    def family_counts(self) -> dict[Family, int]:
        counts = {f: 0 for f in Family}
        for row in self.rows:
            counts[row.family] += 1
        return counts


def _scene_path(folder: Path, name: str) -> Path | None:
    for candidate in (folder / name, folder.parent / "problems" / name):
        if candidate.is_file():
            return candidate
    return None


def read_suite(path: str | Path) -> Suite:
    """Parse a suite file (columns and families checked; goals are parsed by :func:`parse_goal`)."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise TampError(f"cannot read suite file: {exc.strerror}", file=str(path)) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise TampError("suite file is not UTF-8 text", file=str(path)) from None
    suite = Suite(path, text, ())
    rows: list[SuiteRow] = []
    seen: dict[str, int] = {}
    for number, line in enumerate(text.split("\n"), 1):
        line = line.removesuffix("\r")
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = line.split("\t")
        if tuple(f.strip() for f in fields) == COLUMNS:
            continue
        if len(fields) != len(COLUMNS):
            raise suite.error(f"expected {len(COLUMNS)} tab-separated fields ({', '.join(COLUMNS)}), got {len(fields)}", number)
        starts = [1]
        for f in fields[:-1]:
            starts.append(starts[-1] + len(f) + 1)
        ident, family, scene, instruction, goal = (f.strip() for f in fields)
        for name, value, col in zip(COLUMNS, (ident, family, scene, instruction, goal), starts):
            if not value:
                raise suite.error(f"empty {name}", number, col)
        if ident in seen:
            raise suite.error(f"duplicate id {ident!r} (first on line {seen[ident]})", number, starts[0])
        seen[ident] = number
        try:
            fam = Family(family)
        except ValueError:
            names = [f.value for f in Family]
            raise suite.error(f"unknown family {family!r}{did_you_mean(family, names)}; families: {', '.join(names)}",
                              number, starts[1]) from None  # fmt: skip
        scene_path = _scene_path(path.parent, scene)
        if scene_path is None:
            raise suite.error(f"no problem file {scene} in {path.parent} or {path.parent.parent / 'problems'}", number, starts[2])
        rows.append(SuiteRow(ident, fam, scene_path, instruction, goal, number, starts[4]))
    if not rows:
        raise TampError("suite file has no instructions", file=str(path))
    return dataclasses.replace(suite, rows=tuple(rows))


def parse_goal(suite: Suite, row: SuiteRow) -> Formula:
    """The row's goal formula; a syntax error points into the suite file."""
    from tamp.lang import parse_formula

    # Padding puts the goal at its own line and column, so positions are the suite file's.
    padded = "\n" * (row.line - 1) + " " * (row.goal_column - 1) + row.goal
    try:
        return parse_formula(padded)
    except TampError as err:
        raise _into_suite(err, suite) from None


def _into_suite(err: TampError, suite: Suite) -> TampError:
    err.file, err.source = str(suite.path), suite.text
    err.args = (err.headline(),)
    return err


def row_problem(template: Problem, row: SuiteRow, goal: Formula | None = None) -> Problem:
    """The scene template with the row's instruction and goal (``goal``: already parsed)."""
    from tamp.lang import parse_formula

    return dataclasses.replace(template, instruction=row.instruction, goal=goal if goal is not None else parse_formula(row.goal))


def check_row(suite: Suite, row: SuiteRow, template: Problem) -> Problem:
    """The row's problem, its goal parsed and checked against the scene's objects and types."""
    from tamp.lang import check_problem

    problem = row_problem(template, row, parse_goal(suite, row))
    try:  # without the template's source, errors keep the goal's (suite) positions
        check_problem(dataclasses.replace(problem, source=None, file=None))
    except TampError as err:
        raise _into_suite(err, suite) from None
    return problem


def load_templates(suite: Suite, domain_path: str | None = None, seed: int = 0) -> dict[Path, Problem]:
    """Each scene the suite names, loaded once with ``seed`` (``domain_path``: else found beside it)."""
    import tamp
    from tamp.compare.runner import find_domain

    domains: dict[str, Domain] = {}
    templates: dict[Path, Problem] = {}
    for row in suite.rows:
        if row.scene in templates:
            continue
        found = domain_path or find_domain(row.scene)
        if found is None:
            raise suite.error(f"{row.scene}: no domain.pddl beside it or one folder up (use --domain)", row.line)
        if str(found) not in domains:
            domains[str(found)] = tamp.load_domain(str(found))
        templates[row.scene] = tamp.load_problem(str(row.scene), domains[str(found)], seed=seed)
    return templates


def check_suite(suite: Suite, domain_path: str | None = None, seed: int = 0) -> dict[str, Problem]:
    """Every row's problem (scenes sampled with ``seed``), by id; the first bad row raises."""
    templates = load_templates(suite, domain_path, seed)
    return {row.id: check_row(suite, row, templates[row.scene]) for row in suite.rows}


def suite_jobs(suite: Suite, planners: list[str], seeds: list[int], time_limit: float | None,
               domain: str | None = None) -> list[Job]:  # fmt: skip
    """A job per (row, planner, seed): the row's scene with its instruction and goal."""
    from tamp.compare.runner import Job, find_domain

    return [
        Job(str(row.scene), domain or str(find_domain(row.scene)), planner, seed, time_limit,
            label=row.id, family=row.family.value, instruction=row.instruction, goal=row.goal)  # fmt: skip
        for row in suite.rows
        for planner in planners
        for seed in seeds
    ]
