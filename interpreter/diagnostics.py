"""Errors and warnings that point into the program's text like a compiler's.

Every problem the parser or the checker finds is a `Diagnostic`; a whole batch
travels as an `IGLError`, the one exception type the language layer raises
for bad input, so callers (the CLI, the chat) never see a raw lark or pydantic
error.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Literal

Severity = Literal["error", "warning"]


@dataclass(frozen=True, slots=True)
class Position:
    """1-based line and column, as editors count them."""

    line: int
    column: int


@dataclass(frozen=True, slots=True)
class Diagnostic:
    severity: Severity
    code: str
    message: str
    position: Position | None = None
    vertex: int | None = None
    notes: tuple[str, ...] = field(default=())

    def render(self, text: str | None = None, filename: str = "<input>") -> str:
        """`file:line:col: error: message`, then the line and a caret, like gcc.  A control character in a
        file name, a message or a note (a world file's names are in them) is shown as its escape."""
        from .syntax import visible

        where = visible(filename)
        if self.position is not None:
            where = f"{where}:{self.position.line}:{self.position.column}"
        out = [f"{where}: {self.severity}: {visible(self.message)}"]
        if text is not None and self.position is not None:
            out.append(excerpt(text, self.position))
        out.extend(f"  note: {visible(n)}" for n in self.notes)
        return "\n".join(out)

    def to_dict(self) -> dict[str, object]:
        return {
            "severity": self.severity,
            "code": self.code,
            "message": self.message,
            "line": self.position.line if self.position else None,
            "column": self.position.column if self.position else None,
            "vertex": self.vertex,
        }


@lru_cache(maxsize=4)
def _line_starts(text: str) -> tuple[int, ...]:
    """Where each line begins, counting lines as the parser does (at "\\n" only, so a form feed, U+2028 or a
    lone CR inside a line does not shift the excerpt).  Cached: a file with 90,000 errors is split once."""
    return (0, *(m.end() for m in re.finditer("\n", text)))


def excerpt(text: str, position: Position, width: int = 100) -> str:
    """The source line holding `position` with a caret under the column.

    Long lines (a one-line million-vertex program) are cut to a window around
    the column so that a message stays readable; characters a terminal would
    act on are shown as "·", one column each, so the caret stays in place.
    """
    starts = _line_starts(text)
    index = min(max(position.line - 1, 0), len(starts) - 1)
    end = starts[index + 1] - 1 if index + 1 < len(starts) else len(text)
    col = max(position.column - 1, 0)
    begin = starts[index]
    start = 0
    if end - begin > width:
        start = max(0, min(col - width // 2, end - begin - width))
    line = text[begin + start: min(end, begin + start + width)]
    line = "".join(" " if ch == "\t" else ch if ch.isprintable() else "·" for ch in line)
    prefix = f"{position.line:>5} | "
    return f"{prefix}{line}\n{' ' * (len(prefix) - 2)}| {' ' * (col - start)}^"


def position_of_offset(text: str, offset: int) -> Position:
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return Position(line, column)


class IGLError(Exception):
    """Bad input for the language layer: one or more diagnostics, all errors first."""

    def __init__(self, diagnostics: list[Diagnostic] | Diagnostic, text: str | None = None,
                 filename: str = "<input>") -> None:
        self.diagnostics = [diagnostics] if isinstance(diagnostics, Diagnostic) else list(diagnostics)
        self.text = text
        self.filename = filename
        super().__init__(self.render())

    def render(self) -> str:
        return "\n".join(d.render(self.text, self.filename) for d in self.diagnostics)

    @property
    def position(self) -> Position | None:
        return self.diagnostics[0].position if self.diagnostics else None
