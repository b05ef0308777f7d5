"""Reading program text into the AST.

`grammar.lark` is the definition of the syntax, and lark's LALR parser (basic
lexer, transformer inlined so no parse tree is built) is the reference reader:
it is what every error message comes from.  Lark spends about 14 µs a token
on this machine, though, which puts a 100,000-vertex program at 40 s, so
well-formed text takes a fast path first: one compiled regular expression per
vertex (`_fastpath.py`), run by the C regex engine.  The fast path only ever
accepts or defers: on anything it does not recognise it hands the text to lark,
and a differential property test holds the two to the same language and the
same trees.

Positions are collected on the side as character offsets, in a `SourceMap`,
because the AST is position-free (see `ast.py`).  String literals are decoded
by `decode_string`, never by Python's `eval`: a program is data, not code.
"""

from __future__ import annotations

import bisect
import math
import re
from array import array
from functools import cache
from pathlib import Path
from typing import Any, NamedTuple

from lark import Lark, Token, Transformer, UnexpectedCharacters, UnexpectedEOF, UnexpectedInput
from lark.exceptions import UnexpectedToken, VisitError

from .ast import Argument, Call, Do, DoUntil, End, GoTo, If, Program, Vertex, key_problem
from .datafile import TooLarge, read_bounded
from .diagnostics import Diagnostic, IGLError, Position

GRAMMAR = Path(__file__).with_name("grammar.lark")
KEYWORDS = frozenset({"P", "V", "nil", "do", "then", "until", "if", "else", "goto", "end"})

# Per vertex, six offsets into the text (-1 where a vertex has no such part):
# the `V`, its id, up to two targets, and the names of up to two calls.  Flat,
# so a million vertices cost 48 MB.
SLOTS = 6
AT, ID, TARGET0, TARGET1, CALL0, CALL1 = range(SLOTS)


class SourceMap:
    """Where each part of each vertex was written, indexed like Program.vertices."""

    def __init__(self, text: str, offsets: array[int]) -> None:
        self.text = text
        self.offsets = offsets
        self._lines: list[int] | None = None

    def __len__(self) -> int:
        return len(self.offsets) // SLOTS

    def position(self, offset: int) -> Position:
        if self._lines is None:
            self._lines = [m.start() for m in re.finditer("\n", self.text)]
        line = bisect.bisect_left(self._lines, offset)
        start = self._lines[line - 1] + 1 if line else 0
        return Position(line + 1, offset - start + 1)

    def _at(self, index: int, slot: int) -> Position | None:
        if 0 <= index < len(self):
            offset = self.offsets[index * SLOTS + slot]
            if offset >= 0:
                return self.position(offset)
        return None

    def vertex(self, index: int) -> Position | None:
        return self._at(index, AT)

    def vertex_id(self, index: int) -> Position | None:
        return self._at(index, ID)

    def target(self, index: int, which: int) -> Position | None:
        return self._at(index, TARGET0 + which) if which < 2 else None

    def call(self, index: int, which: int) -> Position | None:
        return self._at(index, CALL0 + which) if which < 2 else None

    def argument(self, index: int, which: int, arg: int) -> Position | None:
        """Argument positions are found again on demand: they are only needed for messages."""
        if which < 2 and 0 <= index < len(self):
            name = self.offsets[index * SLOTS + CALL0 + which]
            if name >= 0:
                offsets = _argument_offsets(self.text, name)
                if arg < len(offsets):
                    return self.position(offsets[arg])
        return self.call(index, which)


GAP = r"(?:[ \t\f\r\n]|\#[^\n]*)*+"  # lark's WS and COMMENT, never backtracked into
# The grammar's NUMBER, written so that a regex engine cannot try the digits of
# one long number in many ways when what follows fails (possessive quantifiers).
NUMBER = r"[+-]?+(?:\d++(?:\.\d*+)?+|\.\d++)(?:[eE][+-]?+\d++)?+"
MAX_ID_DIGITS = 18
STRING = r'"(?:[^"\\\n]|\\.)*"'
NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_CALL_OPEN = re.compile(NAME + GAP + r"\(")
_LIST = r"\[" + GAP + f"(?:{STRING}" + GAP + r",?" + GAP + r")*+\]"
_ARGUMENT = re.compile(GAP + f"({NUMBER}|{STRING}|{_LIST})" + GAP + r"(,?)")


