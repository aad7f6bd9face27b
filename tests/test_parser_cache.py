"""The built parser is cached only where no other user can plant a pickle (issue: lark PR #1628)."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

from tamp.lang.parser import GRAMMAR, parser_cache_file


def test_the_cache_lives_in_a_folder_closed_to_others(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    path = Path(parser_cache_file(GRAMMAR.read_text()))
    assert path.parent == tmp_path / "tamp" / "lark"
    assert stat.S_IMODE(path.parent.stat().st_mode) & 0o077 == 0
    assert not str(path).startswith(tempfile.gettempdir() + os.sep + ".lark_cache")


def test_no_cache_in_a_folder_others_may_write(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "tamp").mkdir(mode=0o777)
    os.chmod(tmp_path / "tamp", 0o777)  # e.g. made by someone else, or world-writable
    assert parser_cache_file(GRAMMAR.read_text()) is False


def test_parsing_writes_nothing_to_the_shared_temp_folder(tmp_path):
    shared = tmp_path / "shared-tmp"
    shared.mkdir()
    env = {**os.environ, "TMPDIR": str(shared), "XDG_CACHE_HOME": str(tmp_path / "cache")}
    code = "import tamp; tamp.load_domain('domains/blocks/domain.pddl')"
    root = Path(__file__).resolve().parents[1]
    subprocess.run([sys.executable, "-c", code], check=True, env=env, cwd=root)
    assert list(shared.iterdir()) == []
    assert list((tmp_path / "cache" / "tamp" / "lark").glob("pddl-*.lark"))  # the cache is used
