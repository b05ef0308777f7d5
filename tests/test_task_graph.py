"""The task is the graph: long tasks keep every step, later turns never touch earlier steps, undo is exact.

These talk to `Session` in-process (the chat's composition root without the terminal), so a
500-turn session takes seconds.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dialogue.session import Session
from interpreter.ast import Do
from interpreter.signature import turtlebot
from interpreter.statics import check
from sim.world import load_world

STEPS = ["go forward two meters", "turn left", "take a picture", "say step", "wait three seconds",
         "go to the kitchen", "turn right 45 degrees", "face north", "back up two feet", "go to the lab"]


@pytest.fixture(scope="module")
def office() -> object:
    return load_world("office")


def session(office: object, tmp_path: Path) -> Session:
    return Session(office, tmp_path / "tasks")


def test_a_task_taught_in_500_turns_keeps_all_500_steps(office: object, tmp_path: Path) -> None:
    s = session(office, tmp_path)
    for i in range(500):
        reply = s.turn(f"say number {i}" if i % 7 == 3 else STEPS[i % len(STEPS)])
        assert reply.text.startswith(f"Added step {i + 1}:"), (i, reply.text)
    assert s.turn("that's all").text.startswith("Done: that is the whole task (500 steps).")
    program = s.task.canonical()[0]
    assert len(program.vertices) == 501  # 500 steps and the end
    assert check(program, turtlebot()).ok
    said = [v.content.action.args[0] for v in program.vertices
            if isinstance(v.content, Do) and v.content.action.name == "Say"]
    assert said[:4] == ["number 3", "number 10", "step", "number 17"] and "number 493" in said


def test_a_later_turn_never_changes_an_earlier_step(office: object, tmp_path: Path) -> None:
    s = session(office, tmp_path)
    for words in STEPS[:6]:
        s.turn(words)
    def actions(graph: dict[int, object]) -> dict[int, object]:
        return {k: getattr(c, "action", None) for k, c in graph.items()}  # what each step does, not its edges

    before = actions(dict(s.task.graph.vertices))
    s.turn("move forward")
    s.turn("about three meters I guess")  # an answer completes only its own step
    s.turn("no, four meters")  # a correction changes only the step it corrects
    s.turn("and again")
    after = actions(dict(s.task.graph.vertices))
    assert {k: after[k] for k in before} == before
    assert len(after) == len(before) + 2


def test_undo_restores_each_earlier_graph_exactly(office: object, tmp_path: Path) -> None:
    s = session(office, tmp_path)
    states = [s.task.program_text()]
    for words in ["turn left", "take a picture", "no, turn right", "delete step 1", "insert wait 2 seconds "
                  "before step 1", "if you see the crate say hi otherwise say bye", "move step 1 to the end"]:
        s.turn(words)
        states.append(s.task.program_text())
    assert len(set(states)) == len(states), "every turn above changes the task"
    for state in reversed(states[:-1]):
        assert s.turn("undo").text.startswith("Undone: ")
        assert s.task.program_text() == state
    assert s.turn("undo").text.startswith("There is nothing to undo.")


def test_each_change_is_said_back_exactly(office: object, tmp_path: Path) -> None:
    s = session(office, tmp_path)
    said = [s.turn(t).text for t in ("go to the kitchen", "say hello", "turn left", "swap step two for a right turn",
                                     "lose the picture", "ahead of the turn, say ready", "the second one",
                                     "make it 45 degrees", "delete step 9", "undo")]
    assert said[0].startswith("Added step 1: go to the kitchen.")
    assert said[3].startswith('Replaced step 2: say "hello" → turn 90° right.')
    assert said[4].startswith("I can't find a step like 'the picture', so I changed nothing.")
    assert said[5] == "Do you mean step 2 (turn 90° right) or step 3 (turn 90° left)?"  # two turns: it asks
    assert said[6].startswith('Inserted before step 3: say "ready".')
    # the last step says something, so "45 degrees" is not its value: the turn it belongs to is asked about
    assert said[7] == "Should I change step 2 (turn 90° right) to 45 degrees?"  # the turn taught or changed last
    assert said[8].startswith("There is no step 9: the task has 4 steps, so I changed nothing.")


def test_a_saved_task_is_found_inside_an_instruction_and_wins_over_the_ordinary_reading(office: object,
                                                                                           tmp_path: Path) -> None:
    s = session(office, tmp_path)
    s.turn("turn around and take a photo")
    saved = s.turn("save this as turn around").text
    assert saved.startswith("Saved 'turn around' (2 steps,") and "started a new task" in saved
    assert "is also something I understand on its own" in saved
    assert s.task.empty  # saving closed the task
    s.turn("go to the lab")
    used = s.turn("and then turn around please").text
    assert used.startswith("Using your task 'turn around'. Added steps 2-3: turn 180° left (turn around); "
                           "take a photo.")
    assert s.turn("what is turn around?").text.startswith("'turn around' is:\n1. Turn 180° left (turn around).")


def test_read_back_nests_branches_and_says_what_is_missing(office: object, tmp_path: Path) -> None:
    s = session(office, tmp_path)
    for words in ("go to the kitchen", "if the coffee machine is on take a photo", "say it's off", "go to the hallway",
                  "move forward"):
        s.turn(words)
    plan = s.turn("what's the plan").text.splitlines()
    assert plan == ["1. Go to the kitchen.", '2. If you answer yes to "is the coffee machine on?":',
                    "   3. Take a photo.", "   Otherwise:", '   4. Say "it\'s off".', "5. Go to the hallway.",
                    "6. Move forward — how far?"]
    s.turn("two meters")
    s.turn("if you see the crate take a picture")
    assert s.turn("what's the plan").text.splitlines()[-3:] == [
        "7. If I see the crate:", "   8. Take a photo.", "   Otherwise: — what should I do? (not decided yet)"]
