"""Memory, beyond the paper: `do a -> K then n`, `Is(K, v)`, `{…}` templates, and the judgment `remembered`.

    syntax        keeps and list arguments print and parse back; malformed keys and lists are errors with
                  a line and a column, and the parser never crashes on a mutated memory program
    statics       `remembered`: every key read is kept on every path before it, Is tests a value the key can
                  hold, groups are kept, only actions with a result are kept, one type per key; all at once
    dynamics      progress and preservation over generated well-typed memory programs and typed inputs; the
                  memory rules (keep, is-true/false, until-is-true/false); `final` against iterating `steps`
    templates     `fill` with values, count, which and each; `{{` and `}}`; a lone brace is only a character
    executor      on the fake robot: what a keep stores, the oracle for an action with no result, Is never
                  sensed, words filled before they reach the robot, `RunResult.memory`; and the executor run
                  side by side with the machine
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest
from fake_robot import FakeRobot
from hypothesis import HealthCheck, Phase, event, example, find, given, settings
from hypothesis import strategies as st
from strategies import (
    GRAMMAR_CHARS,
    GRAMMAR_TOKENS,
    KEEPERS,
    KEY_TYPES,
    is_key,
    memory_programs,
    mutated,
    trace,
    valid_programs,
    well_typed_memory_programs,
)

from interpreter.ast import Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from interpreter.behaviour import Behaviour
from interpreter.diagnostics import Diagnostic, IGLError, Position
from interpreter.dynamics import Input, Machine, as_dict, recall
from interpreter.executor import (
    ActionStarted,
    Budget,
    Event,
    Executor,
    Kept,
    RunResult,
    Waiting,
)
from interpreter.memory import Hole, TemplateError, fill, filled, has_holes, kept, parse_template, remembered, template
from interpreter.printer import print_program
from interpreter.signature import turtlebot
from interpreter.statics import check, require_valid
from interpreter.syntax import parse, parse_source, parse_with_lark

MAX_STEPS = 200
SETTINGS = settings(deadline=None, max_examples=100, suppress_health_check=[HealthCheck.too_slow],
                    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink])

MEETING = '''P(V(1, do Ask("Priya", "Can you make it?", ["yes", "no"]) -> "meeting/Priya" then 2),
V(2, if Is("meeting/Priya", "yes") then 3 else 4)
::V(3, do Say("Priya said {meeting/Priya}; {count meeting = yes} of {count meeting} can; {which meeting = no} can't; {each meeting}") then 4)
::V(4, end)
::nil)
'''  # noqa: E501 - a program line as a teacher's tools print it


def diagnose(text: str) -> list[Diagnostic]:
    parsed = parse_source(text)
    return check(parsed.program, turtlebot(), parsed.source_map).diagnostics


def at(text: str, line: int, needle: str) -> Position:
    """The position of the first `needle` on line `line` (1-based) of `text`."""
    column = text.splitlines()[line - 1].index(needle)
    return Position(line, column + 1)


# ---------------------------------------------------------------------------
# Syntax: printing and parsing keeps and lists

# The AST takes a key that starts with U+001C..U+001F (pydantic's `\s` is Unicode White_Space, which they are
# not) but the parser refuses it (Python's `\s` is str.isspace, which they are): see
# test_every_key_the_ast_admits_reads_back.  The round-trip properties leave those four out so that they fail
# for nothing else by chance.
PARSER_ONLY_SPACES = "\x1c\x1d\x1e\x1f"


def test_the_meeting_program_reads_as_written_and_prints_back() -> None:
    p = parse(MEETING)
    assert p.start.content == Do(action=Call(name="Ask", args=("Priya", "Can you make it?", ("yes", "no"))),
                                 then=2, keep="meeting/Priya")
    assert p.vertices[1].content == If(condition=Call(name="Is", args=("meeting/Priya", "yes")), then=3, orelse=4)
    assert print_program(p) == MEETING
    assert diagnose(MEETING) == []


@pytest.mark.parametrize("key", ['she said "hi"', "kit/meeting room 2", "a\\b/c d", "new\nline", "tab\tkey",
                                 "café/ключ", "x" * 200, "slash/"])
def test_a_key_with_spaces_slashes_and_escapes_reads_back(key: str) -> None:
    p = Program(vertices=(Vertex(id=1, content=Do(action=Call(name="LookFor", args=("kit",)), then=2, keep=key)),
                          Vertex(id=2, content=End())))
    text = print_program(p)
    assert parse(text) == p and parse_with_lark(text).program == p
    assert print_program(parse(text)) == text


@pytest.mark.parametrize("key", ["trailing space ", " leading", "count x", "which room", "each one"])
def test_a_key_that_could_not_be_read_back_by_a_hole_is_refused(key: str) -> None:
    """`{trailing space }` reads "trailing space", and `{count x}` is a count: such keys are refused, in the
    text and in the AST alike (so every key the AST admits reads back)."""
    with pytest.raises(IGLError) as err:
        parse(f'P(V(1, do LookFor("kit") -> "{key}" then 2), V(2, end)::nil)')
    assert err.value.diagnostics[0].code == "syntax.key"
    with pytest.raises(ValueError):
        Do(action=Call(name="LookFor", args=("kit",)), then=2, keep=key)


def test_a_keep_may_be_written_with_any_spacing_and_comments() -> None:
    loose = 'P( V(1,do LookFor( "kit" )->"kit"then 2) , V(2 , end)::nil)'
    commented = 'P(V(1, do LookFor("kit") -> # what it saw\n  "kit" then 2), V(2, end)::nil)'
    lists = 'P(V(1, do Ask("", "q", [ "a" ,"b",\n "c" ]) -> "k" then 2), V(2, end)::nil)'
    assert parse(loose) == parse(commented) == parse('P(V(1, do LookFor("kit") -> "kit" then 2), V(2, end)::nil)')
    assert parse(lists).start.content.action.args == ("", "q", ("a", "b", "c"))  # type: ignore[union-attr]
    assert parse('P(V(1, do Ask("", "q", []) -> "k" then 2), V(2, end)::nil)').start.content.action.args[2] == ()  # type: ignore[union-attr]


@SETTINGS
@given(memory_programs(exclude_first=PARSER_ONLY_SPACES))
def test_print_then_parse_is_the_identity_with_memory(p: Program) -> None:
    text = print_program(p)
    assert parse(text) == p
    assert parse_with_lark(text).program == p  # the reference reader, not only the fast path's fallback
    assert print_program(parse(text)) == text  # canonical
    assert Program.from_json(p.to_json()) == p


def test_a_key_that_no_file_can_hold_is_refused() -> None:
    # hypothesis found it on a fresh clone: a lone surrogate kept as a key could not be written as JSON
    with pytest.raises(ValueError, match="surrogate"):
        Do(action=Call(name="A"), then=0, keep="\ud800")
    assert Do(action=Call(name="A"), then=0, keep="kit/küche").keep == "kit/küche"


def test_every_key_the_ast_admits_reads_back() -> None:
    """BUG: `Do(keep="\\x1ckit")` is a valid AST (and `Program.from_json` takes it), but its printed text is
    refused: "'\\x1ckit' cannot be a memory key".  KEY_PATTERN's `\\s` means Unicode White_Space to pydantic
    and str.isspace to the parser's `re`; U+001C..U+001F are the characters where they differ."""
    refused = []
    for space in PARSER_ONLY_SPACES:
        key = space + "kit"
        if not is_key(key):  # the AST refuses it too: they agree
            continue
        p = Program(vertices=(Vertex(id=1, content=Do(action=Call(name="LookFor", args=("kit",)), then=2,
                                                      keep=key)), Vertex(id=2, content=End())))
        try:
            if parse(print_program(p)) != p:
                refused.append(key)
        except IGLError:
            refused.append(key)
    assert refused == []


