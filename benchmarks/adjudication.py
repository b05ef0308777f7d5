"""Word pairs for a person to adjudge: `python -m benchmarks.adjudication tuned|held OUT.yaml`.

The errand judge's rule for words (most content words shared) rejects paraphrases and could accept a
changed meaning. This writes, for every errand (and errand dialogue) whose program differs from its gold
in nothing but words, each differing pair with the errand, shuffled and without the rule's verdict, for a
person who has not seen the builder to mark `same: true` or `same: false`. Their file, saved as
`adjudged-<date>.yaml` in the errands' folder, is read by the judge (`errand_reading.adjudications`).
Pairs the rule accepted are included as well, so the rule's own agreement with a person can be measured
(`python -m benchmarks.adjudication --agreement tuned|held`).
"""

from __future__ import annotations

import random
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml

from .errand_reading import HELD_OUT, TUNED, Errand, Words, adjudications, load, same_errand


def _programs(folder: Path, world: Any) -> list[tuple[Errand, Any]]:
    """Each errand with the program the builder reads from it (and each dialogue with the chat's)."""
    import io
    import tempfile

    from rich.console import Console

    from dialogue.chat_command import converse
    from graphbuilder.translate import translate
    from interpreter.syntax import parse

    out = [(e, translate(e.text, world).program) for e in load(folder)]
    for path in sorted(folder.glob("dialogues*.yaml")):
        for item in yaml.safe_load(path.read_text(encoding="utf-8")) or []:
            turns = [str(t) for t in item["turns"]]
            gold = parse(item["program"]) if item.get("program") else None
            with tempfile.TemporaryDirectory(prefix="igl-adjudge-") as home:
                talk = converse(world, Path(home) / "tasks", iter(turns), Console(file=io.StringIO(), width=200),
                                show=False)
                final = talk.session.final_program_text()
            errand = Errand(" / ".join(turns), gold, False, False, [], path.name)
            out.append((errand, parse(final) if final else None))
    return out


def _differing(folder: Path) -> Iterator[tuple[Errand, str, str, bool]]:
    """(errand, gold's words, program's words, the rule's verdict) for each pair of words that differs in a
    program whose only differences from its gold are words."""
    from sim.world import load_world

    world = load_world("building")
    for errand, program in _programs(folder, world):
        if errand.gold is None or program is None:
            continue
        words = Words(errand.text, collect=True)
        if same_errand(errand.gold, program, world, words) is None:
            for gold, produced, rule in words.pairs:
                yield errand, gold, produced, rule


def pairs(folder: Path) -> list[dict[str, Any]]:
    """The differing word pairs of the programs that differ from their golds only in words, not yet judged."""
    judged = adjudications(folder)
    return [{"errand": errand.text, "gold": gold, "program": produced, "rule": rule}
            for errand, gold, produced, rule in _differing(folder) if (errand.text, gold, produced) not in judged]


def agreement(folder: Path) -> tuple[int, int, int, int]:
    """(both same, rule same / person not, rule not / person same, both not) over the adjudged pairs."""
    judged = adjudications(folder)
    counts = [0, 0, 0, 0]
    for errand, gold, produced, rule in _differing(folder):
        person = judged.get((errand.text, gold, produced))
        if person is not None:
            counts[(0 if rule else 2) + (0 if person else 1)] += 1
    return counts[0], counts[1], counts[2], counts[3]


def main(argv: list[str]) -> int:
    if argv and argv[0] == "--agreement":
        folder = HELD_OUT if argv[1:2] == ["held"] else TUNED
        a, b, c, d = agreement(folder)
        print("| | person: same | person: different |\n|---|---|---|")
        print(f"| rule: same | {a} | {b} |\n| rule: different | {c} | {d} |")
        return 0
    if len(argv) != 2 or argv[0] not in ("tuned", "held"):
        print(__doc__, file=sys.stderr)
        return 2
    found = pairs(HELD_OUT if argv[0] == "held" else TUNED)
    random.Random(18).shuffle(found)
    blind = [{"errand": f["errand"], "gold": f["gold"], "program": f["program"], "same": None} for f in found]
    Path(argv[1]).write_text(yaml.safe_dump(blind, sort_keys=False, allow_unicode=True, width=200), encoding="utf-8")
    print(f"{len(blind)} pairs ({sum(not f['rule'] for f in found)} the rule rejects) written to {argv[1]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
