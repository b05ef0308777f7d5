"""`igl`: the command line, the project's composition root.

Each subcommand wires the layers it needs and imports them lazily, so that
`igl --help` stays instant.  Results go to stdout, diagnostics to stderr;
`-` reads a program from standard input everywhere a file is taken.

Exit codes: 0 success, 1 errors in the input, 2 usage.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from . import chat_command, corpus_command, run_command, translate_command

if TYPE_CHECKING:
    from interpreter.signature import Signature
    from interpreter.syntax import Parsed

EXAMPLES = {
    "check": "igl check corpus/programs/getcoffee.ig\n  cat prog.ig | igl check -",
    "fmt": "igl fmt --canonical corpus/programs/getcoffee.ig\n  igl fmt --check prog.ig   # exit 1 if not canonical",
    "graph": "igl graph --format dot corpus/programs/getcoffee.ig | dot -Tpng > g.png\n"
             "  igl graph --format mermaid prog.ig",
    "trace": "igl trace corpus/programs/getcoffee.ig --input 1,1,1",
    "schema": "igl schema > program.schema.json",
    "worlds": "igl worlds",
    "world": "igl world show office --png office-map.png\n  igl world show my-world.yaml",
    "run": run_command.EXAMPLE,
    "translate": translate_command.EXAMPLE,
    "chat": chat_command.EXAMPLE,
    "sessions": chat_command.EXAMPLES_SESSIONS,
    "corpus": corpus_command.EXAMPLE,
}


def _parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="igl",
        description="Teach a mobile robot a task by talking to it: the Instruction Graph Language tools.",
        epilog="examples:\n  " + "\n  ".join(EXAMPLES.values())
        + "\n\nRun 'igl COMMAND --help' for a command's options.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = top.add_subparsers(dest="command", metavar="COMMAND", required=True)

    def command(name: str, help_text: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help_text, description=help_text,
                              epilog=f"example:\n  {EXAMPLES[name]}",
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    p = command("check", "Check programs: syntax, validity, typing against the robot's signature, warnings.")
    p.add_argument("files", nargs="+", metavar="FILE", help="program files ('-' for stdin)")
    p.add_argument("--signature", metavar="FILE", help="a robot signature file (default: the TurtleBot)")
    p.add_argument("--json", action="store_true", help="print the diagnostics as one JSON object")
    p.add_argument("--world", metavar="WORLD", help="also check against a world (office, coffee, building, or a "
                                                    "world file): landmarks it has, places the robot can reach")
    p.set_defaults(run=_check)

    p = command("fmt", "Print a program in canonical form.")
    p.add_argument("file", metavar="FILE", help="program file ('-' for stdin)")
    p.add_argument("--canonical", action="store_true",
                   help="also renumber vertices 1..n depth-first from the start (then before else)")
    p.add_argument("--check", action="store_true",
                   help="print nothing; exit 1 if the file is not already in this form")
    p.set_defaults(run=_fmt)

    p = command("graph", "Export a program's graph as Graphviz DOT, Mermaid or JSON.")
    p.add_argument("file", metavar="FILE", help="program file ('-' for stdin)")
    p.add_argument("--format", choices=("dot", "mermaid", "json"), default="dot")
    p.set_defaults(run=_graph)

    p = command("trace", "Run the paper's abstract machine, printing each configuration and rule.")
    p.add_argument("file", metavar="FILE", help="program file ('-' for stdin)")
    p.add_argument("--input", default="", metavar="BITS",
                   help="the inputs I, e.g. 1,0,1 (also true/false, yes/no); a word is a result kept by "
                        "do a -> K (--input 'fruit,not here')")
    p.add_argument("--max-steps", type=run_command.count, default=10_000, metavar="N",
                   help="stop after N machine steps (a goto loop never ends on its own; 0 shows the start only; "
                        "default 10000)")
    p.set_defaults(run=_trace)

    p = command("schema", "Print the JSON Schema of a program's JSON form.")
    p.set_defaults(run=_schema)

    p = command("worlds", "List the built-in worlds: what each is for and what is in it.")
    p.set_defaults(run=_worlds)

    p = command("world", "Show a world: a top-down map picture and the table of landmarks the robot knows.")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    show = actions.add_parser("show", help="write the map as a PNG and print the landmarks",
                              description="Write a world's map as a PNG and print its landmarks.",
                              epilog=f"example:\n  {EXAMPLES['world']}",
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    show.add_argument("name", metavar="NAME", help="a built-in world (see 'igl worlds') or a world file")
    show.add_argument("--png", metavar="PATH", help="where to write the map (default: NAME-map.png here)")
    show.set_defaults(run=_world_show)

    run_command.register(command)
    translate_command.register(command)
    chat_command.register(command)
    corpus_command.register(command)
    return top


# -- helpers ---------------------------------------------------------------------
def _load(path: str) -> Parsed:
    from interpreter.syntax import parse_source, read_text

    name = "<stdin>" if path == "-" else path
    return parse_source(read_text(path), name)


def _signature(path: str | None) -> Signature:
    from interpreter.signature import load_signature, turtlebot

    return load_signature(path) if path else turtlebot()


def _valid_or_exit(parsed: Parsed) -> None:
    from interpreter.diagnostics import IGLError
    from interpreter.statics import valid

    errors = valid(parsed.program, parsed.source_map)
    if errors:
        raise IGLError(errors, parsed.text, parsed.filename)


# -- commands --------------------------------------------------------------------
def _check(args: argparse.Namespace) -> int:
    from interpreter.diagnostics import IGLError
    from interpreter.statics import check

    signature = _signature(args.signature)
    world = None
    if args.world:
        from sim.world import load_world

        world = load_world(args.world)
    failed = False
    report: dict[str, object] = {}
    for path in args.files:
        try:
            parsed = _load(path)
        except IGLError as err:
            failed = True
            report[path] = {"ok": False, "diagnostics": [d.to_dict() for d in err.diagnostics]}
            if not args.json:
                print(err.render(), file=sys.stderr)
            continue
        except OSError as err:  # a folder, a missing or unreadable file: said, and the other files still checked
            from interpreter.files import problem

            failed = True
            message = problem(err)
            report[path] = {"ok": False, "diagnostics": [{"severity": "error", "code": "file.unreadable",
                                                          "message": message, "line": None, "column": None,
                                                          "vertex": None}]}
            if not args.json:
                print(f"igl check: {message}", file=sys.stderr)
            continue
        result = check(parsed.program, signature, parsed.source_map)
        if world is not None:
            from sim.checks import landmark_diagnostics

            result.diagnostics.extend(landmark_diagnostics(parsed.program, signature, world, parsed.source_map))
        failed |= not result.ok
        report[path] = {"ok": result.ok, "vertices": len(parsed.program),
                        "diagnostics": [d.to_dict() for d in result.diagnostics]}
        if args.json:
            continue
        for d in result.diagnostics:
            print(d.render(parsed.text, parsed.filename), file=sys.stderr)
        if result.ok:
            extra = f", {len(result.warnings)} warning(s)" if result.warnings else ""
            print(f"{parsed.filename}: ok ({len(parsed.program)} vertices{extra})")
        else:
            print(f"{parsed.filename}: {len(result.errors)} error(s)", file=sys.stderr)
    if args.json:
        print(json.dumps(report, indent=2))
    return 1 if failed else 0


def _fmt(args: argparse.Namespace) -> int:
    from interpreter.comments import comments_of
    from interpreter.printer import print_program, relabel, renumbering

    parsed = _load(args.file)
    program = parsed.program
    comments = comments_of(parsed.text, parsed.source_map)  # kept: a comment is the author's, not the layout's
    if args.canonical:
        _valid_or_exit(parsed)
        new_id = renumbering(program)
        program = relabel(program, new_id)
        index_of = {new_id[v.id]: i for i, v in enumerate(parsed.program.vertices)}
        comments = comments.reordered([index_of[v.id] for v in program.vertices])
    text = print_program(program, comments)
    if args.check:
        if text != parsed.text:
            print(f"{parsed.filename}: not in {'canonical' if args.canonical else 'standard'} form "
                  f"(run: igl fmt{' --canonical' if args.canonical else ''} {args.file})", file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(text)
    return 0


def _graph(args: argparse.Namespace) -> int:
    from interpreter import exports

    parsed = _load(args.file)
    _valid_or_exit(parsed)
    name = Path(parsed.filename).stem
    out = {"dot": lambda: exports.to_dot(parsed.program, name),
           "mermaid": lambda: exports.to_mermaid(parsed.program),
           "json": lambda: exports.to_json_graph(parsed.program)}[args.format]()
    sys.stdout.write(out)
    return 0


def _inputs(text: str, words: bool = False) -> list[bool | str]:
    """`1,0,yes` as booleans; with `words` (the program keeps results), any other word ("fruit", "not here")
    is a result a keep vertex takes as it is (a keep takes a yes/no reading as "yes"/"no" too)."""
    truthy = {"1", "t", "true", "y", "yes"}
    falsy = {"0", "f", "false", "n", "no"}
    values: list[bool | str] = []
    for i, word in enumerate(w.strip() for w in text.split(",")):
        if not word:
            continue
        if word.lower() in truthy:
            values.append(True)
        elif word.lower() in falsy:
            values.append(False)
        elif words:
            values.append(word)
        else:
            raise _Usage(f"--input: item {i + 1} is {word!r}; use 1/0, true/false or yes/no (a word is a result "
                         "to keep, and this program keeps none)")
    return values


def _trace(args: argparse.Namespace) -> int:
    from interpreter.dynamics import Config, Machine, as_dict
    from interpreter.printer import format_call, format_content

    parsed = _load(args.file)
    _valid_or_exit(parsed)
    machine = Machine(parsed.program)
    keeps = any(getattr(v.content, "keep", None) is not None for v in parsed.program.vertices)
    config = machine.initial(_inputs(args.input, words=keeps))

    def show(c: Config) -> str:
        rest = "".join(("1" if b else "0") if isinstance(b, bool) else f"[{b}]" for b in c.remaining)
        actions = c.done(limit=5)
        done = ", ".join(format_call(a) for a in actions[:4]) + (", …" if len(actions) > 4 else "")
        memory = as_dict(c.memory)
        kept = ", M=[" + ", ".join(f"{k}={v}" for k, v in memory.items()) + "]" if memory else ""
        return f"({c.vertex}, I=[{rest}], O=[{done}]{kept})  {c.vertex}: {format_content(machine.contents[c.vertex])}"

    print(show(config))
    count = 0
    for step in machine.run(config, args.max_steps):
        count += 1
        print(f"  --{step.rule}-->")
        print(show(step.config))
        config = step.config
    if machine.terminated(config):
        print(f"terminated at step {config.vertex} after {count} machine steps")
    elif machine.waiting(config):
        print(f"waiting at step {config.vertex} after {count} machine steps: no input left for its condition")
    elif count < args.max_steps:
        print(f"stuck at step {config.vertex} after {count} machine steps: it tests a key nothing has kept "
              "(igl check says where)")
    else:
        print(f"stopped after {count} machine steps (--max-steps) at step {config.vertex}")
    return 0


def _schema(args: argparse.Namespace) -> int:
    from interpreter.ast import json_schema

    print(json_schema())
    return 0


def _worlds(args: argparse.Namespace) -> int:
    from sim.world import Body, Marker, Place, load_world, world_names

    for name in world_names():
        world = load_world(name)
        (x0, y0), (x1, y1) = world.floor.min, world.floor.max
        counts = [(sum(isinstance(lm, k) for lm in world.landmarks), one, many)
                  for k, one, many in ((Body, "body", "bodies"), (Marker, "marker", "markers"),
                                       (Place, "place", "places"))]
        counts.append((len(world.doorways), "doorway", "doorways"))
        parts = [f"{n} {one if n == 1 else many}" for n, one, many in counts]
        print(f"{name}: {x1 - x0:g} x {y1 - y0:g} m; {len(world.landmarks)} landmarks "
              f"({', '.join(parts[:3])}), {parts[3]}")
        print(f"    {world.description}")
    return 0


def _world_show(args: argparse.Namespace) -> int:
    import re

    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    from interpreter.files import overwrite_problem, writing
    from interpreter.syntax import visible
    from sim.map import draw_map, landmark_table
    from sim.world import load_world, world_path

    world = load_world(args.name)
    stem = re.sub(r"[^\w.-]+", "-", world.name)  # a world's name may hold spaces; a file name should not
    target = args.png or f"{stem}-map.png"
    refused = overwrite_problem(target, [("world file", world_path(args.name))])
    if refused is not None:
        raise _Usage(f"--png {target}: {refused}")
    with writing(target):
        png = draw_map(world, target)
    print(f"wrote {visible(str(png))}")
    name, description = visible(world.name), visible(world.description)
    table = Table(title=f"{name}: {description}" if description else name)
    for column in ("name", "kind", "shape", "colour", "position", "aliases"):
        table.add_column(column, overflow="fold")
    items = {item.name: item for item in (*world.landmarks, *world.doorways)}
    for row in landmark_table(world):
        item = items[row["name"]]
        colour = Text(visible(row["colour"]))
        if row["colour"] and hasattr(item, "rgb"):
            r, g, b = (round(255 * c) for c in item.rgb)
            colour = Text("■ ", style=f"rgb({r},{g},{b})") + colour
        x, y = row["position"]
        table.add_row(*(Text(visible(str(row[k]))) for k in ("name", "kind", "shape")), colour, f"({x:g}, {y:g})",
                      Text(visible(", ".join(row["aliases"]))))
    Console(width=None if sys.stdout.isatty() else 140).print(table)
    return 0


class _Usage(Exception):
    pass


def _plain_warnings() -> None:
    """A warning is one line for a person ("igl: could not spawn the viewer …"), not a source path and line."""
    import warnings

    def shown(message: Warning | str, category: type[Warning], filename: str, lineno: int,
              file: object = None, line: str | None = None) -> None:
        from interpreter.syntax import visible

        print(f"igl: {visible(str(message))}", file=sys.stderr)

    warnings.showwarning = shown


def main(argv: Sequence[str] | None = None) -> int:
    from interpreter.diagnostics import IGLError
    from interpreter.files import problem
    from interpreter.signature import SignatureError
    from interpreter.syntax import visible
    from sim.world import WorldError

    parser = _parser()
    args = parser.parse_args(argv)
    _plain_warnings()
    try:
        code: int = args.run(args)
        return code
    except IGLError as err:
        print(err.render(), file=sys.stderr)
        return 1
    except SignatureError as err:
        print(f"igl: {visible(str(err))}", file=sys.stderr)
        return 1
    except RuntimeError as err:
        from graphbuilder.pipeline import ModelMissing

        if not isinstance(err, ModelMissing):
            raise
        print(f"igl: {err}", file=sys.stderr)
        return 1
    except WorldError as err:  # a broken world file: the file, the field, the reason
        print(f"igl: {visible(str(err))}", file=sys.stderr)
        return 1
    except OSError as err:
        if isinstance(err, BrokenPipeError):  # `igl graph big.ig | head`
            return 0
        print(f"igl: {visible(problem(err))}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # Ctrl-C before a command had its own handler (start-up, a prompt): no traceback
        print("igl: interrupted", file=sys.stderr)
        return 130
    except _Usage as err:
        parser.exit(2, f"igl {args.command}: {err}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
