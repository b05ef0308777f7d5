"""A scripted robot for executor tests: actions take set times, conditions follow scripts.

It keeps a log of everything the executor asked of it, so tests can assert
on the order of starts, stops and halts as well as on the result.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from interpreter.ast import Call
from interpreter.behaviour import Behaviour, Status
from interpreter.signature import Signature, turtlebot

ConditionScript = Callable[[float], bool | None]
ResultScript = Callable[[Call], str | None]


class TimedBehaviour(Behaviour):
    """Succeeds after `duration` seconds of ticks, or fails at `fail_at`."""

    def __init__(self, robot: FakeRobot, action: Call, duration: float, fail_at: float | None) -> None:
        super().__init__(action.name)
        self.robot = robot
        self.action = action
        self.duration = duration
        self.fail_at = fail_at
        self.started = 0.0

    def initialise(self) -> None:
        self.started = self.robot.now()
        self.robot.log.append(("start", self.action.name, round(self.started, 6)))

    def update(self) -> Status:
        elapsed = self.robot.now() - self.started
        if self.fail_at is not None and elapsed >= self.fail_at - 1e-9:
            self.feedback = "blocked by a wall"
            return Status.FAILURE
        if elapsed >= self.duration - 1e-9:
            return Status.SUCCESS
        self.robot.moving = True
        return Status.RUNNING

    def terminate(self, new_status: Status) -> None:
        self.robot.moving = False
        self.robot.log.append(("stop", self.action.name, new_status.value, round(self.robot.now(), 6)))


@dataclass
class FakeRobot:
    durations: dict[str, float] = field(default_factory=dict)  # action name -> seconds (default 1)
    conditions: dict[str, ConditionScript] = field(default_factory=dict)  # condition name -> f(time)
    fail: dict[str, float] = field(default_factory=dict)  # action name -> fail after seconds
    results: dict[str, ResultScript] = field(default_factory=dict)  # action name -> f(action): what it finds out
    dt: float = 0.1
    signature: Signature = field(default_factory=turtlebot)
    time: float = 0.0
    ticks: int = 0
    moving: bool = False
    log: list[tuple[object, ...]] = field(default_factory=list)
    on_tick: Callable[[FakeRobot], None] | None = None

    def now(self) -> float:
        return self.time

    def behaviour(self, action: Call) -> Behaviour:
        behaviour = TimedBehaviour(self, action, self.durations.get(action.name, 1.0), self.fail.get(action.name))
        script = self.results.get(action.name)
        if script is not None:  # what `do a -> K` keeps; without a script the executor asks its oracle
            behaviour.result = script(action)
        return behaviour

    def sense(self, condition: Call) -> bool | None:
        script = self.conditions.get(condition.name)
        return None if script is None else script(self.time)

    def tick(self) -> None:
        self.ticks += 1
        self.time = round(self.time + self.dt, 9)
        if self.on_tick is not None:
            self.on_tick(self)

    def halt(self) -> None:
        self.moving = False
        self.log.append(("halt", round(self.time, 6)))
