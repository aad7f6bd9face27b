"""The LLM planners need no network: one TableEnv task planned with the shipped adapter in a
network namespace of its own (``unshare -n``: no interface but loopback), through the CLI."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"


def _isolated() -> list[str]:
    """The command prefix that cuts the network off, or a skip naming why it cannot be had."""
    unshare = shutil.which("unshare")
    for prefix in ([unshare, "-n"], [unshare, "-rn"]) if unshare else ():
        if subprocess.run([*prefix, "true"], capture_output=True).returncode == 0:
            return prefix
    pytest.skip("unshare -n is not permitted here: no network namespace can be made")


def test_llmp_plans_offline_with_the_shipped_adapter(tmp_path):
    assert (TABLEENV / "llm" / "adapter" / "adapter_config.json").is_file(), "the trained adapter is not committed"
    prefix = _isolated()
    out = tmp_path / "plan.json"
    cmd = [*prefix, sys.executable, "-m", "tamp.cli", "plan", str(TABLEENV / "domain.pddl"),
           str(TABLEENV / "problems" / "task3-three-to-rack.pddl"), "--planner", "llmp", "--seed", "0", "--json", str(out)]  # fmt: skip
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "TRANSFORMERS_OFFLINE": "1"}
    env.pop("TAMP_LLM_ADAPTER", None)
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Traceback" not in done.stderr
    data = json.loads(out.read_text())
    llm = data["stats"]["llm"]
    assert data["solved"] and llm["adapter"] and Path(llm["adapter"]).name == "adapter"
    assert llm["rejected_by_kind"].get("malformed", 0) == 0