BAD_KEYS = ['"{"', '"*"', '"="', '"a{b}"', '"count = 3"', '"kit*"', '"x}"', '" leading space"', '""',
            '"' + "k" * 201 + '"']


@pytest.mark.parametrize("first", [True, False], ids=["first vertex", "third line"])
@pytest.mark.parametrize("key", BAD_KEYS)
def test_a_malformed_key_is_an_error_at_the_key(key: str, first: bool) -> None:
    keep = f'do LookFor("kit") -> {key} then 3'
    text = f"P(V(1, {keep}),\nV(3, end)\n::nil)" if first else \
        f'P(V(1, do Say("hi") then 2),\nV(2, goto 4)\n::V(4, {keep})\n::V(3, end)\n::nil)'
    with pytest.raises(IGLError) as err:
        parse_source(text)
    [d] = err.value.diagnostics
    assert d.code == "syntax.key" and "cannot be a memory key" in d.message
    assert d.position == at(text, 1 if first else 3, key)


def test_a_key_of_two_hundred_characters_is_the_longest() -> None:
    ok = 'P(V(1, do LookFor("kit") -> "' + "k" * 200 + '" then 2), V(2, end)::nil)'
    assert parse(ok).start.content.keep == "k" * 200  # type: ignore[union-attr]


# A malformed list, and where the error is: the offset in the list's text of the token that is wrong.
BAD_LISTS = [('["a", ]', 6), ('["a" "b"]', 5), ("[1, 2]", 1), ("[", 1), ('["a"', 4), ('[["a"]]', 1),
             ('["a",, "b"]', 5), ("[yes, no]", 1), ('["a"] ["b"]', 6), ('["a\\q"]', 3), ('["a\n"]', 1)]


@pytest.mark.parametrize("first", [True, False], ids=["first vertex", "second line"])
@pytest.mark.parametrize(("choices", "offset"), BAD_LISTS)
def test_a_malformed_list_is_an_error_where_it_goes_wrong(choices: str, offset: int, first: bool) -> None:
    ask = f'do Ask("", "Tea or coffee?", {choices}) -> "drink" then 3'
    text = f"P(V(1, {ask}),\nV(3, end)\n::nil)" if first else \
        f'P(V(1, do Say("hi") then 2),\nV(2, {ask})\n::V(3, end)\n::nil)'
    with pytest.raises(IGLError) as err:
        parse_source(text)
    [d] = err.value.diagnostics
    assert d.code.startswith("syntax")
    line = 1 if first else 2
    start = at(text, line, choices.splitlines()[0])
    assert d.position == Position(line, start.column + offset)


SEEDS = (MEETING, '''P(V(1, do LookFor("first-aid kit") -> "kit/meeting room 2" then 2),
V(2, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 3)
::V(3, do Say("waiting") until Is("snack/Jun", "fruit") then 4)
::V(4, do Say("{which kit = yes} has a kit; {{Jun}} wants {snack/Jun}") then 5)
::V(5, end)
::nil)
''')
MEMORY_CHARS = GRAMMAR_CHARS + "->[]{}=*/"
MEMORY_TOKENS = (*GRAMMAR_TOKENS, "->", "[", "]", "[]", '["yes", "no"]', '"{"', '"*"', '"="', '"k"', '"a/b"',
                 '"{k}"', '"{count k = v}"', '"{which x}"', "Is", "Ask", "LookFor", '"\\"q\\""')


@settings(SETTINGS, max_examples=200)
@given(st.sampled_from(SEEDS).flatmap(lambda seed: mutated(seed, alphabet=MEMORY_CHARS, tokens=MEMORY_TOKENS)))
def test_the_parser_never_crashes_on_mutated_memory_programs(text: str) -> None:
    """Either a Program (which checks, and runs if it checks, without crashing) or an IGLError with a position."""
    try:
        parsed = parse_source(text)
    except IGLError as err:
        event("rejected")
        assert err.diagnostics and all(d.position is not None for d in err.diagnostics)
        assert all(d.code.startswith("syntax") for d in err.diagnostics)
        return
    event("accepted")
    assert isinstance(parsed.program, Program)
    assert parse_with_lark(text).program == parsed.program
    result = check(parsed.program, turtlebot(), parsed.source_map)
    assert all(d.position is not None for d in result.diagnostics if d.code.startswith("memory"))
    if result.ok:
        m = Machine(parsed.program)
        m.final(m.initial([True, "yes", False, "no", "fruit"] * 4), MAX_STEPS)


# ---------------------------------------------------------------------------
# Statics: the judgment `remembered`


def memory_problems(text: str) -> list[tuple[str, Position | None, int | None]]:
    return [(d.code, d.position, d.vertex) for d in diagnose(text) if d.code.startswith("memory")]


ONE_BRANCH = '''P(V(1, if Visible("door") then 2 else 3),
V(2, do LookFor("first-aid kit") -> "kit" then 3)
::V(3, if Is("kit", "yes") then 4 else 4)
::V(4, end)
::nil)'''


def test_a_key_kept_on_one_branch_only_is_not_kept_where_they_rejoin() -> None:
    assert memory_problems(ONE_BRANCH) == [("memory.undefined", at(ONE_BRANCH, 3, '"kit"'), 3)]
    [d] = [d for d in diagnose(ONE_BRANCH) if d.code == "memory.undefined"]
    assert "'kit' is tested here but not kept on every path to vertex 3" in d.message
    said = ONE_BRANCH.replace('if Is("kit", "yes") then 4 else 4', 'do Say("A kit: {kit}.") then 4')
    assert memory_problems(said) == [("memory.undefined", at(said, 3, '"A kit'), 3)]
    assert kept(parse(ONE_BRANCH)) == {1: frozenset(), 2: frozenset(), 3: frozenset(), 4: frozenset()}


