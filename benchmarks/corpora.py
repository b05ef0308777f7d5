"""The graph builder (issue 4) on real speech: coverage of whole corpora, latency, cold start.

Two parts of `python -m benchmarks`:

* **corpora**: every line of the three corpora in `../shared/corpora` (SCOUT's `utterance` column,
  HuRIC's `command`, SAIL's sentences) goes through `igl translate --jsonl -` in a subprocess, one
  utterance a line on stdin, exactly as the issue asks a corpus to be measured.  Characters that
  could end a line early (`\\r`, `\\n`, `\\v`, `\\f`, the Unicode line and paragraph separators, ...)
  and tabs are replaced by spaces first, and the run fails unless exactly one JSON object comes back
  per line sent.  Counted per corpus: complete, needs_clarification, not_understood and error
  (the builder raised; the target is zero), complete programs that do not parse or check against the
  TurtleBot, wall time of the whole process (model loading included) and lines a second.  Samples of
  each status go to a Markdown file under /tmp for reading (every answer beside it, as JSON lines), never
  into the repository.
* **latency**: in this process, after the pipeline is loaded and warmed up, each `translate` call on
  a seeded sample of real lines is timed alone (p50, p90, p99, max); then the cold start of
  `igl translate "turn left"` as a whole process (median of 5) against its parts: the interpreter
  alone, `import spacy`, `spacy.load` of the model, importing the builder, loading its pipeline; and
  one `python -X importtime` run of the command for the heaviest imports.

The corpora are evaluation data: read in place, never copied into the repository.
"""

from __future__ import annotations

import csv
import json
import random
import statistics
import subprocess
import sys
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .report import Table

ROOT = Path(__file__).resolve().parent.parent
CORPORA = ROOT.parent / "shared" / "corpora"
SAMPLES = Path("/tmp/igl-bench/corpora-samples.md")
STATUSES = ("complete", "needs_clarification", "not_understood", "error")
SEED = 4
TARGET_P50_MS = 10.0
TARGET_P99_MS = 50.0
TARGET_COLD_S = 1.5
LINE_BREAKS = "\r\n\v\f\x1c\x1d\x1e\x85\u2028\u2029\t"
"""What `str.splitlines` or a universal-newline reader could split on (and tabs, the TSV separator)."""
_TO_SPACE = {ord(ch): " " for ch in LINE_BREAKS}


@dataclass(frozen=True)
class Corpus:
    name: str
    lines: list[str]
    weights: list[int]  # how often each line was spoken (SCOUT's `count`); 1 elsewhere


