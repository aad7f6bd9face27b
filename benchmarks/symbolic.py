"""Symbolic planning benchmark: our breadth-first search against pyperplan's, on IPC problems.

What is measured, per problem and per planner (each planner is a fresh child process):

* whole-process wall time (start-up, parsing, grounding, search, output), the figure the
  targets are stated in;
* plan length, and nodes expanded (the two planners count expansions differently, so the
  expanded columns are shown side by side but not compared);
* ours only, from ``tamp plan --json`` stats: in-process search seconds and expanded/s;
* ours only: peak resident set size, from ``/usr/bin/time -v`` when it exists, otherwise the
  ``ru_maxrss`` that ``os.wait4`` returns for the dedicated child;
* ours only: whether ``tamp validate`` accepts the plan (exit code 0).

Our command is ``python -m tamp.cli plan DOMAIN PROBLEM --planner bfs --json OUT``; pyperplan's is
``python -m pyperplan -s bfs DOMAIN PROBLEM``, its figures read from its log lines. Both run on
copies of the problem files in a temporary directory (pyperplan writes ``PROBLEM.soln`` beside
the problem), so the shared data folder is only read.

Targets checked on the TOTAL row: total speed-up (pyperplan seconds / our seconds) >= 10x with
identical plan lengths on every problem, and our BFS peak RSS < 1 GB on blocks 8-*.

Run from the repository root (needs ``pip install pyperplan==2.1``)::

    python benchmarks/symbolic.py                      # the target set, a few minutes
    python benchmarks/symbolic.py --quick              # smoke run, a few seconds
    python benchmarks/symbolic.py --problems 'blocks/probBLOCKS-8-*' --repeat 3 --markdown out.md

Problems are read from ``--shared DIR``, else ``$TAMP_SHARED_DIR/pddl``, else ``../shared/pddl``
beside the repository. Exit code 0, or 1 if a planner crashed (a timeout is not a crash).
"""

from __future__ import annotations

import argparse
import fnmatch
import importlib.util
import json
import os
import platform
import re
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path

TARGET_SET = (
    "blocks/probBLOCKS-7-0",
    "blocks/probBLOCKS-7-1",
    "blocks/probBLOCKS-7-2",
    "blocks/probBLOCKS-8-0",
    "blocks/probBLOCKS-8-1",
    "blocks/probBLOCKS-8-2",
    "gripper/prob04",
    "gripper/prob05",
    "depot/instance-1",
    "depot/instance-2",
)
QUICK_SET = ("blocks/probBLOCKS-7-0", "gripper/prob04", "depot/instance-1")
TARGET_SPEEDUP = 10.0
RSS_LIMIT_BYTES = 1 << 30
RSS_PATTERN = "blocks/probBLOCKS-8-*"
GNU_TIME = Path("/usr/bin/time")
KILL_GRACE_SECONDS = 10.0  # ours gets --time-limit itself; the hard kill comes this much later
MB = 1 << 20


# ---------------------------------------------------------------------- problems


@dataclass(frozen=True)
class Problem:
    domain: Path
    path: Path

    @property
    def label(self) -> str:
        return f"{self.path.parent.name}/{self.path.stem}"


def default_pddl_dir() -> Path:
    shared = os.environ.get("TAMP_SHARED_DIR")
    return (Path(shared) if shared else Path(__file__).resolve().parents[2] / "shared") / "pddl"


def available_problems(pddl_dir: Path) -> dict[str, Problem]:
    problems = {}
    for domain in sorted(pddl_dir.glob("*/domain.pddl")):
        for path in sorted(domain.parent.glob("*.pddl")):
            if path != domain:
                problem = Problem(domain, path)
                problems[problem.label] = problem
    return problems