def test_a_key_kept_on_both_branches_is_kept_where_they_rejoin() -> None:
    text = '''P(V(1, if Visible("door") then 2 else 5),
V(2, do LookFor("first-aid kit") -> "kit" then 3)
::V(5, do Ask("", "Is there a kit?", ["yes", "no"]) -> "kit/asked" then 6)
::V(6, do LookFor("first-aid kit") -> "kit" then 3)
::V(3, if Is("kit", "yes") then 4 else 7)
::V(7, do Say("no kit; {count kit} asked") then 4)
::V(4, end)
::nil)'''
    assert diagnose(text) == []
    before = kept(parse(text))
    assert before[3] == before[7] == before[4] == frozenset({"kit"})  # kit/asked is kept on one branch only
    assert before[6] == frozenset({"kit/asked"})


def test_a_key_kept_in_a_loop_that_may_be_skipped_is_not_kept_after_it() -> None:
    text = '''P(V(1, if Visible("door") then 2 else 3),
V(2, do LookFor("first-aid kit") -> "kit" then 1)
::V(3, do Say("{kit}") then 4)
::V(4, if Is("kit", "no") then 5 else 5)
::V(5, end)
::nil)'''
    assert memory_problems(text) == [("memory.undefined", at(text, 3, '"{kit}"'), 3),
                                     ("memory.undefined", at(text, 4, '"kit"'), 4)]


def test_a_key_kept_in_a_loop_body_that_runs_at_least_once_is_kept_after_it() -> None:
    text = '''P(V(1, do LookFor("first-aid kit") -> "kit" then 2),
V(2, if Is("kit", "yes") then 3 else 4)
::V(4, do Move(1, 0, 0, 0.5, 0.5) then 1)
::V(3, do Say("found it: {kit}") then 5)
::V(5, end)
::nil)'''
    assert diagnose(text) == []


def test_a_key_read_in_an_until_is_checked_there() -> None:
    text = '''P(V(1, if Visible("door") then 2 else 3),
V(2, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 3)
::V(3, do Say("waiting") until Is("snack/Jun", "fruit") then 4)
::V(4, end)
::nil)'''
    assert memory_problems(text) == [("memory.undefined", at(text, 3, '"snack/Jun"'), 3)]


def test_an_unknown_key_says_which_key_was_meant() -> None:
    text = '''P(V(1, do Ask("Priya", "Can you make it?", ["yes", "no"]) -> "meeting/Priya" then 2),
V(2, if Is("meeting/Pryia", "yes") then 3 else 3)
::V(3, do Say("{meeting/Priyaa} and {kitchen}") then 4)
::V(4, end)
::nil)'''
    found = [d for d in diagnose(text) if d.code.startswith("memory")]
    assert [(d.code, d.position) for d in found] == [("memory.unknown", at(text, 2, '"meeting/Pryia"')),
                                                     ("memory.unknown", at(text, 3, '"{meeting')),
                                                     ("memory.unknown", at(text, 3, '"{meeting'))]
    assert found[0].message == "no step keeps 'meeting/Pryia'; did you mean 'meeting/Priya'?"
    assert found[1].message == "no step keeps 'meeting/Priyaa'; did you mean 'meeting/Priya'?"
    assert found[2].message == "no step keeps 'kitchen'"


def test_is_tests_only_a_value_the_key_can_hold() -> None:
    text = '''P(V(1, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 2),
V(2, if Is("snack/Jun", "tea") then 3 else 3)
::V(3, if Is("snack/Jun", "not here") then 4 else 4)
::V(4, do LookFor("first-aid kit") -> "kit" then 5)
::V(5, if Is("kit", "not here") then 6 else 6)
::V(6, do Say("{count snack = crisps} {which snack = tea}") then 7)
::V(7, end)
::nil)'''
    found = [d for d in diagnose(text) if d.code.startswith("memory")]
    assert [(d.code, d.position) for d in found] == [("memory.value", at(text, 2, '"tea"')),
                                                     ("memory.value", at(text, 5, '"not here"')),
                                                     ("memory.value", at(text, 6, '"{count'))]
    assert found[0].message == "'snack/Jun' is one of fruit, crisps or not here, never 'tea'"
    assert found[1].message == "'kit' is one of yes or no, never 'not here'"  # "not here" is an Ask's only
    assert "the group 'snack' holds" in found[2].message and "never 'tea'" in found[2].message


def test_count_which_and_each_want_a_group_someone_keeps() -> None:
    text = '''P(V(1, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 2),
V(2, do Say("{count snacks}") then 3)
::V(3, do Say("{which meeting = yes}") then 4)
::V(4, do Say("{each snack/Jun}") then 5)
::V(5, do Say("{count snack} {count snack = fruit} {which snack = crisps} {each snack}") then 6)
::V(6, end)
::nil)'''
    found = [d for d in diagnose(text) if d.code.startswith("memory")]
    assert [(d.code, d.vertex) for d in found] == [("memory.unknown", 2), ("memory.unknown", 3),
                                                   ("memory.unknown", 4)]
    assert found[0].message == "no step keeps anything in the group 'snacks'; did you mean 'snack'?"
    assert found[1].message == "no step keeps anything in the group 'meeting'"
    assert found[0].position == at(text, 2, '"{count')


@pytest.mark.parametrize("action", ['Say("hello")', "Photo()", "Move(1, 0, 0, 0.5, 0.5)", 'Navigate("kitchen")'])
def test_only_an_action_with_a_result_can_be_kept(action: str) -> None:
    text = f'P(V(1, do {action} -> "said" then 2),\nV(2, end)\n::nil)'
    [d] = diagnose(text)
    assert (d.code, d.position, d.vertex) == ("memory.no_result", Position(1, 11), 1)
    assert d.message == f"{action.split('(')[0]} has no result to keep as 'said'"


def test_an_unknown_action_kept_is_a_typing_error_only() -> None:
    assert [d.code for d in diagnose('P(V(1, do Listen() -> "heard" then 2),\nV(2, end)\n::nil)')] == \
        ["typing.unknown_action"]


def test_one_key_kept_with_two_different_types_is_an_error_at_the_second() -> None:
    text = '''P(V(1, do Ask("Ann", "Tea or coffee?", ["tea", "coffee"]) -> "drink" then 2),
V(2, do Ask("Bo", "Tea or water?", ["tea", "water"]) -> "drink" then 3)
::V(3, do Ask("Cy", "Coffee or tea?", ["coffee", "tea"]) -> "drink" then 4)
::V(4, do LookFor("cup") -> "cup" then 5)
::V(5, do Ask("", "A cup?", ["yes", "no"]) -> "cup" then 6)
::V(6, end)
::nil)'''
    found = [d for d in diagnose(text) if d.code.startswith("memory")]
    assert [(d.code, d.position, d.vertex) for d in found] == [("memory.type", Position(2, 9), 2),
                                                               ("memory.type", Position(5, 11), 5)]
    assert found[0].message == ("'drink' is kept here as one of tea, water or not here, but vertex 1 keeps it as "
                                "one of tea, coffee or not here")  # the same choices in another order are fine
    assert "vertex 4 keeps it as one of yes or no" in found[1].message


