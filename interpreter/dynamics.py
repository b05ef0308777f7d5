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

Beyond the paper, memory (docs/SEMANTICS.md, "Memory"): the configuration is (n, vs, I, O, M), where
M maps keys to values, and I holds the results actions keep as well as booleans:

    keep          vs(n) = do a -> K then n'            (n, v::I, O, M)  -> (n', I, a(M)::O, M[K := v])
    is-true       vs(n) = if Is(K, v) then n' else n''  M(K) = v         (n, I, O, M) -> (n', I, O, M)
    is-false      vs(n) = if Is(K, v) then n' else n''  M(K) ≠ v         (n, I, O, M) -> (n'', I, O, M)

An `Is` condition is read from M, never from I (also in a DoUntil: until-is-true, until-is-false), and
a(M) is the action with the holes of its strings filled from M.  A keep vertex with no input left is
waiting, like a condition; `remembered` guarantees M(K) is there when Is(K, v) is tested.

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
from .memory import IS, filled, has_holes

# O as a cons list: None is [], (a, rest) is a :: rest.
Outputs = tuple[Call, "Outputs"] | None
# M as a cons list of (key, value), newest first: the first pair with a key is its value.
Memory = tuple[tuple[str, str], "Memory"] | None
Input = bool | str
"""A condition's reading, or the result an action keeps (a bool kept is "yes" or "no")."""


def recall(memory: Memory, key: str) -> str | None:
    node = memory
    while node is not None:
        if node[0][0] == key:
            return node[0][1]
        node = node[1]
    return None


def as_dict(memory: Memory) -> dict[str, str]:
    """M as a dict: each key with its latest value, in the order the keys were first kept."""
    pairs: list[tuple[str, str]] = []
    node = memory
    while node is not None:
        pairs.append(node[0])
        node = node[1]
    latest: dict[str, str] = {}
    for key, value in pairs:  # newest first
        latest.setdefault(key, value)
    return {key: latest[key] for key, _ in reversed(pairs)}


def _kept(value: Input) -> str:
    return ("yes" if value else "no") if isinstance(value, bool) else value


