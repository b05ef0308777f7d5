"""The utterance corpus (corpus/utterances/*.yaml) is sound data, checked without the translator.

Every file loads as `UtteranceSet`; every expected program parses, is already canonical (prints
back identically and is numbered as `renumber` numbers it), checks against the TurtleBot without
errors and keeps the corpus conventions this test can see (numbers rounded to 4 decimals, the three
speed pairs, landmark names: lower-case noun phrases, or the office world's canonical names).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from paths import ROOT

from dialogue.corpus import (
    UTTERANCE_CATEGORIES,
    CaseError,
    UtteranceCase,
    load_utterances,
    utterance_files,
)
from interpreter.ast import Program, calls
from interpreter.diagnostics import IGLError
from interpreter.printer import print_program, renumber
from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import parse
from sim.world import load_world

FILES = utterance_files()
CASES = [(path, i, case) for path in FILES for i, case in enumerate(load_utterances(path))]
SHARED = ROOT.parent / "shared" / "corpora"

SPEEDS = {(0.5, 0.5), (0.2, 0.2), (0.7, 3.0)}
DETERMINERS = re.compile(r"^(the|a|an|my|your|his|her|their|our|this|that) ")


def landmarks(program: Program) -> list[str]:
    """Every string argument the signature marks as naming a landmark."""
    signature = turtlebot()
    out = []
    for vertex in program.vertices:
        for c in calls(vertex.content):
            op = signature.action(c.name) or signature.condition(c.name)
            if op is None:
                continue
            out += [a for a, p in zip(c.args, op.params, strict=False) if p.landmark and isinstance(a, str)]
    return out


def problems(case: UtteranceCase) -> list[str]:
    """What is wrong with a case's expected program; [] when it is sound."""
    if case.program is None:
        return []
    try:
        program = parse(case.program)
    except IGLError as err:
        return [f"the program does not parse: {err}"]
    out = []
    if print_program(program) != case.program:
        out.append(f"the program is not in canonical text; print_program gives:\n{print_program(program)}")
    elif print_program(renumber(program)) != case.program:
        out.append(f"the program is not numbered canonically; renumbered:\n{print_program(renumber(program))}")
    out += [f"check: {d.code}: {d.message}" for d in check(program, turtlebot()).errors]
    for vertex in program.vertices:
        for c in calls(vertex.content):
            out += [f"vertex {vertex.id}: {c.name} argument {a} is not rounded to 4 decimals"
                    for a in c.args if isinstance(a, float) and round(a, 4) != a]
            if c.name == "Move" and len(c.args) == 5 and tuple(c.args[3:]) not in SPEEDS:
                out.append(f"vertex {vertex.id}: Move speeds {c.args[3:]} are none of {sorted(SPEEDS)}")
    world = load_world(case.world) if case.world else None
    for name in landmarks(program):
        if world is not None:
            found = world.find(name)
            if found is None:
                out.append(f"landmark {name!r} is not in the {case.world} world")
            elif found.name != name:
                out.append(f"landmark {name!r} is an alias: the {case.world} world calls it {found.name!r}")
        elif name != " ".join(name.lower().split()) or DETERMINERS.match(name):
            out.append(f"landmark {name!r} is not a lower-case noun phrase without determiner")
    return out


def test_the_corpus_is_large_and_covers_every_category() -> None:
    assert len(CASES) >= 220
    counts = {c: sum(case.category == c for _, _, case in CASES) for c in UTTERANCE_CATEGORIES}
    assert all(n >= 8 for n in counts.values()), counts
    statuses = {case.status for _, _, case in CASES}
    assert statuses == {"complete", "needs_clarification", "not_understood"}
    assert any(case.world == "office" for _, _, case in CASES)


@pytest.mark.parametrize(("path", "index", "case"), CASES,
                         ids=[f"{path.stem}-{i}" for path, i, _ in CASES])
def test_utterance_case(path: Path, index: int, case: UtteranceCase) -> None:
    found = problems(case)
    assert not found, f"{path.name}: case {index} ({case.text!r}):\n" + "\n".join(found)


def test_no_utterance_is_in_the_corpus_twice() -> None:
    seen: dict[tuple[str, str | None], str] = {}
    for path, i, case in CASES:
        key = (" ".join(case.text.lower().split()), case.world)
        assert key not in seen, f"{path.name}: case {i} repeats {seen[key]}"
        seen[key] = f"{path.name}: case {i}"


