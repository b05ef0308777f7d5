"""Which act a turn is, given the task: the policy over the classifier's scores, the rules' shapes and the context.

The classifier (`graphbuilder.acts`) scores the words; `understand` reads their shape; this
weighs both against what the robot knows: whether a question is open, whether the builder
reads the words as steps, whether an action verb leads ("say hello" is an instruction, whatever
the classifier thinks), whether a saved task is named.  When it cannot tell, the act it
returns carries a low score and the session asks instead of acting.
"""

from __future__ import annotations

import re

from graphbuilder.acts import score_text
from graphbuilder.lexicon import lexicon
from graphbuilder.translate import Translation
from interpreter.ast import Do

from .answers import _answer_words
from .corrections import _is_direction, _quantity
from .references import read_reference
from .task import Open
from .task_files import SavedTask
from .teaching import META, RUN, Teaching, _has_verb, _only_stop, _read, _reads_as_steps
from .understand import (
    CORRECTION_CUE,
    QUERY,
    REPEAT,
    SURE,
    Edit,
    Reading,
    clean_name,
    correction_payload,
    means_nothing,
    read_shape,
    repeat_count,
    strip,
    without_politeness,
)

FINISHING = re.compile(r"[,;.]?\s*(?:and |then )?(?:that's it|that is it|that's all|that is all|that's everything|"
                       r"then we're done|and we're done|we're done|then you're done|and you're done|then stop there|"
                       r"and that's the task|that's the whole task|and done|then done)\W*$", re.IGNORECASE)


FORGET_TASK = re.compile(r"^(?P<verb>forget|delete|remove|erase|drop|get rid of|throw away)(?: about)? "
                         r"(?:(?:the|my|your|our) )?(?:(?P<kind>saved task|task|routine|saved routine) )?(?P<name>.+?)"
                         r"(?P<kind2> (?:task|routine))?(?: from (?:the|your|my) (?:library|memory|list|tasks))?$")


YES_NO = re.compile(r"^(?:y|n|yes|yeah|yep|yup|ya|sure|ok|okay|correct|right|exactly|absolutely|definitely|of course|"
                    r"affirmative|mhm|uh huh|no|nope|nah|not|never|negative|nay)\b")


UNFINISHED_EDIT = re.compile(r"^(?:change|replace|swap|switch|edit|modify|make|set|turn)\s+(?P<ref>(?:step|number)\s+"
                             r"\w+|the (?:\w+ )?(?:step|one|turn|move|photo|picture|wait|say)|it|that|this)"
                             r"(?:\s+(?:to|into|with|for|so that it is))?\s*$")


AMBIGUOUS_VERBS = {  # verbs that lead both instructions and session moves: which moves each can lead
    "take": {"undo"}, "go": {"run", "readback"}, "run": {"run"}, "back": {"undo"}, "start": {"restart", "run"},
    "stop": {"finish"}, "keep": {"save"}, "get": set(), "come": set(), "return": set(), "show": {"show", "readback"},
    "do": {"run", "repeat", "restart"}, "try": {"run"}}


RESTART = re.compile(r"\b(?:start|begin|do it|do everything|do the whole thing) (?:all )?(?:over|again|afresh|"
                     r"fresh|anew|"
                     r"from (?:scratch|the top|the beginning))\b|"
                     r"\b(?:do|try|teach you|learn) (?:something|anything) (?:else|different|new)\b|"
                     r"\b(?:a |another |some )?(?:new|different|fresh|another|next|second|other) (?:task|one|"
                     r"job|routine|"
                     r"lesson|thing)\b|\bfrom scratch\b|\bclean slate\b|\bwipe (?:it|everything|the slate)\b|"
                     r"\b(?:scrap|bin|ditch|delete|clear|forget|drop) (?:the whole|all of it|everything|it all|"
                     r"the lot)\b")


FINISH = re.compile(r"\b(?:that's|that is|that'll be|that will be|that'd be|that would be) (?:it|all|everything|"
                    r"the whole \w+|the lot|the end|enough)\b|\b(?:we're|we are|i'm|i am|you're|you are) "
                    r"(?:done|finished|"
                    r"all set|all done|through)\b|\bdone (?:with|for)\b|\bgot it all\b|\bnothing (?:more|else)\b|"
                    r"\bthe end\b|\ball done\b|^(?:ok |okay |right |and )?(?:done|finished|finish|fin)\W*$|"
                    r"\bno more steps\b|\bthat'll do\b|\bend of (?:the )?task\b|"
                    r"\b(?:task|lesson) (?:is )?(?:complete|over|done)\b")


