"""Memory: what a run keeps (an answer, what the robot saw) and reads back (branches, words it says).

Beyond the paper, and kept small, after py_trees' blackboard: a flat map from keys to strings, with
no scopes and no arithmetic.  Three pieces of the language use it (docs/SEMANTICS.md, "Memory"):

    do a -> K then n        a's result is kept under K (an `Ask`'s answer, a `LookFor`'s yes/no)
    Is(K, v)                a condition, true when K holds v; read from memory, never sensed
    "… {K} …"               a hole in a string argument, filled with K's value when the action starts

Keys may be grouped with a slash ("snack/Jun", "snack/Maya") and a template counts or lists a group:

    {count G}        how many keys of group G are kept so far
    {count G = v}    how many of them hold v
    {which G = v}    the names (after "G/") of those that hold v: "meeting room 2 and meeting room 4"
    {each G}         every name with its value: "Jun: fruit, Maya: crisps and Leo: not here"

`{{` and `}}` are literal braces.  A key's *type* is the set of values it can hold, known from the
action that keeps it (an Ask's choices and "not here"; yes and no for LookFor).  The judgment
`remembered` checks that every key read is kept on every path before it, that `Is` tests a value
the key can hold, and that every template is well formed; the dynamics rely on it for progress.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from .ast import Call, Do, DoUntil, If, Program, Vertex, calls
from .diagnostics import Diagnostic, Position
from .signature import Operation, Parameter, Signature, did_you_mean
from .syntax import SourceMap

IS = "Is"
"""The condition that reads memory: part of the language, whatever the robot's signature."""
IS_OPERATION = Operation(name=IS, meaning="the kept value K is v (read from memory, not sensed)",
                         params=(Parameter(name="key", type="string", meaning="a memory key"),
                                 Parameter(name="value", type="string", meaning="the value it is tested for")))
NOT_HERE = "not here"
"""What an Ask keeps when the person was not there to answer."""


# -- templates ---------------------------------------------------------------------
@dataclass(frozen=True)
class Hole:
    """One `{…}` of a template: `form` is value, count, which or each; `key` a key or a group."""

    form: str
    key: str
    value: str | None = None


Piece = str | Hole

_HOLE = re.compile(r"^\s*(?:(count|which|each)\s+)?([^=]+?)\s*(?:=\s*(.+?))?\s*$")


class TemplateError(ValueError):
    def __init__(self, message: str, offset: int) -> None:
        super().__init__(message)
        self.offset = offset


def parse_template(text: str) -> list[Piece]:
    """A string argument as literal pieces and holes; TemplateError (with its offset) when malformed."""
    if "{" not in text and "}" not in text:
        return [text]
    out: list[Piece] = []
    literal: list[str] = []
    i = 0
    while i < len(text):
        ch = text[i]
        if ch in "{}" and text.startswith(ch * 2, i):
            literal.append(ch)
            i += 2
            continue
        if ch == "}":
            raise TemplateError("a '}' with no '{' before it (write '}}' for a brace)", i)
        if ch == "{":
            close = text.find("}", i)
            if close < 0:
                raise TemplateError("a '{' that is never closed (write '{{' for a brace)", i)
            inner = text[i + 1:close]
            if "{" in inner:
                raise TemplateError("a '{' inside '{…}'", i + 1 + inner.index("{"))
            out += ["".join(literal)] if literal else []
            literal = []
            out.append(_hole(inner, i))
            i = close + 1
            continue
        literal.append(ch)
        i += 1
    if literal:
        out.append("".join(literal))
    return out


def _hole(inner: str, offset: int) -> Hole:
    m = _HOLE.match(inner)
    if m is None or not m.group(2).strip():
        raise TemplateError(f"'{{{inner}}}' is not a hole: write {{KEY}}, {{count GROUP}}, {{count GROUP = VALUE}}, "
                            "{which GROUP = VALUE} or {each GROUP}", offset)
    form, key, value = m.group(1) or "value", m.group(2).strip(), m.group(3)
    if form == "value" and value is not None:
        raise TemplateError(f"'{{{inner}}}': a value test needs count or which ({{count {key} = {value}}})", offset)
    if form == "which" and value is None:
        raise TemplateError(f"'{{{inner}}}': which needs a value ({{which {key} = yes}})", offset)
    if form == "each" and value is not None:
        raise TemplateError(f"'{{{inner}}}': each takes no value", offset)
    return Hole(form, key, value.strip() if value is not None else None)