def _argument_offsets(text: str, name: int) -> list[int]:
    """The offsets of a call's arguments, given the offset of its name."""
    m = _CALL_OPEN.match(text, name)
    if m is None:
        return []
    out = []
    pos = m.end()
    while (m := _ARGUMENT.match(text, pos)) is not None:
        out.append(m.start(1))
        pos = m.end()
        if not m.group(2):
            break
    return out


class Parsed(NamedTuple):
    program: Program
    source_map: SourceMap
    text: str
    filename: str


_ESCAPES = {'"': '"', "\\": "\\", "n": "\n", "t": "\t"}
_ESCAPE = re.compile(r"\\(u[0-9A-Fa-f]{4}|U[0-9A-Fa-f]{8}|.)", re.DOTALL)


class _BadEscape(Exception):
    def __init__(self, offset: int, char: str) -> None:
        self.offset = offset
        self.char = char


def decode_string(literal: str, offset: int = 0) -> str:
    """Turn the literal `"a \\"b\\" c"` into the text `a "b" c`.

    Only the escapes of the language are known; anything else is an error at
    its own offset (`offset` is the literal's), so a typo never silently
    becomes different text.
    """
    body = literal[1:-1]
    if "\\" not in body:
        return body

    def one(m: re.Match[str]) -> str:
        code = m.group(1)
        if len(code) > 1 and int(code[1:], 16) <= 0x10FFFF:  # \u001b, \U0001f600: any character, by number
            return chr(int(code[1:], 16))
        try:
            return _ESCAPES[code]
        except KeyError:
            raise _BadEscape(offset + 1 + m.start(), m.group(1)) from None

    return _ESCAPE.sub(one, body)


def encode_string(text: str) -> str:
    """The inverse of `decode_string`: a literal that reads back as `text`.

    A character a terminal would act on (ESC, a form feed, U+2028, a lone CR) is written as a
    numbered escape, so printing a program never changes the screen or the title.
    """
    out = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
    return '"' + (_UNPRINTABLE.sub(_numbered, out) if _UNPRINTABLE.search(out) else out) + '"'


_UNPRINTABLE = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u2028\u2029\u200b-\u200f\u202a-\u202e\u2066-\u2069\ufeff]")


def _numbered(m: re.Match[str]) -> str:
    return f"\\u{ord(m.group(0)):04x}"


def visible(text: str) -> str:
    """`text` with every character a terminal would act on shown as its escape (for logs and messages)."""
    return _UNPRINTABLE.sub(_numbered, text) if _UNPRINTABLE.search(text) else text


class _Reject(Exception):
    """A problem found while building the AST, with its offset: the message is made later."""

    def __init__(self, code: str, message: str, offset: int) -> None:
        self.code = code
        self.message = message
        self.offset = offset


def _short(text: str) -> str:
    return text if len(text) <= 24 else text[:20] + "…"


def number(text: str, offset: int) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise _Reject("syntax.number", f"the number {_short(text)} is too large", offset)
    return value


def string(text: str, offset: int) -> str:
    try:
        return decode_string(text, offset)
    except _BadEscape as err:
        raise _Reject("syntax.escape",
                      f'unknown escape "\\{err.char}" in a string (known: \\" \\\\ \\n \\t)', err.offset) from None


class CallCache:
    """Identical calls share one frozen node: a chain of a million `Move(1, 0, 0, 0.5, 0.5)` holds one."""

    def __init__(self) -> None:
        self._calls: dict[tuple[str, tuple[Argument, ...]], Call] = {}

    def get(self, name: str, args: tuple[Argument, ...]) -> Call:
        key = (name, args)
        call = self._calls.get(key)
        if call is None:
            call = self._calls[key] = Call.model_construct(name=name, args=args)
        return call


