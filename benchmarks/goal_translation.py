"""Goal translation on the instruction suites: are the model's predicted goal sets right?

For every row of ``domains/*/eval/instructions.tsv`` (or the files given), the local model
(with the domain's adapter, as the planners load it) decodes goal sets exactly as text2motion
and llmp do (:func:`tamp.llm.planners.decoding.predict_goal_sets`: structured decoding, ranked by
expected success, sets that already hold last). Each set is then labelled by a symbolic
oracle: breadth-first search (no geometry) plans to a state where the set holds, and the
row's formal goal is checked on that plan (``tamp.validate``). The planners never read the
formal goal; only this label does.

This separates the model's errors from the planners': a planner run that fails although the
first set is right failed in planning or verification; a row where no set among the top k
is right cannot be solved by planning to predicted sets, whatever the search does.

Prints per family: rows, *first right* (the set the planners aim at first), and *any right*
(recall at k: some decoded set is right), then the rows where no set is right.

    python benchmarks/goal_translation.py                       # both suites, beam 2, top 3 (the planners' defaults)
    python benchmarks/goal_translation.py --beam 3 --top 5      # a wider decoding
    python benchmarks/goal_translation.py --only te-n2,bl-l1 --json out.json
    python benchmarks/goal_translation.py --heldout DATA.jsonl --domain domains/blocks   # held-out template data
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import tamp  # noqa: E402
from tamp.compare.suite import Family, check_row, load_templates, read_suite  # noqa: E402
from tamp.llm.planners.common import Run  # noqa: E402
from tamp.llm.planners.decoding import MISS_COST, goal_formula, predict_goal_sets  # noqa: E402
from tamp.planning import PLANNERS  # noqa: E402
from tamp.validate import validate  # noqa: E402

SUITES = sorted(ROOT.glob("domains/*/eval/instructions.tsv"))


def right(problem, goal_set: frozenset, time_limit: float, forbidden: frozenset = frozenset()) -> tuple[bool, int]:
    """Whether planning to ``goal_set`` (symbolic BFS; ``forbidden`` atoms kept false) reaches
    ``problem``'s formal goal, and the plan's length."""
    symbolic = dataclasses.replace(problem, initial_scene=None)
    target = dataclasses.replace(symbolic, goal=goal_formula(goal_set, forbidden))
    found = PLANNERS.get("bfs")(target, time_limit=time_limit)
    return bool(found.solved) and validate(symbolic, found.steps).valid, len(found.steps)


def translate(problem, row_id: str, family: str, goal: str, seed: int, decode: dict) -> dict:
    """One instruction's decoded sets (``decode``: :func:`predict_goal_sets`'s options), each
    labelled against ``problem``'s formal goal (printed as it goes)."""
    start = time.perf_counter()
    run = Run(problem, "text2motion", "local", seed, None)
    decoded = predict_goal_sets(run, **decode)
    now = set(run.root().relations(run.problem, run.symbolic))
    sets = []
    for goal_set, score, value in zip(decoded.sets, decoded.scores, decoded.values):
        ok, length = right(problem, goal_set, time_limit=20.0, forbidden=decoded.forbidden)
        sets.append({"atoms": sorted(run.vocab.atom_surface(a) for a in goal_set), "score": round(score, 4),
                     "expected_success": round(value, 4), "holds_initially": goal_set <= now,
                     "right": ok, "plan_length": length})  # fmt: skip
    mark = "first" if sets and sets[0]["right"] else ("later" if any(s["right"] for s in sets) else "none")
    print(f"{row_id:7s} {mark:5s} {' | '.join(', '.join(s['atoms']) for s in sets)}", flush=True)
    return {"id": row_id, "family": family, "instruction": problem.instruction, "goal": goal,
            "model": run.llm.model.model_id, "sets": sets, "seconds": round(time.perf_counter() - start, 2)}  # fmt: skip


def translate_file(path: Path, only: set[str], seed: int, decode: dict) -> list[dict]:
    suite = read_suite(path)
    templates = load_templates(suite, seed=seed)
    return [translate(check_row(suite, row, templates[row.scene]), row.id, row.family.value, row.goal, seed, decode)
            for row in suite.rows if not only or row.id in only]  # fmt: skip


