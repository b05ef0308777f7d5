"""The held-out errands' judge (benchmarks/errand_reading.py): what counts as the same errand."""

from __future__ import annotations

from benchmarks.errand_reading import same_errand
from interpreter.syntax import parse
from sim.world import load_world

BUILDING = load_world("building")
GOLD = '''P(V(1, do Navigate("Priya's office") then 2),
V(2, do Ask("Priya", "Can you make the 3 o'clock?", ["yes", "no"]) -> "meeting/Priya" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("meeting/Priya", "yes") then 5 else 6)
::V(5, do Say("Priya said {meeting/Priya}") then 7)
::V(6, do Say("Priya can't make it") then 7)
::V(7, end)
::nil)'''


def test_the_same_program_is_the_same_errand() -> None:
    assert same_errand(parse(GOLD), parse(GOLD), BUILDING) is None


def test_other_names_for_the_same_places_keys_and_words_are_the_same_errand() -> None:
    other = (GOLD.replace('"Priya\'s office"', '"office 1"').replace('"home"', '"where you started"')
             .replace("meeting/Priya", "answer").replace("Can you make the 3 o'clock?",
                                                         "Are you able to make the 3 o'clock meeting?"))
    assert same_errand(parse(GOLD), parse(other), BUILDING) is None


def test_another_person_place_choice_or_shape_is_not() -> None:
    for change in (GOLD.replace('"Priya", "Can', '"Aisha", "Can'),
                   GOLD.replace('Navigate("home")', 'Navigate("kitchen")'),
                   GOLD.replace('["yes", "no"]', '["yes", "no", "maybe"]'),
                   GOLD.replace('Is("meeting/Priya", "yes")', 'Is("meeting/Priya", "no")'),
                   GOLD.replace('do Say("Priya said {meeting/Priya}")', 'do Say("the weather is fine")'),
                   GOLD.replace("V(4, if", "V(4, if").replace("then 5 else 6", "then 6 else 5")):
        assert same_errand(parse(GOLD), parse(change), BUILDING) is not None, change


def test_a_persons_judgment_of_the_words_decides_over_the_rule() -> None:
    from benchmarks.errand_reading import Words

    said = GOLD.replace("Priya can't make it", "The 3 o'clock is a no for Priya")  # too few words shared
    assert same_errand(parse(GOLD), parse(said), BUILDING) is not None  # the rule alone rejects it
    judged = {("errand", "Priya can't make it", "The 3 o'clock is a no for Priya"): True}
    words = Words("errand", judged)
    assert same_errand(parse(GOLD), parse(said), BUILDING, words) is None and words.used
    close = GOLD.replace("Priya said {meeting/Priya}", "Priya said {meeting/Priya} today")  # the rule accepts it
    assert same_errand(parse(GOLD), parse(close), BUILDING) is None
    against = {("errand", "Priya said {meeting/Priya}", "Priya said {meeting/Priya} today"): False}
    assert same_errand(parse(GOLD), parse(close), BUILDING, Words("errand", against)) is not None
    assert same_errand(parse(GOLD), parse(said), BUILDING, Words("another errand", judged)) is not None


def test_collecting_for_adjudication_gathers_every_differing_pair_with_the_rules_verdict() -> None:
    from benchmarks.errand_reading import Words

    both = GOLD.replace("Priya can't make it", "The 3 o'clock is a no for Priya").replace(
        "Priya said {meeting/Priya}", "Priya said {meeting/Priya} today")
    words = Words("errand", collect=True)
    assert same_errand(parse(GOLD), parse(both), BUILDING, words) is None
    assert sorted(words.pairs) == sorted([("Priya said {meeting/Priya}", "Priya said {meeting/Priya} today", True),
                                          ("Priya can't make it", "The 3 o'clock is a no for Priya", False)])
    other_place = both.replace('Navigate("home")', 'Navigate("kitchen")')
    assert same_errand(parse(GOLD), parse(other_place), BUILDING, Words("errand", collect=True)) is not None


TOLD = '''P(V(1, do Navigate("office 7") then 2),
V(2, do LookFor("person") -> "person/office 7" then 3)
::V(3, do Navigate("home") then 4)
::V(4, do Say("Someone in Daniel's office: {person/office 7}") then 5)
::V(5, end)
::nil)'''
EITHER_WAY = '''P(V(1, do Navigate("office 7") then 2),
V(2, do LookFor("person") -> "person/office 7" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("person/office 7", "yes") then 5 else 7)
::V(5, do Say("Someone is in Daniel's office") then 6)
::V(6, end)
::V(7, do Say("Nobody is in Daniel's office") then 6)
::nil)'''


def test_a_report_told_either_way_is_the_report_of_its_answer_but_never_the_wrong_way_round() -> None:
    assert same_errand(parse(TOLD), parse(EITHER_WAY), BUILDING) is None
    assert same_errand(parse(EITHER_WAY), parse(TOLD), BUILDING) is None
    someone, nobody = "Someone is in Daniel's office", "Nobody is in Daniel's office"
    swapped = EITHER_WAY.replace(someone, "X").replace(nobody, someone).replace("X", nobody)
    assert same_errand(parse(TOLD), parse(swapped), BUILDING) is not None
    elsewhere = EITHER_WAY.replace('Navigate("home") then 4', 'Navigate("kitchen") then 4')
    assert same_errand(parse(TOLD), parse(elsewhere), BUILDING) is not None
