"""Saves that cannot be lost and one writer per session: issue 19's items 1-5, 12, 19 and 30.

Races are made deterministic: two sessions in one process interleaved at the exact point the race
is about (a hook on the library's write), a lock taken by the test itself, or a signal the
process sends itself at one exact point (`hooked_igl.py`).  No test sleeps to hit a moment.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

import dialogue.task_files
from dialogue.session import Session
from sim.world import load_world

IGL = str(Path(sys.executable).with_name("igl"))
HOOKED = str(Path(__file__).with_name("hooked_igl.py"))


@pytest.fixture(scope="module")
def office() -> Any:
    return load_world("office")


def _env(home: Path) -> dict[str, str]:
    return {**os.environ, "IGL_HOME": str(home)}


def chat(home: Path, *turns: str, extra: tuple[str, ...] = (), code: int = 0) -> tuple[dict[str, Any], str]:
    done = subprocess.run([IGL, "chat", "--script", "-", "--json", *extra], input="\n".join(turns) + "\n",
                          capture_output=True, text=True, env=_env(home), cwd=home.parent, timeout=300, check=False)
    assert done.returncode == code, done.stderr
    assert "Traceback" not in done.stderr, done.stderr
    return (json.loads(done.stdout) if code == 0 else {}), done.stderr


def session_id(stderr: str) -> str:
    m = re.search(r"\(session saved: (\S+);", stderr)
    assert m, stderr
    return m.group(1)


def replies(data: dict[str, Any]) -> list[str]:
    return [t["reply"] for t in data["transcript"]]


# -- 1: undo never deletes or overwrites another session's newer task -------------------------------------
@pytest.mark.parametrize("older", [None, "say zero"])
def test_undo_keeps_the_task_another_session_saved_since(office: Any, tmp_path: Path, older: str | None) -> None:
    library = tmp_path / "tasks"
    if older is not None:  # then A's save replaced a task, and its undo would put that one back over B's
        Session(office, library).turn(older)
        first = Session(office, library)
        first.turn(older)
        first.turn("call it shared")
    a, b = Session(office, library), Session(office, library)
    a.turn("say one")
    a.turn("call it shared")
    b.turn("say two")
    b.turn("call it shared")
    said = a.turn("undo").text
    task = (library / "shared.ig").read_text(encoding="utf-8")
    assert '"two"' in task, task  # B's task is still the library's
    assert said.startswith("Undone: saved 'shared'") and "another session has saved or changed it since" in said
    assert a.task.program_text().count("Say") == 1  # the session's own task came back all the same


def test_undo_restores_the_library_while_it_holds_what_this_session_wrote(office: Any, tmp_path: Path) -> None:
    library = tmp_path / "tasks"
    a = Session(office, library)
    for turn in ("say one", "call it patrol", "say two", "call it patrol"):
        a.turn(turn)
    said = a.turn("undo").text
    assert '"one"' in (library / "patrol.ig").read_text(encoding="utf-8") and "another session" not in said
    assert a.turn("undo").text.startswith("Undone: took out step 1 (say \"two\")")
    assert a.turn("undo").text.startswith("Undone: saved 'patrol'")
    assert not (library / "patrol.ig").exists()  # the first save was of a new name: undoing it leaves none


# -- 2: two sessions saving one new name at the same moment -----------------------------------------------
def test_two_sessions_saving_one_new_name_at_once_say_one_saved_and_one_replaces(
        office: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    library = tmp_path / "tasks"
    a, b = Session(office, library), Session(office, library)
    a.turn("say one")
    b.turn("say two")
    real = dialogue.task_files.write_task  # what the library calls to write a task
    said: dict[str, str] = {}

    def interleaved(*args: Any, **kwargs: Any) -> Any:
        if not said:  # A has looked at the name and found it free; B saves the same name now
            said["b"] = "(saving)"
            said["b"] = b.turn("call it shared").text
        return real(*args, **kwargs)

    monkeypatch.setattr("dialogue.library.write_task", interleaved)
    said["a"] = a.turn("call it shared").text
    assert said["a"].startswith("Saved 'shared'") and said["b"].startswith("Saved 'shared'")
    assert ["replaces" in said["b"], "replaces" in said["a"]] == [False, True], said
    assert "another session saved just now" in said["a"]
    assert '"one"' in (library / "shared.ig").read_text(encoding="utf-8")
    assert a.turn("undo").text.startswith("Undone")  # A's undo puts B's task back, not nothing
    assert '"two"' in (library / "shared.ig").read_text(encoding="utf-8")


def test_a_new_name_is_claimed_only_if_it_is_still_free(tmp_path: Path) -> None:
    path = tmp_path / "tasks" / "x.ig"
    dialogue.task_files.swap_task(path, None, "# task: x\nP(V(1, end), nil)\n")
    with pytest.raises(dialogue.task_files.Changed):
        dialogue.task_files.swap_task(path, None, "# task: x\nP(V(2, end), nil)\n")
    assert "V(1" in path.read_text(encoding="utf-8")
    assert not [p for p in path.parent.iterdir() if p.suffix == ".tmp"]  # no scratch file left behind


# -- 3: a save that fails says why, keeps the task and journals no save ---------------------------------------
def test_a_failed_save_says_cannot_write_and_keeps_the_task_through_a_resume(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    (home / "tasks").touch()  # the library's folder is a file
    data, err = chat(home, "say hello", "call it greet")
    said = replies(data)[-1]
    assert said.startswith(f"I couldn't save 'greet': cannot write {home / 'tasks' / 'greet.ig'}: ")
    assert "is a file, not a folder" in said and "something went wrong" not in said
    assert data["program"] is not None and 'Say("hello")' in data["program"]  # the task is still the session's
    journal = (home / "sessions" / f"{session_id(err)}.jsonl").read_text(encoding="utf-8")
    assert '"saved"' not in journal
    resumed, out = chat(home, "what's the plan", extra=("--resume", session_id(err)))
    assert 'So far: say "hello"' in out and replies(resumed)[-1] == '1. Say "hello".'
    assert resumed["program"] is not None and 'Say("hello")' in resumed["program"]
    undone, _ = chat(home, "undo", extra=("--resume", session_id(err)))
    assert replies(undone)[-1].startswith('Undone: took out step 1 (say "hello")')  # no hidden save to undo


def test_a_full_disk_is_said_as_cannot_write_and_leaves_no_scratch_file(
        office: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    session = Session(office, tmp_path / "tasks")
    session.turn("say hello")
    monkeypatch.setattr(os, "fsync", full)
    reply = session.turn("call it greet")
    assert reply.text.startswith(f"I couldn't save 'greet': cannot write {tmp_path / 'tasks' / 'greet.ig'}: "
                                 "No space left on device") and reply.saved is None
    assert not session.task.empty
    assert [p.name for p in (tmp_path / "tasks").iterdir()] == [".lock"]


def test_a_save_the_journal_does_not_show_is_replayed_as_not_made(office: Any, tmp_path: Path) -> None:
    from rich.console import Console

    from dialogue.chat_command import _resume

    journal = tmp_path / "s.jsonl"  # killed between the turn and its save: the library never got it
    journal.write_text("\n".join(json.dumps(e) for e in ({"session": {"version": 2, "world": "office"}},
                                                          {"user": "say hello"}, {"user": "call it greet"})) + "\n")
    session = Session(office, tmp_path / "tasks")
    _resume(journal, session, [], Console(file=open(os.devnull, "w"), width=200))  # noqa: SIM115
    assert not session.task.empty and not (tmp_path / "tasks").exists()


# -- 4: a resumed session keeps its world -------------------------------------------------------------------
def test_resume_uses_the_world_the_session_was_taught_in(tmp_path: Path) -> None:
    home = tmp_path / "home"
    data, err = chat(home, "go to the barista", "take a picture", extra=("--world", "coffee"))
    plan = replies(data)[-1]
    resumed, out = chat(home, "what's the plan", extra=("--resume", session_id(err)))
    assert "(in the coffee world, as it was taught)" in out
    assert [t["reply"] for t in resumed["transcript"][:2]] == replies(data)
    assert resumed["program"] == data["program"] and "which place" not in plan
    _, refused = chat(home, "say hi", extra=("--resume", session_id(err), "--world", "office"), code=1)
    assert session_id(err) in refused and "coffee" in refused and "resume it without --world" in refused


# -- 5: one writer per session ---------------------------------------------------------------------------------
def test_a_session_open_in_another_chat_is_refused_not_interleaved(tmp_path: Path) -> None:
    home = tmp_path / "home"
    _, err = chat(home, "say one")
    journal = home / "sessions" / f"{session_id(err)}.jsonl"
    before = journal.read_bytes()
    with journal.open("a") as held:  # another chat has this session open
        fcntl.flock(held.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        _, refused = chat(home, "say two", extra=("--resume", session_id(err)), code=1)
    assert f"session {session_id(err)} is open in another igl chat" in refused
    assert journal.read_bytes() == before  # nothing of the second chat reached the journal
    resumed, _ = chat(home, "say three", extra=("--resume", session_id(err)))  # once it is free, it resumes
    assert resumed["program"] is not None and "two" not in resumed["program"]


def test_the_journal_lock_refuses_a_second_writer_in_one_process(tmp_path: Path) -> None:
    from dialogue.journal import Journal, JournalBusy

    first = Journal.open(tmp_path / "s.jsonl", {"version": 2, "world": "office"})
    try:
        with pytest.raises(JournalBusy):
            Journal.open(tmp_path / "s.jsonl")
    finally:
        first.close()
    Journal.open(tmp_path / "s.jsonl").close()  # closing released it


# -- 12: Ctrl-C just as a run ends -------------------------------------------------------------------------------
def _hooked(point: str, sig: str, *args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, HOOKED, point, sig, *args], capture_output=True, text=True, cwd=cwd,
                          env=_env(cwd / "home"), timeout=300, check=False)


def _footer(rrd: Path) -> bool:
    from rerun_bindings import check_for_rrd_footer

    return bool(check_for_rrd_footer(str(rrd)))


@pytest.mark.parametrize("point", ["halt", "finished", "close", "report", "exit"])
def test_ctrl_c_as_a_run_ends_prints_the_report_then_exits_130(tmp_path: Path, point: str) -> None:
    program = tmp_path / "short.ig"
    program.write_text("P(V(1, do Move(0.2, 0, 0, 0.5, 0.5) then 2), V(2, end)::nil)\n", encoding="utf-8")
    rrd = tmp_path / "short.rrd"
    done = _hooked(point, "SIGINT", "run", str(program), "--rrd", str(rrd), cwd=tmp_path)
    assert done.returncode == 130, (done.returncode, done.stderr)
    assert "Run in office: terminated" in done.stdout and f"recording: {rrd}" in done.stdout
    assert "Traceback" not in done.stderr and "Exception ignored" not in done.stderr, done.stderr
    assert _footer(rrd)


def test_ctrl_c_as_a_chat_run_ends_keeps_the_report_and_ends_the_session(tmp_path: Path) -> None:
    script = "take a picture\nthat's all\ngo\nsay after\n"
    done = subprocess.run([sys.executable, HOOKED, "finished", "SIGINT", "chat", "--script", "-", "--json"],
                          input=script, capture_output=True, text=True, cwd=tmp_path, env=_env(tmp_path / "home"),
                          timeout=300, check=False)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    said = replies(json.loads(done.stdout))
    assert len(said) == 3 and "Recording:" in said[-1]  # the run's report; then the session ended, as at a prompt


# -- 30: SIGTERM is an orderly stop --------------------------------------------------------------------------------
def test_sigterm_during_a_run_closes_the_recording_and_exits_143(tmp_path: Path) -> None:
    program = tmp_path / "long.ig"
    program.write_text("P(V(1, do Move(5, 0, 0, 0.5, 0.5) then 2), V(2, end)::nil)\n", encoding="utf-8")
    rrd = tmp_path / "long.rrd"
    done = _hooked("started", "SIGTERM", "run", str(program), "--rrd", str(rrd), cwd=tmp_path)
    assert done.returncode == 143 and "Traceback" not in done.stderr, done.stderr
    assert _footer(rrd)


def test_sigterm_in_a_chat_closes_its_recording_and_keeps_its_journal(tmp_path: Path) -> None:
    home = tmp_path / "home"
    done = subprocess.run([sys.executable, HOOKED, "turn2", "SIGTERM", "chat", "--script", "-"],
                          input="say one\nsay two\n", capture_output=True, text=True, cwd=tmp_path, env=_env(home),
                          timeout=300, check=False)
    assert done.returncode == 143 and "Traceback" not in done.stderr, done.stderr
    [journal] = (home / "sessions").glob("*.jsonl")
    assert _footer(journal.with_suffix(".rrd"))
    resumed, _ = chat(home, extra=("--resume", journal.stem))
    assert resumed["program"] is not None and 'Say("one")' in resumed["program"]


# -- 19: task names never take over ordinary words ------------------------------------------------------------------
def test_a_task_named_with_an_ordinary_word_is_used_only_where_a_task_is_asked_for(office: Any,
                                                                                    tmp_path: Path) -> None:
    s = Session(office, tmp_path / "tasks")
    s.turn("say one")
    saved = s.turn("call it a").text
    assert saved.startswith("Saved 'a'") and "'a' is also an ordinary word" in saved
    assert 'after "do" or "then" it now means your task' in saved
    assert s.turn("take a picture").text.startswith("Added step 1: take a photo")
    assert s.turn("then do a").text.startswith("Using your task 'a'")
    assert s.turn("go to a kitchen").text.startswith("Added step 3")  # an ordinary 'a' stays a word


def test_a_task_named_like_an_instruction_keeps_the_instruction_inside_others(office: Any, tmp_path: Path) -> None:
    s = Session(office, tmp_path / "tasks")
    s.turn("say one")
    assert "is also something I understand on its own" in s.turn("call it take a picture").text
    assert s.turn("turn left and take a picture").text.startswith("Added steps 1-2: turn 90° left; take a photo")
    assert s.turn("take a picture").text.startswith("Using your task 'take a picture'")  # the whole turn: yours
    assert s.turn("then take a picture").text.startswith("Using your task 'take a picture'")


def test_a_made_up_name_is_still_used_alone_and_after_then(office: Any, tmp_path: Path) -> None:
    s = Session(office, tmp_path / "tasks")
    s.turn("say one")
    assert "Note:" not in s.turn("call it patrol").text
    assert s.turn("patrol").text.startswith("Using your task 'patrol'")
    assert s.turn("turn left and then patrol").text.startswith("Using your task 'patrol'")
    assert s.turn("say patrol complete").text.startswith("Added")  # a name inside words to say is those words


@pytest.mark.parametrize("word", ["undo", "go", "help", "quit", "yes", "no", "that's all"])
def test_session_words_cannot_name_a_task(office: Any, tmp_path: Path, word: str) -> None:
    s = Session(office, tmp_path / "tasks")
    s.turn("say one")
    said = s.turn(f"call it {word}").text
    assert said.startswith(f"I can't call it {word!r}") and "What should I call it?" in said
    assert not list((tmp_path / "tasks").glob("*.ig"))


def test_a_task_file_named_undo_does_not_take_over_undo(office: Any, tmp_path: Path) -> None:
    library = tmp_path / "tasks"
    library.mkdir()
    (library / "undo.ig").write_text('# task: undo\nP(V(1, do Say("x") then 2), V(2, end)::nil)\n',
                                     encoding="utf-8")  # saved before names were checked
    s = Session(office, library)
    s.turn("say one")
    assert s.turn("undo").text.startswith("Undone: took out step 1")
    assert s.turn("do undo").text.startswith("Using your task 'undo'")


def test_forget_deletes_a_saved_task_and_undo_brings_it_back(office: Any, tmp_path: Path) -> None:
    s = Session(office, tmp_path / "tasks")
    s.turn("say one")
    s.turn("call it a")
    assert s.turn("forget a").text.startswith("Forgot the task 'a'")
    assert not (tmp_path / "tasks" / "a.ig").exists() and "a" not in s.saved_tasks()
    assert s.turn("undo").text.startswith("Undone: forgot the task 'a'")
    assert s.saved_tasks() == {"a": 'P(V(1, do Say("one") then 2),\nV(2, end)\n::nil)\n'}
    s.turn("take a picture")
    s.turn("call it photo")
    s.turn("take a picture")
    assert s.turn("forget the photo").text.startswith("Deleted step 1")  # a step of this task, not the saved one
    assert s.turn("forget the task photo").text.startswith("Forgot the task 'photo'")
