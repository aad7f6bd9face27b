"""Aggregate compare runs: a table per planner x problem, results.csv / results.md / results.png.

Suite runs (``tamp compare --suite``) also get a table per planner x instruction family
(:func:`summarize_families`), ``families.csv``, and a chart per family instead of per task.
"""

from __future__ import annotations

import csv
import os
import statistics
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path

from tamp.compare.runner import FIELDS, Verdict

COLUMNS = ("planner", "problem", "runs", "success", "subgoals", "length", "time_s", "llm_calls", "geo_checks", "errors")
HEADERS = {
    "planner": "planner",
    "problem": "problem",
    "runs": "runs",
    "success": "success rate",
    "subgoals": "sub-goals",
    "length": "mean length",
    "time_s": "median time s",
    "llm_calls": "mean LLM calls",
    "geo_checks": "mean geo checks",
    "errors": "errors",
    "exec_success": "execution success",
}
EXEC_COLUMN = "exec_success"  # shown after "success" when runs were executed (--execute)


def _mean(values) -> float | None:
    values = list(values)
    return sum(values) / len(values) if values else None


def summarize(rows: list[dict]) -> list[dict]:
    """One entry per (planner, problem), in first-seen order.

    Mean length is over successful runs (a failed run has no plan to measure); geometric
    checks are the skills' parameter samples checked (``stats["geometry"]["samples"]``).
    """
    groups: dict[tuple[str, str], list[dict]] = {}
    for row in rows:
        groups.setdefault((row["planner"], row["problem"]), []).append(row)
    out = []
    for (planner, problem), runs in groups.items():
        solved = [r for r in runs if r["success"]]
        errors = sorted({r["error"] for r in runs if r["error"]})
        out.append(
            {
                "planner": planner,
                "problem": problem,
                "runs": len(runs),
                "success": sum(bool(r["success"]) for r in runs) / len(runs),
                "subgoals": _mean(float(r["subgoals"]) for r in runs),
                "length": _mean(int(r["length"]) for r in solved),
                "time_s": statistics.median(float(r["seconds"]) for r in runs),
                "llm_calls": _mean(int(r["llm_calls"]) for r in runs),
                "geo_checks": _mean(int(r["geo_samples"]) for r in runs),
                "errors": len([r for r in runs if r["error"]]),
                "exec_success": (sum(bool(r.get("exec_success")) for r in runs) / len(runs)
                                 if any(r.get("executed") for r in runs) else None),  # fmt: skip
                "messages": errors,
            }
        )
    return out


ALL = "all"  # the family row over every instruction
FAMILY_COLUMNS = ("planner", "family", "instructions", "runs", "success", "subgoals", "length", "time_s", "errors", "failures")
FAMILY_HEADERS = {**HEADERS, "family": "family", "instructions": "instructions", "failures": "failures"}


@dataclass
class FamilySummary:
    """Success of one planner on one instruction family (``family == "all"``: every row)."""

    planner: str
    family: str
    instructions: int
    runs: int
    success: float  # the mean over runs: each (instruction, seed) run counts once
    subgoals: float
    length: float | None  # mean over successful runs
    time_s: float
    errors: int
    failures: str  # failed runs by verdict, e.g. "goal-missed 3, unverified 1"


def _family_order(families) -> list[str]:
    from tamp.compare.suite import Family

    known = [f.value for f in Family]
    return sorted(dict.fromkeys(families), key=lambda f: (known.index(f) if f in known else len(known), f))


def summarize_families(rows: list[dict]) -> list[FamilySummary]:
    """Per planner (first-seen order): one entry per family (SayCan's order), then ``all``."""
    out = []
    for planner in dict.fromkeys(r["planner"] for r in rows):
        mine = [r for r in rows if r["planner"] == planner and r.get("family")]
        groups = {f: [r for r in mine if r["family"] == f] for f in _family_order(r["family"] for r in mine)}
        if mine:
            groups[ALL] = mine
        for family, runs in groups.items():
            solved = [r for r in runs if r["success"]]
            verdicts = Counter(r.get("verdict") or Verdict.ERROR.value for r in runs if not r["success"])
            out.append(FamilySummary(
                planner=planner,
                family=family,
                instructions=len({r["problem"] for r in runs}),
                runs=len(runs),
                success=sum(bool(r["success"]) for r in runs) / len(runs),
                subgoals=sum(float(r["subgoals"]) for r in runs) / len(runs),
                length=_mean(int(r["length"]) for r in solved),
                time_s=statistics.median(float(r["seconds"]) for r in runs),
                errors=len([r for r in runs if r["error"]]),
                failures=", ".join(f"{v} {n}" for v, n in sorted(verdicts.items(), key=lambda kv: (-kv[1], kv[0]))) or "-",
            ))  # fmt: skip
    return out


