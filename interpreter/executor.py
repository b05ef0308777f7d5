"""Running a checked program on a robot, in continuous time.

The abstract machine (`dynamics.py`) reads each condition once from a list of
booleans.  A robot acts in time instead, so the executor refines the rules
(docs/SEMANTICS.md says how):

* `do a then n'`: run `a` to completion, then go to n'.
* `do a until c then n'`: run `a`, sensing `c` every control tick; the moment
  `c` holds, stop `a` and go to n'.  When `a` finishes and `c` does not hold,
  start `a` again (the paper's until-false rule, which stays at n).
* `if c then n' else n''`: sense `c` once.
* `do a -> K then n'`: run `a`; when it succeeds, keep its `result` under K.  An action with no result
  of its own (a person who has no answer to the question) asks the oracle, as a condition would.
* `Is(K, v)` is read from memory, never sensed; a string argument's `{K}` holes are filled from
  memory when the action starts (`memory.filled`).
* A condition the robot cannot sense yet (`sense` returns None: an `Asked`
  question, a sensor not ready) makes the configuration *waiting*: the robot
  is halted and the oracle is asked; the executor waits, without moving,
  until the robot or the oracle gives a value.  An oracle answer holds for one
  run of the action, as one input of the paper's I does.

The executor knows nothing of logs, chats or recorders: they follow a run as
listeners of its `Event`s.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal, Protocol

from .ast import Call, Do, DoUntil, End, GoTo, If, Program
from .behaviour import Behaviour, Status
from .memory import IS, filled
from .signature import Signature
from .statics import require_valid


class Robot(Protocol):
    """What the executor needs of a robot, real, simulated or scripted."""

    signature: Signature

    def now(self) -> float:
        """Simulated (or real) seconds since the robot started."""

    def behaviour(self, action: Call) -> Behaviour:
        """A fresh behaviour that performs `action`."""

    def sense(self, condition: Call) -> bool | None:
        """The condition's value now, or None when the robot cannot tell (yet)."""

    def tick(self) -> None:
        """Advance the world by one control period."""

    def halt(self) -> None:
        """Stop all motion at once: the safe state."""


Oracle = Callable[[Call, int], bool | str | None]
"""Asked for a condition the robot cannot sense, or for the result an action could not give (an Ask whose
person has no answer), with the vertex; None means no answer yet.  A yes/no answer may be a bool."""


# -- events ------------------------------------------------------------------
@dataclass(frozen=True)
class VertexEntered:
    time: float
    vertex: int
    content: Do | DoUntil | If | GoTo | End


@dataclass(frozen=True)
class ActionStarted:
    time: float
    vertex: int
    action: Call


@dataclass(frozen=True)
class ActionFinished:
    time: float
    vertex: int
    action: Call
    status: Status  # SUCCESS, FAILURE, or INVALID when stopped early
    feedback: str = ""


@dataclass(frozen=True)
class ConditionChanged:
    time: float
    vertex: int
    condition: Call
    value: bool | None


@dataclass(frozen=True)
class Waiting:
    time: float
    vertex: int
    condition: Call


@dataclass(frozen=True)
class Kept:
    """A result kept in memory: `do a -> key` finished with `value`."""

    time: float
    vertex: int
    key: str
    value: str
    action: Call


@dataclass(frozen=True)
class RunFinished:
    time: float
    result: RunResult


Event = VertexEntered | ActionStarted | ActionFinished | ConditionChanged | Waiting | Kept | RunFinished
Listener = Callable[[Event], None]


# -- budgets and results -------------------------------------------------------
@dataclass(frozen=True)
class Budget:
    """Limits after which the robot is stopped safely and the run reported."""

    max_steps: int = 10_000  # vertex transitions
    max_sim_time: float = 600.0  # simulated seconds; real seconds count while simulated time stands still
    max_wall_time: float | None = None  # seconds of real time

    def __post_init__(self) -> None:
        # NaN compares false with everything: a NaN budget is one that never runs out
        if math.isnan(self.max_sim_time) or (self.max_wall_time is not None and math.isnan(self.max_wall_time)):
            raise ValueError("a budget's time must be a number, not NaN")


RunStatus = Literal["terminated", "budget", "action_failed", "interrupted"]


@dataclass
class RunResult:
    status: RunStatus
    vertex: int  # where it ended (the end vertex, or where it was stopped)
    steps: int
    sim_time: float
    wall_time: float
    actions: list[Call] = field(default_factory=list)  # in the order they were started
    reason: str = ""
    memory: dict[str, str] = field(default_factory=dict)  # what was kept, in the order it was first kept

    def summary(self, place: Callable[[int], str] | None = None) -> str:
        """How it ended, at "step N" (the vertex's id); `place` names the vertex otherwise ("the end")."""
        at = place(self.vertex) if place is not None else f"step {self.vertex}"
        if self.status == "terminated":
            return f"terminated at {at}"
        if self.status == "budget":
            return f"stopped by a budget at {at}: {self.reason}"
        if self.status == "action_failed":
            return f"an action failed at {at}: {self.reason}"
        return f"interrupted at {at}: {self.reason}"