class Config(NamedTuple):
    """(n, vs, I, O, M) less vs: vertex n, inputs I = inputs[cursor:], outputs O, memory M."""

    vertex: int
    inputs: tuple[Input, ...] = ()
    cursor: int = 0
    outputs: Outputs = None
    memory: Memory = None

    @property
    def remaining(self) -> tuple[Input, ...]:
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
        self._keys: dict[int, str] = {n: c.keep for n, c in self.contents.items()
                                      if isinstance(c, Do) and c.keep is not None}
        self._tests: dict[int, tuple[str, str]] = {}  # vertex -> (K, v) of its Is condition
        for n, c in self.contents.items():
            test = c.condition if isinstance(c, If) else c.until if isinstance(c, DoUntil) else None
            if test is not None and _is_test(test):
                self._tests[n] = (str(test.args[0]), str(test.args[1]))

    def initial(self, inputs: Sequence[Input] = ()) -> Config:
        return Config(self.program.start.id, tuple(inputs), 0, None, None)

    def valid(self, config: Config) -> bool:
        """A configuration is valid when its vertex is one of the program's (the paper's ok(n, vs))."""
        return config.vertex in self.contents and 0 <= config.cursor <= len(config.inputs)

    def terminated(self, config: Config) -> bool:
        return self._table[config.vertex][0] == "end"

    def waiting(self, config: Config) -> bool:
        kind = self._table[config.vertex][0]
        return kind in ("do_until", "do_until_filled", "if", "keep") and config.cursor >= len(config.inputs)

    def steps(self, config: Config) -> Step | None:
        """The one step the rules allow from `config`, or None if terminated, waiting or stuck."""
        n, inputs, cursor, outputs, memory = config
        kind, action, then, orelse = self._table[n]
        if kind == "do":
            return _new_config(Step, ("do", _new_config(Config, (then, inputs, cursor, (action, outputs), memory))))
        if kind == "goto":
            return _new_config(Step, ("goto", _new_config(Config, (then, inputs, cursor, outputs, memory))))
        if kind == "end":
            return None
        if kind in ("if_is", "until_is", "do_filled"):
            return self._memory_step(config)
        if cursor >= len(inputs):
            return None
        if kind == "keep":
            assert action is not None
            kept = ((self._keys[n], _kept(inputs[cursor])), memory)
            return _new_config(Step, ("keep", _new_config(Config, (then, inputs, cursor + 1,
                                                                   (filled(action, as_dict(memory)), outputs),
                                                                   kept))))
        if kind in ("do_until", "do_until_filled"):
            assert action is not None
            done = (filled(action, as_dict(memory)), outputs) if has_holes(action) else (action, outputs)
            if inputs[cursor]:
                return _new_config(Step, ("until-true", _new_config(Config, (then, inputs, cursor + 1, done,
                                                                            memory))))
            return _new_config(Step, ("until-false", _new_config(Config, (n, inputs, cursor + 1, done, memory))))
        if inputs[cursor]:
            return _new_config(Step, ("if-true", _new_config(Config, (then, inputs, cursor + 1, outputs, memory))))
        return _new_config(Step, ("if-false", _new_config(Config, (orelse, inputs, cursor + 1, outputs, memory))))

    def _memory_step(self, config: Config) -> Step | None:
        """The rules that read M: is-true/is-false, their DoUntil forms, and a do whose action has holes."""
        n, inputs, cursor, outputs, memory = config
        kind, action, then, orelse = self._table[n]
        if kind == "do_filled":
            assert action is not None
            return Step("do", Config(then, inputs, cursor, (filled(action, as_dict(memory)), outputs), memory))
        key, value = self._tests[n]
        held = recall(memory, key)
        if held is None:
            return None  # stuck: `remembered` rules this out for a checked program
        if kind == "if_is":
            return Step("is-true", Config(then, inputs, cursor, outputs, memory)) if held == value else \
                Step("is-false", Config(orelse, inputs, cursor, outputs, memory))
        assert action is not None
        done = (filled(action, as_dict(memory)), outputs)
        return Step("until-is-true", Config(then, inputs, cursor, done, memory)) if held == value else \
            Step("until-is-false", Config(n, inputs, cursor, done, memory))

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
        n, inputs, cursor, outputs, memory = config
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
            elif kind == "end":
                break
            elif kind in ("keep", "if_is", "until_is", "do_filled", "do_until_filled"):  # memory: by the rule
                step = self.steps(Config(n, inputs, cursor, outputs, memory))
                if step is None:
                    break
                n, inputs, cursor, outputs, memory = step.config
            elif cursor >= available:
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
        return Config(n, inputs, cursor, outputs, memory), count


def _is_test(call: Call) -> bool:
    """`Is(K, v)`: read from memory.  An `Is` of the wrong shape is the checker's to report; the machine
    treats it as any condition, read from the inputs."""
    return call.name == IS and len(call.args) == 2 and all(isinstance(a, str) for a in call.args)


def _compile(c: Do | DoUntil | If | GoTo | End) -> tuple[str, Call | None, int, int]:
    if isinstance(c, Do):
        kind = "keep" if c.keep is not None else "do_filled" if has_holes(c.action) else "do"
        return (kind, c.action, c.then, -1)
    if isinstance(c, DoUntil):
        if _is_test(c.until):
            return ("until_is", c.action, c.then, -1)
        return ("do_until_filled" if has_holes(c.action) else "do_until", c.action, c.then, -1)
    if isinstance(c, If):
        return ("if_is" if _is_test(c.condition) else "if", None, c.then, c.orelse)
    if isinstance(c, GoTo):
        return ("goto", None, c.target, -1)
    return ("end", None, -1, -1)
