"""Files and standard input as every command meets them: what went wrong said the way a person would.

A person who sees "cannot read" goes looking for a missing file; one who sees "cannot write" looks at
the disk, the permissions, the folder.  So a write that fails is a `WriteError` (an `OSError`, so
everything that handles one still does), and `problem` says "cannot write" for it and "cannot read"
for the rest, always naming the path.  Standard input is read here too: closed (`<&-`) it is an
`OSError` like any unreadable file, and bytes that are not UTF-8 become U+FFFD, never an exception.
"""

from __future__ import annotations

import contextlib
import errno
import io
import os
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import TextIO

STDIN = "standard input"


class WriteError(OSError):
    """An `OSError` met while writing `filename`: reported as "cannot write", whatever its errno."""


_WRITE_ERRNOS = {errno.ENOSPC, errno.EROFS, errno.EDQUOT, errno.EFBIG, errno.EEXIST}


def problem(err: OSError) -> str:
    """ "cannot write /x/run.rrd: No space left on device": the direction, the path and the reason."""
    name = err.filename if err.filename is not None else "a file"
    writing = isinstance(err, WriteError) or err.errno in _WRITE_ERRNOS or (
        isinstance(err, PermissionError) and err.filename is not None and os.access(err.filename, os.R_OK))
    return f"cannot {'write' if writing else 'read'} {name}: {err.strerror or err}"


def _not_a_folder(path: Path) -> Path | None:
    """The first of `path` and its parents that exists and is not a folder (what makes `mkdir` fail)."""
    for part in (path, *path.parents):
        if part.exists() or part.is_symlink():
            return None if part.is_dir() else part
    return None


@contextlib.contextmanager
def writing(path: Path | str) -> Iterator[None]:
    """Any `OSError` inside becomes a `WriteError` naming `path` (a write on an open file names none;
    a temporary file's name is not the one the person knows)."""
    try:
        yield
    except WriteError:
        raise
    except OSError as err:
        reason = err.strerror or str(err)
        if isinstance(err, (FileExistsError, NotADirectoryError)):
            blocker = _not_a_folder(Path(path))
            if blocker is not None:
                reason = f"{'it' if blocker == Path(path) else blocker} is a file, not a folder"
        raise WriteError(err.errno or errno.EIO, reason, str(path)) from err


def make_folder(path: Path) -> Path:
    """`path` made (with its parents) if it is not there yet; a `WriteError` that says why not."""
    with writing(path):
        path.mkdir(parents=True, exist_ok=True)
    return path


def same_file(a: Path | str, b: Path | str) -> bool:
    """Whether `a` and `b` are one file on disk (also through a symlink or a hard link)."""
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):  # one of them does not exist (yet): they cannot be the same file
        return False


def overwrite_problem(output: Path | str, inputs: Sequence[tuple[str, Path | str]]) -> str | None:
    """Why writing `output` would destroy an input ("it is the program file p.ig"), or None.

    `inputs` are (what it is, path) pairs; "-" (standard input) and names that are not files are
    never the same file as anything.
    """
    for what, path in inputs:
        if str(path) != "-" and same_file(output, path):
            return f"it is the {what} {path}; give another path (nothing was written)"
    return None


def _stdin_closed() -> OSError:
    return OSError(errno.EBADF, "it is closed (nothing to read)", STDIN)


def stdin_bytes(limit: int) -> bytes:
    """At most `limit` + 1 bytes of standard input (the caller says what is too much)."""
    if sys.stdin is None:
        raise _stdin_closed()
    try:
        return sys.stdin.buffer.read(limit + 1)
    except ValueError:  # a closed stream object
        raise _stdin_closed() from None


def stdin_text(newline: str | None = None) -> TextIO:
    """Standard input as UTF-8 text in which undecodable bytes are U+FFFD: a pasted or piped line in
    another encoding is read as far as it can be, never an exception half way through a session."""
    if sys.stdin is None:
        raise _stdin_closed()
    try:
        raw = sys.stdin.buffer
    except (AttributeError, ValueError):  # a stream without bytes beneath (a test's StringIO): as it is
        return sys.stdin
    return io.TextIOWrapper(raw, encoding="utf-8", errors="replace", newline=newline)


def stdin_is_terminal() -> bool:
    """Whether a person can answer at the keyboard (a closed or piped stdin: nobody can)."""
    try:
        return sys.stdin is not None and sys.stdin.isatty()
    except ValueError:
        return False
