"""Replies computed from the change (issue 20): what a turn says it changed is what the plan's diff shows."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dialogue.changes import Plan, claims, contradicted, diff, unsaid
from dialogue.session import Session
from sim.world import load_world

OFFICE = load_world("office")
TAUGHT = ["go forward 2 meters", "turn right until you see the blue cone", "take a photo", "say hi"]


def session(*turns: str) -> Session:
    s = Session(OFFICE, Path(tempfile.mkdtemp()) / "tasks")
    for t in turns:
        s.turn(t)
    return s


def lines(s: Session) -> list[str]:
    return [step.words for step in Plan.of(s.task).steps]


def test_claims_read_the_chats_own_phrasings() -> None:
    assert claims("Deleted step 2 (take a photo). What should I do next?") == {("deleted", 2)}
    assert claims("Added steps 3-5: go to the lab; take a photo; say hi.") == {("added", 3), ("added", 4), ("added", 5)}
    assert claims("Step 4 is now: wait 3 s.") == {("changed", 4)}
    assert claims("Moved step 3 (take a photo) before step 2.") == {("moved", 3)}
    assert claims("Which step do you mean?") == set()


def test_a_deleted_step_an_added_one_a_changed_one_and_a_moved_one_are_each_their_kind() -> None:
    s = session(*TAUGHT)
    before = Plan.of(s.task)
    s.turn("delete step 3")
    assert [(c.kind, c.number, c.words) for c in diff(before, Plan.of(s.task))] == [("deleted", 3, "take a photo")]
    before = Plan.of(s.task)
    s.turn("add a wait of 3 seconds after step 1")
    assert [(c.kind, c.number) for c in diff(before, Plan.of(s.task))] == [("added", 2)]
    before = Plan.of(s.task)
    s.turn("change the wait to 5 seconds")
    assert [(c.kind, c.number, c.words, c.was) for c in diff(before, Plan.of(s.task))] == \
        [("changed", 2, "wait 5 s", "wait 3 s")]
    before = Plan.of(s.task)
    s.turn("move step 4 to the start")
    changes = diff(before, Plan.of(s.task))
    assert [(c.kind, c.number, c.was) for c in changes] == [("moved", 1, "4")]


def test_undoing_a_deletion_says_the_step_is_back_not_deleted_again() -> None:
    s = session(*TAUGHT, "delete the photo")
    reply = s.turn("hang on, undo that").text
    assert reply.startswith("Undone: deleted step 3 (take a photo) is back.")
    assert claims(reply) == set()  # it claims no deletion: the step is back
    assert "take a photo" in lines(s)


def test_a_direction_change_keeps_the_until() -> None:
    s = session(*TAUGHT)
    reply = s.turn("make the turn a left one").text
    assert lines(s)[1] == "turn left until I see the blue cone"
    assert "step 2" in reply.lower() and "until I see the blue cone" in reply
    s.turn("in step 2, turn the other way")
    assert lines(s)[1] == "turn right until I see the blue cone"


def test_swapping_a_move_for_another_replaces_it() -> None:
    s = session(*TAUGHT)
    s.turn("swap the forward move for backing up two metres")
    assert lines(s) == ["move back 2 m", "turn right until I see the blue cone", "take a photo", 'say "hi"']


@pytest.mark.parametrize("said", ["put a wait of 3 s after the photo", "put a photo before step 2"])
def test_put_a_new_step_is_an_insert_not_a_move_of_the_one_there_is(said: str) -> None:
    s = session(*TAUGHT)
    s.turn(said)
    assert len(lines(s)) == 5
    assert set(lines(s)) >= set(lines(session(*TAUGHT)))


EDITS = ["delete step {n}", "remove the {ordinal} step", "add a wait of 3 seconds after step {n}",
         "change step {n} to turn left", "move step {n} to the end", "swap steps {n} and {m}", "undo",
         "make step {n} a right turn", "put a photo before step {n}", "actually make it three meters", "no, left",
         "replace step {n} with say hello", "take a picture", "go to the kitchen", "make the turn a left one",
         "undo that", "in step {n}, turn the other way", "swap the forward move for backing up two metres",
         "say done", "forget step {n}", "move forward 2 meters", "put a wait of 2 seconds after the photo",
         "the photo should come first", "change the wait to ten seconds", "step {n} should be a left turn"]
ORDINALS = ["first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"]


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(EDITS), st.integers(1, 8), st.integers(1, 8)), min_size=1, max_size=6))
def test_every_claim_of_a_reply_holds_in_the_diff_and_every_change_is_said(
        edits: list[tuple[str, int, int]]) -> None:
    s = session(*TAUGHT)
    for template, n, m in edits:
        size = max(1, len(Plan.of(s.task).steps))
        n, m = 1 + (n - 1) % size, 1 + (m - 1) % size
        text = template.format(n=n, m=m, ordinal=ORDINALS[n - 1])
        before = Plan.of(s.task)
        reply = s.turn(text)
        changes = diff(before, Plan.of(s.task))
        assert contradicted(reply.text, changes) == [], (text, reply.text)
        if reply.saved is None and Plan.of(s.task).steps:
            assert unsaid(reply.text, changes) == [], (text, reply.text)


def test_a_swap_is_two_moves_and_its_undo_says_it_swapped_back() -> None:
    s = session(*TAUGHT)
    before = Plan.of(s.task)
    s.turn("swap steps 1 and 3")
    assert sorted((c.kind, c.number, c.was) for c in diff(before, Plan.of(s.task))) == \
        [("moved", 1, "3"), ("moved", 3, "1")]
    assert s.turn("undo").text.startswith("Undone: swapped steps 1 and 3 back (")
    assert lines(s) == lines(session(*TAUGHT))
