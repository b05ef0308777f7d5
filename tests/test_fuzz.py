"""Fuzzing the language layer: bad input gives an IGLError with a position, and nothing else.

The parser (`parse_source`) and the checker (`statics.check` against the
TurtleBot signature) are fed random text, grammar-biased ASCII, mutations of
valid programs and random bytes.  Whatever happens, the only exception is
`IGLError`, and its first diagnostic points at a real line and column of the
text.  Then the big inputs: a program text is data and never code, a 1 MB
string literal parses, and a million-vertex program parses and checks without
recursion (and, with a syntax error at its end, fails at the right line).
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st
from strategies import GRAMMAR_CHARS, GRAMMAR_TOKENS, mutated, valid_programs

from interpreter._fastpath import fast_parse
from interpreter.ast import GoTo
from interpreter.diagnostics import Diagnostic, IGLError
from interpreter.dynamics import Machine
from interpreter.printer import format_number, print_program
from interpreter.signature import turtlebot
from interpreter.statics import check, require_valid
from interpreter.syntax import encode_string, parse, parse_source, parse_with_lark, read_text

SETTINGS = settings(deadline=None, max_examples=200,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
                    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink])


def assert_points_into(d: Diagnostic, text: str) -> None:
    """A diagnostic's position is a real place in `text` (one past the end of a line allowed)."""
    assert d.position is not None, d
    assert d.position.line >= 1 and d.position.column >= 1, d
    lines = text.split("\n")
    assert d.position.line <= len(lines), (d, len(lines))
    assert d.position.column <= len(lines[d.position.line - 1]) + 1, d
    d.render(text)  # the excerpt under the message must not crash either


def parse_and_check(text: str) -> None:
    """Parse, then check: only IGLError may escape, and every diagnostic has a position."""
    try:
        parsed = parse_source(text)
    except IGLError as err:
        assert err.diagnostics, "an IGLError without diagnostics"
        assert_points_into(err.diagnostics[0], text)
        assert err.diagnostics[0].severity == "error"
        str(err)
        return
    result = check(parsed.program, turtlebot(), parsed.source_map)
    for d in result.diagnostics:
        assert_points_into(d, text)
    try:
        require_valid(parsed.program, turtlebot(), parsed.source_map, text)
    except IGLError as err:
        assert not result.ok
        assert_points_into(err.diagnostics[0], text)
    else:
        assert result.ok


COFFEE = """P(V(1, do Say("I will get you coffee") then 2),
V(2, do Navigate("kitchen") until Stop(0.5, "kitchen") then 3)
::V(3, if Visible("coffee") then 4 else 5)
::V(4, do Photo() then 6)
::V(5, do Move(0, 0, 1.57, 0.2, 0.5) until Obstacle(0.3) then 3)
::V(6, end)
::nil)
"""


def test_the_seed_program_is_valid() -> None:
    """The mutation seed below must itself be a valid, well-typed program."""
    parsed = parse_source(COFFEE)
    assert check(parsed.program, turtlebot(), parsed.source_map).diagnostics == []


@settings(SETTINGS, max_examples=1000)
@given(st.text(max_size=200))
@example("")
@example("P(")
@example("P(V(1, end),\n")
@example('P(V(1, do Say("a\\q") then 1), nil)')
@example("P(V(1, do Move(1e999, 0, 0, 0.5, 0.5) then 1), nil)")
@example("P(V(1.5, end), nil)")
@example("P(V(1, goto 2), nil)")
@example('P(V(1, do Say("unterminated) then 1), nil)')
def test_random_text(text: str) -> None:
    parse_and_check(text)


@settings(SETTINGS, max_examples=1000)
@given(st.one_of(
    st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=126), max_size=120),
    st.text(alphabet=st.sampled_from(GRAMMAR_CHARS), max_size=120),
    st.lists(st.sampled_from(GRAMMAR_TOKENS), max_size=50).map(" ".join),
))
def test_grammar_biased_ascii(text: str) -> None:
    parse_and_check(text)


@SETTINGS
@given(st.data())
def test_mutated_valid_programs(data: st.DataObject) -> None:
    seed = data.draw(st.one_of(st.just(COFFEE), valid_programs(max_vertices=6).map(print_program)))
    parse_and_check(data.draw(mutated(seed, max_edits=5)))


