"""Robustness of the translator on real speech (../shared/corpora) and of the `igl translate --jsonl -` protocol.

A fixed, seeded sample of the three corpora goes through `translate` in this process: no call may
raise, every answer serialises to the documented JSON with a valid status, and a complete answer's
program parses and checks against the TurtleBot without errors.  The corpora are read in place
(they are evaluation data, never copied into the repository); without them these tests skip.
The whole corpora are measured by `python -m benchmarks --only corpora` (docs/benchmarks.md).
"""

from __future__ import annotations

import csv
import json
import os
import random
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from paths import ROOT

from interpreter.diagnostics import IGLError
from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import parse

SHARED = ROOT.parent / "shared" / "corpora"
SEED = 20261213
SIZES = {"SCOUT": 300, "HuRIC": 100, "SAIL": 100}
STATUSES = {"complete", "needs_clarification", "not_understood"}
KEYS = {"status", "program", "questions", "assumptions"}  # Translation.to_json


def _column(path: Path, column: str) -> list[str]:
    with path.open(encoding="utf-8", newline="") as f:
        return [row[column] for row in csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE)]


def corpus_sample() -> list[tuple[str, str]]:
    """(corpus, line) pairs: a seeded sample of each corpus, or a skip when the corpora are not there."""
    files = {"SCOUT": SHARED / "scout" / "commander_utterances.tsv", "HuRIC": SHARED / "huric" / "en_commands.tsv",
             "SAIL": SHARED / "sail" / "sentences.txt"}
    missing = [str(p) for p in files.values() if not p.is_file()]
    if missing:
        pytest.skip(f"the real corpora are not there ({', '.join(missing)}); see /work/shared/corpora/README.md")
    corpora = {"SCOUT": _column(files["SCOUT"], "utterance"), "HuRIC": _column(files["HuRIC"], "command"),
               "SAIL": files["SAIL"].read_text(encoding="utf-8").splitlines()}
    rng = random.Random(SEED)
    return [(name, line) for name, lines in corpora.items() for line in rng.sample(lines, SIZES[name])]


def answer_problems(out: Any) -> list[str]:
    """What is wrong with one `Translation.to_json()` (or `--jsonl` line) answer; [] when it is sound."""
    if not isinstance(out, dict):
        return [f"not a JSON object: {out!r}"]
    problems = [f"missing key {k!r}" for k in sorted(KEYS - out.keys())]
    status = out.get("status")
    if status not in STATUSES:
        return [*problems, f"status {status!r} is not one of {sorted(STATUSES)}: {out.get('error', '')}"]
    questions, assumptions, program = out.get("questions"), out.get("assumptions"), out.get("program")
    if not (isinstance(questions, list) and all(isinstance(q, str) for q in questions)):
        problems.append(f"questions is not a list of strings: {questions!r}")
    if not (isinstance(assumptions, list) and all(isinstance(a, str) for a in assumptions)):
        problems.append(f"assumptions is not a list of strings: {assumptions!r}")
    if status == "needs_clarification" and not questions:
        problems.append("needs clarification but asks no question")
    if status != "complete":
        if program is not None:
            problems.append(f"{status} but a program is given")
        return problems
    if questions:
        problems.append(f"complete but still asks {questions!r}")
    if not isinstance(program, str):
        return [*problems, f"complete without a program text: {program!r}"]
    try:
        parsed = parse(program)
    except IGLError as err:
        return [*problems, f"the program does not parse: {err}\n{program}"]
    problems += [f"the program does not check: {d.message}\n{program}" for d in check(parsed, turtlebot()).errors]
    return problems


def test_corpus_sample_translates_soundly() -> None:
    from graphbuilder.translate import translate

    sample = corpus_sample()
    failures = []
    for corpus, line in sample:
        try:
            out = json.loads(json.dumps(translate(line).to_json()))
        except Exception as err:
            failures.append(f"{corpus} {line!r}: raised {type(err).__name__}: {err}")
            continue
        failures += [f"{corpus} {line!r}: {p}" for p in answer_problems(out)]
    assert not failures, f"{len(failures)} problems in {len(sample)} lines:\n" + "\n".join(failures[:30])


