"""Standard input, output paths and the disk, as they really are: issue 19's items 6, 8-10, 25-29.

Closed stdin, bytes that are not UTF-8, an output path that is an input, a read-only home or working
folder, a disk that fills up part way: each gets one clear line that says read or write and names the
path, and nothing the person had is overwritten.  A full disk is simulated with the file-size limit
(`RLIMIT_FSIZE`: writes past it fail with EFBIG, as they fail with ENOSPC on a full disk, in our code
and in rerun's writer thread alike); a read-only folder with `chmod`, or, as root (whom permissions do
not stop), with a read-only bind mount in a mount namespace of the command's own.
"""

from __future__ import annotations

import functools
import json
import os
import resource
import shutil
import subprocess
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from paths import PROGRAMS, ROOT

IGL = str(Path(sys.executable).with_name("igl"))
COFFEE = PROGRAMS / "getcoffee.ig"
ASKED = PROGRAMS / "asked_door.ig"


class Done:
    """A finished `igl` command: exit code and both streams, decoded as a terminal would show them."""

    def __init__(self, done: subprocess.CompletedProcess[bytes]) -> None:
        self.returncode = done.returncode
        self.stdout = done.stdout.decode("utf-8", errors="replace")
        self.stderr = done.stderr.decode("utf-8", errors="replace")


def igl(*args: str | Path, cwd: Path, home: Path | None = None, stdin: bytes | str | None = b"",
        closed_stdin: bool = False, file_limit: int | None = None, prefix: list[str] | None = None,
        timeout: float = 300) -> Done:
    env = {k: v for k, v in os.environ.items() if k != "RUST_LOG"}  # rerun's raw log must be off by our doing
    env["IGL_HOME"] = str(home or cwd / "home")
    env["COLUMNS"] = "400"  # one message, one line: what the tests look for is not wrapped

    def before() -> None:
        if closed_stdin:
            os.close(0)
        if file_limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_limit, file_limit))

    data = stdin.encode() if isinstance(stdin, str) else stdin
    done = subprocess.run([*(prefix or []), IGL, *map(str, args)], cwd=cwd, input=None if closed_stdin else data,
                          stdin=subprocess.DEVNULL if closed_stdin else None, capture_output=True, timeout=timeout,
                          check=False, env=env, preexec_fn=before)
    result = Done(done)
    assert "Traceback" not in result.stderr, result.stderr
    return result


@functools.cache
def _can_mount() -> str | None:
    """None when a private read-only bind mount can be made here; else why not."""
    if shutil.which("unshare") is None:
        return "no unshare command"
    tried = subprocess.run(["unshare", "-m", "true"], capture_output=True, text=True, check=False)
    return None if tried.returncode == 0 else f"unshare -m failed: {tried.stderr.strip()}"


@pytest.fixture
def read_only() -> Iterator[Callable[[Path], list[str]]]:
    """`read_only(folder)`: the command prefix under which `folder` is read-only (and its contents kept)."""
    restore: list[Path] = []

    def make(folder: Path) -> list[str]:
        folder.mkdir(parents=True, exist_ok=True)
        if os.geteuid() != 0:
            for path in (folder, *folder.rglob("*")):
                path.chmod(0o555 if path.is_dir() else 0o444)
                restore.append(path)
            return []
        why = _can_mount()
        if why is not None:
            pytest.skip(f"root here, and a read-only folder needs a mount namespace: {why}")
        return ["unshare", "-m", "sh", "-c",
                'mount --bind "$0" "$0" && mount -o remount,ro,bind "$0" && exec "$@"', str(folder)]

    yield make
    for path in restore:
        path.chmod(0o755 if path.is_dir() else 0o644)


# -- 6: an output path that is an input -------------------------------------------------------------------
@pytest.mark.parametrize("how", ["same", "symlink", "hardlink"])
def test_run_refuses_an_rrd_that_is_the_program(tmp_path: Path, how: str) -> None:
    program = tmp_path / "p.ig"
    shutil.copy(COFFEE, program)
    target = {"same": program, "symlink": tmp_path / "link.ig", "hardlink": tmp_path / "hard.ig"}[how]
    if how == "symlink":
        target.symlink_to(program)
    elif how == "hardlink":
        target.hardlink_to(program)
    done = igl("run", program, "--world", "coffee", "--rrd", target, cwd=tmp_path)
    assert done.returncode == 2 and f"it is the program file {program}" in done.stderr
    assert program.read_bytes() == COFFEE.read_bytes()  # nothing written
    assert not (tmp_path / "home" / "runs").exists() or not any((tmp_path / "home" / "runs").iterdir())