def test_every_memory_error_is_reported_at_once_where_it_is_written() -> None:
    text = '''P(V(1, do Say("hello") -> "said" then 2),
V(2, do Ask("Ann", "Tea or coffee?", ["tea", "coffee"]) -> "drink" then 3)
::V(3, do Ask("Bo", "Yes or no?", ["yes", "no"]) -> "drink" then 4)
::V(4, if Is("drinks", "tea") then 5 else 5)
::V(5, if Is("drink", "water") then 6 else 7)
::V(6, do LookFor("cup") -> "cup" then 7)
::V(7, do Say("{cup} {count cups}") then 8)
::V(8, end)
::nil)'''
    parsed = parse_source(text)
    expected = [("memory.no_result", at(text, 1, "Say"), 1), ("memory.type", at(text, 3, "Ask"), 3),
                ("memory.unknown", at(text, 4, '"drinks"'), 4), ("memory.value", at(text, 5, '"water"'), 5),
                ("memory.undefined", at(text, 7, '"{cup}'), 7), ("memory.unknown", at(text, 7, '"{cup}'), 7)]
    assert [(d.code, d.position, d.vertex) for d in remembered(parsed.program, turtlebot(), parsed.source_map)] \
        == expected
    assert [(d.code, d.vertex) for d in remembered(parsed.program, turtlebot())] == \
        [(code, vertex) for code, _, vertex in expected]  # without a map: the same problems, no positions
    with pytest.raises(IGLError) as err:
        require_valid(parsed.program, turtlebot(), parsed.source_map, text, "party.ig")
    rendered = err.value.render()
    for _, position, _ in expected:
        assert f"party.ig:{position.line}:{position.column}: error:" in rendered


def test_a_program_without_memory_is_not_asked_about_it() -> None:
    text = 'P(V(1, do Say("a { b {{ c") then 2),\nV(2, if Visible("Is") then 3 else 3)\n::V(3, end)\n::nil)'
    parsed = parse_source(text)
    assert remembered(parsed.program, turtlebot(), parsed.source_map) == []


def test_an_is_with_one_argument_is_reported_once() -> None:
    """BUG (minor): `Is("kit")` is reported twice at the same position, by `well_typed` ("Is takes 2 arguments
    (Is(key, value)), not 1") and again by `remembered` ("Is takes a key and a value") with the same code."""
    text = 'P(V(1, do LookFor("kit") -> "kit" then 2),\nV(2, if Is("kit") then 3 else 4)\n::V(3, end)\n' \
           '::V(4, end)\n::nil)'
    found = diagnose(text)
    assert [(d.code, d.position) for d in found] == [("typing.arity", at(text, 2, "Is"))]


def kept_by_paths(p: Program) -> dict[int, frozenset[str]]:
    """`kept` from its definition: K is kept before n unless some path from the start reaches n without
    passing a vertex that keeps K (n itself, which has not run yet, does not count)."""
    contents = {v.id: v.content for v in p.vertices}
    writers: dict[str, set[int]] = {}
    for n, c in contents.items():
        if isinstance(c, Do) and c.keep is not None:
            writers.setdefault(c.keep, set()).add(n)

    def reach(blocked: set[int]) -> set[int]:
        seen, todo = {p.start.id}, [p.start.id]
        while todo:
            n = todo.pop()
            if n in blocked:
                continue
            for t in contents[n].targets():
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
        return seen

    reachable = reach(set())
    missing = {key: reach(ns) for key, ns in writers.items()}
    return {n: frozenset(k for k in writers if n not in missing[k]) for n in reachable}


@st.composite
def valid_programs_with_keeps(draw: st.DrawFn) -> Program:
    """A valid program of any shape with some of its `do`s keeping one of three keys."""
    p = draw(valid_programs(max_vertices=12))
    vertices = []
    for v in p.vertices:
        c = v.content
        key = draw(st.sampled_from([None, "a", "b", "c/d"])) if isinstance(c, Do) else None
        vertices.append(Vertex(id=v.id, content=c.model_copy(update={"keep": key})) if key else v)
    return Program(vertices=tuple(vertices))


@SETTINGS
@given(st.one_of(valid_programs_with_keeps(), well_typed_memory_programs()))
def test_kept_is_what_every_path_keeps(p: Program) -> None:
    assert kept(p) == kept_by_paths(p)


# ---------------------------------------------------------------------------
# Dynamics: progress and preservation over well-typed memory programs


def typed_inputs(draw: st.DrawFn, p: Program, max_inputs: int = 30, run_out: bool = True) -> list[Input]:
    """Inputs drawn as the machine asks for them: a boolean for a condition, a value of the key's type for a keep
    (for a yes/no key sometimes a boolean, which the keep rule reads as yes or no).  With `run_out` they may
    stop early, leaving the machine waiting."""
    m = Machine(p)
    budget = draw(st.one_of(st.just(max_inputs), st.integers(0, max_inputs))) if run_out else max_inputs
    inputs: list[Input] = []
    config = m.initial()
    steps = 0
    while steps < MAX_STEPS:
        step = m.steps(config)
        if step is not None:
            config, steps = step.config, steps + 1
            continue
        if not m.waiting(config) or len(inputs) >= budget:
            break
        c = m.contents[config.vertex]
        if isinstance(c, Do) and c.keep is not None:
            values: list[Input] = list(KEY_TYPES[c.keep])
            if {"yes", "no"} <= set(values):
                values += [True, False]
            inputs.append(draw(st.sampled_from(values)))
        else:
            inputs.append(draw(st.booleans()))
        config = config._replace(inputs=tuple(inputs))
    return inputs


@st.composite
def memory_runs(draw: st.DrawFn, max_inputs: int = 30, run_out: bool = True) -> tuple[Program, list[Input]]:
    p = draw(well_typed_memory_programs())
    return p, typed_inputs(draw, p, max_inputs, run_out)


@SETTINGS
@given(well_typed_memory_programs())
def test_the_generated_memory_programs_are_well_typed(p: Program) -> None:
    """The generator itself: otherwise the properties below would be about nothing."""
    result = check(p, turtlebot())
    assert result.ok, result.errors
    event("reads memory" if any(c.name == "Is" or has_holes(c) for v in p.vertices for c in _calls(v)) else
          "reads nothing")


def _calls(v: Vertex) -> tuple[Call, ...]:
    c = v.content
    return (c.action,) if isinstance(c, Do) else (c.action, c.until) if isinstance(c, DoUntil) else \
        (c.condition,) if isinstance(c, If) else ()


