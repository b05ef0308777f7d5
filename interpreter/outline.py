"""A graph read back as structured steps: sequences, ifs with their branches, loops, jumps.

People read a task in order ("1. go to the kitchen; 2. if you see the barista: say hello,
otherwise …; 3. go to the hallway"), not vertex by vertex in id order.  `outline` recovers
that order from the graph: an `if` is followed by its then-branch, its else-branch, and
then the vertex where they rejoin; an `if` whose branch leads back to it is a loop; an
edge back to a step already read is a jump ("go back to step 1").  The steps are numbered
in that reading order, which is the numbering a teacher refers to ("delete step 3"), and, with
`printer.renumbering_from`, the ids of the program the chat runs, saves and records: one numbering.
The reading follows the graph's shape (where two branches meet is found by the then-branch's order,
not by ids), so a program so renumbered reads back with the same numbers.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .ast import Content, Do, DoUntil, End, GoTo, If
from .edit import Graph

MAX_NESTING = 200
"""How deep a reading may nest (an if inside an if inside …, a loop in a loop).  Reading, numbering and
saying the steps recurse once per level; past this a task is refused with `TooDeep`, never a
RecursionError, and no person reads back steps indented six hundred spaces."""


class TooDeep(ValueError):
    """The graph's steps nest more than `MAX_NESTING` deep."""

    def __init__(self) -> None:
        super().__init__(f"its steps nest more than {MAX_NESTING} deep (an if inside an if inside …), "
                         "more than I can read back")


@dataclass
class Item:
    """One step as read: a vertex, with its branches (an if) or its body (a loop)."""

    kind: str  # "action", "if", "loop", "jump", "stop"
    vertex: int
    number: int = 0
    content: Content | None = None
    then: list[Item] = field(default_factory=list)
    orelse: list[Item] = field(default_factory=list)
    body_holds: bool = True  # a loop: repeats while the condition holds (True) or while it does not
    target: int | None = None  # a jump: the vertex it goes back to


@dataclass
class Outline:
    items: list[Item]
    numbers: dict[int, int]  # vertex → step number
    ends_last: bool = False  # the reading's last step leads to the task's end: what is added there reads last

    def steps(self) -> list[Item]:
        """Every step in reading order (branches and bodies included)."""
        out: list[Item] = []

        def walk(items: list[Item]) -> None:
            for item in items:
                out.append(item)
                walk(item.then)
                walk(item.orelse)

        walk(self.items)
        return out


def outline(graph: Graph, end: int | None = None, *, start: int | None = None, offset: int = 0) -> Outline:
    """The graph's steps in reading order; `end` is the task's own end (not a step of its own).

    From `start` (not the graph's start) with numbers from `offset` + 1, it reads just the steps
    from there to `end`: what a chat needs to number the steps it has just added at the end of a
    long task, without reading the whole task again.
    """
    numbers: dict[int, int] = {}
    placed: set[int] = set()
    counter = [offset]

    def number(item: Item) -> Item:
        counter[0] += 1
        item.number = counter[0]
        numbers[item.vertex] = item.number
        return item

    reached: list[int | None] = [None]  # where the outermost reading stopped
    early = [False]  # the end is reached from inside a block read before the last step

    def read(start: int, stop: int | None, outer: bool = False, depth: int = 0) -> list[Item]:
        if depth > MAX_NESTING:
            raise TooDeep
        items: list[Item] = []
        k: int | None = start
        while k is not None and k != stop and k in graph.vertices:
            if k in placed:
                items.append(Item("jump", k, target=k))  # an edge back, not a vertex of its own: no number
                break
            content = graph.vertices[k]
            if isinstance(content, End):
                if k != end:
                    placed.add(k)
                    items.append(number(Item("stop", k, content=content)))
                elif not outer and stop != end:
                    early[0] = True  # a loop's body or a branch leaves for the end before the reading does
                break
            placed.add(k)
            if isinstance(content, GoTo):
                items.append(number(Item("jump", k, content=content, target=content.target)))
                if content.target in placed or content.target == stop:
                    break
                k = content.target  # a jump forward, to steps not read yet: they are read next
                continue
            if isinstance(content, Do | DoUntil):
                items.append(number(Item("action", k, content=content)))
                k = content.then
                continue
            assert isinstance(content, If)
            then_back, else_back = k in graph.reachable(content.then), k in graph.reachable(content.orelse)
            if then_back != else_back:  # one branch comes back: a loop; the other leaves it
                holds = then_back
                body, leave = (content.then, content.orelse) if holds else (content.orelse, content.then)
                item = number(Item("loop", k, content=content, body_holds=holds))
                item.then = read(body, k, depth=depth + 1)
                items.append(item)
                k = leave
                continue
            join = graph.join(k)
            item = number(Item("if", k, content=content))
            item.then = read(content.then, join, depth=depth + 1)
            item.orelse = read(content.orelse, join, depth=depth + 1)
            items.append(item)
            k = join
        if outer:
            reached[0] = k
        return items

    items = read(graph.start if start is None else start, None, outer=True)
    ends_last = reached[0] == end and end is not None and not early[0]
    if start is None:  # whatever the reading did not reach in order (a jump into a branch) still gets its number
        for k in sorted(graph.reachable() - placed - {end}):
            if k not in placed:
                items += read(k, None)
                ends_last = False
    return Outline(items, numbers, ends_last)