@SETTINGS
@given(st.lists(st.sampled_from(["Move", "Say", "Photo", "Navigate", "Face", "Wait",
                                 "Stop", "Visible", "Obstacle", "Told", "Asked", "Nope"]), min_size=1, max_size=6),
       st.lists(st.one_of(st.floats(), st.text(max_size=5)), max_size=6))
def test_checker_on_badly_typed_calls(names: list[str], args: list[float | str]) -> None:
    """Calls of known names with wrong arities, types, ranges (also inf/nan): diagnostics, not crashes."""
    def literal(a: float | str) -> str:
        return encode_string(a) if isinstance(a, str) else format_number(a)  # inf and nan come out as names

    arg_text = ", ".join(literal(a) for a in args)
    vertices = [f"V({i}, do {n}({arg_text}) until {n}({arg_text}) then {i + 1})" for i, n in enumerate(names)]
    text = "P(" + vertices[0] + ",\n" + "".join(v + "\n::" for v in vertices[1:]) + f"V({len(names)}, end)\n::nil)"
    parse_and_check(text)


def test_random_bytes(tmp_path_factory: pytest.TempPathFactory) -> None:
    directory = tmp_path_factory.mktemp("bytes")

    @SETTINGS
    @given(st.one_of(
        st.binary(max_size=300),
        st.tuples(st.integers(0, len(COFFEE)), st.binary(min_size=1, max_size=4)).map(
            lambda t: COFFEE.encode()[:t[0]] + t[1] + COFFEE.encode()[t[0]:]),
    ))
    def one(data: bytes) -> None:
        path = directory / "program.ig"
        path.write_bytes(data)
        body = data.removeprefix(b"\xef\xbb\xbf")  # a byte-order mark is dropped, not read as a character
        try:
            expected: str | None = body.decode("utf-8")
        except UnicodeDecodeError as bad:
            expected = None
            good = body[:bad.start].decode("utf-8")
            where = (good.count("\n") + 1, len(good) - (good.rfind("\n") + 1) + 1)
        try:
            text = read_text(path)
        except IGLError as err:
            assert expected is None
            position = err.diagnostics[0].position
            assert err.diagnostics[0].code == "syntax.encoding"
            assert position is not None and (position.line, position.column) == where
            return
        assert text == expected
        parse_and_check(text)

    one()


def test_read_text_points_at_the_bad_byte(tmp_path: Path) -> None:
    path = tmp_path / "bad.ig"
    path.write_bytes(b"P(V(1, end),\n  nil\xff)")
    with pytest.raises(IGLError) as info:
        read_text(path)
    position = info.value.diagnostics[0].position
    assert position is not None and (position.line, position.column) == (2, 6)


# ---------------------------------------------------------------------------
# A program is data, never code


@pytest.mark.parametrize("code", [
    "__import__('os').system('touch {marker}')",
    '__import__("os").system("touch {marker}")',
    '"); __import__("os").system("touch {marker}"); ("',
    "\\\"); __import__('os').system('touch {marker}') #",
])
def test_a_string_holding_python_stays_text(tmp_path: Path, code: str) -> None:
    marker = tmp_path / "pwned"
    code = code.format(marker=marker)
    text = f"P(V(1, do Say({encode_string(code)}) then 2),\nV(2, end)\n::nil)\n"
    for program in (parse_source(text).program, parse_with_lark(text).program):
        action = program.start.content.action  # type: ignore[union-attr]
        assert action.args == (code,)
    assert fast_parse(text) is not None
    parsed = parse_source(text)
    assert check(parsed.program, turtlebot(), parsed.source_map).ok
    final, _ = Machine(parsed.program).final(Machine(parsed.program).initial())
    assert final.done()[0].args == (code,)
    assert not marker.exists()


def test_a_one_megabyte_string_literal_parses() -> None:
    body = ('ab\\"c\\\\d\\ne\\tf ' * 75_000)[:1_000_000]
    body = body.rstrip("\\")  # do not end the literal inside an escape
    text = f'P(V(1, do Say("{body}") then 2),\nV(2, end)\n::nil)\n'
    expected = body.replace('\\"', '"').replace("\\\\", "\x00").replace("\\n", "\n").replace("\\t", "\t")
    expected = expected.replace("\x00", "\\")
    start = time.process_time()  # CPU time: what the parser costs, however busy the machine is
    program = parse(text)
    elapsed = time.process_time() - start
    assert program.start.content.action.args == (expected,)  # type: ignore[union-attr]
    assert parse_with_lark(text).program == program
    assert elapsed < 10, f"parsing a 1 MB string took {elapsed:.1f} s of CPU"