def test_the_generator_reaches_the_interesting_programs() -> None:
    """Reads after keeps in branches, in loops, and group templates are all drawn (find raises if not)."""
    quick = settings(max_examples=2000, database=None, phases=[Phase.generate])

    def contents(p: Program) -> dict[int, Do | DoUntil | If | GoTo | End]:
        return {v.id: v.content for v in p.vertices}

    def branch_kept_read(p: Program) -> bool:  # an Is whose key is kept by two vertices, neither the start
        writers: dict[str, int] = {}
        for n, c in contents(p).items():
            if isinstance(c, Do) and c.keep is not None and n != p.start.id:
                writers[c.keep] = writers.get(c.keep, 0) + 1
        return any(c.name == "Is" and writers.get(str(c.args[0]), 0) >= 2 for v in p.vertices for c in _calls(v))

    def loop_keep(p: Program) -> bool:  # a keep that can run again
        m = Machine(p)
        return any(isinstance(c, Do) and c.keep is not None and _reaches(m, c.then, n) for n, c in contents(p).items())

    def group_hole(p: Program) -> bool:
        return any("{each " in str(a) or "{which " in str(a) for v in p.vertices for c in _calls(v) for a in c.args)

    for wanted in (branch_kept_read, loop_keep, group_hole):
        find(well_typed_memory_programs(), wanted, settings=quick)


def _reaches(m: Machine, start: int, goal: int) -> bool:
    seen, todo = {start}, [start]
    while todo:
        n = todo.pop()
        if n == goal:
            return True
        for t in m.contents[n].targets():
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return False


@SETTINGS
@given(memory_runs())
def test_progress_of_well_typed_memory_programs(run: tuple[Program, list[Input]]) -> None:
    """A configuration that is neither terminated nor waiting steps: with `remembered`, an Is is never stuck."""
    p, inputs = run
    m = Machine(p)
    last = m.initial(inputs)
    for config, step in trace(m, m.initial(inputs)):
        assert m.valid(config)
        judgments = [m.terminated(config), m.waiting(config), step is not None]
        assert judgments.count(True) == 1, (config, judgments)
        last = config
    event("terminated" if m.terminated(last) else "waiting" if m.waiting(last) else "step limit")


@st.composite
def unrepaired_runs(draw: st.DrawFn) -> tuple[Program, list[Input]]:
    p = draw(well_typed_memory_programs(repaired=False))
    return p, typed_inputs(draw, p)


@SETTINGS
@given(unrepaired_runs())
def test_progress_and_preservation_of_every_memory_program_check_accepts(run: tuple[Program, list[Input]]) -> None:
    """`remembered` is sound: of programs drawn with every read written wherever it was wished (kept before it
    or not), each one `check` accepts runs without getting stuck and with what it reads in memory."""
    p, inputs = run
    if not check(p, turtlebot()).ok:
        event("refused by check")
        return
    event("accepted by check")
    m = Machine(p)
    before = kept(p)
    for config, step in trace(m, m.initial(inputs)):
        assert [m.terminated(config), m.waiting(config), step is not None].count(True) == 1
        memory = as_dict(config.memory)
        assert all(key in memory and memory[key] in KEY_TYPES[key] for key in before[config.vertex])


@SETTINGS
@given(memory_runs())
def test_preservation_of_what_is_kept(run: tuple[Program, list[Input]]) -> None:
    """After every step, each key kept on every path to the vertex is in memory, with a value of its type."""
    p, inputs = run
    m = Machine(p)
    before = kept(p)
    ids = {v.id for v in p.vertices}
    for _, step in trace(m, m.initial(inputs)):
        if step is None:
            continue
        new = step.config
        assert m.valid(new) and new.vertex in ids
        memory = as_dict(new.memory)
        for key in before[new.vertex]:
            assert key in memory, (key, new.vertex)
            assert memory[key] in KEY_TYPES[key]
        assert all(value in KEY_TYPES[key] for key, value in memory.items())  # and nothing kept is ill typed


@SETTINGS
@given(memory_runs())
def test_each_memory_rule_fires_where_the_table_says(run: tuple[Program, list[Input]]) -> None:
    """keep, is-true/is-false, until-is-true/until-is-false and a do with holes, per dynamics.py's table."""
    p, inputs = run
    m = Machine(p)
    for config, step in trace(m, m.initial(inputs)):
        if step is None:
            continue
        c, new, memory = m.contents[config.vertex], step.config, as_dict(config.memory)
        reads = step.rule in ("keep", "until-true", "until-false", "if-true", "if-false")
        assert new.cursor == config.cursor + reads  # Is never reads an input
        if isinstance(c, Do) and c.keep is not None:
            given_ = config.inputs[config.cursor]
            assert (step.rule, new.vertex) == ("keep", c.then)
            assert new.memory == ((c.keep, ("yes" if given_ else "no") if isinstance(given_, bool) else given_),
                                  config.memory)
        else:
            assert new.memory is config.memory  # only a keep changes M
        if isinstance(c, If) and c.condition.name == "Is":
            key, value = c.condition.args
            holds = recall(config.memory, str(key)) == value
            assert (step.rule, new.vertex) == (("is-true", c.then) if holds else ("is-false", c.orelse))
        if isinstance(c, DoUntil) and c.until.name == "Is":
            key, value = c.until.args
            holds = recall(config.memory, str(key)) == value
            assert (step.rule, new.vertex) == (("until-is-true", c.then) if holds else
                                               ("until-is-false", config.vertex))
        if isinstance(c, Do | DoUntil):  # a(M): the action done, with its holes filled from M before the step
            assert new.outputs is not None and new.outputs[1] is config.outputs
            assert new.outputs[0] == filled(c.action, memory)
        else:
            assert new.outputs is config.outputs


UNTIL_WITH_WORDS = '''P(V(1, do LookFor("first-aid kit") -> "kit" then 2),
V(2, do Say("kit: {kit}") until Visible("door") then 3)
::V(3, end)
::nil)'''


@SETTINGS
@given(memory_runs(), st.integers(0, 30))
@example((parse(UNTIL_WITH_WORDS), ["yes", False, True]), 0)
def test_final_is_iterating_steps_on_memory_programs(run: tuple[Program, list[Input]], k: int) -> None:
    p, inputs = run
    m = Machine(p)
    steps = list(m.run(m.initial(inputs), MAX_STEPS))
    last = steps[-1].config if steps else m.initial(inputs)
    assert m.final(m.initial(inputs), MAX_STEPS) == (last, len(steps))
    part, a = m.final(m.initial(inputs), min(k, len(steps)))
    assert m.final(part, MAX_STEPS - a) == (last, len(steps) - a)
    if len(steps) < MAX_STEPS:
        assert m.terminated(last) or m.waiting(last)


def test_final_fills_the_words_of_a_do_until() -> None:
    """BUG: `Machine.final` runs a DoUntil whose condition is sensed in its own fast loop (`kind == "do_until"`),
    which pushes the written action onto O; `steps` pushes `filled(action, M)`.  So on UNTIL_WITH_WORDS with
    inputs ["yes", False, True], `steps` has said "kit: yes" twice and `final` "kit: {kit}" twice."""
    m = Machine(parse(UNTIL_WITH_WORDS))
    steps = list(m.run(m.initial(["yes", False, True])))
    assert [s.rule for s in steps] == ["keep", "until-false", "until-true"]
    assert [a.args for a in steps[-1].config.done()] == [("kit: yes",), ("kit: yes",), ("first-aid kit",)]
    final, count = m.final(m.initial(["yes", False, True]))
    assert count == 3 and [a.args for a in final.done()] == [("kit: yes",), ("kit: yes",), ("first-aid kit",)]


