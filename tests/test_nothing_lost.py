"""Nothing acknowledged is lost: the task library, run folders and journals under real processes.

These are the data-loss defects of issue 11, each reproduced the way it was found: with real
`igl` processes started at once, killed, or resumed, never with mocks.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

from interpreter.syntax import parse

IGL = str(Path(sys.executable).with_name("igl"))


def _env(home: Path) -> dict[str, str]:
    return {**os.environ, "IGL_HOME": str(home)}


def chat(home: Path, *turns: str, extra: tuple[str, ...] = (),
         cwd: Path | None = None) -> tuple[dict[str, object], str]:
    script = home.parent / f"script-{time.monotonic_ns()}.txt"
    script.write_text("\n".join(turns) + "\n", encoding="utf-8")
    done = subprocess.run([IGL, "chat", "--script", str(script), "--json", *extra], capture_output=True, text=True,
                          env=_env(home), cwd=cwd or home.parent, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr, done.stderr
    return json.loads(done.stdout), done.stderr


def session_id(stderr: str) -> str:
    m = re.search(r"\(session saved: (\S+);", stderr)
    assert m, stderr
    return m.group(1)


def test_resume_replays_a_save_without_writing_the_library(tmp_path: Path) -> None:
    home = tmp_path / "home"
    _, first = chat(home, "say one", "call this task k1")
    chat(home, "say two", "call this task k1")
    (task,) = (home / "tasks").glob("*.ig")
    newer = task.read_text(encoding="utf-8")
    assert '"two"' in newer
    chat(home, extra=("--resume", session_id(first)))
    assert task.read_text(encoding="utf-8") == newer  # session A's old k1 did not come back over B's


def test_two_runs_in_the_same_second_get_folders_of_their_own(tmp_path: Path) -> None:
    program = tmp_path / "photo.ig"
    program.write_text("P(V(1, do Photo() then 2), V(2, end)::nil)\n", encoding="utf-8")
    runs = [subprocess.Popen([IGL, "run", str(program), "--json"], cwd=tmp_path, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=_env(tmp_path / "home")) for _ in range(3)]
    reports = [json.loads(r.communicate(timeout=300)[0]) for r in runs]
    folders = {Path(r["photos"][0]).parent.parent for r in reports}
    assert len(folders) == 3  # even when all three started in the same second
    for folder in folders:
        assert (folder / "run.rrd").stat().st_size > 0 and len(list((folder / "photos").glob("*.png"))) == 1


def test_several_runs_in_one_scripted_chat_keep_every_recording(tmp_path: Path) -> None:
    data, _ = chat(tmp_path / "home", "take a picture", "that's all", "go", "go", "go")
    recordings = [r["recording"] for r in data["runs"]]  # type: ignore[union-attr]
    assert len(recordings) == 3 and len(set(recordings)) == 3
    assert all(Path(r).is_absolute() and Path(r).stat().st_size > 0 for r in recordings)


def test_task_names_map_to_files_without_collisions(tmp_path: Path) -> None:
    home = tmp_path / "home"
    data, _ = chat(home, "turn left", "call this task 日本語", "turn right", "call this task 咖啡", "say hi",
                   "call this task café", "say hello", "call this task cafe", "😀", "!!!")
    tasks = data["tasks"]
    assert set(tasks) == {"日本語", "咖啡", "café", "cafe"}  # type: ignore[arg-type]
    assert len(list((home / "tasks").glob("*.ig"))) == 4
    said = [t["reply"] for t in data["transcript"]]  # type: ignore[index, union-attr]
    assert not any(s.startswith("Using your task") for s in said[-2:])  # "😀" and "!!!" load nothing


def test_replacing_a_task_is_said_and_undoable(tmp_path: Path) -> None:
    home = tmp_path / "home"
    data, _ = chat(home, "say bye", "call this task patrol", "say yo", "call this task patrol")
    said = [t["reply"] for t in data["transcript"]]  # type: ignore[index, union-attr]
    assert "It replaces the task 'patrol' you had (1 step)" in said[-1] and "undo" in said[-1]
    data, _ = chat(home, "say hey", "call this task patrol", "undo")
    assert data["tasks"] == {"patrol": 'P(V(1, do Say("yo") then 2),\nV(2, end)\n::nil)\n'}


def test_another_sessions_change_is_said_when_saving_over_it(tmp_path: Path) -> None:
    home = tmp_path / "home"
    script = tmp_path / "slow.txt"
    # session A saves, session B saves the same name, then A saves again: A is told B had changed it
    a = subprocess.Popen([IGL, "chat", "--script", "-", "--json"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=_env(home), cwd=tmp_path)
    assert a.stdin is not None
    a.stdin.write("say one\ncall this task shared\n")
    a.stdin.flush()
    task = home / "tasks" / "shared.ig"
    deadline = time.monotonic() + 300
    while not task.exists():  # A's first save is made: B saves over it now, never before
        assert time.monotonic() < deadline and a.poll() is None, "session A never saved"
        time.sleep(0.05)
    chat(home, "say two", "call this task shared")
    a.stdin.write("say three\ncall this task shared\n")
    out, _ = a.communicate(timeout=300)
    said = [t["reply"] for t in json.loads(out)["transcript"]]
    assert "another session had changed" in said[-1], said[-1]
    assert '"three"' in task.read_text(encoding="utf-8")
    script.unlink(missing_ok=True)


def test_saves_are_atomic_under_two_writers_and_a_reader(tmp_path: Path) -> None:
    home = tmp_path / "home"
    turns = []
    for i in range(25):
        turns += [f"say hello {i}", "call this task shared"]
    scripts = []
    for k in range(2):
        path = tmp_path / f"writer{k}.txt"
        path.write_text("\n".join(turns) + "\n", encoding="utf-8")
        scripts.append(path)
    task = home / "tasks" / "shared.ig"
    seen: list[str] = []
    bad: list[str] = []
    stop = threading.Event()

    def reader() -> None:
        while not stop.is_set():
            try:
                text = task.read_text(encoding="utf-8")
            except FileNotFoundError:
                continue
            seen.append(text)
            try:
                assert text.startswith("# task: shared\n")
                parse(text)
            except Exception as err:  # every broken read is a finding
                bad.append(f"{err!r}: {text[:80]!r}")

    watcher = threading.Thread(target=reader)
    watcher.start()
    writers = [subprocess.Popen([IGL, "chat", "--script", str(p)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True, env=_env(home), cwd=tmp_path) for p in scripts]
    for w in writers:
        w.communicate(timeout=300)
    stop.set()
    watcher.join()
    assert seen and not bad, bad[:3]


def test_a_change_made_during_a_run_survives_a_resume(tmp_path: Path) -> None:
    home = tmp_path / "home"
    data, err = chat(home, "move forward 3 meters", "take a picture", "that's all", "@1 stop, turn right instead",
                     "go")
    changed = data["program"]
    assert isinstance(changed, str) and "Move(0, 0, -1.5708" in changed and "Move(3, 0, 0" not in changed
    resumed, _ = chat(home, extra=("--resume", session_id(err)))
    assert resumed["program"] == changed  # the step changed during the run, not the one taught before it


def _turns_in(recording: Path) -> int:
    from rerun.chunk import RrdReader

    reader = RrdReader(recording)
    seen: set[int] = set()
    for chunk in reader.stream(store=reader.recordings()[0]):
        if chunk.entity_path == "/chat" and "turn" in chunk.timeline_names:
            seen |= set(chunk.to_record_batch().column("turn").to_pylist())
    return len(seen)


def test_resume_keeps_the_teaching_recording_and_continues_it_in_a_new_one(tmp_path: Path) -> None:
    home = tmp_path / "home"
    _, err = chat(home, "turn left", "take a picture")
    first = home / "sessions" / f"{session_id(err)}.rrd"
    before = first.read_bytes()
    assert _turns_in(first) == 2
    chat(home, "say hello", "that's all", extra=("--resume", session_id(err)))
    assert first.read_bytes() == before  # the earlier recording is whole
    [second] = (home / "sessions").glob(f"{session_id(err)}.*.rrd")
    assert _turns_in(second) == 4  # the replayed turns, then the new ones


def _replies(sessions: Path) -> int:
    """How many replies the chat's journals hold: how far a running chat has got."""
    journals = list(sessions.glob("*.jsonl")) if sessions.is_dir() else []
    return sum(j.read_text(encoding="utf-8", errors="replace").count('{"reply"') for j in journals)