def _fmt(key: str, value) -> str:
    if value is None:
        return "-"
    if key in ("success", "exec_success"):
        return f"{100 * value:.0f}%"
    if key in ("subgoals",):
        return f"{value:.2f}"
    if key in ("length", "llm_calls", "geo_checks"):
        return f"{value:.1f}"
    if key == "time_s":
        return f"{value:.2f}"
    return str(value)


def columns(summary: list[dict]) -> tuple[str, ...]:
    """:data:`COLUMNS`, with execution success after plan success when runs were executed."""
    if not any(s.get(EXEC_COLUMN) is not None for s in summary):
        return COLUMNS
    at = COLUMNS.index("success") + 1
    return (*COLUMNS[:at], EXEC_COLUMN, *COLUMNS[at:])


def table(summary: list[dict]) -> str:
    """A plain-text table (the one printed on stdout)."""
    cols = columns(summary)
    return _text_table([[HEADERS[c] for c in cols]] + [[_fmt(c, s[c]) for c in cols] for s in summary])


def family_table(families: list[FamilySummary]) -> str:
    """The plain-text table per planner x family (printed for a suite)."""
    rows = [asdict(f) for f in families]
    cells = [[FAMILY_HEADERS[c] for c in FAMILY_COLUMNS]] + [[_fmt(c, r[c]) for c in FAMILY_COLUMNS] for r in rows]
    return _text_table(cells, left=(0, 1, len(FAMILY_COLUMNS) - 1))


def _text_table(cells: list[list[str]], left: tuple[int, ...] = (0, 1)) -> str:
    widths = [max(len(row[i]) for row in cells) for i in range(len(cells[0]))]
    lines = []
    for n, row in enumerate(cells):
        lines.append("  ".join(v.ljust(w) if i in left else v.rjust(w) for i, (v, w) in enumerate(zip(row, widths))).rstrip())
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def family_markdown(families: list[FamilySummary]) -> str:
    lines = ["| " + " | ".join(FAMILY_HEADERS[c] for c in FAMILY_COLUMNS) + " |", "|" + "---|" * len(FAMILY_COLUMNS)]
    for f in families:
        row = asdict(f)
        lines.append("| " + " | ".join(_fmt(c, row[c]) for c in FAMILY_COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def markdown(summary: list[dict], rows: list[dict], families: list[FamilySummary] | None = None) -> str:
    lines = []
    if families:
        lines += ["## Success per instruction family", "", family_markdown(families).rstrip(), "",
                  "## Success per instruction", ""]  # fmt: skip
    cols = columns(summary)
    lines += ["| " + " | ".join(HEADERS[c] for c in cols) + " |", "|" + "---|" * len(cols)]
    for s in summary:
        lines.append("| " + " | ".join(_fmt(c, s[c]) for c in cols) + " |")
    messages = [(s["planner"], s["problem"], m) for s in summary for m in s["messages"]]
    if messages:
        lines += ["", "Errors:", ""]
        lines += [f"- {planner} on {problem}: {m}" for planner, problem, m in messages]
    lines += ["", f"{len(rows)} runs. Success: the planner says solved, `tamp validate` accepts the steps against "
              "the formal goal and, for a problem with a scene, the plan carries geometry verified for these steps "
              "and the goal holds (by the predicate classifiers) in its final scene."]  # fmt: skip
    if EXEC_COLUMN in cols:
        lines += ["", "Execution success: the plan, executed closed-loop in PyBullet physics (`tamp execute`: "
                  "observe, back up, retry, replan with the same planner), ends with the goal holding in the "
                  "simulated scene; a run without a plan counts as a failure."]  # fmt: skip
    return "\n".join(lines) + "\n"


def write_csv(rows: list[dict], path: Path) -> None:
    """One line per run; written beside and moved into place, so a kill mid-write keeps the
    streamed file (:mod:`tamp.compare.stream`) whole."""
    partial = path.with_name(path.name + ".partial")
    with open(partial, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(FIELDS))
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k, "") for k in FIELDS})
    os.replace(partial, path)