_ATTEMPT = re.compile(r"\{\s*[^{}\s=][^{}]*\}")


def template(text: str) -> list[Piece] | None:
    """The pieces of a string that is a template, else None; TemplateError when it is a malformed one.

    A string is a template when it has a `{…}` in it.  A brace that opens nothing ("a {", "x}") is
    only a character, so a string means what it always meant unless it holds something hole-shaped;
    one that does must be well formed (`remembered` reports it where it is written).
    """
    if "{" not in text or _ATTEMPT.search(text) is None:
        return None
    pieces = parse_template(text)
    return pieces if any(isinstance(p, Hole) for p in pieces) else None


def _template_or_none(text: str) -> list[Piece] | None:
    try:
        return template(text)
    except TemplateError:
        return None


def has_holes(call: Call) -> bool:
    return any(isinstance(a, str) and _template_or_none(a) is not None for a in call.args)


def in_group(key: str, group: str) -> bool:
    return key.startswith(group.rstrip("/") + "/")


def member(key: str, group: str) -> str:
    return key[len(group.rstrip("/")) + 1:]


def spoken_list(items: Sequence[str], conjunction: str = "and") -> str:
    """ "a", "a and b", "a, b and c"; "none" for nothing."""
    if not items:
        return "none"
    if len(items) == 1:
        return items[0]
    return ", ".join(items[:-1]) + f" {conjunction} " + items[-1]


def fill(text: str, memory: Mapping[str, str]) -> str:
    """A template with its holes filled from `memory` (kept in the order they were kept); any other
    string as it is."""
    pieces = _template_or_none(text)  # a malformed one the checker has reported: said as written
    if pieces is None:
        return text
    out: list[str] = []
    for piece in pieces:
        if isinstance(piece, str):
            out.append(piece)
            continue
        if piece.form == "value":
            out.append(memory.get(piece.key, f"(nothing kept as {piece.key})"))
            continue
        kept = [(member(k, piece.key), v) for k, v in memory.items() if in_group(k, piece.key)]
        if piece.form == "count":
            out.append(str(sum(1 for _, v in kept if piece.value is None or v == piece.value)))
        elif piece.form == "which":
            out.append(spoken_list([name for name, v in kept if v == piece.value]))
        else:
            out.append(spoken_list([f"{name}: {v}" for name, v in kept]))
    return "".join(out)


def filled(call: Call, memory: Mapping[str, str]) -> Call:
    """The call as the robot performs it: every string argument's holes filled."""
    if not has_holes(call):
        return call
    args = tuple(fill(a, memory) if isinstance(a, str) else a for a in call.args)
    return Call.model_construct(name=call.name, args=args)


# -- what a key can hold -----------------------------------------------------------------
def result_values(call: Call, op: Operation | None) -> tuple[str, ...] | None:
    """The values `do call -> K` may keep: the action's result type, or None when it has no result."""
    if op is None or (not op.result_values and op.result_from is None):
        return None
    values = list(op.result_values)
    if op.result_from is not None:
        index = next((i for i, p in enumerate(op.params) if p.name == op.result_from), None)
        if index is not None and index < len(call.args) and isinstance(call.args[index], tuple):
            chosen = call.args[index]
            assert isinstance(chosen, tuple)
            values = [*chosen, *(v for v in values if v not in chosen)]
    return tuple(values)


# -- the judgment ------------------------------------------------------------------------
class _Where:
    def __init__(self, source_map: SourceMap | None) -> None:
        self.map = source_map

    def call(self, index: int, which: int) -> Position | None:
        return self.map.call(index, which) if self.map else None

    def argument(self, index: int, which: int, arg: int) -> Position | None:
        return self.map.argument(index, which, arg) if self.map else None

    def vertex(self, index: int) -> Position | None:
        return self.map.vertex(index) if self.map else None


