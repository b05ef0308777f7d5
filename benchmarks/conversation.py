"""The teaching chat (issue 9): turn latency against task length, the act classifier, the held-out dialogues.

* `turns`: a task is taught to 10, 100 and 500 steps, then at each size the same kinds of turn are
  timed many times (a new instruction, an answer to "how far?", a correction of the last step,
  an undo, an edit by reference).  The graph is the state, so none of them should grow with the
  task; an edit by reference reads the task back to number it, so it is linear, and shown apart.
* `acts`: the dialogue-act classifier alone, on the held-out split it never trained on
  (`graphbuilder/dialogue_acts/heldout.yaml`), per act precision and recall.
* `heldout`: the held-out dialogues (`benchmarks/heldout_dialogues`, written apart from the corpus
  and never tuned on) through the chat, pass rate by act.
"""

from __future__ import annotations

import tempfile
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from .report import Table

HELDOUT = Path(__file__).resolve().parent / "heldout_dialogues"
HELDOUT_CLASSES = Path(__file__).resolve().parent / "heldout_dialogue_classes"
"""Issue 20's held-out split: its eight kinds of phrasing, one tag each (see its README)."""
CLASSES = ("pending_question_yields", "repair_keeps_commands", "it_is_the_named_thing", "edits_change_not_add",
           "reuse", "reading", "session", "numbering_and_replies")
SIZES = (10, 100, 500)
TEACHING = ["go forward two meters", "turn left", "take a picture", "say hello there", "wait three seconds",
            "go to the kitchen", "turn right 45 degrees", "face north", "back up two feet",
            "drive forward until you see the crate", "go to the lab and take a photo", "turn around",
            "say all clear", "move left one meter", "wait 5 seconds then turn right"]


@dataclass
class TurnTimes:
    steps: int
    kind: str
    ms: list[float] = field(default_factory=list)

    def p(self, q: float) -> float:
        ordered = sorted(self.ms)
        return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def _session() -> object:
    from dialogue.session import Session
    from sim.world import load_world

    return Session(load_world("office"), Path(tempfile.mkdtemp(prefix="igl-bench-")) / "tasks")


def teach(session: object, steps: int) -> int:
    """Teach until the task has at least `steps` steps; returns the number of turns it took."""
    turns = 0
    while session.task.size < steps:  # type: ignore[attr-defined]
        session.turn(TEACHING[turns % len(TEACHING)])  # type: ignore[attr-defined]
        turns += 1
    return turns


def time_turns(sizes: tuple[int, ...], rounds: int, log: Callable[[str], None]) -> list[TurnTimes]:
    out: list[TurnTimes] = []
    for size in sizes:
        session = _session()
        log(f"conversation: teaching {size} steps")
        teach(session, size)
        times = {k: TurnTimes(size, k) for k in ("new instruction", "answer (how far?)", "correction",
                                                  "undo", "edit by reference")}

        def timed(kind: str, said: str, session: object = session, times: dict[str, TurnTimes] = times) -> None:
            started = time.perf_counter()
            session.turn(said)  # type: ignore[attr-defined]
            times[kind].ms.append((time.perf_counter() - started) * 1000)

        for warm in ("turn left", "undo", "move forward", "two meters", "no, three meters", "undo", "undo", "undo"):
            session.turn(warm)  # type: ignore[attr-defined]  # the first of each kind loads what it needs
        log(f"conversation: {rounds} rounds at {size} steps")
        for i in range(rounds):
            timed("new instruction", TEACHING[i % len(TEACHING)])
            timed("undo", "undo")
            timed("new instruction", "move forward")
            timed("answer (how far?)", "about three meters")
            timed("correction", "no, four meters")
            timed("undo", "undo")
            timed("undo", "undo")
            timed("undo", "undo")
            timed("edit by reference", "insert wait two seconds before step 2")
            timed("undo", "undo")
        assert session.task.size >= size  # type: ignore[attr-defined]
        out += list(times.values())
    return out


def turns_table(times: list[TurnTimes]) -> Table:
    t = Table("Turn latency by task length (`Session.turn`, model loaded), target p99 ≤ 100 ms at 500 steps",
              ["kind of turn", *[f"p50 / p99 ms at {n} steps" for n in SIZES if any(x.steps == n for x in times)],
               "growth 10 → 500 (p50)"], right=set(range(1, 5)))
    kinds = list(dict.fromkeys(x.kind for x in times))
    for kind in kinds:
        row = [x for x in times if x.kind == kind]
        cells = [f"{x.p(0.5):.1f} / {x.p(0.99):.1f}" for x in row]
        growth = f"{row[-1].p(0.5) / row[0].p(0.5):.2f}x" if len(row) > 1 and row[0].p(0.5) else "-"
        t.add(kind, *cells, growth)
    everything = [m for x in times if x.steps == max(x.steps for x in times) and x.kind != "edit by reference"
                  for m in x.ms]
    met = TurnTimes(0, "", everything).p(0.99) <= 100 if everything else False
    t.note = (f"Each size is taught first (untimed), then the same turns are timed in rounds; samples per cell: "
              f"{len(times[0].ms)} or more. p99 of every teaching turn at the largest size: "
              f"{TurnTimes(0, '', everything).p(0.99):.1f} ms ({'met' if met else 'NOT met'}). "
              "An edit by reference reads the task back to number its steps, so it is linear in the task by design.")
    return t