def _blend(scores: dict[str, float], text: str, bare: str) -> dict[str, float]:
    """The classifier on the words as typed and without their fillers, averaged: either may be the clearer."""
    if not scores or bare == " ".join(text.lower().split()).strip(" .!?") or not bare:
        return scores
    other = score_text(bare)
    return {act: (value + other.get(act, 0.0)) / 2 for act, value in scores.items()}


def _verb_led(bare: str) -> bool:
    """The turn starts with an action verb the builder knows ("back up", "say hello", "take a photo")."""
    from graphbuilder.lexicon import lexicon

    lex = lexicon()
    bare = re.sub(r"^(?:(?:and|then|after that|after this|afterwards|next|finally|first|lastly|also|now|so)[, ]+)+",
                  "", bare)
    first = bare.split()[:1]
    if not first:
        return False
    w = first[0]
    return (lex.verb_kind(w) is not None or w in lex.photo_verbs or w == "face") and \
        w not in ("keep", "get", "hold", "stay", "look", "check", "come", "make", "return", "run", "do")


def _said_inside(name: str, translation: Translation) -> bool:
    p = translation.partial
    return p is not None and any(isinstance(v.content, Do) and v.content.action.name == "Say" and
                                 name in str(v.content.action.args[0]).lower() for v in p.vertices)


def _has_action(translation: Translation) -> bool:
    """Whether the words make a step that does something (not only a condition, or a value)."""
    from interpreter.ast import Do, DoUntil

    program = translation.partial
    return program is not None and any(isinstance(v.content, Do | DoUntil) for v in program.vertices)


def _only_goto(translation: Translation) -> bool:
    """ "start again" read as an instruction: nothing but a jump back to the start."""
    from interpreter.ast import Do, DoUntil, If

    program = translation.partial
    return program is not None and not any(isinstance(v.content, Do | DoUntil | If) for v in program.vertices)


def _leads_with_unable(translation: Translation, bare: str) -> bool:
    """ "now dance", "fly to the office": a verb the robot can't do (one the lexicon knows), said as an instruction."""
    from graphbuilder.lexicon import lexicon

    verbs = [h.parameter for h in translation.holes if h.kind == "unknown_verb" and h.parameter]
    first = bare.split()[:1]
    return bool(first) and first[0] in lexicon().unable and any(first == [v.split()[0]] for v in verbs if v)


