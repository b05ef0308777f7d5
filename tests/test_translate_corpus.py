"""The labelled utterances (corpus/utterances/*.yaml) through the translator, with a per-category table.

Every case's differences are shown; a category's accuracy may not fall below the floor recorded in
corpus/utterance_accuracy.yaml (raise the floor when the builder gets better, never lower it silently).
"""

from __future__ import annotations

import collections

import pytest
import yaml
from paths import ROOT

from dialogue.corpus import compare_utterance_case, load_utterances, utterance_files

CASES = [case for path in utterance_files() for case in load_utterances(path)]
FLOORS = yaml.safe_load((ROOT / "corpus" / "utterance_accuracy.yaml").read_text())["floors"]


@pytest.fixture(scope="module")
def results() -> dict[str, list[tuple[str, list[str]]]]:
    by_category: dict[str, list[tuple[str, list[str]]]] = collections.defaultdict(list)
    for case in CASES:
        by_category[case.category].append((case.text, compare_utterance_case(case)))
    return by_category


def test_accuracy_per_category(results: dict[str, list[tuple[str, list[str]]]]) -> None:
    lines = [f"{'category':16} {'right':>5} {'cases':>5} {'accuracy':>8}  floor"]
    below = []
    for category in sorted(results):
        cases = results[category]
        right = sum(1 for _, diff in cases if not diff)
        accuracy = right / len(cases)
        floor = float(FLOORS.get(category, 1.0))
        lines.append(f"{category:16} {right:5} {len(cases):5} {accuracy:8.0%}  {floor:.0%}")
        if accuracy + 1e-9 < floor:
            below.append(category)
    total = sum(len(c) for c in results.values())
    right = sum(1 for c in results.values() for _, d in c if not d)
    lines.append(f"{'all':16} {right:5} {total:5} {right / total:8.0%}")
    print("\n" + "\n".join(lines))
    failures = [f"[{cat}] {text!r}\n  " + "\n  ".join(diff) for cat, cases in sorted(results.items())
                for text, diff in cases if diff and cat in below]
    assert not below, "accuracy fell below the floor in " + ", ".join(below) + "\n" + "\n".join(failures)


def test_every_category_has_a_floor() -> None:
    assert {case.category for case in CASES} <= set(FLOORS)


def test_a_broken_expectation_reads_as_a_diff() -> None:
    case = next(c for c in CASES if c.status == "complete" and c.program and "Photo()" in c.program)
    broken = case.model_copy(update={"program": case.program.replace("Photo()", "Say(\"cheese\")")})  # type: ignore[union-attr]
    [difference] = compare_utterance_case(broken)
    assert difference.startswith("program differs:\n  - expected") and "+ actual" in difference
