"""Issue 20's kinds of phrasing, each fixed as a class: the tuned cases' floor and one test per class.

The cases themselves (`corpus/dialogue_classes/`) were written by someone who never saw the chat's code;
their held-out siblings (`benchmarks/heldout_dialogue_classes/`) are scored by the benchmarks, never here.
"""

from __future__ import annotations

import io
import tempfile
from pathlib import Path

import pytest
from rich.console import Console

from dialogue.changes import Plan
from dialogue.chat_command import converse
from dialogue.corpus_runner import run_dialogue
from dialogue.session import Session
from sim.world import load_world

OFFICE = load_world("office")
CLASSES = Path(__file__).resolve().parent.parent / "corpus" / "dialogue_classes"


def session(*turns: str) -> tuple[Session, list[str]]:
    s = Session(OFFICE, Path(tempfile.mkdtemp()) / "tasks")
    return s, [s.turn(t).text for t in turns]


def steps(s: Session) -> list[str]:
    return [step.words for step in Plan.of(s.task).steps]


@pytest.mark.xdist_group("dialogue_classes")
def test_the_tuned_class_dialogues_hold_their_floor() -> None:
    results = [run_dialogue(p) for p in sorted(CLASSES.glob("*.yaml"))]
    right = sum(r.passed for r in results)
    assert len(results) == 120
    assert right >= 117, f"{right} of {len(results)}: " + ", ".join(r.name for r in results if not r.passed)


@pytest.mark.parametrize(("asked", "said"), [("move forward", "take a photo"), ("wait", "say hello"),
                                             ("turn", "then wait five seconds"), ("face", "go to the lab")])
def test_a_new_instruction_while_a_value_is_asked_for_is_a_new_step_and_the_question_stays(
        asked: str, said: str) -> None:
    s, replies = session(asked, said)
    assert len(steps(s)) == 2
    assert replies[1].startswith("Added step 2")
    assert s.task.first_hole() is not None and replies[1].endswith(s.task.first_hole().question)  # type: ignore[union-attr]


def test_an_answer_while_a_value_is_asked_for_is_still_the_answer() -> None:
    s, _ = session("move forward", "go a metre")
    assert steps(s) == ["move forward 1 m"]
    s, _ = session("turn", "turn left")
    assert steps(s) == ["turn 90° left"]


def test_it_is_the_thing_the_same_sentence_named_not_the_last_place() -> None:
    s, _ = session("go to the lab", "go to the shovel and take a photo of it",
                   "take a picture of the red cone and then go to it")
    assert steps(s)[2] == "turn to face the shovel" and steps(s)[-1] == "go to the red cone"
    s, _ = session("go to the office", "if the printer is free, take a picture of it")
    assert "turn to face the office" not in steps(s)


def test_not_the_one_the_other_renames_in_the_step_that_named_it() -> None:
    s, replies = session("go to the kitchen", "say good morning", "not the kitchen, the lab")
    assert steps(s) == ["go to the lab", 'say "good morning"']
    assert replies[-1].startswith("Changed step 1: go to the kitchen → go to the lab")


@pytest.mark.parametrize(("taught", "said", "now"), [
    ("turn right 90 degrees", "the turn should be left not right", "turn 90° left"),
    ("move forward 3 meters", "make the move two metres not three", "move forward 2 m"),
    ("turn left 45 degrees", "actually the turn should be 30 degrees", "turn 30° left"),
])
def test_a_value_or_direction_said_against_a_step_changes_it(taught: str, said: str, now: str) -> None:
    s, _ = session(taught, "take a photo", said)
    assert steps(s) == [now, "take a photo"]


def test_command_words_are_never_respelled_into_other_commands() -> None:
    s, _ = session("go to the kitchen", "say morning", "take a photo", "swap steps 1 and 3")
    assert steps(s) == ["take a photo", 'say "morning"', "go to the kitchen"]
    s, _ = session("go to the kitchen", "take a photo", "delte step 2")
    assert steps(s) == ["go to the kitchen"]


def test_saved_tasks_two_in_a_sentence_twice_and_by_name() -> None:
    s, replies = session("go to the kitchen", "take a photo", "call it kitchen check", "go to the lab", "say lab",
                         "call it lab check", "do the kitchen check and then the lab check", "do lab check twice",
                         "before the lab check, say hi")
    assert "Using your task 'kitchen check'. Using your task 'lab check'." in replies[6]
    assert steps(s) == ["go to the kitchen", "take a photo", 'say "hi"', "go to the lab", 'say "lab"',
                        "go to the lab", 'say "lab"', "go to the lab", 'say "lab"']


def test_places_asked_for_are_named_and_say_it_again_says_the_words() -> None:
    s, replies = session("what places do you know?", "say good morning", "say it again")
    assert all(place in replies[0] for place in ("kitchen", "lab", "office", "hallway", "storeroom"))
    assert steps(s) == ['say "good morning"', 'say "good morning"']


def test_a_new_one_starts_a_new_task_with_its_first_steps() -> None:
    s, replies = session("go to the lab", "ok new one. go to the kitchen")
    assert steps(s) == ["go to the kitchen"]
    assert replies[-1].startswith("Started a new task.") and "Added step 1: go to the kitchen" in replies[-1]


def test_a_goodbye_after_other_words_does_them_then_ends_the_session(tmp_path: Path) -> None:
    lines = iter(["go to the lab", "right, I'm done for today, bye", "go to the kitchen"])
    talk = converse(OFFICE, tmp_path / "tasks", lines, Console(file=io.StringIO()), show=False)
    assert [t["user"] for t in talk.transcript] == ["go to the lab", "right, I'm done for today, bye"]
    assert "Done" in talk.transcript[-1]["reply"] and talk.transcript[-1]["reply"].endswith("Bye!")
    assert talk.session.final_program_text() is not None
