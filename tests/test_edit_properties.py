"""Laws of editing a graph (`interpreter.edit`) and reading it back (`interpreter.outline`), by hypothesis.

Whatever sequence of edits a conversation makes, the graph stays *valid* (the statics' `defined`
and `connected`: every edge leads to a vertex that exists), every vertex but the task's open end
is reachable from the start, and the read-back numbers each step exactly once.
"""

from __future__ import annotations

from collections.abc import Callable

from hypothesis import given, settings
from hypothesis import strategies as st

from interpreter.ast import Call, Do, DoUntil, End, GoTo, If
from interpreter.edit import Fragment, Graph
from interpreter.outline import outline
from interpreter.statics import valid

ACTIONS = [Call(name="Photo"), Call(name="Say", args=("hi",)), Call(name="Wait", args=(2.0,)),
           Call(name="Move", args=(1.0, 0.0, 0.0, 0.5, 0.5))]
CONDITION = Call(name="Visible", args=("crate",))


def fragment(kind: str, length: int) -> Fragment:
    """Small fragments of the shapes the builder makes: a row of steps, an if whose branches rejoin, a loop."""
    exit_ = 100
    if kind == "row":
        vertices = {i: Do(action=ACTIONS[i % len(ACTIONS)], then=i + 1 if i + 1 <= length else exit_)
                    for i in range(1, length + 1)}
        return Fragment(vertices, 1, exit_)
    if kind == "if":
        return Fragment({1: If(condition=CONDITION, then=2, orelse=3), 2: Do(action=ACTIONS[0], then=exit_),
                         3: Do(action=ACTIONS[1], then=exit_)}, 1, exit_)
    if kind == "if-no-else":
        return Fragment({1: If(condition=CONDITION, then=2, orelse=exit_), 2: Do(action=ACTIONS[2], then=exit_)},
                        1, exit_)
    if kind == "until":
        return Fragment({1: DoUntil(action=ACTIONS[3], until=CONDITION, then=exit_)}, 1, exit_)
    # a while loop: the body leads back to the test
    return Fragment({1: If(condition=CONDITION, then=exit_, orelse=2), 2: Do(action=ACTIONS[0], then=1)}, 1, exit_)


fragments = st.builds(fragment, st.sampled_from(["row", "if", "if-no-else", "until", "while"]),
                      st.integers(min_value=1, max_value=3))
operations = st.lists(st.tuples(st.sampled_from(["append", "insert_before", "insert_after", "delete", "replace",
                                                 "set_edge", "goto"]),
                                fragments, st.integers(min_value=0, max_value=10_000)), min_size=1, max_size=25)


