"""pybullet prints banners ("pybullet build time: …", "argv[0]=") from C, on stderr.

They are noise in a person's terminal and in `igl run` logs, so pybullet is
imported and connected with file descriptors 1 and 2 pointed at /dev/null for
the moment it takes.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator


def _flush_c_stdio() -> None:
    with contextlib.suppress(OSError, AttributeError):  # no C library to ask: nothing we can reach
        ctypes.CDLL(None).fflush(None)


@contextlib.contextmanager
def silenced_stdout() -> Iterator[None]:
    """Descriptors 1 and 2 to /dev/null, C buffers flushed before they come back."""
    streams = []
    for stream in (sys.stdout, sys.stderr):
        try:
            streams.append((stream, stream.fileno()))
        except (AttributeError, OSError, ValueError):  # pytest capture, or no real stream
            continue
    saved = []
    with open(os.devnull, "w") as null:
        for stream, fd in streams:
            stream.flush()
            saved.append((fd, os.dup(fd)))
            os.dup2(null.fileno(), fd)
        try:
            yield
        finally:
            _flush_c_stdio()
            for fd, copy in saved:
                os.dup2(copy, fd)
                os.close(copy)


with silenced_stdout():
    import pybullet
    from pybullet_utils import bullet_client

__all__ = ["bullet_client", "pybullet", "silenced_stdout"]
