"""`igl`, with a signal sent to itself at one exact point: races with a timer made deterministic.

    python tests/hooked_igl.py POINT SIGNAL [igl arguments ...]

POINT is where the signal is sent, from inside the process, so it arrives at that very moment:
`started` (a run's first action starts), `halt` (the robot halts as a run's loop ends), `finished`
(the executor reports the run finished), `close` (a run's recording starts closing), `report`
(`igl run` builds its report), `exit` (Python shuts down after `main` returned), `turn2` (the
chat's second turn begins).  The signal is delivered to the main thread at once (`os.kill` of
the process itself), so no sleep decides where it lands.
"""

from __future__ import annotations

import atexit
import os
import signal
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def _send() -> None:
    os.kill(os.getpid(), SIGNAL)


def _after(cls: Any, method: str, when: Any = None) -> None:
    real = getattr(cls, method)

    def hooked(self: Any, *args: Any, **kwargs: Any) -> Any:
        out = real(self, *args, **kwargs)
        if when is None or when(*args):
            _send()
        return out

    setattr(cls, method, hooked)


def _before(cls: Any, method: str, when: Any = None) -> None:
    real = getattr(cls, method)

    def hooked(self: Any, *args: Any, **kwargs: Any) -> Any:
        if when is None or when(*args):
            _send()
        return real(self, *args, **kwargs)

    setattr(cls, method, hooked)


def _install(point: str) -> None:
    from interpreter.executor import ActionStarted, Executor, RunFinished

    if point == "started":
        _after(Executor, "_emit", lambda event: isinstance(event, ActionStarted))
    elif point == "finished":
        _after(Executor, "_emit", lambda event: isinstance(event, RunFinished))
    elif point == "halt":
        from sim.robot import SimRobot

        _before(SimRobot, "halt")
    elif point == "close":
        from sim.recording import Recorder

        _before(Recorder, "close")
    elif point == "report":
        from sim.run import RunReport

        _before(RunReport, "text")
    elif point == "exit":
        atexit.register(_send)
    elif point == "turn2":
        from dialogue.session import Session

        seen: list[str] = []

        def second(said: str) -> bool:
            seen.append(said)
            return len(seen) == 2

        _before(Session, "turn", second)
    else:
        raise SystemExit(f"hooked_igl: no point {point!r}")


if __name__ == "__main__":
    POINT, SIGNAL = sys.argv[1], getattr(signal, sys.argv[2])
    _install(POINT)
    from dialogue.entry import main

    sys.argv = ["igl", *sys.argv[3:]]
    sys.exit(main())
