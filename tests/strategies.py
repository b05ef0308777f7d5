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
from collections.abc import Iterator, Sequence

from hypothesis import strategies as st
from pydantic import ValidationError

from interpreter.ast import Argument, Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from interpreter.dynamics import Config, Machine, Step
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
def mutated(draw: st.DrawFn, text: str, max_edits: int = 4, alphabet: str = GRAMMAR_CHARS,
            tokens: Sequence[str] = GRAMMAR_TOKENS) -> str:
    """`text` after a few character or token edits: delete, insert, replace, swap, duplicate.

    `alphabet` and `tokens` are what insertions and replacements draw from (the plain grammar's by default)."""
    edits = draw(st.integers(1, max_edits))
    for _ in range(edits):
        if draw(st.booleans()):
            chars = list(text)
            op = draw(st.sampled_from(["delete", "insert", "replace", "swap"]))
            i = draw(st.integers(0, len(chars)))
            char = draw(st.one_of(st.sampled_from(alphabet), st.characters()))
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
            token = draw(st.sampled_from(tokens))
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


# ---------------------------------------------------------------------------
# Memory (beyond the paper): `do a -> K then n`, list arguments, `Is(K, v)` and `{…}` templates.

# Keys a teacher writes: grouped with slashes, with spaces, quotes, backslashes, escapes, non-ASCII.
INTERESTING_KEYS = ("meeting/Priya", "kit/meeting room 2", "snack/Jun", "a/b/c", 'she said "hi"', "back\\slash",
                    "trailing space ", "new\nline", "tab\there", "café/ключ", "x", "not/")
# Characters that start no key (KEY_PATTERN) or that a template uses.
_NOT_IN_KEYS = "{}=*"


def is_key(text: str) -> bool:
    """Whether the AST takes `text` as a memory key (`Do.keep`): the definition the parser must agree with."""
    try:
        Do(action=Call(name="A"), then=0, keep=text)
    except ValidationError:
        return False
    return True


def keys(exclude_first: str = "") -> st.SearchStrategy[str]:
    """Memory keys the AST admits; `exclude_first` names characters no generated key starts with."""
    first = st.characters(blacklist_characters=_NOT_IN_KEYS + exclude_first)
    rest = st.text(st.characters(blacklist_characters=_NOT_IN_KEYS), max_size=12)
    general = st.tuples(first, rest).map("".join)
    slashed = st.lists(st.text(alphabet='ab /"\\\n\tü', min_size=1, max_size=5), min_size=1, max_size=3) \
        .map("/".join)
    return st.one_of(st.sampled_from(INTERESTING_KEYS), general, slashed) \
        .filter(lambda k: is_key(k) and k[0] not in exclude_first)


def choice_lists() -> st.SearchStrategy[tuple[str, ...]]:
    """A list argument `["yes", "no"]`: any strings, any length (the typing checks the choices, not the syntax)."""
    return st.lists(st.one_of(st.sampled_from(["yes", "no", "tea", "coffee", "", "a, b", "]", '"']), st.text()),
                    max_size=4).map(tuple)


def template_texts() -> st.SearchStrategy[str]:
    """Strings with holes, escaped braces and lone braces."""
    piece = st.one_of(st.text(alphabet="ab =/", max_size=4), st.sampled_from(
        ["{meeting/Priya}", "{count meeting}", "{count meeting = yes}", "{which snack = fruit}", "{each kit}",
         "{{", "}}", "{", "}", "{ k }", "{count}", "{which x}"]))
    return st.lists(piece, max_size=5).map("".join)


def memory_arguments() -> st.SearchStrategy[Argument]:
    return st.one_of(arguments(), choice_lists(), template_texts())


def memory_calls() -> st.SearchStrategy[Call]:
    name = st.one_of(names(), st.sampled_from(["Is", "Ask", "LookFor", "Say"]))
    return st.builds(Call, name=name, args=st.lists(memory_arguments(), max_size=4).map(tuple))


def memory_contents(targets: st.SearchStrategy[int], key: st.SearchStrategy[str]) -> st.SearchStrategy[Content]:
    """Contents of every kind, with keeps, list arguments and templates among their calls."""
    c = memory_calls()
    return st.one_of(
        st.builds(Do, action=c, then=targets, keep=key),
        st.builds(Do, action=c, then=targets),
        st.builds(DoUntil, action=c, until=c, then=targets),
        st.builds(If, condition=c, then=targets, orelse=targets),
        st.builds(GoTo, target=targets),
        st.just(End()),
    )


def memory_programs(max_vertices: int = 6, exclude_first: str = "") -> st.SearchStrategy[Program]:
    """Any program (often invalid) whose vertices keep results under arbitrary keys and pass lists."""
    vertex = st.builds(Vertex, id=vertex_ids(), content=memory_contents(vertex_ids(), keys(exclude_first)))
    return st.lists(vertex, min_size=1, max_size=max_vertices).map(lambda vs: Program(vertices=tuple(vs)))


