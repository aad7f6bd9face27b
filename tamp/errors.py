"""The one exception type tamp raises for bad input, with its source position."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable


def did_you_mean(name: str, candidates: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` for names close to ``name``, else an empty string."""
    import difflib  # only when reporting an error: it is not free at start-up

    close = difflib.get_close_matches(name, sorted(set(candidates)), n=3, cutoff=0.6)
    if not close:
        return ""
    return " (did you mean " + " or ".join(repr(c) for c in close) + "?)"


@dataclass(frozen=True)
class SourcePos:
    """Where a construct starts in a source file (1-based line and column)."""

    file: str | None
    line: int
    column: int


class TampError(Exception):
    """A syntax or semantic error in user input, carrying file, line, column and message.

    ``str(error)`` gives ``FILE:LINE:COL: error: MESSAGE``; :meth:`render` adds the
    offending source line and a caret under the column.
    """

    def __init__(
        self,
        message: str,
        pos: SourcePos | None = None,
        *,
        file: str | None = None,
        source: str | None = None,
    ) -> None:
        self.message = message
        self.file = pos.file if pos is not None and pos.file else file
        self.line = pos.line if pos is not None else None
        self.column = pos.column if pos is not None else None
        self.source = source
        super().__init__(self.headline())

    def headline(self) -> str:
        if self.file is None and self.line is None:
            # Not about any input text (an unknown planner name, say): the command's own error.
            return f"tamp: error: {self.message}"
        where = self.file or "<input>"
        if self.line is not None:
            where += f":{self.line}:{self.column}"
        return f"{where}: error: {self.message}"

    def source_line(self) -> str | None:
        if self.source is None or self.line is None:
            return None
        # Lines end at "\n" only, as the parser counts them (splitlines() would also split
        # at form feeds, lone "\r" and the like, and show the wrong line).
        lines = self.source.split("\n")
        if 1 <= self.line <= len(lines):
            return lines[self.line - 1].removesuffix("\r")
        return None

    def render(self) -> str:
        """The headline, the source line and a caret (when the source is known)."""
        text = self.headline()
        line = self.source_line()
        if line is not None and self.column is not None:
            # Tabs are kept so the caret lines up under the same characters.
            pad = "".join("\t" if ch == "\t" else " " for ch in line[: self.column - 1])
            text += f"\n    {line.rstrip()}\n    {pad}^"
        return text

    def with_source(self, file: str | None, source: str) -> "TampError":
        """Attach the file name and text (used when the error was raised without them)."""
        if self.file is None:
            self.file = file
        if self.source is None:
            self.source = source
        self.args = (self.headline(),)
        return self
