"""Generated IGL programs of any size, in the shapes the benchmarks measure.

Every generator yields the text of `n` vertices, numbered 0 .. n-1 in source
order, with realistic TurtleBot calls; `program_text` wraps them into
`P(v, v :: ... :: nil)` laid out like the corpus programs (one vertex a line).
Every generated program is valid and well typed against the TurtleBot
signature and draws no warnings, so a benchmark measures the success path.

    chain    V(i, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[i]") then i+1) ... V(n-1, end)
    goto     V(i, goto i+1) ... V(n-1, end)                 (the shape the earlier interpreter was timed on)
    branch   diamonds: V(k, if Visible("cone") then k+1 else k+2), a Say on one side and a
             Move-until on the other, rejoining at a Move; then the next diamond; V(n-1, end)
    cycle    a chain of Move-untils, V(n-3, if Visible("cone") then n-1 else n-2),
             V(n-2, goto 0) back to the start, V(n-1, end) as the exit
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

MIN_SIZE = 4  # the smallest program every shape can make


def move_until(i: int, then: int) -> str:
    return f'V({i}, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[{i}]") then {then})'


def turn(i: int, then: int) -> str:
    return f"V({i}, do Move(0, 0, 1.57, 0.2, 0.3) then {then})"


def say(i: int, then: int) -> str:
    return f'V({i}, do Say("hello") then {then})'


def if_visible(i: int, then: int, orelse: int) -> str:
    return f'V({i}, if Visible("cone") then {then} else {orelse})'


def goto(i: int, target: int) -> str:
    return f"V({i}, goto {target})"


def end(i: int) -> str:
    return f"V({i}, end)"


def _check_size(n: int) -> None:
    if n < MIN_SIZE:
        raise ValueError(f"a generated program has at least {MIN_SIZE} vertices, not {n}")


def chain(n: int) -> Iterator[str]:
    """A straight line of Move-until vertices, then end."""
    _check_size(n)
    for i in range(n - 1):
        yield move_until(i, i + 1)
    yield end(n - 1)


def goto_chain(n: int) -> Iterator[str]:
    """A straight line of gotos, then end."""
    _check_size(n)
    for i in range(n - 1):
        yield goto(i, i + 1)
    yield end(n - 1)


def branching(n: int) -> Iterator[str]:
    """Diamonds of four vertices whose two branches rejoin, padded with Says, then end."""
    _check_size(n)
    blocks, spare = divmod(n - 1, 4)
    k = 0
    for _ in range(blocks):
        yield if_visible(k, k + 1, k + 2)
        yield say(k + 1, k + 3)
        yield move_until(k + 2, k + 3)
        yield turn(k + 3, k + 4)
        k += 4
    for _ in range(spare):
        yield say(k, k + 1)
        k += 1
    yield end(k)


def cycle(n: int) -> Iterator[str]:
    """One long cycle: Move-untils, an If that loops back through a goto to the start, or exits to end."""
    _check_size(n)
    for i in range(n - 3):
        yield move_until(i, i + 1)
    yield if_visible(n - 3, n - 1, n - 2)
    yield goto(n - 2, 0)
    yield end(n - 1)


SHAPES: dict[str, Callable[[int], Iterator[str]]] = {
    "chain": chain,
    "goto": goto_chain,
    "branch": branching,
    "cycle": cycle,
}


def program_text(vertices: Iterator[str]) -> str:
    """`P(v0,\\nv1\\n::v2\\n:: ... \\n::nil)`, the layout of the corpus programs."""
    first = next(vertices)
    return "P(" + first + ",\n" + "\n::".join([*vertices, "nil"]) + ")"


def generate(shape: str, n: int) -> str:
    """The text of the `shape` program with `n` vertices."""
    try:
        make = SHAPES[shape]
    except KeyError:
        raise ValueError(f"unknown shape {shape!r}; known: {', '.join(SHAPES)}") from None
    return program_text(make(n))
