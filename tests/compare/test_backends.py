"""``tamp compare --backend``: Ray gives the process backend's rows; dead workers are retried.

The crashing planner is a real plugin: a module and its ``tamp.planners`` entry point
(a ``.dist-info`` folder) on the workers' path, which they import as any plugin package.
It kills its own worker process (``os._exit``) the first ``times`` runs, counted in a
marker file, and plans with bfs after that.
"""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tamp.compare.backends import BACKENDS, ProcessBackend, RayBackend, backend
from tamp.compare.runner import Job, run_all, run_job

ROOT = Path(__file__).resolve().parents[2]
BLOCKS = ROOT / "domains" / "blocks"
PROBLEMS = [str(BLOCKS / "problems" / "tower3.pddl"), str(BLOCKS / "problems" / "stack3.pddl")]
TIMES = ("seconds", "llm_load_seconds")  # wall time differs between any two runs

PLUGIN = '''
import os
from pathlib import Path

import tamp


@tamp.register_planner("test-crash")
def crash(problem, marker, times=1, time_limit=None):
    path = Path(marker)
    done = int(path.read_text()) if path.exists() else 0
    if done < times:
        path.write_text(str(done + 1))
        os._exit(3)  # the worker process dies mid-run: no row, no exception
    return tamp.plan(problem, "bfs")
'''


def _compare(*args, code: str = ""):
    run = f"{code}\nimport sys\nfrom tamp.compare.cli import main\nsys.exit(main(sys.argv[1:]))"
    return subprocess.run([sys.executable, "-c", run, *args], capture_output=True, text=True, timeout=120)


def _rows(path: Path) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in TIMES} for r in csv.DictReader(open(path))]


@pytest.fixture(scope="module")
def plugin(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("plugins")
    (folder / "tamp_crashplug.py").write_text(PLUGIN)
    info = folder / "tamp_crashplug-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: tamp-crashplug\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[tamp.planners]\ntest-crash = tamp_crashplug:crash\n")
    return folder


def crash_jobs(tmp_path: Path) -> list[Job]:
    domain = str(BLOCKS / "domain.pddl")
    once = f"test-crash:marker={tmp_path / 'once'}:times=1"
    always = f"test-crash:marker={tmp_path / 'always'}:times=99"
    return [Job(PROBLEMS[1], domain, planner, 0, 30.0) for planner in (once, always, "bfs")]


def check_crash_rows(rows: list[dict], tmp_path: Path) -> None:
    once, always, bfs = rows
    assert once["success"] is True and once["error"] == "" and once["length"] == 6
    assert (tmp_path / "once").read_text() == "1"  # died once, then ran again
    assert always["success"] is False and always["status"] == "error" and always["verdict"] == "error"
    assert "3 attempts" in always["error"] and (tmp_path / "always").read_text() == "3"  # 1 + --retries 2
    assert bfs["success"] is True  # its worker, beside the dying ones, is not charged


def test_lookup():
    assert list(BACKENDS) == ["process", "ray"]
    assert isinstance(backend("process", run_job, 2), ProcessBackend)
    with pytest.raises(ValueError, match="unknown backend"):
        backend("nosuch", run_job)


def test_process_backend_retries_dead_workers(tmp_path, plugin, monkeypatch):
    monkeypatch.syspath_prepend(str(plugin))  # spawned workers start with this process's sys.path
    rows = run_all(crash_jobs(tmp_path), workers=2, progress=lambda _: None, retries=2)
    check_crash_rows(rows, tmp_path)
    assert "exit code 3" in rows[1]["error"]


def test_ray_rows_match_process_rows(tmp_path):
    pytest.importorskip("ray")
    args = [*PROBLEMS, "--planners", "bfs,gbfs", "--seeds", "2", "--workers", "2", "--time-limit", "30"]
    process = _compare(*args, "--out", str(tmp_path / "process"))
    ray = _compare(*args, "--backend", "ray", "--out", str(tmp_path / "ray"))
    assert process.returncode == 0 and ray.returncode == 0, process.stderr + ray.stderr
    expected = _rows(tmp_path / "process" / "results.csv")
    assert len(expected) == 2 * 2 * 2 and all(r["success"] == "True" for r in expected)
    assert _rows(tmp_path / "ray" / "results.csv") == expected
    assert (tmp_path / "ray" / "results.md").read_text().count("100%") == 4


def test_ray_backend_retries_crashed_workers_and_joins_a_cluster(tmp_path, plugin, monkeypatch):
    ray = pytest.importorskip("ray")
    # Ray's workers are started by its raylet, which inherits this environment: the plugin's path.
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(plugin), os.environ.get("PYTHONPATH", "")]))
    cluster = ray.init(address="local", num_cpus=2, include_dashboard=False)
    try:
        rows = run_all(crash_jobs(tmp_path), workers=2, progress=lambda _: None, backend=RayBackend.name, retries=2)
        # tamp compare --address: another driver joins this running cluster, and leaves it running
        joined = _compare(PROBLEMS[1], "--planners", "bfs", "--seeds", "2", "--backend", "ray",
                          "--address", cluster.address_info["address"], "--out", str(tmp_path / "joined"))  # fmt: skip
        assert ray.is_initialized() and ray.cluster_resources().get("CPU") == 2
    finally:
        ray.shutdown()
    check_crash_rows(rows, tmp_path)
    assert "WorkerCrashedError" in rows[1]["error"]
    assert joined.returncode == 0, joined.stderr
    assert [(r["seed"], r["success"]) for r in _rows(tmp_path / "joined" / "results.csv")] == [("0", "True"), ("1", "True")]


def test_without_ray_exits_2_with_the_install_line(tmp_path):
    block = "import sys; sys.modules['ray'] = None  # as if Ray were not installed"
    done = _compare(PROBLEMS[1], "--planners", "bfs", "--backend", "ray", "--out", str(tmp_path), code=block)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.strip().count("\n") == 0 and "pip install ray" in done.stderr
    assert not (tmp_path / "results.csv").exists()


def test_process_backend_never_imports_ray(tmp_path):
    check = "import atexit, sys; atexit.register(lambda: print('ray imported' if 'ray' in sys.modules else 'no ray'))"
    done = _compare(PROBLEMS[1], "--planners", "bfs", "--workers", "1", "--backend", "process",
                    "--out", str(tmp_path), code=f"{check}\nimport tamp")  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().endswith("no ray")
    usage = _compare("--help").stdout
    assert "--backend {process,ray}" in usage and "--resume" in usage and "--retries N" in usage