def test_the_memory_rules_on_the_meeting_program() -> None:
    m = Machine(parse(MEETING))
    yes = list(m.run(m.initial(["yes"])))
    assert [s.rule for s in yes] == ["keep", "is-true", "do"]
    final = yes[-1].config
    assert m.terminated(final) and as_dict(final.memory) == {"meeting/Priya": "yes"}
    assert final.done()[0].args == ("Priya said yes; 1 of 1 can; none can't; Priya: yes",)
    assert [s.rule for s in m.run(m.initial([False]))] == ["keep", "is-false"]  # False is kept as "no"
    waiting, count = m.final(m.initial())
    assert m.waiting(waiting) and waiting.vertex == 1 and count == 0  # a keep with no input left waits


def test_without_remembered_an_is_is_stuck() -> None:
    """Why progress needs `remembered`: a valid graph whose Is reads what was never kept has no step."""
    p = parse('P(V(1, if Is("kit", "yes") then 2 else 2), V(2, end)::nil)')
    assert not check(p, turtlebot()).ok
    m = Machine(p)
    config = m.initial([True])
    assert (m.terminated(config), m.waiting(config), m.steps(config)) == (False, False, None)


def test_the_machine_does_not_crash_on_an_is_with_one_argument() -> None:
    """BUG: a valid graph with `if Is("kit") ...` (ill typed; `igl trace` only checks validity) makes
    Machine.steps raise KeyError: _compile makes it an "if_is" vertex but _tests holds only two-argument Is."""
    p = parse('P(V(1, if Is("kit") then 2 else 2), V(2, end)::nil)')
    m = Machine(p)
    config = m.initial([True])
    step = m.steps(config)  # a step or None (stuck), never an exception
    assert step is None or m.valid(step.config)
    m.final(config)


# ---------------------------------------------------------------------------
# Templates

KEPT = {"snack/Jun": "fruit", "snack/Maya": "crisps", "snack/Leo": "not here", "snacks/Ann": "fruit", "kit": "yes",
        "kit/floor 1/room 2": "yes", "kit/floor 1/room 3": "no", "kit/hall": "yes"}


@pytest.mark.parametrize(("text", "said"), [
    ("{kit}", "yes"),
    ("Jun wants {snack/Jun}.", "Jun wants fruit."),
    ("{ snack/Maya }", "crisps"),
    ("{count snack}", "3"),  # snacks/Ann is not in the group snack, nor kit in kit
    ("{count snack = fruit}", "1"),
    ("{count snack = tea}", "0"),
    ("{  count   snack  =  not here  }", "1"),
    ("{which snack = crisps}", "Maya"),
    ("{which snack = tea}", "none"),
    ("{which kit = yes}", "floor 1/room 2 and hall"),
    ("{which kit/floor 1 = no}", "room 3"),
    ("{count kit/}", "3"),
    ("{each snack}", "Jun: fruit, Maya: crisps and Leo: not here"),  # in the order they were kept
    ("{each kit/floor 1}", "room 2: yes and room 3: no"),
    ("{each nobody}", "none"),
    ("{missing}", "(nothing kept as missing)"),
    ("{count snack} of us: {each snack}.", "3 of us: Jun: fruit, Maya: crisps and Leo: not here."),
    ("{{{kit}}}", "{yes}"),
    ("{{literal}} {kit}", "{literal} yes"),
    ("}} {kit} {{", "} yes {"),
])
def test_fill(text: str, said: str) -> None:
    assert template(text) is not None
    assert fill(text, KEPT) == said


def test_which_lists_three_or_more_with_commas_and_and() -> None:
    memory = {"g/a": "yes", "g/b": "no", "g/c": "yes", "g/d": "yes"}
    assert fill("{which g = yes}", memory) == "a, c and d"
    assert fill("{which g = no}", memory) == "b"
    assert fill("{count g = yes} of {count g}", memory) == "3 of 4"


@pytest.mark.parametrize("text", ["a { b", "{", "}", "a } b", "{ }", "{}", "{{", "}}", "{{kit}}", "plain words",
                                  "{=}", "{count snack = "])
def test_a_string_without_a_hole_is_left_as_it_is(text: str) -> None:
    """A brace that makes no hole is only a character; `{{` is only an escape in a string that has a hole."""
    assert template(text) is None
    assert fill(text, KEPT) == text
    call = Call(name="Say", args=(text,))
    assert not has_holes(call) and filled(call, KEPT) is call


def test_parse_template_pieces_and_errors() -> None:
    assert parse_template("Hi {who}, {count g = yes} of {count g}: {which g = no}; {each g}.") == [
        "Hi ", Hole("value", "who"), ", ", Hole("count", "g", "yes"), " of ", Hole("count", "g"), ": ",
        Hole("which", "g", "no"), "; ", Hole("each", "g"), "."]
    assert parse_template("{{a}} b") == ["{a} b"]
    for text, offset, words in [("x }", 2, "no '{' before it"), ("{a", 0, "never closed"),
                                ("{a {b}", 3, "inside"), ("{which g}", 0, "which needs a value"),
                                ("{each g = yes}", 0, "each takes no value"), ("ab{k = v}", 2, "needs count or which"),
                                ("{}", 0, "is not a hole")]:
        with pytest.raises(TemplateError, match=words) as err:
            parse_template(text)
        assert err.value.offset == offset, text


@SETTINGS
@given(st.lists(st.sampled_from([*"{}= ab/", "count ", "which ", "each "]), max_size=15).map("".join)
       | st.text(), st.dictionaries(st.sampled_from(["a", "b", "a/b", "b/a", "a/a/b", "count a"]),
                                    st.sampled_from(["yes", "no", "{a}", ""]), max_size=5))
def test_fill_never_fails_and_leaves_brace_free_text_alone(text: str, memory: dict[str, str]) -> None:
    out = fill(text, memory)
    assert isinstance(out, str)
    if "{" not in text and "}" not in text:
        assert out == text


@SETTINGS
@given(st.dictionaries(st.sampled_from(["g/a", "g/b", "g/c d", "g/e/f", "gg/a", "g", "h/a"]),
                       st.sampled_from(["yes", "no", "not here"]), max_size=7))
def test_count_which_and_each_agree_with_the_memory(memory: dict[str, str]) -> None:
    members = [(k[2:], v) for k, v in memory.items() if k.startswith("g/")]
    counts = {v: int(fill(f"{{count g = {v}}}", memory)) for v in ("yes", "no", "not here")}
    assert sum(counts.values()) == int(fill("{count g}", memory)) == len(members)
    for v in ("yes", "no", "not here"):
        names = [name for name, value in members if value == v]
        assert counts[v] == len(names)
        assert fill(f"{{which g = {v}}}", memory) == (_spoken(names) if names else "none")
    assert fill("{each g}", memory) == (_spoken([f"{n}: {v}" for n, v in members]) if members else "none")


