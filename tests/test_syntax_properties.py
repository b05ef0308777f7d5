"""Properties of the syntax: printing, JSON, the two parsers, renumbering.

The fast path (`_fastpath.fast_parse`) and the lark reference
(`syntax.parse_with_lark`) must read the same language into the same trees
with the same source offsets; the fast path may defer (return None) but never
disagree, and must not defer on canonically printed text.  Texts come from a
"noisy printer" (the program's tokens with random whitespace, comments and
number spellings between and in them) and from mutations of such texts.
"""

from __future__ import annotations

import itertools
import re
from collections import deque
from typing import Any

import pytest
from hypothesis import HealthCheck, Phase, event, given, settings
from hypothesis import strategies as st
from strategies import GRAMMAR_CHARS, GRAMMAR_TOKENS, Content, mutated, programs, valid_programs

from interpreter._fastpath import fast_parse
from interpreter.ast import Call, Do, DoUntil, GoTo, If, Program, Vertex, json_schema
from interpreter.diagnostics import IGLError
from interpreter.printer import format_number, print_program, renumber
from interpreter.statics import valid
from interpreter.syntax import SLOTS, Parsed, encode_string, parse, parse_with_lark

try:  # validate against the JSON Schema only if a validator happens to be installed
    import jsonschema  # type: ignore[import-untyped]

    _SCHEMA_VALIDATOR: Any = jsonschema.Draft202012Validator(__import__("json").loads(json_schema()))
except ImportError:  # pragma: no cover - depends on the environment
    _SCHEMA_VALIDATOR = None

SETTINGS = settings(deadline=None, max_examples=150, suppress_health_check=[HealthCheck.too_slow],
                    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink])


# ---------------------------------------------------------------------------
# The noisy printer: the same program, written differently.

_WORDY = re.compile(r"[A-Za-z0-9_.+\-]")
_COMMENT = st.text(st.characters(blacklist_characters="\n"), max_size=8).map(lambda s: "#" + s + "\n")
_GAP = st.one_of(
    st.just(""), st.just(""), st.just(" "),
    st.lists(st.one_of(st.sampled_from([" ", "\t", "\n", "\r", "\f", "\r\n", "  "]), _COMMENT),
             min_size=1, max_size=3).map("".join),
)


