"""Presses Ctrl-C inside a child `igl` at a named moment of its start-up (tests only).

Python imports `sitecustomize` at start-up from the first folder on its path that has one, so a
test that puts this folder first on the child's PYTHONPATH and names a module in
IGL_TEST_CTRL_C_AT gets a SIGINT exactly when that module is about to be imported: the same
signal a person's Ctrl-C sends, at a moment chosen by name rather than by a sleep that a busy
machine stretches.
"""

from __future__ import annotations

import os
import signal
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import Any


class PressCtrlC:
    """A finder that finds nothing: it only sends SIGINT when asked for its module, once."""

    def __init__(self, module: str) -> None:
        self.module = module

    def find_spec(self, name: str, path: Sequence[str] | None = None, target: ModuleType | None = None) -> Any:
        if name == self.module:
            sys.meta_path.remove(self)
            signal.raise_signal(signal.SIGINT)  # Python's handler raises KeyboardInterrupt here, as for a key press
        return None


if os.environ.get("IGL_TEST_CTRL_C_AT"):
    sys.meta_path.insert(0, PressCtrlC(os.environ["IGL_TEST_CTRL_C_AT"]))