class Policy(Teaching):
    """Which act a turn is, given the task (see the module)."""

    # -- understanding ---------------------------------------------------------------------------
    def _understand(self, text: str, translation: Translation, scores: dict[str, float]) -> Reading:
        bare = strip(text)
        scores = _blend(scores, text, bare)
        top, score = max(scores.items(), key=lambda kv: kv[1]) if scores else ("instruction", 0.0)
        shape, edit, _, name, _ = read_shape(text)
        if shape == "save":
            return Reading("save", 1.0, scores, name=name)
        change = any(h.parameter == "change" for h in translation.holes) and not re.search(r"\bsteps?\s+\d", bare)
        uses = translation.errand and translation.program is None and not change and \
            self._mentioned_task(bare, self._saved_names()) is not None  # "ask Priya …, then do kit round"
        if translation.errand and not uses and (change or not (shape and edit is not None and not self.task.empty)):
            return Reading("instruction", 1.0, scores)  # an errand, read whole (or asked about) by the builder
        unfinished = UNFINISHED_EDIT.match(bare)
        if unfinished and not self.task.empty:  # "change step 2 to": the new step is still to come
            return Reading("replace", 1.0, scores, edit=Edit("replace", unfinished.group("ref"), new=""))
        saved = self._saved_names()
        query = QUERY.match(re.sub(r"^(?:remind me|tell me|so|and|ok|okay|hey|wait|quick question)[,:] ", "", bare))
        asked = clean_name(re.sub(r"^(?:in|inside|of|about|on|for) ", "", query.group("name"))) if query else ""
        if query and asked in saved:
            return Reading("query_task", 1.0, scores, name=asked)
        forgotten = self._forgotten_task(bare, saved)
        if forgotten is not None:
            return Reading("forget_task", 1.0, scores, name=forgotten)
        mention = self._mentioned_task(bare, saved)
        if mention and _said_inside(mention, translation):
            mention = None  # "say patrol complete": the name is in the words to say, not a use of the task
        if mention and shape not in ("delete", "replace", "insert", "move"):
            return Reading("use_task", 1.0, scores, name=mention)
        if RESTART.search(text.lower()) and shape in ("", "delete") and not _reads_as_steps(translation):
            return Reading("restart", 0.9, scores)
        if shape and edit is not None and not self.task.empty and self._reference_names_a_step(edit):
            return Reading(shape, 1.0, scores, edit=edit)
        if bare in RUN:
            return Reading("run", 1.0, scores)
        if bare in ("undo", "undo that", "undo it", "undo last", "undo the last one"):
            return Reading("undo", 1.0, scores)
        hole = self.task.first_hole()
        steps = _reads_as_steps(translation) or _leads_with_unable(translation, bare)
        if top == "smalltalk" and without_politeness(text):
            inner = score_text(without_politeness(text))  # "done, thanks": the thanks is politeness around the act
            inner_top, inner_score = max(inner.items(), key=lambda kv: kv[1])
            if inner_top not in ("smalltalk", "not_instruction", "instruction", "answer") and inner_score >= 0.5:
                top, score = inner_top, inner_score
        strong = score >= 0.85
        led = (_verb_led(bare) or _verb_led(strip(translation.normalised))) and _reads_as_steps(translation) \
            and not shape
        if hole is not None:
            if shape or (top in META | {"smalltalk", "help"} and strong and not led):
                return Reading(shape if shape else top, score, scores, edit=edit)
            if top == "finish" and score >= SURE:
                return Reading("finish", score, scores)
            if top in ("undo", "restart") and score >= SURE and not self._fills(hole, text, translation):
                return Reading(top, score, scores)
            if hole.kind == "missing_parameter" and re.match(r"(?:if|whenever|unless|while|as long as)\b", bare) and \
                    _has_action(translation):
                return Reading("instruction", score, scores)  # "how far?" — "if you see the crate take a picture"
            return Reading("answer", score, scores, payload=text)
        clean = steps and not any(h.kind not in ("next_step",) for h in translation.holes)
        lower = text.lower()
        payload = correction_payload(text)
        cue = bool(CORRECTION_CUE.search(lower)) and not self.task.empty
        whole_step = cue and bool(re.match(r"^\W*(?:(?:oh|oops|hmm+|um+|uh+|wait)[, ]+)*(?:no+|nope|actually|sorry|"
                                           r"i meant|i mean|rather)\b", lower) or re.search(r"\binstead\W*$", lower))
        if re.fullmatch(r"(?:no+|nope|nah|no thanks|not really|no no|yes|yeah|yep|yup|sure|ok|okay)", bare):
            return Reading("no" if bare.startswith("n") else "yes", 1.0, scores)  # nothing asked: nothing to do
        if cue and (_quantity(payload) is not None or _is_direction(payload)):
            return Reading("correct", max(score, 0.6), scores, payload=payload)  # "make that 60 degrees", "no, left"
        if re.match(r"^undo\b", bare):
            return Reading("undo", 1.0, scores)
        if re.search(r"\bthank(?:s| you)(?: so much| very much)? again\b", lower):
            return Reading("smalltalk", 1.0, scores)
        if whole_step and not (top in META and score >= 0.5) and not RESTART.search(lower) and \
                not FINISH.search(lower) and payload and (_reads_as_steps(_read(payload, self.world)) or
                                                          self._landmark_in(payload) is not None):
            return Reading("correct", max(score, 0.6), scores, payload=payload)  # "no sorry, say good morning"
        if top in ("use_task", "query_task") and not name:  # a saved task's act, but no saved task is named
            top = "instruction" if steps else "not_instruction"
        if led and not whole_step and not (score >= 0.95 and top in AMBIGUOUS_VERBS.get(bare.split()[0], set())):
            return Reading("instruction", score, scores)  # "back up", "say hello": an action verb leads

        if top in ("delete", "replace", "insert", "move") and steps and not shape:
            return Reading("instruction", score, scores)  # an edit's act with no edit's shape, and it reads as steps
        if top in ("readback", "show") and re.search(r"\b(?:code|program|source|igl|syntax|raw)\b", lower) and \
                not clean:
            return Reading("show", score, scores)
        dropped = bool(re.search(r"\b(?:forget|scrap|ditch|bin|never ?mind)\b", lower))
        if RESTART.search(lower) and (not clean or (dropped and _only_goto(translation))):
            return Reading("restart", max(score, 0.8), scores)
        if FINISH.search(lower) and (not clean or _only_stop(translation)) and top not in ("run",):
            return Reading("finish", max(score, 0.8), scores)
        carrying = _leads_with_unable(translation, bare) and bare.split()[0] in lexicon().carry
        if _leads_with_unable(translation, bare) and not (top in ("readback", "show", "help", "query_task", "save")
                                                          and score >= 0.5 and not carrying) \
                and not (top in META and score >= 0.95):
            return Reading("instruction", score, scores)  # "jump": said as an instruction; the reply says I can't
        if top not in ("instruction", "answer", "correct", "no", "yes", "not_instruction") and \
                score >= (0.85 if clean else 0.5) and not (top == "repeat" and steps and not REPEAT.search(bare)):
            if top in ("delete", "replace", "insert", "move"):
                return Reading(top, score, scores, edit=edit if edit is not None and shape == top else None)
            if top == "repeat":
                return Reading("repeat", score, scores, count=repeat_count(bare))
            return Reading(top, score, scores, name=name)
        if cue and (not steps or top == "correct" or not _has_verb(payload) or whole_step):
            return Reading("correct", max(score, 0.6), scores, payload=payload)
        if top == "correct" and score >= SURE and not self.task.empty and not steps:
            return Reading("correct", score, scores, payload=correction_payload(text))
        if REPEAT.search(bare) and not steps and top not in ("use_task", "smalltalk") and \
                (top == "repeat" or len(bare.split()) <= 5):
            return Reading("repeat", max(score, 0.5), scores, count=repeat_count(bare))
        if steps and not _has_verb(bare) and (_quantity(bare) is not None or self._landmark_in(bare) is not None) and \
                top not in ("yes", "no", "smalltalk"):
            return Reading("answer", score, scores, payload=text)  # "four meters" with nothing asked: ask what for
        if steps:
            if top == "not_instruction" and score >= 0.5 and not clean:
                return Reading("not_instruction", score, scores)
            if _only_stop(translation):
                return Reading("finish", max(score, 0.6), scores)
            return Reading("instruction", score, scores)
        if top in ("delete", "replace", "insert", "move"):
            return Reading(top, score, scores, edit=edit if edit is not None and shape == top else None)
        if top in ("answer", "correct", "instruction") and not self.task.empty and translation.partial is None:
            return Reading("answer", score, scores, payload=correction_payload(text))
        if score < 0.35 and top not in ("not_instruction", "smalltalk", "help", "readback", "show", "yes", "no"):
            return Reading(top, score, scores, name=name)  # unsure: `_act` offers the readings back
        return Reading(top, score, scores, name=name)

    def _forgotten_task(self, bare: str, saved: dict[str, SavedTask]) -> str | None:
        """ "forget patrol", "delete the patrol task": the saved task to forget, or None.  Said without "task",
        only "forget" forgets a saved task, and not while the name also names a step of this task."""
        m = FORGET_TASK.match(bare)
        if m is None:
            return None
        name = m.group("name").strip()
        if name not in saved:
            return None
        if m.group("kind") or m.group("kind2"):
            return name
        if m.group("verb") != "forget":
            return None
        if not self.task.empty and self._names_steps(name, self._numbers()):
            return None  # "forget the photo" while the task takes one: that step goes, not a saved task
        return name

    def _fills(self, hole: Open, text: str, translation: Translation) -> bool:
        """Whether the words would answer the open question (tried on the side, nothing changes)."""
        if hole.kind == "missing_else":
            return means_nothing(text) or _reads_as_steps(translation)
        if hole.kind == "missing_parameter":
            words = self.task.origin.get(hole.vertex, "")
            answer = _answer_words(text)
            t = _read(f"{words} {answer}", self.world)
            return t.partial is not None and not any(h.kind == hole.kind and h.parameter == hole.parameter
                                                     for h in t.holes)
        if hole.kind == "unknown_landmark":
            return self._landmark_in(text) is not None
        return _reads_as_steps(translation)

    def _reference_names_a_step(self, edit: Edit) -> bool:
        if edit.verb == "insert" and not edit.new:
            return True  # "before the photo, face north": the split is found against the task
        if edit.verb == "insert" and edit.position == "start":
            return True
        ref = read_reference(edit.ref)
        return not ref.empty and ref.words != ("everything",)

