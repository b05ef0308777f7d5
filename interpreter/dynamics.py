"""The dynamics: the paper's abstract machine (Benson & Aldrich, appendix C).

A configuration is (n, vs, I, O): the current vertex, the program's vertices,
the boolean inputs still to be read by conditions, and the actions done so
far, most recent first.  The judgments:

    terminated(n, vs, I, O)   vs(n) = end
    waiting(n, vs, [], O)     vs(n) = do a until cnd then n'  or  if cnd then n' else n''
    steps                     (n, vs, I, O) -> (n', vs, I', O')   by one of the rules below

    do            vs(n) = do a then n'                 (n, I, O)        -> (n', I, a::O)
    until-true    vs(n) = do a until cnd then n'       (n, true::I, O)  -> (n', I, a::O)
    until-false   vs(n) = do a until cnd then n'       (n, false::I, O) -> (n, I, a::O)
    if-true       vs(n) = if cnd then n' else n''      (n, true::I, O)  -> (n', I, O)
    if-false      vs(n) = if cnd then n' else n''      (n, false::I, O) -> (n'', I, O)
    goto          vs(n) = goto n'                      (n, I, O)        -> (n', I, O)

`vs` never changes, so it is held once by a `Machine` (indexed by id for
constant-time lookup) rather than copied into every configuration.  `I` is a
shared tuple plus a cursor and `O` a cons list, so a step costs O(1) whatever
the length of the run: about half a million steps a second on a slow
core (docs/benchmarks.md).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import NamedTuple

from .ast import Call, Do, DoUntil, End, GoTo, If, Program

# O as a cons list: None is [], (a, rest) is a :: rest.
Outputs = tuple[Call, "Outputs"] | None


class Config(NamedTuple):
    """(n, vs, I, O) less vs: vertex n, inputs I = inputs[cursor:], outputs O."""

    vertex: int
    inputs: tuple[bool, ...] = ()
    cursor: int = 0
    outputs: Outputs = None

    @property
    def remaining(self) -> tuple[bool, ...]:
        return self.inputs[self.cursor:]

    def done(self, limit: int | None = None) -> list[Call]:
        """O as a list, most recent action first, as the paper keeps it (the first `limit` only)."""
        out: list[Call] = []
        node = self.outputs
        while node is not None and (limit is None or len(out) < limit):
            out.append(node[0])
            node = node[1]
        return out


class Step(NamedTuple):
    rule: str
    config: Config


_new_config = tuple.__new__  # Config(...) through its generated __new__ costs 3x as much per step


class Machine:
    """The abstract machine for one program: its vertices, and the three judgments.

    Each vertex's content is compiled once into a plain tuple (kind, action,
    then, else) so that a step reads no pydantic attributes.
    """

    def __init__(self, program: Program) -> None:
        self.program = program
        self.contents: dict[int, Do | DoUntil | If | GoTo | End] = {}
        for v in program.vertices:
            self.contents.setdefault(v.id, v.content)
        self._table: dict[int, tuple[str, Call | None, int, int]] = {
            n: _compile(c) for n, c in self.contents.items()}

    def initial(self, inputs: Sequence[bool] = ()) -> Config:
        return Config(self.program.start.id, tuple(inputs), 0, None)

    def valid(self, config: Config) -> bool:
        """A configuration is valid when its vertex is one of the program's (the paper's ok(n, vs))."""
        return config.vertex in self.contents and 0 <= config.cursor <= len(config.inputs)

    def terminated(self, config: Config) -> bool:
        return self._table[config.vertex][0] == "end"

    def waiting(self, config: Config) -> bool:
        kind = self._table[config.vertex][0]
        return (kind == "do_until" or kind == "if") and config.cursor >= len(config.inputs)

    def steps(self, config: Config) -> Step | None:
        """The one step the rules allow from `config`, or None if terminated or waiting."""
        n, inputs, cursor, outputs = config
        kind, action, then, orelse = self._table[n]
        if kind == "do":
            return _new_config(Step, ("do", _new_config(Config, (then, inputs, cursor, (action, outputs)))))
        if kind == "goto":
            return _new_config(Step, ("goto", _new_config(Config, (then, inputs, cursor, outputs))))
        if kind == "end" or cursor >= len(inputs):
            return None
        if kind == "do_until":
            if inputs[cursor]:
                return _new_config(Step, ("until-true", _new_config(Config, (then, inputs, cursor + 1,
                                                                            (action, outputs)))))
            return _new_config(Step, ("until-false", _new_config(Config, (n, inputs, cursor + 1,
                                                                         (action, outputs)))))
        if inputs[cursor]:
            return _new_config(Step, ("if-true", _new_config(Config, (then, inputs, cursor + 1, outputs))))
        return _new_config(Step, ("if-false", _new_config(Config, (orelse, inputs, cursor + 1, outputs))))

    def run(self, config: Config, max_steps: int | None = None) -> Iterator[Step]:
        """Every step from `config` until terminated, waiting, or `max_steps`."""
        count = 0
        steps = self.steps
        while max_steps is None or count < max_steps:
            step = steps(config)
            if step is None:
                return
            yield step
            config = step[1]
            count += 1

    def final(self, config: Config, max_steps: int | None = None) -> tuple[Config, int]:
        """Where `run` stops, and how many steps it took.

        The same rules as `steps`, unrolled into one loop over local variables:
        this is the machine's hot path (a few million steps a second), and
        `tests/test_dynamics_properties.py` holds it equal to iterating `steps`.
        """
        n, inputs, cursor, outputs = config
        table = self._table
        available = len(inputs)
        count = 0
        limit = -1 if max_steps is None else max_steps
        while count != limit:
            kind, action, then, orelse = table[n]
            if kind == "do":
                outputs = (action, outputs)  # type: ignore[assignment]
                n = then
            elif kind == "goto":
                n = then
            elif kind == "end" or cursor >= available:
                break
            elif kind == "do_until":
                outputs = (action, outputs)  # type: ignore[assignment]
                if inputs[cursor]:
                    n = then
                cursor += 1
            else:
                n = then if inputs[cursor] else orelse
                cursor += 1
            count += 1
        return Config(n, inputs, cursor, outputs), count


def _compile(c: Do | DoUntil | If | GoTo | End) -> tuple[str, Call | None, int, int]:
    if isinstance(c, Do | DoUntil):
        return (c.kind, c.action, c.then, -1)
    if isinstance(c, If):
        return ("if", None, c.then, c.orelse)
    if isinstance(c, GoTo):
        return ("goto", None, c.target, -1)
    return ("end", None, -1, -1)