def test_outputs_never_overwrite_the_world_file(tmp_path: Path) -> None:
    world = tmp_path / "w.yaml"
    shutil.copy(ROOT / "sim" / "worlds" / "office.yaml", world)
    before = world.read_bytes()
    shown = igl("world", "show", world, "--png", world, cwd=tmp_path)
    assert shown.returncode == 2 and f"it is the world file {world}" in shown.stderr
    ran = igl("run", COFFEE, "--world", world, "--rrd", world, cwd=tmp_path)
    assert ran.returncode == 2 and f"it is the world file {world}" in ran.stderr
    assert world.read_bytes() == before


def test_corpus_results_are_refused_over_a_case_or_into_a_folder(tmp_path: Path) -> None:
    case, program = tmp_path / "getcoffee.yaml", tmp_path / "getcoffee.ig"
    shutil.copy(PROGRAMS / "getcoffee.yaml", case)
    shutil.copy(COFFEE, program)
    over = igl("corpus", case, "--junit", program, "--jobs", "1", cwd=tmp_path)
    assert over.returncode == 2 and f"it is the program file {program}" in over.stderr
    assert program.read_bytes() == COFFEE.read_bytes()
    into = igl("corpus", case, "--json", tmp_path, "--jobs", "1", cwd=tmp_path)  # 27: it said "cannot read"
    assert into.returncode == 2 and f"--json {tmp_path} is a folder; give a file name" in into.stderr
    assert "passed" not in into.stdout  # said before the cases ran


# -- 8: bytes that are not UTF-8 ----------------------------------------------------------------------------
def test_chat_reads_bytes_that_are_not_utf8_as_replacement_characters(tmp_path: Path) -> None:
    done = igl("chat", "--script", "-", "--json", cwd=tmp_path, stdin=b"say \xff\xfe hi\n")
    assert done.returncode == 0
    assert json.loads(done.stdout)["transcript"][0]["reply"].startswith('Added step 1: say "\ufffd\ufffd hi"')


def test_translate_reads_stdin_for_dash_and_replaces_bytes_that_are_not_utf8(tmp_path: Path) -> None:
    done = igl("translate", "-", cwd=tmp_path, stdin=b"say \xff\xfe hi\n")  # 25: it translated the text "-"
    assert done.returncode == 0 and 'Say("\ufffd\ufffd hi")' in done.stdout
    plain = igl("translate", "-", cwd=tmp_path, stdin="turn left\nthen take a picture\n")
    assert plain.returncode == 0 and "Photo()" in plain.stdout
    lines = igl("translate", "--jsonl", "-", cwd=tmp_path, stdin=b"say \xff hi\n")
    assert lines.returncode == 0 and json.loads(lines.stdout)["status"] == "complete"


@pytest.mark.parametrize("command", [["check", "-"], ["fmt", "-"], ["run", "-"]])
def test_a_program_that_is_not_utf8_on_stdin_is_one_error(tmp_path: Path, command: list[str]) -> None:
    done = igl(*command, cwd=tmp_path, stdin=b'P(V(1, do Say("\xff") then 2), V(2, end)::nil)\n')
    assert done.returncode == 1 and "not UTF-8 text (byte 0xff)" in done.stderr


# -- 10: closed stdin ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("command", [["chat"], ["chat", "--script", "-"], ["check", "-"], ["fmt", "-"],
                                     ["run", "-"], ["translate", "--jsonl", "-"], ["translate", "-"]])
def test_a_closed_stdin_is_one_line_and_exit_1(tmp_path: Path, command: list[str]) -> None:
    done = igl(*command, cwd=tmp_path, closed_stdin=True)
    assert done.returncode == 1 and "cannot read standard input: it is closed" in done.stderr
    assert "Teach me" not in done.stdout  # the chat says so before it starts


def test_a_run_that_asks_with_stdin_closed_has_nobody_to_ask(tmp_path: Path) -> None:
    done = igl("run", ASKED, "--max-time", "5", cwd=tmp_path, closed_stdin=True)
    assert done.returncode == 3 and "stopped by a budget at step 1" in done.stdout


