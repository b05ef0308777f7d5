"""Saved task files are checked when they are used (issue 19 items 7, 20, 23, 24).

A task file is anyone's to edit.  One that does not parse, fails the statics or the world's
landmarks, or nests too deep to read back is named with its file, line and error, and never
inlined into the task being taught; a name two files claim is read from the one file a save of
that name writes.  All in-process, through the same `Session` and `_resume` as `igl chat`.
"""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

import pytest
from rich.console import Console

from dialogue.chat_command import _resume, list_sessions
from dialogue.session import Session
from sim.world import load_world

OFFICE = load_world("office")
HELLO = 'P(V(1, do Say("hello") then 2), V(2, end)::nil)\n'


def _library(tmp_path: Path, **tasks: str) -> Path:
    """A library of hand-written task files: name -> program (a file `name.ig` saying it is `name`)."""
    library = tmp_path / "tasks"
    library.mkdir(exist_ok=True)
    for name, program in tasks.items():
        (library / f"{name}.ig").write_text(f"# task: {name}\n{program}\n", encoding="utf-8")
    return library


class _View:
    """What `igl chat` shows each turn on the teaching recording: the task as it now is."""

    def __init__(self) -> None:
        self.shown: list[Any] = []

    def show(self, program: Any, said: str, reply: str) -> None:
        self.shown.append(program)


# -- item 7: a dangling goto ----------------------------------------------------------------------
def test_a_task_with_a_dangling_goto_is_named_with_its_line_and_a_resume_goes_past_it(tmp_path: Path) -> None:
    library = _library(tmp_path, dangling='P(V(1, do Say("x") then 7), nil)')
    session = Session(OFFICE, library)
    reply = session.turn("then do dangling").text
    assert reply.startswith(f"I can't use the task 'dangling', so I left it out: {library / 'dangling.ig'}:2: "
                            "vertex 1 goes to vertex 7 (then), which does not exist.")
    assert session.partial_program() is None  # not inlined: it once made every later turn raise "cannot renumber"
    journal = tmp_path / "s.jsonl"
    journal.write_text("".join(json.dumps({"user": t}) + "\n" for t in ["then do dangling", "say hi"]))
    resumed, view = Session(OFFICE, library), _View()
    transcript: list[dict[str, str]] = []
    _resume(journal, resumed, transcript, Console(file=io.StringIO()), view)  # every resume crashed here
    assert [t["user"] for t in transcript] == ["then do dangling", "say hi"]
    assert len(view.shown) == 2 and 'Say("x")' not in (resumed.final_program_text() or "")


# -- item 20: files that fail the statics ---------------------------------------------------------
@pytest.mark.parametrize(("program", "error"), [
    ('P(V(1, do Fly(3) then 2), V(2, end)::nil)', ":2: unknown action Fly"),
    ('P(V(1, do Move(1) then 2), V(2, end)::nil)', ":2: Move takes 5 arguments"),
    ('P(V(1, do Say(5) then 2), V(2, end)::nil)', ":2: Say's text is a string, not a number"),
    ('P(V(1, if Move(1, 0, 0, 0.5, 0.5) then 2 else 2), V(2, end)::nil)', ":2: Move is an action, not a condition"),
    ('P(V(1, do Say("a") then 2), V(2, do Say("b") then 3)::V(2, end)::nil)', ":2: vertex 2 is defined twice"),
    ('P(V(1, do Navigate("the moon") then 2), V(2, end)::nil)', ":2: there is no landmark 'the moon' in the office "
                                                               "world"),
    ('P(V(1, do Say("x") then 2)', ":3: the program ends too early"),  # does not parse
])
def test_a_task_file_that_fails_the_statics_is_named_and_not_used(tmp_path: Path, program: str, error: str) -> None:
    library = _library(tmp_path, broken=program)
    session = Session(OFFICE, library)
    reply = session.turn("then do broken").text
    assert f"I can't use the task 'broken', so I left it out: {library / 'broken.ig'}{error}" in reply
    assert session.partial_program() is None
    assert session.turn("go").text.startswith("There is nothing to run yet")  # was "something went wrong"
    assert "I can't read the task 'broken' back" in session.turn("what is broken").text
    assert "Saved tasks I can't use (ask \"what is NAME\" to hear why): broken." in session.turn("what can you do").text


