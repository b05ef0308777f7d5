"""`python -m benchmarks`: the language core's (issue 2), the simulator's (issue 3) and the graph builder's (issue 4).

    python -m benchmarks                      everything: 1k..1M vertices, the lark reference, the machine, the sim
    python -m benchmarks --quick              a short run (1k and 10k vertices, 100,000 machine steps, 20 s drives)
    python -m benchmarks --sizes 1000,10000   chosen sizes (leave out 1000000 to skip the slowest runs)
    python -m benchmarks --only machine       one part: parse, lark, earlier, machine, sim, recording, corpora,
                                              latency (comma separated)
    python -m benchmarks --only recording     recording a run: bare and recording side by side, chains of 1k..100k
                                              vertices (ms per step, MB), the chat's recording at 10..10,000 turns
    python -m benchmarks --only navigation    every ordered pair of landmarks driven in every world (rooms in the
                                              building), tours in random orders, random starts (~20 min)
    python -m benchmarks --only errands       the corpus's errands run end to end in the building world
    python -m benchmarks --only reading       errands read by the builder against their gold (held out, tuned)
    python -m benchmarks --only corpora       every line of the real corpora in ../shared/corpora
    python -m benchmarks --only corpus        the regression corpus (igl corpus) with 1 and 2 jobs
    python -m benchmarks --only conversation  chat turn latency at 10/100/500 steps, the act classifier,
                                              the held-out dialogues
    python -m benchmarks --markdown           tables as Markdown, for docs/benchmarks.md

Progress goes to stderr and the tables to stdout.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path

from rich.console import Console

from . import (
    anchor,
    conversation,
    corpora,
    corpus_run,
    environment,
    errand_reading,
    errands,
    machine,
    navigation,
    recording,
    report,
    sim,
)
from .parse_check import Runner
from .programs import MIN_SIZE, SHAPES

PARTS = ("parse", "lark", "earlier", "machine", "sim", "recording", "navigation", "errands", "reading", "corpora",
         "latency", "corpus", "conversation")
DEFAULT_SIZES = "1000,10000,100000,1000000"
DEFAULT_LARK_SIZES = "1000,10000,100000"


def _sizes(text: str) -> list[int]:
    try:
        sizes = [int(s.replace("_", "")) for s in text.split(",") if s.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"sizes are comma-separated integers, not {text!r}") from None
    if any(n < MIN_SIZE for n in sizes):
        raise argparse.ArgumentTypeError(f"every size is at least {MIN_SIZE}")
    return sizes


def _names(known: Sequence[str]) -> Callable[[str], list[str]]:
    def parse(text: str) -> list[str]:
        names = [s.strip() for s in text.split(",") if s.strip()]
        unknown = [n for n in names if n not in known]
        if unknown:
            raise argparse.ArgumentTypeError(f"unknown {', '.join(unknown)}; known: {', '.join(known)}")
        return names
    return parse


def arguments(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", type=_sizes, default=None, help=f"program sizes in vertices (default {DEFAULT_SIZES})")
    p.add_argument("--shapes", type=_names(list(SHAPES)), default=list(SHAPES),
                   help=f"program shapes (default {','.join(SHAPES)})")
    p.add_argument("--lark-sizes", type=_sizes, default=None,
                   help=f"sizes for the lark reference reader (default {DEFAULT_LARK_SIZES}; "
                        "from 100000 up, chain shape only: ~40 s each)")
    p.add_argument("--steps", type=int, default=None, help="abstract machine steps per case (default 1000000)")
    p.add_argument("--repeat", type=int, default=None,
                   help="abstract machine and simulated run repeats, best taken (default 3)")
    p.add_argument("--sim-time", type=float, default=None,
                   help="simulated seconds of the camera-sensing drive (default 60; 20 with --quick)")
    p.add_argument("--corpus-lines", type=int, default=None,
                   help="corpora: lines drawn (seeded) from each corpus (default every line; 500 with --quick)")
    p.add_argument("--latency-lines", type=int, default=None,
                   help="latency: SCOUT lines timed (default 3000; 500 with --quick); HuRIC and SAIL get a third")
    p.add_argument("--samples", type=Path, default=corpora.SAMPLES,
                   help=f"corpora: where the samples of each status go (default {corpora.SAMPLES})")
    p.add_argument("--only", type=_names(PARTS), default=list(PARTS), help=f"parts to run (default {','.join(PARTS)})")
    p.add_argument("--quick", action="store_true",
                   help="short run: sizes 1000,10000; lark at 1000; 100000 machine steps, one repeat; "
                        "20 s simulated drives and fewer sensing calls; recorded chains to 10,000 vertices and "
                        "1,000 chat turns; 500 lines a corpus, 2 cold starts each")
    p.add_argument("--no-gc", action="store_true", help="parse and check with the cyclic garbage collector off")
    p.add_argument("--markdown", action="store_true", help="print the tables as Markdown")
    p.add_argument("--json", type=Path, default=None, help="also write every measurement to this JSON file")
    args = p.parse_args(argv)
    args.sizes = args.sizes or _sizes("1000,10000" if args.quick else DEFAULT_SIZES)
    args.lark_sizes = args.lark_sizes or _sizes("1000" if args.quick else DEFAULT_LARK_SIZES)
    args.steps = args.steps or (100_000 if args.quick else 1_000_000)
    args.repeat = args.repeat or (1 if args.quick else 3)
    args.sim_time = args.sim_time or (20.0 if args.quick else 60.0)
    args.sense_calls = 50 if args.quick else 200
    args.corpus_lines = args.corpus_lines or (500 if args.quick else None)
    args.latency_lines = args.latency_lines or (500 if args.quick else 3000)
    return args


def main(argv: Sequence[str] | None = None) -> int:
    args = arguments(argv)
    out = Console(soft_wrap=True) if args.markdown else Console()
    if not args.markdown and not out.is_terminal:
        out = Console(width=140)  # piped to a file or a pager: room for the widest table
    err = Console(stderr=True)

    def log(message: str) -> None:
        err.print(message, style="dim", markup=False, highlight=False)

    command = " ".join(["python -m benchmarks", *(sys.argv[1:] if argv is None else argv)])
    report.show(out, report.environment(environment.describe(), command), args.markdown)
    runner = Runner(log, gc=not args.no_gc)
    raw: dict[str, object] = {"environment": dict(environment.describe()), "command": command}

    if "parse" in args.only:
        ms = runner.grid(args.shapes, args.sizes)
        report.show(out, report.parse_check(ms), args.markdown)
        report.show(out, report.growth(ms), args.markdown)
        raw["parse_check"] = [asdict(m) for m in ms]
    if "lark" in args.only:
        pairs = runner.lark(args.shapes, args.lark_sizes)
        report.show(out, report.lark(pairs), args.markdown)
        raw["lark"] = [{"lark": asdict(a), "fast": asdict(b)} for a, b in pairs]
    if "earlier" in args.only:
        sizes = [n for n in anchor.SIZES if not args.quick or n <= 10_000]
        anchored = {(shape, n): runner.run(runner.job(shape, n)) for shape in anchor.SHAPES for n in sizes}
        report.show(out, report.earlier(anchored), args.markdown)
        raw["earlier"] = [asdict(m) for m in anchored.values()]
    if "machine" in args.only:
        results = machine.run_all(args.steps, args.repeat, log)
        report.show(out, report.machine(results), args.markdown)
        raw["machine"] = [{"case": r.case.name, "description": r.case.description, "steps": r.steps,
                           "seconds": r.seconds, "steps_per_s": r.steps_per_s} for r in results]
    if "sim" in args.only:
        runs = sim.run_all(args.sim_time, args.repeat, log)
        report.show(out, sim.runs_table(runs), args.markdown)
        costs = sim.sensing_costs(args.sense_calls, log)
        report.show(out, sim.sensing_table(costs), args.markdown)
        plans = sim.planning_costs(args.sense_calls, log)
        report.show(out, sim.planning_table(plans), args.markdown)
        raw["sim"] = {"runs": [{**asdict(r), "case": {"name": r.case.name, "world": r.case.world,
                                                      "recorded": r.case.record}} for r in runs],
                      "sensing": [asdict(c) for c in costs], "planning": [asdict(c) for c in plans]}
    if "recording" in args.only:
        side_by_side = recording.run_pairs(args.sim_time, args.repeat, log)
        report.show(out, recording.runs_table(side_by_side), args.markdown)
        chains = recording.chain_costs(recording.CHAIN_SIZES[:2] if args.quick else recording.CHAIN_SIZES, log)
        report.show(out, recording.chains_table(chains), args.markdown)
        teaching = recording.teaching_costs(recording.TURNS[:2] if args.quick else recording.TURNS, log)
        report.show(out, recording.teaching_table(teaching), args.markdown)
        raw["recording"] = recording.raw(side_by_side, chains, teaching)
    if "navigation" in args.only:
        drives = navigation.run_all(log)
        report.show(out, navigation.table(drives), args.markdown)
        raw["navigation"] = [{"world": d.world, "what": d.what, "legs": len(d.legs), "arrived": d.ok,
                              "failed": [asdict(leg) for leg in d.legs if not leg.ok]} for d in drives]
    if "errands" in args.only:
        done, wall = errands.run_all(log)
        report.show(out, errands.table(done, wall), args.markdown)
        raw["errands"] = [{"case": e.result.name, "passed": e.result.passed, "seconds": e.result.seconds,
                           "differences": e.result.differences} for e in done]
    if "reading" in args.only:
        for title, folder in (("Errands read, held out (never tuned on)", errand_reading.HELD_OUT),
                              ("Errands read, tuned", errand_reading.TUNED)):
            if not folder.exists():
                continue
            held_out = folder == errand_reading.HELD_OUT
            outcomes = errand_reading.run(folder, log)
            report.show(out, errand_reading.table(title, outcomes, examples=not held_out), args.markdown)
            raw[f"reading/{folder.name}"] = [{"text": o.errand.text, "verdict": o.verdict, "why": o.why}
                                              for o in outcomes]
            talks = errand_reading.run_dialogues(folder, log)
            report.show(out, errand_reading.table(title.replace("Errands read", "Errand dialogues"), talks,
                                                  examples=not held_out), args.markdown)
            raw[f"reading/{folder.name}/dialogues"] = [{"turns": o.errand.text, "verdict": o.verdict, "why": o.why}
                                                       for o in talks]
    if "corpora" in args.only:
        covered = corpora.run_all(args.corpus_lines, log, args.samples)
        report.show(out, corpora.corpora_table(covered), args.markdown)
        raw["corpora"] = [{"corpus": r.corpus.name, "lines": len(r.results), "wall_s": r.wall_s,
                           "counts": dict(r.counts), "spoken": dict(r.spoken), "fails_check": len(r.invalid)}
                          for r in covered]
    if "latency" in args.only:
        n = args.latency_lines
        lat = corpora.latencies({"SCOUT": n, "HuRIC": max(1, n // 3), "SAIL": max(1, n // 3)}, log)
        report.show(out, corpora.latency_table(lat), args.markdown)
        starts = corpora.cold_starts(2 if args.quick else 5, log)
        report.show(out, corpora.cold_table(starts), args.markdown)
        imports = corpora.import_times()
        report.show(out, corpora.import_table(imports), args.markdown)
        raw["latency"] = {"translate": [{"corpus": r.corpus, "ms": r.ms, "slowest": r.slowest} for r in lat],
                          "cold_start": [asdict(s) for s in starts], "imports": [asdict(i) for i in imports]}
    if "corpus" in args.only:
        corpus_runs = corpus_run.run_all([1, 2], log)
        report.show(out, corpus_run.corpus_table(corpus_runs), args.markdown)
        raw["corpus"] = [{"jobs": r.jobs, "cases": r.cases, "passed": r.passed, "wall_s": r.wall_s}
                         for r in corpus_runs]
    if "conversation" in args.only:
        times = conversation.time_turns(conversation.SIZES, 20 if args.quick else 60, log)
        report.show(out, conversation.turns_table(times), args.markdown)
        acts = conversation.act_scores(log)
        report.show(out, conversation.acts_table(acts), args.markdown)
        for folder in (conversation.HELDOUT, conversation.HELDOUT_CLASSES):
            held = conversation.heldout(log, folder)
            report.show(out, conversation.heldout_table(held), args.markdown)
        said = conversation.heldout_utterances(log)
        report.show(out, conversation.utterances_table(said), args.markdown)
        raw["conversation"] = {"turns": [{"steps": x.steps, "kind": x.kind, "ms": x.ms} for x in times],
                               "acts": acts.table, "heldout": held.results,
                               "heldout_utterances": said.by_category}
    if args.json is not None:
        args.json.write_text(json.dumps(raw, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
