"""Nothing is silent: when the act or the step meant is uncertain, the robot asks and changes nothing.

Two kinds of test.  The first puts the classifier's uncertainty in directly: for every act that
changes the task (and the session moves), the scores are made low and split, on words that are
neither an instruction nor an edit's shape, and the reply must be a question with the task as it
was.  The second gives real turns whose meaning is unclear in context (two steps fit, a value
that would change a step's kind, an answer with no question asked) and checks the same.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

import dialogue.policy
import dialogue.session
from dialogue.session import Session
from sim.world import load_world

CHANGING = ["undo", "delete", "replace", "insert", "move", "restart", "run", "finish", "save", "repeat"]


@pytest.fixture(scope="module")
def office() -> object:
    return load_world("office")


def taught(office: object, tmp_path: Path, *turns: str) -> Session:
    s = Session(office, tmp_path / "tasks")
    for t in turns or ("turn left", "take a picture", "go to the kitchen"):
        s.turn(t)
    return s


def unsure(act: str, runner_up: str) -> dict[str, float]:
    from graphbuilder.act_data import ACTS

    rest = (1.0 - 0.3 - 0.25) / (len(ACTS) - 2)
    return {a: 0.3 if a == act else 0.25 if a == runner_up else rest for a in ACTS}


@pytest.mark.parametrize("act", CHANGING)
def test_an_unsure_act_is_asked_about_and_changes_nothing(office: object, tmp_path: Path, act: str,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    s = taught(office, tmp_path)
    before, history = s.task.program_text(), len(s.history)
    scores = unsure(act, "smalltalk" if act != "undo" else "restart")
    real = dialogue.session.read_turn

    def read(text: str, world: Any, **kw: Any) -> Any:
        translation, _ = real(text, world, **kw)
        return translation, dict(scores)

    monkeypatch.setattr(dialogue.session, "read_turn", read)
    monkeypatch.setattr(dialogue.policy, "score_text", lambda text: dict(scores))
    reply = s.turn("hmm, zorp blick").text  # words with no shape of their own: only the scores speak
    assert reply.rstrip().endswith("?"), reply
    assert s.task.program_text() == before and len(s.history) == history, reply


@pytest.mark.parametrize(("turns", "unclear", "question"), [
    (("turn left", "take a picture", "turn right"), "delete the turn",
     "Do you mean step 1 (turn 90° left) or step 3 (turn 90° right)?"),
    (("take a photo", "go to the lab", "take a picture"), "ahead of the photo, say cheese",
     "Do you mean step 1 (take a photo) or step 3 (take a photo)?"),
    (("say hello", "wait 2 seconds", "say goodbye"), "change what you say to good morning",
     'Do you mean step 1 (say "hello") or step 3 (say "goodbye")?'),
    (("go to the kitchen", "say hello"), "four meters", "Should I add move forward 4 m as a new step?"),
    (("go to the kitchen", "move forward 2 meters"), "four meters",
     "Should I change step 2 (move forward 2 m) to four meters or add move forward 4 m as a new step?"),
    (("go to the kitchen", "turn left", "wait 3 seconds"), "swap the step for a photo", None),
])
def test_an_unclear_reference_or_value_is_asked_about(office: object, tmp_path: Path, turns: tuple[str, ...],
                                                      unclear: str, question: str | None) -> None:
    s = taught(office, tmp_path, *turns)
    before, history = s.task.program_text(), len(s.history)
    reply = s.turn(unclear).text
    if question is not None:
        assert reply == question
    assert "?" in reply and not reply.startswith(("Added", "Changed", "Deleted", "Replaced", "Inserted", "Moved"))
    assert s.task.program_text() == before and len(s.history) == history


def test_the_choice_is_then_made_and_said_back(office: object, tmp_path: Path) -> None:
    s = taught(office, tmp_path, "turn left", "take a picture", "turn right")
    assert s.turn("delete the turn").text.startswith("Do you mean")
    assert s.turn("the right one").text.startswith("Deleted step 3 (turn 90° right).")
    s2 = taught(office, tmp_path, "go to the kitchen", "move forward 2 meters")
    assert s2.turn("four meters").text.startswith("Should I change step 2")
    assert s2.turn("no").text.startswith("OK, nothing changed.")
    assert s2.turn("four meters").text.startswith("Should I change step 2")
    assert s2.turn("change it").text.startswith("Changed step 2: move forward 2 m → move forward 4 m.")


def test_a_step_named_that_the_task_does_not_have_changes_nothing(office: object, tmp_path: Path) -> None:
    s = taught(office, tmp_path, "go to the office", "wait 5 seconds")
    before = s.task.program_text()
    for said in ("could you delete the part where you go to the kitchen?", "before the photo, turn left",
                 "replace the shovel with the crate", "delete step 7"):
        reply = s.turn(said).text
        assert not reply.startswith(("Added", "Changed", "Deleted", "Replaced", "Inserted", "Moved")), (said, reply)
        assert s.task.program_text() == before, said
