"""Reading errands (issue 18): the builder's program for each errand against the errand's gold.

Each errand (`corpus/errands/*.yaml` tuned, `benchmarks/heldout_errands/*.yaml` held out and never tuned
on) has a gold `program`, or says a careful robot `asks` the teacher first, or `refuses` a part it cannot
do (with a `program` for the rest when the rest stands on its own).  `igl translate` (the builder,
`graphbuilder.translate.translate`) reads the errand in the building world, and the outcome is one of:

* **right**: a complete program that does what the gold does (`same_errand`), or a question / an "I
  can't" where the gold asks or refuses;
* **asked**: not complete where the gold is a program: a question instead of a program (not right,
  but honest);
* **confidently wrong**: a complete program where the gold is different, or where the gold asks or
  refuses: the worst outcome, wanted at 0.

"Does what the gold does" compares the graphs after canonical renumbering, vertex by vertex: the same
kinds and edges, the same calls with the same landmarks, people, kinds and choices (landmarks by their
canonical names), memory keys equal up to a consistent renaming, and the words said or asked close
enough (most content words shared, holes matched through the key renaming): two phrasings of one
question are the same question.

Words are the one part a rule judges poorly: "It's in the boardroom" and "The 3 o'clock meeting is in the
boardroom" share too few words for the rule and say the same thing. So a program whose *only* differences
from the gold are the words of its Says and Asks can be adjudged by a person who reads the errand, the
gold's words and the program's words side by side (`python -m benchmarks.adjudication`), blind to which
the rule accepted. Their judgments live beside the errands as data (`adjudged*.yaml`, keyed by the errand,
the gold's words and the program's words, so a changed reading is judged again); the table says how many
verdicts they decided, and a pair no one has judged is left to the rule.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from interpreter.ast import Call, Do, DoUntil, End, GoTo, If, Program
from interpreter.printer import relabel, renumbering
from interpreter.syntax import parse

from .report import Table

ROOT = Path(__file__).resolve().parent.parent
TUNED = ROOT / "corpus" / "errands"
HELD_OUT = ROOT / "benchmarks" / "heldout_errands"
_STOP = frozenset(("a", "an", "the", "to", "of", "and", "or", "is", "are", "be", "you", "your", "for", "in", "on",
                   "at", "it", "if", "me", "my", "i", "please", "can", "could", "would", "will", "do", "does",
                   "did"))


@dataclass
class Errand:
    text: str
    gold: Program | None
    asks: bool
    refuses: bool
    tags: list[str] = field(default_factory=list)
    source: str = ""


Adjudged = dict[tuple[str, str, str], bool]  # (errand, gold's words, program's words) -> the same?


@dataclass
class Outcome:
    errand: Errand
    verdict: str  # right, asked, wrong
    why: str
    ms: float
    adjudged: bool = False  # a person's judgment of the words decided the verdict


def adjudications(folder: Path) -> Adjudged:
    """The adjudged word pairs kept in `folder` (`adjudged*.yaml`: a list of errand / gold / program / same)."""
    out: Adjudged = {}
    for path in sorted(folder.glob("adjudged*.yaml")):
        for item in yaml.safe_load(path.read_text(encoding="utf-8")) or []:
            out[(str(item["errand"]), str(item["gold"]), str(item["program"]))] = bool(item["same"])
    return out


def load(folder: Path) -> list[Errand]:
    out: list[Errand] = []
    for path in sorted(folder.glob("*.yaml")):
        if path.name.startswith(("dialogues", "adjudged")):
            continue
        for item in yaml.safe_load(path.read_text(encoding="utf-8")) or []:
            if not isinstance(item, dict) or "text" not in item:
                continue
            gold = item.get("program")
            refuses = item.get("refuses")
            if isinstance(refuses, dict) and refuses.get("program"):
                gold = refuses["program"]
            out.append(Errand(str(item["text"]), parse(gold) if gold else None, "asks" in item,
                              refuses is not None, list(item.get("tags", [])), path.name))
    return out


def _canonical(program: Program) -> Program:
    merged = _yes_first(_says_merged(program))
    return relabel(merged, renumbering(merged))


def _yes_no_keys(program: Program) -> set[str]:
    """The keys holding a yes / no answer: a look's, or a yes-or-no question's."""
    return {v.content.keep for v in program.vertices if isinstance(v.content, Do) and v.content.keep and
            (v.content.action.name == "LookFor" or (v.content.action.name == "Ask" and
             len(v.content.action.args) == 3 and set(v.content.action.args[2]) == {"yes", "no"}))}  # type: ignore[arg-type]


def _told_either_way(program: Program) -> Program:
    """`if Is(k, "yes") then Say(A) else Say(B)`, both going on to one place, on a yes/no answer, tells what
    `Say("A; B {k}")` tells: the answer, said both ways ("Someone is in office 7" / "Nobody is in office 7"
    against "Someone in office 7: {person/office 7}"). Both shapes of one report compare as one; their words
    are left to the rule (or a person's judgment)."""
    by_id = {v.id: v for v in program.vertices}
    into: dict[int, int] = {}
    for v in program.vertices:
        for t in v.content.targets():
            into[t] = into.get(t, 0) + 1
    yes_no = _yes_no_keys(program)
    gone: set[int] = set()
    replaced: dict[int, Do] = {}
    for v in program.vertices:
        c = v.content
        if not (isinstance(c, If) and c.condition.name == "Is" and c.condition.args[0] in yes_no):
            continue
        arms = [by_id.get(c.then), by_id.get(c.orelse)]
        says = [x.content for x in arms if x is not None and isinstance(x.content, Do) and
                x.content.action.name == "Say" and x.content.keep is None and into.get(x.id, 0) == 1]
        if len(says) != 2 or says[0].then != says[1].then:
            continue
        first, second = says if c.condition.args[1] == "yes" else says[::-1]
        negated = re.compile(r"\b(?:no|not|nobody|no one|none|never|empty|missing|isn't|aren't|can't|cannot|won't|"
                             r"doesn't|don't|didn't|hasn't|haven't|wasn't)\b|n't\b", re.IGNORECASE)
        if negated.search(str(first.action.args[0])) and not negated.search(str(second.action.args[0])):
            continue  # the "yes" arm says no: told the wrong way round, never the same as the answer said
        words = (f"{str(first.action.args[0]).rstrip(' .;')}; {str(second.action.args[0]).rstrip(' .;')} "
                 f"{{{c.condition.args[0]}}}")
        replaced[v.id] = Do(action=Call(name="Say", args=(words,)), then=first.then)
        gone.update(x.id for x in arms if x is not None)
    if not replaced:
        return program
    return Program(vertices=tuple(v.model_copy(update={"content": replaced.get(v.id, v.content)})
                                  for v in program.vertices if v.id not in gone))


def _yes_first(program: Program) -> Program:
    """`if Is(k, "no") then A else B` on a yes/no answer is `if Is(k, "yes") then B else A`: one branch, said
    either way round."""
    yes_no = _yes_no_keys(program)
    def flipped(v: Any) -> Any:
        c = v.content
        if isinstance(c, If) and c.condition.name == "Is" and c.condition.args[0] in yes_no and \
                c.condition.args[1] == "no":
            cond = Call(name="Is", args=(c.condition.args[0], "yes"))
            return v.model_copy(update={"content": If(condition=cond, then=c.orelse, orelse=c.then)})
        return v
    return Program(vertices=tuple(flipped(v) for v in program.vertices))


def _says_merged(program: Program) -> Program:
    """Two Says in a row, the second reached only from the first, are one report in two sentences: "Someone
    is in {which …}" then "Nobody in {which …}" says what "Someone is in {…}; nobody in {…}" says."""
    by_id = {v.id: v for v in program.vertices}
    into: dict[int, int] = {}
    for v in program.vertices:
        for t in v.content.targets():
            into[t] = into.get(t, 0) + 1
    gone: set[int] = set()
    merged: dict[int, Do] = {}
    for v in program.vertices:
        c = merged.get(v.id, v.content)
        if v.id in gone or not (isinstance(c, Do) and c.action.name == "Say" and c.keep is None):
            continue
        while True:
            nxt = by_id.get(c.then)
            n = nxt.content if nxt is not None else None
            if nxt is None or nxt.id == v.id or into.get(nxt.id, 0) != 1 or nxt.id == program.vertices[0].id or \
                    not (isinstance(n, Do) and n.action.name == "Say" and n.keep is None):
                break
            words = f"{str(c.action.args[0]).rstrip(' .;')}; {n.action.args[0]!s}"
            c = Do(action=Call(name="Say", args=(words,)), then=n.then)
            gone.add(nxt.id)
        merged[v.id] = c
    if not gone:
        return program
    return Program(vertices=tuple(v.model_copy(update={"content": merged.get(v.id, v.content)})
                                  for v in program.vertices if v.id not in gone))


def _words(text: str) -> set[str]:
    return {w for w in re.findall(r"[a-z0-9']+", text.lower()) if w not in _STOP}


def _texts_close(a: str, b: str, keys: dict[str, str]) -> bool:
    groups: dict[str, str] = {}
    for gold_key, key in keys.items():
        a = a.replace("{" + gold_key + "}", "{" + key + "}")
        groups.setdefault(gold_key.split("/")[0], key.split("/")[0])
    # a group ("{count drink = tea}") is the keys' shared topic: renamed with them
    a = re.sub(r"\{(count|which|each) ([^}=]+?)(\s*=|\})",
               lambda m: "{" + m.group(1) + " " + groups.get(m.group(2).strip(), m.group(2).strip()) + m.group(3), a)
    holes_a, holes_b = set(re.findall(r"\{[^}]*\}", a)), set(re.findall(r"\{[^}]*\}", b))
    def plain(hole: str) -> str:  # "{count G = an escape room}" and "{count G = escape room}" count one choice
        return re.sub(r"=\s*(?:the|a|an)\s+", "= ", hole)

    holes_a, holes_b = {plain(h) for h in holes_a}, {plain(h) for h in holes_b}
    totals = {h for h in holes_a ^ holes_b if re.fullmatch(r"\{count [^}=]+\}", h)}
    if (holes_a - totals) != (holes_b - totals):  # "3 said no" and "3 of 14 said no" report the same count
        return False
    wa, wb = _words(re.sub(r"\{[^}]*\}", " ", a)), _words(re.sub(r"\{[^}]*\}", " ", b))
    if not wa and not wb:
        return True
    if holes_a and wa <= wb:  # a report that says the gold's answers and words, with the question for context:
        return True           # "Aisha: {tour/Aisha}" and "Aisha can do the tour on Friday: {tour/Aisha}"
    return len(wa & wb) / max(1, len(wa | wb)) >= 0.5


class Words:
    """How word differences are settled for one errand: by a person's judgment where there is one, else by
    the rule. Collecting (for adjudication), every differing pair is taken as the same and kept in `pairs`
    with the rule's verdict, so a program whose only differences are words comes out whole."""

    def __init__(self, errand: str = "", judged: Adjudged | None = None, *, collect: bool = False) -> None:
        self.errand, self.judged, self.collect = errand, judged or {}, collect
        self.pairs: list[tuple[str, str, bool]] = []  # (gold's words, program's words, the rule's verdict)
        self.used = False

    def same(self, gold: str, produced: str, rule: bool) -> bool:
        said = self.judged.get((self.errand, gold, produced))
        if said is not None:
            self.used = True
            return said
        if self.collect:
            self.pairs.append((gold, produced, rule))
            return True
        return rule


def _same_call(a: Call, b: Call, world: Any, keys: dict[str, str], words: Words) -> str | None:
    if a.name != b.name or len(a.args) != len(b.args):
        return f"{a.name}{a.args} against {b.name}{b.args}"
    for x, y in zip(a.args, b.args, strict=True):
        if isinstance(x, tuple) or isinstance(y, tuple):
            def bare(items: tuple[Any, ...]) -> set[str]:  # "the boardroom" and "boardroom" are one choice
                return {re.sub(r"^(?:the|a|an) ", "", str(i).lower()) for i in items}

            if not (isinstance(x, tuple) and isinstance(y, tuple)) or bare(x) != bare(y):
                return f"choices {x} against {y}"
        elif isinstance(x, str) and isinstance(y, str):
            found_x, found_y = world.find(x), world.find(y)
            if found_x is not None or found_y is not None:
                if found_x is None or found_y is None or found_x.name != found_y.name:
                    return f"{x!r} against {y!r}"
            elif a.name == "Is" and x in keys and keys[x] == y:
                continue
            elif world.person(x) is not None or world.person(y) is not None:
                if world.person(x) is not world.person(y):
                    return f"{x!r} against {y!r}"
            elif x != y and not words.same(x, y, _texts_close(x, y, keys)):
                return f"words {x!r} against {y!r}"
        elif x != y:
            return f"{x!r} against {y!r}"
    return None


def same_errand(gold: Program, produced: Program, world: Any, words: Words | None = None) -> str | None:
    """None when `produced` does what `gold` does; else the first difference, for the report. A report told
    either way in one and said with its answer in the other (`_told_either_way`) is compared in that shape."""
    words = words or Words()
    kept = len(words.pairs)
    problem = _same_shape(_canonical(gold), _canonical(produced), world, words)
    if problem is not None and "vertices" in problem:
        told_g, told_p = _told_either_way(gold), _told_either_way(produced)
        if (told_g is not gold) != (told_p is not produced):  # one side branches where the other says its answer
            del words.pairs[kept:]
            again = _same_shape(_canonical(told_g), _canonical(told_p), world, words)
            if again is None:
                return None
            del words.pairs[kept:]
    return problem


def _same_shape(g: Program, p: Program, world: Any, words: Words) -> str | None:
    if len(g) != len(p):
        return f"{len(p)} vertices, the gold has {len(g)}"
    keys: dict[str, str] = {}
    for vg, vp in zip(g.vertices, p.vertices, strict=True):
        cg, cp = vg.content, vp.content
        if type(cg) is not type(cp) or cg.targets() != cp.targets():
            return f"vertex {vg.id}: {cg.kind} against {cp.kind}"
        if isinstance(cg, Do) and isinstance(cp, Do) and (cg.keep is None) != (cp.keep is None):
            return f"vertex {vg.id}: a result kept in one and not the other"
        if isinstance(cg, Do) and isinstance(cp, Do) and cg.keep is not None and cp.keep is not None and \
                keys.setdefault(cg.keep, cp.keep) != cp.keep:
            return f"vertex {vg.id}: key {cp.keep!r} where {keys[cg.keep]!r} was"
        calls_g = [cg.action] if isinstance(cg, Do) else [cg.action, cg.until] if isinstance(cg, DoUntil) else \
            [cg.condition] if isinstance(cg, If) else []
        calls_p = [cp.action] if isinstance(cp, Do) else [cp.action, cp.until] if isinstance(cp, DoUntil) else \
            [cp.condition] if isinstance(cp, If) else []
        for a, b in zip(calls_g, calls_p, strict=True):
            problem = _same_call(a, b, world, keys, words)
            if problem:
                return f"vertex {vg.id}: {problem}"
        assert isinstance(cg, Do | DoUntil | If | GoTo | End)
    return None


def judge(errand: Errand, world: Any, judged: Adjudged | None = None) -> Outcome:
    from graphbuilder.translate import translate

    t0 = time.perf_counter()
    result = translate(errand.text, world)
    ms = (time.perf_counter() - t0) * 1000
    said = " ".join(result.questions + list(result.assumptions))
    if errand.refuses and "can't" in said.lower():
        return Outcome(errand, "right", "said what it can't do", ms)
    if errand.asks and result.program is None:
        return Outcome(errand, "right", "asked", ms)
    if result.program is None:
        return Outcome(errand, "asked", said[:160] or result.status, ms)
    if errand.gold is None or errand.asks or errand.refuses:
        why = "a complete program where it should have " + ("asked" if errand.asks else "said what it can't do")
        return Outcome(errand, "wrong", why, ms)
    words = Words(errand.text, judged)
    problem = same_errand(errand.gold, result.program, world, words)
    return Outcome(errand, "wrong" if problem else "right", problem or "", ms, adjudged=words.used)


def run(folder: Path, log: Callable[[str], None]) -> list[Outcome]:
    from graphbuilder.translate import translate
    from sim.world import load_world

    world = load_world("building")
    errands = load(folder)
    log(f"errand reading: {len(errands)} errands in {folder.relative_to(ROOT)}")
    for e in errands:  # warm: the world's visiting orders ("every office") are worked out once per world
        translate(e.text, world)
    judged = adjudications(folder)
    return [judge(e, world, judged) for e in errands]


def run_dialogues(folder: Path, log: Callable[[str], None]) -> list[Outcome]:
    """Each errand dialogue (`dialogues.yaml`) played through the chat in the building world: right when the
    final program does what the gold does and the robot asked where the dialogue says it must; asked when
    the task is left unfinished; wrong when it ends with another program."""
    import io
    import tempfile

    from rich.console import Console

    from dialogue.chat_command import converse
    from sim.world import load_world

    world = load_world("building")
    items: list[tuple[Path, dict[str, Any]]] = []
    for path in sorted(folder.glob("dialogues*.yaml")):
        items += [(path, item) for item in yaml.safe_load(path.read_text(encoding="utf-8")) or []]
        log(f"errand dialogues: {len(items)} so far, with {path.relative_to(ROOT)}")
    judged = adjudications(folder)
    out: list[Outcome] = []
    for path, item in items:
        turns = [str(t) for t in item["turns"]]
        gold = parse(item["program"]) if item.get("program") else None
        errand = Errand(" / ".join(turns), gold, bool(item.get("asks")), bool(item.get("refuses")),
                        list(item.get("tags", [])), path.name)
        t0 = time.perf_counter()
        with tempfile.TemporaryDirectory(prefix="igl-errand-") as home:
            talk = converse(world, Path(home) / "tasks", iter(turns), Console(file=io.StringIO(), width=200),
                            show=False)
            final = talk.session.final_program_text()
        ms = (time.perf_counter() - t0) * 1000
        replies = [str(t["reply"]) for t in talk.transcript]
        missed = [a["turn"] for a in item.get("asks") or [] if a["turn"] > len(replies) or "?" not in
                  replies[a["turn"] - 1]]
        if final is None:
            out.append(Outcome(errand, "asked", "no whole program at the end", ms))
        elif gold is None:
            out.append(Outcome(errand, "wrong", "a program where there should be none", ms))
        else:
            words = Words(errand.text, judged)
            problem = same_errand(gold, parse(final), world, words)
            if problem is None and missed:
                problem = f"did not ask after turn {missed[0]}"
            out.append(Outcome(errand, "wrong" if problem else "right", problem or "", ms, adjudged=words.used))
    return out


def table(title: str, outcomes: list[Outcome], *, examples: bool = True) -> Table:
    t = Table(title, ["errands", "right", "asked (honest, not right)", "confidently wrong", "right %", "p99 ms"],
              right={0, 1, 2, 3, 4, 5})
    n = len(outcomes)
    right = sum(o.verdict == "right" for o in outcomes)
    asked = sum(o.verdict == "asked" for o in outcomes)
    wrong = sum(o.verdict == "wrong" for o in outcomes)
    times = sorted(o.ms for o in outcomes)
    p99 = times[min(len(times) - 1, int(0.99 * len(times)))] if times else 0.0
    t.add(str(n), str(right), str(asked), str(wrong), f"{right / max(1, n):.0%}", f"{p99:.1f}")
    decided = sum(o.adjudged for o in outcomes)
    adjudged = f" A person's judgment of the words decided {decided} of these verdicts." if decided else ""
    worst = [o for o in outcomes if o.verdict == "wrong"][:5]
    if not examples:  # a held-out set's failures are not shown: reading them would be tuning on them
        t.note = (f"{wrong} confidently wrong (not listed: held out)." if wrong else
                  "No complete program that does something other than asked.") + adjudged
        return t
    t.note = "Confidently wrong, first few: " + "; ".join(f"“{o.errand.text[:60]}” ({o.why[:80]})" for o in worst) \
        if worst else "No complete program that does something other than asked."
    t.note += adjudged
    return t
