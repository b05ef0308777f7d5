"""The grammar and parser: the paper's syntax exactly, and errors a person can act on."""

from __future__ import annotations

from pathlib import Path

import pytest
from paths import PROGRAMS

from interpreter.ast import Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from interpreter.diagnostics import IGLError
from interpreter.syntax import decode_string, encode_string, parse, parse_source, parse_with_lark


def test_the_papers_get_coffee_program_parses_verbatim() -> None:
    p = parse((PROGRAMS / "getcoffee.ig").read_text())
    assert [v.id for v in p] == list(range(1, 9))
    assert p.start.content == DoUntil(action=Call(name="Move", args=(5.0, 0.0, 0.0, 0.5, 0.5)),
                                      until=Call(name="Stop", args=(0.1, "landmark[1]")), then=2)
    assert p.vertices[4].content == If(condition=Call(name="Visible", args=("landmark[3]",)), then=6, orelse=7)
    assert p.vertices[5].content == Do(action=Call(name="Say", args=("Can I get a coffee please?",)), then=8)
    assert p.vertices[7].content == End()


def test_hello_world_and_the_single_vertex_form() -> None:
    assert parse('P(V(1, do Say("Hello world!") then 2), V(2, end)::nil)') == Program(vertices=(
        Vertex(id=1, content=Do(action=Call(name="Say", args=("Hello world!",)), then=2)),
        Vertex(id=2, content=End())))
    assert len(parse('P(V(1, do Say("Hello world!") then 2), nil)')) == 1  # parses; the statics reject it


def test_free_whitespace_newlines_and_comments() -> None:
    text = """
    # a comment before
    P (  V ( 1 ,   # the start
             goto 2 ) ,
       V(2,end)   :: nil )   # trailing
    """
    assert parse(text) == parse("P(V(1, goto 2), V(2, end)::nil)")


@pytest.mark.parametrize(("literal", "value"), [
    ("5", 5.0), ("-1.57", -1.57), ("+2", 2.0), ("0.5", 0.5), (".5", 0.5), ("5.", 5.0),
    ("1e3", 1000.0), ("-2.5E-2", -0.025), ("1e+2", 100.0),
])
def test_numbers_with_sign_decimals_and_exponent(literal: str, value: float) -> None:
    p = parse(f"P(V(1, do Wait({literal}) then 2), V(2, end)::nil)")
    assert p.start.content.action.args == (value,)  # type: ignore[union-attr]


def test_zero_argument_calls() -> None:
    assert parse("P(V(1, do Photo() then 2), V(2, end)::nil)").start.content.action == Call(name="Photo")  # type: ignore[union-attr]


@pytest.mark.parametrize(("literal", "text"), [
    (r'"plain"', "plain"), (r'"say \"hi\""', 'say "hi"'), (r'"back\\slash"', "back\\slash"),
    (r'"two\nlines"', "two\nlines"), (r'"tab\there"', "tab\there"), (r'""', ""),
])
def test_string_escapes_are_decoded_by_our_own_code(literal: str, text: str) -> None:
    assert decode_string(literal) == text
    assert decode_string(encode_string(text)) == text
    assert parse(f"P(V(1, do Say({literal}) then 2), V(2, end)::nil)").start.content.action.args == (text,)  # type: ignore[union-attr]


def test_a_string_holding_python_stays_text(tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    code = f"__import__('os').system('touch {marker}')"
    p = parse(f'P(V(1, do Say("{code}") then 2), V(2, end)::nil)')
    assert p.start.content.action.args == (code,)  # type: ignore[union-attr]
    assert not marker.exists()


def error_of(text: str) -> IGLError:
    with pytest.raises(IGLError) as info:
        parse_source(text, "prog.ig")
    return info.value


def test_a_fractional_vertex_id_is_an_error_that_says_so() -> None:
    err = error_of("P(V(1.5, end), nil)")
    d = err.diagnostics[0]
    assert "vertex ids are non-negative whole numbers" in d.message and "1.5" in d.message
    assert (d.position.line, d.position.column) == (1, 5)  # type: ignore[union-attr]


def test_errors_show_file_line_column_and_a_caret() -> None:
    err = error_of('P(V(1, do Say("hi") then 2),\n  V(2, ends)::nil)')
    rendered = err.render()
    assert rendered.splitlines()[0].startswith("prog.ig:2:8: error: unexpected ends")
    assert "    2 |   V(2, ends)::nil)" in rendered
    caret = rendered.splitlines()[2]
    assert caret.index("^") == rendered.splitlines()[1].index("ends")


@pytest.mark.parametrize(("text", "message", "column"), [
    ('P(V(1, do Say("unterminated) then 2), nil)', "unterminated string", 15),
    ('P(V(1, do Say("bad \\q") then 2), nil)', 'unknown escape "\\q"', 20),
    ("P(V(1, do Wait(1e999) then 2), nil)", "too large", 16),
    ("P(V(1, end)", "ends too early", 12),
    ("", "ends too early", 1),
    ("P(V(1, end) nil)", 'expected ","', 13),
    ("P(V(1, do then 2), nil)", "unexpected then", 11),
    ("P(V(1, end), V(2, end) nil)", 'expected "::"', 24),
    ("P(V(1, end), nil) extra", "unexpected extra", 19),
    ("P(V(1, end), nil) @", "unexpected character '@'", 19),
])
def test_syntax_errors_name_what_and_where(text: str, message: str, column: int) -> None:
    d = error_of(text).diagnostics[0]
    assert message in d.message
    assert d.position is not None and d.position.column == column


def test_keywords_are_not_call_names() -> None:
    assert "unexpected" in error_of("P(V(1, do end() then 2), V(2, end)::nil)").diagnostics[0].message


def test_the_fast_path_and_lark_agree_on_the_corpus_programs() -> None:
    for path in PROGRAMS.glob("*.ig"):
        text = path.read_text()
        try:
            ref = parse_with_lark(text)
        except IGLError as err:  # a program with a syntax error: both readers give lark's error
            with pytest.raises(IGLError) as fast_err:
                parse_source(text)
            assert fast_err.value.render() == err.render()
            continue
        fast = parse_source(text)
        assert fast.program == ref.program
        assert list(fast.source_map.offsets) == list(ref.source_map.offsets)


def test_source_map_positions() -> None:
    text = (PROGRAMS / "getcoffee.ig").read_text()
    for parsed in (parse_source(text), parse_with_lark(text)):
        sm = parsed.source_map
        assert sm.vertex(4) == sm.position(text.index("V(5"))
        assert sm.target(4, 1) is not None and text.splitlines()[4][sm.target(4, 1).column - 1] == "7"  # type: ignore[union-attr]
        assert sm.argument(0, 1, 1) == sm.position(text.index('"landmark[1]"'))
        assert sm.argument(0, 0, 4) == sm.position(text.index("0.5)"))


def test_goto_and_if_forms() -> None:
    p = parse('P(V(1, if Obstacle(0.5) then 2 else 3), V(2, goto 3)::V(3, end)::nil)')
    assert p.vertices[1].content == GoTo(target=3)