def translate_heldout(domain_dir: Path, path: Path, seed: int, decode: dict) -> list[dict]:
    """The held-out goal-set examples of a ``tamp train-llm`` data file (held-out phrasings and
    aliases, on scenes of their own: what training never sees), each scene loaded with its
    seed and its gold atoms as the formal goal. A development set for decoding choices that
    is not the suites."""
    from tamp.lang import load_domain, load_problem
    from tamp.llm.planners.parsing import Rejection, Vocabulary
    from tamp.llm.train.data import load

    domain = load_domain(domain_dir / "domain.pddl")
    rows = []
    for i, e in enumerate(x for x in load(path).heldout if x.kind == "goals"):
        problem = load_problem(domain_dir / "problems" / f"{e.scene}.pddl", domain, seed=e.seed)
        vocab = Vocabulary(problem)
        atoms = [vocab.parse_atom(a) for a in e.gold]
        bad = next((a for a in atoms if isinstance(a, Rejection)), None)
        if bad is not None:
            raise SystemExit(f"{path}: {e.instruction!r}: gold atom {bad.text!r}: {bad.reason}")
        goal = goal_formula(frozenset(atoms))
        problem = dataclasses.replace(problem, instruction=e.instruction, goal=goal)
        family = next(f.value for f in Family if f.value.split("-")[0] in e.saycan)
        rows.append(translate(problem, f"h{i}", family, str(goal), seed, decode))
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("suites", nargs="*", type=Path, default=SUITES, help="suite files (default: every domain's)")
    parser.add_argument("--beam", type=int, default=2, help="goal decoding beam (the planners' default: 2)")
    parser.add_argument("--top", type=int, default=3, help="goal sets decoded (the planners' default top_k: 3)")
    parser.add_argument("--seed", type=int, default=0, help="scene seed (default 0)")
    parser.add_argument("--miss-cost", type=float, default=MISS_COST,
                        help=f"nats per named object a set leaves out (the planners' default: {MISS_COST:g})")
    parser.add_argument("--no-copy-atoms", action="store_true",
                        help="do not take the atoms an instruction writes out, its counts or the objects it lists as "
                             "constraints (the planners do)")
    parser.add_argument("--only", default="", help="comma-separated row ids")
    parser.add_argument("--heldout", type=Path, metavar="FILE",
                        help="instead of the suites: the held-out goal-set examples of this train-llm data file")
    parser.add_argument("--domain", type=Path, help="with --heldout: the domain folder the file was made for")
    parser.add_argument("--json", type=Path, help="write every row's decoded sets and labels here")
    args = parser.parse_args(argv)
    from tamp.llm.backends.platform import describe, summary

    print(f"environment: {summary(describe())}")
    print(f"decoding: beam {args.beam}, top {args.top}, miss cost {args.miss_cost:g}, "
          f"written-out atoms, counts and lists {'ignored' if args.no_copy_atoms else 'required'}, "
          f"scene seed {args.seed}")
    decode = {"beam": args.beam, "top": args.top, "miss_cost": args.miss_cost, "copy_atoms": not args.no_copy_atoms}
    only = {s for s in args.only.split(",") if s}
    started = time.perf_counter()
    if args.heldout is not None:
        if args.domain is None:
            parser.error("--heldout needs --domain")
        rows = translate_heldout(args.domain, args.heldout, args.seed, decode)
    else:
        rows = [r for path in args.suites for r in translate_file(path, only, args.seed, decode)]
    print(f"\n{len(rows)} rows in {time.perf_counter() - started:.0f} s")
    print(f"{'family':14s} {'rows':>4s} {'first right':>12s} {f'any of {args.top} right':>16s}")
    for family in [*Family, None]:
        chosen = [r for r in rows if family is None or r["family"] == family.value]
        if not chosen:
            continue
        first = sum(bool(r["sets"]) and r["sets"][0]["right"] for r in chosen)
        anyone = sum(any(s["right"] for s in r["sets"]) for r in chosen)
        name = "all" if family is None else family.value
        print(f"{name:14s} {len(chosen):4d} {first:5d} ({first / len(chosen):4.0%}) {anyone:8d} ({anyone / len(chosen):4.0%})")
    missed = [r["id"] for r in rows if not any(s["right"] for s in r["sets"])]
    print(f"no right set ({len(missed)}): {' '.join(missed) or '-'}")
    if args.json:
        args.json.write_text(json.dumps({"beam": args.beam, "top": args.top, "rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
