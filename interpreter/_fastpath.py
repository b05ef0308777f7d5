"""The fast path for well-formed program text: one regular expression per vertex.

The grammar of `grammar.lark`, compiled by hand into regular expressions so
that the C regex engine does the tokenising and most of the parsing.  It never
reports an error: on anything unusual (a syntax error, a bad escape, a
number too large) it returns None and `syntax.parse_source` asks lark, the
reference, which produces the message.  `tests/test_syntax_properties.py`
checks that both read the same texts into the same trees.
"""

from __future__ import annotations

import re
from array import array
from typing import NamedTuple

from .ast import Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from .syntax import GAP, KEYWORDS, MAX_ID_DIGITS, NAME, NUMBER, SLOTS, STRING, CallCache, _Reject, number, string

_ = GAP
_ARG = f"(?:{NUMBER}|{STRING})"
_ARGS = f"(?:{_ARG}(?:{_},{_}{_ARG})*+)?"
_CALL_NAME = r"(?!(?:" + "|".join(sorted(KEYWORDS)) + r")\b)" + NAME
_ID = rf"\d{{1,{MAX_ID_DIGITS}}}+(?!\d)"  # a longer id is lark's to report


def _call(tag: str) -> str:
    return rf"(?P<{tag}>{_CALL_NAME}){_}\({_}(?P<{tag}args>{_ARGS}){_}\)"


_VERTEX = re.compile(
    rf"V{_}\({_}(?P<id>{_ID}){_},{_}(?:"
    rf"do\b{_}{_call('a')}{_}(?:until\b{_}{_call('u')}{_})?then\b{_}(?P<then>{_ID})"
    rf"|if\b{_}{_call('c')}{_}then\b{_}(?P<ithen>{_ID}){_}else\b{_}(?P<ielse>{_ID})"
    rf"|goto\b{_}(?P<goto>{_ID})"
    rf"|(?P<end>end)\b"
    rf"){_}\)"
)
_HEAD = re.compile(rf"{_}P{_}\({_}")
_FIRST_SEP = re.compile(rf"{_},{_}")
_SEP = re.compile(rf"{_}::{_}")
_TAIL = re.compile(rf"nil{_}\){_}\Z")
_ARGUMENT = re.compile(rf"{_}({_ARG}){_}(,?)")


def _arguments(text: str, start: int, end: int) -> tuple[float | str, ...]:
    out: list[float | str] = []
    pos = start
    while pos < end:
        m = _ARGUMENT.match(text, pos, end)
        if m is None:  # only a gap is left
            break
        tok = m.group(1)
        out.append(string(tok, m.start(1)) if tok[0] == '"' else number(tok, m.start(1)))
        pos = m.end()
    return tuple(out)


class Deferred(NamedTuple):
    """Where the fast path gave up, after at least one whole vertex and its ",".

    Everything before `offset` is well formed, so lark need only read the rest
    to find the error: `prefix` puts its parser in the same state.
    """

    offset: int
    prefix: str


_AFTER_SEPARATOR = "P(V(0, end),"  # next: a vertex or nil
_AFTER_VERTEX = "P(V(0, end), V(0, end)"  # next: "::"


def fast_parse(text: str) -> tuple[Program, array[int]] | None:
    """The program and its offsets, or None when lark should read this text."""
    result = fast_parse_or_defer(text)
    return None if result is None or isinstance(result, Deferred) else result


def fast_parse_or_defer(text: str) -> tuple[Program, array[int]] | Deferred | None:
    try:
        return _parse(text)
    except _Reject:
        return None


def _parse(text: str) -> tuple[Program, array[int]] | Deferred | None:
    head = _HEAD.match(text)
    if head is None:
        return None
    pos = head.end()
    cache = CallCache()
    seen: dict[tuple[str, str], Call] = {}
    vertices: list[Vertex] = []
    offsets: array[int] = array("q")
    vertex_match = _VERTEX.match
    first = True
    while True:
        if not first:
            tail = _TAIL.match(text, pos)
            if tail is not None:
                break
        m = vertex_match(text, pos)
        if m is None:
            return None if first else Deferred(pos, _AFTER_SEPARATOR)
        try:
            content, row = _content(text, m, seen, cache)
        except _Reject:
            return None if first else Deferred(pos, _AFTER_SEPARATOR)
        vertices.append(Vertex.model_construct(id=int(m.group("id")), content=content))
        offsets.extend(row)
        sep = (_FIRST_SEP if first else _SEP).match(text, m.end())
        if sep is None:
            return None if first else Deferred(m.end(), _AFTER_VERTEX)
        pos = sep.end()
        first = False
    assert len(offsets) == SLOTS * len(vertices)
    return Program.model_construct(vertices=tuple(vertices)), offsets


def _content(text: str, m: re.Match[str], seen: dict[tuple[str, str], Call],
             cache: CallCache) -> tuple[Do | DoUntil | If | GoTo | End, list[int]]:
    """A matched vertex's content and its offsets row."""
    a, aargs, u, uargs, then, c, cargs, ithen, ielse, goto, end = m.group(
        "a", "aargs", "u", "uargs", "then", "c", "cargs", "ithen", "ielse", "goto", "end")
    content: Do | DoUntil | If | GoTo | End
    row = [m.start(), m.start("id"), -1, -1, -1, -1]
    if a is not None:
        action = seen.get((a, aargs))
        if action is None:
            action = seen[(a, aargs)] = cache.get(a, _arguments(text, m.start("aargs"), m.end("aargs")))
        row[2], row[4] = m.start("then"), m.start("a")
        if u is None:
            content = Do.model_construct(action=action, then=int(then))
        else:
            until = seen.get((u, uargs))
            if until is None:
                until = seen[(u, uargs)] = cache.get(u, _arguments(text, m.start("uargs"), m.end("uargs")))
            row[5] = m.start("u")
            content = DoUntil.model_construct(action=action, until=until, then=int(then))
    elif c is not None:
        condition = seen.get((c, cargs))
        if condition is None:
            condition = seen[(c, cargs)] = cache.get(c, _arguments(text, m.start("cargs"), m.end("cargs")))
        row[2], row[3], row[4] = m.start("ithen"), m.start("ielse"), m.start("c")
        content = If.model_construct(condition=condition, then=int(ithen), orelse=int(ielse))
    elif goto is not None:
        row[2] = m.start("goto")
        content = GoTo.model_construct(target=int(goto))
    else:
        assert end is not None
        content = End.model_construct()
    return content, row
