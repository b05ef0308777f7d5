"""The README's examples are tests (issue 20): its chat, its commands with their output, its edit phrasings.

The README is read here as it is, so an example that stops being true fails the suite (the README's own
"swap steps 1 and 3" once added a photo, and nothing caught it).  In an example, "…" or "..." stands for
text left out.
"""

from __future__ import annotations

import io
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from rich.console import Console

from dialogue.changes import Plan
from dialogue.chat_command import converse
from dialogue.session import Session
from sim.world import load_world

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
IGL = [sys.executable, "-m", "dialogue.cli"]


def blocks() -> list[str]:
    return re.findall(r"^```[a-z]*\n(.*?)^```", README, flags=re.MULTILINE | re.DOTALL)


def like(expected: str, actual: str) -> bool:
    """`actual` is `expected` with whitespace as it falls (wrapped, indented) and "…" / "..." standing for any
    text."""
    parts = re.split(r"…|\.\.\.", "".join(expected.split()))
    pattern = ".*?".join(re.escape(part) for part in parts)
    return re.fullmatch(pattern, "".join(actual.split()), flags=re.DOTALL) is not None


def chat_turns() -> list[tuple[str, str]]:
    block = next(b for b in blocks() if b.startswith("$ make chat"))
    turns: list[tuple[str, str]] = []
    for line in block.splitlines()[2:]:
        if line.startswith("you> "):
            turns.append((line[5:], ""))
        elif line.startswith("robot> "):
            turns[-1] = (turns[-1][0], line[7:])
        elif line.startswith(" ") and turns:
            turns[-1] = (turns[-1][0], turns[-1][1] + "\n" + line.strip())
    return turns


def test_the_readme_chat_is_what_the_chat_says(tmp_path: Path) -> None:
    turns = chat_turns()
    assert len(turns) >= 10
    talk = converse(load_world("office"), tmp_path / "tasks", iter([said for said, _ in turns]),
                    Console(file=io.StringIO()), show=False)
    replies = [t["reply"] for t in talk.transcript]
    assert len(replies) == len(turns)
    for (said, expected), actual in zip(turns, replies, strict=True):
        assert like(expected, actual), f"{said!r}: the README says {expected!r}, the chat says {actual!r}"


def shown_commands() -> list[tuple[str, str]]:
    """Each `$ igl …` the README shows with its output (not pipes, not the shared corpora)."""
    out = []
    for block in blocks():
        for m in re.finditer(r"^\$ (igl [^\n]*)\n(.*?)(?=^\$ |\Z)", block, flags=re.MULTILINE | re.DOTALL):
            command, output = m.group(1), m.group(2).strip()
            if "|" not in command.split("#")[0] and "../shared" not in command:
                out.append((command, output))
    return out


@pytest.mark.parametrize(("command", "output"), shown_commands(), ids=lambda x: x[:60])
def test_every_command_the_readme_shows_prints_what_it_shows(command: str, output: str) -> None:
    line, _, echo = command.partition("; echo $?")
    args = shlex.split(line)[1:]
    done = subprocess.run([*IGL, *args], cwd=ROOT, capture_output=True, text=True, timeout=120, check=False)
    printed = (done.stdout + done.stderr).strip() + (f"\n{done.returncode}" if echo is not None and "echo" in command
                                                     else "")
    assert like(output, printed), f"{command}: the README shows {output!r}, it printed {printed!r}"


def listed_subcommands() -> list[str]:
    names = set()
    for block in blocks():
        for m in re.finditer(r"^(?:\$ )?igl ([a-z]+)", block, flags=re.MULTILINE):
            names.add(m.group(1))
    return sorted(names)


@pytest.mark.parametrize("name", listed_subcommands())
def test_every_igl_command_the_readme_lists_exists(name: str) -> None:
    done = subprocess.run([*IGL, name, "--help"], cwd=ROOT, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    assert "usage" in done.stdout.lower()


TAUGHT = ["turn left", "take a photo", "wait 2 seconds", "turn right"]


@pytest.mark.parametrize(("said", "plan"), [
    ("lose the photo", ["turn 90° left", "wait 2 s", "turn 90° right"]),
    ("swap step two for a right turn", ["turn 90° left", "turn 90° right", "wait 2 s", "turn 90° right"]),
    ("make the second turn a left one", ["turn 90° left", "take a photo", "wait 2 s", "turn 90° left"]),
    ("ahead of the photo, say ready", ["turn 90° left", 'say "ready"', "take a photo", "wait 2 s", "turn 90° right"]),
    ("put the wait after the photo", ["turn 90° left", "take a photo", "wait 2 s", "turn 90° right"]),
    ("put the wait before the photo", ["turn 90° left", "wait 2 s", "take a photo", "turn 90° right"]),
    ("swap steps 1 and 3", ["wait 2 s", "take a photo", "turn 90° left", "turn 90° right"]),
    ("hang on, scrap that", ["turn 90° left", "take a photo", "wait 2 s"]),
    ("and again", [*["turn 90° left", "take a photo", "wait 2 s", "turn 90° right"], "turn 90° right"]),
    ("make that 60 degrees", ["turn 90° left", "take a photo", "wait 2 s", "turn 60° right"]),
    ("no, the other way", ["turn 90° left", "take a photo", "wait 2 s", "turn 90° left"]),
    ("actually, take a photo instead", ["turn 90° left", "take a photo", "wait 2 s", "take a photo"]),
])
def test_every_edit_the_readme_names_does_what_it_says(said: str, plan: list[str], tmp_path: Path) -> None:
    s = Session(load_world("office"), tmp_path / "tasks")
    for t in TAUGHT:
        s.turn(t)
    s.turn(said)
    assert [step.words for step in Plan.of(s.task).steps] == plan
