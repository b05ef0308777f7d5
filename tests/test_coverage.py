"""Coverage: every content word of an utterance is used by a step, a filler, or said back as not understood."""

from __future__ import annotations

import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dialogue.session import Session
from graphbuilder.coverage import cover
from graphbuilder.frames import read_doc
from graphbuilder.translate import parse_utterance, translate
from sim.world import load_world

OFFICE = load_world("office")


def _unread_question(text: str) -> str:
    t = translate(text, OFFICE)
    assert t.status == "needs_clarification", (text, t.status, t.text)
    asked = [h for h in t.holes if h.kind == "unread"]
    assert asked, (text, t.questions)
    return asked[0].parameter or ""


def test_a_phrase_no_step_uses_is_asked_about_not_dropped() -> None:
    assert _unread_question("go to the kitchen by the back stairs") == "by the back stairs"
    assert _unread_question("turn right through the doorway") == "through the doorway"
    t = translate("go to the kitchen by the back stairs", OFFICE)
    assert t.partial is not None and 'Navigate("kitchen")' in (t.partial and __import__(
        "interpreter.printer", fromlist=["print_program"]).print_program(t.partial))


def test_words_the_steps_hold_are_used() -> None:
    for text in ("go to the kitchen and ask the barista for a latte", "say hello at the door to everyone",
                 "if the coffee is hot say lovely", "take a picture of the object on your left",
                 "um so like go forward slowly until you see the crate please", "hang a left and repeat that twice"):
        t = translate(text, OFFICE)
        assert not t.unread, (text, t.unread)
        assert not any(h.kind == "unread" for h in t.holes), (text, t.questions)


def test_a_typing_slip_is_read_as_the_word_meant_and_said() -> None:
    for text, program in (("go foward 3 meters", "Move(3, 0, 0"), ("turn nintety degrees left", "Move(0, 0, 1.5708"),
                          ("drive forward unti you see the crate", 'until Visible("crate")'),
                          ("go to teh kitchen", 'Navigate("kitchen")')):
        t = translate(text, OFFICE)
        assert t.status == "complete", (text, t.questions)
        assert program in (t.text or ""), (text, t.text)
    assert any("“forwad” as “forward”" in a for a in translate("go forwad 3 meters", OFFICE).assumptions)


def test_an_unread_adverb_is_reported_not_asked() -> None:
    t = translate("go forward two meters zigzaggedly", OFFICE)
    assert t.status == "complete"
    assert any("zigzaggedly" in a for a in t.assumptions)


WORDS = st.sampled_from(["go", "forward", "two", "meters", "the", "kitchen", "by", "stairs", "turn", "left", "and",
                         "say", "hello", "if", "you", "see", "crate", "please", "um", "purple", "elephant",
                         "quickly", "then", "take", "a", "picture", "of", "barista", ",", "wibble", "through"])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(WORDS, min_size=1, max_size=14))
def test_every_content_word_is_accounted_for(words: list[str]) -> None:
    """The law: each content word is used or lies in an unread phrase; none falls between."""
    doc = parse_utterance(" ".join(words), OFFICE)
    coverage = cover(doc, read_doc(doc, OFFICE))
    phrases = " | ".join(coverage.unread)
    for token in doc:
        if token.i in coverage.unread_at:
            assert token.lower_ in phrases.split(), (token.text, coverage)
    assert all(p.strip() for p in coverage.unread)


def _session() -> Session:
    return Session(OFFICE, Path(tempfile.mkdtemp()) / "tasks")


def test_yes_leaves_the_phrase_out_and_keeps_the_step() -> None:
    s = _session()
    first = s.turn("turn right through the doorway").text
    assert "through the doorway" in first and "leave it out" in first
    reply = s.turn("yes").text
    assert reply.startswith("Left out “through the doorway”. Step 1 stays: turn 90° right.")
    assert not s.task.holes


def test_no_asks_for_the_step_again_and_the_next_words_replace_it() -> None:
    s = _session()
    s.turn("go to the kitchen by the back stairs")
    assert s.turn("no").text.startswith("Then tell me step 1 another way")
    assert s.task.holes  # nothing changed, the question is still open
    reply = s.turn("go to the kitchen door").text
    assert reply.startswith("Step 1 is now: go to the kitchen door.")
    assert not s.task.holes


def test_an_order_led_by_a_verb_the_robot_lacks_is_refused_not_ignored() -> None:
    for text, verb in (("please make me a cup of tea", "make"), ("put the mug in the living room", "put"),
                       ("could you take the knife on the cutting board", "take"), ("water the plants", "water")):
        t = translate(text)
        assert t.status == "needs_clarification" and t.questions[0].startswith(f"I can't {verb}"), (text, t.text)
    assert translate("take a picture and send it to me").status == "complete"  # the photo, sent: one step


def test_searching_a_place_for_a_thing_goes_there_then_looks() -> None:
    t = translate("search the kitchen for the barista", OFFICE)
    assert t.text is not None and t.text.startswith('P(V(1, do Navigate("kitchen") then 2),\nV(2, do Move(0, 0, 0.2618')
    assert 'until Visible("barista")' in t.text
    assert 'Visible("jar")' in (translate("search in the corridor for the jar").text or "")
