"""The README's commands and Python, run as a user runs them: from a fresh temporary folder
that has only the repository's ``domains/`` beside it (the set-up block is CI's own job, and
a line with a placeholder such as ``DOMAIN_DIR`` is a synopsis, not a command)."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.M | re.S)
PLACEHOLDER = re.compile(r"\b[A-Z][A-Z_]*[A-Z]\b")  # DOMAIN_DIR, PROBLEM


def blocks(kind: str) -> list[str]:
    return [body for lang, body in FENCE.findall((ROOT / "README.md").read_text()) if lang == kind]


def commands() -> list[str]:
    """The ``tamp`` command lines of the README's bash blocks, continuations joined."""
    out = []
    for body in blocks("bash"):
        if "pip install" in body:
            continue  # the set-up commands: CI runs them on a fresh clone (.ci/run)
        for line in body.replace("\\\n", " ").splitlines():
            line = line.split(" #")[0].strip()
            if line.startswith("tamp ") and not PLACEHOLDER.search(line):
                out.append(line)
    return out


@pytest.fixture
def fresh(tmp_path) -> Path:
    (tmp_path / "domains").symlink_to(ROOT / "domains", target_is_directory=True)
    return tmp_path


def test_the_readme_has_commands_and_python():
    assert len(commands()) >= 4 and blocks("python")


@pytest.mark.parametrize("line", commands(), ids=lambda line: "-".join([line.split()[1], *line.split("--planner ")[1:2]]).split()[0])
def test_each_readme_command_runs(line, fresh):
    # one seed where the README asks for more: the command and its output files are what is checked
    line = re.sub(r"--seeds \d+", "--seeds 1", line)
    words = shlex.split(line)
    command = shlex.quote(sys.executable) + " -m tamp.cli" + line[len("tamp"):]  # through a shell: globs expand
    out = subprocess.run(command, shell=True, cwd=fresh, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, f"$ {line}\n{out.stderr[-2000:]}"
    assert "Traceback" not in out.stderr
    for flag in ("--json", "--render", "--out"):  # what the command says it writes is there
        if flag in words:
            written = fresh / words[words.index(flag) + 1]
            assert written.exists() and (written.is_dir() or written.stat().st_size > 0), written


@pytest.mark.parametrize("index", range(len(blocks("python"))))
def test_each_readme_python_block_runs(index, fresh):
    out = subprocess.run([sys.executable, "-c", blocks("python")[index]], cwd=fresh, capture_output=True, text=True,
                         timeout=600)  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip(), "the block prints what it shows"