# -- 9: a read-only home, a full disk at start-up -------------------------------------------------------------
def test_a_read_only_home_lets_the_chat_go_on_unrecorded(tmp_path: Path,
                                                          read_only: Callable[[Path], list[str]]) -> None:
    home = tmp_path / "home"
    done = igl("chat", "--script", "-", cwd=tmp_path, home=home, prefix=read_only(home),
               stdin="say hi\nthat's all\ngo\n")
    assert done.returncode == 0
    assert f"cannot write {home}/sessions: " in done.stderr and "this session is not kept" in done.stderr
    assert "terminated at the end" in done.stdout and f"Not recorded: cannot write {home}/runs: " in done.stdout
    assert "something went wrong" not in done.stdout and "RuntimeError" not in done.stderr
    assert "session saved" not in done.stdout


def test_resuming_in_a_read_only_home_replays_and_says_what_is_not_kept(
        tmp_path: Path, read_only: Callable[[Path], list[str]]) -> None:
    home = tmp_path / "home"
    assert igl("chat", "--script", "-", cwd=tmp_path, home=home, stdin="say hi\n").returncode == 0
    [journal] = (home / "sessions").glob("*.jsonl")
    done = igl("chat", "--resume", "--script", "-", cwd=tmp_path, home=home, prefix=read_only(home),
               stdin="say bye\n")
    assert done.returncode == 0 and f"Resumed {journal.stem}: 1 turns" in done.stdout
    assert f"cannot write {journal.with_name(journal.stem + '.2.rrd')}: " in done.stderr
    assert f"cannot write {journal}: " in done.stderr and "the turns from now on are not kept" in done.stderr
    assert 'Added step 2: say "bye"' in done.stdout


def test_run_with_an_rrd_in_a_read_only_folder_says_cannot_write(
        tmp_path: Path, read_only: Callable[[Path], list[str]]) -> None:
    folder = tmp_path / "ro"
    done = igl("run", COFFEE, "--world", "coffee", "--rrd", folder / "x.rrd", cwd=tmp_path,
               prefix=read_only(folder))
    assert done.returncode == 1 and f"igl: cannot write {folder}/x.rrd: " in done.stderr


def test_a_full_disk_at_start_up_lets_the_chat_go_on_unkept(tmp_path: Path) -> None:
    done = igl("chat", "--script", "-", cwd=tmp_path, stdin="say hi\n", file_limit=0)
    assert done.returncode == 0 and 'Added step 1: say "hi"' in done.stdout
    assert ".jsonl: File too large; this session is not kept" in done.stderr


# -- 28: a full disk mid-chat -------------------------------------------------------------------------------
def test_a_disk_that_fills_during_a_chat_is_said_once_in_our_words(tmp_path: Path) -> None:
    done = igl("chat", "--script", "-", cwd=tmp_path, stdin="say hello\nthat's all\ngo\n", file_limit=60_000)
    assert done.returncode == 0 and "terminated at the end" in done.stdout
    assert "The recording is incomplete: cannot write " in done.stdout and "File too large" in done.stdout
    for raw in ("ERROR", "WARN", "RuntimeWarning", ".py:", "re_log", "re_sdk"):
        assert raw not in done.stderr, done.stderr


def test_a_journal_that_cannot_be_written_mid_chat_stops_the_session_and_says_how_to_resume(
        tmp_path: Path) -> None:
    home = tmp_path / "home"
    turns = "".join(f"say line {i}\n" for i in range(400))  # the journal passes 20 kB after a few dozen turns
    done = igl("chat", "--script", "-", cwd=tmp_path, home=home, stdin=turns, file_limit=20_000)
    [journal] = (home / "sessions").glob("*.jsonl")
    assert done.returncode == 1
    assert f"igl chat: cannot write {journal}: File too large; the session stops here" in done.stderr
    assert f"igl chat --resume {journal.stem}" in done.stderr


# -- 25: --max-steps 0, --resume "" ---------------------------------------------------------------------------
def test_max_steps_0_runs_no_step(tmp_path: Path) -> None:
    done = igl("run", COFFEE, "--world", "coffee", "--max-steps", "0", "--json", cwd=tmp_path)
    report = json.loads(done.stdout)
    assert done.returncode == 3 and report["steps"] == 0 and report["sim_time_s"] == 0 and report["vertex"] == 1


