"""Editing an instruction graph in place: the operations a teacher's turn performs on the task.

Meriçli et al. build the graph as the dialogue goes: a new instruction's vertices are
attached where the task is open, a correction replaces a vertex, a deletion joins a
vertex's predecessors to its successor.  `Graph` is that working form of a `Program`
(vertices by id, a start, fresh ids that never repeat), and every operation keeps it
*valid* in the statics' sense (`defined` and `connected`): the hypothesis tests hold
each one to that.  A graph is cheap to copy (the contents are frozen), so an undo stack
can keep whole states.

`Fragment` is a small graph with one *exit*: the edges that lead out of it (into the
vertex `exit`, which is not part of the fragment) are rewired to wherever it is put.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from .ast import Content, Do, DoUntil, End, GoTo, If, Program, Vertex


def successors(content: Content) -> tuple[int, ...]:
    return content.targets()


def retarget(content: Content, old: int, new: int) -> Content:
    """The same content with every edge to `old` going to `new`."""
    if isinstance(content, Do | DoUntil) and content.then == old:
        return content.model_copy(update={"then": new})
    if isinstance(content, If) and old in (content.then, content.orelse):
        return content.model_copy(update={"then": new if content.then == old else content.then,
                                          "orelse": new if content.orelse == old else content.orelse})
    if isinstance(content, GoTo) and content.target == old:
        return content.model_copy(update={"target": new})
    return content


@dataclass
class Fragment:
    """Vertices with an entry and one way out: every edge to `exit` leaves the fragment."""

    vertices: dict[int, Content]
    entry: int
    exit: int

    @classmethod
    def of(cls, program: Program, exit: int | None) -> Fragment:
        """A program read as a fragment: its vertex `exit` (an `end`) becomes the way out.

        Without an exit (a program whose every path ends or loops), the fragment leaves
        nowhere: `exit` is then a fresh id no edge points at.
        """
        vertices = {v.id: v.content for v in program.vertices if v.id != exit}
        way_out = exit if exit is not None else max(v.id for v in program.vertices) + 1
        return cls(vertices, program.start.id, way_out)

    @classmethod
    def single(cls, content: Content, exit: int) -> Fragment:
        return cls({0: content}, 0, exit)


class Vertices(dict[int, Content]):
    """The vertices by id, counting their changes: whoever reads the graph (a read-back, say) can
    keep what it read until the graph changes.  Each instance has a serial of its own, so a copy
    (an undo snapshot) is never mistaken for the graph it was copied from."""

    _serials = itertools.count()

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        self.serial = next(self._serials)
        self.version = 0

    def __setitem__(self, key: int, value: Content) -> None:
        self.version += 1
        super().__setitem__(key, value)

    def __delitem__(self, key: int) -> None:
        self.version += 1
        super().__delitem__(key)

    def pop(self, key: int, *default: Any) -> Any:
        self.version += 1
        return super().pop(key, *default)

    @property
    def stamp(self) -> tuple[int, int]:
        return self.serial, self.version


@dataclass
class Graph:
    """A program being edited: vertices by id, the start, and the next fresh id."""

    vertices: Vertices = field(default_factory=Vertices)
    start: int = 1
    fresh: int = 1

    def __post_init__(self) -> None:
        if not isinstance(self.vertices, Vertices):
            self.vertices = Vertices(self.vertices)

    @classmethod
    def empty(cls) -> Graph:
        """A task with no steps yet: one `end`."""
        return cls(Vertices({1: End()}), 1, 2)

    @classmethod
    def of(cls, program: Program) -> Graph:
        vertices = Vertices({v.id: v.content for v in program.vertices})
        return cls(vertices, program.start.id, max(vertices) + 1)

    def copy(self) -> Graph:
        return Graph(Vertices(self.vertices), self.start, self.fresh)

    @property
    def stamp(self) -> tuple[int, int, int]:
        """Changes whenever the graph does (its vertices, or where it starts)."""
        return (*self.vertices.stamp, self.start)

    def program(self) -> Program:
        """The graph as a program (start first, the rest in id order), without revalidating the contents."""
        order = [self.start, *sorted(k for k in self.vertices if k != self.start)]
        return Program.model_construct(vertices=tuple(Vertex.model_construct(id=k, content=self.vertices[k])
                                                      for k in order))

    # -- reading ------------------------------------------------------------------------
    def predecessors(self, target: int) -> list[int]:
        return [k for k, c in self.vertices.items() if target in c.targets()]

    def reachable(self, entry: int | None = None, avoid: int | None = None) -> set[int]:
        """The vertices reachable from `entry` (the start), not passing through `avoid`."""
        seen: set[int] = set()
        todo = [self.start if entry is None else entry]
        while todo:
            k = todo.pop()
            if k in seen or k == avoid or k not in self.vertices:
                continue
            seen.add(k)
            todo.extend(self.vertices[k].targets())
        return seen

    def distances(self, entry: int) -> dict[int, int]:
        """Breadth-first distance of each vertex from `entry`."""
        dist = {entry: 0}
        todo = deque([entry])
        while todo:
            k = todo.popleft()
            for n in self.vertices[k].targets() if k in self.vertices else ():
                if n not in dist:
                    dist[n] = dist[k] + 1
                    todo.append(n)
        return dist

    def join(self, branch: int) -> int | None:
        """Where an `if`'s two branches meet again (the nearest vertex both reach), or None.

        A tie goes to the vertex the then-branch reaches first (breadth-first, then-edges before
        else-edges), never to the smaller id: the graph's shape decides, so a program renumbered
        (the chat's read-back order, a saved task opened again) is read back the same way."""
        content = self.vertices[branch]
        assert isinstance(content, If)
        a, b = self.distances(content.then), self.distances(content.orelse)
        common = [k for k in a if k in b and k != branch]  # in the then-branch's breadth-first order
        if not common:
            return None
        return min(common, key=lambda k: (max(a[k], b[k]), a[k] + b[k]))

    def loops_back(self, vertex: int) -> bool:
        """Whether `vertex` can be reached again from one of its successors (it heads a loop)."""
        return any(vertex in self.reachable(n) for n in self.vertices[vertex].targets())

    # -- editing ------------------------------------------------------------------------
    def _redirect(self, old: int, new: int, only: Iterable[int] | None = None) -> None:
        for k in list(self.vertices) if only is None else list(only):
            self.vertices[k] = retarget(self.vertices[k], old, new)
        if self.start == old and only is None:
            self.start = new

    def add(self, fragment: Fragment, exit_to: int) -> dict[int, int]:
        """The fragment's vertices under fresh ids, its exit going to `exit_to`; returns old id → new id."""
        ids = {}
        for k in fragment.vertices:
            ids[k] = self.fresh
            self.fresh += 1
        ids_with_exit = {**ids, fragment.exit: exit_to}
        for k, c in fragment.vertices.items():
            self.vertices[ids[k]] = _relabel(c, ids_with_exit)
        return ids

    def insert_before(self, vertex: int, fragment: Fragment) -> dict[int, int]:
        """Every edge into `vertex` (except a loop's way back to it) now enters the fragment first."""
        entering = [k for k in self.predecessors(vertex) if not self._back_edge(k, vertex)]
        was_start = self.start == vertex
        ids = self.add(fragment, vertex)
        entry = ids.get(fragment.entry, vertex)
        self._redirect(vertex, entry, only=[k for k in entering if k not in ids.values()])
        if was_start:
            self.start = entry
        return ids

    def splice_at_end(self, end: int, fragment: Fragment) -> dict[int, int]:
        """The fragment put where the task is open (its `end` vertex), which it then leads to."""
        return self.insert_before(end, fragment)

    def insert_after(self, vertex: int, fragment: Fragment) -> dict[int, int]:
        """Between a one-successor vertex and the vertex after it."""
        content = self.vertices[vertex]
        assert isinstance(content, Do | DoUntil), "insert after a vertex with one successor"
        after = content.then
        ids = self.add(fragment, after)
        self.vertices[vertex] = content.model_copy(update={"then": ids.get(fragment.entry, after)})
        return ids

    def set_edge(self, vertex: int, edge: str, fragment: Fragment) -> dict[int, int]:
        """An `if`'s then- or else-edge leads through the fragment, then where it led before."""
        content = self.vertices[vertex]
        assert isinstance(content, If)
        old = content.then if edge == "then" else content.orelse
        ids = self.add(fragment, old)
        self.vertices[vertex] = content.model_copy(update={edge: ids.get(fragment.entry, old)})
        return ids

    def replace(self, vertex: int, fragment: Fragment) -> dict[int, int]:
        """A one-successor vertex replaced by the fragment, which leads where it led."""
        content = self.vertices[vertex]
        after = content.then if isinstance(content, Do | DoUntil) else None
        if after is None:
            raise ValueError("only a step with one successor can be replaced by a fragment")
        ids = self.add(fragment, after)
        entry = ids.get(fragment.entry, after)
        self._redirect(vertex, entry)
        del self.vertices[vertex]  # what it led to is still led to, by the fragment: nothing is orphaned
        return ids

    def block(self, vertex: int) -> tuple[set[int], int | None]:
        """An `if` with the vertices of its branches (up to where they rejoin, or the loop's way out)."""
        content = self.vertices[vertex]
        assert isinstance(content, If)
        if self.loops_back(vertex):
            # the body is the branch that comes back and that only this loop's head leads into; inside an
            # outer loop the way out comes back too (round the outer loop), but the outer head leads into it
            def body_of(branch: int) -> bool:
                return vertex in self.reachable(branch) and self._back_edge(branch, vertex)

            then_body, else_body = body_of(content.then), body_of(content.orelse)
            if then_body == else_body:  # both come back: the way out is the one that can still get to an end
                def ends(branch: int) -> bool:
                    return any(isinstance(self.vertices[k], End) for k in self.reachable(branch, avoid=vertex))

                then_body = ends(content.orelse) and not ends(content.then) if ends(content.then) != \
                    ends(content.orelse) else vertex in self.reachable(content.then)
            body, leave = (content.then, content.orelse) if then_body else (content.orelse, content.then)
            # what the way out reaches without passing this loop's head again: inside an outer loop, the way
            # out leads back round to this loop, and its body is still its own
            inside = self.reachable(body, avoid=vertex) - self.reachable(leave, avoid=vertex)
            return inside | {vertex}, leave
        join = self.join(vertex)
        inside = (self.reachable(content.then, avoid=join) | self.reachable(content.orelse, avoid=join))
        if join is not None:
            inside -= self.reachable(join, avoid=vertex)
        return inside | {vertex}, join

    def delete(self, vertex: int, end: int) -> set[int]:
        """A step removed: its predecessors go on to what came after it. Returns the vertices removed.

        An `if` goes with its branches; an `end` in a branch (a "stop there") gives way to the
        task's `end`.
        """
        content = self.vertices[vertex]
        if isinstance(content, Do | DoUntil):
            gone, after = {vertex}, content.then
        elif isinstance(content, GoTo):
            gone, after = {vertex}, end
        elif isinstance(content, If):
            gone, join = self.block(vertex)
            after = join if join is not None else end
        else:
            gone, after = {vertex}, end
        if after in gone:
            after = end
        for k in list(self.vertices):
            if k not in gone:
                c = self.vertices[k]
                for g in gone & set(c.targets()):
                    c = retarget(c, g, after)
                self.vertices[k] = c
        if self.start in gone:
            self.start = after
        for k in gone:
            self.vertices.pop(k, None)
        return gone | self.collect(keep=end)

    def collect(self, keep: int | None = None) -> set[int]:
        """Drop what the start no longer reaches (but `keep`, the task's open end)."""
        alive = self.reachable()
        dead = {k for k in self.vertices if k not in alive and k != keep}
        for k in dead:
            del self.vertices[k]
        return dead

    def _back_edge(self, source: int, target: int) -> bool:
        """An edge that returns to a loop's head: `target` dominates `source` (every way from the start to
        `source` passes through `target`), so the edge closes a loop rather than entering one.  An `end`
        heads no loop, which keeps appending at the task's end from reading the whole graph."""
        if isinstance(self.vertices.get(target), End):
            return False
        return source == target or source not in self.reachable(self.start, avoid=target)


def _relabel(content: Content, ids: dict[int, int]) -> Content:
    if isinstance(content, Do | DoUntil):
        return content.model_copy(update={"then": ids.get(content.then, content.then)})
    if isinstance(content, If):
        return content.model_copy(update={"then": ids.get(content.then, content.then),
                                          "orelse": ids.get(content.orelse, content.orelse)})
    if isinstance(content, GoTo):
        return content.model_copy(update={"target": ids.get(content.target, content.target)})
    return content