# -- well-typed memory programs, for the dynamics -----------------------------------------------------------
#
# Every key has one action that keeps it, so two writers never disagree on its type (LookFor: yes or no;
# an Ask: its choices and "not here").  The graph is drawn first, with reads written down as wishes;
# then the keys kept on every path to each vertex (`memory.kept`, which depends only on the keeps and the
# edges) decide which wishes come true: an `Is(K, v)` or a `{K}` whose K is not kept on every path before
# it becomes a sensed condition or plain words.  So keeps may sit in branches and loops, and reads after
# them, and still every program is well typed (tests/test_memory.py holds the generator to that).

KEEPERS: dict[str, Call] = {
    "kit": Call(name="LookFor", args=("first-aid kit",)),
    "kit/meeting room 2": Call(name="LookFor", args=("first-aid kit",)),
    "kit/kitchen": Call(name="LookFor", args=("first-aid kit",)),
    "meeting/Priya": Call(name="Ask", args=("Priya", "Can you make it?", ("yes", "no"))),
    "meeting/Leo": Call(name="Ask", args=("Leo", "{count meeting = yes} can come so far; can you?", ("yes", "no"))),
    "snack/Jun": Call(name="Ask", args=("Jun", "Fruit or crisps?", ("fruit", "crisps"))),
    "snack/Maya": Call(name="Ask", args=("Maya", "Crisps or fruit?", ("crisps", "fruit"))),  # the same set
}
KEY_TYPES: dict[str, tuple[str, ...]] = {
    "kit": ("yes", "no"), "kit/meeting room 2": ("yes", "no"), "kit/kitchen": ("yes", "no"),
    "meeting/Priya": ("yes", "no", "not here"), "meeting/Leo": ("yes", "no", "not here"),
    "snack/Jun": ("fruit", "crisps", "not here"), "snack/Maya": ("crisps", "fruit", "not here"),
}
GROUPS = ("kit", "meeting", "snack")
_KEEPER_KEYS = sorted(KEEPERS)

# A wish: ("is", key, value) for a condition, ("say", pieces) for words, where a piece is
# ("text", s) | ("value", key) | ("count", group, value | None) | ("which", group, value) | ("each", group).
Wish = tuple[object, ...]
_SENSED = (Call(name="Visible", args=("door",)), Call(name="Obstacle", args=(0.5,)))


def _piece(pool: list[str]) -> st.SearchStrategy[tuple[object, ...]]:
    value = st.sampled_from(["yes", "no", "fruit", "crisps", "not here"])
    return st.one_of(
        st.tuples(st.just("text"), st.sampled_from(["Hello ", " and ", ": ", "{", "}", "{}", " / "])),
        st.tuples(st.just("value"), st.sampled_from(pool)),
        st.tuples(st.just("value"), st.sampled_from(pool)),
        st.tuples(st.just("count"), st.sampled_from(GROUPS), st.one_of(st.none(), value)),
        st.tuples(st.just("which"), st.sampled_from(GROUPS), value),
        st.tuples(st.just("each"), st.sampled_from(GROUPS)),
    )


def _condition_wish(pool: list[str]) -> st.SearchStrategy[Wish]:
    is_ = st.sampled_from(pool).flatmap(lambda k: st.tuples(st.just("is"), st.just(k), st.sampled_from(KEY_TYPES[k])))
    sensed = st.tuples(st.just("sensed"), st.sampled_from(_SENSED))
    return st.one_of(is_, sensed)


def _action_wish(pool: list[str]) -> st.SearchStrategy[Wish]:
    say = st.tuples(st.just("say"), st.lists(_piece(pool), min_size=1, max_size=4))
    return st.one_of(
        say, say,
        st.tuples(st.just("plain"), st.sampled_from([Call(name="Photo"), Call(name="Wait", args=(0.5,)),
                                                     *KEEPERS.values()])),
    )


def _words(pieces: list[tuple[object, ...]], here: frozenset[str], kept_anywhere: frozenset[str]) -> str:
    """The text of a Say: each hole that would read what is not there becomes plain words."""
    out = []
    for piece in pieces:
        kind = piece[0]
        if kind == "text":
            out.append(str(piece[1]).replace("{", "{{").replace("}", "}}"))
        elif kind == "value":
            out.append(f"{{{piece[1]}}}" if piece[1] in here else f"(no {piece[1]})")
        else:
            group, value = str(piece[1]), (piece[2] if len(piece) > 2 else None)
            members = [k for k in kept_anywhere if k.startswith(group + "/")]
            values = {v for k in members for v in KEY_TYPES[k]}
            if not members or (value is not None and value not in values):
                out.append(f"({kind} {group})")
            elif kind == "count":
                out.append(f"{{count {group}}}" if value is None else f"{{count {group} = {value}}}")
            elif kind == "which":
                out.append(f"{{which {group} = {value}}}")
            else:
                out.append(f"{{each {group}}}")
    return "".join(out)


