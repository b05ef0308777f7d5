"""`igl translate`: spoken-style English to an instruction graph, or the questions it needs answered.

Exit codes: 0 complete, 3 needs clarification, 4 not understood, 2 usage, 1 internal error.
With `--jsonl -` it reads one utterance a line from stdin and writes one JSON
object a line, loading the language model once: this is how whole corpora
are measured.  A line that makes the builder fail is reported as an
`"error"` object and the run goes on.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from typing import Any

EXAMPLE = ('igl translate "go forward until you see the crate then take a picture"\n'
           '  igl translate --world office --json "go to the kitchen and say good morning"\n'
           "  cut -f2 utterances.tsv | igl translate --jsonl -")
EXIT = {"complete": 0, "needs_clarification": 3, "not_understood": 4}
MAX_UTTERANCE_BYTES = 2**20  # an utterance is a few sentences; a megabyte on stdin is a wrong file, not a task


def register(command: Callable[[str, str], argparse.ArgumentParser]) -> None:
    p = command("translate", "Turn what a person says into an instruction graph, or say what is missing.")
    p.add_argument("text", nargs="*", metavar="TEXT", help="the utterance (a whole task); '-' reads it from stdin")
    p.add_argument("--world", metavar="NAME", help="resolve landmark names against a world (office, coffee, a file)")
    p.add_argument("--json", action="store_true", help="print one JSON object: status, program, questions, assumptions")
    p.add_argument("--jsonl", metavar="FILE", help="read one utterance a line from FILE ('-' for stdin), "
                   "write one JSON object a line")
    p.set_defaults(run=run)


def in_plan_order(result: Any) -> Any:
    """The translation with its program's ids the chat's step numbers (one numbering, issue 20): a branch's
    steps before the steps after its if, as the chat reads them back, not depth-first."""
    from interpreter.edit import Graph
    from interpreter.outline import TooDeep, outline
    from interpreter.printer import relabel, renumbering_from

    program = result.program
    if program is None:
        return result
    ends = [v.id for v in program.vertices if v.content.kind == "end"]
    try:
        numbers = outline(Graph.of(program), ends[0] if len(ends) == 1 else None).numbers
    except TooDeep:
        return result
    return result.model_copy(update={"program": relabel(program, renumbering_from(program, numbers))})


def translate(text: str, world: Any) -> Any:
    from graphbuilder.translate import translate as read

    return in_plan_order(read(text, world))


def run(args: argparse.Namespace) -> int:

    world = None
    if args.world:
        from sim.world import load_world

        world = load_world(args.world)
    if args.jsonl:
        return _jsonl(args.jsonl, world)
    text = _stdin_utterance() if args.text == ["-"] else " ".join(args.text)
    if not text.strip():
        print('igl translate: say something, e.g. igl translate "turn left then take a picture"', file=sys.stderr)
        raise SystemExit(2)
    result = translate(text, world)
    if args.json:
        print(json.dumps(result.to_json(), indent=2, ensure_ascii=False))
    elif result.status == "complete":
        sys.stdout.write(result.text or "")
        for note in result.assumptions:
            print(f"# assumed: {note}", file=sys.stderr)
    elif result.status == "needs_clarification":
        for question in result.questions:
            print(question)
    else:
        print("That is not an instruction I can follow.")
        for note in result.assumptions:
            print(f"({note})")
    return EXIT[result.status]


def _stdin_utterance() -> str:
    """`igl translate -`: the whole of standard input is the utterance (its lines joined, as a person
    pasting a paragraph means one task); bytes that are not UTF-8 become U+FFFD."""
    from interpreter.datafile import TooLarge, read_bounded

    try:
        data = read_bounded("-", MAX_UTTERANCE_BYTES)
    except TooLarge as err:
        print(f"igl translate: {err}", file=sys.stderr)
        raise SystemExit(1) from None
    return " ".join(data.decode("utf-8", errors="replace").split())


def _jsonl(path: str, world: object) -> int:
    from interpreter.files import stdin_text

    # Undecodable bytes become U+FFFD rather than ending the run: a corpus is data, not always clean text.
    # newline="\n": a carriage return inside a line is part of it, not a line end (one answer a line).
    stream = stdin_text(newline="\n") if path == "-" \
        else open(path, encoding="utf-8", errors="replace", newline="\n")  # noqa: SIM115
    try:
        for number, line in enumerate(stream, start=1):
            text = line.rstrip("\n")
            try:
                out = translate(text, world).to_json()
            except Exception as err:  # one bad line must not end a corpus run; it is reported as data
                out = {"status": "error", "line": number, "error": f"{type(err).__name__}: {err}"}
            print(json.dumps(out, ensure_ascii=False), flush=False)
    finally:
        if path != "-":
            stream.close()
    sys.stdout.flush()
    return 0
