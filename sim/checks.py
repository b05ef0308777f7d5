"""Statics that need a world: every landmark a program names must exist in it, and be reachable.

The language's checker knows which parameters name landmarks (the signature
marks them) but not the world; this adds the world's half, with a
did-you-mean from the world's names and aliases.
"""

from __future__ import annotations

from interpreter.ast import If, Program, calls
from interpreter.diagnostics import Diagnostic, Position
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
                position = source_map.argument(index, which, arg) if source_map and isinstance(value, str) else None
                if param.person and isinstance(value, str) and value.strip() and world.person(value) is None:
                    out.append(_unknown("person", f"no one called {value!r}", value, [p.name for p in world.people],
                                        world, position, vertex.id))
                if param.kind and isinstance(value, str) and not world.of_kind(value):
                    out.append(_unknown("kind", f"nothing of the kind {value!r}", value, world.categories(), world,
                                        position, vertex.id))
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


def _unknown(what: str, missing: str, value: str, known: list[str], world: World, position: Position | None,
             vertex: int) -> Diagnostic:
    """ "there is no one called 'Pryia' in the building world; did you mean 'Priya'?", with who (what) there is."""
    message = f"there is {missing} in the {world.name} world"
    suggestion = did_you_mean(value, known)
    message += f"; did you mean {suggestion!r}?" if suggestion else ""
    plural = {"person": "people", "kind": "kinds"}[what]
    return Diagnostic("error", f"world.unknown_{what}", message, position, vertex,
                      (f"{plural} in {world.name}: {', '.join(known) or 'none'}",))