# ---------------------------------------------------------------------------
# Numbers that are too big for Python's int() or too slow for a backtracking regex


@pytest.mark.parametrize("text", [
    "P(V(" + "1" * 5000 + ", end), nil)",
    "P(V(1, goto " + "1" * 5000 + "), nil)",
    "P(V(1, goto " + "1" * 5000 + "), nil",  # and a syntax error after it
    "P(V(1, do Say(" + "1" * 5000 + ") then 1), nil)",
])
def test_huge_numbers_give_an_igl_error_or_a_program(text: str) -> None:
    """An id of more than 4300 digits exceeds int()'s default limit: that must not leak a ValueError."""
    parse_and_check(text)


def test_a_long_number_before_a_syntax_error_is_rejected_quickly() -> None:
    """The fast path must defer in linear time: a 100,000-digit argument followed by a typo.

    Run in a child process with a timeout so that a quadratic regex cannot hang the suite; "quickly" is
    the child's own CPU time for the parse, which a busy machine does not stretch as it does the wall clock.
    """
    script = (
        "import time\n"
        "from interpreter.syntax import parse_source\n"
        "from interpreter.diagnostics import IGLError\n"
        "text = 'P(V(1, do Wait(' + '1' * 100_000 + 'x) then 1), nil)'\n"
        "start = time.process_time()\n"
        "try:\n    parse_source(text)\nexcept IGLError as e:\n    print(e.diagnostics[0].position)\n"
        "print('cpu', time.process_time() - start)\n"
    )
    try:
        done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                              cwd=Path(__file__).resolve().parent.parent)
    except subprocess.TimeoutExpired:
        pytest.fail("rejecting a 100,000-digit number followed by a typo did not end in 300 s")
    assert done.returncode == 0, done.stderr
    assert "Position(line=1, column=100016)" in done.stdout
    cpu = float(done.stdout.split("cpu")[-1])
    assert cpu < 10, f"rejecting a 100,000-digit number followed by a typo took {cpu:.1f} s of CPU"


# ---------------------------------------------------------------------------
# A million vertices

MILLION = 1_000_000


def chain(n: int, last: str = "end") -> str:
    """P(V(0, goto 1), V(1, goto 2) :: ... :: V(n-1, last) :: nil), one vertex a line."""
    lines = ["P(V(0, goto 1),"]
    lines += [("" if i == 1 else "::") + f"V({i}, goto {i + 1})" for i in range(1, n - 1)]
    lines += [f"::V({n - 1}, {last})", "::nil)"]
    return "\n".join(lines) + "\n"


@pytest.mark.slow
def test_a_million_vertex_program_parses_and_checks() -> None:
    text = chain(MILLION)
    start = time.perf_counter()
    parsed = parse_source(text)
    parsed_at = time.perf_counter()
    result = check(parsed.program, turtlebot(), parsed.source_map)
    checked_at = time.perf_counter()
    assert len(parsed.program) == MILLION
    assert parsed.program.vertices[-2].content == GoTo(target=MILLION - 1)
    assert result.diagnostics == []
    final, steps = Machine(parsed.program).final(Machine(parsed.program).initial())
    assert steps == MILLION - 1 and final.vertex == MILLION - 1
    print(f"1M vertices: parse {parsed_at - start:.1f} s, check {checked_at - parsed_at:.1f} s")


@pytest.mark.slow
def test_a_million_vertex_program_with_a_syntax_error_at_the_end() -> None:
    text = chain(MILLION, last="edn")
    start = time.perf_counter()
    with pytest.raises(IGLError) as info:
        parse_source(text)
    elapsed = time.perf_counter() - start
    position = info.value.diagnostics[0].position
    # line 1 is P(V(0, ...), line k+1 is vertex k; the typo is in the last vertex, after "::V(999999, ".
    assert position is not None and (position.line, position.column) == (MILLION, len(f"::V({MILLION - 1}, ") + 1)
    assert "edn" in info.value.diagnostics[0].message
    print(f"1M vertices with a syntax error at the end: {elapsed:.1f} s")
