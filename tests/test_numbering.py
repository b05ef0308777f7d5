"""One numbering: a taught task's vertex ids are its read-back's step numbers, wherever a number is shown.

The plan ("5. Say "nobody is around"."), the program shown and saved (`V(5, …)`), the run's progress
("step 5: I said: …") and report, and the recording's graph (node 5, "5: Say …") name one step by one
number.  Before, the program was renumbered depth-first (a then-branch ran on through the steps after
the if before the otherwise was numbered), so a 13-step plan ran "step 14: say nobody's around".
"""

from __future__ import annotations

import io
import re
from pathlib import Path

from hypothesis import given, settings
from rerun.chunk import RrdReader
from rich.console import Console
from test_edit_properties import built, operations

from dialogue import wording
from dialogue.chat_command import converse
from dialogue.session import Session
from dialogue.task import Task
from interpreter.ast import Do, DoUntil, End, If, Program
from interpreter.describe import condition_label, content_label, vertex_label
from interpreter.edit import Fragment, Graph
from interpreter.outline import outline
from interpreter.printer import print_program, renumber
from interpreter.statics import valid
from interpreter.syntax import parse
from sim.world import load_world

# inserts (before step 2, after the hello), a delete (step 1), an if with an otherwise, a loop (its body
# on the else edge, which depth-first numbering put after the steps following it), an if put to the
# teacher during the run; a run that takes the otherwise, goes round the loop and ends
TURNS = [
    "turn left",
    "if you see the barista say hello, otherwise say nobody is around",
    "turn around",
    "while you don't see the red cone, turn left 30 degrees",
    "if the coffee machine is on take a picture",
    "say it's off",
    "before step 2, wait 1 second",
    "delete step 1",
    "after the hello, say how are you",
    "what's the plan",
    "show me the program",
    "that's it",
    "go",
    "yes",  # the answer to "is the coffee machine on?" during the run
    "save this as numbering check",
]


def _graph_labels(rrd: Path) -> dict[str, str]:
    """The recording's graph as a viewer shows it first: node id → label, for every node logged."""
    reader = RrdReader(rrd)
    ids: list[str] = []
    labels: list[str] = []
    for chunk in reader.stream(store=reader.recordings()[0]):
        if chunk.entity_path != "/graph":
            continue
        batch = chunk.to_record_batch()
        columns = {n: batch.column(n).to_pylist() for n in batch.schema.names}
        if "GraphNodes:node_ids" in columns and columns["GraphNodes:node_ids"][-1]:
            ids = columns["GraphNodes:node_ids"][-1]
        if not labels and "GraphNodes:labels" in columns:
            labels = next((row for row in columns["GraphNodes:labels"] if row), [])
    return dict(zip(ids, labels, strict=False))


def _says(plan_line: str, content: object) -> bool:
    """Whether a read-back line is the step `content` (an action in the robot's words, or an if)."""
    if isinstance(content, Do | DoUntil):
        words = wording.content(content)
        return plan_line == words[:1].upper() + words[1:] + "."
    if isinstance(content, If):
        return plan_line.startswith(("If ", "As long as ")) and plan_line.endswith(":")
    return False


