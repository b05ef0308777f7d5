"""Statics that need a world: every landmark a program names must exist in it.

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
                if not param.landmark or not isinstance(value, str) or world.find(value) is not None:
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
