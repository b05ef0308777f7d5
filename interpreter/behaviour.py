"""The lifecycle of a robot action, after py_trees.

An action takes time: the executor starts it (`initialise`), calls the
non-blocking `update` once per control tick until it reports SUCCESS or
FAILURE, and calls `terminate` once when it ends for any reason, including
being stopped early because a DoUntil's condition came true.  Robots (the
simulator, the test fakes) implement their actions as `Behaviour`s.
"""

from __future__ import annotations

import enum


class Status(enum.Enum):
    INVALID = "invalid"  # not started, or stopped before it finished
    RUNNING = "running"
    SUCCESS = "success"
    FAILURE = "failure"


class Behaviour:
    """One action in progress.  Subclasses override `initialise`, `update`, `terminate`."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.status = Status.INVALID
        self.feedback = ""  # a short human-readable note: why it failed, how far it got
        # Set by the executor when the same action follows at once (a DoUntil whose condition has not held):
        # the behaviour may then end without coming to rest, so one repetition blends into the next.
        self.repeats = False
        # What the action found out, for `do a -> K` to keep: an answer heard, "yes" or "no" for a look.
        # None when it has none (then the executor asks its oracle).
        self.result: str | None = None

    def initialise(self) -> None:
        """Called once before the first update."""

    def update(self) -> Status:
        """Do one tick's worth of work; never block."""
        raise NotImplementedError

    def terminate(self, new_status: Status) -> None:
        """Called once when the behaviour leaves RUNNING (finished, failed or stopped)."""

    def tick(self) -> Status:
        if self.status is not Status.RUNNING:
            self.initialise()
            self.status = Status.RUNNING
        status = self.update()
        if status is not Status.RUNNING:
            self.terminate(status)
        self.status = status
        return status

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """End a running behaviour early (its condition held, a budget ran out, Ctrl-C).

        A repetition stopped before its first tick still terminates: the one before it handed on the
        robot in motion, and this is what brings it to rest."""
        if self.status is Status.RUNNING or self.repeats:
            self.terminate(new_status)
        self.status = new_status
