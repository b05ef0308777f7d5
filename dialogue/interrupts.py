"""Ctrl-C as a person means it: the first press stops the robot; more presses while it winds down are ignored.

Python's own handler raises KeyboardInterrupt wherever the program happens to be, so a second
press 5 ms after the first lands inside the code writing the report or closing the recording,
and both are lost.  Inside `first_press_only()` the first press raises as usual; later presses
are noted and dropped until `rearm()` (the next run) or the end of the block.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType


class Presses:
    def __init__(self) -> None:
        self.pressed = 0

    def rearm(self) -> None:
        """A new run begins: its first Ctrl-C interrupts again."""
        self.pressed = 0

    def handler(self, signum: int, frame: FrameType | None) -> None:
        self.pressed += 1
        if self.pressed == 1:
            raise KeyboardInterrupt


@contextmanager
def first_press_only() -> Iterator[Presses]:
    presses = Presses()
    if threading.current_thread() is not threading.main_thread():
        yield presses
        return
    previous = signal.signal(signal.SIGINT, presses.handler)
    try:
        yield presses
    finally:
        signal.signal(signal.SIGINT, previous)
