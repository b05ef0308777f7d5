"""The statics: when a program is valid (Benson & Aldrich, appendix B), and more.

    valid(P(V(s, c), vs))  iff  defined(V(s, c) :: vs) = U
                           and  connected(V(s, c) :: vs, ∅, s) = U

`defined` asks that vertex ids be unique; `connected` that every edge target
is defined and every vertex is reachable from the start.  The paper states
both recursively; here they are loops over explicit worklists, linear in the
size of the program, so a million-vertex chain is as fine as a short one.

Beyond the paper, `well_typed` checks calls against a robot signature, `remembered`
(memory.py) that every key read is kept on every path before it, and
`loop_warnings` / `branch_warnings` point out programs that are valid yet
probably not what the teacher meant.  Warnings never block a run.

A judgment that holds returns no diagnostics (the paper's U); one that fails
returns all of its diagnostics at once, never only the first.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from .ast import Call, End, GoTo, If, Program, Vertex, calls
from .diagnostics import Diagnostic, IGLError, Position
from .memory import IS, IS_OPERATION, remembered
from .signature import Operation, Signature, did_you_mean
from .syntax import SourceMap

TARGET_NAMES = {"do": ("then",), "do_until": ("then",), "if": ("then", "else"), "goto": ("goto",)}


class _Where:
    """Positions for diagnostics; a program built in code has none and that is fine."""

    def __init__(self, source_map: SourceMap | None) -> None:
        self.map = source_map

    def vertex(self, index: int) -> Position | None:
        return self.map.vertex(index) if self.map else None

    def vertex_id(self, index: int) -> Position | None:
        return self.map.vertex_id(index) if self.map else None

    def target(self, index: int, which: int) -> Position | None:
        return self.map.target(index, which) if self.map else None

    def call(self, index: int, which: int) -> Position | None:
        return self.map.call(index, which) if self.map else None

    def argument(self, index: int, which: int, arg: int) -> Position | None:
        return self.map.argument(index, which, arg) if self.map else None


def defined(vertices: tuple[Vertex, ...], source_map: SourceMap | None = None) -> list[Diagnostic]:
    """defined(vs) = U when no two vertices share an id."""
    where = _Where(source_map)
    first: dict[int, int] = {}
    out: list[Diagnostic] = []
    for index, vertex in enumerate(vertices):
        seen = first.setdefault(vertex.id, index)
        if seen != index:
            earlier = where.vertex(seen)
            note = (f"vertex {vertex.id} is first defined at line {earlier.line}, column {earlier.column}",) \
                if earlier else ()
            out.append(Diagnostic("error", "defined.duplicate", f"vertex {vertex.id} is defined twice",
                                  where.vertex_id(index), vertex.id, note))
    return out


def connected(vertices: tuple[Vertex, ...], start: int | None = None,
              source_map: SourceMap | None = None) -> list[Diagnostic]:
    """connected(vs, ∅, s) = U when every target exists and every vertex is reachable from s.

    Iterative depth-first search; `seen` plays the paper's visited set.
    """
    where = _Where(source_map)
    if not vertices:
        return [Diagnostic("error", "connected.empty", "the program has no vertices")]
    if start is None:
        start = vertices[0].id
    index_of: dict[int, int] = {}
    for index, vertex in enumerate(vertices):
        index_of.setdefault(vertex.id, index)
    out: list[Diagnostic] = []
    # Undefined targets, reported where they are written, in source order.
    for index, vertex in enumerate(vertices):
        for which, target in enumerate(vertex.content.targets()):
            if target not in index_of:
                edge = TARGET_NAMES[vertex.content.kind][which]
                close = _closest_id(target, index_of)
                notes = (f"defined vertices near it: {close}",) if close else ()
                out.append(Diagnostic(
                    "error", "connected.undefined",
                    f"vertex {vertex.id} goes to vertex {target} ({edge}), which does not exist",
                    where.target(index, which), vertex.id, notes))
    seen: set[int] = set()
    stack = [start] if start in index_of else []
    while stack:
        n = stack.pop()
        if n in seen:
            continue
        seen.add(n)
        for target in vertices[index_of[n]].content.targets():
            if target in index_of and target not in seen:
                stack.append(target)
    for index, vertex in enumerate(vertices):
        if vertex.id not in seen and index_of[vertex.id] == index:
            out.append(Diagnostic(
                "error", "connected.unreachable",
                f"vertex {vertex.id} cannot be reached from the start vertex {start}",
                where.vertex(index), vertex.id))
    return out


def _closest_id(target: int, ids: dict[int, int]) -> str:
    if len(ids) > 10_000:
        return ""
    near = sorted(ids, key=lambda i: abs(i - target))[:3]
    return ", ".join(str(i) for i in sorted(near))


Problem = tuple[str, str, "int | None", tuple[str, ...]]  # code, message, argument index, notes


def well_typed(program: Program, signature: Signature,
               source_map: SourceMap | None = None) -> list[Diagnostic]:
    """Every action and condition exists in the signature and is applied rightly.

    A call's problems depend only on the call, so each distinct call is typed
    once; positions are looked up only for calls that have problems.
    """
    where = _Where(source_map)
    out: list[Diagnostic] = []
    problems_of: dict[tuple[int, bool], list[Problem]] = {}
    for index, vertex in enumerate(program.vertices):
        content = vertex.content
        for which, call in enumerate(calls(content)):
            is_action = which == 0 and not isinstance(content, If)
            key = (id(call), is_action)  # calls are alive as long as the program: ids are stable
            problems = problems_of.get(key)
            if problems is None:
                problems = problems_of[key] = _problems(call, is_action, signature)
            for code, message, arg, notes in problems:
                position = where.call(index, which) if arg is None else where.argument(index, which, arg)
                out.append(Diagnostic("error", code, message, position, vertex.id, notes))
    return out


def _problems(call: Call, is_action: bool, signature: Signature) -> list[Problem]:
    role = "action" if is_action else "condition"
    op = signature.action(call.name) if is_action else signature.condition(call.name)
    if op is None and not is_action and call.name == IS:
        op = IS_OPERATION  # memory is the language's, whatever the robot
    if op is None:
        return [_unknown(call, role, signature)]
    return _arguments(call, op)


def _unknown(call: Call, role: str, signature: Signature) -> Problem:
    names = [op.name for op in (signature.actions if role == "action" else signature.conditions)]
    other = signature.condition(call.name) if role == "action" else signature.action(call.name)
    if other is not None:
        message = (f"{call.name} is a condition, not an action" if role == "action"
                   else f"{call.name} is an action, not a condition")
    else:
        message = f"unknown {role} {call.name}"
        suggestion = did_you_mean(call.name, names)
        if suggestion:
            message += f"; did you mean {suggestion}?"
    return (f"typing.unknown_{role}", message, None, (f"{signature.robot} {role}s: {', '.join(names)}",))


def _arguments(call: Call, op: Operation) -> list[Problem]:
    if len(call.args) != len(op.params):
        plural = "s" if len(op.params) != 1 else ""
        return [("typing.arity",
                 f"{op.name} takes {len(op.params)} argument{plural} ({op.usage()}), not {len(call.args)}",
                 None, ())]
    out: list[Problem] = []
    for i, (value, param) in enumerate(zip(call.args, op.params, strict=True)):
        if param.type == "number":
            if isinstance(value, str | tuple):
                out.append(("typing.type", f"{op.name}'s {param.name} is a number, not {_given(value)}", i, ()))
            elif not math.isfinite(value) or (param.min is not None and value < param.min) \
                    or (param.max is not None and value > param.max):
                out.append(("typing.range",
                            f"{op.name}'s {param.name} must be {param.describe_range()}, not {value:g}", i, ()))
        elif param.type == "choices":
            if not isinstance(value, tuple):
                out.append(("typing.type", f"{op.name}'s {param.name} is a list of strings "
                                           f'(["yes", "no"]), not {_given(value)}', i, ()))
            elif len(value) < 2 or len(set(value)) != len(value) or not all(v.strip() for v in value):
                out.append(("typing.choices", f"{op.name}'s {param.name} needs two or more different, "
                                              "non-empty choices", i, ()))
        elif not isinstance(value, str):
            out.append(("typing.type", f"{op.name}'s {param.name} is a string, not {_given(value)}", i, ()))
    return out


def _given(value: object) -> str:
    return "a list" if isinstance(value, tuple) else "a string" if isinstance(value, str) else "a number"


def _successors(program: Program) -> tuple[dict[int, int], list[tuple[int, ...]]]:
    index_of = {v.id: i for i, v in reversed(list(enumerate(program.vertices)))}
    succ = [tuple(index_of[t] for t in v.content.targets() if t in index_of) for v in program.vertices]
    return index_of, succ


def loop_warnings(program: Program, source_map: SourceMap | None = None) -> list[Diagnostic]:
    """A cycle from which no `end` can be reached: "this loop never ends".

    Vertices that cannot reach an end are found by a backward search from the
    ends; among them, each strongly connected component with a cycle is one
    loop, reported once at its first vertex in source order.
    """
    where = _Where(source_map)
    _, succ = _successors(program)
    n = len(succ)
    preds: list[list[int]] = [[] for _ in range(n)]
    for i, targets in enumerate(succ):
        for t in targets:
            preds[t].append(i)
    can_end = [isinstance(v.content, End) for v in program.vertices]
    stack = [i for i in range(n) if can_end[i]]
    while stack:
        i = stack.pop()
        for p in preds[i]:
            if not can_end[p]:
                can_end[p] = True
                stack.append(p)
    stuck = [i for i in range(n) if not can_end[i]]
    if not stuck:
        return []
    return _cycle_warnings(program, where, _cycles(stuck, succ), "loop.never_ends", lambda ids, shown, first:
                           f"this loop never ends: vertices {shown} can never reach an end" if len(ids) > 1
                           else f"this loop never ends: vertex {ids[0]} goes back to itself and can never reach an end")


def _cycle_warnings(program: Program, where: _Where, components: list[list[int]], code: str,
                    message: Callable[[list[int], str, Vertex], str]) -> list[Diagnostic]:
    """One warning for each cycle, at its first vertex in source order, naming its vertices."""
    out: list[Diagnostic] = []
    for component in components:
        first = min(component)
        ids = [program.vertices[i].id for i in sorted(component)]
        shown = ", ".join(str(i) for i in ids[:8]) + (", …" if len(ids) > 8 else "")
        out.append(Diagnostic("warning", code, message(ids, shown, program.vertices[first]), where.vertex(first),
                              program.vertices[first].id))
    return out


def busy_warnings(program: Program, source_map: SourceMap | None = None) -> list[Diagnostic]:
    """A cycle with no action in it: the robot tests its conditions again and again and does nothing.

    ("as long as there's a crate ahead" with the "keep going" lost.)  Each strongly connected
    component of the `if`/`goto` vertices that holds a cycle is reported once.
    """
    where = _Where(source_map)
    _, succ = _successors(program)
    idle = [i for i, v in enumerate(program.vertices) if isinstance(v.content, If | GoTo)]
    return _cycle_warnings(program, where, _cycles(idle, succ), "loop.busy", lambda ids, shown, first:
                           (f"this loop does nothing: vertex {shown} goes back to itself with no action"
                            if isinstance(first.content, GoTo) else
                            f"this loop does nothing: vertex {shown} tests its condition again and again, with no "
                            "action") if len(ids) == 1 else
                           f"this loop does nothing: vertices {shown} only test conditions and jump, with no action "
                           "between")


def _cycles(nodes: list[int], succ: list[tuple[int, ...]]) -> list[list[int]]:
    """Strongly connected components (iterative Tarjan) of `nodes` that hold a cycle."""
    inside = set(nodes)
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    on_stack: set[int] = set()
    stack: list[int] = []
    result: list[list[int]] = []
    counter = 0
    for root in nodes:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            v, pos = work.pop()
            if pos == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on_stack.add(v)
            targets = [t for t in succ[v] if t in inside]
            if pos < len(targets):
                work.append((v, pos + 1))
                w = targets[pos]
                if w not in index:
                    work.append((w, 0))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            if low[v] == index[v]:
                component = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    component.append(w)
                    if w == v:
                        break
                if len(component) > 1 or v in succ[v]:
                    result.append(component)
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
    return result


def branch_warnings(program: Program, source_map: SourceMap | None = None) -> list[Diagnostic]:
    """An If whose two branches go to the same vertex decides nothing."""
    where = _Where(source_map)
    out = []
    for index, vertex in enumerate(program.vertices):
        c = vertex.content
        if isinstance(c, If) and c.then == c.orelse:
            out.append(Diagnostic(
                "warning", "if.same_branches",
                f"both branches of vertex {vertex.id} go to vertex {c.then}, so the test decides nothing",
                where.target(index, 1), vertex.id))
    return out


@dataclass
class CheckResult:
    diagnostics: list[Diagnostic] = field(default_factory=list)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == "error"]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == "warning"]

    @property
    def ok(self) -> bool:
        return not self.errors


def valid(program: Program, source_map: SourceMap | None = None) -> list[Diagnostic]:
    """valid(P(V(s,c), vs)): defined and connected, the paper's judgment."""
    return defined(program.vertices, source_map) + connected(program.vertices, program.start.id, source_map)


def check(program: Program, signature: Signature | None = None,
          source_map: SourceMap | None = None) -> CheckResult:
    """All the statics at once: validity, typing (with a signature), then warnings.

    Warnings are computed only for a valid graph; on an invalid one they would
    be guesses about edges that do not exist.
    """
    diagnostics = valid(program, source_map)
    graph_ok = not diagnostics
    if signature is not None:
        diagnostics += well_typed(program, signature, source_map)
    if graph_ok:  # which keys reach a vertex is a question about its paths: only asked of a valid graph
        diagnostics += remembered(program, signature, source_map)
    if not diagnostics:
        diagnostics += loop_warnings(program, source_map) + busy_warnings(program, source_map) + \
            branch_warnings(program, source_map)
    return CheckResult(diagnostics)


def require_valid(program: Program, signature: Signature | None = None,
                  source_map: SourceMap | None = None, text: str | None = None,
                  filename: str = "<input>") -> CheckResult:
    """`check`, raising `IGLError` when there are errors (for code that must not run invalid graphs)."""
    result = check(program, signature, source_map)
    if not result.ok:
        raise IGLError(result.errors, text, filename)
    return result