def uses_memory(program: Program) -> bool:
    """Whether anything is kept or read: a program that does neither costs `remembered` one quick pass
    (a 100,000-vertex chain: a tenth of a second), so checking plain programs is as fast as before."""
    seen: set[int] = set()  # calls are shared between vertices (syntax.CallCache): look at each once
    for v in program.vertices:
        c = v.content
        if isinstance(c, Do):
            if c.keep is not None:
                return True
            found: tuple[Call, ...] = (c.action,)
        elif isinstance(c, DoUntil):
            found = (c.action, c.until)
        elif isinstance(c, If):
            found = (c.condition,)
        else:
            continue
        for call in found:
            if id(call) in seen:
                continue
            seen.add(id(call))
            if call.name == IS:
                return True
            for a in call.args:
                if isinstance(a, str) and "{" in a and _ATTEMPT.search(a) is not None:
                    return True
    return False


def kept_types(program: Program, signature: Signature | None) -> dict[str, tuple[str, ...]]:
    """Each key the program keeps, with the values it can hold (the first writer's, in source order)."""
    types: dict[str, tuple[str, ...]] = {}
    for v in program.vertices:
        c = v.content
        if isinstance(c, Do) and c.keep is not None:
            op = signature.action(c.action.name) if signature else None
            values = result_values(c.action, op)
            if values is not None:
                types.setdefault(c.keep, values)
    return types


def kept(program: Program) -> dict[int, frozenset[str]]:
    """For each reachable vertex, the keys kept on *every* path from the start to it (before it runs).

    A forward must-analysis: what is kept on entry is what every predecessor has kept on leaving,
    the start has kept nothing, and a vertex that keeps K adds K on leaving.  Worklist to a fixed
    point over bitsets (ints), so it is linear in practice.
    """
    index_of: dict[int, int] = {}
    for i, v in enumerate(program.vertices):
        index_of.setdefault(v.id, i)
    keys: dict[str, int] = {}
    writes: list[int] = [0] * len(program.vertices)
    for i, v in enumerate(program.vertices):
        c = v.content
        if isinstance(c, Do) and c.keep is not None:
            writes[i] = 1 << keys.setdefault(c.keep, len(keys))
    entry: list[int | None] = [None] * len(program.vertices)
    start = index_of.get(program.start.id)
    if start is None:
        return {}
    entry[start] = 0
    work = [start]
    while work:
        i = work.pop()
        here = entry[i]
        assert here is not None
        leaving = here | writes[i]
        for t in program.vertices[i].content.targets():
            j = index_of.get(t)
            if j is None:
                continue
            old = entry[j]
            new = leaving if old is None else (old & leaving)
            if j == start:
                new = 0
            if old is None or new != old:
                entry[j] = new
                work.append(j)
    names = sorted(keys, key=keys.__getitem__)
    out: dict[int, frozenset[str]] = {}
    for i, bits in enumerate(entry):
        if bits is not None and program.vertices[i].id not in out:
            out[program.vertices[i].id] = frozenset(n for k, n in enumerate(names) if bits >> k & 1)
    return out


