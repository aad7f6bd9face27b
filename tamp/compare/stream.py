"""Rows on disk as runs finish, and reading them back to resume a sweep (``tamp compare --resume``).

:class:`RowWriter` appends each finished run's row to ``results.csv`` and flushes it, so a
sweep stopped half-way (Ctrl-C, a lost machine) keeps every run it finished;
:func:`read_rows` reads such a file back with its columns' types, and :func:`run_key` names
a run the same way from a row or from a :class:`~tamp.compare.runner.Job`, so resuming
skips exactly the runs already there; :class:`Sweep` puts the three together.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any, Iterable

from tamp.compare.runner import FIELDS, Run, problem_label
from tamp.errors import TampError

if TYPE_CHECKING:
    from tamp.compare.runner import Job

RunKey = tuple[str, str, str, str]  # (problem or suite row id, scene, planner, seed)
KEY_FIELDS = ("problem", "planner", "seed")
# Run's annotations are strings (postponed evaluation): the CSV column types by name.
_TYPES = {f.name: f.type for f in dataclasses.fields(Run)}
_PARSE = {"bool": lambda v: v == "True", "int": lambda v: int(v or 0), "float": lambda v: float(v or 0), "str": str}


def run_key(row: dict) -> RunKey:
    """A run's identity: a suite row's id is its ``problem`` (its instruction is the row's), ``scene`` its scene."""
    return (str(row["problem"]), str(row.get("scene", "")), str(row["planner"]), str(row["seed"]))


def job_key(job: Job) -> RunKey:
    return (job.name(), problem_label(job.problem_path) if job.label else "", job.row_planner(), str(job.seed))


def _typed(row: dict[str, str]) -> dict:
    out: dict = {}
    for name, value in row.items():
        if name is None:  # cells past the header's: not ours
            continue
        try:
            out[name] = _PARSE.get(str(_TYPES.get(name, "str")), str)(value or "")
        except ValueError:  # not of the column's type: kept as written
            out[name] = value
    return out


def _finished_lines(path: Path) -> str:
    """The file's text up to its last newline: a last line without one was cut mid-write."""
    text = path.read_text()
    return text if text.endswith("\n") else text[: text.rfind("\n") + 1]


def read_rows(path: str | Path) -> list[dict]:
    """The rows of a results.csv, typed as :class:`~tamp.compare.runner.Run`'s fields; a run's
    repeated rows count once, the first. A missing file has no rows."""
    path = Path(path)
    if not path.is_file():
        return []
    reader = csv.DictReader(io.StringIO(_finished_lines(path), newline=""))
    missing = [k for k in KEY_FIELDS if k not in (reader.fieldnames or ())]
    if missing:
        raise TampError(f"cannot resume: no {', '.join(missing)} column in its header", file=str(path))
    rows = [_typed(r) for r in reader if None not in r.values() and all(r[k] for k in KEY_FIELDS)]
    unique: dict[RunKey, dict] = {}
    for row in rows:
        unique.setdefault(run_key(row), row)
    return list(unique.values())


class RowWriter:
    """Writes a results CSV as runs finish: the header and ``kept`` rows (a resumed sweep's)
    at once, then one flushed line per :meth:`write`."""

    def __init__(self, path: str | Path, kept: Iterable[dict] = ()) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # The kept rows go through a temporary file: a kill mid-rewrite leaves the old file whole.
        partial = self.path.with_name(self.path.name + ".partial")
        with open(partial, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(FIELDS))
            writer.writeheader()
            writer.writerows({k: row.get(k, "") for k in FIELDS} for row in kept)
        os.replace(partial, self.path)
        self._file: IO[str] = open(self.path, "a", newline="")
        self._writer = csv.DictWriter(self._file, fieldnames=list(FIELDS))

    def write(self, row: dict) -> None:
        self._writer.writerow({k: row.get(k, "") for k in FIELDS})
        self._file.flush()  # the row survives a kill of this process from here on

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> RowWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass
class Sweep:
    """``jobs`` whose rows stream into ``out/results.csv``; ``resume``: the rows already there
    are read first (:attr:`done`) and only the jobs they lack run (:attr:`todo`)."""

    jobs: list[Job]
    out: str | Path
    resume: bool = False
    done: dict[RunKey, dict] = field(init=False)
    todo: list[Job] = field(init=False)

    def __post_init__(self) -> None:
        self.path = Path(self.out) / "results.csv"
        self.done = {run_key(r): r for r in read_rows(self.path)} if self.resume else {}
        self.todo = [j for j in self.jobs if job_key(j) not in self.done]

    def run(self, **options: Any) -> list[dict]:
        """Run :attr:`todo` (:func:`~tamp.compare.runner.run_all` with ``options``). All rows,
        in job order; then a resumed file's rows of runs outside ``jobs``, kept: a sweep
        never drops a finished run."""
        from tamp.compare.runner import run_all

        with RowWriter(self.path, kept=self.done.values()) as writer:
            new = run_all(self.todo, on_row=writer.write, **options)
        rows = {**self.done, **{job_key(j): r for j, r in zip(self.todo, new)}}
        wanted = [job_key(j) for j in self.jobs]
        extra = set(self.done) - set(wanted)
        return [rows[k] for k in wanted] + [r for k, r in self.done.items() if k in extra]
