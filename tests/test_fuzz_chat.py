"""Fuzzing the chat and its journal: random turns through `converse`, random damage to a journal.

The laws: no turn raises or ends in "something went wrong" (an internal error the chat had to
swallow), every turn is journalled before its reply, and a journal damaged anywhere still resumes
every entry that survived intact, with `igl sessions` listing it.  Budgets are small enough for
`make test`; the same tests with more examples are a longer fuzz run.
"""

from __future__ import annotations

import io
import json
import random
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from rich.console import Console

from dialogue.chat_command import LEAVE, Conversation, _resume, converse, list_sessions, read_journal
from dialogue.session import Session
from sim.world import load_world

OFFICE = load_world("office")
SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])

PHRASES = ["go forward two meters", "turn left", "take a picture of the crate", "say hello", "undo", "that's all",
           "call this task patrol", "then do patrol", "change step 1 to turn right", "delete step 2",
           "if you see the barista say hi", "no, left", "what's the plan", "start over", "repeat that 100000000 times",
           "move forward 1e400 meters", "twice twice twice", "[bold red]boom", "call this task [/]", "delete the [/]",
           "P(V(1, end), nil)", 'P(V(1, do Say("x") then 2), V(2, end)::nil)', "\x1b[31m", "\x1b]0;title\x07",
           "\x00\x01\x02", "日本語", "😀", "!!!", "..", "insert wait 2 seconds before step 1", "yes", "no",
           "call this task " + "x" * 300, "go to the " + "very " * 200 + "far kitchen", "show me the program"]
NOISE = st.text(alphabet=st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=40)
TURNS = st.lists(st.one_of(st.sampled_from(PHRASES), NOISE,
                           st.tuples(st.sampled_from(PHRASES), NOISE).map(" ".join)), min_size=1, max_size=8)


def _quiet() -> Console:
    return Console(file=io.StringIO(), width=120)


@SETTINGS
@given(TURNS)
@example(["QUIT"])  # found by this test: the leave word was not journalled
@example(["go to the kitchen", "bye", "turn left"])
def test_random_turns_never_break_the_chat_and_are_all_journalled(turns: list[str]) -> None:
    folder = Path(tempfile.mkdtemp())
    journal = folder / "s.jsonl"
    talk = converse(OFFICE, folder / "tasks", iter(turns), _quiet(), journal_path=journal, show=False,
                    conversation=Conversation(Session(OFFICE, folder / "tasks")))
    replies = [t["reply"] for t in talk.transcript]
    assert not any(r.startswith("Sorry, something went wrong") for r in replies), (turns, replies)
    entries, problems = read_journal(journal)
    assert not problems
    ended = next((i for i, t in enumerate(turns) if LEAVE.fullmatch(t.strip().lower())), None)
    said = turns if ended is None else turns[:ended + 1]  # "QUIT" ends the session: the turns after it are not read
    assert [e["user"] for e in entries if "user" in e] == said
    assert not any("error" in e for e in entries)


def _damage(data: bytes, rng: random.Random) -> bytes:
    out = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        kind = rng.choice(["flip", "cut", "garbage", "nul", "wrong"])
        at = rng.randrange(len(out) + 1)
        if kind == "flip" and out:
            out[min(at, len(out) - 1)] ^= 1 << rng.randrange(8)
        elif kind == "cut":
            del out[at:]
        elif kind == "garbage":
            out[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 20)))
        elif kind == "nul":
            out[at:at] = b"\n\x00\x00\n"
        else:
            out[at:at] = b'\n{"user": 5}\n{"change": {"vertex": "x"}}\n'
    return bytes(out)


@SETTINGS
@given(st.integers(0, 2**32 - 1))
def test_a_damaged_journal_resumes_every_intact_turn(seed: int) -> None:
    rng = random.Random(seed)
    folder = Path(tempfile.mkdtemp())
    journal = folder / "s.jsonl"
    turns = ["go forward two meters", "turn left", "say hello", "take a picture", "that's all"]
    lines = [json.dumps({"user": t}) + "\n" + json.dumps({"reply": "ok"}) for t in turns]
    damaged = _damage(("\n".join(lines) + "\n").encode(), rng)
    journal.write_bytes(damaged)
    intact = []
    for raw in damaged.split(b"\n"):
        try:
            entry = json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, ValueError):
            continue
        if isinstance(entry, dict) and isinstance(entry.get("user"), str):
            intact.append(entry["user"])
    session = Session(OFFICE, folder / "tasks")
    transcript: list[dict[str, str]] = []
    _resume(journal, session, transcript, _quiet())
    assert [t["user"] for t in transcript] == intact  # nothing readable is lost, nothing unreadable is guessed


def test_sessions_lists_every_journal_beside_a_broken_one(tmp_path: Path, monkeypatch: object,
                                                          capsys: object) -> None:
    import pytest

    assert isinstance(monkeypatch, pytest.MonkeyPatch) and isinstance(capsys, pytest.CaptureFixture)
    sessions = tmp_path / "sessions"
    sessions.mkdir()
    (sessions / "a-good.jsonl").write_text('{"user": "turn left"}\n', encoding="utf-8")
    (sessions / "b-bad.jsonl").write_bytes(b"\xff\xfe\x00garbage\n{\"user\": 5}\n")
    monkeypatch.setenv("IGL_HOME", str(tmp_path))
    assert list_sessions(None) == 0  # type: ignore[arg-type]
    out = capsys.readouterr().out
    assert "a-good" in out and "b-bad" in out and "unreadable line(s) skipped" in out


def test_a_superscript_digit_is_not_a_number_to_count_with(tmp_path: Path) -> None:
    # found by the random-turns test above: "²".isdigit() holds, but int("²") fails
    from dialogue.session import Session

    session = Session(OFFICE, tmp_path / "tasks")
    for turn in ("TUNR ²", "turn ² degrees", "repeat that ² times"):
        assert not session.turn(turn).text.startswith("Sorry, something went wrong")
