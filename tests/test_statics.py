"""The statics: the paper's `defined` and `connected`, typing against a signature, warnings."""

from __future__ import annotations

import pytest
from paths import PROGRAMS

from interpreter.diagnostics import Diagnostic
from interpreter.signature import load_signature, turtlebot
from interpreter.statics import branch_warnings, check, connected, defined, loop_warnings, valid, well_typed
from interpreter.syntax import parse, parse_source


def diagnose(text: str) -> list[Diagnostic]:
    parsed = parse_source(text)
    return check(parsed.program, turtlebot(), parsed.source_map).diagnostics


def codes(text: str) -> list[str]:
    return [d.code for d in diagnose(text)]


def test_the_seed_programs() -> None:
    assert diagnose((PROGRAMS / "getcoffee.ig").read_text()) == []
    assert diagnose((PROGRAMS / "hello.ig").read_text()) == []
    [d] = diagnose((PROGRAMS / "missing_vertex.ig").read_text())
    assert d.code == "connected.undefined" and d.vertex == 1
    assert "vertex 2" in d.message and "does not exist" in d.message
    assert d.position is not None and (d.position.line, d.position.column) == (1, 36)


def test_defined_holds_when_ids_are_unique() -> None:
    assert defined(parse("P(V(1, goto 2), V(2, end)::nil)").vertices) == []
    parsed = parse_source("P(V(1, goto 2), V(2, end)::V(2, end)::nil)")
    [d] = defined(parsed.program.vertices, parsed.source_map)
    assert d.code == "defined.duplicate" and "vertex 2 is defined twice" in d.message
    assert d.position is not None and d.position.column == 30  # the id of the second V(2, …)
    assert "first defined at line 1, column 17" in d.notes[0]


def test_connected_wants_every_target_defined_and_every_vertex_reachable() -> None:
    p = parse("P(V(1, if Obstacle(1) then 2 else 9), V(2, end)::V(3, goto 2)::nil)")
    found = connected(p.vertices, 1)
    assert sorted(d.code for d in found) == ["connected.undefined", "connected.unreachable"]
    assert any("vertex 1 goes to vertex 9 (else)" in d.message for d in found)
    assert any("vertex 3 cannot be reached" in d.message for d in found)


def test_connected_has_no_recursion_limit() -> None:
    n = 50_000  # the earlier interpreter's recursive `connected` died at 800
    text = "P(" + ",\n".join([f"V({i}, goto {i + 1})" for i in range(1, 3)]) + "\n" + \
        "".join(f"::V({i}, goto {i + 1})\n" for i in range(3, n)) + f"::V({n}, end)\n::nil)"
    p = parse(text)
    assert valid(p) == []


def test_all_errors_are_reported_at_once() -> None:
    text = ('P(V(1, do Mvoe(1) then 2),\nV(2, if Visble("x") then 3 else 4)\n::V(3, do Move(1, 0, 0, 0.9, 0.5)'
            ' then 5)\n::V(4, end)\n::nil)')
    found = diagnose(text)
    assert [d.code for d in found] == ["connected.undefined", "typing.unknown_action",
                                       "typing.unknown_condition", "typing.range"]
    assert [d.position.line for d in found if d.position] == [3, 1, 2, 3]


@pytest.mark.parametrize(("call", "code", "message"), [
    ("do Mvoe(1, 0, 0, 0.5, 0.5) then 2", "typing.unknown_action", "did you mean Move?"),
    ("do Dance() then 2", "typing.unknown_action", "unknown action Dance"),
    ("if Visble(\"x\") then 2 else 2", "typing.unknown_condition", "did you mean Visible?"),
    ("do Visible(\"x\") then 2", "typing.unknown_action", "Visible is a condition, not an action"),
    ("if Say(\"x\") then 2 else 2", "typing.unknown_condition", "Say is an action, not a condition"),
    ("do Move(1, 0, 0) then 2", "typing.arity", "Move takes 5 arguments (Move(dx, dy, dtheta, v, w)), not 3"),
    ("do Photo(1) then 2", "typing.arity", "Photo takes 0 arguments"),
    ("do Say(5) then 2", "typing.type", "Say's text is a string, not a number"),
    ("do Move(\"far\", 0, 0, 0.5, 0.5) then 2", "typing.type", "Move's dx is a number, not a string"),
    ("do Move(1, 0, 0, 0.8, 0.5) then 2", "typing.range", "Move's v must be between 0 and 0.7 m/s, not 0.8"),
    ("do Move(1, 0, 0, 0.5, -1) then 2", "typing.range", "Move's w must be between 0 and 3 rad/s"),
    ("do Wait(-1) then 2", "typing.range", "Wait's seconds must be at least 0 s"),
    ("do Move(1, 0, 0, 0.5, 0.5) until Stop(-1, \"x\") then 2", "typing.range", "Stop's d must be at least 0"),
])
def test_typing_against_the_turtlebot_signature(call: str, code: str, message: str) -> None:
    found = diagnose(f"P(V(1, {call}), V(2, end)::nil)")
    assert [d.code for d in found] == [code]
    assert message in found[0].message
    assert found[0].position is not None