def apply(graph: Graph, end: int, op: str, frag: Fragment, pick: int) -> None:
    steps = sorted(k for k in graph.vertices if k != end)
    if op == "append" or not steps:
        if not steps or end in graph.reachable():  # the chat adds at the end only while the task gets there
            graph.splice_at_end(end, frag)
        return
    vertex = steps[pick % len(steps)]
    content = graph.vertices[vertex]
    if op == "insert_before":
        graph.insert_before(vertex, frag)
    elif op == "insert_after" and isinstance(content, Do | DoUntil):
        graph.insert_after(vertex, frag)
    elif op == "delete":
        graph.delete(vertex, end)
    elif op == "replace" and isinstance(content, Do | DoUntil):
        graph.replace(vertex, frag)
    elif op == "set_edge" and isinstance(content, If):
        graph.set_edge(vertex, "orelse", frag)
    elif op == "goto" and end in graph.reachable():
        target = steps[(pick // 7) % len(steps)]
        graph.splice_at_end(end, Fragment({1: GoTo(target=target)}, 1, 100))
        graph.collect(keep=end)


def built(ops: list[tuple[str, Fragment, int]],
          after_each: Callable[[Graph, int], None] | None = None) -> tuple[Graph, int]:
    """The task the edits make from an empty one (and its open end), checked after each edit if asked."""
    graph = Graph.empty()
    end = graph.start
    for op, frag, pick in ops:
        apply(graph, end, op, frag, pick)
        if after_each is not None:
            after_each(graph, end)
    return graph, end


@settings(max_examples=300, deadline=None)
@given(operations)
def test_edits_keep_the_graph_defined_connected_and_reachable(ops: list[tuple[str, Fragment, int]]) -> None:
    graph = Graph.empty()
    end = graph.start
    for op, frag, pick in ops:
        apply(graph, end, op, frag, pick)
        task = graph.copy()
        if end not in task.reachable():
            del task.vertices[end]  # a task that loops or stops before its end gives its program without it
        program = task.program()
        assert valid(program) == [], (op, program)
        alive = graph.reachable()
        assert set(graph.vertices) - alive <= {end}, op  # nothing is left behind but the open end
        assert len(set(graph.vertices)) == len(graph.vertices)


@settings(max_examples=300, deadline=None)
@given(operations)
def test_the_read_back_numbers_every_step_once_in_order(ops: list[tuple[str, Fragment, int]]) -> None:
    graph, end = built(ops)
    o = outline(graph, end)
    steps = [k for k in graph.reachable() if k != end]
    numbered = o.numbers
    assert sorted(numbered) == sorted(steps)  # every step, and nothing else, has a number
    assert sorted(numbered.values()) == list(range(1, len(steps) + 1))  # 1..n, each once
    assert [i.number for i in o.steps() if i.number] == list(range(1, len(steps) + 1))  # in reading order


@settings(max_examples=200, deadline=None)
@given(operations, fragments)
def test_steps_added_at_the_end_get_the_numbers_the_whole_read_back_gives(
        ops: list[tuple[str, Fragment, int]], last: Fragment) -> None:
    graph, end = built(ops)
    if end not in graph.reachable():
        return  # the task never gets to its end: nothing can be added there
    before = len([k for k in graph.vertices if k != end])
    if not outline(graph, end).ends_last:
        return  # the end is reached inside a branch that never rejoins: the chat reads the whole task then
    ids = graph.splice_at_end(end, last)
    local = outline(graph, end, start=ids[last.entry], offset=before)
    whole = outline(graph, end)
    if any(i.kind == "jump" for i in local.steps()):
        return  # a jump back out of the new steps: the chat reads the whole task then
    assert {v: n for v, n in whole.numbers.items() if v in ids.values()} == local.numbers


def test_deleting_an_if_takes_its_branches_and_joins_its_predecessors_to_where_they_met() -> None:
    graph = Graph.empty()
    end = graph.start
    graph.splice_at_end(end, fragment("row", 1))
    ids = graph.splice_at_end(end, fragment("if", 1))
    graph.splice_at_end(end, fragment("row", 2))
    removed = graph.delete(ids[1], end)
    assert removed == {ids[1], ids[2], ids[3]}
    assert [type(c).__name__ for c in graph.vertices.values()].count("If") == 0
    assert valid(graph.program()) == [] and len(outline(graph, end).numbers) == 3


def test_an_edge_back_to_a_loop_is_not_moved_by_an_insert_before_the_loop() -> None:
    graph = Graph.empty()
    end = graph.start
    ids = graph.splice_at_end(end, fragment("while", 1))
    head, body = ids[1], ids[2]
    graph.insert_before(head, fragment("row", 1))
    assert graph.vertices[body] == Do(action=ACTIONS[0], then=head)  # the body still loops to the test
    assert isinstance(graph.vertices[graph.start], Do)  # the new step comes first, once
    assert isinstance(graph.vertices[end], End)


def _run_ops(ops: list[tuple[str, Fragment, int]]) -> tuple[Graph, int]:
    def defined(graph: Graph, end: int) -> None:
        assert end in graph.vertices and graph.start in graph.vertices
        assert all(t in graph.vertices for c in graph.vertices.values() for t in c.targets())

    return built(ops, defined)


def test_deleting_a_loop_nested_in_a_loop_takes_only_its_own_body() -> None:
    """Found by the law above: the inner loop's way out leads round the outer loop and back, so
    "what the way out reaches" had swallowed the body, and the delete left a step looping on itself."""
    _run_ops([("append", fragment("while", 1), 0), ("append", fragment("row", 1), 0),
              ("replace", fragment("while", 1), 1), ("delete", fragment("row", 1), 2)])
    _run_ops([("append", fragment("while", 1), 0), ("append", fragment("row", 3), 0),
              ("set_edge", fragment("while", 1), 0), ("delete", fragment("row", 1), 2455)])


def test_the_end_reached_inside_an_earlier_loop_is_not_read_last() -> None:
    """Found by the numbering law: a loop's body that leaves for the task's end means steps added
    there are read inside the loop, not after the last step."""
    from interpreter.syntax import parse

    graph = Graph.of(parse('P(V(3, if Visible("crate") then 10 else 6), V(6, if Visible("crate") then 4 else 1)'
                           '::V(4, do Photo() then 3)::V(10, do Say("hi") then 1)::V(1, end)::nil)'))
    assert not outline(graph, 1).ends_last
