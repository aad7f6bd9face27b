"""docs/tutorial.md, run as a user follows it: in order, from an empty temporary folder.

A block whose first line is ``; file: PATH`` or ``# file: PATH`` is written to that file;
every other ``bash`` block runs line by line in one shell session (so ``export`` carries on),
and every other ``python`` block runs as a script. Slow steps run smaller: one seed, and a
two-step training on a few sampled instructions instead of ``--max-minutes``.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TUTORIAL = ROOT / "docs" / "tutorial.md"
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.M | re.S)
FILE = re.compile(r"^[;#] file: (\S+)\n")
SMALLER = [(re.compile(r"--seeds \d+"), "--seeds 1"),
           (re.compile(r"--max-minutes \d+"), "--steps 2 --examples 6 --held-out 2 --phrasings 1")]  # fmt: skip


def blocks() -> list[tuple[str, str]]:
    return FENCE.findall(TUTORIAL.read_text())


def script() -> str:
    """The tutorial as one shell script: files written, commands run, Python blocks run."""
    lines = ["set -e"]
    for index, (lang, body) in enumerate(blocks()):
        if (named := FILE.match(body)) is not None:
            lines += [f"mkdir -p \"$(dirname '{named.group(1)}')\"", f"cat > '{named.group(1)}' <<'TUTORIAL_EOF'",
                      body.rstrip("\n"), "TUTORIAL_EOF"]  # fmt: skip
        elif lang == "bash":
            for line in body.splitlines():
                for pattern, smaller in SMALLER:
                    line = pattern.sub(smaller, line)
                lines.append(re.sub(r"^tamp ", f"'{sys.executable}' -m tamp.cli ", line))
        elif lang == "python":
            lines += [f"cat > block{index}.py <<'TUTORIAL_EOF'", body.rstrip("\n"), "TUTORIAL_EOF",
                      f"'{sys.executable}' block{index}.py"]  # fmt: skip
    return "\n".join(lines) + "\n"


def test_the_tutorial_writes_files_and_runs_commands_and_python():
    kinds = [lang for lang, body in blocks() if not FILE.match(body)]
    assert sum(1 for _, body in blocks() if FILE.match(body)) == 3 and "bash" in kinds and "python" in kinds


def test_the_tutorial_runs_from_an_empty_folder(tmp_path):
    (tmp_path / "tutorial.sh").write_text(script())
    out = subprocess.run(["bash", "tutorial.sh"], cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-3000:]
    assert "Traceback" not in out.stderr
    assert "(drop red tray)" in out.stdout and "plan valid" in out.stdout and "True [" in out.stdout
    assert (tmp_path / "trays" / "llm" / "adapter" / "adapter_config.json").is_file()
    assert "llmp" in (tmp_path / "compare-trays" / "results.csv").read_text()
    assert (tmp_path / "compare-trays" / "results.png").stat().st_size > 0
