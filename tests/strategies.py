"""Hypothesis strategies for instruction graphs: calls, programs (valid or not), inputs.

`programs()` draws any program the AST admits: ids and targets are arbitrary
naturals, so duplicates, undefined targets and unreachable vertices all occur.
`valid_programs()` draws only programs the paper's `valid` judgment accepts:
unique ids, every target defined, every vertex reachable from the first.  It
grows a spanning tree from the start (each vertex has at most two out-edges,
so at most two tree children), gives each vertex a content whose edges include
its tree children, and adds random extra edges to any vertex; the vertices
after the start are then shuffled, since source order carries no meaning.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from hypothesis import strategies as st

from interpreter.ast import Argument, Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from interpreter.syntax import KEYWORDS

Content = Do | DoUntil | If | GoTo | End

# Names that look like keywords but are not: the lexers must not split or retype them.
NEAR_KEYWORDS = tuple(sorted({k + s for k in KEYWORDS for s in ("_", "1", "x", "X")}
                             | {"P_", "Vx", "nil_", "End", "DO", "If", "_", "__", "e", "E", "e5", "inf", "nan"}))


def names() -> st.SearchStrategy[str]:
    """Call names: [A-Za-z_][A-Za-z0-9_]* less the keywords, often short or keyword-like."""
    general = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,12}", fullmatch=True)
    return st.one_of(general, general, st.sampled_from(NEAR_KEYWORDS)).filter(lambda n: n not in KEYWORDS)


def arguments() -> st.SearchStrategy[Argument]:
    """Finite floats and arbitrary text (quotes, backslashes, newlines, non-ASCII...)."""
    return st.one_of(
        st.floats(allow_nan=False, allow_infinity=False),
        st.integers(-10**6, 10**6).map(float),
        st.text(),
        st.text(alphabet='"\\\n\t\r #:,()ab'),
    )


def calls() -> st.SearchStrategy[Call]:
    return st.builds(Call, name=names(), args=st.lists(arguments(), max_size=4).map(tuple))


def vertex_ids() -> st.SearchStrategy[int]:
    """Mostly small ids (so that random targets often hit), sometimes huge ones."""
    return st.one_of(st.integers(0, 12), st.integers(0, 10**18 - 1))  # the AST allows 18 digits


def contents(targets: st.SearchStrategy[int]) -> st.SearchStrategy[Content]:
    return st.one_of(
        st.builds(Do, action=calls(), then=targets),
        st.builds(DoUntil, action=calls(), until=calls(), then=targets),
        st.builds(If, condition=calls(), then=targets, orelse=targets),
        st.builds(GoTo, target=targets),
        st.just(End()),
    )


def programs(max_vertices: int = 8) -> st.SearchStrategy[Program]:
    """Any program: ids and targets arbitrary, so often invalid."""
    vertex = st.builds(Vertex, id=vertex_ids(), content=contents(vertex_ids()))
    return st.lists(vertex, min_size=1, max_size=max_vertices).map(lambda vs: Program(vertices=tuple(vs)))


_CALLS = calls()
_SLOTS = 64  # placeholder targets 0.._SLOTS-1, mapped onto the drawn ids modulo their number
_CONTENTS = contents(st.integers(0, _SLOTS - 1))
_ONE_EDGE = st.sampled_from(["do", "do_until", "goto", "if_then", "if_else"])


def _retarget(c: Content, ids: Sequence[int]) -> Content:
    """`c` with each placeholder target t replaced by ids[t % len(ids)]."""
    def at(t: int) -> int:
        return ids[t % len(ids)]

    if isinstance(c, Do | DoUntil):
        return c.model_copy(update={"then": at(c.then)})
    if isinstance(c, If):
        return c.model_copy(update={"then": at(c.then), "orelse": at(c.orelse)})
    if isinstance(c, GoTo):
        return GoTo(target=at(c.target))
    return c


def _content_with(draw: st.DrawFn, required: Sequence[int], ids: Sequence[int]) -> Content:
    """A content whose out-edges include every id in `required` (at most two); other edges random."""
    if len(required) == 2:
        a, b = required
        if draw(st.booleans()):
            a, b = b, a
        return If(condition=draw(_CALLS), then=a, orelse=b)
    if len(required) == 1:
        (n,) = required
        kind = draw(_ONE_EDGE)
        if kind == "do":
            return Do(action=draw(_CALLS), then=n)
        if kind == "do_until":
            return DoUntil(action=draw(_CALLS), until=draw(_CALLS), then=n)
        if kind == "goto":
            return GoTo(target=n)
        other = ids[draw(st.integers(0, len(ids) - 1))]
        if kind == "if_then":
            return If(condition=draw(_CALLS), then=n, orelse=other)
        return If(condition=draw(_CALLS), then=other, orelse=n)
    return _retarget(draw(_CONTENTS), ids)


@st.composite
def valid_programs(draw: st.DrawFn, max_vertices: int = 10) -> Program:
    """A program with unique ids, every target defined, every vertex reachable from the start."""
    n = draw(st.integers(1, max_vertices))
    ids = draw(st.lists(vertex_ids(), min_size=n, max_size=n, unique=True))
    children: list[list[int]] = [[] for _ in range(n)]
    for i in range(1, n):
        open_slots = [j for j in range(i) if len(children[j]) < 2]  # never empty: a binary tree has a leaf
        parent = open_slots[draw(st.integers(0, len(open_slots) - 1))]
        children[parent].append(ids[i])
    vertices = [Vertex(id=ids[i], content=_content_with(draw, children[i], ids)) for i in range(n)]
    rest = draw(st.permutations(vertices[1:]))
    return Program(vertices=(vertices[0], *rest))


def inputs(max_size: int = 30) -> st.SearchStrategy[list[bool]]:
    """The boolean inputs I that conditions read, in order."""
    return st.lists(st.booleans(), max_size=max_size)


# ---------------------------------------------------------------------------
# Mutations of program text, for the differential and fuzz tests.

GRAMMAR_CHARS = 'PV(),:nildothenuntilifelsegotoend 0123456789.+-eE"\\#\n\t_xM'
GRAMMAR_TOKENS = ("P", "V", "(", ")", ",", "::", ":", "nil", "do", "then", "until", "if", "else", "goto", "end",
                  "Move", "Say", "Stop", "x", "1", "0", "-1", "1.5", "1e999", "+2", ".5", "1.", '"s"', '"', "\\",
                  '"\\q"', "#c\n", " ", "\n", "\t")
_TOKEN = re.compile(r'"(?:[^"\\\n]|\\.)*"|::|[A-Za-z_][A-Za-z0-9_]*|[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?'
                    r"|#[^\n]*|\s+|.", re.DOTALL)


def tokens_of(text: str) -> list[str]:
    """A rough lexing that keeps every character, so that "".join(tokens_of(t)) == t."""
    return _TOKEN.findall(text)


@st.composite
def mutated(draw: st.DrawFn, text: str, max_edits: int = 4) -> str:
    """`text` after a few character or token edits: delete, insert, replace, swap, duplicate."""
    edits = draw(st.integers(1, max_edits))
    for _ in range(edits):
        if draw(st.booleans()):
            chars = list(text)
            op = draw(st.sampled_from(["delete", "insert", "replace", "swap"]))
            i = draw(st.integers(0, len(chars)))
            char = draw(st.one_of(st.sampled_from(GRAMMAR_CHARS), st.characters()))
            if op == "insert" or not chars:
                chars.insert(i, char)
            else:
                i = min(i, len(chars) - 1)
                if op == "delete":
                    del chars[i]
                elif op == "replace":
                    chars[i] = char
                else:
                    j = draw(st.integers(0, len(chars) - 1))
                    chars[i], chars[j] = chars[j], chars[i]
            text = "".join(chars)
        else:
            toks = tokens_of(text)
            op = draw(st.sampled_from(["delete", "insert", "replace", "swap", "duplicate"]))
            i = draw(st.integers(0, len(toks)))
            token = draw(st.sampled_from(GRAMMAR_TOKENS))
            if op == "insert" or not toks:
                toks.insert(i, token)
            else:
                i = min(i, len(toks) - 1)
                if op == "delete":
                    del toks[i]
                elif op == "replace":
                    toks[i] = token
                elif op == "duplicate":
                    toks.insert(i, toks[i])
                else:
                    j = draw(st.integers(0, len(toks) - 1))
                    toks[i], toks[j] = toks[j], toks[i]
            text = "".join(toks)
    return text