def _granted(wish: Wish, here: frozenset[str], kept_anywhere: frozenset[str]) -> Call:
    kind = wish[0]
    if kind == "is":
        key, value = str(wish[1]), str(wish[2])
        return Call(name="Is", args=(key, value)) if key in here else _SENSED[len(key) % 2]
    if kind in ("sensed", "plain"):
        call = wish[1]
        assert isinstance(call, Call)
        if call == KEEPERS["meeting/Leo"] and not any(k.startswith("meeting/") for k in kept_anywhere):
            return Call(name="Photo")  # its question counts a group nobody keeps
        return call
    pieces = wish[1]
    assert isinstance(pieces, list)
    return Call(name="Say", args=(_words(pieces, here, kept_anywhere),))


@st.composite
def well_typed_memory_programs(draw: st.DrawFn, max_vertices: int = 10, repaired: bool = True) -> Program:
    """A valid program over the TurtleBot signature that keeps and reads memory, and that `check` accepts.

    A few keys per program, so that reads often find them; sometimes a chain of keeps before the rest
    (everything kept before anything is read), and keeps anywhere in the rest (in branches, in loops).
    With `repaired=False` every read wished for is written, kept before it or not: the same shapes, often
    ill typed, for testing what `check` accepts rather than what the generator makes sure of.
    """
    from interpreter.memory import kept

    pool = draw(st.lists(st.sampled_from(_KEEPER_KEYS), min_size=1, max_size=3, unique=True))
    prefix = draw(st.lists(st.sampled_from(pool), max_size=3))
    n = draw(st.integers(1, max_vertices))
    ids = draw(st.lists(st.integers(0, 99), min_size=n + len(prefix), max_size=n + len(prefix), unique=True))
    prefix_ids, ids = ids[:len(prefix)], ids[len(prefix):]
    children: list[list[int]] = [[] for _ in range(n)]
    for i in range(1, n):
        open_slots = [j for j in range(i) if len(children[j]) < 2]
        children[open_slots[draw(st.integers(0, len(open_slots) - 1))]].append(ids[i])
    any_id = st.sampled_from(ids)
    # Each vertex as (kind, targets, key or None, wishes).
    shapes: list[tuple[str, list[int], str | None, list[Wish]]] = []
    for i in range(n):
        required = children[i]
        kinds = ["if"] if len(required) == 2 else ["keep", "keep", "do", "until", "until", "if", "if", "goto"] \
            if required else ["keep", "do", "until", "if", "if", "goto", "end", "end"]
        kind = draw(st.sampled_from(kinds))
        arity = {"if": 2, "end": 0}.get(kind, 1)
        targets = list(required) + [draw(any_id) for _ in range(arity - len(required))]
        if kind == "if" and draw(st.booleans()):
            targets.reverse()
        key = draw(st.sampled_from(pool)) if kind == "keep" else None
        wishes: list[Wish] = []
        if kind in ("do", "until"):
            wishes.append(draw(_action_wish(pool)))
        if kind in ("until", "if"):
            wishes.append(draw(_condition_wish(pool)))
        shapes.append((kind, targets, key, wishes))

    def content(i: int, here: frozenset[str] | None, anywhere: frozenset[str]) -> Content:
        kind, targets, key, wishes = shapes[i]
        granted = [_granted(w, here or frozenset(), anywhere) for w in wishes]
        if kind == "keep":
            assert key is not None
            return Do(action=KEEPERS[key], then=targets[0], keep=key)
        if kind == "do":
            return Do(action=granted[0], then=targets[0])
        if kind == "until":
            return DoUntil(action=granted[0], until=granted[1], then=targets[0])
        if kind == "if":
            return If(condition=granted[0], then=targets[0], orelse=targets[1])
        if kind == "goto":
            return GoTo(target=targets[0])
        return End()

    chain = [Vertex(id=vid, content=Do(action=KEEPERS[key], then=nxt, keep=key))
             for vid, key, nxt in zip(prefix_ids, prefix, [*prefix_ids[1:], ids[0]], strict=False)]
    anywhere = frozenset(prefix) | frozenset(key for _, _, key, _ in shapes if key is not None)

    def program(before: dict[int, frozenset[str]] | None) -> list[Vertex]:
        return chain + [Vertex(id=ids[i], content=content(i, None if before is None else before.get(ids[i]), anywhere))
                        for i in range(n)]

    before = kept(Program(vertices=tuple(program(None))))  # the same keeps and edges as the program to come
    if not repaired:
        before = dict.fromkeys(before, frozenset(KEEPERS))
    vertices = program(before)
    rest = draw(st.permutations(vertices[1:]))
    return Program(vertices=(vertices[0], *rest))


def trace(machine: Machine, config: Config, limit: int = 200) -> Iterator[tuple[Config, Step | None]]:
    """Each configuration of a run with the step taken from it (None at the last one)."""
    for _ in range(limit):
        step = machine.steps(config)
        yield config, step
        if step is None:
            return
        config = step.config