def _spoken(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


DRINK = '''P(V(1, do Ask("Ann", "Tea or coffee?", ["tea", "coffee"]) -> "drink" then 2),
V(2, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 3)
::V(3, do Say(WORDS) then 4)
::V(4, end)
::nil)'''


@pytest.mark.parametrize(("words", "hole"), [("{drink} is ready {", "{drink}"), ("{drink}} is ready", "{drink}"),
                                             ("{which snack} want fruit", "{which snack}"),
                                             ("{drink = tea}", "{drink = tea}")])
def test_a_malformed_template_is_an_error_not_words(words: str, hole: str) -> None:
    """BUG: a string whose braces do not all make holes is not a template at all (memory.template returns None
    on any TemplateError), so `remembered` says nothing and the robot says the braces: "{drink} is ready {" is
    spoken with "{drink}" in it, "{which snack}" as it is.  The messages _hole writes for these ("which needs a
    value", "a value test needs count or which") are never shown.  Either the checker reports the string or the
    hole is filled; today neither happens."""
    text = DRINK.replace("WORDS", '"' + words + '"')
    result = check(parse(text), turtlebot())
    robot = RecordingRobot(durations={"Ask": 0.0, "Say": 0.0})
    Executor(parse(text), robot, oracle=lambda call, n: "tea" if call.name == "Ask" and "Tea" in str(call.args)
             else "fruit", check=False).run()
    [said] = [str(a.args[0]) for a in robot.performed if a.name == "Say"]
    assert not result.ok or hole not in said, f"checked fine, and the robot said {said!r}"


# ---------------------------------------------------------------------------
# The executor on the fake robot


@dataclass
class RecordingRobot(FakeRobot):
    """The fake robot, remembering every action it was given and every condition it was asked to sense."""

    performed: list[Call] = field(default_factory=list)
    sensed: list[Call] = field(default_factory=list)

    def behaviour(self, action: Call) -> Behaviour:
        self.performed.append(action)
        return super().behaviour(action)

    def sense(self, condition: Call) -> bool | None:
        self.sensed.append(condition)
        return super().sense(condition)


def execute(text: str, robot: FakeRobot, **kw: object) -> tuple[RunResult, list[Event]]:
    events: list[Event] = []
    result = Executor(parse(text), robot, listeners=[events.append], **kw).run()  # type: ignore[arg-type]
    return result, events


def no_oracle(call: Call, vertex: int) -> bool | str | None:
    raise AssertionError(f"the oracle was asked about {call} at vertex {vertex}")


KITS = '''P(V(1, do LookFor("first-aid kit") -> "kit/kitchen" then 2),
V(2, do LookFor("first-aid kit") -> "kit/meeting room 2" then 3)
::V(3, if Is("kit/kitchen", "yes") then 4 else 5)
::V(4, do Say("kitchen: {kit/kitchen}; {which kit = yes} have one") then 6)
::V(5, do Say("{count kit = no} without: {each kit}") then 6)
::V(6, end)
::nil)'''


def test_a_keep_stores_the_behaviours_result() -> None:
    found = iter(["no", "yes"])
    robot = RecordingRobot(results={"LookFor": lambda action: next(found)})
    result, events = execute(KITS, robot, oracle=no_oracle)
    assert result.status == "terminated"
    assert list(result.memory.items()) == [("kit/kitchen", "no"), ("kit/meeting room 2", "yes")]  # keep order
    kept_events = [e for e in events if isinstance(e, Kept)]
    assert [(e.vertex, e.key, e.value) for e in kept_events] == [(1, "kit/kitchen", "no"),
                                                                  (2, "kit/meeting room 2", "yes")]
    assert kept_events[0].action == Call(name="LookFor", args=("first-aid kit",))
    assert [a.args for a in robot.performed if a.name == "Say"] == \
        [("1 without: kitchen: no and meeting room 2: yes",)]


def test_is_is_read_from_memory_and_never_sensed() -> None:
    found = iter(["yes", "no"])
    robot = RecordingRobot(results={"LookFor": lambda action: next(found)},
                           conditions={"Is": lambda t: False})  # were Is sensed, it would take the else branch
    result, events = execute(KITS, robot, oracle=no_oracle)
    assert robot.sensed == []
    assert [a.args for a in robot.performed if a.name == "Say"] == [("kitchen: yes; kitchen have one",)]
    assert not any(isinstance(e, Waiting) for e in events)
    until = '''P(V(1, do LookFor("first-aid kit") -> "kit" then 2),
V(2, do Wait(5) until Is("kit", "yes") then 3)
::V(3, end)
::nil)'''
    robot = RecordingRobot(results={"LookFor": lambda action: "yes"}, conditions={"Is": lambda t: False})
    result, _ = execute(until, robot, oracle=no_oracle)
    assert result.status == "terminated" and robot.sensed == []
    assert result.sim_time == pytest.approx(1.0)  # LookFor's second; the until held at once, so no Wait
    assert ("stop", "Wait", "invalid", 1.0) in robot.log


def test_an_action_with_no_result_asks_the_oracle() -> None:
    text = '''P(V(1, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 2),
V(2, do Ask("Maya", "Jun has {snack/Jun}; and you?", ["crisps", "fruit"]) -> "snack/Maya" then 3)
::V(3, do LookFor("first-aid kit") -> "kit" then 4)
::V(4, do Say("{each snack}; kit: {kit}") then 5)
::V(5, end)
::nil)'''
    asked: list[tuple[Call, int]] = []
    answers = iter([None, "crisps", "not here", True])

    def oracle(call: Call, vertex: int) -> bool | str | None:
        asked.append((call, vertex))
        return next(answers)

    robot = RecordingRobot(durations={"Ask": 0.5})
    result, events = execute(text, robot, oracle=oracle)
    assert result.status == "terminated"
    assert [(c.name, c.args[:2], n) for c, n in asked] == [
        ("Ask", ("Jun", "Fruit or crisps?"), 1), ("Ask", ("Jun", "Fruit or crisps?"), 1),  # no answer yet: asked again
        ("Ask", ("Maya", "Jun has crisps; and you?"), 2),  # asked with its holes filled
        ("LookFor", ("first-aid kit",), 3)]
    assert [(e.key, e.value) for e in events if isinstance(e, Kept)] == \
        [("snack/Jun", "crisps"), ("snack/Maya", "not here"), ("kit", "yes")]  # a bool answer is kept as yes/no
    waits = [e for e in events if isinstance(e, Waiting)]
    assert [(w.vertex, w.condition) for w in waits] == [(n, c) for c, n in asked[1:]]
    assert ("halt", 0.5) in robot.log  # halted while it waited for the answer
    assert [a.args for a in robot.performed if a.name == "Say"] == \
        [("Jun: crisps and Maya: not here; kit: yes",)]


def test_a_result_of_its_own_is_kept_without_asking() -> None:
    text = 'P(V(1, do Ask("", "Tea or coffee?", ["tea", "coffee"]) -> "drink" then 2),\nV(2, end)\n::nil)'
    robot = RecordingRobot(results={"Ask": lambda action: "not here"})
    result, events = execute(text, robot, oracle=no_oracle)
    assert result.memory == {"drink": "not here"}
    assert not any(isinstance(e, Waiting) for e in events)


def test_a_says_words_reach_the_robot_filled() -> None:
    robot = RecordingRobot(results={"Ask": lambda action: "no" if action.args[0] == "Leo" else "yes"})
    text = MEETING.replace('::V(4, end)', '::V(4, do Ask("Leo", "{count meeting = yes} can; you?", ["yes", "no"]) '
                                          '-> "meeting/Leo" then 5)\n::V(5, do Say("{each meeting}") then 6)\n'
                                          '::V(6, end)')
    result, events = execute(text, robot, oracle=no_oracle)
    assert result.status == "terminated"
    words = [a.args for a in robot.performed if a.name in ("Say", "Ask")]
    assert words == [("Priya", "Can you make it?", ("yes", "no")),
                     ("Priya said yes; 1 of 1 can; none can't; Priya: yes",),
                     ("Leo", "1 can; you?", ("yes", "no")),
                     ("Priya: yes and Leo: no",)]
    assert result.actions == robot.performed
    assert [e.action for e in events if isinstance(e, ActionStarted)] == robot.performed


def test_a_failed_keep_keeps_nothing() -> None:
    robot = RecordingRobot(fail={"LookFor": 0.3}, results={"LookFor": lambda action: "yes"})
    result, events = execute(KITS, robot, oracle=no_oracle)
    assert result.status == "action_failed" and result.vertex == 1
    assert result.memory == {} and not any(isinstance(e, Kept) for e in events)


def test_a_program_that_reads_before_it_keeps_is_refused_before_anything_moves() -> None:
    robot = RecordingRobot()
    with pytest.raises(IGLError, match="not kept on every path"):
        Executor(parse(ONE_BRANCH), robot)
    assert robot.log == [] and robot.performed == []


def test_a_condition_is_asked_with_its_holes_filled() -> None:
    """BUG: `remembered` checks the holes in a condition's strings (`Asked("Is {kit} the one?")` must have `kit`
    kept before it), but the executor never fills them: the robot's `sense` and the oracle get the literal
    "{kit}".  Only actions are filled (`_run_action`); `_evaluate` / `_sense` / `_wait_for` pass the written
    condition.  (Refusing such holes in `remembered` would do as well.)"""
    text = '''P(V(1, do LookFor("first-aid kit") -> "kit" then 2),
V(2, if Asked("Is {kit} the right answer?") then 3 else 4)
::V(3, end)
::V(4, end)
::nil)'''
    if not check(parse(text), turtlebot()).ok:
        return  # holes in conditions refused by the checker: consistent too
    asked: list[Call] = []

    def oracle(call: Call, vertex: int) -> bool | str | None:
        asked.append(call)
        return True

    robot = RecordingRobot(results={"LookFor": lambda action: "yes"})
    execute(text, robot, oracle=oracle)
    questions = [str(c.args[0]) for c in [*asked, *robot.sensed] if c.name == "Asked"]
    assert questions and all("{kit}" not in q for q in questions), questions


REKEPT = '''P(V(1, do Ask("Jun", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Jun" then 2),
V(2, do Ask("Maya", "Fruit or crisps?", ["fruit", "crisps"]) -> "snack/Maya" then 3)
::V(3, do Ask("Jun", "Sure?", ["fruit", "crisps"]) -> "snack/Jun" then 4)
::V(4, do Say("{each snack}; {which snack = crisps} want crisps") then 5)
::V(5, end)
::nil)'''


def test_the_executor_and_the_machine_keep_memory_in_the_same_order() -> None:
    """BUG: a key kept again moves to the end of the executor's memory (`Executor._keep` pops and re-inserts it),
    while the machine's M (`dynamics.as_dict`) and `RunResult.memory`'s own comment keep the order in which each
    key was first kept.  So `{each G}` and `{which G = v}` say names in a different order on the robot than in
    the abstract machine: here "Maya: crisps and Jun: crisps" against "Jun: crisps and Maya: crisps"."""
    m = Machine(parse(REKEPT))
    answers = ["fruit", "crisps", "crisps"]
    steps = list(m.run(m.initial(answers)))
    final = steps[-1].config
    assert m.terminated(final)
    assert as_dict(final.memory) == {"snack/Jun": "crisps", "snack/Maya": "crisps"}
    replies = iter(answers)
    robot = RecordingRobot(durations={"Ask": 0.0, "Say": 0.0})
    result, _ = execute(REKEPT, robot, oracle=lambda call, n: next(replies))
    assert result.memory == as_dict(final.memory)
    assert list(result.memory) == list(as_dict(final.memory))
    assert robot.performed[-1].args == final.done()[0].args


ACTIONS = [op.name for op in turtlebot().actions]


@settings(SETTINGS, max_examples=80)
@given(memory_runs(max_inputs=MAX_STEPS, run_out=False))
@example((parse(REKEPT), ["fruit", "crisps", "crisps"]))
def test_the_executor_does_what_the_machine_does(run: tuple[Program, list[Input]]) -> None:
    """The executor with an oracle that gives the machine's inputs in order (every condition here is one the fake
    robot cannot sense, every result one it has not got): the same actions, filled the same, the same memory."""
    p, inputs = run
    m = Machine(p)
    steps = list(m.run(m.initial(inputs), MAX_STEPS))  # by the rules one at a time, not the fast `final`
    final = steps[-1].config if steps else m.initial(inputs)
    if not m.terminated(final):
        event("the machine did not terminate")
        return
    event("compared")
    answers = iter(inputs)
    robot = RecordingRobot(durations=dict.fromkeys(ACTIONS, 0.0))
    result = Executor(p, robot, oracle=lambda call, n: next(answers, None), budget=Budget(max_sim_time=60)).run()
    assert (result.status, result.vertex) == ("terminated", final.vertex)
    assert result.actions == list(reversed(final.done()))
    assert list(result.memory.items()) == list(as_dict(final.memory).items())
    assert next(answers, None) is None  # every input was used, as the machine used them
    assert not any(c.name == "Is" for c in robot.sensed)


def test_keepers_are_what_the_signature_says() -> None:
    """The generator's table of key types is the signature's (memory.kept_types), so the properties test the
    judgment rather than the table."""
    from interpreter.memory import kept_types

    p = Program(vertices=(*(Vertex(id=i, content=Do(action=call, then=i + 1, keep=key))
                            for i, (key, call) in enumerate(KEEPERS.items())),
                          Vertex(id=len(KEEPERS), content=End())))
    types = kept_types(p, turtlebot())
    assert {k: set(v) for k, v in types.items()} == {k: set(v) for k, v in KEY_TYPES.items()}
