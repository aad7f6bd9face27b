"""Aggregate compare runs: a table per planner x problem, results.csv / results.md / results.png."""

from __future__ import annotations

import csv
import statistics
from pathlib import Path

from tamp.compare.runner import FIELDS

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
}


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
                "messages": errors,
            }
        )
    return out


def _fmt(key: str, value) -> str:
    if value is None:
        return "-"
    if key == "success":
        return f"{100 * value:.0f}%"
    if key in ("subgoals",):
        return f"{value:.2f}"
    if key in ("length", "llm_calls", "geo_checks"):
        return f"{value:.1f}"
    if key == "time_s":
        return f"{value:.2f}"
    return str(value)


def table(summary: list[dict]) -> str:
    """A plain-text table (the one printed on stdout)."""
    cells = [[HEADERS[c] for c in COLUMNS]] + [[_fmt(c, s[c]) for c in COLUMNS] for s in summary]
    widths = [max(len(row[i]) for row in cells) for i in range(len(COLUMNS))]
    lines = []
    for n, row in enumerate(cells):
        lines.append("  ".join(v.ljust(w) if i < 2 else v.rjust(w) for i, (v, w) in enumerate(zip(row, widths))))
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def markdown(summary: list[dict], rows: list[dict]) -> str:
    lines = ["| " + " | ".join(HEADERS[c] for c in COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for s in summary:
        lines.append("| " + " | ".join(_fmt(c, s[c]) for c in COLUMNS) + " |")
    messages = [(s["planner"], s["problem"], m) for s in summary for m in s["messages"]]
    if messages:
        lines += ["", "Errors:", ""]
        lines += [f"- {planner} on {problem}: {m}" for planner, problem, m in messages]
    lines += ["", f"{len(rows)} runs. Success: the goal holds (by the predicate classifiers) in the verified plan's "
              "final scene, or in the simulated final state for problems without a scene."]  # fmt: skip
    return "\n".join(lines) + "\n"


def write_csv(rows: list[dict], path: Path) -> None:
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(FIELDS))
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k, "") for k in FIELDS})


def write_png(summary: list[dict], path: Path) -> None:
    """Grouped bars: success rate per task (groups) and planner (bars), as Text2Motion's Fig. 4."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    problems = list(dict.fromkeys(s["problem"] for s in summary))
    planners = list(dict.fromkeys(s["planner"] for s in summary))
    rate = {(s["planner"], s["problem"]): s["success"] for s in summary}
    width = 0.8 / max(len(planners), 1)
    fig, ax = plt.subplots(figsize=(max(4.0, 1.3 * len(problems) * max(1, len(planners)) / 2 + 2), 3.6))
    for k, planner in enumerate(planners):
        xs = [i - 0.4 + width * (k + 0.5) for i in range(len(problems))]
        ys = [100 * rate.get((planner, p), 0.0) for p in problems]
        ax.bar(xs, ys, width * 0.95, label=planner)
    ax.set_xticks(range(len(problems)))
    ax.set_xticklabels(problems, rotation=20, ha="right")
    ax.set_ylabel("success rate (%)")
    ax.set_ylim(0, 105)
    ax.legend(fontsize="small", ncols=min(len(planners), 4), loc="upper center", bbox_to_anchor=(0.5, 1.18))
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_all(rows: list[dict], out: str | Path) -> tuple[list[dict], dict[str, Path]]:
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    summary = summarize(rows)
    paths = {"csv": folder / "results.csv", "md": folder / "results.md", "png": folder / "results.png"}
    write_csv(rows, paths["csv"])
    paths["md"].write_text(markdown(summary, rows))
    write_png(summary, paths["png"])
    return summary, paths
