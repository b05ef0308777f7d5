"""Reading the project's files (programs, signatures, worlds, corpus cases, saved tasks, journals) boundedly.

Each kind of file validates with its own model and names its own fields; what
they share is how the bytes are read, so that no file makes a reader hang or
fill the memory: at most a cap of bytes, and, for the files the tools find by
themselves in a folder (saved tasks, journals), only regular files, opened so
that a named pipe cannot block and checked for size before anything is read.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

import yaml

MAX_DATA_BYTES = 16 * 2**20  # a world or a signature is a page or two; anything this big is the wrong file


def human_size(limit: int) -> str:
    """ "4 MB", "1 KB", "100 bytes": a limit as a message says it."""
    return f"{limit // 2**20} MB" if limit >= 2**20 else f"{limit // 2**10} KB" if limit >= 2**10 else f"{limit} bytes"


class TooLarge(Exception):
    def __init__(self, path: Path | str, limit: int) -> None:
        super().__init__(f"{path}: more than {human_size(limit)}; that is not a file this tool reads "
                         "(is it the right file?)")
        self.limit = limit


class NotAFile(Exception):
    """A path that names a folder, a named pipe, a device or a socket where a file was expected."""

    def __init__(self, path: Path | str, mode: int) -> None:
        kind = "a folder" if stat.S_ISDIR(mode) else "a named pipe" if stat.S_ISFIFO(mode) else \
            "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a socket" if stat.S_ISSOCK(mode) else \
            "not a regular file"
        super().__init__(f"{path}: {kind}, not a file")


def open_regular(path: Path | str, limit: int) -> BinaryIO:
    """`path` opened for reading when it is a regular file of at most `limit` bytes; else `NotAFile` or `TooLarge`
    (and `OSError` when it cannot be opened, a dangling link say).

    Opened without blocking, so a named pipe someone left in a folder is refused at once instead of
    waiting for a writer; the size is checked before anything is read, so a 1 GB sparse file costs nothing.
    """
    descriptor = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
    try:
        mode, size = (info := os.fstat(descriptor)).st_mode, info.st_size
        if not stat.S_ISREG(mode):
            raise NotAFile(path, mode)
        if size > limit:
            raise TooLarge(path, limit)
        os.set_blocking(descriptor, True)
        return os.fdopen(descriptor, "rb")
    except BaseException:
        os.close(descriptor)
        raise


def read_bounded(path: Path | str, limit: int, *, regular: bool = False) -> bytes:
    """At most `limit` bytes of `path` (or of standard input for "-"), or `TooLarge`: reading `/dev/zero`
    or a multi-gigabyte paste stops here, with a message, instead of filling the memory.

    `regular` reads only a regular file (`open_regular`): for files found in a folder rather than named
    by the person, where a pipe or a device is a mistake; a named program may be a pipe (`<(…)`).
    """
    from .files import stdin_bytes

    if str(path) == "-":
        data = stdin_bytes(limit)
    elif regular:
        with open_regular(path, limit) as stream:
            data = stream.read(limit + 1)
    else:
        with open(path, "rb") as stream:
            data = stream.read(limit + 1)
    if len(data) > limit:
        raise TooLarge("<stdin>" if str(path) == "-" else path, limit)
    return data


def bounded_lines(stream: BinaryIO, limit: int) -> Iterator[bytes | None]:
    """The stream's lines (without their newline), each None when it is longer than `limit` bytes: a line
    that long is read through in pieces and never held whole, so one huge line costs no memory."""
    while True:
        line = stream.readline(limit + 1)
        if not line:
            return
        if line.endswith(b"\n") or len(line) <= limit:
            yield line.removesuffix(b"\n")
            continue
        while line and not line.endswith(b"\n"):
            line = stream.readline(2**20)
        yield None


def read_yaml(path: Path, error: type[Exception], what: str = "file") -> object:
    """The parsed YAML of `path`; `error` naming the file when it cannot be read or is not YAML."""
    try:
        data = read_bounded(path, MAX_DATA_BYTES)
    except TooLarge as err:
        raise error(str(err)) from None
    except OSError as err:
        raise error(f"{path}: cannot read the {what}: {err.strerror or err}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[:err.start].count(b"\n") + 1
        raise error(f"{path}:{line}: the {what} is not UTF-8 text (byte 0x{data[err.start]:02x} at offset "
                    f"{err.start})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise error(f"{path}: not valid YAML: {err}") from None
    except RecursionError:  # `[[[[…` a hundred thousand deep: the parser recurses once per level
        raise error(f"{path}: nested too deeply to be a {what} (lists or mappings hundreds of levels "
                    "deep)") from None
