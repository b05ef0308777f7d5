"""`igl chat` through `--script`, as tests and corpora talk to it."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

IGL = str(Path(sys.executable).with_name("igl"))


def chat(tmp_path: Path, *turns: str, extra: tuple[str, ...] = ()) -> dict[str, object]:
    script = tmp_path / "script.txt"
    script.write_text("\n".join(turns) + "\n", encoding="utf-8")
    env = {**os.environ, "IGL_HOME": str(tmp_path / "home")}
    done = subprocess.run([IGL, "chat", "--script", str(script), "--json", *extra], capture_output=True, text=True,
                          env=env, cwd=tmp_path, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    data: dict[str, object] = json.loads(done.stdout)
    return data


def replies(data: dict[str, object]) -> list[str]:
    return [t["reply"] for t in data["transcript"]]  # type: ignore[index, union-attr]


def test_the_issues_first_session(tmp_path: Path) -> None:
    data = chat(tmp_path, "go forward until you see the crate", "then take a picture", "that's all")
    assert data["program"] == ('P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),\n'
                               'V(2, do Photo() then 3)\n::V(3, end)\n::nil)\n')
    assert replies(data)[0].endswith("What should I do next?")


def test_the_issues_second_session_asks_how_far(tmp_path: Path) -> None:
    data = chat(tmp_path, "move forward", "two meters", "then turn left", "done")
    assert replies(data)[0].endswith("How far should I move forward, or until what?")
    assert data["program"] == ("P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),\nV(2, do Move(0, 0, 1.5708, 0.5, 0.5) "
                               "then 3)\n::V(3, end)\n::nil)\n")


def test_an_if_without_otherwise_is_asked_about(tmp_path: Path) -> None:
    data = chat(tmp_path, "if you see the shovel take a picture", "say sorry", "that's all")
    assert "What should I do if I don't see the shovel?" in replies(data)[0]
    program = str(data["program"])
    assert 'if Visible("shovel") then 2 else' in program and 'Say("sorry")' in program
    nothing = chat(tmp_path, "if you see the shovel take a picture", "nothing", "that's all")
    assert "I'll just go on" in replies(nothing)[1]


def test_an_unknown_landmark_is_asked_about_and_the_answer_names_it(tmp_path: Path) -> None:
    data = chat(tmp_path, "go to the sofa", "the kitchen", "done")
    assert replies(data)[0].startswith("Added step 1: go to the sofa — which place is that?")
    assert "I don't know a sofa here. I know: barista" in replies(data)[0]
    assert replies(data)[1].startswith("Step 1 is now: go to the kitchen.")
    assert data["program"] == 'P(V(1, do Navigate("kitchen") then 2),\nV(2, end)\n::nil)\n'


def test_corrections(tmp_path: Path) -> None:
    data = chat(tmp_path, "turn right", "no, I meant left", "move forward three feet", "actually make it ten feet",
                "take a picture", "undo", "undo", "move forward one meter", "delete step 1", "that's all")
    # two undos take back the photo and the ten feet; deleting step 1 removes the turn
    assert data["program"] == ('P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),\nV(2, do Move(1, 0, 0, 0.5, 0.5) '
                               'then 3)\n::V(3, end)\n::nil)\n')
    assert replies(data)[1].startswith("Changed step 1: turn 90° right → turn 90° left.")
    assert replies(data)[3].startswith("Changed step 2: move forward 0.91 m → move forward 3.05 m.")  # ten feet
    assert replies(data)[5].startswith("Undone: took out step 3 (take a photo).")
    assert replies(data)[8].startswith("Deleted step 1 (turn 90° left).")
    again = chat(tmp_path, "turn left", "start over", "wait five seconds", "done")
    assert again["program"] == 'P(V(1, do Wait(5) then 2),\nV(2, end)\n::nil)\n'


def test_reading_back_and_showing_the_program(tmp_path: Path) -> None:
    data = chat(tmp_path, "if you see the crate take a picture otherwise turn left", "that's all", "what's the plan",
                "show me the program")
    plan = replies(data)[2]
    assert plan.splitlines() == ["1. If I see the crate:", "   2. Take a photo.", "   Otherwise:",
                                 "   3. Turn 90° left."]
    assert replies(data)[3].startswith('P(V(1, if Visible("crate") then 2 else 3),\nV(2, do Photo() then 4)\n'
                                       '::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)')  # step 3 is V(3, …)


def test_named_tasks_are_saved_reused_and_survive_restarts(tmp_path: Path) -> None:
    first = chat(tmp_path, "go to the hallway and take a picture", "that's all", "call this task check the hallway")
    assert replies(first)[2].startswith("Saved 'check the hallway' (2 steps, ")
    assert "and started a new task." in replies(first)[2]
    assert (tmp_path / "home" / "tasks" / "check_the_hallway.ig").exists()
    second = chat(tmp_path, "what can you do", "go to the kitchen", "check the hallway", "done")
    assert "Tasks you taught me: check the hallway." in replies(second)[0]
    assert second["program"] == ('P(V(1, do Navigate("kitchen") then 2),\nV(2, do Navigate("hallway") then 3)\n'
                                 '::V(3, do Photo() then 4)\n::V(4, end)\n::nil)\n')
    assert "check the hallway" in second["tasks"]  # type: ignore[operator]


def test_running_reports_progress_and_the_recording(tmp_path: Path) -> None:
    data = chat(tmp_path, "say hello", "that's all", "go")
    [run] = data["runs"]  # type: ignore[misc]
    assert run["status"] == "terminated" and run["said"] == ["hello"]  # type: ignore[index]
    assert Path(run["recording"]).exists()  # type: ignore[index]


@pytest.mark.parametrize("bad", ["", "   ", "asdf qwer zxcv", "🙂 🤖", "\x01\x02\x1b[31m", "x" * 10_000,
                                 'P(V(1, do Say("hi") then 2), V(2, end)::nil)'])
def test_bad_input_gets_a_helpful_reply_and_the_session_goes_on(tmp_path: Path, bad: str) -> None:
    data = chat(tmp_path, bad, "turn left", "done")
    assert data["program"] == 'P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),\nV(2, end)\n::nil)\n'


def test_a_killed_session_resumes_intact(tmp_path: Path) -> None:
    env = {**os.environ, "IGL_HOME": str(tmp_path / "home")}
    child = subprocess.Popen([IGL, "chat", "--script", "-"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path)
    assert child.stdin is not None
    for turn in ("move forward", "two meters", "then turn left"):
        child.stdin.write(turn + "\n")
        child.stdin.flush()
    journal_dir = tmp_path / "home" / "sessions"
    deadline = time.monotonic() + 300
    while True:  # until the three turns are answered: the kill comes after them, however slow the machine
        journals = list(journal_dir.glob("*.jsonl")) if journal_dir.exists() else []
        if journals and journals[0].read_text().count('"reply"') >= 3:
            break
        assert time.monotonic() < deadline and child.poll() is None, "the chat never answered three turns"
        time.sleep(0.05)
    child.send_signal(signal.SIGKILL)
    child.wait(timeout=30)
    script = tmp_path / "more.txt"
    script.write_text("undo\nthen turn right\ndone\n")
    done = subprocess.run([IGL, "chat", "--resume", "--script", str(script), "--json"], capture_output=True,
                          text=True, env=env, cwd=tmp_path, timeout=300, check=False)
    data = json.loads(done.stdout)
    # the undo stack survived: undo removed "turn left", the rest is as it was
    assert data["program"] == ("P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),\nV(2, do Move(0, 0, -1.5708, 0.5, 0.5) "
                               "then 3)\n::V(3, end)\n::nil)\n")
    listing = subprocess.run([IGL, "sessions"], capture_output=True, text=True, env=env, check=False)
    assert "'move forward'" in listing.stdout and "6 turns" in listing.stdout  # 3, killed, then 3 more


def test_editing_steps_by_number_and_by_what_they_do(tmp_path: Path) -> None:
    data = chat(tmp_path, "turn left", "take a picture", "turn left", "delete the left turn", "the second one",
                "change step 1 to turn right", "insert wait two seconds after step 1", "go east three feet",
                "delete step 4", "that's all")
    said = replies(data)
    assert said[3] == "Do you mean step 1 (turn 90° left) or step 3 (turn 90° left)?"
    assert said[4].startswith("Deleted step 3 (turn 90° left).")
    assert said[7].startswith("Added steps 4-5: face east; move forward 0.91 m.")
    assert said[8].startswith("Deleted step 4 (face east).")  # one step of the two "go east three feet" made
    assert data["program"] == ("P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),\nV(2, do Wait(2) then 3)\n"
                               "::V(3, do Photo() then 4)\n::V(4, do Move(0.9144, 0, 0, 0.5, 0.5) then 5)\n"
                               "::V(5, end)\n::nil)\n")


def test_stopping_a_run_and_replacing_the_step_goes_on_from_there(tmp_path: Path) -> None:
    data = chat(tmp_path, "spin until you see the blue cone", "then take a picture", "that's all",
                "@3 stop, turn right instead", "go", "show me the program")
    [run] = data["runs"]  # type: ignore[misc]
    assert run["summary"] == "interrupted at step 1: the teacher said stop; then terminated at the end"  # type: ignore[index]
    assert len(run["photos"]) == 1 and len(run["recordings"]) == 2  # type: ignore[index, arg-type]
    # it had turned left for 3 s, then turned right 90° from where it stopped, not from the start
    assert -1.5708 < run["pose"]["heading"] < 0  # type: ignore[index]
    # the task itself changed: step 1 is the right turn now
    assert data["program"] == ("P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),\nV(2, do Photo() then 3)\n"
                               "::V(3, end)\n::nil)\n")


def test_words_during_a_run_feed_told_and_questions_are_asked(tmp_path: Path) -> None:
    data = chat(tmp_path, "turn left until I say stop", "if the door is open say it is open", "say closed",
                "that's all", "@2 stop", "go", "yes")
    [run] = data["runs"]  # type: ignore[misc]
    assert run["status"] == "terminated" and run["said"] == ["it is open"]  # type: ignore[index]
    assert 2.0 <= run["sim_time_s"] <= 4.0  # type: ignore[index, operator]


def test_the_graph_is_shown_as_it_is_taught(tmp_path: Path) -> None:
    from rerun.chunk import RrdReader

    chat(tmp_path, "turn left", "then take a picture", "that's all")
    [view] = (tmp_path / "home" / "sessions").glob("*.rrd")
    reader = RrdReader(view)
    counts = []
    for chunk in reader.stream(store=reader.recordings()[0]):
        if chunk.entity_path == "/task" and "turn" in chunk.timeline_names:
            batch = chunk.to_record_batch()
            counts += [len(ids) for ids in batch.column("GraphNodes:node_ids").to_pylist()]
    assert counts == [1, 2, 3, 3]  # "no steps yet"; turn + end; + photo; the same three when it is done


def test_every_kind_of_hole_is_asked_and_filled(tmp_path: Path) -> None:
    data = chat(tmp_path, "turn", "left", "dance", "take a picture", "wait", "five seconds", "say", "hello there",
                "face", "north", "go back to step 9", "1", "that's all")
    said = replies(data)
    assert said[0].endswith("Which way should I turn, left or right?")
    assert "I can't dance. I can move, turn" in said[2]
    assert said[4].endswith("How long should I wait?")
    assert said[6].endswith("What should I say?")
    assert said[8].endswith("Which way should I face: north, south, east or west?")
    assert "There is no step 9" in said[10]
    assert data["program"] == ("P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),\nV(2, do Photo() then 3)\n"
                               '::V(3, do Wait(5) then 4)\n::V(4, do Say("hello there") then 5)\n'
                               "::V(5, do Face(1.5708) then 6)\n::V(6, goto 1)\n::nil)\n")


def test_step_numbers_follow_the_read_back_even_with_branches(tmp_path: Path) -> None:
    data = chat(tmp_path, "if you see the crate take a picture otherwise turn left", "then say hi",
                "what's the plan", "delete step 4", "change step 3 to turn right", "that's all")
    plan = replies(data)[2].splitlines()
    # reading order: the if, its branch, its otherwise, then what follows both
    assert plan[3] == "   3. Turn 90° left." and plan[4] == '4. Say "hi".'
    assert replies(data)[3].startswith('Deleted step 4 (say "hi").')
    assert replies(data)[4].startswith("Changed step 3: turn 90° left → turn 90° right.")
    # and the program's ids are those numbers: step 3, the right turn, is V(3, …); the end comes last
    assert data["program"] == ('P(V(1, if Visible("crate") then 2 else 3),\nV(2, do Photo() then 4)\n'
                               "::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)\n::V(4, end)\n::nil)\n")


@pytest.mark.parametrize(("question", "answer", "said"), [
    ("move forward", "1,000,000,000,000,000,000,000 meters", "more than 1000 m"),
    ("wait", "0.00001 seconds", "less than the least I can"),
    ("wait", "1e-320 seconds", "less than the least I can"),
    ("turn left until you see the red cone then move forward", "1e-30 meters", "less than the least I can"),
])
def test_an_answer_the_robot_cannot_use_is_said_back_as_said_and_changes_nothing(
        tmp_path: Path, question: str, answer: str, said: str) -> None:
    data = chat(tmp_path, question, answer, "2 meters" if "move" in question else "3 seconds")
    _, second, third = replies(data)[:3]
    assert said in second and "is now" not in second  # never "Step 1 is now: wait 0 s"
    assert "is now" in third
    program = str(data["program"])
    assert "Wait(1)" not in program and "Wait(0)" not in program and "Move(0, 0, 0," not in program


@pytest.mark.parametrize("second", [
    "turn left and then take a picture and then say hello and then go to the kitchen",
    "turn right, then say hi, and after that go to the kitchen",
])
def test_steps_said_one_after_another_are_added_never_read_as_an_edit(tmp_path: Path, second: str) -> None:
    said = replies(chat(tmp_path, "go to the lab", second, extra=("--world", "office")))
    assert said[1].startswith("Added steps 2-"), said[1]
    assert "Changed" not in said[1] and "Replaced" not in said[1]


@pytest.mark.parametrize("leave", ["bye", "ok thanks, bye", "quit", "goodbye robot", "see you later"])
def test_bye_ends_the_session_and_keeps_it(tmp_path: Path, leave: str) -> None:
    data = chat(tmp_path, "go forward 1 meter", leave, "say hi")
    said = replies(data)
    assert said[-1].startswith("Bye!") and len(said) == 2  # nothing after "bye" is taught
    assert 'Say("hi")' not in str(data["program"])
    journals = list((tmp_path / "home" / "sessions").glob("*.jsonl"))
    assert journals and "go forward 1 meter" in journals[0].read_text(encoding="utf-8")


def test_undo_takes_back_the_last_changes_up_to_its_depth_and_says_when_no_more(monkeypatch: pytest.MonkeyPatch,
                                                                                tmp_path: Path) -> None:
    # each change keeps the task as it was: all of 10,000 turns took 5.7 GB (issue 19 item 17)
    from dialogue import session as session_module
    from dialogue import teaching
    from dialogue.session import Session
    from sim.world import load_world

    monkeypatch.setattr(teaching, "UNDO_DEPTH", 5)
    monkeypatch.setattr(session_module, "UNDO_DEPTH", 5)
    s = Session(load_world("office"), tmp_path / "tasks")
    for _ in range(8):
        s.turn("turn left")
    assert len(s.history) == 5
    said = [s.turn("undo").text for _ in range(6)]
    assert all(x.startswith("Undone") for x in said[:5])
    assert "I keep the last 5 changes" in said[5]
    assert s.task.size == 3  # the three changes older than the depth stay


# -- issue 20's classes, turn by turn ----------------------------------------------------------------------
def _session(tmp_path: Path) -> object:
    from dialogue.session import Session
    from sim.world import load_world

    return Session(load_world("office"), tmp_path / "tasks")


def _plan(s: object) -> list[str]:
    from dialogue.changes import Plan

    return [step.words for step in Plan.of(s.task).steps]  # type: ignore[attr-defined]


def test_then_a_place_after_a_go_to_is_the_next_place_to_go(tmp_path: Path) -> None:
    s = _session(tmp_path)
    s.turn("go to the lab")  # type: ignore[attr-defined]
    assert s.turn("then the kitchen").text.startswith("Added step 2: go to the kitchen")  # type: ignore[attr-defined]
    assert s.turn("and the blue cone").text.startswith("Added step 3: go to the blue cone")  # type: ignore[attr-defined]
    assert _plan(s) == ["go to the lab", "go to the kitchen", "go to the blue cone"]
    said = s.turn("then the moon").text  # type: ignore[attr-defined]
    assert not said.startswith("Added step 4: go to")  # not a place here: read as said, never guessed
    s2 = _session(tmp_path / "b")
    s2.turn("say hello")  # type: ignore[attr-defined]
    s2.turn("then the kitchen")  # type: ignore[attr-defined]
    assert "go to the kitchen" not in _plan(s2)  # after a Say, "then the kitchen" says no verb: not guessed


def test_the_blue_one_answers_which_cone(tmp_path: Path) -> None:
    s = _session(tmp_path)
    s.turn("go to the cone")  # type: ignore[attr-defined]
    assert s.turn("the blue one").text.startswith("Step 1 is now: go to the blue cone")  # type: ignore[attr-defined]
    s = _session(tmp_path / "b")
    s.turn("go to the cone")  # type: ignore[attr-defined]
    assert s.turn("the green one").text.startswith("I don't know that one either")  # type: ignore[attr-defined]


def test_a_new_instruction_with_a_short_slip_while_a_value_is_asked_is_a_new_step(tmp_path: Path) -> None:
    s = _session(tmp_path)
    s.turn("wait")  # type: ignore[attr-defined]
    assert s.turn("tke a photo").text.startswith("Added step 2: take a photo")  # type: ignore[attr-defined]
    assert s.turn("five secs").text.startswith("Step 1 is now: wait 5 s")  # type: ignore[attr-defined]


def test_a_jump_back_to_a_step_that_is_not_there_yet_is_asked_about_never_a_jump_to_itself(tmp_path: Path) -> None:
    s = _session(tmp_path)
    s.turn("say hello")  # type: ignore[attr-defined]
    said = s.turn("then go back to step 2").text  # type: ignore[attr-defined]
    assert "There is no step 2: before this step the task had 1 step." in said
    assert s.turn("step 1").text.startswith("Step 2 is now: go back to step 1")  # type: ignore[attr-defined]
    s = _session(tmp_path / "b")
    for t in ("say hello", "wait two seconds", "take a photo"):
        s.turn(t)  # type: ignore[attr-defined]
    assert s.turn("then jump back to step 2").text.startswith("Added step 4: go back to step 2")  # type: ignore[attr-defined]


def test_an_until_said_first_ends_what_comes_after_it(tmp_path: Path) -> None:
    from graphbuilder.translate import translate
    from interpreter.ast import Call, DoUntil
    from sim.world import load_world

    office = load_world("office")
    for text in ("until you reach the charging dock, go forward",
                 "Until you're at the charging dock, go forward a foot"):
        r = translate(text, office)
        assert r.program is not None and not r.assumptions, (text, r.questions, r.assumptions)
        first = r.program.vertices[0].content
        assert isinstance(first, DoUntil) and first.until == Call(name="Stop", args=(0.5, "charging dock"))


def test_words_the_reader_left_out_are_said_in_the_reply(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import graphbuilder.translate as translate_module
    from dialogue import session as session_module

    real = translate_module.read_turn

    def leaving_out(*args: object, **kwargs: object) -> object:
        translation, cats = real(*args, **kwargs)  # type: ignore[arg-type]
        note = "I didn't understand “flurb”, so I left it out."
        return translation.model_copy(update={"assumptions": (*translation.assumptions, note)}), cats

    monkeypatch.setattr(session_module, "read_turn", leaving_out)
    s = _session(tmp_path)
    said = s.turn("go forward one metre").text  # type: ignore[attr-defined]
    assert said.startswith("Added step 1: move forward 1 m")
    assert "I didn't understand “flurb”, so I left it out." in said and said.endswith("What should I do next?")


@pytest.mark.parametrize("said", ["sorry, no, the other one", "the other one please", "no wait, the other one"])
def test_the_other_one_is_the_other_landmark_of_that_kind(tmp_path: Path, said: str) -> None:
    s = _session(tmp_path)
    s.turn("head over to the red cone")  # type: ignore[attr-defined]
    reply = s.turn(said).text  # type: ignore[attr-defined]
    assert reply.startswith("Changed step 1: go to the red cone → go to the blue cone"), reply
    assert _plan(s) == ["go to the blue cone"]


def test_the_other_one_with_no_landmark_of_two_is_not_guessed(tmp_path: Path) -> None:
    s = _session(tmp_path)
    s.turn("go to the kitchen")  # type: ignore[attr-defined]
    reply = s.turn("the other one").text  # type: ignore[attr-defined]
    assert reply.startswith("Which one do you mean instead of the kitchen?")  # a question, never a fresh start
    assert _plan(s) == ["go to the kitchen"]  # one kitchen: nothing to swap it for


def test_say_that_again_please_and_swop_are_read_as_meant(tmp_path: Path) -> None:
    s = _session(tmp_path)
    for turn in ("say good morning", "turn left", "now say that again, please"):
        s.turn(turn)  # type: ignore[attr-defined]
    assert _plan(s) == ['say "good morning"', "turn 90° left", 'say "good morning"']
    reply = s.turn("could you swop steps 1 and 2").text  # type: ignore[attr-defined]
    assert "Added" not in reply and _plan(s)[:2] == ["turn 90° left", 'say "good morning"']


@pytest.mark.parametrize("said", ["erm, what rooms have you got?", "which places do you know about?",
                                  "so what landmarks are there"])
def test_a_plain_question_about_places_lists_them(tmp_path: Path, said: str) -> None:
    s = _session(tmp_path)
    reply = s.turn(said).text  # type: ignore[attr-defined]
    assert reply.startswith("Places I know here: ") and "kitchen" in reply and s.task.empty  # type: ignore[attr-defined]


@pytest.mark.parametrize("said", ["and then turn right 45 degrees", "turn left 90 degrees", "then wait 5 seconds"])
def test_a_new_step_with_an_amount_of_another_kind_is_no_answer_to_how_far(tmp_path: Path, said: str) -> None:
    s = _session(tmp_path)
    s.turn("drive forward")  # type: ignore[attr-defined]
    reply = s.turn(said).text  # type: ignore[attr-defined]
    assert reply.startswith("Added step 2"), reply
    assert _plan(s)[0] == "move forward — how far?"  # the question stays open, the step asked about kept
    assert s.turn("six feet").text.startswith("Step 1 is now: move forward 1.83 m")  # type: ignore[attr-defined]


def test_oh_and_then_a_new_step_is_no_words_to_say(tmp_path: Path) -> None:
    s = _session(tmp_path)
    s.turn("say something")  # type: ignore[attr-defined]
    assert s.turn("oh and then head to the kitchen").text.startswith("Added step 2: go to the kitchen")  # type: ignore[attr-defined]
    assert _plan(s) == ["say something — what should I say?", "go to the kitchen"]


@pytest.mark.parametrize(("turns", "said", "plan"), [
    (["face north", "go forward 2 metres"], "actually face south, not north", ["face south", "move forward 2 m"]),
    (["turn left", "take a picture"], "right, not left", ["turn 90° right", "take a photo"]),
])
def test_a_way_said_wrong_is_changed_in_the_step_that_says_it(tmp_path: Path, turns: list[str], said: str,
                                                             plan: list[str]) -> None:
    s = _session(tmp_path)
    for turn in turns:
        s.turn(turn)  # type: ignore[attr-defined]
    assert s.turn(said).text.startswith("Changed step 1")  # type: ignore[attr-defined]
    assert _plan(s) == plan


@pytest.mark.parametrize("said", ["sorry, I meant the blue cone, not the red one", "not the red cone, the blue one"])
def test_the_other_coloured_one_said_as_one_is_swapped(tmp_path: Path, said: str) -> None:
    s = _session(tmp_path)
    s.turn("if you see the red cone take a photo, otherwise turn around")  # type: ignore[attr-defined]
    assert s.turn(said).text.startswith("Changed step 1: if I see the red cone → if I see the blue cone")  # type: ignore[attr-defined]