def test_range_errors_point_at_the_argument() -> None:
    text = "P(V(1, do Move(1, 0, 0, 0.5, 3.5) then 2), V(2, end)::nil)"
    [d] = diagnose(text)
    assert d.position is not None and text[d.position.column - 1:].startswith("3.5")


def test_every_turtlebot_call_types() -> None:
    text = """P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "crate") then 2),
V(2, do Say("hi") then 3)
::V(3, do Photo() then 4)
::V(4, do Navigate("kitchen") until Obstacle(0.5) then 5)
::V(5, do Face(1.5708) until Told("stop") then 6)
::V(6, if Asked("is the door open?") then 7 else 8)
::V(7, do Wait(2) then 8)
::V(8, if Visible("barista") then 9 else 9)
::V(9, end)
::nil)"""
    assert codes(text) == ["if.same_branches"]


def test_a_loop_that_never_ends_is_a_warning() -> None:
    p = parse_source('P(V(1, do Say("a") then 2), V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)::V(3, goto 2)::nil)')
    [w] = loop_warnings(p.program, p.source_map)
    assert w.severity == "warning" and "this loop never ends" in w.message and "2, 3" in w.message
    assert check(p.program, turtlebot()).ok  # warnings do not block


def test_a_loop_with_an_exit_is_fine() -> None:
    p = parse('P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2), V(2, if Visible("x") then 3 else 1)::V(3, end)::nil)')
    assert loop_warnings(p) == []
    assert loop_warnings(parse("P(V(1, goto 1), nil)"))[0].message.startswith("this loop never ends: vertex 1")


def test_a_branch_into_a_dead_loop_reports_the_loop_once() -> None:
    p = parse('P(V(1, if Visible("x") then 2 else 4), V(2, goto 3)::V(3, goto 2)::V(4, end)::nil)')
    [w] = loop_warnings(p)
    assert w.vertex == 2


def test_if_with_the_same_branches_is_a_warning() -> None:
    [w] = branch_warnings(parse('P(V(1, if Visible("x") then 2 else 2), V(2, end)::nil)'))
    assert "both branches of vertex 1 go to vertex 2" in w.message


def test_warnings_wait_for_a_valid_graph() -> None:
    assert codes('P(V(1, if Visible("x") then 2 else 2), nil)') == ["connected.undefined", "connected.undefined"]


def test_a_signature_loads_from_a_data_file(tmp_path: object) -> None:
    import pathlib

    path = pathlib.Path(str(tmp_path)) / "drone.yaml"
    path.write_text("robot: Drone\nactions:\n  - {name: Fly, meaning: fly, params: "
                    "[{name: h, type: number, unit: m, min: 0, max: 100}]}\nconditions: []\n")
    drone = load_signature(path)
    p = parse("P(V(1, do Fly(120) then 2), V(2, end)::nil)")
    [d] = well_typed(p, drone)
    assert "Fly's h must be between 0 and 100 m" in d.message


def test_a_broken_signature_file_names_the_field(tmp_path: object) -> None:
    import pathlib

    from interpreter.signature import SignatureError

    path = pathlib.Path(str(tmp_path)) / "bad.yaml"
    path.write_text("robot: X\nactions:\n  - {name: Go, meaning: go, params: [{name: a, type: vector}]}\n"
                    "conditions: []\n")
    with pytest.raises(SignatureError, match=r"bad.yaml: not a valid signature: actions.0.params.0.type"):
        load_signature(path)
