"""The `igl` command's entry point: the first code of ours that runs, so a Ctrl-C during start-up
(while spaCy, lark and pybullet are still importing) ends quietly instead of in a traceback."""

from __future__ import annotations

import sys


def main() -> int:
    try:
        from .cli import main as run

        return run()
    except KeyboardInterrupt:
        sys.stderr.write("igl: interrupted\n")
        return 130
