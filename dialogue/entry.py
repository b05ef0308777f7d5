"""The `igl` command's entry point: the first code of ours that runs, so a Ctrl-C during start-up
(while spaCy, lark and pybullet are still importing) ends quietly instead of in a traceback, and
SIGINT and SIGTERM are ours from here to the exit code (see `interrupts`)."""

from __future__ import annotations

import sys

from .interrupts import Terminated, signals


def main() -> int:
    try:
        try:
            signals.install()
            from .cli import main as run

            code = run()
        finally:
            signals.hold()  # the command's work is done (or unwound): a signal from now is only noted
    except KeyboardInterrupt:
        signals.hold()
        sys.stderr.write("igl: interrupted\n")
        code = 130
    except Terminated:
        signals.hold()
        sys.stderr.write("igl: terminated\n")
        code = 143
    return signals.exit_code(code)
