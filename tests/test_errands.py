"""Reading errands (issue 18): the errand reader's shapes, its honesty, and the laws it keeps.

The corpus floors hold the tuned errands (corpus/errands/) at what they reach today; the held-out errands
(benchmarks/heldout_errands/) are never read here: they are scored by `python -m benchmarks --only reading`.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from benchmarks.errand_reading import TUNED, adjudications, judge, load
from graphbuilder.errands import read_errand
from graphbuilder.speech import direct_question, statement
from graphbuilder.translate import read_turn, translate
from interpreter.ast import Call, Do, If
from interpreter.signature import turtlebot
from interpreter.statics import check
from sim.world import load_world

BUILDING = load_world("building")
pytestmark = pytest.mark.xdist_group("errands")


def calls(program: object) -> list[tuple[Call, str | None]]:
    out = []
    for v in program.vertices:  # type: ignore[attr-defined]
        if isinstance(v.content, Do):
            out.append((v.content.action, v.content.keep))
    return out


# -- what the robot says to a person ------------------------------------------------------------
@pytest.mark.parametrize(("indirect", "direct"), [
    ("she can make the 3 o'clock meeting", "Can you make the 3 o'clock meeting?"),
    ("he wants a coffee", "Do you want a coffee?"),
    ("she heard the fire drill this morning", "Did you hear the fire drill this morning?"),
    ("the parcel at reception is his", "Is the parcel at reception yours?"),
    ("she'd like to join us", "Would you like to join us?"),
    ("he's got a minute", "Have you got a minute?"),
    ("they're coming to lunch", "Are you coming to lunch?"),
    ("the new printer works", "Does the new printer work?"),
    ("she needs the projector for her meeting", "Do you need the projector for your meeting?"),
    ("either of them can do the robot demo", "Can you do the robot demo?"),
    ("he has a spare charger", "Do you have a spare charger?"),
    ("she has to leave early", "Do you have to leave early?"),
    ("he has finished the report", "Have you finished the report?"),
    ("the charging dock's free", "Is the charging dock free?"),
    ("the parcel's arrived", "Has the parcel arrived?"),
    ("she's got the minutes from this morning's meeting", "Have you got the minutes from this morning's meeting?"),
])
def test_an_indirect_question_is_asked_directly_with_every_word_kept(indirect: str, direct: str) -> None:
    assert direct_question(indirect) == direct


@pytest.mark.parametrize(("said", "to_them"), [
    ("is she free at 3", "are you free at 3"),
    ("Is Priya free at 3", "Are you free at 3"),
    ("has he got a pen", "have you got a pen"),
    ("does she want tea", "do you want tea"),
    ("was he there", "were you there"),
    ("is it raining", "is it raining"),  # "it" is not the listener
])
def test_a_question_put_to_its_subject_agrees_with_you(said: str, to_them: str) -> None:
    from graphbuilder.speech import to_listener

    assert to_listener(said, "Priya") == to_them


def test_a_possessive_before_its_noun_becomes_your_not_yours() -> None:
    assert direct_question("his 1:1 on Tuesday is still on") == "Is your 1:1 on Tuesday still on?"
    assert direct_question("the parcel is hers") == "Is the parcel yours?"


# -- self-corrections, terse asks, existence checks (issue 18, tuned classes) ---------------------------------
def _only(program: object) -> list[Call]:
    return [c for c, _ in calls(program)]


@pytest.mark.parametrize(("text", "room", "thing"), [
    ("Take a picture of the printer in the print room - no wait, the one in the design lab.", "design lab",
     "printer"),
    ("Take a photo of the plant in meeting room 2, sorry, I mean the one in the boardroom", "meeting room 4", "plant"),
    ("photo of the plant in the kitchen please. actually the one in the lobby", "lobby", "plant"),
])
def test_the_one_in_another_room_moves_the_thing_said_there(text: str, room: str, thing: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[0] == Call(name="Navigate", args=(room,))
    looked = BUILDING.find(str(made[1].args[0]))
    assert made[1].name == "LookAt" and looked is not None and thing in looked.name
    assert BUILDING.find(room) is not None and made[-1].name == "Photo"


@pytest.mark.parametrize(("text", "first", "thing"), [
    ("please photograph the toolbox in the robotics lab", "robotics lab", "toolbox"),
    ("take a photo of the robot arm in the robotics lab", "robotics lab", "robot arm"),
    ("Take a picture of the doormat by the front door. Think someone's nicked it again.", "doormat", "doormat"),
    ("could u snap the doormat next to the front door pls, want to see if its still there", "doormat", "doormat"),
])
def test_a_thing_located_where_it_is_is_photographed_there(text: str, first: str, thing: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[0] == Call(name="Navigate", args=(first,))
    assert made[1] == Call(name="LookAt", args=(thing,)) and made[-1].name == "Photo"


@pytest.mark.parametrize(("text", "where"), [
    ("snap a pic of the robot arm in the kitchen", "in the robotics lab"),
    ("take a photo of the doormat next to the kitchen", "in the lobby"),
])
def test_a_thing_said_to_be_where_it_is_not_is_asked_about(text: str, where: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and r.questions and where in r.questions[0], r.questions


def test_a_landmark_whose_name_holds_a_filler_word_keeps_it() -> None:
    r = translate("take a picture of the robot arm", BUILDING)  # "robot" is a filler ("robot, go …") elsewhere
    assert r.program is not None and Call(name="LookAt", args=("robot arm",)) in _only(r.program), r.questions
    said = translate("robot, go to the kitchen", BUILDING)
    assert said.program is not None and _only(said.program) == [Call(name="Navigate", args=("kitchen",))]


@pytest.mark.parametrize("text", [
    "ask Lena - no, Hannah - whether the visitor is still coming at 2",
    "ask Lena, no, Hannah, whether the visitor is still coming at 2",
    "Ask Lena, sorry, I mean Hannah, whether the visitor is still coming at 2",
])
def test_a_person_corrected_between_dashes_or_commas_is_the_only_one_asked(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    asks = [c for c in _only(r.program) if c.name == "Ask"]
    assert [c.args[0] for c in asks] == ["Hannah"]
    assert asks[0].args[1] == "Is the visitor still coming at 2?"


@pytest.mark.parametrize(("text", "person", "question", "reported"), [
    ("hannah - is the quarterly report going out today? ask her and tell me", "Hannah",
     "Is the quarterly report going out today?", True),
    ("Wei. Lunch, yes or no? Come back and tell me.", "Wei", "Lunch?", True),
    ("daniel: ok to move ur 1-to-1 to thurs? y/n", "Daniel", "Is it OK to move your one-to-one to Thursday?", False),
    ("Priya: is she free at 3? tell me", "Priya", "Are you free at 3?", True),
])
def test_a_name_then_a_question_is_that_question_put_to_them(text: str, person: str, question: str,
                                                            reported: bool) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    asks = [c for c in made if c.name == "Ask"]
    assert [(c.args[0], c.args[1]) for c in asks] == [(person, question)]
    assert made.index(asks[0]) > 0 and made[made.index(asks[0]) - 1].name == "Navigate"  # gone to them first
    assert (made[-1].name == "Say" and made[-2] == Call(name="Navigate", args=("home",))) is reported


def test_choices_said_to_a_person_by_name_are_offered() -> None:
    r = translate("lena - tea, coffee or hot chocolate? back to me with the answer", BUILDING)
    assert r.program is not None, r.questions
    ask = next(c for c in _only(r.program) if c.name == "Ask")
    assert ask.args[0] == "Lena" and ask.args[2] == ("tea", "coffee", "hot chocolate")
    assert _only(r.program)[-2:][0] == Call(name="Navigate", args=("home",))


@pytest.mark.parametrize(("text", "room", "kind"), [
    ("see if the kitchen's got a first aid kit and tell me", "kitchen", "first-aid kit"),
    ("check the kitchen has a first aid kit", "kitchen", "first-aid kit"),
    ("There's a step ladder in store cupboard 2. Can you check it's still there and let me know?",
     "store cupboard 2", "ladder"),
])
def test_a_check_that_something_is_there_looks_for_it_in_that_room(text: str, room: str, kind: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[:2] == [Call(name="Navigate", args=(room,)), Call(name="LookFor", args=(kind,))]


def test_a_thing_nobody_can_recognise_is_asked_about_not_guessed() -> None:
    r = translate("I've left my laptop charger in store cupboard 3 - can you check it's still there?", BUILDING)
    assert r.program is None and r.questions


def test_an_n_typed_for_and_joins_two_errands_and_both_are_told() -> None:
    r = translate("ask ben if hes got a spare monitor cable n then see if the kitchen's got a first aid kit. "
                  "tell me both when ur back", BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[1] == Call(name="Ask", args=("Ben", "Have you got a spare monitor cable?", ("yes", "no")))
    assert made[3] == Call(name="LookFor", args=("first-aid kit",))
    said = str(made[-1].args[0])
    assert made[-1].name == "Say" and "Ben" in said and "first-aid kit" in said.lower()


@pytest.mark.parametrize("text", ["Can you take the visitor to meeting room 1?", "please show Hannah to meeting room 1",
                                  "walk the new starter over to meeting room 1"])
def test_taking_a_person_somewhere_is_going_there_with_them_not_carrying(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert _only(r.program) == [Call(name="Say", args=("Please follow me",)),
                                Call(name="Navigate", args=("meeting room 1",))]


@pytest.mark.parametrize("text", ["Could you take the spare keys down to reception for me?",
                                  "take the box to the kitchen", "Pass this USB stick to Jun"])
def test_taking_a_thing_somewhere_is_carrying_and_refused(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and any("I can't carry things" in q for q in r.questions), r.questions


@pytest.mark.parametrize("text", ["is anyone in either of the labs?", "Go round both labs and ask whoever's there "
                                  "if they've seen the red notebook.", "check both of the labs for anyone"])
def test_both_and_either_are_every_room_of_the_kind(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    gone = [c.args[0] for c in _only(r.program) if c.name == "Navigate" and c.args[0] != "home"]
    assert gone == ["design lab", "robotics lab"]


def test_the_south_row_of_offices_is_the_offices_on_the_south_row_and_the_number_is_a_count() -> None:
    r = translate("Go along the south row of offices and ask whoever's there if they want to order lunch in. "
                  "Then come back and give me the number.", BUILDING)
    assert r.program is not None, r.questions
    gone = [c.args[0] for c in _only(r.program) if c.name == "Navigate" and c.args[0] != "home"]
    offices = BUILDING.of_kind("office")
    lowest = min(lm.min[1] for lm in offices)  # type: ignore[union-attr]
    south = {lm.name for lm in offices if lm.min[1] == lowest}  # type: ignore[union-attr]
    assert gone and set(gone) == south
    assert str(_only(r.program)[-1].args[0]).startswith("{count lunch = yes} of {count lunch}")


def test_an_and_before_if_ends_the_question_not_the_errand() -> None:
    r = translate("Check whether Daniel would like a biscuit and, if he wants one, tell him they're in the kitchen.",
                  BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[1] == Call(name="Ask", args=("Daniel", "Would you like a biscuit?", ("yes", "no")))
    assert made[-1].name == "Say" and "kitchen" in str(made[-1].args[0])


def test_a_name_with_s_then_a_past_participle_is_has() -> None:
    assert direct_question("Lena's lost her badge again", "Lena") == "Have you lost your badge again?"
    assert direct_question("Lena's coming to lunch", "Lena") == "Are you coming to lunch?"


def test_a_list_told_to_the_teacher_speaks_of_them_not_you() -> None:
    r = translate("Ask Priya, Marco and Daniel if they need their laptop fixed, and tell me who does.", BUILDING)
    assert r.program is not None, r.questions
    said = str(_only(r.program)[-1].args[0])
    assert "your" not in said.lower() and "their laptop" in said.lower(), said


@pytest.mark.parametrize("text", ["ask Ben whether the 3 o'clock is still on. if he doesn't know, ask Hannah",
                                  "Ask Ben if the 3 o'clock is still on, and if he does not know, ask Hannah.",
                                  "ask Ben whether the 3 o'clock is still on. if he's not sure, ask Hannah"])
def test_not_knowing_is_an_answer_of_its_own_not_no(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    asks = [c for c in _only(r.program) if c.name == "Ask"]
    assert [a.args[2] for a in asks] == [("yes", "no", "don't know")] * 2
    branch = next(v.content for v in r.program.vertices if v.content.kind == "if")
    assert branch.condition.args[1] == "don't know"  # type: ignore[union-attr]


def test_just_the_ones_on_a_row_cuts_the_rooms_gone_round_to_that_row() -> None:
    everyone = translate("Could you go round the offices and ask people whether they want to join the running "
                         "club?", BUILDING)
    south = translate("Could you go round the offices and ask people whether they want to join the running club? "
                      "Just the ones on the south row.", BUILDING)
    assert everyone.program is not None and south.program is not None, south.questions
    rooms = [c.args[0] for c in _only(south.program) if c.name == "Navigate"]
    offices = BUILDING.of_kind("office")
    lowest = min(lm.min[1] for lm in offices)  # type: ignore[union-attr]
    assert set(rooms) == {lm.name for lm in offices if lm.min[1] == lowest}  # type: ignore[union-attr]
    assert rooms == [c.args[0] for c in _only(everyone.program) if c.name == "Navigate" and c.args[0] in rooms]
    assert len([c for c in _only(south.program) if c.name == "Ask"]) == len(rooms)
    alone = translate("Just the ones on the south row.", BUILDING)
    assert alone.program is None


def test_one_after_a_background_sentence_is_the_thing_it_named() -> None:
    r = translate("So we're ordering pastries for the team. Could you see if Priya wants one?", BUILDING)
    assert r.program is not None, r.questions
    assert next(c for c in _only(r.program) if c.name == "Ask").args[1] == "Do you want a pastry?"


def test_the_other_one_of_two_choices_keeps_the_first_whole() -> None:
    r = translate("Please find out from Sofia whether she wants her parking permit for the front car park or the "
                  "back one.", BUILDING)
    assert r.program is not None, r.questions
    assert next(c for c in _only(r.program) if c.name == "Ask").args[2] == ("front car park", "back one")


def test_on_the_way_back_comes_before_going_home_and_the_report() -> None:
    r = translate("Check the kitchen for a plant and tell me. Oh and on your way back ask Marco if he wants a coffee.",
                  BUILDING)
    assert r.program is not None, r.questions
    names = [c.name for c in _only(r.program)]
    assert names == ["Navigate", "LookFor", "Navigate", "Ask", "Navigate", "Say"]
    assert _only(r.program)[4] == Call(name="Navigate", args=("home",))


@pytest.mark.parametrize(("said", "relayed"), [
    ("i'll send him the notes", "You'll be sent the notes"),
    ("I will email him the slides", "You'll be emailed the slides"),
    ("I'll give him a lift to the station", "You'll be given a lift to the station"),
])
def test_the_teachers_promise_is_not_said_as_the_robots_own(said: str, relayed: str) -> None:
    assert statement(said, "Ben") == relayed


def test_whoever_is_found_in_each_room_is_asked_there_and_nothing_is_told_unasked() -> None:
    r = translate("Every meeting room: is anyone in there? If there is, ask them if they'll be finished by 4.",
                  BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert not any(c.name == "Say" for c in made) and Call(name="Navigate", args=("home",)) not in made
    visited = [c.args[0] for c in made if c.name == "Navigate"]
    assert sorted(visited) == sorted(lm.name for lm in BUILDING.of_kind("meeting room"))  # each once, no detour
    by_vertex = {v.id: v.content for v in r.program.vertices}
    for v in r.program.vertices:
        if v.content.kind == "do" and v.content.action.name == "Ask":  # type: ignore[union-attr]
            room = str(v.content.keep).split("/")[-1]  # type: ignore[union-attr]
            ifs = [c for c in by_vertex.values() if c.kind == "if" and v.id in (c.then, c.orelse)]  # type: ignore[union-attr]
            assert ifs and ifs[0].condition.args[0] == f"person/{room}"  # type: ignore[union-attr]


def test_a_message_is_turned_to_its_listener() -> None:
    assert statement("her 2 o'clock has been moved to half past three") == \
        "Your 2 o'clock has been moved to half past three"
    assert statement("he can collect it from the front desk") == "You can collect it from the front desk"


# -- the shapes ---------------------------------------------------------------------------------------
def test_asking_a_named_person_goes_to_their_room_first_and_keeps_the_answer() -> None:
    r = translate("Could you ask Priya whether she'd like a coffee?", BUILDING)
    assert r.status == "complete" and r.program is not None
    (nav, _), (ask, key) = calls(r.program)
    assert nav == Call(name="Navigate", args=("office 1",))
    assert ask.name == "Ask" and ask.args == ("Priya", "Would you like a coffee?", ("yes", "no")) and key


def test_if_so_is_bound_to_the_question_just_asked() -> None:
    r = translate("Ask Sofia if she heard the fire drill. If not, tell her it's happening again at 2.", BUILDING)
    assert r.program is not None
    ask_key = next(k for c, k in calls(r.program) if c.name == "Ask")
    branch = next(v.content for v in r.program.vertices if v.content.kind == "if")
    assert branch.condition == Call(name="Is", args=(ask_key, "no"))
    said = [c.args[0] for c, _ in calls(r.program) if c.name == "Say"]
    assert said == ["The fire drill is happening again at 2"]  # "it" is what she was asked about


def test_come_back_and_tell_me_goes_home_and_says_the_kept_answer() -> None:
    r = translate("ask marco if he wants a coffee, then come back and tell me", BUILDING)
    assert r.program is not None
    names = [c.name for c, _ in calls(r.program)]
    assert names == ["Navigate", "Ask", "Navigate", "Say"]
    key = next(k for c, k in calls(r.program) if c.name == "Ask")
    assert calls(r.program)[2][0].args == ("home",)
    assert "{" + str(key) + "}" in str(calls(r.program)[3][0].args[0])


def test_every_room_of_a_kind_is_visited_nearest_first_and_a_locked_one_is_said() -> None:
    r = translate("Check all the store cupboards for the spare chairs and tell me where they are.", BUILDING)
    assert r.program is not None
    visited = [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate"]
    order, left_out = BUILDING.visiting_order("store cupboard")
    assert visited == [*order, "home"] and "store cupboard 3" in left_out
    said = " ".join(str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say")
    assert "store cupboard 3" in said and "locked" in said


def test_everyone_in_a_room_is_asked_in_one_visit() -> None:
    r = translate("Ask everyone in the design lab if they want to order pizza.", BUILDING)
    assert r.program is not None
    asked = [c.args[0] for c, _ in calls(r.program) if c.name == "Ask"]
    assert asked == [p.name for p in BUILDING.people if p.room == "design lab"]
    assert [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate"] == ["design lab"]


def test_a_question_to_the_robot_is_answered_back_both_ways() -> None:
    r = translate("Is anyone in office 13?", BUILDING)
    assert r.program is not None
    said = [c.args[0] for c, _ in calls(r.program) if c.name == "Say"]
    assert said == ["Someone is in office 13", "Nobody is in office 13"]


def test_a_background_sentence_is_context_not_speech() -> None:
    r = translate("The heating is on 19 degrees at the moment. Could you ask Aisha if she's warm enough?", BUILDING)
    assert r.program is not None
    assert not any(c.name == "Say" for c, _ in calls(r.program))
    assert any("background" in a for a in r.assumptions)


# -- honesty ------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "asked"), [
    ("Ask her if she's free at 3.", "who"),
    ("Could you ask Sam whether he wants lunch?", "sam"),
    ("Ask Ben if he's free this afternoon and if he is, um", "stops"),
    ("Check the store cupboard for the ladder, then ask Marco if he needs it.", ""),
    ("Ask everyone if they want lunch.", "who"),
    ("every office on the top floor, is anyone in? let me know", "top"),
    ("every office near the kitchen, is anyone in? let me know", "near"),
])
def test_what_it_cannot_read_whole_it_asks_about_and_builds_nothing(text: str, asked: str) -> None:
    r = translate(text, BUILDING)
    assert r.status == "needs_clarification" and r.program is None
    assert r.questions and asked in " ".join(r.questions).lower()


@pytest.mark.parametrize("text", [
    "Bring me a coffee from the kitchen, please.",
    "Ask Priya if she wants a tea, and if she does, bring her one.",
    "Check the server room for a first-aid kit.",
    "Open the server room door for the IT guy.",
])
def test_what_it_cannot_do_it_says_so(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and any("can't" in q for q in r.questions)


# -- laws ----------------------------------------------------------------------------------------------
PEOPLE = [p.name for p in BUILDING.people]
QUESTIONS = ["if she can make the 3 o'clock", "whether he wants a coffee", "if they heard the fire drill",
             "whether she'd like tea or coffee", "if he's free at 4", "whether she needs the projector"]
REPORTS = ["", ", then come back and tell me", ". Let me know what they say", " and report back"]
BRANCHES = ["", ". If so, tell them the meeting is in the boardroom", ". If not, tell them it's moved to Friday"]
OPENERS = ["", "Could you ", "um, ", "Please ", "Hi! Can you "]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(OPENERS), st.sampled_from(PEOPLE), st.sampled_from(QUESTIONS), st.sampled_from(BRANCHES),
       st.sampled_from(REPORTS))
def test_no_generated_speech_is_a_lone_pronoun_or_an_unasked_question(
        opener: str, person: str, question: str, branch: str, report: str) -> None:
    text = f"{opener}ask {person} {question}{branch}{report}"
    r = translate(text, BUILDING)
    if r.program is None:
        assert r.questions  # never silent
        return
    assert not [d for d in check(r.program, turtlebot()).diagnostics if d.severity == "error"]
    for call, _ in calls(r.program):
        if call.name in ("Say", "Ask"):
            words = str(call.args[0] if call.name == "Say" else call.args[1])
            assert words.strip().lower() not in ("him", "her", "them", "it", "they", "she", "he"), text
            assert not re.match(r"^(if|whether)\b", words.strip(), re.IGNORECASE), text
        if call.name == "Ask":
            assert str(call.args[1]).endswith("?") and call.args[0] == person


def test_the_chat_and_translate_give_one_reading_of_an_errand() -> None:
    for errand in load(TUNED)[::3]:
        whole = translate(errand.text, BUILDING)
        turn, _ = read_turn(errand.text, BUILDING, whole_task=False)
        if whole.errand:
            assert turn.errand and turn.partial == whole.program, errand.text
            assert [h.question for h in turn.holes if h.kind != "next_step"] == whole.questions, errand.text


def test_a_world_without_people_leaves_teaching_to_the_teaching_reader() -> None:
    office = load_world("office")
    assert read_errand("go to the kitchen and take a picture", office) is None
    assert read_errand("turn left until you see the red cone", BUILDING) is None  # teaching, even with people


# -- the tuned corpus: floors ------------------------------------------------------------------------------
def test_the_tuned_errands_hold_their_floor() -> None:
    judged = adjudications(TUNED)  # a person's judgment of differing words, where there is one
    outcomes = [judge(e, BUILDING, judged) for e in load(TUNED)]
    right = sum(o.verdict == "right" for o in outcomes)
    wrong = [o.errand.text for o in outcomes if o.verdict == "wrong"]
    assert right >= 414, f"{right} of {len(outcomes)} right"
    assert len(wrong) <= 17, wrong  # issue 18 wants 0: these are the ones still to fix


def test_the_tuned_errand_dialogues_hold_their_floor() -> None:
    from benchmarks.errand_reading import run_dialogues

    outcomes = run_dialogues(TUNED, lambda _: None)
    right = sum(o.verdict == "right" for o in outcomes)
    wrong = [o.errand.text for o in outcomes if o.verdict == "wrong"]
    assert right >= 25, f"{right} of {len(outcomes)} right"
    assert len(wrong) <= 10, wrong  # issue 18 wants 0: these are the ones still to fix


# -- errands taught over several chat turns --------------------------------------------------------------
def converse_in_building(*turns: str) -> tuple[list[str], str | None]:
    """The chat's replies to `turns` in the building world, and the task's program at the end."""
    import io
    import tempfile
    from pathlib import Path

    from rich.console import Console

    from dialogue.chat_command import converse

    with tempfile.TemporaryDirectory(prefix="igl-errand-") as home:
        talk = converse(BUILDING, Path(home) / "tasks", iter(turns), Console(file=io.StringIO(), width=200),
                        show=False)
        return [str(t["reply"]) for t in talk.transcript], talk.session.final_program_text()


def test_a_later_turn_reports_and_branches_on_the_question_an_earlier_turn_asked() -> None:
    _, program = converse_in_building("Go to Priya's office.", "Ask her if she can make the 3 o'clock.",
                                         "and if she can, tell her it's in the boardroom",
                                         "Then come back and tell me what she said.", "That's all.")
    assert program is not None
    assert 'Ask("Priya", "Can you make the 3 o\'clock?"' in program
    assert 'if Is("' in program and "{" in program.split('Navigate("home")')[1]  # the report holds the answer


def test_not_marco_ask_wei_instead_gives_the_question_to_wei_with_his_answer() -> None:
    said, program = converse_in_building("ask Marco if he wants a coffee", "no wait, not Marco, ask Wei instead",
                                         "and if he does, tell him the machine's fixed", "that's all")
    assert said[1].startswith("Changed: I'll ask Wei instead of Marco")
    assert program is not None and "Marco" not in program and 'Ask("Wei"' in program
    assert 'Navigate("office 5")' in program and '"coffee/Wei"' in program


def test_leaving_out_a_person_or_rooms_deletes_their_steps_and_says_which() -> None:
    said, program = converse_in_building("ask Lena, Ben and Hannah if they want fruit, crisps or chocolate",
                                         "sorry, not Ben, he's in a meeting, just Lena and Hannah", "that's all")
    assert said[1].startswith("Left out Ben: deleted")
    assert program is not None and "Ben" not in program and 'Ask("Lena"' in program and 'Ask("Hannah"' in program
    said, program = converse_in_building("look in every office for anyone in", "skip 13 and 14, no one works there",
                                         "that's all")
    assert said[1].startswith("Left out office 13 and office 14")
    assert program is not None and "office 13" not in program and "office 14" not in program


def test_news_told_in_one_turn_is_what_a_later_turn_passes_on() -> None:
    said, program = converse_in_building("The 3 o'clock's been moved to the boardroom.", "Could you tell Priya?",
                                         "that's all")
    assert said[0].startswith("Noted")
    assert program is not None and 'Say("The 3 o\'clock has been moved to the boardroom")' in program


def test_a_turn_that_reads_only_with_the_turns_before_it_is_read_with_them() -> None:
    said, program = converse_in_building("ask everyone in the design lab if they want lunch",
                                         "for everyone who says yes, tell them it's in the kitchen", "that's all")
    assert program is not None, said
    for person in ("Jun", "Maya", "Leo"):  # after each question, the message to whoever said yes
        after = program.split(f'Ask("{person}"')[1]
        assert re.search(r'if Is\("lunch/' + person + r'", "yes"\) then \d+ else \d+\)', after), program
    assert program.count('Say("It\'s in the kitchen")') == 3 and "Step" in said[1]


def test_a_change_it_cannot_make_is_asked_about_and_nothing_is_added() -> None:
    said, program = converse_in_building("ask everyone in the design lab if they want lunch", "delete step 3",
                                         "for everyone who says yes, tell them it's in the kitchen")
    # the turns before no longer read as the task (a step was deleted since): asked about, nothing guessed
    assert "change" in said[2] and (program is None or "It's in the kitchen" not in program), said


def test_something_to_do_on_the_way_goes_before_coming_back() -> None:
    _, program = converse_in_building("ask Priya whether she'd like tea or coffee, then come back and tell me",
                                      "and check the kitchen for a first aid kit on the way", "that's all")
    assert program is not None
    order = re.findall(r'Navigate\("([^"]+)"\)', program)
    assert order == ["office 1", "kitchen", "home"]


def test_a_part_it_cannot_do_is_said_and_the_rest_offered_then_added_on_yes() -> None:
    r = translate("bring me a coffee and ask Ben if he wants one", BUILDING)
    assert r.program is None and r.rest is not None
    assert r.questions[0].startswith("I can't bring you a coffee") and "Shall I?" in r.questions[0]
    assert "“Do you want a coffee?”" in r.questions[0]  # "one" is the coffee just spoken of
    said, program = converse_in_building("bring me a coffee and ask Ben if he wants one", "yes", "that's all")
    assert "Shall I?" in said[0] and said[1].startswith("Added steps 1-2")
    assert program is not None and 'Ask("Ben", "Do you want a coffee?"' in program
    said, program = converse_in_building("bring me a coffee and ask Ben if he wants one", "no")
    assert program is None


@pytest.mark.parametrize(("text", "asked"), [
    ("Ask Sofia whether she wants tea or coffee, and Daniel too.", ["Sofia", "Daniel"]),
    ("Ask Wei, then Daniel, whether they got the email about the fire drill.", ["Wei", "Daniel"]),
])
def test_one_question_to_several_people_said_in_passing(text: str, asked: list[str]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None
    asks = [c for c, _ in calls(r.program) if c.name == "Ask"]
    assert [c.args[0] for c in asks] == asked and len({c.args[1] for c in asks}) == 1
    assert "Daniel" not in str(asks[0].args[1])  # the name is who is asked, not words of the question


def test_a_branch_on_one_room_of_several_looked_in() -> None:
    r = translate("Check the kitchen and meeting room 1 for first-aid kits. If the kitchen one is missing, tell Priya.",
                  BUILDING)
    assert r.program is not None
    branch = next(v.content for v in r.program.vertices if v.content.kind == "if")
    assert branch.condition == Call(name="Is", args=("kit/kitchen", "no"))  # type: ignore[union-attr]
    said = [c.args[0] for c, _ in calls(r.program) if c.name == "Say"]
    assert said == ["There is no first-aid kit in the kitchen"]


# -- looking until found, "whoever says yes", a question put to the robot, notes for the teacher -----------
def _branches(program: object) -> list[tuple[str, str]]:
    return [(str(v.content.condition.args[0]), str(v.content.condition.args[1]))  # type: ignore[attr-defined]
            for v in program.vertices if v.content.kind == "if"]  # type: ignore[attr-defined]


def _said(program: object) -> list[str]:
    return [str(c.args[0]) for c, _ in calls(program) if c.name == "Say"]


@pytest.mark.parametrize("text", [
    "the toolbox's usually in the robotics lab but it might be in store cupboard 1. once you've found it, take a "
    "picture of it",
    "Look for the toolbox in the robotics lab; if it isn't there, try store cupboard 1. When you find it, photo please",
])
def test_looking_in_one_room_then_the_next_stops_where_it_is_found(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    looked = [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate"]
    assert looked == ["robotics lab", "store cupboard 1"]
    assert sum(c.name == "Photo" for c, _ in calls(r.program)) == 2  # one in each room, only where it was found
    # the second room is visited only when the first had no toolbox
    first = next(v for v in r.program.vertices if v.content.kind == "if")
    assert first.content.condition.args == ("toolbox/robotics lab", "no")  # type: ignore[attr-defined]
    assert not check(r.program, turtlebot()).diagnostics


def test_until_you_find_it_then_tell_me_where_says_the_room_it_was_in_or_that_it_was_nowhere() -> None:
    r = translate("check the store cupboards until you find the step ladder, then come back and tell me where it is",
                  BUILDING)
    assert r.program is not None, r.questions
    said = _said(r.program)
    assert "The step ladder is in store cupboard 1" in said and "The step ladder is in store cupboard 2" in said
    assert any(s.startswith("I could not find the step ladder") and "store cupboard 3" in s for s in said)
    assert [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate"].count("store cupboard 3") == 0


def test_looking_for_a_thing_the_building_has_no_kind_for_asks() -> None:
    r = translate("the projector is usually in meeting room 3 but it might be in the print room. when you find it "
                  "take a photo of it", BUILDING)
    assert r.program is None and "projector" in " ".join(r.questions)


@pytest.mark.parametrize("text", [
    "ask Sofia if she can cover reception at noon. if not, ask Daniel. whoever says yes, tell them the keys are at "
    "the front desk",
    "ask Sofia if she can cover reception at noon, and if she can't ask Daniel; whoever can, tell them the keys are "
    "at the front desk",
])
def test_whoever_says_yes_is_told_where_they_said_it(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    said = _said(r.program)
    assert said == ["The keys are at the front desk"] * 2
    branches = _branches(r.program)
    assert len(branches) == 2  # Sofia's answer decides Daniel's visit and her message; Daniel's decides his
    assert not check(r.program, turtlebot()).diagnostics


def test_anyone_who_says_yes_in_the_same_breath_as_the_question_is_a_branch_after_each() -> None:
    r = translate("ask everyone in the design lab if they want pizza and anyone who says yes, tell them it's in "
                  "the kitchen at 1", BUILDING)
    assert r.program is not None, r.questions
    asked = [c.args[1] for c, _ in calls(r.program) if c.name == "Ask"]
    assert asked == ["Do you want pizza?"] * 3  # the branch is not part of the question
    assert [value for _, value in _branches(r.program)] == ["yes"] * 3


@pytest.mark.parametrize(("text", "room"), [
    ("is Ben in? let me know", "office 11"),
    ("tell me whether anybody's in the kitchen", "kitchen"),
    ("could you go and check if Wei is at his desk and tell me", "office 5"),
])
def test_a_question_about_who_is_where_is_a_look_told_back(text: str, room: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    kinds = [(c.name, c.args[0] if c.args else None) for c, _ in calls(r.program)]
    assert kinds[:2] == [("Navigate", room), ("LookFor", "person")]
    assert ("Navigate", "home") in kinds and _said(r.program)


def test_tell_me_to_or_remind_me_to_is_a_note_for_the_teacher_when_back() -> None:
    r = translate("ask Marco whether the printer is fixed and if it isn't remind me to call IT", BUILDING)
    assert r.program is not None, r.questions
    assert _said(r.program) == ["Remember to call IT"]
    assert ("fixed/Marco", "no") in _branches(r.program) or any(v == "no" for _, v in _branches(r.program))
    r = translate("see if there's a first-aid kit in the kitchen, and if there isn't, tell me to order one",
                  BUILDING)
    assert r.program is not None, r.questions
    assert "Please order a first-aid kit for the kitchen" in _said(r.program)


def test_a_reading_whose_program_fails_its_check_is_asked_about_not_run() -> None:
    from graphbuilder.errands import ErrandReading, SayStep, compile_steps
    from graphbuilder.translate import _errand_translation
    from interpreter.syntax import parse

    broken = parse('P(V(1, if Is("lunch/Ben", "yes") then 2 else 2), V(2, do Say("hi") then 3)::V(3, end)::nil)')
    reading = ErrandReading(steps=[SayStep("hi")], program=broken)
    t = _errand_translation(reading, "x")
    assert t.program is None and t.holes and "doesn't hold together" in t.holes[0].question
    assert _errand_translation(ErrandReading(steps=[SayStep("hi")], program=compile_steps([SayStep("hi")])),
                               "x").program is not None


@pytest.mark.parametrize(("text", "rooms"), [
    ("every office on the east side, is anyone in? let me know",
     ["office 5", "office 6", "office 7", "office 8", "office 13", "office 14"]),
    ("go to each office off the west corridor and ask whoever's in if they want cake",
     ["office 4", "office 3", "office 2", "office 1"]),
    ("check all the offices in the north row for anyone", ["office 13", "office 14", "office 12", "office 11",
                                                           "office 10", "office 9"]),
])
def test_a_side_row_or_corridor_of_the_floor_is_the_rooms_there_nearest_first(text: str, rooms: list[str]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate" and c.args[0] != "home"] == rooms


@pytest.mark.parametrize(("q", "choices"), [
    ("he wants a sandwich, a wrap or a salad from the deli", ("sandwich", "wrap", "salad")),
    ("she would prefer to present in person or over Teams on Thursday", ("in person", "over teams")),
    ("they want to sit at table 1 or table 2 at the awards dinner", ("table 1", "table 2")),
    ("he wants the Monday or the Friday off for the swap", ("Monday", "Friday")),
    ("he would like tea or hot chocolate", ("tea", "hot chocolate")),
])
def test_the_choices_are_the_things_offered_without_the_words_around_them(q: str, choices: tuple[str, ...]) -> None:
    from graphbuilder.errands import _choices

    assert _choices(q) == choices


@pytest.mark.parametrize("text", ["Could you ask Wei whether he", "ask Priya if she can", "tell Ben that his"])
def test_an_errand_cut_off_mid_sentence_is_asked_about(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and r.questions


@pytest.mark.parametrize(("key", "value", "holds", "said"), [
    ("toolbox/robotics lab", "no", True, "there is no toolbox in the robotics lab"),
    ("person/office 13", "yes", False, "nobody is in office 13"),
    ("coffee/Marco", "yes", True, "Marco says “yes”"),
])
def test_a_branch_on_a_kept_answer_is_said_as_what_was_seen_or_answered(key: str, value: str, holds: bool,
                                                                       said: str) -> None:
    from dialogue.wording import condition

    assert condition(Call(name="Is", args=(key, value)), holds) == said


# -- session of 2026-12-23 (late): names typed a slip away, choices named, messages to every room -----------------
@pytest.mark.parametrize(("text", "person", "typed"), [
    ("could you ask sofai whether she can do the late shift", "Sofia", "sofai"),
    ("pop over to Hanah and ask if the report is ready", "Hannah", "Hanah"),
    ("ask Danile if he has a spare charger", "Daniel", "Danile"),
])
def test_a_name_typed_one_slip_away_is_mended_and_said(text: str, person: str, typed: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    asks = [c for c in _only(r.program) if c.name == "Ask"]
    assert [c.args[0] for c in asks] == [person]
    assert f"I took “{typed}” as {person}." in r.assumptions


@pytest.mark.parametrize("text", [
    "ask sofa if she can do the late shift",  # a word of English, not a slip: never changed
    "ask Zorro if he can do the late shift",  # nobody near it
])
def test_a_word_no_name_is_one_slip_from_is_not_mended(text: str) -> None:
    r = translate(text, BUILDING)
    assert not any(a.startswith("I took “") and " as " in a for a in r.assumptions)
    assert r.program is None or not any(c.name == "Ask" and c.args[0] == "Sofia" for c in _only(r.program))


@pytest.mark.parametrize(("text", "value"), [
    ("Ask Hannah if she wants the blue folder or the red one. If it's the red one, tell her it's in the print room.",
     "red one"),
    ("ask Jun whether he'd like tea or coffee; if he goes for coffee, tell him the machine is fixed", "coffee"),
    ("Ask Wei if he prefers the early or late train. If he picks the late one, tell him to leave at 6.", "late"),
])
def test_if_naming_one_of_the_choices_branches_on_it(text: str, value: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    branches = [v.content for v in r.program.vertices if isinstance(v.content, If)]
    assert len(branches) == 1 and branches[0].condition.name == "Is"
    assert branches[0].condition.args[1] == value


def test_tell_her_that_will_keeps_the_word_that() -> None:
    r = translate("Ask Priya whether she's free at 2. If she is, tell her that'll be the interview slot.", BUILDING)
    assert r.program is not None, r.questions
    said = [str(c.args[0]) for c in _only(r.program) if c.name == "Say"]
    assert said == ["That'll be the interview slot"]


@pytest.mark.parametrize("text", [
    "Go round each lab and announce that the fire doors are being tested at noon.",
    "pop into every lab and say the fire doors are being tested at noon",
    "Visit both labs and tell everyone the fire doors are being tested at noon - just say it out loud.",
])
def test_a_message_for_every_room_is_said_in_each(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert [c.args[0] for c in made if c.name == "Navigate"] == ["design lab", "robotics lab"] or \
        [c.args[0] for c in made if c.name == "Navigate"] == ["robotics lab", "design lab"]
    assert [c.args[0] for c in made if c.name == "Say"] == ["The fire doors are being tested at noon"] * 2


def test_tell_them_after_asking_in_every_room_is_the_answers_branch_not_a_message_everywhere() -> None:
    r = translate("Go to each lab, ask whoever's there if they've seen my umbrella, and anyone who says yes, "
                  "tell them I'll come by.", BUILDING)
    assert r.program is None or sum(c.name == "Say" for c in _only(r.program)) <= 2


@pytest.mark.parametrize(("text", "kind"), [
    ("Can you have a look in meeting room 1 and meeting room 2 and tell me which one is free?", "person"),
    ("We're short of a whiteboard. Take a look in meeting room 1, then meeting room 2, and tell me which one has it.",
     "whiteboard"),
])
def test_a_look_with_nothing_named_looks_for_what_the_errand_is_about(text: str, kind: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    looks = [c for c in _only(r.program) if c.name == "LookFor"]
    assert looks and all(c.args[0] == kind for c in looks)


def test_a_look_with_nothing_named_and_no_purpose_is_asked_about() -> None:
    r = translate("check meeting room 1 and meeting room 2 and tell me", BUILDING)
    assert r.program is None and any("What should I look for" in q for q in r.questions)


def test_first_this_room_then_that_one_stops_where_it_is_found() -> None:
    r = translate("The step ladder's gone walkabout. Check store cupboard 1 first, then store cupboard 2, and tell "
                  "me where it is.", BUILDING)
    assert r.program is not None, r.questions
    looks = [(c, keep) for c, keep in calls(r.program) if c.name == "LookFor"]
    assert [c.args[0] for c, _ in looks] == ["ladder", "ladder"]  # the kind the building calls it
    assert [c.args[0] for c in _only(r.program) if c.name == "Navigate"][:2] == ["store cupboard 1", "store cupboard 2"]
    first = next(v.content for v in r.program.vertices if isinstance(v.content, If)).condition
    assert first.args == (looks[0][1], "no")  # the second cupboard only when the first has none
    said = [str(c.args[0]) for c in _only(r.program) if c.name == "Say"]
    assert any("store cupboard 2" in s for s in said) and any("store cupboard 1" in s for s in said)


@pytest.mark.parametrize("text", [
    "Could you count how many people in the design lab would like pizza on friday?",
    "find out how many people in the design lab want pizza on friday",
])
def test_count_how_many_people_in_a_room_asks_each_and_tells_the_count(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    asked = [c.args[0] for c in made if c.name == "Ask"]
    assert asked and set(asked) == {p.name for p in BUILDING.people if p.room == "design lab"}
    said = [str(c.args[0]) for c in made if c.name == "Say"]
    assert len(said) == 1 and "{count" in said[0] and made[-2] == Call(name="Navigate", args=("home",))


def test_how_many_rooms_have_a_thing_is_a_look_in_each_and_the_count() -> None:
    r = translate("How many of the labs have a first aid kit in them? Go and count for me.", BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert [c.args[0] for c in made if c.name == "LookFor"] == ["first-aid kit", "first-aid kit"]
    assert "{count" in str(made[-1].args[0])


def test_i_need_a_count_makes_the_report_a_count() -> None:
    r = translate("Ask everyone in the design lab if they're coming to the quiz. I need a count.", BUILDING)
    assert r.program is not None, r.questions
    assert "{count" in str(_only(r.program)[-1].args[0])


def test_rooms_east_of_a_place_are_the_ones_past_its_edge() -> None:
    r = translate("Check every office west of the lobby for anyone in, and tell me which are empty.", BUILDING)
    assert r.program is not None, r.questions
    lobby = BUILDING.find("lobby")
    visited = [str(c.args[0]) for c in _only(r.program) if c.name == "Navigate" and c.args[0] != "home"]
    assert visited and all((BUILDING.find(v).min[0] + BUILDING.find(v).max[0]) / 2 < lobby.min[0]  # type: ignore[union-attr]
                           for v in visited)
    offices = [lm.name for lm in BUILDING.landmarks if getattr(lm, "category", None) == "office"
               and (lm.min[0] + lm.max[0]) / 2 < lobby.min[0]]  # type: ignore[union-attr]
    assert sorted(visited) == sorted(offices)


def test_wherever_there_is_one_is_the_look_s_yes_in_each_room() -> None:
    r = translate("Look in both labs for a printer and wherever there's one, take a photo of it.", BUILDING)
    assert r.program is not None, r.questions
    branches = [v.content for v in r.program.vertices if isinstance(v.content, If)]
    assert len(branches) == 2 and all(b.condition.args[1] == "yes" for b in branches)


def test_an_if_not_in_the_next_sentence_is_the_other_side_of_the_same_branch() -> None:
    r = translate("Check the lobby for a first aid kit. If there is one, take a photo. If not, come back and tell me.",
                  BUILDING)
    assert r.program is not None, r.questions
    branches = [v.content for v in r.program.vertices if isinstance(v.content, If)]
    assert len(branches) == 1  # one choice, its two sides: not a second test of the same answer


def test_a_choice_named_by_its_one_word_of_its_own_is_that_choice() -> None:
    r = translate("Ask Ben whether he'd like a window seat or an aisle seat, and if he says window, tell him it's "
                  "booked.", BUILDING)
    assert r.program is not None, r.questions
    branch = next(v.content for v in r.program.vertices if isinstance(v.content, If))
    assert branch.condition.args[1] in ("window seat", "window")  # the seat is both choices'


def test_tell_them_to_do_something_is_a_request_to_them() -> None:
    r = translate("ask Lena if she's going to the offsite; if she is, tell her to book a taxi", BUILDING)
    assert r.program is not None, r.questions
    assert [str(c.args[0]) for c in _only(r.program) if c.name == "Say"] == ["Please book a taxi"]


def test_a_reason_after_the_rooms_skipped_is_the_teacher_s() -> None:
    r = translate("Check every office for anyone in, but skip 5 and 6, they're being painted.", BUILDING)
    assert r.program is not None, r.questions
    visited = {str(c.args[0]) for c in _only(r.program) if c.name == "Navigate"}
    assert "office 5" not in visited and "office 6" not in visited and "office 7" in visited


@pytest.mark.parametrize(("indirect", "direct"), [
    ("she still wants to do the 1:1 at 11", "Do you still want to do the 1:1 at 11?"),
    ("he really is free at 4", "Are you really free at 4?"),
    ("he still has the spare key", "Do you still have the spare key?"),
    ("she's signed off the budget", "Have you signed off the budget?"),
    ("he's needed in reception", "Are you needed in reception?"),
    ("she's been to the dentist", "Have you been to the dentist?"),
    ("they need it after 3", "Do you need it after 3?"),
])
def test_a_question_turned_round_keeps_its_adverb_and_its_tense(indirect: str, direct: str) -> None:
    from graphbuilder.speech import direct_question

    assert direct_question(indirect) == direct


@pytest.mark.parametrize(("text", "choices"), [
    ("ask Ben whether he wants meeting room 1, 2 or 3 for the interview", ("meeting room 1", "meeting room 2",
                                                                          "meeting room 3")),
    ("ask Aisha if she can make the social - yes, no or maybe", ("yes", "no", "maybe")),
])
def test_choices_said_short_are_offered_whole(text: str, choices: tuple[str, ...]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    asks = [c for c in _only(r.program) if c.name == "Ask"]
    assert tuple(asks[0].args[2]) == choices  # type: ignore[arg-type]


@pytest.mark.parametrize("text", [
    "cna you ask Wei if the demo is still on, lmk",
    "Would you be a love and nip up to Wei's office and ask him if the demo is still on? Report back.",
    "quick one - anyway, ask Wei if the demo is still on and tell me",
])
def test_slips_politeness_and_openers_are_no_steps(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[0] == Call(name="Navigate", args=("office 5",))
    assert [c.args[1] for c in made if c.name == "Ask"] == ["Is the demo still on?"]


def test_someone_without_a_name_is_looked_for_as_a_person() -> None:
    r = translate("can you check if the new starter is in office 13 yet and let me know", BUILDING)
    assert r.program is None or [c.args[0] for c in _only(r.program) if c.name == "LookFor"] == ["person"]


def test_a_place_said_then_another_in_its_stead_is_the_second() -> None:
    r = translate("Look in store cupboard 1, sorry, store cupboard 2 for the step ladder and tell me", BUILDING)
    assert r.program is not None, r.questions
    assert next(c.args[0] for c in _only(r.program) if c.name == "Navigate") == "store cupboard 2"


def test_actually_inside_a_question_is_no_correction() -> None:
    r = translate("ask Wei if he actually wants the spare monitor", BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[1] for c in _only(r.program) if c.name == "Ask"] == ["Do you actually want the spare monitor?"]


def test_is_a_room_empty_is_a_look_told_back_in_the_teacher_s_word() -> None:
    r = translate("Is meeting room 2 empty? I need to make a call in there.", BUILDING)
    assert r.program is not None, r.questions
    said = [str(c.args[0]) for c in _only(r.program) if c.name == "Say"]
    assert "Meeting room 2 is empty" in said and "Someone is in meeting room 2" in said
    assert any("as background" in a for a in r.assumptions)  # the teacher's own plan, no step


def test_ask_who_wants_a_choice_asks_whoever_is_in_each_room() -> None:
    r = translate("Go round both labs and ask who wants pizza or pasta, then tell me how many of each.", BUILDING)
    assert r.program is not None, r.questions
    asks = [c for c in _only(r.program) if c.name == "Ask"]
    assert asks and all(tuple(c.args[2]) == ("pizza", "pasta") for c in asks)  # type: ignore[arg-type]


def test_checking_a_room_is_empty_is_a_look_not_emptying_it() -> None:
    r = translate("check office 14 is empty and tell me", BUILDING)
    assert not r.refusals if hasattr(r, "refusals") else True
    assert r.program is not None, r.questions
    assert [c.args[0] for c in _only(r.program) if c.name == "LookFor"] == ["person"]


@pytest.mark.parametrize(("text", "rest"), [
    ("Team lunch planning! Ask Ben if he's coming on Friday and tell me.", "Are you coming on Friday?"),
    ("Quiz night poll: ask Ben if he's coming on Friday and tell me.", "Are you coming on Friday?"),
])
def test_a_heading_before_the_errand_is_no_step(text: str, rest: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[1] for c in _only(r.program) if c.name == "Ask"] == [rest]


def test_a_person_s_office_said_alone_is_where_him_is() -> None:
    r = translate("Ben's office please. Ask him does he want the early or the late slot. Report back.", BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert made[0] == Call(name="Navigate", args=("office 11",))
    ask = next(c for c in made if c.name == "Ask")
    assert ask.args[0] == "Ben" and ask.args[1] == "Do you want the early or the late slot?"
    assert tuple(ask.args[2]) == ("early", "late")  # type: ignore[arg-type]


def test_come_back_with_the_votes_tells_each_choice_s_count() -> None:
    r = translate("Ask Jun and Maya whether they'd prefer curry or pizza, then come back with the votes.", BUILDING)
    assert r.program is not None, r.questions
    said = str(_only(r.program)[-1].args[0])
    assert "= curry}" in said and "= pizza}" in said


def test_it_after_a_photo_is_the_thing_photographed() -> None:
    r = translate("take a photo of the whiteboard in meeting room 1, then ask Aisha if she needs what's on it",
                  BUILDING)
    assert r.program is not None, r.questions
    ask = next(c for c in _only(r.program) if c.name == "Ask")
    assert "the whiteboard in meeting room 1" in str(ask.args[1])


def test_if_this_and_whether_that_are_two_questions_to_the_same_person() -> None:
    r = translate("Pop over to Hannah and ask her if she's read the contract, and whether she wants me to send it "
                  "to legal. Let me know both.", BUILDING)
    assert r.program is not None, r.questions
    asks = [c for c in _only(r.program) if c.name == "Ask"]
    assert [c.args[0] for c in asks] == ["Hannah", "Hannah"]
    assert asks[0].args[1] == "Have you read the contract?"
    assert "send the contract" in str(asks[1].args[1])


def test_the_teacher_s_reason_after_a_comma_is_not_asked() -> None:
    r = translate("ask whoever's in meeting room 4 if they'll be long, I've got a client arriving at 3", BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[1] for c in _only(r.program) if c.name == "Ask"] == ["Will you be long?"]


def test_come_back_and_tell_me_in_a_look_s_branch_says_what_was_not_there() -> None:
    r = translate("Check the kitchen for the step ladder. If it's there, take a photo. If it isn't, come back and "
                  "tell me.", BUILDING)
    assert r.program is not None, r.questions
    said = [str(c.args[0]) for c in _only(r.program) if c.name == "Say"]
    assert said == ["The step ladder is not in the kitchen"]


def test_a_third_person_in_a_message_is_not_the_listener() -> None:
    r = translate("Lena's taxi is here. Go and tell her he's waiting by the front door.", BUILDING)
    assert r.program is not None, r.questions
    said = [str(c.args[0]) for c in _only(r.program) if c.name == "Say"]
    assert said == ["Your taxi is waiting by the front door"]


def test_she_s_got_said_to_her_is_you_ve_got() -> None:
    r = translate("tell Hannah she's got a parcel at reception", BUILDING)
    assert r.program is not None, r.questions
    assert [str(c.args[0]) for c in _only(r.program) if c.name == "Say"] == ["You've got a parcel at reception"]


@pytest.mark.parametrize(("text", "said"), [
    ("ask Wei if he can cover reception. If he can't, come back and tell me.", "Wei can't cover reception"),
    ("ask Ben if he's finished the slides; if he has, come back and tell me", "Ben has finished the slides"),
])
def test_come_back_and_tell_me_in_an_answer_s_branch_says_that_answer(text: str, said: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert [str(c.args[0]) for c in _only(r.program) if c.name == "Say"] == [said]


def test_if_they_re_coming_with_nothing_to_come_to_is_asked_about() -> None:
    r = translate("ask Lena and Jun if they're coming and tell me", BUILDING)
    assert r.program is None and any("coming to what" in q for q in r.questions)


def test_if_they_re_coming_after_the_news_of_an_event_is_coming_to_it() -> None:
    r = translate("The leaving do is on Friday. Ask Lena if she's coming.", BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[1] for c in _only(r.program) if c.name == "Ask"] == ["Are you coming to the leaving do?"]


@pytest.mark.parametrize(("text", "said"), [
    ("How many of the meeting rooms are in use at the moment?", "meeting rooms are in use"),
    ("check every office for anyone and tell me how many are empty", "offices are empty"),
])
def test_how_many_rooms_are_in_use_or_empty_is_counted_in_the_teacher_s_words(text: str, said: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    last = str(_only(r.program)[-1].args[0])
    assert "{count" in last and last.endswith(said)
    assert ("= no}" in last) == ("empty" in said)


def test_are_there_any_things_in_the_rooms_is_a_look_in_each_told_back() -> None:
    r = translate("Are there any plants in the meeting rooms? Let me know.", BUILDING)
    assert r.program is not None, r.questions
    made = _only(r.program)
    assert [c.args[0] for c in made if c.name == "LookFor"] == ["plant"] * 4
    assert "{which" in str(made[-1].args[0])


def test_the_room_lot_is_everyone_in_that_room() -> None:
    r = translate("ask the design lab crowd if they fancy pizza", BUILDING)
    assert r.program is not None, r.questions
    asked = [c.args[0] for c in _only(r.program) if c.name == "Ask"]
    assert set(asked) == {p.name for p in BUILDING.people if p.room == "design lab"}


def test_there_yet_is_no_thing_to_look_for() -> None:
    r = translate("can you see if the new starter is in office 14 yet", BUILDING)
    assert r.program is None or [c.args[0] for c in _only(r.program) if c.name == "LookFor"] == ["person"]
    r = translate("go to office 13 and see if the new guy is there yet, lmk", BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[0] for c in _only(r.program) if c.name == "LookFor"] == ["person"]


def test_either_of_them_is_each_one_asked_and_the_report_names_who() -> None:
    r = translate("Ask Wei and Daniel if either of them can do the robot demo, and tell me who can.", BUILDING)
    assert r.program is not None, r.questions
    asked = [c.args[1] for c, _ in calls(r.program) if c.name == "Ask"]
    assert asked == ["Can you do the robot demo?"] * 2
    [said] = [c.args[0] for c, _ in calls(r.program) if c.name == "Say"]
    assert str(said).startswith("Can do the robot demo: {which")


def test_a_request_passed_on_keeps_its_objects_and_want_rid_of_is_whole() -> None:
    r = translate("Ask Aisha and then Marco whether they've got any old monitors they want rid of. Whoever says "
                  "yes, tell them to put them outside store cupboard 1 on Friday.", BUILDING)
    assert r.program is not None, r.questions
    said = {str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"}
    assert said == {"Please put them outside store cupboard 1 on Friday"}
    assert {str(c.args[1]) for c, _ in calls(r.program) if c.name == "Ask"} == \
        {"Have you got any old monitors you want rid of?"}
    own = translate("tell Hannah to ring her mum", BUILDING)
    assert own.program is not None and [str(c.args[0]) for c, _ in calls(own.program) if c.name == "Say"] == \
        ["Please ring your mum"]


def _navigations(program: str) -> list[str]:
    return re.findall(r'Navigate\("([^"]+)"\)', program)


@pytest.mark.parametrize("more", ["and ask Marco too", "oh, Marco as well please"])
def test_a_question_added_after_come_back_and_tell_me_is_asked_before_coming_back_and_told(more: str) -> None:
    replies, program = converse_in_building(
        "could you ask Priya whether she can make the 3 o'clock, then come back and tell me", more, "that's all")
    assert program is not None, replies
    assert _navigations(program) == ["office 1", "office 4", "home"], program  # Marco before home
    after_home = program.split('Navigate("home")')[1]
    assert "{answer/Priya}" in after_home and "Marco can make the 3 o'clock: {answer/Marco}" in after_home
    assert "Added steps 3-4" in replies[1], replies[1]


@pytest.mark.parametrize("more", ["oh and office 14 while you're at it", "and office 13 and 14 as well",
                                  "and check office 14 for a first-aid kit too"])
def test_a_room_added_to_a_round_of_looks_is_looked_in_before_coming_back(more: str) -> None:
    replies, program = converse_in_building(
        "check every meeting room for a first-aid kit and tell me which ones have one", more, "that's all")
    assert program is not None, replies
    rooms = _navigations(program)
    assert rooms[-1] == "home" and "office 14" in rooms and rooms.index("office 14") < rooms.index("home")
    assert program.count('LookFor("first-aid kit")') == len(rooms) - 1  # each room, the same look
    assert "Noted" not in replies[1], replies[1]


def test_if_she_cant_ask_marco_instead_is_not_a_change_of_person() -> None:
    replies, program = converse_in_building(
        "could you ask Priya whether she can make the 3 o'clock, then come back and tell me",
        "oh and if she can't, ask Marco instead")
    assert "Changed" not in replies[1] and "instead of Priya" not in replies[1], replies[1]
    assert program is not None and 'Ask("Priya"' in program


@pytest.mark.parametrize(("text", "choices"), [
    ("wud u ask Lena if she wants the 9.15 or the 9.45 train tmrw", ("9.15", "9.45")),
    ("ask Lena if she wants the 9:15 or the 9:45 train", ("9:15", "9:45")),
    ("any chance you could ask Ben if he wants the 10am or the 2pm slot?", ("10am", "2pm")),
])
def test_times_offered_as_choices_stay_whole_and_text_speak_is_read(text: str, choices: tuple[str, ...]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    [(ask, key)] = [(c, k) for c, k in calls(r.program) if c.name == "Ask"]
    assert ask.args[2] == choices and key is not None and not key[0].isdigit()


@pytest.mark.parametrize("text", ["r u able to ask Ben abt the mtg tmw", "wud u ask Ben summat about the mtg"])
def test_asking_a_person_something_unread_is_a_question_never_words_said_aloud(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and r.questions and "Ben" in r.questions[0], (r.text, r.questions)


@pytest.mark.parametrize("text", [
    "pop into the kitchen and take a pic of the coffee machine pls, someone said its leaking",
    "Take a pic of the plant in the boardroom, it's looking a bit sad.",
    "Could you snap a photo of the whiteboard in meeting room 1 before the cleaners wipe it?",
    "Could you ask Ben if he's free? Thanks a million.",
    "Hey! Awesome job yesterday btw. Could you ask Sofia if she's gotten the updated floor plan?",
])
def test_a_comment_a_reason_or_thanks_around_the_request_is_not_asked_about(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert not any(c.name == "Say" for c, _ in calls(r.program))  # nothing of the comment is said aloud
    assert all("Are you gotten" not in str(c.args) for c, _ in calls(r.program))


def test_a_thing_in_a_locked_room_is_refused_and_not_photographed_from_outside() -> None:
    r = translate("Photograph the server rack for the IT audit, ta.", BUILDING)
    assert r.program is None and r.questions and "server room" in r.questions[0] and "can't" in r.questions[0]
    rest = translate("ask Ben if he's free and take a photo of the server rack", BUILDING)
    assert rest.rest is not None and [c.name for c, _ in calls(rest.rest)] == ["Navigate", "Ask"]


@pytest.mark.parametrize(("text", "order"), [
    ("Ask Sofia, then Wei, then Priya whether they're coming to the all-hands on Monday.", ["Sofia", "Wei", "Priya"]),
    ("First Ben, then Lena: ask each of them whether they want fruit, crisps or chocolate, and come back and "
     "tell me what each said.", ["Ben", "Lena"]),
])
def test_people_listed_with_then_are_asked_in_that_order(text: str, order: list[str]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[0] for c, _ in calls(r.program) if c.name == "Ask"] == order


def test_rooms_listed_with_and_then_are_each_looked_in_and_a_thing_is_never_a_room_of_the_list() -> None:
    r = translate("Check the lobby, meeting room 2 and then meeting room 4 for a first aid kit, and tell me which "
                  "don't have one.", BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate"] == \
        ["lobby", "meeting room 2", "meeting room 4", "home"]
    kit = translate("check the kitchen for the first-aid kit, then the lobby, then meeting room 1, and tell me "
                    "which ones have one", BUILDING)
    assert kit.program is not None and sum(c.name == "LookFor" for c, _ in calls(kit.program)) == 3


def test_whichever_she_says_is_her_answer_passed_on_and_how_many_yes_and_no_are_both_counted() -> None:
    r = translate("Could you ask Aisha whether it's Friday the 12th or Saturday the 13th, and then tell Lena "
                  "whichever she says?", BUILDING)
    assert r.program is not None, r.questions
    [said] = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]
    assert said.startswith("Aisha says {") and "whichever" not in said.lower()
    n = translate("Go round offices 10, 11 and 12 and ask whoever's there if they'll bake something for the "
                  "charity sale. Then come back and tell me how many said yes and how many said no.", BUILDING)
    assert n.program is not None, n.questions
    [count] = [str(c.args[0]) for c, _ in calls(n.program) if c.name == "Say"]
    assert "= yes}" in count and "= no}" in count and "how many" not in count


def test_tell_someone_the_same_question_asks_it_and_the_same_with_nothing_before_is_asked_about() -> None:
    r = translate("ask Lena would she like a biscuit with her tea, yes or no, and then tell Ben the same question",
                  BUILDING)
    assert r.program is not None and [c.args[0] for c, _ in calls(r.program) if c.name == "Ask"] == ["Lena", "Ben"]
    alone = translate("tell Ben the same", BUILDING)
    assert alone.program is None and alone.questions


@pytest.mark.parametrize(("text", "told"), [
    ("is there a first aid kit in the design lab", True),  # a question typed without its mark
    ("Can you check whether the kitchen's empty? I want to run a quick stand-up in there.", True),
    ("Can you go and see if the boardroom's free, and if it is, take a photo of the whiteboard?", False),
])
def test_a_look_asked_as_a_question_is_told_back_unless_the_errand_uses_it(text: str, told: bool) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    names = [c.name for c, _ in calls(r.program)]
    assert "LookFor" in names and (Call(name="Navigate", args=("home",)) in _only(r.program)) == told


def test_would_you_mind_with_ing_verbs_is_the_request_and_a_participle_stays() -> None:
    r = translate("Hiya! Would you mind nipping up to Lena's office and asking whether she's booked the boardroom "
                  "for Thursday's client call? Cheers.", BUILDING)
    assert r.program is not None, r.questions
    assert [str(c.args[1]) for c, _ in calls(r.program) if c.name == "Ask"] == \
        ["Have you booked the boardroom for Thursday's client call?"]
    coming = translate("would you mind asking Ben if he's coming to lunch", BUILDING)
    assert coming.program is not None and "Are you coming to lunch?" in str(coming.program)


def test_do_the_same_in_another_room_repeats_what_was_said_there() -> None:
    r = translate("Go to the boardroom and photograph the whiteboard, then do the same in meeting room 3.", BUILDING)
    assert r.program is not None, r.questions
    assert _only(r.program) == [Call(name="Navigate", args=("meeting room 4",)),
                                Call(name="LookAt", args=("whiteboard 4",)), Call(name="Photo", args=()),
                                Call(name="Navigate", args=("meeting room 3",)),
                                Call(name="LookAt", args=("whiteboard 3",)), Call(name="Photo", args=())]


@pytest.mark.parametrize("back", ["then pop back and let me know what she said", "and then come back",
                                  "nip back and tell me"])
def test_coming_back_in_a_later_turn_is_going_home_never_a_move_backwards(back: str) -> None:
    replies, program = converse_in_building("ask Aisha if she's coming to lunch today", back, "that's all")
    assert program is not None and 'Navigate("home")' in program and "Move(" not in program, replies
    assert "how far" not in " ".join(replies).lower()


def test_one_look_said_twice_is_one_look_and_a_later_make_it_moves_it_to_that_room() -> None:
    replies, program = converse_in_building("have a look in meeting room 2 and see if anyone's in there",
                                            "actually make it meeting room 3", "and let me know", "that's all")
    assert program is not None, replies
    assert program.count("LookFor(") == 1 and _navigations(program) == ["meeting room 3", "home"]
    assert "meeting room 2" not in program and "instead of meeting room 2" in replies[1]


def test_when_you_find_it_in_a_later_turn_is_read_with_the_search_before_it() -> None:
    replies, program = converse_in_building("look for the step ladder in store cupboard 1",
                                            "if it's not there try store cupboard 2", "when you find it take a photo",
                                            "then come back", "that's all")
    assert program is not None and "Asked(" not in program, replies  # never "you find it?" put to the teacher
    assert program.count("Photo()") == 2 and _navigations(program) == ["store cupboard 1", "store cupboard 2",
                                                                         "home"]


def test_leaving_out_a_room_named_in_a_later_turn_takes_out_its_visit_and_photo() -> None:
    replies, program = converse_in_building("take a photo of the whiteboard in every meeting room",
                                            "actually leave out meeting room 2", "then come back", "that's it")
    assert program is not None, replies
    assert "meeting room 2" not in program and program.count("Photo()") == 3 and "Do you mean" not in replies[1]


def test_a_room_added_by_its_alias_and_each_of_them_after_going_to_a_room() -> None:
    replies, program = converse_in_building("Pop into meeting room 3 and check there's a first-aid kit in there",
                                            "come back and tell me", "oh, and the boardroom while you're at it")
    assert program is not None and _navigations(program) == ["meeting room 3", "meeting room 4", "home"], replies
    lab, program2 = converse_in_building("go to the design lab", "ask each of them whether they want tea or coffee")
    assert program2 is not None and [m for m in re.findall(r'Ask\("(\w+)"', program2)] == ["Jun", "Maya", "Leo"], lab


def test_after_a_refusal_an_acknowledgement_is_no_step_and_her_is_the_person_named_before() -> None:
    replies, program = converse_in_building("take these printouts to Lena please",
                                            "ah ok. then just tell her theyre ready in the print room", "and come back")
    assert program is not None and _navigations(program) == ["office 10", "home"], replies
    assert "ah ok" not in " ".join(replies[1:]).lower()


def test_actually_ask_someone_as_well_is_one_more_question_before_coming_back() -> None:
    replies, program = converse_in_building("hey, can you ask Wei and Sofia if they wanna order pizza for lunch",
                                            "and come back and tell me how many said yes",
                                            "actually ask Daniel as well")
    assert program is not None and _navigations(program) == ["office 5", "office 6", "office 7", "home"], replies


@pytest.mark.parametrize(("text", "said"), [
    ("Check with Marco whether he's driving to the offsite tomorrow. If yes, ask if he's got room for two more. If "
     "no, never mind.", []),
    ("Have a look in meeting room 2; if anyone's in there, tell them the room is booked from 2 o'clock.",
     ["The room is booked from 2 o'clock"]),
])
def test_never_mind_is_nothing_and_them_after_a_look_is_whoever_was_found(text: str, said: list[str]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"] == said


def test_an_answer_asked_only_on_one_way_is_told_on_that_way_and_each_way_comes_back() -> None:
    r = translate("Ask Wei if he's free at 4. If not, ask whether half 4 works instead. Let me know.", BUILDING)
    assert r.program is not None, r.questions
    assert 'Ask("Wei", "Does half 4 work instead?"' in str(r.text)
    assert r.text is not None and r.text.count('Navigate("home")') == 2 and "Wei is not free at 4" in r.text


def test_in_a_building_words_the_teaching_reader_leaves_out_are_asked_about_and_a_reason_first_is_background() -> None:
    r = translate("The contractors want to see what state the workbench is in, could you snap a photo of it? It's in "
                  "the robotics lab.", BUILDING)
    assert r.program is None and r.questions  # never a bare photo of wherever the robot stands
    ok = translate("ur battery's looking low, go to the charging dock", BUILDING)
    assert ok.program is not None and _only(ok.program) == [Call(name="Navigate", args=("charging dock",))]
    assert any("background" in a for a in ok.assumptions)


def test_telling_and_asking_the_same_people_is_one_visit_each() -> None:
    r = translate("So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each "
                  "of them if they can still make it, and let me know who can't.", BUILDING)
    assert r.program is not None, r.questions
    assert [c.args[0] for c, _ in calls(r.program) if c.name == "Navigate"] == \
        ["office 1", "office 4", "office 7", "home"]
    assert "Can't make it: {which" in str(r.text)


def test_if_either_of_them_hasnt_is_whoever_says_no_and_how_many_said_yes_asked_is_the_count() -> None:
    r = translate("Can you ask Hannah and Jun whether they've got their fire warden vests? If either of them hasn't, "
                  "tell them there are spares at reception.", BUILDING)
    assert r.program is not None, r.questions
    assert str(r.text).count('if Is("') == 2 and '"no") then' in str(r.text)
    assert "There are spare fire warden vests at reception" in str(r.text)
    n = translate("Go round offices 10, 11 and 12 and ask whoever's there if they'll bake something for the charity "
                  "sale. How many said yes?", BUILDING)
    assert n.program is not None and "{count" in str(n.text), n.questions


def test_an_errand_then_a_saved_task_in_one_turn_uses_the_task_and_the_plan_is_never_an_answer() -> None:
    replies, program = converse_in_building("check the kitchen for a first-aid kit", "that's all",
                                            "save it as kit round", "ask Priya if she wants a tea, then do kit round",
                                            "what's the plan")
    assert "Using your task 'kit round'" in replies[3], replies[3]
    assert program is not None and _navigations(program) == ["office 1", "kitchen"]
    _, nothing = converse_in_building("ask Priya if she wants a tea, then do the kit round", "what's the plan")
    assert nothing is None  # asked about "do the kit round"; "what's the plan" is not taken as its answer


def test_an_answer_that_starts_with_go_is_still_an_answer() -> None:
    replies, program = converse_in_building("ask her if she wants tea or coffee", "go to Hannah")
    assert program is not None and 'Ask("Hannah"' in program, replies


# -- what "it", "them", "there" and the teacher's "I" stand for, in words passed on ---------------------------
THINGS = ["laminator", "heating", "coffee machine", "umbrella", "projector", "spare key"]
SAID_BEFORE = ["The {thing}'s on the blink again. ", "I've lost my {thing}. ", "So we've got a new {thing}. ",
               "Quick one about the {thing}: "]
ASKED_WITH_IT = ["whether {they} want it fixed", "if {they}'ve seen it", "whether it's working for {them}",
                 "if {they}'ve used it today", "whether {they} need it this afternoon"]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(THINGS), st.sampled_from(SAID_BEFORE), st.sampled_from(ASKED_WITH_IT),
       st.sampled_from([("Priya", "she", "her"), ("Ben", "he", "him"), ("whoever's in office 13", "they", "them")]))
def test_what_it_stands_for_is_named_to_a_listener_who_never_heard_it(
        thing: str, before: str, asked: str, who: tuple[str, str, str]) -> None:
    person, they, them = who
    text = before.format(thing=thing) + f"Could you ask {person} " + asked.format(they=they, them=them) + "?"
    r = translate(text, BUILDING)
    if r.program is None:
        assert r.questions, text  # never silent
        return
    asks = [str(c.args[1]) for c, _ in calls(r.program) if c.name == "Ask"]
    assert asks, text
    for words in asks:
        assert re.search(rf"\bthe (?:new )?{thing}\b", words.lower()), (text, words)
        assert not re.search(r"\bit\b", words), (text, words)


@pytest.mark.parametrize(("text", "words"), [
    ("Go round meeting rooms 3 and 4 and take a photo of each whiteboard, then go and ask Hannah if she wants them "
     "wiped.", "Do you want the whiteboards wiped?"),
    ("Check whether the kitchen's empty; if it is, ask Ben if he wants to use it for his team huddle.",
     "Do you want to use the kitchen for your team huddle?"),
    ("go to the design lab and look for the printer. when you find it, take a photo. then ask Maya if it's still "
     "jamming", "Is the printer still jamming?"),
    ("Ask Ben whether he wants me to print the holiday rota.", "Do you want us to print the holiday rota?"),
    ("Go round both labs and ask whoever's there if they've seen my red notebook.", "Have you seen a red notebook?"),
])
def test_words_passed_on_name_their_things_and_speak_for_the_office(text: str, words: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    said = [str(c.args[1] if c.name == "Ask" else c.args[0]) for c, _ in calls(r.program) if c.name in ("Ask", "Say")]
    assert words in said, said


@pytest.mark.parametrize(("text", "room", "value"), [
    ("If the boardroom's empty, go and tell Priya she can have it now. Otherwise just come back.", "meeting room 4",
     "no"),
    ("if meeting room 3 is free can you tell Wei he can use it", "meeting room 3", "no"),
    ("If the kitchen is in use, come back and tell me.", "kitchen", "yes"),
])
def test_a_room_said_empty_or_in_use_is_looked_in_first_and_the_rest_depends_on_it(
        text: str, room: str, value: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    first, look = r.program.vertices[0].content, r.program.vertices[1].content
    assert isinstance(first, Do) and first.action == Call(name="Navigate", args=(room,))
    assert isinstance(look, Do) and look.action == Call(name="LookFor", args=("person",))
    branch = r.program.vertices[2].content
    assert isinstance(branch, If) and branch.condition == Call(name="Is", args=(look.keep, value))
    said = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]
    assert not any(re.search(r"\bit\b", s) for s in said), said  # "you can have it": which room?


# -- the session of 2026-12-24: kinds found in a sixth author's errands and in probe phrasings -------------------
def _places_gone(program: object) -> list[str]:
    return [str(c.args[0]) for c, _ in calls(program) if c.name == "Navigate"]


@pytest.mark.parametrize(("text", "rooms"), [
    ("Ask all the people in offices 9 to 12 if they want lunch and tell me who said yes.",
     ["office 9", "office 10", "office 11", "office 12", "home"]),
    ("check offices 14 through 12 for anyone", ["office 14", "office 13", "office 12"]),
])
def test_a_range_of_rooms_is_each_room_in_the_order_said(text: str, rooms: list[str]) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert _places_gone(r.program) == rooms


@pytest.mark.parametrize("text", [
    "Ask Ben if he's free at 3 and whether he wants a coffee. Report back.",
    "Ask Priya two things: does she want tea or coffee, and is she coming to the 3 o'clock. Report back.",
])
def test_report_back_after_several_questions_tells_every_answer(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    kept = [k for c, k in calls(r.program) if c.name == "Ask"]
    said = " ".join(str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say")
    assert len(kept) == 2 and all("{" + str(k) + "}" in said for k in kept), said


@pytest.mark.parametrize("text", [
    "Find out how many of Priya, Aisha, Marco and Wei would like a cuppa, and come and tell me the number.",
    "Go round Marco, Aisha, Tom and Priya in that order and count how many want a sandwich from the lunch run.",
])
def test_a_count_over_named_people_asks_each_and_tells_how_many(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    asked = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Ask"]
    named = [p.name for p in BUILDING.people if p.name in text]
    assert sorted(asked) == sorted(named) and len(asked) == 4
    said = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]
    assert said and re.search(r"\{count [^}]+ = yes\}", said[-1]), said


@pytest.mark.parametrize(("text", "value"), [
    ("Ask Lena if she wants lunch. Unless she says yes, ask Ben.", "no"),
    ("Ask Aisha if she can make the 3 o'clock. In case she can't, let Marco know he'll be chairing it.", "no"),
])
def test_unless_and_in_case_are_branches_on_the_answer(text: str, value: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    branch = next(v.content for v in r.program.vertices if isinstance(v.content, If))
    assert branch.condition.args[1] == value
    said = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]
    assert not any(re.search(r"\bit\b", s) for s in said), said  # "chairing it": the 3 o'clock


def test_a_things_presence_asked_of_the_robot_is_a_look_told_back() -> None:
    r = translate("Is the step ladder still in store cupboard 1?", BUILDING)
    assert r.program is not None, r.questions
    names = [c.name for c, _ in calls(r.program)]
    assert names[:3] == ["Navigate", "LookFor", "Navigate"] and "Say" in names
    assert _places_gone(r.program) == ["store cupboard 1", "home"]


@pytest.mark.parametrize("text", [
    "Hey buddy, so basically I need you to, like, go check the print room and see if anyone's in there, 'cause "
    "I've got a huge job to print. Just come back and tell me.",
    "Sorry to bother you, but could you check whether anyone's in the kitchen and ping me?",
    "Yo robot, is anyone in meeting room 2? Fill me in.",
])
def test_spoken_fillers_and_openers_are_read_through(text: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert [c.name for c, _ in calls(r.program)][:2] == ["Navigate", "LookFor"]
    assert _places_gone(r.program)[-1] == "home"


def test_who_said_no_reports_the_noes() -> None:
    r = translate("Could you ask Wei, Sofia and Daniel, in that order, whether they're OK with the fire drill, and "
                  "tell me who said no?", BUILDING)
    assert r.program is not None, r.questions
    assert _places_gone(r.program) == ["office 5", "office 6", "office 7", "home"]
    said = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]
    assert said and "= no}" in said[-1] and "= yes}" not in said[-1], said


@pytest.mark.parametrize(("text", "about"), [
    ("Yo robot, ask Marco tea or coffee and Priya tea or coffee, then tell me both.", "Priya"),
    ("could you see if anyone's in the lobby? If so, ask them who they're here to see.", "answers"),
])
def test_answers_it_cannot_offer_are_asked_about_never_guessed(text: str, about: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and any(about in q for q in r.questions), r.questions


@pytest.mark.parametrize(("text", "rooms", "asked"), [
    ("pop over to Priya in office 1 and ask if she wants tea or coffee", ["office 1"], "Priya"),
    ("pop over to Priya in the kitchen and ask if she wants tea", ["kitchen"], "Priya"),
    ("Find Sofia and ask if she'd prefer tea or coffee", ["office 6"], "Sofia"),
    ("Knock on Ben's door and ask if he wants coffee", ["office 11"], "Ben"),
])
def test_going_to_a_person_is_going_where_they_are(text: str, rooms: list[str], asked: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert _places_gone(r.program) == rooms
    assert [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Ask"] == [asked]


@pytest.mark.parametrize(("text", "said"), [
    ("Could ya remind Lena about the 3 o'clock meeting", "Just a reminder about the 3 o'clock meeting"),
    ("Pass a message to Wei: the client is running 20 minutes late.", "The client is running 20 minutes late"),
    ("Ask Daniel if he wants coffee, and whatever he says, pass it on to Wei.", "Daniel says {coffee/Daniel}"),
])
def test_messages_and_answers_passed_on_are_said_in_full(text: str, said: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert said in [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]


@pytest.mark.parametrize(("text", "question"), [
    ("tell Ben about the cake", "What should I tell Ben about the cake?"),
    ("Ring Grace on her mobile", "I can't ring Grace on her mobile"),
    ("Could you email Marco the agenda?", "I can't email Marco"),
])
def test_a_message_without_its_words_or_by_phone_is_asked_or_refused(text: str, question: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is None and any(q.startswith(question) for q in r.questions), r.questions


@pytest.mark.parametrize(("text", "asked", "question"), [
    ("Um, okay, so, go to office, uh, office 10 and ask Lena if she, if she got the parcel, and then, uh, come back "
     "and tell me.", "Lena", "Did you get the parcel?"),
    ("ask sofia tea or coffee then ask daniel the same lol", "Sofia", "Would you like tea or coffee?"),
    ("Go to office of Marco and ask him he has the fire drill information, yes or no.", "Marco",
     "Do you have the fire drill information?"),
    ("Please you go to office 5 and ask to Wei if he is coming in the meeting of three o'clock, after tell me.", "Wei",
     "Are you coming in the meeting of 3 o'clock?"),
])
def test_dictated_texted_and_second_language_errands_are_read_as_meant(text: str, asked: str, question: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    asks = [(str(c.args[0]), str(c.args[1])) for c, _ in calls(r.program) if c.name == "Ask"]
    assert asks[0] == (asked, question), asks


@pytest.mark.parametrize(("text", "hole"), [
    ("Priya, Wei, Daniel: meeting at three, yes or no. Report who.", "= yes}"),
    ("Check every meeting room for a first-aid kit and report which ones have none.", "= no}"),
    ("Daniel, then Wei, then Ben: coffee yes or no. Tally it.", "{count coffee = yes}"),
])
def test_a_terse_report_says_what_was_asked_for(text: str, hole: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    said = [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]
    assert said and hole in said[-1], said


def test_several_people_said_to_be_in_are_looked_for_where_they_are() -> None:
    r = translate("go see if maya and jun r in the design lab and lmk who", BUILDING)
    assert r.program is not None, r.questions
    assert [c.name for c, _ in calls(r.program)][:2] == ["Navigate", "LookFor"]
    assert _places_gone(r.program) == ["design lab", "home"]
    assert not [c for c, _ in calls(r.program) if c.name == "Ask"]  # never "Do you and Jun are in …?"


@pytest.mark.parametrize(("text", "said"), [
    ("tell lena im running 10 min late for the meeting",
     "A message for you: “I'm running 10 min late for the meeting.”"),
    ("Ask Aisha whether she prefers the 3 o'clock or a later slot. Once you're done, tell Marco her answer.",
     "Aisha says {slot/Aisha}"),
    ("oh and tell Wei the 3 o'clock is moved to the boardroom too", "The 3 o'clock is moved to the boardroom"),
])
def test_a_message_passed_on_is_the_teachers_in_their_own_words(text: str, said: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert said in [str(c.args[0]) for c, _ in calls(r.program) if c.name == "Say"]


@pytest.mark.parametrize(("text", "thing", "room"), [
    ("Robotics lab: is the toolbox there? Come back and say.", "toolbox", "robotics lab"),
    ("Please forgive me for asking, I'm new and I don't know where anything is yet, but could you look in store "
     "cupboard 1 and tell me whether there's a step ladder in there?", "ladder", "store cupboard 1"),
])
def test_a_look_whose_thing_is_said_elsewhere_in_the_errand_looks_for_it(text: str, thing: str, room: str) -> None:
    r = translate(text, BUILDING)
    assert r.program is not None, r.questions
    assert (Call(name="LookFor", args=(thing,)), f"{thing}/{room}") in calls(r.program)
    assert _places_gone(r.program) == [room, "home"]


def test_a_question_with_a_thing_not_to_do_asks_only_the_question() -> None:
    r = translate("It's Hannah's birthday tomorrow, shh! Ask Lena and Ben whether they'll chip in for a card, but "
                  "don't go near office 12.", BUILDING)
    assert r.program is not None, r.questions
    assert {str(c.args[1]) for c, _ in calls(r.program) if c.name == "Ask"} == {"Will you chip in for a card?"}
    assert any("office 12" in a for a in r.assumptions)
