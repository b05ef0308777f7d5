"""The executor: the paper's rules refined to continuous time on a (fake) robot."""

from __future__ import annotations

import pytest
from fake_robot import FakeRobot
from paths import COFFEE

from interpreter.ast import Call
from interpreter.behaviour import Status
from interpreter.diagnostics import IGLError
from interpreter.executor import (
    ActionFinished,
    ActionStarted,
    Budget,
    ConditionChanged,
    Event,
    Executor,
    RunFinished,
    VertexEntered,
    Waiting,
)
from interpreter.syntax import parse


def run(text: str, robot: FakeRobot, **kw: object) -> tuple[object, list[Event]]:
    events: list[Event] = []
    ex = Executor(parse(text), robot, listeners=[events.append], **kw)  # type: ignore[arg-type]
    return ex.run(), events


def test_do_runs_the_action_to_completion_then_follows_then() -> None:
    robot = FakeRobot(durations={"Move": 2.0})
    result, events = run("P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2), V(2, end)::nil)", robot)
    assert result.status == "terminated" and result.vertex == 2  # type: ignore[attr-defined]
    assert robot.log[0] == ("start", "Move", 0.0)
    assert robot.log[1] == ("stop", "Move", "success", 2.0)
    assert [type(e) for e in events] == [VertexEntered, ActionStarted, ActionFinished, VertexEntered, RunFinished]


def test_until_stops_the_action_the_moment_the_condition_holds() -> None:
    robot = FakeRobot(durations={"Move": 10.0}, conditions={"Stop": lambda t: t >= 0.5})
    result, events = run('P(V(1, do Move(5, 0, 0, 0.5, 0.5) until Stop(0.1, "x") then 2), V(2, end)::nil)', robot)
    assert result.status == "terminated"  # type: ignore[attr-defined]
    stop = [e for e in robot.log if e[0] == "stop"]
    assert stop == [("stop", "Move", "invalid", 0.5)]  # stopped early, not finished
    finished = [e for e in events if isinstance(e, ActionFinished)]
    assert finished[0].status is Status.INVALID


def test_until_false_starts_the_action_again() -> None:
    # The action takes 1 s; the condition comes true at 2.5 s: three starts.
    robot = FakeRobot(durations={"Move": 1.0}, conditions={"Visible": lambda t: t >= 2.5})
    result, _ = run('P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("x") then 2), V(2, end)::nil)', robot)
    starts = [e for e in robot.log if e[0] == "start"]
    assert len(starts) == 3
    assert result.actions == [Call(name="Move", args=(1.0, 0.0, 0.0, 0.5, 0.5))] * 3  # type: ignore[attr-defined]


def test_until_already_true_stops_at_once() -> None:
    robot = FakeRobot(conditions={"Visible": lambda t: True})
    result, _ = run('P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("x") then 2), V(2, end)::nil)', robot)
    assert result.sim_time == 0.0 and result.status == "terminated"  # type: ignore[attr-defined]


@pytest.mark.parametrize(("seen", "said"), [(True, ["Can I get a coffee please?"]), (False, [])])
def test_getcoffee_branches_on_visible(seen: bool, said: list[str]) -> None:
    robot = FakeRobot(conditions={"Stop": lambda t: True, "Visible": lambda t: seen})
    result, _ = run(COFFEE, robot)
    assert result.status == "terminated" and result.vertex == 8  # type: ignore[attr-defined]
    spoken = [a.args[0] for a in result.actions if a.name == "Say"]  # type: ignore[attr-defined]
    assert spoken == said


def test_waiting_asks_the_oracle_and_does_not_move() -> None:
    asked: list[tuple[str, int]] = []
    answers = iter([None, None, True])

    def oracle(condition: Call, vertex: int) -> bool | None:
        asked.append((condition.name, vertex))
        return next(answers)

    robot = FakeRobot(durations={"Say": 0.0})
    events: list[Event] = []
    text = 'P(V(1, if Asked("is the door open?") then 2 else 3), V(2, do Say("open") then 3)::V(3, end)::nil)'
    result = Executor(parse(text), robot, oracle=oracle, listeners=[events.append]).run()
    assert asked == [("Asked", 1)] * 3
    assert [a.name for a in result.actions] == ["Say"]
    assert any(isinstance(e, Waiting) and e.vertex == 1 for e in events)
    assert ("halt", 0.0) in robot.log  # halted before waiting
    assert result.sim_time == pytest.approx(0.2)  # waited two ticks for the answer


def test_oracle_answer_holds_for_one_run_of_the_action() -> None:
    answers = iter([False, False, True])
    asked: list[int] = []

    def oracle(condition: Call, vertex: int) -> bool | None:
        asked.append(vertex)
        return next(answers)

    robot = FakeRobot(durations={"Move": 1.0})
    text = 'P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Asked("there yet?") then 2), V(2, end)::nil)'
    result = Executor(parse(text), robot, oracle=oracle).run()
    assert len(asked) == 3 and result.status == "terminated"
    assert len(result.actions) == 3


def test_waiting_without_an_oracle_ends_at_the_time_budget() -> None:
    robot = FakeRobot()
    text = 'P(V(1, if Asked("ok?") then 2 else 2), V(2, end)::nil)'
    result = Executor(parse(text), robot, budget=Budget(max_sim_time=3)).run()
    assert result.status == "budget" and result.vertex == 1
    assert "time budget" in result.reason