def number_spellings(x: float) -> list[str]:
    """Texts that the NUMBER terminal reads as exactly `x`."""
    r = repr(x)
    out = [format_number(x), r, f"{x:.17e}", f"{x:.17E}", f"{x:.17g}"]
    if x >= 0:
        out.append("+" + r)
    if r.startswith("0."):
        out.append(r[1:])
    if r.startswith("-0."):
        out.append("-" + r[2:])
    if x.is_integer() and abs(x) < 1e16:
        i = int(x)
        out += [f"{i}.", f"{i}.0", f"{i}e0", f"{i}E+00"]
        if i >= 0:
            out.append(f"00{i}")
    return [s for s in out if re.fullmatch(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", s) and float(s) == x]


def _call_tokens(draw: st.DrawFn, call: Call) -> list[str]:
    out = [call.name, "("]
    for i, a in enumerate(call.args):
        if i:
            out.append(",")
        out.append(encode_string(a) if isinstance(a, str) else draw(st.sampled_from(number_spellings(a))))
    return [*out, ")"]


def _id(draw: st.DrawFn, n: int) -> str:
    return draw(st.sampled_from([str(n), str(n), "0" + str(n)]))


def _content_tokens(draw: st.DrawFn, c: Content) -> list[str]:
    if isinstance(c, Do):
        return ["do", *_call_tokens(draw, c.action), "then", _id(draw, c.then)]
    if isinstance(c, DoUntil):
        return ["do", *_call_tokens(draw, c.action), "until", *_call_tokens(draw, c.until),
                "then", _id(draw, c.then)]
    if isinstance(c, If):
        return ["if", *_call_tokens(draw, c.condition), "then", _id(draw, c.then), "else", _id(draw, c.orelse)]
    if isinstance(c, GoTo):
        return ["goto", _id(draw, c.target)]
    return ["end"]


def _vertex_tokens(draw: st.DrawFn, v: Vertex) -> list[str]:
    return ["V", "(", _id(draw, v.id), ",", *_content_tokens(draw, v.content), ")"]


def program_tokens(draw: st.DrawFn, p: Program) -> list[str]:
    start, *rest = p.vertices
    out = ["P", "(", *_vertex_tokens(draw, start), ","]
    for v in rest:
        out += [*_vertex_tokens(draw, v), "::"]
    return [*out, "nil", ")"]


@st.composite
def noisy(draw: st.DrawFn, program_strategy: st.SearchStrategy[Program]) -> tuple[Program, str]:
    """A program and a text of it with random gaps (whitespace, comments) and number/id spellings."""
    p = draw(program_strategy)
    toks = program_tokens(draw, p)
    parts = [draw(_GAP), toks[0]]
    for prev, tok in itertools.pairwise(toks):
        gap = draw(_GAP)
        if _WORDY.match(prev[-1]) and _WORDY.match(tok[0]) and not gap:
            gap = " "
        parts += [gap, tok]
    parts.append(draw(st.one_of(_GAP, _COMMENT.map(lambda c: c[:-1]))))  # a last comment need not end a line
    return p, "".join(parts)


# ---------------------------------------------------------------------------
# Helpers


def lark_or_none(text: str) -> Parsed | None:
    try:
        return parse_with_lark(text)
    except IGLError:
        return None


def assert_parsers_agree(text: str, *, must_accept: bool = False) -> Parsed | None:
    """The differential law: fast ⊆ lark, with equal trees and equal offsets."""
    fast = fast_parse(text)
    ref = lark_or_none(text)
    if fast is not None:
        assert ref is not None, "the fast path accepted a text lark rejects"
        program, offsets = fast
        assert program == ref.program
        assert list(offsets) == list(ref.source_map.offsets)
    if must_accept:
        assert ref is not None, "lark rejected a text that should be a program"
        assert fast is not None, "the fast path deferred on a text it must read"
    event("fast path " + ("accepted" if fast is not None else "deferred")
          + "; lark " + ("accepted" if ref is not None else "rejected"))
    return ref


def assert_offsets_point_into_text(parsed: Parsed) -> None:
    """Each offset slot points at what it says: the V, the id, the targets, the call names."""
    text, program, offsets = parsed.text, parsed.program, parsed.source_map.offsets
    assert len(offsets) == SLOTS * len(program)

    def number_at(off: int) -> int:
        m = re.compile(r"\d+").match(text, off)
        assert m is not None, f"no number at offset {off}"
        return int(m.group())

    for i, v in enumerate(program.vertices):
        at, vid, t0, t1, c0, c1 = offsets[i * SLOTS:(i + 1) * SLOTS]
        assert text[at] == "V"
        assert number_at(vid) == v.id
        targets = v.content.targets()
        assert [number_at(t) for t in (t0, t1)[:len(targets)]] == list(targets)
        assert all(t == -1 for t in (t0, t1)[len(targets):])
        names = [c.name for c in _calls(v.content)]
        for off, name in zip((c0, c1), names, strict=False):
            assert re.compile(r"[A-Za-z_][A-Za-z0-9_]*").match(text, off).group() == name  # type: ignore[union-attr]
        assert all(c == -1 for c in (c0, c1)[len(names):])


def _calls(c: Content) -> tuple[Call, ...]:
    if isinstance(c, Do):
        return (c.action,)
    if isinstance(c, DoUntil):
        return (c.action, c.until)
    if isinstance(c, If):
        return (c.condition,)
    return ()


# ---------------------------------------------------------------------------
# Printing and JSON


@SETTINGS
@given(programs())
def test_print_then_parse_is_the_identity(p: Program) -> None:
    assert parse(print_program(p)) == p


@SETTINGS
@given(programs())
def test_printing_is_canonical(p: Program) -> None:
    """Printing what was parsed from a printed program gives the same text."""
    text = print_program(p)
    assert print_program(parse(text)) == text


@SETTINGS
@given(programs())
def test_json_round_trip(p: Program) -> None:
    text = p.to_json()
    assert Program.from_json(text) == p
    assert Program.from_json(p.to_json(indent=2)) == p
    if _SCHEMA_VALIDATOR is not None:  # pragma: no cover - jsonschema is optional
        _SCHEMA_VALIDATOR.validate(__import__("json").loads(text))


# ---------------------------------------------------------------------------
# The fast path against the lark reference


@SETTINGS
@given(programs())
def test_fast_path_reads_every_canonical_text(p: Program) -> None:
    text = print_program(p)
    ref = assert_parsers_agree(text, must_accept=True)
    assert ref is not None and ref.program == p
    assert_offsets_point_into_text(ref)


@settings(SETTINGS, max_examples=200)
@given(noisy(programs()))
def test_parsers_agree_on_noisy_texts(case: tuple[Program, str]) -> None:
    p, text = case
    ref = assert_parsers_agree(text)
    assert ref is not None, "lark rejected a noisy printing of a program"
    assert ref.program == p
    assert_offsets_point_into_text(ref)
    fast = fast_parse(text)
    if fast is not None:
        assert_offsets_point_into_text(Parsed(fast[0], type(ref.source_map)(text, fast[1]), text, "<input>"))


@settings(SETTINGS, max_examples=200)
@given(st.data())
def test_parsers_agree_on_mutated_texts(data: st.DataObject) -> None:
    _, text = data.draw(noisy(programs(max_vertices=4)))
    text = data.draw(mutated(text))
    ref = assert_parsers_agree(text)
    if ref is not None:
        assert_offsets_point_into_text(ref)


@settings(SETTINGS, max_examples=200)
@given(st.one_of(
    st.text(alphabet=st.sampled_from(GRAMMAR_CHARS), max_size=60),
    st.lists(st.sampled_from(GRAMMAR_TOKENS), max_size=40).map(" ".join),
    st.lists(st.sampled_from(GRAMMAR_TOKENS), max_size=40).map("".join),
))
def test_parsers_agree_on_grammar_soup(text: str) -> None:
    assert_parsers_agree(text)


# ---------------------------------------------------------------------------
# Renumbering


def isomorphic(p: Program, q: Program) -> bool:
    """Whether q is p with its ids renamed (walking both graphs from their starts)."""
    pv = {v.id: v.content for v in p.vertices}
    qv = {v.id: v.content for v in q.vertices}
    if len(pv) != len(p) or len(qv) != len(q) or len(p) != len(q):
        return False
    forward: dict[int, int] = {}
    backward: dict[int, int] = {}
    todo = deque([(p.start.id, q.start.id)])
    while todo:
        a, b = todo.popleft()
        if forward.get(a, b) != b or backward.get(b, a) != a:
            return False
        if a in forward:
            continue
        forward[a], backward[b] = b, a
        if a not in pv or b not in qv:
            return False
        ca, cb = pv[a], qv[b]
        if ca.kind != cb.kind or _calls(ca) != _calls(cb):
            return False
        todo.extend(zip(ca.targets(), cb.targets(), strict=True))
    return len(forward) == len(p)


@SETTINGS
@given(valid_programs())
def test_valid_programs_are_valid(p: Program) -> None:
    """The generator itself: otherwise the laws below would be vacuous."""
    assert valid(p) == []


@SETTINGS
@given(valid_programs())
def test_renumber_numbers_valid_programs_one_to_n(p: Program) -> None:
    r = renumber(p)
    assert [v.id for v in r.vertices] == list(range(1, len(p) + 1))
    assert valid(r) == []
    assert isomorphic(p, r)
    assert renumber(r) == r


def _renumbered(p: Program) -> Program | None:
    """renumber(p), or None when it refuses (a duplicate id or a dangling target)."""
    ids = [v.id for v in p.vertices]
    refuses = len(set(ids)) != len(ids) or any(t not in ids for v in p.vertices for t in v.content.targets())
    if refuses:
        with pytest.raises(ValueError, match="cannot renumber"):
            renumber(p)
        return None
    return renumber(p)


@SETTINGS
@given(programs())
def test_renumber_is_idempotent(p: Program) -> None:
    r = _renumbered(p)
    if r is not None:
        assert renumber(r) == r
        assert [v.id for v in r.vertices] == list(range(1, len(r) + 1))


@SETTINGS
@given(programs())
def test_renumber_keeps_invalid_programs_invalid(p: Program) -> None:
    """Renumbering must not make an invalid program valid (an earlier version let a dangling
    target fall onto a renumbered id, and dropped duplicates): it refuses those, and keeps an
    unreachable vertex unreachable."""
    r = _renumbered(p)
    if r is not None:
        assert bool(valid(r)) == bool(valid(p))


def test_renumber_example() -> None:
    p = parse("P(V(7, if C() then 3 else 9), V(9, end) :: V(3, goto 7) :: nil)")
    assert print_program(renumber(p)) == "P(V(1, if C() then 2 else 3),\nV(2, goto 1)\n::V(3, end)\n::nil)\n"


@SETTINGS
@given(st.floats(allow_nan=False, allow_infinity=False))
def test_number_spellings(x: float) -> None:
    """The noisy printer's helper: every spelling reads back as x, and there are several."""
    spellings = number_spellings(x)
    assert format_number(x) in spellings and len(set(spellings)) >= 3
    assert all(float(s) == x for s in spellings)
