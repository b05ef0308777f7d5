"""Ctrl-C and SIGTERM as a person (or a service manager) means them, never in the middle of a write.

Python's own handler raises KeyboardInterrupt wherever the program happens to be: a press just
after a run ends lands in the code closing the recording or printing the report, and both are
lost; a press during interpreter shutdown lands in a recording's `__del__`, or kills the process
by SIGINT after it printed its report.  `signals` (installed by the entry point) decides instead,
by what the program is doing:

- "raise" (start-up, a prompt, a chat turn being read): Ctrl-C raises KeyboardInterrupt, as ever.
- "run" (a robot is running, `running`): the first press asks the executor to stop at its next
  tick, so the run ends through its own path with its report; later presses are ignored.  While
  the robot waits for a typed answer (`waiting`), the press interrupts the wait.
- "defer" (a run has ended and is being closed and reported, or a recording is being closed,
  `deferred`): a signal is noted and takes effect afterwards: `settle` (the chat, once the reply
  is shown) or the exit code (`exit_code`: 130 after Ctrl-C, 143 after SIGTERM).

SIGTERM is an orderly stop: it raises `Terminated` (not a KeyboardInterrupt, so nothing takes it
for a teacher's Ctrl-C), the `finally` blocks close recordings and the journal with further
signals deferred, and the entry point exits 143.
"""

from __future__ import annotations

import _thread
import contextlib
import os
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType
from typing import Any

INTERRUPTED = "interrupted (Ctrl-C)"  # the reason a run stopped by Ctrl-C gives


class Terminated(BaseException):
    """SIGTERM: unwind through every `finally` (recordings closed, journal flushed), then exit 143."""


class Signals:
    """What SIGINT and SIGTERM do now (see the module); one for the process, `signals`."""

    def __init__(self) -> None:
        self.mode = "raise"
        self.noted: int | None = None  # a signal that came while deferred, still to take effect
        self.presses = 0  # Ctrl-C presses during the current run
        self.executor: Any = None  # the run in progress, to ask to stop
        self.waiting_for_answer = False

    def install(self) -> None:
        """Take over SIGINT and SIGTERM (the main thread only: Python delivers signals there)."""
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, self._on_signal)
            signal.signal(signal.SIGTERM, self._on_signal)

    def _on_signal(self, signum: int, frame: FrameType | None) -> None:
        if signum == signal.SIGTERM:
            if self.mode == "defer" and not self.waiting_for_answer:
                self.noted = signum
                return
            self.mode = "defer"  # what unwinds now (closing recordings, the journal) is not interrupted again
            raise Terminated
        if self.mode == "run":
            self.presses += 1
            if self.presses == 1 and self.executor is not None:
                self.executor.request_stop(INTERRUPTED)  # at its next tick: the run ends with its report
            if self.presses == 1 and self.waiting_for_answer:
                raise KeyboardInterrupt  # the read is inside the executor's loop, which stops the run there
            return
        if self.mode == "defer" and not self.waiting_for_answer:
            self.noted = self.noted or signum
            return
        if _unraisable(frame):  # raised here, it would be printed as "Exception ignored …" and lost
            _thread.interrupt_main(signal.Signals(signum))  # so it is raised again at the next line, outside
            return
        raise KeyboardInterrupt

    # -- a run --------------------------------------------------------------------------------------
    def start_run(self, executor: Any) -> None:
        """`executor` is about to run: Ctrl-C stops it cooperatively until it reports that it finished."""
        from interpreter.executor import RunFinished

        def finished(event: Any) -> None:
            if isinstance(event, RunFinished) and self.executor is executor:
                self.end_run(event.result)

        self.presses = 0
        self.executor = executor
        executor.add_listener(finished)
        self.mode = "run"

    def end_run(self, result: Any = None) -> None:
        """The run has ended: from now a signal is noted until the report is out (`settle`, `exit_code`).

        A press that did not stop the run (it came as the run ended) counts as one after the report.
        """
        if self.mode != "run":
            return
        self.mode, self.executor = "defer", None
        if self.presses and getattr(result, "status", None) != "interrupted":
            self.noted = self.noted or signal.SIGINT

    @contextlib.contextmanager
    def running(self, executor: Any) -> Iterator[None]:
        self.start_run(executor)
        try:
            yield
        finally:
            self.end_run()

    @contextlib.contextmanager
    def waiting(self) -> Iterator[None]:
        """A blocking read of the teacher's answer: Ctrl-C (and SIGTERM) interrupt it, as at a prompt."""
        self.waiting_for_answer = True
        try:
            yield
        finally:
            self.waiting_for_answer = False

    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """A block that must finish (closing a recording): signals wait for its end, then take effect."""
        previous, self.mode = self.mode, "defer"
        try:
            yield
        finally:
            self.mode = previous
            if previous == "raise" and self.noted is not None:
                noted, self.noted = self.noted, None
                raise Terminated if noted == signal.SIGTERM else KeyboardInterrupt

    def settle(self) -> int | None:
        """Back to raising; a Ctrl-C noted meanwhile is returned (SIGTERM raises `Terminated` now)."""
        self.mode, self.executor, self.waiting_for_answer = "raise", None, False
        noted, self.noted = self.noted, None
        if noted == signal.SIGTERM:
            raise Terminated
        return noted

    # -- the end of the process -----------------------------------------------------------------------
    def hold(self) -> None:
        """The command has done its work: from now every signal is only noted."""
        self.mode, self.waiting_for_answer = "defer", False

    def exit_code(self, code: int) -> int:
        """The process's exit code, counting a signal noted since the run ended; later ones exit at once.

        A signal after this (while Python shuts down) exits with 130 or 143 after flushing the output,
        never by the signal itself and never inside a recording's `__del__`.
        """
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, _exit_now)
            signal.signal(signal.SIGTERM, _exit_now)
        noted, self.noted = self.noted, None
        if noted == signal.SIGTERM and code != 143:
            sys.stderr.write("igl: terminated\n")
            return 143
        if noted == signal.SIGINT and code not in (130, 143):
            sys.stderr.write("igl: interrupted\n")
            return 130
        return code


def _unraisable(frame: FrameType | None) -> bool:
    """Whether an exception raised in `frame` would be swallowed: a `__del__`, or the weakref callback
    import uses for its module locks (a Ctrl-C during start-up lands there often)."""
    if frame is None:
        return False
    code = frame.f_code
    return code.co_name == "__del__" or (code.co_name == "cb" and "importlib" in code.co_filename)


def _exit_now(signum: int, frame: FrameType | None) -> None:
    """A signal while the process ends: what was printed is flushed, then the exit code says which signal."""
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    os._exit(128 + signum)


signals = Signals()
