"""The malformed-input corpus in ``tests/data/malformed/``: every file must fail with a
:class:`tamp.TampError` at exactly the position and with the message its header states.

Corpus conventions:

* ``_*.pddl`` are *valid* domains that problem files are checked against
  (``_domain.pddl``: untyped domain ``corpus``; ``_typed_domain.pddl``: typed domain
  ``typed-corpus``). Every other ``*.pddl`` file is malformed.
* Line 1 of a malformed file is ``; expect: LINE:COL: MESSAGE-SUBSTRING``; LINE and COL
  are 1-based, refer to that same file, and count a tab as one column.
* Files named ``problem-*.pddl`` are loaded with :func:`tamp.load_problem` against the
  domain file named by an optional ``; domain: FILE`` comment in the first lines
  (default ``_domain.pddl``); all other files with :func:`tamp.load_domain`.
* Files with ``crlf`` in their name have CRLF line ends (kept by ``.gitattributes``).
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

import tamp
from tamp import TampError

CORPUS = Path(__file__).resolve().parent / "data" / "malformed"
_EXPECT = re.compile(r"^; expect: (\d+):(\d+): (.+?)\s*$")
_DOMAIN = re.compile(r"^;\s*domain:\s*(\S+)\s*$")


def _malformed() -> list[Path]:
    return sorted(p for p in CORPUS.glob("*.pddl") if not p.name.startswith("_"))


def _lines(path: Path) -> list[str]:
    return path.read_bytes().decode("utf-8").replace("\r\n", "\n").split("\n")


def _expectation(path: Path) -> tuple[int, int, str]:
    match = _EXPECT.match(_lines(path)[0])
    assert match, f"{path.name}: line 1 must be '; expect: LINE:COL: MESSAGE'"
    return int(match.group(1)), int(match.group(2)), match.group(3)


def _domain_file(path: Path) -> Path:
    for line in _lines(path)[:3]:
        match = _DOMAIN.match(line)
        if match:
            return CORPUS / match.group(1)
    return CORPUS / "_domain.pddl"


def _load(path: Path) -> None:
    if path.name.startswith("problem-"):
        tamp.load_problem(path, tamp.load_domain(_domain_file(path)))
    else:
        tamp.load_domain(path)


def test_corpus_is_large_enough():
    assert len(_malformed()) >= 30


@pytest.mark.parametrize("name", ["_domain.pddl", "_typed_domain.pddl"])
def test_corpus_domains_are_valid(name):
    tamp.load_domain(CORPUS / name)


def test_crlf_files_have_crlf_line_ends():
    crlf = [p for p in _malformed() if "crlf" in p.name]
    assert crlf
    for path in crlf:
        raw = path.read_bytes()
        assert raw.count(b"\r\n") == raw.count(b"\n") > 2, f"{path.name} lost its CRLF line ends"


@pytest.mark.parametrize("path", _malformed(), ids=lambda p: p.stem)
def test_malformed_file(path: Path):
    line, column, substring = _expectation(path)
    with pytest.raises(TampError) as info:
        _load(path)
    err = info.value
    assert (err.line, err.column) == (line, column), f"{err}"
    assert substring in err.message
    assert err.file == str(path)
    assert str(err).startswith(f"{path}:{line}:{column}: error: ")
    # The rendering shows that source line and a caret under the column.
    headline, source, caret = err.render().split("\n")
    assert headline == str(err)
    assert source == "    " + _lines(path)[line - 1].rstrip()
    assert caret.endswith("^") and len(caret) == 4 + column


_CLI_CASES = [
    ("syntax-eof-unbalanced.pddl", None),
    ("syntax-unknown-field.pddl", None),
    ("syntax-crlf.pddl", None),
    ("domain-tabs.pddl", None),
    ("req-fluents.pddl", None),
    ("problem-typed-wrong-type-init.pddl", "_typed_domain.pddl"),
    ("problem-undefined-predicate-init.pddl", "_domain.pddl"),
]


@pytest.mark.parametrize(("name", "domain"), _CLI_CASES, ids=[c[0] for c in _CLI_CASES])
def test_cli_check_reports_error(name: str, domain: str | None):
    path = CORPUS / name
    line, column, substring = _expectation(path)
    files = ([str(CORPUS / domain)] if domain else []) + [str(path)]
    proc = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "check", *files], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.splitlines()
    prefix = f"{path}:{line}:{column}: error: "
    heads = [i for i, text in enumerate(lines) if text.startswith(prefix)]
    assert len(heads) == 1, proc.stderr
    i = heads[0]
    assert substring in lines[i]
    assert lines[i + 1] == "    " + _lines(path)[line - 1].rstrip()
    assert lines[i + 2].endswith("^") and len(lines[i + 2]) == 4 + column