def write_families_csv(families: list[FamilySummary], path: Path) -> None:
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(FAMILY_COLUMNS))
        writer.writeheader()
        for family in families:
            writer.writerow(asdict(family))


# the chart's panels: (summary field, axis label, scale); a panel whose values are all zero is left out
PANELS = (("success", "success rate (%)", 100.0), ("time_s", "median time (s)", 1.0), ("llm_calls", "mean LLM calls", 1.0))


def write_png(summary: list[dict], path: Path, key: str = "problem", title: str = "") -> None:
    """Grouped bars per task (groups; ``key="family"``: per family) and planner (bars), as
    Text2Motion's Fig. 4: success rate, and, where the summary has them, median time and
    mean LLM calls in panels below; ``title`` above."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    problems = list(dict.fromkeys(s[key] for s in summary))
    planners = list(dict.fromkeys(s["planner"] for s in summary))
    panels = [p for p in PANELS if all(s.get(p[0]) is not None for s in summary) and any(s[p[0]] for s in summary)]
    width = 0.8 / max(len(planners), 1)
    fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                             figsize=(min(14.0, max(4.0, 0.65 * len(problems) * max(1, len(planners)) + 2)),
                                      1.2 + 2.2 * len(panels)))
    for ax, (field, label, scale) in zip(axes[:, 0], panels):
        value = {(s["planner"], s[key]): s[field] for s in summary}
        for k, planner in enumerate(planners):
            xs = [i - 0.4 + width * (k + 0.5) for i in range(len(problems))]
            ax.bar(xs, [scale * (value.get((planner, p)) or 0.0) for p in problems], width * 0.95, label=planner)
        ax.set_ylabel(label, fontsize="small")
        ax.grid(axis="y", alpha=0.3)
    axes[0, 0].set_ylim(0, 105)
    axes[-1, 0].set_xticks(range(len(problems)))
    axes[-1, 0].set_xticklabels(problems, rotation=20, ha="right")
    axes[0, 0].legend(fontsize="small", ncols=min(len(planners), 4), loc="lower center", bbox_to_anchor=(0.5, 1.0))
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _chart_title(rows: list[dict], key: str) -> str:
    """What the chart shows and its n: "6 problems x 3 planners x 10 seeds (180 runs)"."""
    def count(field: str, noun: str) -> str:
        n = len({str(r.get(field)) for r in rows})
        return f"{n} {noun}{'' if n == 1 else 's'}"

    what = "instruction" if key == "family" else "problem"
    return (f"Success, time and LLM calls per {key} and planner: {count('problem', what)} x "
            f"{count('planner', 'planner')} x {count('seed', 'seed')} ({len(rows)} runs)")


def write_all(rows: list[dict], out: str | Path) -> tuple[list[dict], dict[str, Path]]:
    """results.csv / .md / .png (and families.csv for suite runs); the per-task summary and the paths."""
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    summary = summarize(rows)
    families = summarize_families(rows)
    paths = {"csv": folder / "results.csv", "md": folder / "results.md", "png": folder / "results.png"}
    write_csv(rows, paths["csv"])
    paths["md"].write_text(markdown(summary, rows, families))
    if families:
        paths["families"] = folder / "families.csv"
        write_families_csv(families, paths["families"])
        write_png([asdict(f) for f in families], paths["png"], key="family", title=_chart_title(rows, "family"))
    else:
        every = summarize([{**r, "problem": "all problems"} for r in rows]) if len({r["problem"] for r in rows}) > 1 else []
        write_png(summary + every, paths["png"], title=_chart_title(rows, "problem"))
    return summary, paths