def _tsv(path: Path, column: str, weight: str | None = None) -> tuple[list[str], list[int]]:
    with path.open(encoding="utf-8", newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
    return [r[column] for r in rows], [int(r[weight]) if weight else 1 for r in rows]


def available(root: Path = CORPORA) -> bool:
    return all((root / p).is_file() for p in ("scout/commander_utterances.tsv", "huric/en_commands.tsv",
                                              "sail/sentences.txt"))


def load(root: Path = CORPORA) -> list[Corpus]:
    """The three corpora, every line, in file order."""
    scout, counts = _tsv(root / "scout" / "commander_utterances.tsv", "utterance", "count")
    huric, ones = _tsv(root / "huric" / "en_commands.tsv", "command")
    sail = (root / "sail" / "sentences.txt").read_text(encoding="utf-8").split("\n")
    if sail and sail[-1] == "":
        sail.pop()
    return [Corpus("SCOUT", scout, counts), Corpus("HuRIC", huric, ones), Corpus("SAIL", sail, [1] * len(sail))]


def sample(corpus: Corpus, n: int | None, seed: int = SEED) -> Corpus:
    """`n` lines drawn without replacement (seeded), in file order; the whole corpus when n is None or larger."""
    if n is None or n >= len(corpus.lines):
        return corpus
    keep = sorted(random.Random(f"{seed}:{corpus.name}").sample(range(len(corpus.lines)), n))
    return Corpus(corpus.name, [corpus.lines[i] for i in keep], [corpus.weights[i] for i in keep])


def protocol_line(text: str) -> str:
    """`text` as one line of the `--jsonl` protocol: nothing in it can end the line early."""
    return text.translate(_TO_SPACE)


def igl_command() -> list[str]:
    """`igl` beside this interpreter (the venv's script), or the same entry point through `-m`."""
    script = Path(sys.executable).parent / "igl"
    return [str(script)] if script.is_file() else [sys.executable, "-m", "dialogue.cli"]


def translate_jsonl(lines: Sequence[str], extra: Sequence[str] = ()) -> tuple[list[dict[str, Any]], float, str]:
    """Run `igl translate --jsonl -` over `lines`: (one JSON object a line, wall seconds, stderr)."""
    payload = "".join(protocol_line(line) + "\n" for line in lines).encode("utf-8")
    start = time.perf_counter()
    done = subprocess.run([*igl_command(), "translate", "--jsonl", "-", *extra], input=payload,
                          capture_output=True, cwd=ROOT, check=False)
    wall = time.perf_counter() - start
    stderr = done.stderr.decode("utf-8", "replace")
    out = done.stdout.decode("utf-8", "replace").split("\n")  # not splitlines: U+2028 may sit inside a JSON string
    if out and out[-1] == "":
        out.pop()
    if done.returncode != 0 or len(out) != len(lines):
        raise RuntimeError(f"igl translate --jsonl - exited {done.returncode} with {len(out)} lines of output for "
                           f"{len(lines)} lines of input; stderr ends: {stderr[-2000:]}")
    results: list[dict[str, Any]] = []
    for number, text in enumerate(out, start=1):
        try:
            obj = json.loads(text)
        except json.JSONDecodeError as err:
            obj = {"status": "error", "line": number, "error": f"output is not JSON: {err}: {text[:200]!r}"}
        results.append(obj if isinstance(obj, dict) else {"status": "error", "line": number, "error": repr(obj)})
    return results, wall, stderr


def program_problems(text: str) -> list[str]:
    """What is wrong with a complete program's text: it must parse and check against the TurtleBot."""
    from interpreter.diagnostics import IGLError
    from interpreter.signature import turtlebot
    from interpreter.statics import check
    from interpreter.syntax import parse

    try:
        program = parse(text)
    except IGLError as err:
        return [f"does not parse: {err}"]
    return [d.message for d in check(program, turtlebot()).errors]


# -- corpora -----------------------------------------------------------------------------
@dataclass
class CorpusRun:
    corpus: Corpus
    results: list[dict[str, Any]]
    wall_s: float
    corpus_lines: int  # lines in the whole corpus (more than were run when sampled)
    counts: Counter[str] = field(default_factory=Counter)
    spoken: Counter[str] = field(default_factory=Counter)  # weighted by how often each line was spoken
    invalid: list[tuple[int, list[str]]] = field(default_factory=list)  # complete programs that fail the statics

    @property
    def lines_per_s(self) -> float:
        return len(self.results) / self.wall_s


def run_corpus(corpus: Corpus, corpus_lines: int | None = None) -> CorpusRun:
    results, wall, _ = translate_jsonl(corpus.lines)
    run = CorpusRun(corpus, results, wall, corpus_lines or len(corpus.lines))
    for i, (r, w) in enumerate(zip(results, corpus.weights, strict=True)):
        status = r.get("status") if r.get("status") in STATUSES else "error"
        run.counts[str(status)] += 1
        run.spoken[str(status)] += w
        if status == "complete":
            bad = program_problems(str(r.get("program") or ""))
            if bad:
                run.invalid.append((i, bad))
    return run


def run_all(quick_lines: int | None, log: Callable[[str], None], samples: Path = SAMPLES,
            per_status: int = 15) -> list[CorpusRun]:
    if not available():
        raise SystemExit(f"the corpora are not in {CORPORA} (see its README.md); nothing to measure")
    runs = []
    for corpus in load():
        part = sample(corpus, quick_lines)
        log(f"corpora: {part.name}, {len(part.lines):,} lines through igl translate --jsonl -")
        run = run_corpus(part, len(corpus.lines))
        log(f"  {run.wall_s:.1f} s, {dict(run.counts)}")
        runs.append(run)
    write_samples(runs, samples, per_status)
    answers = samples.with_name("corpora-answers.jsonl")
    with answers.open("w", encoding="utf-8") as f:
        for run in runs:
            for line, weight, result in zip(run.corpus.lines, run.corpus.weights, run.results, strict=True):
                f.write(json.dumps({"corpus": run.corpus.name, "text": line, "count": weight, **result},
                                   ensure_ascii=False) + "\n")
    log(f"corpora: samples of each status in {samples}, every answer in {answers}")
    return runs


def _pct(n: int, total: int) -> str:
    return f"{n:,} ({100 * n / total:.1f}%)" if total else "-"


def corpora_table(runs: Sequence[CorpusRun]) -> Table:
    sampled = any(len(r.results) < r.corpus_lines for r in runs)
    t = Table("Corpora through `igl translate --jsonl -` ("
              + ("a seeded sample of each" if sampled else "every line") + "; status counts)",
              ["corpus", "lines", "complete", "needs clarification", "not understood", "error",
               "complete but fails check", "wall s", "lines / s"], right=set(range(1, 9)))
    for r in runs:
        n = len(r.results)
        t.add(r.corpus.name, f"{n:,}", *(_pct(r.counts[s], n) for s in STATUSES), f"{len(r.invalid):,}",
              f"{r.wall_s:.1f}", f"{r.lines_per_s:,.0f}")
    for r in runs:
        spoken = sum(r.corpus.weights)
        if spoken != len(r.results):
            t.add(f"{r.corpus.name}, as spoken (lines x count)", f"{spoken:,}",
                  *(_pct(r.spoken[s], spoken) for s in STATUSES), "", "", "")
    t.note = ("One `igl translate --jsonl -` process a corpus; wall time is the whole process, loading the model "
              "(about 2 s: see the cold start) included. error = the builder raised on the line (reported as an "
              "error object); 'complete but fails check' = a complete program whose text does not parse or has "
              "errors under `statics.check` with the TurtleBot signature. The 'as spoken' row weights each "
              "distinct SCOUT line by how often it was said.")
    return t


def write_samples(runs: Sequence[CorpusRun], path: Path, per_status: int) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    out = ["# Samples of `igl translate --jsonl -` answers on the corpora", "",
           f"{per_status} random lines (seed {SEED}) of each status in each corpus. Not for the repository.", ""]
    for run in runs:
        by_status: dict[str, list[int]] = {s: [] for s in STATUSES}
        for i, r in enumerate(run.results):
            by_status[str(r.get("status")) if r.get("status") in STATUSES else "error"].append(i)
        for status in STATUSES:
            chosen = by_status[status]
            if not chosen:
                continue
            rng = random.Random(f"{SEED}:{run.corpus.name}:{status}")
            picked = sorted(rng.sample(chosen, min(per_status, len(chosen))))
            out += [f"## {run.corpus.name}: {status} ({len(chosen):,} lines, {len(picked)} shown)", ""]
            for i in picked:
                r = run.results[i]
                out.append(f"- `{run.corpus.lines[i]}`")
                if r.get("program"):
                    out += ["  ```", *("  " + p for p in str(r["program"]).rstrip("\n").split("\n")), "  ```"]
                out += [f"  - ? {q}" for q in r.get("questions") or []]
                out += [f"  - assumed: {a}" for a in r.get("assumptions") or []]
                if r.get("error"):
                    out.append(f"  - ERROR: {r['error']}")
            out.append("")
        if run.invalid:
            out += [f"## {run.corpus.name}: complete programs that fail the statics ({len(run.invalid)})", ""]
            for i, bad in run.invalid[:per_status]:
                out.append(f"- `{run.corpus.lines[i]}`: {'; '.join(bad)}")
            out.append("")
    path.write_text("\n".join(out), encoding="utf-8")


# -- latency -----------------------------------------------------------------------------
@dataclass
class Latency:
    corpus: str
    lines: int
    ms: list[float]  # one per line, sorted
    slowest: list[tuple[float, str]]
    failed: int = 0  # calls that raised

    def pct(self, q: float) -> float:
        """The q-quantile (0..1), nearest rank."""
        return self.ms[min(len(self.ms) - 1, max(0, round(q * len(self.ms)) - 1))]


def latencies(sizes: dict[str, int | None], log: Callable[[str], None]) -> list[Latency]:
    """Per-call `translate` latency over seeded samples of each corpus, the model loaded and warmed up."""
    from graphbuilder.translate import translate

    t0 = time.perf_counter()
    translate("turn left")
    log(f"latency: pipeline loaded and first call in {time.perf_counter() - t0:.2f} s")
    for text in ("go forward five feet then take a picture", "okay", "turn right ninety degrees"):
        translate(text)
    out = []
    for corpus in load():
        if corpus.name not in sizes:
            continue
        part = sample(corpus, sizes[corpus.name], seed=SEED + 1)
        log(f"latency: {corpus.name}, {len(part.lines):,} calls")
        timed: list[tuple[float, str]] = []
        failed = 0
        for line in part.lines:
            start = time.perf_counter_ns()
            try:
                translate(line)
            except Exception:  # counted here, examined by the corpora part and the tests; still timed
                failed += 1
            timed.append(((time.perf_counter_ns() - start) / 1e6, line))
        timed.sort()
        out.append(Latency(corpus.name, len(timed), [ms for ms, _ in timed], timed[-5:][::-1], failed))
    return out


def latency_table(results: Sequence[Latency]) -> Table:
    t = Table(f"`translate` latency per utterance, model loaded (targets p50 ≤ {TARGET_P50_MS:g} ms, "
              f"p99 ≤ {TARGET_P99_MS:g} ms)",
              ["corpus sample", "calls", "raised", "mean ms", "p50 ms", "p90 ms", "p99 ms", "max ms",
               "targets met"], right=set(range(1, 8)))
    for r in results:
        met = r.pct(0.5) <= TARGET_P50_MS and r.pct(0.99) <= TARGET_P99_MS
        t.add(r.corpus, f"{r.lines:,}", str(r.failed), f"{statistics.fmean(r.ms):.2f}", f"{r.pct(0.5):.2f}",
              f"{r.pct(0.9):.2f}", f"{r.pct(0.99):.2f}", f"{r.ms[-1]:.1f}", "yes" if met else "NO")
    t.note = ("In-process `graphbuilder.translate.translate(line)`, each call timed alone with "
              "`time.perf_counter_ns`, after loading the pipeline and four warm-up calls; seeded random samples "
              "of the corpora's distinct lines, in file order. Percentiles are nearest-rank.")
    return t


@dataclass
class Start:
    name: str
    argv: list[str]
    runs_s: list[float]

    @property
    def median_s(self) -> float:
        return statistics.median(self.runs_s)


def _python_c(code: str) -> list[str]:
    return [sys.executable, "-c", code]


def cold_start_cases() -> list[tuple[str, list[str]]]:
    from graphbuilder.pipeline import MODEL

    return [
        ("python -c pass (the interpreter alone)", _python_c("pass")),
        ("python -c 'import spacy'", _python_c("import spacy")),
        (f"python -c 'import spacy; spacy.load(\"{MODEL}\", exclude=[\"ner\"])'",
         _python_c(f"import spacy; spacy.load({MODEL!r}, exclude=['ner'])")),
        ("python -c 'import graphbuilder.translate'", _python_c("import graphbuilder.translate")),
        ("python -c 'from graphbuilder.pipeline import load_pipeline; load_pipeline()'",
         _python_c("from graphbuilder.pipeline import load_pipeline; load_pipeline()")),
        ("igl --help", [*igl_command(), "--help"]),
        ('igl translate "turn left"', [*igl_command(), "translate", "turn left"]),
    ]


def cold_starts(repeat: int, log: Callable[[str], None]) -> list[Start]:
    out = []
    for name, argv in cold_start_cases():
        runs = []
        for _ in range(repeat):
            start = time.perf_counter()
            done = subprocess.run(argv, capture_output=True, cwd=ROOT, check=False)
            runs.append(time.perf_counter() - start)
            if done.returncode != 0:
                raise RuntimeError(f"{name} exited {done.returncode}: {done.stderr.decode('utf-8', 'replace')[-500:]}")
        log(f"cold start: {name}: median {statistics.median(runs):.2f} s")
        out.append(Start(name, argv, runs))
    return out


def cold_table(starts: Sequence[Start]) -> Table:
    t = Table(f"Cold start as a whole process (target `igl translate \"turn left\"` ≤ {TARGET_COLD_S:g} s)",
              ["command", "median s", "min s", "max s", "runs"], right={1, 2, 3, 4})
    for s in starts:
        t.add(f"`{s.name}`", f"{s.median_s:.2f}", f"{min(s.runs_s):.2f}", f"{max(s.runs_s):.2f}", str(len(s.runs_s)))
    last = starts[-1] if starts else None
    if last is not None:
        t.note = (f"Wall time of `subprocess.run` from the benchmark, one run after another; "
                  f"target met: {'yes' if last.median_s <= TARGET_COLD_S else 'NO'}. Every row but the first "
                  "includes the interpreter's own start.")
    return t


@dataclass(frozen=True)
class Import:
    module: str
    self_us: int
    cumulative_us: int
    depth: int


def import_times() -> list[Import]:
    """One `python -X importtime` run of `igl translate "turn left"`, every import it reports."""
    done = subprocess.run([sys.executable, "-X", "importtime", "-c",
                           "import sys; from dialogue.cli import main; "
                           "sys.argv = ['igl', 'translate', 'turn left']; main()"],
                          capture_output=True, cwd=ROOT, check=False)
    out = []
    for line in done.stderr.decode("utf-8", "replace").splitlines():
        if not line.startswith("import time:") or "self [us]" in line:
            continue
        self_us, cumulative_us, name = line.removeprefix("import time:").split("|", 2)
        stripped = name.lstrip()
        out.append(Import(stripped, int(self_us), int(cumulative_us), (len(name) - len(stripped) - 1) // 2))
    return out


def _importer(imports: Sequence[Import], i: int) -> str:
    """The top-level package whose import (transitively) pulled in imports[i]: importtime lists children first."""
    own = imports[i].module.split(".")[0]
    depth = imports[i].depth
    for later in imports[i + 1:]:
        if later.depth < depth:
            depth = later.depth
            root = later.module.split(".")[0]
            if root != own:
                return root
    return "-"


def import_table(imports: Sequence[Import], top: int = 12) -> Table:
    t = Table(f"Heaviest packages imported by `igl translate \"turn left\"` (`python -X importtime`, one run, "
              f"top {top} by cumulative time)",
              ["package", "cumulative ms", "self ms", "imported by"], right={1, 2})
    packages = sorted((i for i, m in enumerate(imports) if "." not in m.module),
                      key=lambda i: -imports[i].cumulative_us)
    for i in packages[:top]:
        m = imports[i]
        t.add(f"`{m.module}`", f"{m.cumulative_us / 1000:.0f}", f"{m.self_us / 1000:.1f}", f"`{_importer(imports, i)}`")
    total = sum(m.cumulative_us for m in imports if m.depth == 0)
    heavy_self = sorted(imports, key=lambda m: -m.self_us)[:5]
    t.note = (f"All imports together: {total / 1000:.0f} ms (importtime itself adds some overhead). A package's "
              "cumulative time includes the packages it imports (thinc's is inside spacy's). Largest self times: "
              + ", ".join(f"`{m.module}` {m.self_us / 1000:.0f} ms" for m in heavy_self) + ".")
    return t