def select_problems(patterns: list[str], pddl_dir: Path) -> list[Problem]:
    """Problems matching the glob patterns (``family/stem``, ``.pddl`` optional), in pattern order."""
    available = available_problems(pddl_dir)
    chosen: dict[str, Problem] = {}
    for pattern in patterns:
        pattern = pattern.removesuffix(".pddl")
        matches = [label for label in available if fnmatch.fnmatchcase(label, pattern)]
        if not matches:
            raise ValueError(f"no problem in {pddl_dir} matches {pattern!r}")
        chosen.update((label, available[label]) for label in matches)
    return list(chosen.values())


def copy_problem(problem: Problem, workdir: Path) -> Problem:
    """A copy of the domain and problem files in ``workdir``, original file names kept."""
    workdir.mkdir(parents=True)
    return Problem(Path(shutil.copy(problem.domain, workdir)), Path(shutil.copy(problem.path, workdir)))


# ---------------------------------------------------------------------- processes


@dataclass(frozen=True)
class Process:
    returncode: int
    seconds: float
    output: str  # stdout and stderr together
    timed_out: bool
    peak_rss_bytes: int | None


def run_process(cmd: list[str], workdir: Path, timeout: float, gnu_time: bool = False) -> Process:
    """Run ``cmd`` in its own process group, killed after ``timeout`` s; wall time and peak RSS.

    With ``gnu_time`` the command runs under ``/usr/bin/time -v``, whose own small footprint is the
    floor for the reported RSS; otherwise the RSS is the ``ru_maxrss`` of the reaped child.
    """
    time_file = workdir / "time.txt"
    time_file.unlink(missing_ok=True)
    wrapped = [str(GNU_TIME), "-v", "-o", str(time_file), *cmd] if gnu_time else cmd
    killed = threading.Event()
    with tempfile.TemporaryFile(dir=workdir) as log:
        start = time.perf_counter()
        child = subprocess.Popen(wrapped, cwd=workdir, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        timer = threading.Timer(timeout, _kill_group, (child.pid, killed))
        timer.start()
        try:
            _, status, usage = os.wait4(child.pid, 0)
        finally:
            timer.cancel()
        seconds = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        log.seek(0)
        output = log.read().decode(errors="replace")
    rss = _gnu_time_rss(time_file) if gnu_time else _rusage_rss(usage.ru_maxrss)
    return Process(child.returncode, seconds, output, killed.is_set(), rss)


def _kill_group(pid: int, killed: threading.Event) -> None:
    killed.set()
    try:
        os.killpg(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _gnu_time_rss(time_file: Path) -> int | None:
    text = time_file.read_text() if time_file.exists() else ""
    match = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    return int(match.group(1)) * 1024 if match else None


def _rusage_rss(maxrss: int) -> int:
    return maxrss if sys.platform == "darwin" else maxrss * 1024  # macOS reports bytes, Linux KiB


# ---------------------------------------------------------------------- planners


@dataclass(frozen=True)
class Run:
    """One planner run. ``status`` is solved, unsolved, timeout or crash."""

    status: str
    seconds: float
    length: int | None = None
    expanded: int | None = None
    search_seconds: float | None = None
    expanded_per_second: float | None = None
    peak_rss_bytes: int | None = None
    plan: tuple[str, ...] = ()
    detail: str = ""


def run_ours(problem: Problem, workdir: Path, time_limit: float) -> Run:
    out = workdir / "ours.json"
    out.unlink(missing_ok=True)
    cmd = [sys.executable, "-m", "tamp.cli", "plan", str(problem.domain), str(problem.path), "--planner", "bfs",
           "--time-limit", str(time_limit), "--json", str(out)]  # fmt: skip
    proc = run_process(cmd, workdir, time_limit + KILL_GRACE_SECONDS, gnu_time=GNU_TIME.exists())
    data = json.loads(out.read_text()) if out.exists() else None
    if proc.timed_out:
        return Run("timeout", proc.seconds, peak_rss_bytes=proc.peak_rss_bytes)
    if data is None or proc.returncode not in (0, 1):
        return Run("crash", proc.seconds, detail=_tail(proc.output))
    stats = data["stats"]
    status = "solved" if data["solved"] else ("timeout" if data["status"] == "time-limit" else "unsolved")
    return Run(
        status,
        proc.seconds,
        length=data["length"] if data["solved"] else None,
        expanded=stats.get("expanded"),
        search_seconds=stats.get("seconds"),
        expanded_per_second=stats.get("expanded_per_second"),
        peak_rss_bytes=proc.peak_rss_bytes,
        plan=tuple(data["plan"]),
        detail=data.get("reason", ""),
    )


def run_pyperplan(problem: Problem, workdir: Path, time_limit: float) -> Run:
    cmd = [sys.executable, "-m", "pyperplan", "-s", "bfs", str(problem.domain), str(problem.path)]
    proc = run_process(cmd, workdir, time_limit)
    if proc.timed_out:
        return Run("timeout", proc.seconds)
    if proc.returncode != 0:
        return Run("crash", proc.seconds, detail=_tail(proc.output))
    length = _log_number(r"Plan length: (\d+)", proc.output)
    search = _log_number(r"Search time: (\S+)", proc.output)
    return Run(
        "solved" if length is not None else "unsolved",
        proc.seconds,
        length=int(length) if length is not None else None,
        expanded=_int_or_none(_log_number(r"(\d+) Nodes expanded", proc.output)),
        search_seconds=search,
    )


def validate_ours(problem: Problem, run: Run, workdir: Path) -> bool | None:
    """Whether ``tamp validate`` accepts our plan (exit code 0); None when there is no plan."""
    if run.status != "solved":
        return None
    plan_file = workdir / "ours.plan"
    plan_file.write_text("".join(f"{step}\n" for step in run.plan))
    cmd = [sys.executable, "-m", "tamp.cli", "validate", str(problem.domain), str(problem.path), str(plan_file)]
    return subprocess.run(cmd, cwd=workdir, capture_output=True).returncode == 0


def _log_number(pattern: str, log: str) -> float | None:
    matches = re.findall(pattern, log)
    return float(matches[-1]) if matches else None


def _int_or_none(value: float | None) -> int | None:
    return None if value is None else int(value)


def _tail(output: str, lines: int = 5) -> str:
    return "\n".join(output.strip().splitlines()[-lines:])


# ---------------------------------------------------------------------- measuring


@dataclass(frozen=True)
class Result:
    problem: Problem
    ours: Run
    pyperplan: Run
    valid: bool | None

    @property
    def lengths_match(self) -> bool:
        return self.ours.status == self.pyperplan.status == "solved" and self.ours.length == self.pyperplan.length

    @property
    def runs(self) -> tuple[tuple[str, Run], ...]:
        return ("ours", self.ours), ("pyperplan", self.pyperplan)

    @property
    def speedup(self) -> float | None:
        return _ratio(self.pyperplan.seconds, self.ours.seconds)


def repeated(runs: list[Run]) -> Run:
    """The first run's figures, with the median wall time and the largest peak RSS over all runs."""
    worst = next((r for r in runs if r.status != "solved"), runs[0])
    rss = [r.peak_rss_bytes for r in runs if r.peak_rss_bytes is not None]
    seconds = statistics.median(r.seconds for r in runs)
    return replace(worst, seconds=seconds, peak_rss_bytes=max(rss) if rss else None)


def measure(problem: Problem, scratch: Path, time_limit: float, repeat: int) -> Result:
    workdir = scratch / problem.label.replace("/", "-")
    local = copy_problem(problem, workdir)
    ours = repeated([run_ours(local, workdir, time_limit) for _ in range(repeat)])
    theirs = repeated([run_pyperplan(local, workdir, time_limit) for _ in range(repeat)])
    return Result(problem, ours, theirs, validate_ours(local, ours, workdir))


def _ratio(numerator: float, denominator: float) -> float | None:
    return numerator / denominator if denominator > 0 else None


# ---------------------------------------------------------------------- report

HEADER = ("problem", "ours s", "pyperplan s", "speed-up", "ours len", "pyperplan len", "ours expanded",
          "pyperplan expanded", "ours search s", "ours expanded/s", "ours RSS MB", "valid", "note")  # fmt: skip


def table_rows(results: list[Result]) -> list[list[str]]:
    rows = [_row(r) for r in results]
    ours_total = sum(r.ours.seconds for r in results)
    theirs_total = sum(r.pyperplan.seconds for r in results)
    rss = [r.ours.peak_rss_bytes for r in results if r.ours.peak_rss_bytes is not None]
    total = ["TOTAL", _num(ours_total, 2), _num(theirs_total, 2), _speedup(_ratio(theirs_total, ours_total))]
    total += [""] * 6 + [_num(max(rss) / MB if rss else None, 0), "", ""]
    return rows + [total]


def _row(r: Result) -> list[str]:
    ours, theirs = r.ours, r.pyperplan
    return [
        r.problem.label,
        _num(ours.seconds, 2),
        _num(theirs.seconds, 2),
        _speedup(r.speedup),
        _num(ours.length),
        _num(theirs.length),
        _num(ours.expanded),
        _num(theirs.expanded),
        _num(ours.search_seconds, 3),
        _num(ours.expanded_per_second, 0),
        _num(ours.peak_rss_bytes / MB if ours.peak_rss_bytes is not None else None, 0),
        {True: "ok", False: "INVALID", None: "-"}[r.valid],
        _note(r),
    ]


def _note(r: Result) -> str:
    notes = [f"{who} {run.status}" for who, run in r.runs if run.status != "solved"]
    if r.ours.status == r.pyperplan.status == "solved" and not r.lengths_match:
        notes.append("MISMATCH")
    return ", ".join(notes)


def _num(value: float | None, digits: int | None = None) -> str:
    if value is None:
        return "-"
    return f"{value:,.{digits}f}" if digits is not None else f"{int(value):,}"


def _speedup(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}x"


def render_text(rows: list[list[str]]) -> str:
    table = [list(HEADER), *rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(HEADER))]
    lines = ["  ".join(cell.ljust(w) if i == 0 else cell.rjust(w) for i, (cell, w) in enumerate(zip(row, widths)))
             for row in table]  # fmt: skip
    lines.insert(1, "-" * len(lines[0]))
    lines.insert(len(lines) - 1, "-" * len(lines[0]))
    return "\n".join(line.rstrip() for line in lines)


def render_markdown(rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(f"**{c}**" if row[0] == "TOTAL" and c else c for c in row) + " |" for row in rows]
    return "\n".join(lines)


def target_lines(results: list[Result]) -> list[str]:
    speedup = _ratio(sum(r.pyperplan.seconds for r in results), sum(r.ours.seconds for r in results))
    matched = sum(r.lengths_match for r in results)
    big = [r for r in results if fnmatch.fnmatchcase(r.problem.label, RSS_PATTERN)]
    big_rss = [r.ours.peak_rss_bytes for r in big]
    rss_ok = bool(big) and all(rss is not None and rss < RSS_LIMIT_BYTES for rss in big_rss)
    speed_ok = speedup is not None and speedup >= TARGET_SPEEDUP
    lengths_ok = matched == len(results)
    valid = sum(r.valid is True for r in results)
    lines = [
        f"total speed-up >= {TARGET_SPEEDUP:.0f}x: {_yes(speed_ok)} ({_speedup(speedup)})",
        f"identical plan lengths: {_yes(lengths_ok)} ({matched}/{len(results)} problems)",
    ]
    if big:
        peak = max((rss for rss in big_rss if rss is not None), default=None)
        peak_mb = _num(peak / MB if peak is not None else None, 0)
        lines.append(f"BFS peak RSS on {RSS_PATTERN} < 1 GB: {_yes(rss_ok)} (max {peak_mb} MB)")
    else:
        lines.append(f"BFS peak RSS on {RSS_PATTERN} < 1 GB: n/a (none in this problem set)")
    met = speed_ok and lengths_ok and (rss_ok or not big)
    lines.append(f"targets: {'MET' if met else 'NOT MET'}")
    lines.append(f"our plans accepted by tamp validate: {valid}/{len(results)}")
    return lines


def _yes(ok: bool) -> str:
    return "YES" if ok else "NO"


def write_markdown(path: Path, results: list[Result], rows: list[list[str]], args: argparse.Namespace) -> None:
    how = "median of %d runs" % args.repeat if args.repeat > 1 else "1 run"
    text = [
        "# Symbolic BFS benchmark: tamp vs pyperplan 2.1",
        "",
        f"`{shlex.join(['python', 'benchmarks/symbolic.py', *sys.argv[1:]])}`",
        "",
        f"Whole-process wall time, {how} per planner, time limit {args.time_limit:g} s; "
        f"Python {platform.python_version()}, {os.cpu_count()} CPUs, {platform.platform()}.",
        "",
        render_markdown(rows),
        "",
        *[f"- {line}" for line in target_lines(results)],
        "",
    ]
    path.write_text("\n".join(text))


# ---------------------------------------------------------------------- main


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--problems", nargs="+", metavar="PATTERN",
                        help="problems as family/stem globs, e.g. 'blocks/probBLOCKS-8-*' gripper/prob05")  # fmt: skip
    parser.add_argument("--quick", action="store_true", help=f"smoke run: {' '.join(QUICK_SET)}")
    parser.add_argument("--shared", type=Path, default=None, metavar="DIR",
                        help="folder of <family>/domain.pddl + problems (default: $TAMP_SHARED_DIR/pddl "
                             "or ../shared/pddl beside the repository)")  # fmt: skip
    parser.add_argument("--time-limit", type=float, default=120.0, metavar="SECONDS", help="per run (default 120)")
    parser.add_argument("--repeat", type=int, default=1, metavar="N", help="runs per planner; median time reported")
    parser.add_argument("--markdown", type=Path, metavar="FILE", help="also write the table as Markdown")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    args.shared = args.shared or default_pddl_dir()
    patterns = args.problems or (QUICK_SET if args.quick else TARGET_SET)
    try:
        args.selected = select_problems(list(patterns), args.shared)
    except ValueError as err:
        parser.error(str(err))
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    if importlib.util.find_spec("pyperplan") is None:
        print("symbolic.py: pyperplan is not installed (pip install pyperplan==2.1)", file=sys.stderr)
        return 1
    results = []
    with tempfile.TemporaryDirectory(prefix="tamp-bench-") as scratch:
        for number, problem in enumerate(args.selected, 1):
            result = measure(problem, Path(scratch), args.time_limit, args.repeat)
            results.append(result)
            print(f"[{number}/{len(args.selected)}] {problem.label}: ours {result.ours.status} "
                  f"{result.ours.seconds:.2f} s, pyperplan {result.pyperplan.status} {result.pyperplan.seconds:.2f} s",
                  file=sys.stderr, flush=True)  # fmt: skip
    rows = table_rows(results)
    print(render_text(rows))
    print()
    print("\n".join(target_lines(results)))
    if args.markdown:
        write_markdown(args.markdown, results, rows, args)
    return _report_crashes(results)


def _report_crashes(results: list[Result]) -> int:
    crashed = [(r.problem.label, who, run) for r in results for who, run in r.runs if run.status == "crash"]
    for label, who, run in crashed:
        print(f"\n{who} crashed on {label}:\n{run.detail}", file=sys.stderr)
    return 1 if crashed else 0


if __name__ == "__main__":
    sys.exit(main())