def test_igl_sessions_names_a_broken_task_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    library = _library(tmp_path, good=HELLO, fly='P(V(1, do Fly(3) then 2), V(2, end)::nil)')
    monkeypatch.setenv("IGL_HOME", str(tmp_path))
    assert list_sessions(None) == 0  # type: ignore[arg-type]
    out = capsys.readouterr().out
    assert "Saved tasks: good\n" in out
    assert f"(task library: {library / 'fly.ig'}:2: unknown action Fly; not used)" in out


# -- item 23: two files claiming one name ---------------------------------------------------------
def test_saving_a_name_another_file_holds_replaces_that_file_and_using_reads_it(tmp_path: Path) -> None:
    library = _library(tmp_path)
    (library / "copied.ig").write_text(f"# task: patrol\n{HELLO}", encoding="utf-8")
    session = Session(OFFICE, library)
    session.turn("say goodbye")
    reply = session.turn("call this task patrol").text
    assert f", {library / 'copied.ig'})" in reply and "It replaces the task 'patrol'" in reply
    assert not (library / "patrol.ig").exists()
    assert '"goodbye"' in (library / "copied.ig").read_text(encoding="utf-8")
    assert 'say "goodbye"' in session.turn("then do patrol").text


def test_two_files_with_one_name_use_the_file_a_save_would_write_and_say_so(tmp_path: Path) -> None:
    library = _library(tmp_path, patrol='P(V(1, do Say("mine") then 2), V(2, end)::nil)')
    (library / "zz_copy.ig").write_text(f"# task: patrol\n{HELLO}", encoding="utf-8")
    session = Session(OFFICE, library)
    reply = session.turn("then do patrol").text
    assert 'say "mine"' in reply  # the file `patrol.ig`, which saving "patrol" writes, not the last one read
    assert f"Note: {library / 'zz_copy.ig'} also holds the task 'patrol'; I use {library / 'patrol.ig'}." in reply
    session.turn("that's all")
    saved = session.turn("call this task patrol").text
    assert f", {library / 'patrol.ig'})" in saved and "It replaces the task 'patrol'" in saved


# -- item 24: nesting too deep to read back -------------------------------------------------------
def _nested(depth: int) -> str:
    vertices = [f'V({i}, if Visible("crate") then {i + 1} else {depth + 1})' for i in range(1, depth + 1)]
    return f"P({vertices[0]}, {'::'.join([*vertices[1:], f'V({depth + 1}, end)'])}::nil)"


def test_a_task_nested_three_thousand_deep_is_refused_with_the_limit(tmp_path: Path) -> None:
    library = _library(tmp_path, deep=_nested(3000))  # 150 KB: "what is deep" and using it raised RecursionError
    session = Session(OFFICE, library)
    limit = "its steps nest more than 200 deep (an if inside an if inside …), more than I can read back"
    assert f"I can't read the task 'deep' back: {library / 'deep.ig'}: {limit}." in session.turn("what is deep").text
    assert f"so I left it out: {library / 'deep.ig'}: {limit}." in session.turn("then do deep").text
    assert session.partial_program() is None


def test_a_task_nested_just_under_the_limit_is_read_back_and_used(tmp_path: Path) -> None:
    session = Session(OFFICE, _library(tmp_path, deep=_nested(150)))
    assert "150. If I see the crate:" in session.turn("what is deep").text
    assert session.turn("then do deep").text.startswith("Using your task 'deep'. Added steps 1-150")
