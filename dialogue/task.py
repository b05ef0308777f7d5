"""The task being taught: the instruction graph itself, with where each vertex came from and what is still open.

This is the dialogue's state (Meriçli et al.: the graph is the state).  A turn's words are
translated on their own and the fragment is spliced in where the task is open (`end`);
an answer or a correction re-reads only the words of the step it belongs to and replaces
that step.  Nothing re-reads the whole task, so a turn costs the same at step 5 and at
step 500 (one exception, bounded to tasks of 60 steps: an errand turn that reads only with the
turns before it is read again with them, `Session._read_with_earlier`).  A `Task` is copied
whole onto the undo stack (its contents are frozen, so a copy is a few dictionaries).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from graphbuilder.assemble import PRIORITY
from graphbuilder.translate import Translation
from interpreter.ast import Call, Content, Do, DoUntil, End, If, Program
from interpreter.edit import Fragment, Graph
from interpreter.outline import Outline, TooDeep, outline
from interpreter.printer import print_program, relabel, renumbering_from


@dataclass(frozen=True)
class Open:
    """A question the task still has, at one of its vertices."""

    vertex: int
    kind: str  # the builder's hole kinds: missing_parameter, missing_else, unknown_landmark, unknown_verb, bad_step
    question: str
    expects: str
    parameter: str | None = None
    edge: str | None = None  # missing_else: the edge of the if that is its "otherwise" ("then" or "orelse")
    choices: tuple[str, ...] = ()


@dataclass
class Taught:
    """What one instruction turn added: its words (for a correction to re-read) and its vertices."""

    words: str
    vertices: list[int]
    entry: int


@dataclass
class Task:
    graph: Graph = field(default_factory=Graph.empty)
    end: int = 1  # the task's open end: new steps go here
    holes: list[Open] = field(default_factory=list)
    origin: dict[int, str] = field(default_factory=dict)  # vertex → the words of the clause it came from
    turn_of: dict[int, int] = field(default_factory=dict)  # vertex → the turn that made it
    finished: bool = False
    last: Taught | None = None
    confirmed: set[str] = field(default_factory=set)  # checker questions the teacher has said yes to
    _outline: tuple[tuple[int, ...], Outline] | None = field(default=None, repr=False, compare=False)
    hint: tuple[tuple[int, ...], dict[int, int]] | None = field(default=None, repr=False, compare=False)
    _open: tuple[tuple[int, ...], bool] | None = field(default=None, repr=False, compare=False)
    _ends_last: tuple[tuple[int, ...], bool] | None = field(default=None, repr=False, compare=False)

    def copy(self) -> Task:
        new = Task(self.graph.copy(), self.end, list(self.holes), dict(self.origin), dict(self.turn_of),
                   self.finished, self.last, set(self.confirmed))
        # what was read of this graph holds for its copy (same vertices): re-keyed to the copy's stamp
        old, key = (*self.graph.stamp, self.end), (*new.graph.stamp, self.end)
        if self._outline is not None and self._outline[0] == old:
            new._outline = (key, self._outline[1])
        if self._open is not None and self._open[0] == old:
            new._open = (key, self._open[1])
        if self._ends_last is not None and self._ends_last[0] == old:
            new._ends_last = (key, self._ends_last[1])
        if self.hint is not None and self.hint[0] == self.graph.stamp:
            new.hint = (new.graph.stamp, self.hint[1])
        return new

    # -- reading ------------------------------------------------------------------------
    @property
    def size(self) -> int:
        """How many steps: every vertex but the open end (the graph keeps nothing unreachable)."""
        return len(self.graph.vertices) - (1 if self.end in self.graph.vertices else 0)

    @property
    def empty(self) -> bool:
        return self.size == 0

    def open_at(self, vertex: int) -> list[Open]:
        return [h for h in self.holes if h.vertex == vertex]

    def first_hole(self) -> Open | None:
        return min(self.holes, key=lambda h: (PRIORITY.get(h.kind, 9), h.vertex), default=None)

    def missing(self, vertex: int) -> str | None:
        """What the step at `vertex` still lacks, for its description ("how far?")."""
        for h in self.open_at(vertex):
            if h.kind == "missing_parameter":
                return h.parameter
            if h.kind == "bad_step":
                return "step"
            if h.kind == "unknown_landmark":
                return "landmark"
        return None

    def else_open(self, vertex: int) -> bool:
        return any(h.kind == "missing_else" for h in self.open_at(vertex))

    def ends_last(self) -> bool:
        """Whether the read-back ends where the task is open, so steps added there are read (and numbered) last.

        Not so when a branch never rejoins ("otherwise go back to step 1") and the open end is reached
        inside the other branch.  Known from the read-back when it is current, or carried over from the
        last append (an append keeps it so when its own steps end at the end)."""
        key = (*self.graph.stamp, self.end)
        if self._ends_last is not None and self._ends_last[0] == key:
            return self._ends_last[1]
        value = self.outline().ends_last
        self._ends_last = (key, value)
        return value

    def carry_ends_last(self, value: bool) -> None:
        self._ends_last = ((*self.graph.stamp, self.end), value)

    def outline_is_current(self) -> bool:
        return self._outline is not None and self._outline[0] == (*self.graph.stamp, self.end)

    def outline(self) -> Outline:
        """The read-back's structure and numbers, read again only when the graph has changed."""
        key = (*self.graph.stamp, self.end)
        if self._outline is None or self._outline[0] != key:
            self._outline = (key, outline(self.graph, self.end))
        return self._outline[1]

    def open_end_reachable(self) -> bool:
        """Whether the task can still go on at its end: something leads there (every other vertex is
        reachable, which each edit keeps so, so a single edge into the end is enough)."""
        if self.graph.start == self.end:
            return True
        key = (*self.graph.stamp, self.end)
        if self._open is None or self._open[0] != key:
            self._open = (key, any(self.end in c.targets() for k, c in self.graph.vertices.items() if k != self.end))
        return self._open[1]

    def program(self) -> Program:
        """The graph as a program; the open end goes when nothing leads there (the task loops or stops first)."""
        if self.end in self.graph.vertices and not self.open_end_reachable() and len(self.graph.vertices) > 1:
            graph = self.graph.copy()
            del graph.vertices[self.end]
            return graph.program()
        return self.graph.program()

    def canonical(self) -> tuple[Program, dict[int, int]]:
        """The task as it is run, saved, recorded and shown, and the map from graph vertex to its id there.

        The ids are the read-back's step numbers (`outline`: reading order, a branch's steps before the
        steps after the if), and the task's end, which is no step, comes after the last step.  So the
        run's "step 5", the saved file's `V(5, …)`, the recording's node 5 and the read-back's "5." are
        one step, with nothing to translate between them."""
        program = self.program()
        try:
            numbers = self.outline().numbers
        except TooDeep:  # no read-back to agree with (the chat refuses such a task): depth-first order
            numbers = {}
        mapping = renumbering_from(program, numbers)
        return relabel(program, mapping), mapping

    def program_text(self) -> str:
        return print_program(self.canonical()[0])

    # -- changing ---------------------------------------------------------------------------
    def forget(self, vertices: set[int]) -> None:
        """What the task knows about vertices that are gone."""
        self.holes = [h for h in self.holes if h.vertex not in vertices]
        for k in vertices:
            self.origin.pop(k, None)
            self.turn_of.pop(k, None)
        if self.last is not None and any(k in vertices for k in self.last.vertices):
            self.last = None

    def adopt(self, translation: Translation, ids: dict[int, int], turn: int, words: str,
              graph_before: Graph | None = None) -> None:
        """The origin and the open questions of a fragment just added under `ids` (fragment id → task id)."""
        for old, new in ids.items():
            self.origin[new] = translation.sources.get(old, words)
            self.turn_of[new] = turn
        for h in translation.holes:
            if h.kind == "next_step" or h.vertex not in ids:
                continue
            edge = None
            if h.kind == "missing_else":
                edge = otherwise_edge(self.graph, ids[h.vertex])
            self.holes.append(Open(ids[h.vertex], h.kind, h.question, h.expects, h.parameter, edge, h.choices))


