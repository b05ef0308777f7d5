"""Reads the tools make by themselves are bounded: saved tasks and journals (issue 19 item 16).

A library or a sessions folder is anyone's to drop things in.  A 1 GB sparse file, a link to a
device, a named pipe, a dangling link or a journal line hundreds of megabytes long must each be
named and skipped at once, never read whole, waited for, or crash the listing or a resume.
"""

from __future__ import annotations

import io
import json
import os
from contextlib import AbstractContextManager
from pathlib import Path

import pytest
from rich.console import Console

from dialogue import chat_command
from dialogue.chat_command import (
    MAX_JOURNALLED_TURN,
    Conversation,
    _journal_to_resume,
    converse,
    list_sessions,
    read_journal,
)
from dialogue.corpus_runner import time_limit
from dialogue.session import Session
from dialogue.task_files import read_library
from interpreter.datafile import NotAFile, TooLarge, bounded_lines, read_bounded
from sim.world import load_world

OFFICE = load_world("office")


def _quiet() -> Console:
    return Console(file=io.StringIO(), width=120)


def _never_blocks(seconds: float = 60.0) -> AbstractContextManager[None]:
    """Fail (rather than hang the suite) if the code inside blocks: a guard, not a measurement."""
    return time_limit(seconds, lambda: AssertionError(f"blocked for {seconds:g} s"))


# -- the helper ------------------------------------------------------------------------------------
def test_a_regular_read_refuses_pipes_devices_and_oversized_files_before_reading(tmp_path: Path) -> None:
    pipe = tmp_path / "pipe"
    os.mkfifo(pipe)
    with _never_blocks(), pytest.raises(NotAFile, match="a named pipe, not a file"):
        read_bounded(pipe, 100, regular=True)
    with pytest.raises(NotAFile, match="a device, not a file"):
        read_bounded("/dev/zero", 100, regular=True)
    sparse = tmp_path / "sparse"
    with sparse.open("wb") as out:
        out.truncate(2**30)  # 1 GB of nothing: refused on its size alone
    with pytest.raises(TooLarge, match="more than 1 KB"):
        read_bounded(sparse, 1024, regular=True)
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    with pytest.raises(FileNotFoundError):
        read_bounded(tmp_path / "dangling", 100, regular=True)


def test_lines_longer_than_the_cap_are_skipped_without_being_held(tmp_path: Path) -> None:
    path = tmp_path / "lines"
    path.write_bytes(b"short\n" + b"x" * 5000 + b"\nlast")
    with path.open("rb") as stream:
        assert list(bounded_lines(stream, 100)) == [b"short", None, b"last"]


# -- saved tasks -----------------------------------------------------------------------------------
def test_a_huge_sparse_file_in_the_library_is_named_and_skipped(tmp_path: Path) -> None:
    library = tmp_path / "tasks"
    library.mkdir()
    (library / "ok.ig").write_text('# task: ok\nP(V(1, do Say("hi") then 2), V(2, end)::nil)\n')
    with (library / "huge.ig").open("wb") as out:
        out.truncate(64 * 2**20)  # read whole every turn, it cost 8 s and 2.3 GB at 1 GB
    tasks, problems = read_library(library)
    assert [t.name for t in tasks] == ["ok"]
    assert problems == [f"{library / 'huge.ig'}: more than 4 MB; that is not a file this tool reads "
                        "(is it the right file?); skipped"]


def test_a_pipe_and_a_device_in_the_library_are_named_and_skipped(tmp_path: Path) -> None:
    library = tmp_path / "tasks"
    library.mkdir()
    os.mkfifo(library / "pipe.ig")
    (library / "zero.ig").symlink_to("/dev/zero")
    with _never_blocks():
        tasks, problems = read_library(library)
    assert tasks == []
    assert [p.split(": ", 1)[1] for p in problems] == ["a named pipe, not a file; skipped",
                                                       "a device, not a file; skipped"]


# -- journals --------------------------------------------------------------------------------------
def _sessions(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("IGL_HOME", str(tmp_path))
    folder = tmp_path / "sessions"
    folder.mkdir()
    (folder / "a-good.jsonl").write_text('{"user": "turn left"}\n', encoding="utf-8")
    return folder


def test_a_device_a_pipe_and_a_dangling_link_among_journals_are_listed_not_read(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    folder = _sessions(tmp_path, monkeypatch)
    (folder / "null.jsonl").symlink_to("/dev/null")
    (folder / "zero.jsonl").symlink_to("/dev/zero")  # read whole, it was 10 GB
    os.mkfifo(folder / "pipe.jsonl")  # read whole, it hung `igl sessions`
    (folder / "gone.jsonl").symlink_to(folder / "deleted.jsonl")  # its stat() crashed the listing
    with _never_blocks():
        assert list_sessions(None) == 0  # type: ignore[arg-type]
    out = capsys.readouterr().out
    assert "a-good    1 turns  'turn left'" in out
    assert "null    0 turns  ''  (not read: " in out and f"{folder / 'null.jsonl'}: a device, not a file" in out
    assert f"{folder / 'zero.jsonl'}: a device, not a file" in out
    assert f"{folder / 'pipe.jsonl'}: a named pipe, not a file" in out
    assert f"cannot read {folder / 'gone.jsonl'}: No such file or directory" in out


def test_resume_takes_the_newest_readable_journal_and_refuses_a_broken_one_by_name(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    folder = _sessions(tmp_path, monkeypatch)
    (folder / "z-gone.jsonl").symlink_to(folder / "deleted.jsonl")
    os.mkfifo(folder / "z-pipe.jsonl")
    with _never_blocks():
        assert _journal_to_resume("last", folder) == folder / "a-good.jsonl"
        for broken, why in (("z-gone", "No such file or directory"), ("z-pipe", "a named pipe, not a file")):
            with pytest.raises(SystemExit, match=f"igl chat: cannot resume {broken}: .*{why}"):
                _journal_to_resume(broken, folder)


def test_a_huge_paste_is_journalled_cut_and_the_chat_says_so(tmp_path: Path) -> None:
    # a 300 MB line was journalled whole: each resume then took 27 s and 3.1 GB
    journal = tmp_path / "s.jsonl"
    paste = "go forward " * 20_000
    talk = converse(OFFICE, tmp_path / "tasks", iter([paste, "say hi"]), _quiet(), journal_path=journal, show=False,
                    conversation=Conversation(Session(OFFICE, tmp_path / "tasks")))
    assert talk.transcript[0]["reply"].startswith(f"(That line was {len(paste):,} characters; I kept only the "
                                                  f"first {MAX_JOURNALLED_TURN:,}.) ")
    entries, problems = read_journal(journal)
    assert not problems
    assert [len(e["user"]) for e in entries if "user" in e] == [MAX_JOURNALLED_TURN, len("say hi")]


def test_a_journal_line_past_the_cap_is_skipped_and_the_rest_resumed(tmp_path: Path,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(chat_command, "MAX_JOURNAL_LINE", 1000)
    journal = tmp_path / "s.jsonl"
    lines = [{"user": "turn left"}, {"user": "x" * 5000}, {"user": "say hi"}]
    journal.write_text("".join(json.dumps(e) + "\n" for e in lines), encoding="utf-8")
    entries, problems = read_journal(journal)
    assert [e["user"] for e in entries] == ["turn left", "say hi"]
    assert problems == ["line 2: longer than 1000 bytes, skipped"]
