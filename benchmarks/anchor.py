"""The earlier interpreter (Python 2 + PLY), as an anchor.

It cannot be run here (there is no Python 2 on the machine), so its numbers
are the ones quoted in the issue, kept apart from anything we measured and
labelled as quoted wherever they are shown.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Quoted:
    size: int
    parse: str  # the earlier interpreter's parse, as the issue states it
    check: str  # its `connected`, as the issue states it


QUOTED = (
    Quoted(800, "-", "RecursionError"),
    Quoted(10_000, "0.40 s", "-"),
    Quoted(30_000, "2.9 s", "-"),
)

SIZES = tuple(q.size for q in QUOTED)
SHAPES = ("goto", "chain")  # the issue does not say what its chains were made of; we show both