def otherwise_edge(graph: Graph, vertex: int) -> str:
    """The edge of an if that the teacher has not filled: the one that goes straight on to where the branches meet."""
    content = graph.vertices[vertex]
    assert isinstance(content, If)
    if content.then == content.orelse:
        return "orelse"
    # the filled branch reaches the other edge's target (the join); the unfilled one is that target
    return "orelse" if content.orelse in graph.reachable(content.then) else "then"


def fragment_of(translation: Translation) -> tuple[Fragment, Program] | None:
    """A turn's translation as a fragment: its `next step` end is the way out, into the task."""
    program = translation.partial
    if program is None:
        return None
    exit_vertex = next((h.vertex for h in translation.holes if h.kind == "next_step"), None)
    return Fragment.of(program, exit_vertex), program


def inline_fragment(program: Program) -> Fragment:
    """A saved task as a fragment of another: each of its `end`s goes on with the task it is used in."""
    ends = {v.id for v in program.vertices if isinstance(v.content, End)}
    way_out = max(v.id for v in program.vertices) + 1
    vertices: dict[int, Content] = {}
    for v in program.vertices:
        if v.id in ends:
            continue
        c = v.content
        for e in ends:
            from interpreter.edit import retarget

            c = retarget(c, e, way_out)
        vertices[v.id] = c
    start = program.start.id if program.start.id not in ends else way_out
    return Fragment(vertices, start, way_out)



def with_argument(content: Content, old: str, new: str) -> Content:
    """The content with a string argument `old` (say, an unknown landmark) made `new`."""
    def swap(call: Call) -> Call:
        args = tuple(new if isinstance(a, str) and a.lower() == old.lower() else a for a in call.args)
        return call.model_copy(update={"args": args})

    if isinstance(content, Do):
        return content.model_copy(update={"action": swap(content.action)})
    if isinstance(content, DoUntil):
        return content.model_copy(update={"action": swap(content.action), "until": swap(content.until)})
    if isinstance(content, If):
        return content.model_copy(update={"condition": swap(content.condition)})
    return content

