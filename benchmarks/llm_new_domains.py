"""LLM planning on domains the general adapter never saw: zero-shot, after train-llm, and the base model.

Sets of domains, written for this benchmark only by a helper that saw only the file
formats, each with an instruction suite (``eval/instructions.tsv``) over SayCan's seven
families, all kept out of the general adapter's training data
(``tests/llm/train/test_general_adapter.py`` checks it):

- ``dev``: the six under ``benchmarks/new_domains/`` (three plain IPC-style without ``:text``,
  three with templates). Their failures have been read while the planners and the data
  generator were changed, so their figures flatter;
- ``heldout``: the three under ``benchmarks/heldout_domains/``, written later and not read
  (not their instructions, nor their failures) while anything was changed: report them apart;
- ``heldout2``: three more under ``benchmarks/heldout2_domains/``, written the same way after
  ``heldout`` had been run, for the changes made after that run;
- ``heldout3``: three more under ``benchmarks/heldout3_domains/`` (workshop, museum,
  trainyard), written the same way after ``heldout2`` had been run;
- ``heldout4``: three more under ``benchmarks/heldout4_domains/`` (carwash, printshop,
  housekeeping), written the same way after ``heldout3`` had been run;
- ``heldout5``: three more under ``benchmarks/heldout5_domains/`` (bakery, pharmacy, marina),
  written the same way after ``heldout4`` had been run;
- ``heldout6``: three more under ``benchmarks/heldout6_domains/``, written the same way after
  ``heldout5`` had been run;
- ``heldout7``: three more under ``benchmarks/heldout7_domains/``, written the same way after
  ``heldout6`` had been run;
- ``heldout8``: three more under ``benchmarks/heldout8_domains/`` (observatory, skirental,
  aquarium), written the same way after ``heldout7`` had been run;
- ``heldout9``: three more under ``benchmarks/heldout9_domains/`` (greenhouse, library, ward),
  written the same way after ``heldout8`` had been run.

Every run goes through ``tamp compare``'s runner, which judges success against the row's
formal goal; bfs runs beside the LLM planners. Conditions:

- ``general``: the planners as users run them on a new domain: the general adapter, zero-shot;
- ``trained``: with the adapter ``tamp train-llm DOMAIN --init <general>`` wrote (no templates:
  sampled goals), made first with ``--train`` (each run's minutes are printed);
- ``base``: the base model with no adapter (``adapter=False``).

    python benchmarks/llm_new_domains.py                       # general and base, every planner
    python benchmarks/llm_new_domains.py --train --conditions general,trained,base
    python benchmarks/llm_new_domains.py --quick               # smoke: 2 rows per domain, llmp
    python benchmarks/llm_new_domains.py --sets heldout        # one set

Writes ``results.csv`` and ``summary.md`` into ``--out``. Exit 0 when every run completed.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))  # llm_planning's report helpers

SETS = {"dev": ROOT / "benchmarks" / "new_domains", "heldout": ROOT / "benchmarks" / "heldout_domains",
        "heldout2": ROOT / "benchmarks" / "heldout2_domains", "heldout3": ROOT / "benchmarks" / "heldout3_domains",
        "heldout4": ROOT / "benchmarks" / "heldout4_domains", "heldout5": ROOT / "benchmarks" / "heldout5_domains",
        "heldout6": ROOT / "benchmarks" / "heldout6_domains",
        "heldout7": ROOT / "benchmarks" / "heldout7_domains", "heldout8": ROOT / "benchmarks" / "heldout8_domains",
        "heldout9": ROOT / "benchmarks" / "heldout9_domains"}
DOMAINS = {name: sorted(p.parent.parent for p in folder.glob("*/eval/instructions.tsv")) for name, folder in SETS.items()}
LLM_PLANNERS = "saycan,text2motion,hierarchical,llmp"
CONDITIONS = ("general", "trained", "base")
# (planner, condition, lowest success rate) from issue 29
TARGETS = [("llmp", "general", 0.80), ("text2motion", "general", 0.80), ("saycan", "general", 0.60),
           ("hierarchical", "general", 0.60), ("llmp", "trained", 0.90), ("text2motion", "trained", 0.90)]  # fmt: skip
MEDIAN_SECONDS = 5.0


def trained_adapter(out: Path, domain: Path) -> Path:
    return out / "adapters" / domain.name


def train(domains: list[Path], out: Path, minutes: float) -> dict[str, float]:
    """``tamp train-llm`` on each domain (sampled goals, from the general adapter): minutes taken."""
    from tamp.llm.adapters import GENERAL_ADAPTER

    taken = {}
    for domain in domains:
        start = time.perf_counter()
        command = [sys.executable, "-m", "tamp.cli", "train-llm", str(domain), "--init", str(GENERAL_ADAPTER),
                   "--out", str(trained_adapter(out, domain)), "--max-minutes", str(minutes), "--steps", "200",
                   "--goal-order", "mention", "--phrasings", "1", "--examples", "60", "--held-out", "10"]  # fmt: skip
        print("$ " + " ".join(command[1:]), flush=True)
        subprocess.run(command, check=True)
        taken[domain.name] = (time.perf_counter() - start) / 60
        print(f"train-llm {domain.name}: {taken[domain.name]:.1f} min", flush=True)
    return taken


def spec(planner: str, condition: str, out: Path, domain: Path) -> str:
    if planner == "bfs" or condition == "general":
        return planner
    if condition == "base":
        return f"{planner}:adapter=False"
    return f"{planner}:adapter={trained_adapter(out, domain)}"


def jobs(domains: list[Path], planners: list[str], conditions: list[str], out: Path, time_limit: float, quick: bool):
    """The runs and, per run, its (planner, condition, domain)."""
    import dataclasses

    from tamp.compare.suite import check_suite, read_suite, suite_jobs

    out_jobs, keys = [], []
    for domain in domains:
        suite = read_suite(domain / "eval" / "instructions.tsv")
        check_suite(suite)
        if quick:
            suite = dataclasses.replace(suite, rows=suite.rows[:2])
        for planner in ["bfs", *planners]:
            for condition in ["-"] if planner == "bfs" else conditions:
                made = suite_jobs(suite, [spec(planner, condition, out, domain)], [0], time_limit)
                out_jobs += made
                keys += [(planner, condition, domain.name)] * len(made)
    return out_jobs, keys


def report(rows: list[dict], keys: list[tuple[str, str, str]]) -> tuple[str, list[tuple[str, bool]]]:
    """The table (planner x condition: success overall and per domain, median seconds) and the targets."""
    groups: dict[tuple[str, str], list[tuple[str, dict]]] = {}
    for row, (planner, condition, domain) in zip(rows, keys):
        groups.setdefault((planner, condition), []).append((domain, row))
    names = sorted({d for _, _, d in keys})
    head = "| planner | condition | success | " + " | ".join(names) + " | median s | LLM calls (median) |"
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    met = []
    for (planner, condition), runs in groups.items():
        ok = [bool(r["success"]) for _, r in runs]
        rate = sum(ok) / len(ok)
        per = []
        for name in names:
            mine = [bool(r["success"]) for d, r in runs if d == name]
            per.append(f"{sum(mine)}/{len(mine)}" if mine else "-")
        median = statistics.median(r["seconds"] - r.get("llm_load_seconds", 0.0) for _, r in runs)
        calls = statistics.median(r.get("llm_calls", 0) for _, r in runs)
        lines.append(f"| {planner} | {condition} | {sum(ok)}/{len(ok)} ({rate:.0%}) | " + " | ".join(per)
                     + f" | {median:.2f} | {calls:g} |")  # fmt: skip
        for target_planner, target_condition, lowest in TARGETS:
            if (target_planner, target_condition) == (planner, condition):
                met.append((f"{planner} {condition} success {rate:.0%} >= {lowest:.0%}", rate >= lowest))
        if planner in ("llmp", "text2motion") and condition == "general":
            met.append((f"{planner} {condition} median {median:.2f} s <= {MEDIAN_SECONDS:g} s", median <= MEDIAN_SECONDS))
    return "\n".join(lines), met


def main(argv: list[str] | None = None) -> int:
    from tamp.compare.report import write_csv
    from tamp.compare.runner import run_all

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--planners", default=LLM_PLANNERS, help=f"LLM planners (default {LLM_PLANNERS}); bfs is added")
    ap.add_argument("--conditions", default="general,base", help="of general, trained, base (default general,base)")
    ap.add_argument("--sets", default="dev,heldout", help=f"of {', '.join(SETS)} (default dev,heldout; each reported apart)")
    ap.add_argument("--domains", default="", help="comma-separated domain names (default every one of the sets)")
    ap.add_argument("--train", action="store_true", help="first run tamp train-llm on each domain (for 'trained')")
    ap.add_argument("--train-minutes", type=float, default=4.0, help="--max-minutes per train-llm run (default 4)")
    ap.add_argument("--time-limit", type=float, default=30.0, help="seconds per run (default 30)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "compare-out" / "llm_new_domains"))
    ap.add_argument("--quick", action="store_true", help="smoke run: two rows per domain")
    args = ap.parse_args(argv)
    out = Path(args.out)
    wanted = {d.strip() for d in args.domains.split(",") if d.strip()}
    sets = [s.strip() for s in args.sets.split(",") if s.strip()]
    conditions = [c.strip() for c in args.conditions.split(",") if c.strip()]
    bad = [c for c in conditions if c not in CONDITIONS] + [s for s in sets if s not in SETS]
    domains = [d for s in sets if s in SETS for d in DOMAINS[s] if not wanted or d.name in wanted]
    if bad or not domains:
        print(f"llm_new_domains: unknown condition or set {bad}, or no domain", file=sys.stderr)
        return 2
    planners = [p.strip() for p in args.planners.split(",") if p.strip() and p.strip() != "bfs"]
    if args.train:
        train(domains, out, args.train_minutes)
    if "trained" in conditions:
        missing = [d.name for d in domains if not (trained_adapter(out, d) / "adapter_config.json").is_file()]
        if missing:
            print(f"llm_new_domains: no trained adapter for {', '.join(missing)}: run with --train", file=sys.stderr)
            return 2
    all_jobs, keys = jobs(domains, planners, conditions, out, args.time_limit, args.quick)
    print(f"{len(all_jobs)} runs over {len(domains)} domains, {args.workers} workers", flush=True)
    start = time.perf_counter()
    rows = run_all(all_jobs, args.workers, lambda text: print(f"  {text} ({time.perf_counter() - start:.0f} s)",
                                                               file=sys.stderr, flush=True))  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    for row, (planner, condition, domain) in zip(rows, keys):
        row.update(condition=condition, domain=domain,
                   set=next(name for name, found in DOMAINS.items() if domain in {d.name for d in found}))  # fmt: skip
    write_csv(rows, out / "results.csv")
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    text, met = f"{len(rows)} runs, {stamp}, {time.perf_counter() - start:.0f} s\n", []
    for name in sets:
        mine = [i for i, (_, _, domain) in enumerate(keys) if domain in {d.name for d in DOMAINS[name]}]
        if mine:
            table, targets = report([rows[i] for i in mine], [keys[i] for i in mine])
            text += f"\n## {name}\n\n{table}\n"
            met += [(f"{name}: {what}", ok) for what, ok in targets]
    (out / "summary.md").write_text(text)
    print(f"\n{out}/results.csv\n{text}")
    from llm_planning import close

    return close(met, rows)


if __name__ == "__main__":
    sys.exit(main())
