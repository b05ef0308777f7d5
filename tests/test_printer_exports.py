"""Canonical printing, renumbering, labels and the DOT / Mermaid / JSON exports."""

from __future__ import annotations

import json

import pytest
from paths import COFFEE

from interpreter.ast import Call, Program, json_schema
from interpreter.describe import action_label, condition_label, vertex_label
from interpreter.exports import edges, to_dot, to_json_graph, to_mermaid
from interpreter.printer import format_number, print_program, renumber
from interpreter.syntax import parse


def test_the_seed_program_is_already_canonical() -> None:
    assert print_program(parse(COFFEE)) == COFFEE


@pytest.mark.parametrize(("value", "text"), [
    (5.0, "5"), (0.5, "0.5"), (-1.57, "-1.57"), (0.0, "0"), (-0.0, "0"), (1e-05, "1e-05"),
    (1e16, "1e+16"), (123456789.0, "123456789"), (0.1 + 0.2, "0.30000000000000004"),
])
def test_numbers_print_as_the_shortest_decimal_that_round_trips(value: float, text: str) -> None:
    assert format_number(value) == text
    assert float(text) == value


def test_one_vertex_per_line() -> None:
    text = print_program(parse("P(V(1, do Say(\"a\\\"b\") then 2),   V(2, end) :: nil)"))
    assert text == 'P(V(1, do Say("a\\"b") then 2),\nV(2, end)\n::nil)\n'
    assert print_program(parse("P(V(1, goto 1), nil)")) == "P(V(1, goto 1),\nnil)\n"


def test_renumber_is_depth_first_then_before_else() -> None:
    p = parse('P(V(10, if Visible("x") then 30 else 20), V(20, do Say("no") then 40)'
              '::V(30, do Say("yes") then 40)::V(40, end)::nil)')
    r = renumber(p)
    assert print_program(r) == ('P(V(1, if Visible("x") then 2 else 4),\nV(2, do Say("yes") then 3)\n'
                                '::V(3, end)\n::V(4, do Say("no") then 3)\n::nil)\n')
    assert renumber(r) == r


def test_labels_read_like_a_person_would_say_them() -> None:
    p = parse(COFFEE)
    assert vertex_label(p.vertices[2]) == "3: Move 5 m"
    assert vertex_label(p.vertices[0]) == "1: Move 5 m until within 0.1 m of landmark[1]"
    assert vertex_label(p.vertices[3]) == "4: Turn 90° right"
    assert vertex_label(p.vertices[4]) == "5: if see landmark[3]"
    assert vertex_label(p.vertices[7]) == "8: end"
    assert action_label(Call(name="Move", args=(-0.5, 0.0, 0.0, 0.5, 0.5))) == "Move 0.5 m back"
    assert action_label(Call(name="Face", args=(1.5708,))) == "Face north"
    assert action_label(Call(name="Navigate", args=("kitchen",))) == "Go to kitchen"
    assert condition_label(Call(name="Told", args=("stop",))) == 'told "stop"'
    assert action_label(Call(name="Fly", args=(3.0,))) == "Fly(3)"


def test_edges_tell_then_else_and_until_apart() -> None:
    kinds = {(s, t): k for s, t, k in edges(parse(COFFEE))}
    assert kinds[(1, 1)] == "until" and kinds[(1, 2)] == "then"
    assert kinds[(5, 6)] == "then" and kinds[(5, 7)] == "else"


def test_dot_export() -> None:
    dot = to_dot(parse(COFFEE), "getcoffee")
    assert dot.startswith('digraph "getcoffee" {')
    assert 'v3 [label="3: Move 5 m"];' in dot
    assert "v5 -> v7 [label=else, style=dashed];" in dot
    assert "v1 -> v1 [label=until, style=dotted];" in dot
    assert 'v6 [label="6: Say \\"Can I get a coffee please?\\""];' in dot


def test_mermaid_export() -> None:
    mm = to_mermaid(parse(COFFEE))
    assert mm.splitlines()[0] == "flowchart TD"
    assert '  v5{"5: if see landmark[3]"}' in mm
    assert "  v5 -.->|else| v7" in mm
    assert "#quot;Can I get a coffee please?#quot;" in mm


def test_json_export_carries_labels_and_the_program() -> None:
    data = json.loads(to_json_graph(parse(COFFEE)))
    assert data["start"] == 1
    assert {"id": 3, "kind": "do", "label": "3: Move 5 m"} in data["nodes"]
    assert {"source": 5, "target": 7, "kind": "else"} in data["edges"]
    assert Program.model_validate(data["program"]) == parse(COFFEE)


def test_json_round_trip_and_schema() -> None:
    p = parse(COFFEE)
    assert Program.from_json(p.to_json()) == p
    schema = json.loads(json_schema())
    assert schema["title"] == "Instruction graph program"
    assert {"Do", "DoUntil", "If", "GoTo", "End", "Vertex", "Call"} <= set(schema["$defs"])


def test_the_ast_is_frozen_and_validates() -> None:
    from pydantic import ValidationError

    p = parse(COFFEE)
    with pytest.raises(ValidationError):
        p.vertices[0].id = 5  # type: ignore[misc]
    with pytest.raises(ValidationError):
        Program.model_validate({"vertices": []})
    with pytest.raises(ValidationError):
        Program.model_validate({"vertices": [{"id": 1, "content": {"kind": "jump"}}]})
