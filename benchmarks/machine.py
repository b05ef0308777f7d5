"""Abstract machine benchmarks: steps per second of `dynamics.Machine`.

Each case builds a program and its inputs (untimed), then times
`machine.final(machine.initial(inputs), max_steps)` (or iterating
`machine.run`, the generator the tracer uses) and checks where the run ended,
so a fast wrong answer is never reported as a result.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from interpreter.dynamics import Config, Machine
from interpreter.syntax import parse

from .programs import generate

TARGET_STEPS_PER_S = 500_000


@dataclass(frozen=True)
class Case:
    name: str
    description: str
    machine: Machine
    inputs: tuple[bool, ...]
    max_steps: int | None
    expect_steps: int
    expect_vertex: int  # where the run must stop
    use_run: bool = False  # iterate Machine.run instead of calling Machine.final


@dataclass(frozen=True)
class Result:
    case: Case
    steps: int
    seconds: float  # best of the repeats

    @property
    def steps_per_s(self) -> float:
        return self.steps / self.seconds


LOOP = 'P(V(0, do Say("hello") then 1),\nV(1, goto 0)\n::nil)'


def goto_do_loop(steps: int, use_run: bool = False) -> Case:
    """`V(0, do Say("hello") then 1), V(1, goto 0)`: never ends, so max_steps stops it; no inputs read."""
    machine = Machine(parse(LOOP))
    how = "iterating Machine.run" if use_run else "Machine.final"
    return Case("goto/do loop" + (" (run)" if use_run else ""),
                f"2 vertices, {how}, to max_steps", machine, (), steps, steps, steps % 2, use_run)


def until_cycle(steps: int, vertices: int = 1_000, tries: int = 10) -> Case:
    """The `cycle` shape: each DoUntil reads `tries - 1` falses then a true; the If loops until the last lap."""
    machine = Machine(parse(generate("cycle", vertices)))
    untils = vertices - 3
    per_lap = untils * tries + 2  # the DoUntils, the If, the goto back
    laps = max(1, round(steps / per_lap))
    lap = [False] * (tries - 1) + [True]
    inputs: list[bool] = []
    for k in range(laps):
        inputs += lap * untils
        inputs.append(k == laps - 1)  # the If: false goes round again, true exits to end
    return Case("DoUntil cycle", f"{vertices:,}-vertex cycle, {laps} laps, {tries} inputs a DoUntil",
                machine, tuple(inputs), None, len(inputs) + laps - 1, vertices - 1)


def until_chain(steps: int, tries: int = 10) -> Case:
    """The `chain` shape, long enough that every step is at a vertex not seen for a while."""
    vertices = max(4, steps // tries + 1)
    machine = Machine(parse(generate("chain", vertices)))
    inputs = ([False] * (tries - 1) + [True]) * (vertices - 1)
    return Case("DoUntil chain", f"{vertices:,}-vertex chain, {tries} inputs a DoUntil",
                machine, tuple(inputs), None, len(inputs), vertices - 1)


def cases(steps: int) -> list[Callable[[], Case]]:
    """Each case is built just before it is measured, so no other case's program is alive meanwhile."""
    return [lambda: goto_do_loop(steps), lambda: goto_do_loop(steps, use_run=True),
            lambda: until_cycle(steps), lambda: until_chain(steps)]


def _time_once(case: Case) -> tuple[float, Config, int]:
    machine = case.machine
    start = machine.initial(case.inputs)
    if case.use_run:
        t0 = time.perf_counter()
        config, count = start, 0
        for step in machine.run(start, case.max_steps):
            config = step.config
            count += 1
        return time.perf_counter() - t0, config, count
    t0 = time.perf_counter()
    config, count = machine.final(start, case.max_steps)
    return time.perf_counter() - t0, config, count


def measure(case: Case, repeat: int = 3) -> Result:
    best = float("inf")
    for _ in range(repeat):
        seconds, config, count = _time_once(case)
        if count != case.expect_steps or config.vertex != case.expect_vertex:
            raise RuntimeError(f"{case.name}: stopped at vertex {config.vertex} after {count} steps, "
                               f"expected vertex {case.expect_vertex} after {case.expect_steps}")
        if case.inputs and config.cursor != len(case.inputs):
            raise RuntimeError(f"{case.name}: read {config.cursor} of {len(case.inputs)} inputs")
        best = min(best, seconds)
    return Result(case, case.expect_steps, best)


def run_all(steps: int, repeat: int, log: Callable[[str], None]) -> list[Result]:
    results = []
    for make in cases(steps):
        case = make()
        log(f"machine  {case.name} ...")
        result = measure(case, repeat)
        log(f"     {result.steps:,} steps in {result.seconds:.3f} s")
        results.append(result)
    return results