class _Build(Transformer[Token, object]):
    """Parse-tree callbacks, run inline by lark's LALR parser, bottom-up and left to right.

    Because LALR reduces vertices in program order, the offsets gathered for
    the k-th reduced vertex belong to the k-th vertex of the program.
    """

    def __init__(self) -> None:
        super().__init__(visit_tokens=False)
        self.reset()

    def reset(self) -> None:
        self.offsets: array[int] = array("q")
        self._ids: list[int] = []
        self._calls: list[int] = []
        self.cache = CallCache()

    def vertex_id(self, children: list[Token]) -> int:
        tok = children[0]
        if not tok.value.isdigit():
            raise _Reject("syntax.vertex_id", f"vertex ids are non-negative whole numbers, not {_short(tok.value)}",
                          tok.start_pos or 0)
        digits = tok.value.lstrip("0") or "0"  # leading zeros count neither here nor for int()'s limit
        if len(digits) > MAX_ID_DIGITS:
            raise _Reject("syntax.vertex_id", f"vertex id {_short(tok.value)} is too large "
                          f"(at most {MAX_ID_DIGITS} digits)", tok.start_pos or 0)
        self._ids.append(tok.start_pos or 0)
        return int(digits)

    def call(self, children: list[Any]) -> Call:
        name, *args = children
        values = tuple(t if isinstance(t, tuple) else
                       string(t.value, t.start_pos or 0) if t.type == "STRING" else number(t.value, t.start_pos or 0)
                       for t in args)
        self._calls.append(name.start_pos or 0)
        return self.cache.get(name.value, values)

    def choices(self, children: list[Token | None]) -> tuple[str, ...]:
        return tuple(string(t.value, t.start_pos or 0) for t in children if t is not None)

    def do(self, c: list[Any]) -> Do:
        return Do.model_construct(action=c[0], then=c[1])

    def do_keep(self, c: list[Any]) -> Do:
        action, key, then = c
        text = string(key.value, key.start_pos or 0)
        problem = key_problem(text)
        if problem:
            raise _Reject("syntax.key", f"{_short(text)!r} cannot be a memory key: {problem}", key.start_pos or 0)
        return Do.model_construct(action=action, then=then, keep=text)

    def do_until(self, c: list[Any]) -> DoUntil:
        return DoUntil.model_construct(action=c[0], until=c[1], then=c[2])

    def if_(self, c: list[Any]) -> If:
        return If.model_construct(condition=c[0], then=c[1], orelse=c[2])

    def goto(self, c: list[Any]) -> GoTo:
        return GoTo.model_construct(target=c[0])

    def end(self, c: list[Any]) -> End:
        return End.model_construct()

    def vertex(self, c: list[Any]) -> Vertex:
        at, vid, content = c
        ids, calls = self._ids, self._calls
        # The vertex's own id was the first id reduced inside it; the rest are targets.
        row = [at.start_pos or 0, ids[0], -1, -1, -1, -1]
        row[TARGET0:TARGET0 + len(ids) - 1] = ids[1:]
        row[CALL0:CALL0 + len(calls)] = calls
        self.offsets.extend(row[:SLOTS])
        self._ids, self._calls = [], []
        return Vertex.model_construct(id=vid, content=content)

    def vertices(self, c: list[Vertex]) -> list[Vertex]:
        return c

    def program(self, c: list[Any]) -> Program:
        start, rest = c
        rest.insert(0, start)
        return Program.model_construct(vertices=tuple(rest))


@cache
def _lark() -> tuple[Lark, _Build]:
    build = _Build()
    lark = Lark(GRAMMAR.read_text(), start="program", parser="lalr", lexer="basic",
                transformer=build, maybe_placeholders=False, propagate_positions=False)
    return lark, build


_EXPECTED_NAMES = {
    "LPAR": '"("', "RPAR": '")"', "COMMA": '","', "__ANON_0": '"::"', "NIL": "nil",
    "NUMBER": "a number", "STRING": "a string", "NAME": "a name", "VERTEX": '"V"',
    "DO": "do", "THEN": "then", "UNTIL": "until", "IF": "if", "ELSE": "else",
    "GOTO": "goto", "END": "end", "P": '"P"', "$END": "the end of the text",
    "LSQB": '"["', "RSQB": '"]"', "__ANON_1": '"->"',
}


def _expected(names: Any) -> str:
    shown = sorted({_EXPECTED_NAMES.get(str(n), str(n).lower()) for n in names})
    if not shown:
        return "nothing more"
    return ", ".join(shown[:-1]) + (" or " if len(shown) > 1 else "") + shown[-1]