def test_never_true_until_ends_at_the_budget_naming_the_vertex() -> None:
    robot = FakeRobot(conditions={"Visible": lambda t: False})
    text = 'P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2), V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("x") then 3)' \
           '::V(3, end)::nil)'
    result = Executor(parse(text), robot, budget=Budget(max_sim_time=20)).run()
    assert result.status == "budget" and result.vertex == 2
    assert result.summary().startswith("stopped by a budget at step 2")
    assert robot.log[-1][0] == "halt" and not robot.moving


def test_a_loop_that_takes_no_time_still_ends_at_the_time_budget() -> None:
    # issue 19 item 18: `if` and `goto` never tick, so `--max-time 1 --max-steps 100000000` ran on past 20 s.
    # Real time counts while simulated time stands still; the clock here is a counter, so nothing races.
    ticks = iter(range(10**9))
    text = 'P(V(1, if Visible("crate") then 1 else 1), nil)'
    robot = FakeRobot(conditions={"Visible": lambda t: False})  # sensed at once: no tick, no time
    result = Executor(parse(text), robot, budget=Budget(max_steps=10**8, max_sim_time=1.0),
                      clock=lambda: next(ticks) * 0.001).run()
    assert result.status == "budget" and result.vertex == 1
    assert "time budget" in result.reason and "counted in real time" in result.reason
    assert result.steps < 10_000  # about a thousand 1 ms steps; not the step budget


def test_a_person_taking_long_to_answer_is_not_time_the_program_took() -> None:
    # the real time a question waits for its answer is the person's, not the loop's
    clock = [0.0]

    def slow_answer(condition: Call, vertex: int) -> bool:
        clock[0] += 50.0  # fifty seconds to think
        return True

    text = 'P(V(1, if Asked("ready?") then 2 else 2), V(2, do Say("go") then 3)::V(3, end)::nil)'
    result = Executor(parse(text), FakeRobot(), oracle=slow_answer, budget=Budget(max_sim_time=10.0),
                      clock=lambda: clock[0]).run()
    assert result.status == "terminated"


def test_a_nan_budget_is_refused() -> None:
    with pytest.raises(ValueError, match="NaN"):
        Budget(max_sim_time=float("nan"))


def test_step_budget_stops_a_goto_loop() -> None:
    result = Executor(parse("P(V(1, goto 2), V(2, goto 1)::nil)"), FakeRobot(), budget=Budget(max_steps=50)).run()
    assert result.status == "budget" and result.steps == 50


def test_a_failed_action_is_reported_with_its_reason() -> None:
    robot = FakeRobot(fail={"Move": 0.3})
    result = Executor(parse("P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2), V(2, end)::nil)"), robot).run()
    assert result.status == "action_failed" and result.vertex == 1
    assert "blocked by a wall" in result.reason


def test_a_listener_can_stop_the_run() -> None:
    robot = FakeRobot(durations={"Move": 100.0})
    ex = Executor(parse("P(V(1, do Move(9, 0, 0, 0.5, 0.5) then 2), V(2, end)::nil)"), robot)

    def stop_after_a_while(event: Event) -> None:
        if isinstance(event, ConditionChanged | ActionStarted):
            seen.append(event)

    seen: list[Event] = []
    robot.on_tick = lambda r: ex.request_stop("the teacher said stop") if r.time >= 1.0 else None
    ex.add_listener(stop_after_a_while)
    result = ex.run()
    assert len(seen) == 1  # the listener added later still hears the run
    assert result.status == "interrupted" and result.reason == "the teacher said stop"
    assert result.sim_time == pytest.approx(1.0)
    assert ("stop", "Move", "invalid", 1.0) in robot.log


def test_ctrl_c_halts_the_robot_and_still_reports() -> None:
    robot = FakeRobot(durations={"Move": 100.0})

    def interrupt(r: FakeRobot) -> None:
        if r.time >= 0.5:
            raise KeyboardInterrupt

    robot.on_tick = interrupt
    finished: list[Event] = []
    result = Executor(parse("P(V(1, do Move(9, 0, 0, 0.5, 0.5) then 2), V(2, end)::nil)"), robot,
                      listeners=[finished.append]).run()
    assert result.status == "interrupted" and result.vertex == 1
    assert robot.log[-1][0] == "halt"
    assert isinstance(finished[-1], RunFinished)


def test_condition_changes_are_events() -> None:
    robot = FakeRobot(durations={"Move": 5.0}, conditions={"Obstacle": lambda t: t >= 0.3})
    _, events = run("P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2), V(2, end)::nil)", robot)
    changes = [(e.value, round(e.time, 3)) for e in events if isinstance(e, ConditionChanged)]
    assert changes == [(False, 0.0), (True, 0.3)]


def test_an_invalid_program_is_refused_before_anything_moves() -> None:
    robot = FakeRobot()
    with pytest.raises(IGLError, match="vertex 2"):
        Executor(parse('P(V(1, do Say("Hello world!") then 2), nil)'), robot)
    with pytest.raises(IGLError, match="Move's v must be"):
        Executor(parse("P(V(1, do Move(1, 0, 0, 9, 0.5) then 2), V(2, end)::nil)"), robot)
    assert robot.log == []


def test_run_can_start_at_a_given_vertex() -> None:
    robot = FakeRobot()
    ex = Executor(parse('P(V(1, do Say("a") then 2), V(2, do Say("b") then 3)::V(3, end)::nil)'), robot)
    result = ex.run(start=2)
    assert [a.args for a in result.actions] == [("b",)]
