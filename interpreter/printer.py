"""Canonical program text, and renumbering: canonical (depth-first, `igl fmt --canonical`) or in a given order.

The canonical form is the paper's layout: the start vertex on the first line
inside `P(`, the second vertex on the next line, every later one on its own
line after `::`, and `::nil)` last.  Numbers print as the shortest decimal that reads back as the same float
(`5`, `0.5`, `-1.57`), so `parse(print_program(p)) == p` for every program.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from .ast import Argument, Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from .syntax import encode_string

if TYPE_CHECKING:
    from .comments import Comments


def format_number(value: float) -> str:
    if value == 0:
        return "0"
    if value.is_integer() and abs(value) < 1e16:
        return str(int(value))
    return repr(value)


def format_argument(a: Argument) -> str:
    if isinstance(a, str):
        return encode_string(a)
    if isinstance(a, tuple):
        return "[" + ", ".join(encode_string(s) for s in a) + "]"
    return format_number(a)


def format_call(call: Call) -> str:
    return f"{call.name}({', '.join(format_argument(a) for a in call.args)})"


def format_content(content: Do | DoUntil | If | GoTo | End) -> str:
    if isinstance(content, Do):
        if content.keep is not None:
            return f"do {format_call(content.action)} -> {encode_string(content.keep)} then {content.then}"
        return f"do {format_call(content.action)} then {content.then}"
    if isinstance(content, DoUntil):
        return f"do {format_call(content.action)} until {format_call(content.until)} then {content.then}"
    if isinstance(content, If):
        return f"if {format_call(content.condition)} then {content.then} else {content.orelse}"
    if isinstance(content, GoTo):
        return f"goto {content.target}"
    return "end"


def format_vertex(vertex: Vertex) -> str:
    return f"V({vertex.id}, {format_content(vertex.content)})"


def print_program(program: Program, comments: Comments | None = None) -> str:
    """The canonical text, ending in a newline, laid out as the paper writes it.

    With `comments` (from `interpreter.comments.comments_of`, indexed like `program.vertices`), each
    comment is kept: on its own line before its vertex, or after its vertex on the vertex's line.
    """
    start, *rest = program.vertices
    lines = [f"P({format_vertex(start)},"]
    lines.extend(format_vertex(v) if i == 0 else "::" + format_vertex(v) for i, v in enumerate(rest))
    if comments:
        kept: list[str] = []
        for i, line in enumerate(lines):
            kept += comments.leading.get(i, [])
            kept.append("  ".join([line, *comments.trailing.get(i, [])]))
        lines = kept
    lines.append("::nil)" if rest else "nil)")
    if comments:
        lines += comments.footer
    return "\n".join(lines) + "\n"


def renumbering(program: Program) -> dict[int, int]:
    """Old id → new id for `renumber`: 1..n depth-first from the start, then-edge before else-edge.

    Vertices the start cannot reach keep their source order after the rest.
    A program with a duplicate id or a target that names no vertex cannot be
    renumbered faithfully (a dangling target could land on a new id), so it is
    refused with ValueError; the checker says what is wrong with it.
    """
    by_id: dict[int, Vertex] = {}
    for v in program.vertices:
        if v.id in by_id:
            raise ValueError(f"cannot renumber: vertex {v.id} is defined twice")
        by_id[v.id] = v
    for v in program.vertices:
        missing = [t for t in v.content.targets() if t not in by_id]
        if missing:
            raise ValueError(f"cannot renumber: vertex {v.id} goes to vertex {missing[0]}, which does not exist")
    order: list[int] = []
    seen: set[int] = set()
    stack = [program.start.id]
    while stack:
        n = stack.pop()
        if n in seen:
            continue
        seen.add(n)
        order.append(n)
        stack.extend(reversed(by_id[n].content.targets()))
    for v in program.vertices:
        if v.id not in seen:
            seen.add(v.id)
            order.append(v.id)
    return {old: i for i, old in enumerate(order, start=1)}


def renumbering_from(program: Program, numbers: Mapping[int, int]) -> dict[int, int]:
    """Old id → new id where the vertices `numbers` numbers come first, in the order of their numbers,
    and every other vertex after them in `renumbering`'s order; the ids are 1..n.

    The chat numbers a task's steps in reading order (`interpreter.outline`); with those numbers, the
    program's ids are its steps' numbers and what is no step of its own (the task's end) follows them,
    so the program run, saved, recorded and shown says "step 5" where the read-back says "5.".
    A number for a vertex the program does not hold is ignored.
    """
    rest = renumbering(program)
    ids = [v.id for v in program.vertices]
    order = sorted(ids, key=lambda k: (0, numbers[k]) if k in numbers else (1, rest[k]))
    return {old: i for i, old in enumerate(order, start=1)}


def relabel(program: Program, new_id: dict[int, int]) -> Program:
    """The program with ids and targets mapped through `new_id`, vertices in the new order."""

    def content(c: Do | DoUntil | If | GoTo | End) -> Do | DoUntil | If | GoTo | End:
        if isinstance(c, Do | DoUntil):
            return c.model_copy(update={"then": new_id[c.then]})
        if isinstance(c, If):
            return c.model_copy(update={"then": new_id[c.then], "orelse": new_id[c.orelse]})
        if isinstance(c, GoTo):
            return c.model_copy(update={"target": new_id[c.target]})
        return c

    vertices = sorted((Vertex(id=new_id[v.id], content=content(v.content)) for v in program.vertices),
                      key=lambda v: v.id)
    start = next(v for v in vertices if v.id == new_id[program.start.id])
    return Program(vertices=(start, *(v for v in vertices if v is not start)))


def renumber(program: Program) -> Program:
    """Vertices renumbered 1..n in depth-first order from the start, then-edge before else-edge."""
    return relabel(program, renumbering(program))