def test_the_plan_the_run_the_report_the_saved_file_and_the_recording_number_the_steps_alike(tmp_path: Path) -> None:
    out = io.StringIO()
    talk = converse(load_world("office"), tmp_path / "home" / "tasks", iter(TURNS), Console(file=out, width=200),
                    show=False)
    said = [t["reply"] for t in talk.transcript]
    assert said[13] == "(the answer to my question during the run)"
    assert said[6].startswith("Inserted before step 2: wait 1 s.") and said[7].startswith("Deleted step 1")

    plan = {int(n): line for n, line in re.findall(r"^\s*(\d+)\. (.*)$", said[9], flags=re.MULTILINE)}
    shown = said[10]
    program = parse(shown)
    ids = [v.id for v in program.vertices]
    contents = {v.id: v.content for v in program.vertices}

    # the program's ids are the plan's numbers, and the end (no step) follows the last step
    assert sorted(plan) == list(range(1, 12))
    assert sorted(ids) == list(range(1, 13)) and isinstance(contents[12], End)
    for n, line in plan.items():
        assert _says(line, contents[n]), (n, line, contents[n])
    assert plan[5] == 'Say "nobody is around".' and 'V(5, do Say("nobody is around") then 6)' in shown
    loop, body = contents[7], contents[8]
    assert plan[7].startswith("As long as") and isinstance(loop, If) and (loop.then, loop.orelse) == (9, 8)
    assert isinstance(body, Do) and body.then == 7  # the loop's body is step 8, and goes back to step 7
    # what the replies said about steps is the program's numbering too
    assert said[8].startswith('Inserted after step 3: say "how are you".') and plan[4] == 'Say "how are you".'
    assert 'at step 9 I can\'t tell by myself, so I will ask you "is the coffee machine on?"' in said[11]
    assert isinstance(contents[9], If) and contents[9].condition.name == "Asked"

    # the run's progress lines name the step each line is about
    progress = re.findall(r"^\s*step (\d+): (.*)$", out.getvalue(), flags=re.MULTILINE)
    assert progress, out.getvalue()
    seen = set()
    for number, text in progress:
        n = int(number)
        seen.add(n)
        assert n in plan, (n, text)  # never a number the plan does not have
        content = contents[n]
        if text.startswith("I said: "):
            assert isinstance(content, Do) and content.action.args == (text.removeprefix("I said: "),)
        elif isinstance(content, If | DoUntil):
            condition = content.condition if isinstance(content, If) else content.until
            assert text in (f"{condition_label(condition)}: yes", content_label(content).lower()), (n, text)
        else:
            assert text == content_label(content).lower(), (n, text)
    assert {1, 5, 6, 7, 8, 9, 10} <= seen and not {3, 4, 11} & seen  # the otherwise, the loop, the asked if

    # the report says where it ended in the plan's words, never "vertex"
    [run] = talk.runs
    assert run["status"] == "terminated" and run["vertex"] == 12
    assert run["summary"] == "terminated at the end"
    assert "vertex" not in run["text"] and "vertex" not in " ".join(said)

    # the saved task is the program shown, ids and all
    saved = (tmp_path / "home" / "tasks" / "numbering_check.ig").read_text(encoding="utf-8")
    assert print_program(parse(saved)) == shown
    assert run["program"] == shown  # and the program that ran

    # the recording's graph: node n is step n, labelled with n
    labels = _graph_labels(Path(str(run["recording"])))
    for v in program.vertices:
        label = vertex_label(v)
        assert " ".join(labels[str(v.id)].split()) == " ".join(label.split())  # whole, wrapped onto lines
        assert labels[str(v.id)].startswith(f"{v.id}: ")
    assert "nobody is around" in labels["5"] and "nobody is around" in plan[5]


def test_a_run_change_journalled_with_depth_first_ids_finds_its_step(tmp_path: Path) -> None:
    session = Session(load_world("office"), tmp_path / "tasks")
    for turn in ("if you see the crate take a picture otherwise turn left", "say done", "that's all"):
        session.turn(turn)
    assert session.final_program_text() == (
        'P(V(1, if Visible("crate") then 2 else 3),\nV(2, do Photo() then 4)\n'
        "::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)\n::V(4, do Say(\"done\") then 5)\n::V(5, end)\n::nil)\n")
    # depth-first, as journals were written before: 1 if, 2 photo, 3 say, 4 end, 5 turn
    assert [session.from_depth_first(k) for k in (1, 2, 3, 4, 5)] == [1, 2, 4, 5, 3]
    assert session.place_of(4) == "step 4" and session.place_of(5) == "the end"


def _task(graph: Graph, end: int) -> Task:
    return Task(graph=graph, end=end)


@settings(max_examples=300, deadline=None)
@given(operations)
def test_the_program_a_task_runs_and_saves_has_the_read_backs_numbers_as_ids(
        ops: list[tuple[str, Fragment, int]]) -> None:
    graph, end = built(ops)
    task = _task(graph, end)
    if task.empty:
        return
    program, mapping = task.canonical()
    numbers = task.outline().numbers
    assert {v: mapping[v] for v in numbers} == numbers  # every step's id is its number in the read-back
    ids = sorted(v.id for v in program.vertices)
    assert ids == list(range(1, len(ids) + 1)) and program.start.id == 1
    for v in program.vertices:  # what is no step is the task's end, after the last step
        assert v.id <= task.size or (isinstance(v.content, End) and mapping[end] == v.id)
    assert valid(program) == []
    assert print_program(renumber(program)) == print_program(renumber(task.program()))  # the same graph
    again: Program = parse(print_program(program))
    assert again == program  # the saved text reads back with the same ids
    # the program read back as a graph (a saved task opened again) numbers its steps by their ids
    reread = outline(Graph.of(again), mapping.get(end))
    assert reread.numbers == {k: k for k in reread.numbers}


def test_igl_translate_numbers_its_program_as_the_chat_numbers_the_same_words(tmp_path: Path) -> None:
    # `igl translate` numbered depth-first (an else branch's turn was step 5, the steps after the if 3 and 4)
    import json
    import subprocess
    import sys

    from sim.world import load_world

    words = "if you see the barista say hi, otherwise turn left, then go to the lab"
    session = Session(load_world("office"), tmp_path / "tasks")
    session.turn(words)
    chat = session.task.canonical()[0]
    done = subprocess.run([sys.executable, "-m", "dialogue.cli", "translate", "--world", "office", "--json", words],
                          capture_output=True, text=True, check=True, timeout=120)
    printed = json.loads(done.stdout)["program"]
    from interpreter.syntax import parse

    assert parse(printed) == chat
    assert [v.id for v in chat.vertices] == [1, 2, 3, 4, 5]
