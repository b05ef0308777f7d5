"""Statics that need a world: every landmark a program names must exist in it, and be reachable.

The language's checker knows which parameters name landmarks (the signature
marks them) but not the world; this adds the world's half, with a
did-you-mean from the world's names and aliases.
"""

from __future__ import annotations

from interpreter.ast import If, Program, calls
from interpreter.diagnostics import Diagnostic
from interpreter.signature import Signature, did_you_mean
from interpreter.syntax import SourceMap

from .world import World


def landmark_diagnostics(program: Program, signature: Signature, world: World,
                         source_map: SourceMap | None = None) -> list[Diagnostic]:
    from .planner import PlanError, why_unreachable

    known = world.landmark_names()
    aliases = known + [a for item in (*world.landmarks, *world.doorways) for a in item.aliases]
    out: list[Diagnostic] = []
    for index, vertex in enumerate(program.vertices):
        content = vertex.content
        for which, call in enumerate(calls(content)):
            is_action = which == 0 and not isinstance(content, If)
            op = signature.action(call.name) if is_action else signature.condition(call.name)
            if op is None or len(op.params) != len(call.args):
                continue  # the language's checker reports these
            for arg, (value, param) in enumerate(zip(call.args, op.params, strict=True)):
                if param.person and isinstance(value, str) and value.strip() and world.person(value) is None:
                    people = [p.name for p in world.people]
                    message = f"there is no one called {value!r} in the {world.name} world"
                    suggestion = did_you_mean(value, people)
                    message += f"; did you mean {suggestion!r}?" if suggestion else ""
                    position = source_map.argument(index, which, arg) if source_map else None
                    out.append(Diagnostic("error", "world.unknown_person", message, position, vertex.id,
                                          (f"people in {world.name}: {', '.join(people) or 'nobody'}",)))
                if param.kind and isinstance(value, str) and not world.of_kind(value):
                    kinds = world.categories()
                    message = f"there is nothing of the kind {value!r} in the {world.name} world"
                    suggestion = did_you_mean(value, kinds)
                    message += f"; did you mean {suggestion!r}?" if suggestion else ""
                    position = source_map.argument(index, which, arg) if source_map else None
                    out.append(Diagnostic("error", "world.unknown_kind", message, position, vertex.id,
                                          (f"kinds in {world.name}: {', '.join(kinds)}",)))
                if not param.landmark or not isinstance(value, str):
                    continue
                if world.find(value) is not None:
                    if call.name == "Navigate":
                        try:
                            why = why_unreachable(world, value)
                        except PlanError as err:  # a floor too large to plan on, say
                            why = str(err)
                        if why:
                            position = source_map.argument(index, which, arg) if source_map else None
                            out.append(Diagnostic("warning", "world.unreachable",
                                                  f"I can't get to {value!r}: {why}", position, vertex.id))
                    continue
                message = f"there is no landmark {value!r} in the {world.name} world"
                suggestion = did_you_mean(value, aliases)
                if suggestion:
                    found = world.find(suggestion)
                    message += f"; did you mean {(found.name if found else suggestion)!r}?"
                position = source_map.argument(index, which, arg) if source_map else None
                out.append(Diagnostic("error", "world.unknown_landmark", message, position, vertex.id,
                                      (f"landmarks in {world.name}: {', '.join(known)}",)))
    return out
