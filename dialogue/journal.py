"""A session's journal on disk: one writer at a time, a header saying how to read it, facts on disk first.

A journal is appended to by exactly one `igl chat`: the process holds an exclusive `flock` on it
for as long as it writes, and a second chat (a second `--resume` of the same session) is refused
at once rather than interleaving its turns with the first one's, which would replay to a task
neither of them had.  The lock goes with the process, so a killed chat never leaves it stale.

The first line is a header, `{"session": {"version": 2, "world": "coffee"}}`: what a resume
needs to read the turns as they were meant (the world decides what "the barista" is and what the
robot asks back).  Lines a resume acts on (the teacher's turns, a change made during a run, a save
that reached the library) are `fsync`ed before anything is said about them; replies and errors
are for reading and only flushed.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import os
from pathlib import Path
from typing import IO, Any

VERSION = 2  # 1: no header, and no "saved" lines (every save is taken to have reached the library)
DURABLE = frozenset({"session", "user", "change", "saved"})  # what a resume acts on: on disk before the reply


class JournalBusy(Exception):
    """Another process holds this journal: it is being written by another `igl chat`."""

    def __init__(self, path: Path) -> None:
        super().__init__(f"{path} is held by another igl chat")
        self.path = path


class Journal:
    """An open journal this process alone writes (see the module)."""

    def __init__(self, path: Path, handle: IO[str]) -> None:
        self.path = path
        self._handle = handle

    @classmethod
    def open(cls, path: Path, header: dict[str, Any] | None = None) -> Journal:
        """Open `path` for appending (creating it) and lock it; a new journal begins with `header`.

        Raises `JournalBusy` when another process holds it, `OSError` when it cannot be opened.
        """
        handle = path.open("a", encoding="utf-8")
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as err:
            if err.errno in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK):
                handle.close()
                raise JournalBusy(path) from None
            # a file system without locks (some network mounts): write as before, unguarded
        journal = cls(path, handle)
        if header is not None and handle.tell() == 0:
            journal.write({"session": header})
        return journal

    def write(self, entry: dict[str, Any]) -> None:
        self._handle.write(json.dumps(entry, ensure_ascii=False) + "\n")
        self._handle.flush()
        if DURABLE & entry.keys():
            os.fsync(self._handle.fileno())

    def close(self) -> None:
        with contextlib.suppress(OSError):
            self._handle.close()  # closing the file releases the lock


def header_of(entries: list[dict[str, Any]]) -> dict[str, Any]:
    """The journal's header (an empty one for a journal written before headers: version 1)."""
    first = entries[0] if entries else {}
    header = first.get("session")
    return header if isinstance(header, dict) else {}


def world_id(world: str) -> str:
    """How a journal names the world: a built-in world by its name, a world file by its absolute path."""
    path = Path(world)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return str(path.resolve())
    return world
