"""The argument parser every ``tamp`` command uses: usage errors exit 2, never a traceback."""

from __future__ import annotations

import argparse
import sys

EXIT_OK, EXIT_FAIL, EXIT_INPUT = 0, 1, 2


class Parser(argparse.ArgumentParser):
    def error(self, message: str):
        self.print_usage(sys.stderr)
        self.exit(EXIT_INPUT, f"tamp: error: {message}\n")


def input_error(message: str) -> int:
    """Print a bad-input line (``tamp: error: MESSAGE``) on stderr; the exit code for it."""
    print(f"tamp: error: {message}", file=sys.stderr)
    return EXIT_INPUT


def command_line(words: list[str], args, names: list[str]) -> str:
    """The shell command that repeats a run: ``words`` (``["tamp", "demos", DIR]``), then each
    option in ``names`` that is set on ``args`` (a true flag bare, other values with their value)."""
    import shlex

    parts = list(words)
    for name in names:
        value = getattr(args, name)
        flag = "--" + name.replace("_", "-")
        if value is True:
            parts.append(flag)
        elif value not in (None, False):
            parts += [flag, str(value)]
    return shlex.join(parts)