@dataclass
class ActScores:
    table: dict[str, dict[str, float]]
    turns: int


def act_scores(log: Callable[[str], None]) -> ActScores:
    from graphbuilder.act_data import load_turns
    from graphbuilder.acts import classifier
    from graphbuilder.train_acts import score

    log("conversation: the act classifier on the held-out split")
    turns = load_turns("heldout")
    return ActScores(score(classifier(), turns), len(turns))


def acts_table(scores: ActScores) -> Table:
    t = Table(f"Dialogue-act classifier (`textcat`, ensemble) on the held-out split: {scores.turns} turns, "
              f"accuracy {scores.table['all']['accuracy']:.3f}",
              ["act", "precision", "recall", "F1", "turns"], right={1, 2, 3, 4})
    for act, row in scores.table.items():
        if act == "all":
            continue
        t.add(act, f"{row['precision']:.2f}", f"{row['recall']:.2f}", f"{row['f1']:.2f}", f"{int(row['support'])}")
    t.note = ("The held-out split was written by another author than the training split and is never trained or "
              "tuned on. This is the classifier alone; in the chat its scores are one input of the policy "
              "(`dialogue/policy.py`), which also reads the words' shape, the open question and the task.")
    return t


@dataclass
class Heldout:
    results: list[tuple[str, list[str], bool]]
    folder: Path = HELDOUT


def heldout(log: Callable[[str], None], folder: Path = HELDOUT) -> Heldout:
    from dialogue.corpus_runner import run_dialogue

    out = []
    files = sorted(folder.glob("*.yaml"))
    log(f"conversation: {len(files)} held-out dialogues in {folder.name}")
    for path in files:
        r = run_dialogue(path)
        out.append((r.name, r.tags, r.passed))
    return Heldout(out, folder)


def heldout_table(h: Heldout) -> Table:
    passed = sum(ok for _, _, ok in h.results)
    classes = h.folder == HELDOUT_CLASSES
    t = Table(f"Held-out dialogues (`benchmarks/{h.folder.name}`, never tuned on): {passed} of {len(h.results)} "
              f"right ({passed / max(1, len(h.results)):.0%})", ["class" if classes else "act", "dialogues",
                                                                  "right", "share"], right={1, 2, 3})
    total: Counter[str] = Counter()
    right: Counter[str] = Counter()
    for _, tags, ok in h.results:
        for tag in tags:
            if classes and tag not in CLASSES:
                continue
            total[tag] += 1
            right[tag] += ok
    for tag in sorted(total):
        t.add(tag, str(total[tag]), str(right[tag]), f"{right[tag] / total[tag]:.0%}")
    t.note = ("A dialogue is right when every reply it checks matches and the final program (and saved tasks) are "
              "exactly the expected ones. A dialogue carries the tags of every act in it.")
    return t


HELDOUT_UTTERANCES = Path(__file__).resolve().parent / "heldout_utterances"


@dataclass
class UtteranceScores:
    by_category: dict[str, tuple[int, int]]  # category → (right, cases)


def heldout_utterances(log: Callable[[str], None]) -> UtteranceScores:
    """The builder on the held-out teaching utterances (issue 10), written apart and never tuned on."""
    from dialogue.corpus import UtteranceCase, compare_utterance_case
    from interpreter.datafile import read_yaml

    out: dict[str, list[bool]] = {}
    files = sorted(HELDOUT_UTTERANCES.glob("*.yaml"))
    log(f"conversation: held-out utterances in {len(files)} files")
    for path in files:
        data = read_yaml(path, ValueError, "utterance cases")
        for raw in data["cases"]:  # type: ignore[index]
            case = UtteranceCase.model_validate(raw)
            out.setdefault(case.category, []).append(not compare_utterance_case(case))
    return UtteranceScores({k: (sum(v), len(v)) for k, v in sorted(out.items())})


def utterances_table(scores: UtteranceScores) -> Table:
    right = sum(r for r, _ in scores.by_category.values())
    total = sum(n for _, n in scores.by_category.values())
    t = Table(f"Held-out teaching utterances (`benchmarks/heldout_utterances`, never tuned on): {right} of {total} "
              f"right ({right / max(1, total):.0%})", ["category", "right", "cases", "accuracy"], right={1, 2, 3})
    for category, (r, n) in scores.by_category.items():
        t.add(category, str(r), str(n), f"{r / n:.0%}")
    t.note = ("Each utterance must give exactly the expected program, or the expected questions, or no program; "
              "written by another author than the tuned split in corpus/utterances, from the same conventions.")
    return t