def remembered(program: Program, signature: Signature | None = None,
               source_map: SourceMap | None = None) -> list[Diagnostic]:
    """Every key read is kept on every path before it, with a value it can hold; templates well formed.

    All problems at once, each where it is written.
    """
    if source_map is not None and "->" not in source_map.text and "Is" not in source_map.text and \
            "{" not in source_map.text:
        return []  # nothing in the text could keep or read: a scan of the text at C speed, not of the graph
    if not uses_memory(program):
        return []
    where = _Where(source_map)
    out: list[Diagnostic] = []
    types: dict[str, tuple[str, ...]] = {}
    first_writer: dict[str, int] = {}
    for index, v in enumerate(program.vertices):
        c = v.content
        if not (isinstance(c, Do) and c.keep is not None):
            continue
        op = signature.action(c.action.name) if signature else None
        values = result_values(c.action, op)
        if values is None:
            if op is not None:
                out.append(Diagnostic("error", "memory.no_result",
                                      f"{c.action.name} has no result to keep as {c.keep!r}", where.call(index, 0),
                                      v.id))
                continue
            values = ()  # no signature to say (or an action it does not know): kept, its values unknown
        if c.keep in types and values and types[c.keep] and set(types[c.keep]) != set(values):
            earlier = program.vertices[first_writer[c.keep]].id
            out.append(Diagnostic("error", "memory.type",
                                  f"{c.keep!r} is kept here as one of {spoken_list(list(values), 'or')}, but vertex "
                                  f"{earlier} keeps it as one of {spoken_list(list(types[c.keep]), 'or')}",
                                  where.call(index, 0), v.id))
            continue
        types.setdefault(c.keep, values)
        first_writer.setdefault(c.keep, index)
    before = kept(program)
    known = list(types)
    for index, v in enumerate(program.vertices):
        c = v.content
        available = before.get(v.id)
        for which, call in enumerate(calls(c)):
            if call.name == IS and not (which == 0 and isinstance(c, Do | DoUntil)):
                out += _is(call, index, which, v, available, types, known, where)
                continue
            for arg, value in enumerate(call.args):
                try:
                    pieces = template(value) if isinstance(value, str) else None
                except TemplateError as err:
                    out.append(Diagnostic("error", "memory.template", str(err), where.argument(index, which, arg),
                                          v.id))
                    continue
                if pieces is None:
                    continue
                for hole in (p for p in pieces if isinstance(p, Hole)):
                    out += _hole_problems(hole, index, which, arg, v, available, types, known, where)
    return out


def _unknown(key: str, known: list[str]) -> str:
    message = f"no step keeps {key!r}"
    suggestion = did_you_mean(key, known)
    return message + (f"; did you mean {suggestion!r}?" if suggestion else "")


def _is(call: Call, index: int, which: int, v: Vertex, available: frozenset[str] | None,
        types: dict[str, tuple[str, ...]], known: list[str], where: _Where) -> list[Diagnostic]:
    if len(call.args) != 2 or not all(isinstance(a, str) for a in call.args):
        return []  # well_typed says what is wrong with its arguments
    key, value = str(call.args[0]), str(call.args[1])
    if key not in types:
        return [Diagnostic("error", "memory.unknown", _unknown(key, known), where.argument(index, which, 0), v.id)]
    out = []
    if available is not None and key not in available:
        out.append(Diagnostic("error", "memory.undefined",
                              f"{key!r} is tested here but not kept on every path to vertex {v.id}",
                              where.argument(index, which, 0), v.id))
    if types[key] and value not in types[key]:
        out.append(Diagnostic("error", "memory.value",
                              f"{key!r} is one of {spoken_list(list(types[key]), 'or')}, never {value!r}",
                              where.argument(index, which, 1), v.id))
    return out


def _hole_problems(hole: Hole, index: int, which: int, arg: int, v: Vertex, available: frozenset[str] | None,
                   types: dict[str, tuple[str, ...]], known: list[str], where: _Where) -> list[Diagnostic]:
    position = where.argument(index, which, arg)
    if hole.form == "value":
        if hole.key not in types:
            return [Diagnostic("error", "memory.unknown", _unknown(hole.key, known), position, v.id)]
        if available is not None and hole.key not in available:
            return [Diagnostic("error", "memory.undefined",
                               f"{{{hole.key}}} is said here but {hole.key!r} is not kept on every path to vertex "
                               f"{v.id}", position, v.id)]
        return []
    members = [k for k in types if in_group(k, hole.key)]
    if not members:
        groups = sorted({k.split("/", 1)[0] for k in types if "/" in k})
        suggestion = did_you_mean(hole.key, groups)
        return [Diagnostic("error", "memory.unknown",
                           f"no step keeps anything in the group {hole.key!r}"
                           + (f"; did you mean {suggestion!r}?" if suggestion else ""), position, v.id)]
    values = {value for k in members for value in types[k]}
    if hole.value is not None and values and all(types[k] for k in members) and hole.value not in values:
        return [Diagnostic("error", "memory.value",
                           f"the group {hole.key!r} holds {spoken_list(sorted(values), 'or')}, never {hole.value!r}",
                           position, v.id)]
    return []