def test_a_kill_during_saves_leaves_a_whole_task_and_a_resumable_journal(tmp_path: Path) -> None:
    home = tmp_path / "home"
    turns = []
    for i in range(60):
        turns += [f"say hello {i}", "call this task shared"]
    script = tmp_path / "saves.txt"
    script.write_text("\n".join(turns) + "\n", encoding="utf-8")
    child = subprocess.Popen([IGL, "chat", "--script", str(script)], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=_env(home), cwd=tmp_path)
    task = home / "tasks" / "shared.ig"
    deadline = time.monotonic() + 300
    sessions = home / "sessions"
    while _replies(sessions) < 10:  # five saves acknowledged, 55 to go: the kill lands among them, not by a sleep
        assert time.monotonic() < deadline and child.poll() is None, "the chat never got through five saves"
        time.sleep(0.02)
    child.kill()  # SIGKILL, somewhere in the middle of the saves
    child.wait(timeout=60)
    text = task.read_text(encoding="utf-8")
    assert text.startswith("# task: shared\n") and parse(text)  # the old task or the new one, never half
    [journal] = (home / "sessions").glob("*.jsonl")
    said = [json.loads(line)["user"] for line in journal.read_text(encoding="utf-8").splitlines()
            if line.startswith('{"user"')]
    resumed, _ = chat(home, "what's the plan", extra=("--resume", journal.stem))
    replayed = [t["user"] for t in resumed["transcript"]]  # type: ignore[index, union-attr]
    assert replayed[:len(said)] == said  # every turn the killed chat had acknowledged
    assert task.read_text(encoding="utf-8") == text  # and the replay wrote nothing
