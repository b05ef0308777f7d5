"""Reading the project's YAML data files (signatures, worlds, corpus cases) with one kind of message.

Each kind of file validates with its own pydantic model and names its own
fields; what they share is reading the text and parsing the YAML, and saying
which file failed and why.
"""

from __future__ import annotations

from pathlib import Path

import yaml

MAX_DATA_BYTES = 16 * 2**20  # a world or a signature is a page or two; anything this big is the wrong file


class TooLarge(Exception):
    def __init__(self, path: Path | str, limit: int) -> None:
        super().__init__(f"{path}: more than {limit // 2**20} MB; that is not a file this tool reads "
                         "(is it the right file?)")
        self.limit = limit


def read_bounded(path: Path | str, limit: int) -> bytes:
    """At most `limit` bytes of `path` (or of standard input for "-"), or `TooLarge`: reading `/dev/zero`
    or a multi-gigabyte paste stops here, with a message, instead of filling the memory."""
    from .files import stdin_bytes

    if str(path) == "-":
        data = stdin_bytes(limit)
    else:
        with open(path, "rb") as stream:
            data = stream.read(limit + 1)
    if len(data) > limit:
        raise TooLarge("<stdin>" if str(path) == "-" else path, limit)
    return data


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