class _BudgetExceeded(Exception):
    pass


class _Interrupted(Exception):
    pass


class Executor:
    """Runs one program on one robot; `run` is blocking, `request_stop` may come from a listener."""

    def __init__(self, program: Program, robot: Robot, *, oracle: Oracle | None = None,
                 budget: Budget | None = None, listeners: list[Listener] | None = None,
                 check: bool = True, clock: Callable[[], float] = time.monotonic) -> None:
        if check:
            require_valid(program, robot.signature)
        self.program = program
        self.robot = robot
        self.oracle = oracle
        self.budget = budget or Budget()
        self.listeners = list(listeners or [])
        self.contents = {v.id: v.content for v in reversed(program.vertices)}
        self._stop_reason: str | None = None
        self._values: dict[tuple[int, Call], bool | None] = {}
        self.memory: dict[str, str] = {}
        self.clock = clock  # real time: a parameter so that a test can say how fast it passes

    def add_listener(self, listener: Listener) -> None:
        self.listeners.append(listener)

    def request_stop(self, reason: str = "stopped") -> None:
        """Ask the run to halt at the next tick (a chat's "stop", a test)."""
        self._stop_reason = reason

    def _emit(self, event: Event) -> None:
        for listener in self.listeners:
            listener(event)

    # -- the loop ----------------------------------------------------------------
    def run(self, start: int | None = None) -> RunResult:
        n = self.program.start.id if start is None else start
        if n not in self.contents:
            raise ValueError(f"vertex {n} is not in the program")
        self._wall0 = self.clock()
        self._still_since = (self.robot.now(), self._wall0)  # simulated time, and when it was last seen to move
        self._steps = 0
        self.memory = {}  # each run starts with nothing kept, as the machine's initial configuration does
        self._actions: list[Call] = []
        self._vertex = n
        status: RunStatus
        reason = ""
        try:
            while True:
                content = self.contents[n]
                if self._steps >= self.budget.max_steps and not isinstance(content, End):
                    # asked before a step, not after: `max_steps=0` runs none, and N steps that reach an
                    # end have terminated, not run out of budget
                    raise _BudgetExceeded(f"{self._steps} steps (the step budget)")
                self._emit(VertexEntered(self.robot.now(), n, content))
                if isinstance(content, End):
                    status = "terminated"
                    break
                n = self._perform(n, content)
                self._steps += 1
                self._vertex = n
                self._check_budget()  # a loop of ifs never ticks: its time is checked here
        except _BudgetExceeded as err:
            status, reason = "budget", str(err)
        except _ActionFailed as err:
            status, reason = "action_failed", str(err)
        except (_Interrupted, KeyboardInterrupt) as err:
            status, reason = "interrupted", str(err) or "interrupted (Ctrl-C)"
        finally:
            self.robot.halt()
        result = RunResult(status, self._vertex, self._steps, self.robot.now(),
                           self.clock() - self._wall0, self._actions, reason, dict(self.memory))
        self._emit(RunFinished(result.sim_time, result))
        return result

    def _perform(self, n: int, content: Do | DoUntil | If | GoTo) -> int:
        if isinstance(content, GoTo):
            return content.target
        if isinstance(content, If):
            return content.then if self._evaluate(n, content.condition) else content.orelse
        if isinstance(content, Do):
            result = self._run_action(n, content.action, None)
            if content.keep is not None:
                self._keep(n, content.keep, content.action, result)
            return content.then
        self._run_action(n, content.action, content.until)
        return content.then

    def _tick(self) -> None:
        self.robot.tick()
        self._check_budget()

    def _check_budget(self) -> None:
        if self._stop_reason is not None:
            reason, self._stop_reason = self._stop_reason, None
            raise _Interrupted(reason)
        now, wall = self.robot.now(), self.clock()
        if now >= self.budget.max_sim_time:
            raise _BudgetExceeded(f"{self.budget.max_sim_time:g} s of simulated time (the time budget)")
        seen, since = self._still_since
        if now != seen:
            self._still_since = (now, wall)
        elif now + (wall - since) >= self.budget.max_sim_time:
            # steps that take no simulated time (a loop of ifs) would never reach the time budget: the
            # real time they take counts instead, so a run still ends at its --max-time
            raise _BudgetExceeded(f"{self.budget.max_sim_time:g} s of simulated time (the time budget; steps "
                                  "that took no simulated time counted in real time)")
        if self.budget.max_wall_time is not None and wall - self._wall0 >= self.budget.max_wall_time:
            raise _BudgetExceeded(f"{self.budget.max_wall_time:g} s of wall time (the wall-time budget)")

    def _answered(self) -> None:
        """After asking the oracle: the time a person took to answer is theirs, not the program's."""
        self._still_since = (self.robot.now(), self.clock())

    def _keep(self, n: int, key: str, action: Call, result: str | None) -> None:
        """The keep rule: the action's result, or (when it had none) the oracle's answer, is kept as `key`."""
        if result is None:
            asked = filled(action, self.memory)
            self.robot.halt()
            self._emit(Waiting(self.robot.now(), n, asked))
            while True:
                answer = self.oracle(asked, n) if self.oracle is not None else None
                self._answered()
                if answer is not None:
                    result = ("yes" if answer else "no") if isinstance(answer, bool) else str(answer)
                    break
                self._tick()
        self.memory[key] = result  # a key kept again keeps its place: the order is the order first kept (as M)
        self._emit(Kept(self.robot.now(), n, key, result, action))

    def _sense(self, n: int, condition: Call, answered: dict[Call, bool]) -> bool | None:
        if condition.name == IS and len(condition.args) == 2:
            held = self.memory.get(str(condition.args[0]))
            value: bool | None = held == condition.args[1] if held is not None else None
            key = (n, condition)
            if self._values.get(key, "unset") != value:
                self._values[key] = value
                self._emit(ConditionChanged(self.robot.now(), n, condition, value))
            if value is None:  # the checker rules this out; never ask a person about the robot's memory
                raise _ActionFailed(f"{condition.args[0]!r} was tested before anything was kept as it")
            return value
        value = self.robot.sense(condition)
        if value is None:
            value = answered.get(condition)
        key = (n, condition)
        if self._values.get(key, "unset") != value:
            self._values[key] = value
            self._emit(ConditionChanged(self.robot.now(), n, condition, value))
        return value

    def _wait_for(self, n: int, condition: Call, answered: dict[Call, bool]) -> bool:
        """The waiting judgment in time: halt, ask the oracle, idle until a value comes."""
        self.robot.halt()
        self._emit(Waiting(self.robot.now(), n, condition))
        while True:
            if self.oracle is not None:
                said = self.oracle(condition, n)
                self._answered()
                if said is not None:
                    answer = said if isinstance(said, bool) else said.strip().lower() in ("yes", "y", "true")
                    answered[condition] = answer
                    self._emit(ConditionChanged(self.robot.now(), n, condition, answer))
                    self._values[(n, condition)] = answer
                    return answer
            self._tick()
            value = self.robot.sense(condition)
            if value is not None:
                return self._sense(n, condition, answered) is True

    def _evaluate(self, n: int, written: Call) -> bool:
        condition = filled(written, self.memory)  # "is {kit} the right one?" asked with what was kept
        answered: dict[Call, bool] = {}
        value = self._sense(n, condition, answered)
        if value is None:
            return self._wait_for(n, condition, answered)
        return value

    def _run_action(self, n: int, written: Call, until: Call | None) -> str | None:
        """Run the action (again while `until` does not hold); its result, for `do a -> K`."""
        while True:  # one pass per run of the action (until-false starts it again)
            answered: dict[Call, bool] = {}
            action = filled(written, self.memory)  # the words it says, with what it has kept so far
            behaviour = self.robot.behaviour(action)
            behaviour.repeats = until is not None  # do a until C: it runs again at once while C does not hold
            self._actions.append(action)
            self._emit(ActionStarted(self.robot.now(), n, action))
            try:
                while True:
                    if until is not None:
                        now = filled(until, self.memory)
                        value = self._sense(n, now, answered)
                        if value is None:
                            value = self._wait_for(n, now, answered)
                        if value:
                            behaviour.stop(Status.INVALID)
                            self._emit(ActionFinished(self.robot.now(), n, action, Status.INVALID,
                                                      "stopped: the condition holds"))
                            return None
                    status = behaviour.tick()
                    if status is Status.SUCCESS:
                        self._emit(ActionFinished(self.robot.now(), n, action, status, behaviour.feedback))
                        break
                    if status is Status.FAILURE:
                        self._emit(ActionFinished(self.robot.now(), n, action, status, behaviour.feedback))
                        raise _ActionFailed(f"{action.name} failed: {behaviour.feedback or 'no reason given'}")
                    self._tick()
            except (_BudgetExceeded, _Interrupted, KeyboardInterrupt):
                behaviour.stop(Status.INVALID)
                self._emit(ActionFinished(self.robot.now(), n, action, Status.INVALID, "stopped"))
                raise
            if until is None:
                return behaviour.result
            self._tick()  # an action that finishes at once must still let time pass


class _ActionFailed(Exception):
    pass