@pytest.mark.skipif(not SHARED.is_dir(), reason="the shared corpora are not on this machine")
def test_no_longer_utterance_is_copied_from_the_shared_corpora() -> None:
    def norm(text: str) -> str:
        return " ".join(text.lower().split())

    lines = set()
    for path in SHARED.rglob("*"):
        if path.suffix in (".tsv", ".txt"):
            lines |= {norm(line.split("\t")[-1]) for line in path.read_text(encoding="utf-8").splitlines()}
    copied = [case.text for _, _, case in CASES if len(case.text.split()) >= 5 and norm(case.text) in lines]
    assert not copied


# -- the checks can fail -------------------------------------------------------------------------

def _case(program: str, world: str | None = None) -> UtteranceCase:
    return UtteranceCase(text="go to the box", category="navigate", world=world, status="complete", program=program)


GOOD = 'P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),\nV(2, do Photo() then 3)\n::V(3, end)\n::nil)\n'


def test_a_sound_program_has_no_problems() -> None:
    assert problems(_case(GOOD)) == []


@pytest.mark.parametrize(("program", "world", "expected"), [
    ("P(V(1, do Photo() then 2", None, "does not parse"),
    ("P(V(1, do Photo() then 2), V(2, end)::nil)\n", None, "not in canonical text"),
    ('P(V(1, do Photo() then 3),\nV(3, end)\n::nil)\n', None, "not numbered canonically"),
    ('P(V(1, do Move(1, 0, 0, 0.5) then 2),\nV(2, end)\n::nil)\n', None, "check: "),
    ('P(V(1, do Mvoe(1, 0, 0, 0.5, 0.5) then 2),\nV(2, end)\n::nil)\n', None, "check: "),
    ('P(V(1, do Move(0.30479, 0, 0, 0.5, 0.5) then 2),\nV(2, end)\n::nil)\n', None, "not rounded"),
    ('P(V(1, do Move(1, 0, 0, 0.3, 0.5) then 2),\nV(2, end)\n::nil)\n', None, "Move speeds"),
    ('P(V(1, do Navigate("the box") then 2),\nV(2, end)\n::nil)\n', None, "without determiner"),
    ('P(V(1, do Navigate("Box") then 2),\nV(2, end)\n::nil)\n', None, "lower-case"),
    ('P(V(1, do Navigate("box") then 2),\nV(2, end)\n::nil)\n', "office", "alias: the office world calls it 'crate'"),
    ('P(V(1, if Visible("sofa") then 2 else 2),\nV(2, end)\n::nil)\n', "office", "not in the office world"),
])
def test_a_broken_program_is_caught(program: str, world: str | None, expected: str) -> None:
    found = problems(_case(program, world))
    assert any(expected in p for p in found), found


def test_a_malformed_file_names_the_file_the_case_and_the_field(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("cases:\n"
                    "  - {text: turn left, category: turn, status: complete, program: 'P(V(1, end), nil)'}\n"
                    "  - {text: turn, category: turn, status: done, program: null}\n", encoding="utf-8")
    with pytest.raises(CaseError, match=r"bad\.yaml: case 1 \(status\): Input should be 'complete'"):
        load_utterances(path)
    path.write_text("cases:\n  - {text: hi, category: chat, status: not_understood, program: null}\n")
    with pytest.raises(CaseError, match=r"bad\.yaml: case 0 \(category\): unknown category 'chat'"):
        load_utterances(path)
    path.write_text("cases: [\n")
    with pytest.raises(CaseError, match=r"bad\.yaml: not valid YAML"):
        load_utterances(path)


@pytest.mark.parametrize(("fields", "message"), [
    ({"status": "complete", "program": None}, "needs the expected program"),
    ({"status": "needs_clarification", "program": None}, "at least one question"),
    ({"status": "needs_clarification", "program": GOOD, "questions": ["(?i)how far"]}, "has no program"),
    ({"status": "not_understood", "program": None, "questions": ["(?i)what"]}, "asks no questions"),
    ({"status": "needs_clarification", "program": None, "questions": ["(unclosed"]}, "not a regular expression"),
    ({"status": "complete", "program": GOOD, "extra": 1}, "Extra inputs"),
])
def test_the_model_refuses_inconsistent_cases(fields: dict[str, object], message: str) -> None:
    data = {"text": "move forward", "category": "holes", **fields}
    with pytest.raises(ValueError, match=message):
        UtteranceCase.model_validate(data)