def test_n_steps_that_reach_the_end_terminate_within_a_budget_of_n() -> None:
    from fake_robot import FakeRobot

    from interpreter.executor import Budget, Executor
    from interpreter.syntax import parse

    result = Executor(parse('P(V(1, do Say("a") then 2), V(2, end)::nil)'), FakeRobot(),
                      budget=Budget(max_steps=1)).run()
    assert result.status == "terminated" and result.steps == 1


def test_resume_with_an_empty_id_is_an_error(tmp_path: Path) -> None:
    done = igl("chat", "--resume", "", "--script", "-", cwd=tmp_path, stdin="say hi\n")
    assert done.returncode == 1 and "'' is not a session id" in done.stderr and "Teach me" not in done.stdout


# -- 26: control characters in world names ------------------------------------------------------------------
def test_control_characters_in_a_world_file_are_shown_not_obeyed(tmp_path: Path) -> None:
    text = (ROOT / "sim" / "worlds" / "office.yaml").read_text(encoding="utf-8")
    text = text.replace("\nname: office\n", '\nname: "off\\e[31mice\\a"\n', 1)
    text = text.replace("name: barista", 'name: "bar\\e[2Jista"', 1)
    world = tmp_path / "odd.yaml"
    world.write_text(text, encoding="utf-8")
    program = tmp_path / "v.ig"
    program.write_text('P(V(1, do Navigate("nowhere") then 2), V(2, end)::nil)\n', encoding="utf-8")
    outputs = [igl("run", program, "--world", world, cwd=tmp_path),
               igl("check", program, "--world", world, cwd=tmp_path),
               igl("world", "show", world, "--png", tmp_path / "odd.png", cwd=tmp_path),
               igl("chat", "--world", world, "--script", "-", cwd=tmp_path, stdin="say hi\n")]
    for done in outputs:
        assert "\x1b" not in done.stdout + done.stderr and "\x07" not in done.stdout + done.stderr
    assert "there is no landmark 'nowhere' in the off\\u001b[31mice\\u0007 world" in outputs[0].stderr
    assert "bar\\u001b[2Jista" in outputs[1].stderr and "bar\\u001b[2Jista" in outputs[2].stdout
    assert "off\\u001b[31mice\\u0007" in outputs[3].stdout


# -- 27: read and write told apart --------------------------------------------------------------------------
def test_a_home_that_is_a_file_is_said_as_such(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.write_text("not a folder\n")
    chat = igl("chat", "--script", "-", cwd=tmp_path, home=home, stdin="say hi\n")
    assert chat.returncode == 0 and f"cannot write {home}/sessions: {home} is a file, not a folder" in chat.stderr
    listing = igl("sessions", cwd=tmp_path, home=home)
    assert listing.returncode == 1 and f"cannot read {home}: it is a file, not a folder" in listing.stderr


def test_a_sessions_file_is_said_as_such(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    (home / "sessions").write_text("")
    chat = igl("chat", "--script", "-", cwd=tmp_path, home=home, stdin="say hi\n")
    assert f"cannot write {home}/sessions: it is a file, not a folder" in chat.stderr
    listing = igl("sessions", cwd=tmp_path, home=home)
    assert listing.returncode == 1 and f"cannot read {home}/sessions: it is a file" in listing.stderr


def test_a_save_that_fails_says_cannot_write_and_where(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    (home / "tasks").write_text("")
    done = igl("chat", "--script", "-", "--json", cwd=tmp_path, home=home, stdin="say hi\ncall it greet\n")
    reply = json.loads(done.stdout)["transcript"][1]["reply"]
    assert "cannot write" in reply and f"{home}/tasks is a file, not a folder" in reply, reply
    assert "nothing is lost" in reply  # the task stays in the session


# -- 29: runs live under $IGL_HOME ----------------------------------------------------------------------------
def test_go_in_a_read_only_working_folder_runs_under_the_home(tmp_path: Path,
                                                              read_only: Callable[[Path], list[str]]) -> None:
    here, home = tmp_path / "checkout", tmp_path / "home"
    done = igl("chat", "--script", "-", "--json", cwd=here, home=home, prefix=read_only(here),
               stdin="say hi\nthat's all\ngo\n")
    [run] = json.loads(done.stdout)["runs"]
    assert run["status"] == "terminated" and Path(run["recording"]).is_relative_to(home / "runs")
    ran = igl("run", COFFEE, "--world", "coffee", "--json", cwd=here, home=home, prefix=read_only(here))
    assert ran.returncode == 0 and Path(json.loads(ran.stdout)["recording"]).is_relative_to(home / "runs")
