"""Local language model (SmolLM2-135M-Instruct, CPU): load and scoring times in one run.

Measures: the cold load (GGUF de-quantised and converted into a fresh cache folder) against
the cached load (the converted safetensors), then, for threads 1 and 2, scoring N options
(default 20) after a ~300-token prompt in one batched call against one call per option.
Then times real SayCan planning steps on TableEnv task 1 (prompt, scoring every grounded
skill, geometric check of the choice). Ends by saying whether the target holds: 20 options
of a 300-token prompt in under 1 s on 2 cores (batched, 2 threads).

    python benchmarks/llm.py                 # ~1 minute: includes one cold conversion (~20 s)
    python benchmarks/llm.py --no-cold       # skip the cold conversion
    python benchmarks/llm.py --repeat 5 --options 20 --prompt-tokens 300
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

# Idle OpenMP threads sleep instead of spinning: on a loaded machine spinning threads made
# 2-thread scoring ~10x slower than 1 thread. Read once, when torch starts, so set it first.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tamp.llm.backends import local as local_module  # noqa: E402
from tamp.llm.backends.local import LocalModel, resolve_dtype  # noqa: E402

SCENE = ("The robot stands in front of a table. On the table there are a red box, a blue box, a green box, a "
         "yellow box and an L-shaped hook. A rack stands at the far end of the table, out of the robot's reach. "
         "The red box is on the rack. The blue box is on the green box. The yellow box is next to the hook. ")  # fmt: skip
SKILLS = ["pick(hook)", "pick(red_box)", "pick(blue_box)", "pick(green_box)", "pick(yellow_box)",
          "place(hook, table)", "place(blue_box, table)", "place(yellow_box, rack)", "place(green_box, rack)",
          "pull(red_box, hook)", "push(red_box, hook, rack)", "stack(blue_box, yellow_box)",
          "stack(yellow_box, green_box)", "unstack(blue_box, green_box)",
          "pick(red_box) then place(red_box, table)", "pull(hook, red_box)", "place(red_box, blue_box)",
          "stack(red_box, yellow_box)", "push(blue_box, hook, rack)", "wait()"]  # fmt: skip


def make_prompt(model: LocalModel, tokens: int) -> str:
    text = "Instructions: choose the robot's next skill so that the red box ends up on the table.\n"
    words = (SCENE * (tokens // 8)).split(" ")
    body = []
    while model.count_tokens(text + " ".join(body)) < tokens - 12:
        body.append(words[len(body)])
    return text + " ".join(body) + "\nSkills done so far: none.\nThe next skill is:"


def median_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        fn()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def planning_steps(threads: list[int], dtypes: list[str], steps: int = 4) -> None:
    """Real SayCan steps on TableEnv task 1: prompt building, scoring every grounded skill,
    and the geometric check of the chosen one, per step."""
    import tamp
    import tamp.llm.planners  # noqa: F401  (registers saycan)

    root = Path(__file__).resolve().parents[1] / "domains" / "tableenv"
    domain = tamp.load_domain(str(root / "domain.pddl"))
    problem = tamp.load_problem(str(root / "problems" / "task1-all-on-rack.pddl"), domain, seed=0)
    print(f"\n== SayCan planning steps on TableEnv task1 ({steps} steps, seed 0) ==")
    print(f"{'dtype':>9} {'threads':>7} {'options/step':>12} {'prompt tokens':>13} {'LLM s/step':>10} {'step s':>7}")
    for dtype in dtypes:
        model = LocalModel(dtype=dtype)
        for t in threads:
            model.threads = t
            model.clear_prefix_cache()
            plan = tamp.plan(problem, "saycan", backend=model, seed=0, max_steps=steps)
            llm, trace = plan.stats["llm"], plan.stats["llm"]["trace"]
            n = max(llm["score_calls"], 1)
            options = sum(step["options"] for step in trace) / max(len(trace), 1)
            print(f"{dtype:>9} {t:>7} {options:>12.1f} {llm['prompt_tokens'] / n:>13.0f} {llm['seconds'] / n:>10.3f} "
                  f"{llm['seconds_total'] / n:>7.3f}")  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--options", type=int, default=20)
    parser.add_argument("--prompt-tokens", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=3, help="median of this many runs")
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--dtypes", nargs="+", default=["float32", "bfloat16"], choices=["float32", "bfloat16"],
                        help="precisions to time (bfloat16 is fast only on CPUs with AMX or AVX512-BF16)")
    parser.add_argument("--no-cold", action="store_true", help="skip the cold GGUF conversion")
    args = parser.parse_args(argv)

    print("== load ==")
    if not args.no_cold:
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp) / "smollm2"
            started = time.perf_counter()
            LocalModel(cache_dir=str(folder))
            print(f"cold (GGUF -> float32 safetensors, then load): {time.perf_counter() - started:6.2f} s")
            local_module._LOADED.clear()
    started = time.perf_counter()
    model = LocalModel()  # the default cache; converts once if it is not there yet
    first = time.perf_counter() - started
    local_module._LOADED.clear()
    started = time.perf_counter()
    model = LocalModel()
    again = time.perf_counter() - started
    print(f"cached (converted safetensors; first load in this run {first:.2f} s): {again:6.2f} s")

    prompt = make_prompt(model, args.prompt_tokens)
    options = [" " + s for s in (SKILLS * (args.options // len(SKILLS) + 1))[: args.options]]
    n_prompt = model.count_tokens(prompt)
    n_option = sum(model.count_tokens(prompt + o) - n_prompt for o in options) / len(options)
    print(f"\n== scoring {len(options)} options (~{n_option:.1f} tokens each) after a {n_prompt}-token prompt, "
          f"median of {args.repeat} ==")  # fmt: skip
    print("cold: the prompt's key/value cache is cleared before every call; warm: the same prompt was scored")
    print("before (the kept prefix); one-at-a-time: 20 calls of one option each (cold first call, then warm).")
    print(f"{'dtype':>9} {'threads':>7} {'batched cold s':>15} {'per option ms':>14} {'batched warm s':>15} "
          f"{'one-at-a-time s':>16} {'speed-up':>9}")  # fmt: skip
    results = {}
    for dtype in args.dtypes:
        model = LocalModel(dtype=dtype)

        def cold():
            model.clear_prefix_cache()
            model.score(prompt, options)

        def singles():
            model.clear_prefix_cache()
            for o in options:
                model.score(prompt, [o])

        for threads in args.threads:
            model.threads = threads
            model.score(prompt, options[:2])  # warm-up
            batched = median_time(cold, args.repeat)
            warm = median_time(lambda: model.score(prompt, options), args.repeat)
            single = median_time(singles, max(1, args.repeat // 2))
            results[dtype, threads] = batched
            print(f"{dtype:>9} {threads:>7} {batched:>15.3f} {1000 * batched / len(options):>14.1f} {warm:>15.3f} "
                  f"{single:>16.3f} {single / batched:>8.1f}x")  # fmt: skip

    planning_steps(args.threads, args.dtypes)

    target_threads = 2 if 2 in args.threads else max(args.threads)
    print(f"\ntarget: {len(options)} options of a {n_prompt}-token prompt in < 1 s on {target_threads} cores "
          "(batched, cold prompt):")  # fmt: skip
    for dtype in args.dtypes:
        seconds = results[dtype, target_threads]
        print(f"  {dtype:>9}: {'HOLDS' if seconds < 1.0 else 'MISSED'} ({seconds:.3f} s)")
    print(f"  the default (dtype=auto) is {resolve_dtype('auto')} on this CPU")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
