"""The paper's two theorems about the abstract machine, as executable properties.

    Progress      for a valid configuration, exactly one of terminated / waiting /
                  steps-to-something holds.
    Preservation  a step from a valid configuration gives a valid configuration.

Plus the bookkeeping the rules of appendix C fix: which rule fires for which
content and input, where it goes, that O grows by exactly the vertex's action
on `do` and `until-*` (and not on `if-*` / `goto`), and that the input cursor
advances exactly on `until-*` and `if-*`.  Every law is checked along a run of
up to MAX_STEPS steps over `valid_programs()` and `inputs()`.
"""

from __future__ import annotations

from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from strategies import inputs, trace, valid_programs

from interpreter.ast import Do, DoUntil, GoTo, If, Program
from interpreter.dynamics import Machine

MAX_STEPS = 200
SETTINGS = settings(deadline=None, max_examples=200, suppress_health_check=[HealthCheck.too_slow],
                    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink])


@SETTINGS
@given(valid_programs(), inputs())
def test_progress(p: Program, i: list[bool]) -> None:
    """Exactly one of terminated, waiting, and a step holds for every valid configuration reached."""
    m = Machine(p)
    for config, step in trace(m, m.initial(i)):
        assert m.valid(config)
        judgments = [m.terminated(config), m.waiting(config), step is not None]
        assert judgments.count(True) == 1, (config, judgments)


@SETTINGS
@given(valid_programs(), inputs())
def test_preservation(p: Program, i: list[bool]) -> None:
    m = Machine(p)
    ids = {v.id for v in p.vertices}
    for config, step in trace(m, m.initial(i)):
        assert m.valid(config)
        if step is not None:
            assert m.valid(step.config)
            assert step.config.vertex in ids
            assert step.config.inputs is config.inputs  # I is consumed by the cursor, never rebuilt


@SETTINGS
@given(valid_programs(), inputs())
def test_each_rule_fires_where_the_table_says(p: Program, i: list[bool]) -> None:
    """The rule, the next vertex, O and the cursor after each step, per appendix C."""
    m = Machine(p)
    contents = {v.id: v.content for v in p.vertices}
    for config, step in trace(m, m.initial(i)):
        if step is None:
            continue
        c, new = contents[config.vertex], step.config
        value = config.inputs[config.cursor] if config.cursor < len(config.inputs) else None
        if isinstance(c, Do):
            expected_rule, expected_vertex = "do", c.then
        elif isinstance(c, DoUntil):
            assert value is not None
            expected_rule, expected_vertex = ("until-true", c.then) if value else ("until-false", config.vertex)
        elif isinstance(c, If):
            assert value is not None
            expected_rule, expected_vertex = ("if-true", c.then) if value else ("if-false", c.orelse)
        else:
            assert isinstance(c, GoTo)
            expected_rule, expected_vertex = "goto", c.target
        assert (step.rule, new.vertex) == (expected_rule, expected_vertex)

        acts = step.rule in ("do", "until-true", "until-false")
        reads = step.rule in ("until-true", "until-false", "if-true", "if-false")
        if acts:
            assert isinstance(c, Do | DoUntil)
            assert new.outputs is not None
            head, tail = new.outputs
            assert head == c.action and tail is config.outputs
            assert len(new.done()) == len(config.done()) + 1
            assert new.done()[0] == c.action
        else:
            assert new.outputs is config.outputs
        assert new.cursor == config.cursor + (1 if reads else 0)
        assert new.remaining == config.remaining[(1 if reads else 0):]


@SETTINGS
@given(valid_programs(), inputs())
def test_a_run_stops_only_when_terminated_or_waiting(p: Program, i: list[bool]) -> None:
    m = Machine(p)
    steps = list(m.run(m.initial(i), MAX_STEPS))
    last = steps[-1].config if steps else m.initial(i)
    if len(steps) < MAX_STEPS:
        assert m.terminated(last) or m.waiting(last)
    if m.waiting(last):
        assert last.remaining == ()
    final, count = m.final(m.initial(i), MAX_STEPS)
    assert (final, count) == (last, len(steps))
    # O is the actions of the do/until steps, most recent first; the cursor counts the reading steps.
    actions = [s for s in steps if s.rule in ("do", "until-true", "until-false")]
    assert len(final.done()) == len(actions)
    assert final.cursor == sum(s.rule.startswith(("until", "if")) for s in steps) <= len(i)


@SETTINGS
@given(valid_programs(), inputs(), st.integers(0, 30))
def test_running_in_pieces_is_running_at_once(p: Program, i: list[bool], k: int) -> None:
    """final(final(c, k), rest) == final(c, k + rest): the machine has no hidden state."""
    m = Machine(p)
    whole, n = m.final(m.initial(i), MAX_STEPS)
    part, a = m.final(m.initial(i), min(k, n))
    rest, b = m.final(part, MAX_STEPS - a)
    assert (rest, a + b) == (whole, n)


def test_the_rules_on_a_small_program() -> None:
    """A hand-checked run, so that the properties above are anchored to the paper's rules."""
    from interpreter.syntax import parse

    p = parse("P(V(1, do A() until C() then 2), V(2, if D() then 3 else 1) :: V(3, goto 4) :: V(4, end) :: nil)")
    m = Machine(p)
    rules = [s.rule for s in m.run(m.initial([False, True, False, True, True]))]
    assert rules == ["until-false", "until-true", "if-false", "until-true", "if-true", "goto"]
    final, _ = m.final(m.initial([False, True, False, True, True]))
    assert m.terminated(final) and [c.name for c in final.done()] == ["A", "A", "A"]
    waiting, _ = m.final(m.initial([False]))
    assert m.waiting(waiting) and waiting.vertex == 1