def _syntax_error(err: UnexpectedInput, text: str) -> tuple[str, int]:
    """A message and an offset for lark's complaint."""
    offset = getattr(err, "pos_in_stream", None) or 0
    if isinstance(err, UnexpectedCharacters):
        ch = text[offset] if offset < len(text) else ""
        if ch == '"':
            return "unterminated string (a string ends with \" on the same line)", offset
        return f"unexpected character {ch!r}", offset
    if isinstance(err, UnexpectedEOF):
        return f"the program ends too early: expected {_expected(err.expected)}", len(text)
    if isinstance(err, UnexpectedToken):
        tok = err.token
        expected = getattr(err, "accepts", None) or err.expected
        if tok.type == "$END":
            return f"the program ends too early: expected {_expected(expected)}", len(text)
        shown = tok.value if len(tok.value) <= 40 else tok.value[:37] + "..."
        return f"unexpected {shown}: expected {_expected(expected)}", tok.start_pos or offset
    return str(err), offset  # pragma: no cover - lark has no other kinds today


def _error(code: str, message: str, offset: int, text: str, filename: str) -> IGLError:
    position = SourceMap(text, array("q")).position(offset)
    return IGLError(Diagnostic("error", code, message, position), text, filename)


class _LarkFailure(NamedTuple):
    code: str
    message: str
    offset: int


def _lark_read(text: str) -> tuple[Program, array[int]] | _LarkFailure:
    lark, build = _lark()
    build.reset()
    try:
        program = lark.parse(text)
    except UnexpectedInput as err:
        message, offset = _syntax_error(err, text)
        return _LarkFailure("syntax", message, offset)
    except _Reject as err:
        return _LarkFailure(err.code, err.message, err.offset)
    except VisitError as err:  # lark wraps a callback's exception on some paths
        if isinstance(err.orig_exc, _Reject):
            e = err.orig_exc
            return _LarkFailure(e.code, e.message, e.offset)
        raise
    assert isinstance(program, Program)
    return program, build.offsets


def parse_with_lark(text: str, filename: str = "<input>") -> Parsed:
    """The reference reader: lark and the grammar file, with an error for anything wrong."""
    result = _lark_read(text)
    if isinstance(result, _LarkFailure):
        raise _error(result.code, result.message, result.offset, text, filename)
    return Parsed(result[0], SourceMap(text, result[1]), text, filename)


def parse_source(text: str, filename: str = "<input>") -> Parsed:
    """Parse program text; raise `IGLError` with a position on any syntax error.

    When the fast path gives up deep in a long text, lark reads only the rest,
    after a stand-in prefix that leaves its parser in the same state, so the
    error in a million-vertex program costs seconds, not minutes.  Should lark
    accept that rest (the fast path deferred on something valid), the whole
    text is read by lark after all.
    """
    from ._fastpath import Deferred, fast_parse_or_defer

    text = text.removeprefix("\ufeff")  # a byte-order mark is the editor's, not the program's
    fast = fast_parse_or_defer(text)
    if isinstance(fast, Deferred):
        rest = _lark_read(fast.prefix + text[fast.offset:])
        if isinstance(rest, _LarkFailure):
            offset = max(rest.offset - len(fast.prefix), 0) + fast.offset
            raise _error(rest.code, rest.message, offset, text, filename)
    elif fast is not None:
        program, offsets = fast
        return Parsed(program, SourceMap(text, offsets), text, filename)
    return parse_with_lark(text, filename)


def parse(text: str, filename: str = "<input>") -> Program:
    return parse_source(text, filename).program


MAX_PROGRAM_BYTES = 256 * 2**20  # ten times the largest program the benchmarks build


def read_text(path: str | Path) -> str:
    """A program file's text; undecodable bytes become an error with a position."""
    try:
        data = read_bounded(path, MAX_PROGRAM_BYTES)
    except TooLarge as err:
        raise _error("syntax.size", str(err).split(": ", 1)[1], 0, "", str(path)) from None
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]  # a byte-order mark some editors write: not part of the program
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        good = data[: err.start].decode("utf-8")
        raise _error("syntax.encoding", f"the file is not UTF-8 text (byte 0x{data[err.start]:02x})",
                     len(good), good, str(path)) from None