def igl_jsonl(payload: bytes, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[bytes]:
    script = Path(sys.executable).parent / "igl"
    argv = [str(script)] if script.is_file() else [sys.executable, "-m", "dialogue.cli"]
    return subprocess.run([*argv, "translate", "--jsonl", "-"], input=payload, capture_output=True, cwd=ROOT,
                          timeout=120, check=False, env=env)


AWKWARD = [
    "turn left",
    "",
    "   ",
    "\t",
    "go forward\tfive feet",  # a tab inside the line
    "ding\x07 \x1b[31mred\x1b[0m stop\x00 now\x7f",  # bell, ANSI escapes, NUL, DEL
    "vertical\x0btab, form\x0cfeed, next\x85line, line\u2028and paragraph\u2029separators, \x1c\x1d\x1e",
    "go " + "forward " * 1280,  # about 10 kB
    "take a picture 📷 🤖👍🏽 of the 🚪",
    "👨‍👩‍👧 e\u0301 \u200b\u200d\ufeff zero widths",
    "\u202eleft turn\u202c",  # right-to-left override
    "turn ninety degrees",
    "<pause 1.09> [noise] <no speech>",
    "okay",
    'P(V(1, do Say("hi") then 2), V(2, end)::nil)',
    "move forward 3.5 meters then take a photo",
    "\"quoted\" 'and' `ticked` \\backslash\\",
    "ünïcödé wörds and ไทย and 中文 and العربية",
    "go to the kitchen and then in the bathroom",
    "x" * 3000,
]


def jsonl_answers(lines: list[str]) -> list[str]:
    """`lines` through `igl translate --jsonl -`, checked to come back one JSON line per input line."""
    payload = "".join(line + "\n" for line in lines).encode("utf-8")
    done = igl_jsonl(payload)
    assert done.returncode == 0, done.stderr.decode("utf-8", "replace")[-3000:]
    out = done.stdout.decode("utf-8").split("\n")  # only \n ends a line: U+2028 may sit inside a JSON string
    assert out[-1] == "", "the output does not end with a newline"
    assert len(out) - 1 == len(lines), (f"{len(lines)} lines in, {len(out) - 1} out (only \\n may end an input "
                                        "line: a universal-newline reader also splits on \\r):\n" + "\n".join(out))
    return out[:-1]


def test_jsonl_writes_one_json_object_per_line() -> None:
    out = jsonl_answers(AWKWARD)
    failures = []
    for line, text in zip(AWKWARD, out, strict=True):
        try:
            answer = json.loads(text)
        except json.JSONDecodeError as err:
            failures.append(f"{line[:60]!r}: not JSON ({err}): {text[:200]}")
            continue
        failures += [f"{line[:60]!r}: {p}" for p in answer_problems(answer)]
    assert not failures, "\n".join(failures)


def test_jsonl_carriage_return_does_not_split_a_line() -> None:
    out = jsonl_answers(["turn left", "a\rcarriage return inside a line", "turn right"])
    assert all(not answer_problems(json.loads(text)) for text in out)


def test_jsonl_survives_invalid_utf8() -> None:
    env = {**os.environ, "PYTHONIOENCODING": "utf-8"}  # the locale's decoder would be strict, as under en_US.UTF-8
    done = igl_jsonl(b"turn left\n\xff\xfe not utf-8\nturn right\n", env)
    out = done.stdout.decode("utf-8", "replace").split("\n")
    assert done.returncode == 0 and len(out) == 4, done.stderr.decode("utf-8", "replace")[-2000:]
    assert all(not answer_problems(json.loads(text)) for text in out[:3])
