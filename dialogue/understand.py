"""What a turn is, as language: the dialogue act and its arguments (which step, what new words, where).

Rasa's split, kept small: this module reads a turn (the classifier's scores from the
pipeline, and rules over the words for what a classifier cannot give: the step a phrase
points at, the new step, before or after); `session.py` holds the task and decides.  The
rules read the *shape* of a turn ("VERB REF for NEW", "before REF, NEW", "NEW, not OLD"),
not lists of whole sentences, so a rewording with other words in the slots still reads.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

# Acts that change the task: below this confidence, with no rule to back it, the chat asks first.
DESTRUCTIVE = {"undo", "delete", "replace", "insert", "move", "restart", "correct"}
SURE = 0.6

LEADING = re.compile(r"^(?:(?:uh+|um+|uhm|er+m?|hmm+|mm+|ok(?:ay)?|so|well|right(?=,)|alright|all right|hey|oh|like|"
                     r"yeah|please|robot|and|now|just|then|would you mind|do you mind|can you|could you|would "
                     r"you|will you|"
                     r"could you please|can you please|i want you to|i'd like you to|i need you to|let's|"
                     r"go ahead and|ok so|okay so)\b[\s,]*)+")
TRAILING = re.compile(r"(?:[\s,]*\b(?:please|thanks|thank you|cheers|ta|mate|for me|if you can|if you could|"
                      r"if you don't mind|would you|ok|okay|then)\b)+[\s.!?]*$|[\s.!?]+$")
POSITION = r"(?P<pos>before|after|ahead of|in front of|prior to|following|right after|right before|just after|" \
           r"just before|between)"
NUMBER_WORDS = {"once": 1, "twice": 2, "thrice": 3, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
                "seven": 7, "eight": 8, "nine": 9, "ten": 10, "a couple": 2, "couple": 2, "a few": 3}
NOTHING = re.compile(r"^(?:no+|nope|nah|nothing|none|no thanks|nothing at all|nothing special|nothing else|"
                     r"just (?:carry on|continue|go on|keep going|move on|skip it)|carry on|continue|keep going|"
                     r"go on|move on|skip(?: it| that)?|never ?mind|do nothing|don't do anything|nothing,? just .*|"
                     r"nah,? .*|no,? (?:just )?(?:carry on|continue|keep going|nothing).*|"
                     r"(?:just )?(?:carry|go) on (?:as (?:normal|usual|before)|with the (?:rest|task))|"
                     r"(?:just )?ignore (?:it|that)|leave it|nothing (?:then|really|needed)|as (?:normal|usual))$")


DISCOURSE = re.compile(r"^(?:(?:actually|hang on|hold on|hmm+|oops|whoops|never ?mind|would you mind|do you mind|"
                       r"on second thoughts?|thinking about it|come to think of it|oh|ah|ugh|hey|wait a (?:sec|second|"
                       r"moment|minute)|you know what|i (?:forgot|missed) (?:something|one thing)|one more thing|"
                       r"i think|i guess|i reckon|honestly|also|sorry|anyway|anyways|good|great)\b[\s,:;.!-]*)+")
INNER_FILLER = re.compile(r",?\s*\b(?:um+|uh+|er+m?|uhm)\b\s*,?|,\s*like\s*,|\blike,\s*")
STUTTER = re.compile(r"\b(\w+)(?:,?\s+\1\b)+")


def strip(text: str) -> str:
    """The turn without fillers around it: "uh could you delete step 2 please" → "delete step 2"."""
    t = " ".join(text.lower().replace("’", "'").replace("‘", "'").replace("—", ",").replace("–", ",").split())
    t = t.strip(" .!?")
    t = STUTTER.sub(r"\1", INNER_FILLER.sub(" ", t))
    t = " ".join(t.replace(" ,", ",").split())
    for _ in range(4):
        t2 = TRAILING.sub("", DISCOURSE.sub("", LEADING.sub("", t))).strip(" ,.!?")
        if t2 == t:
            break
        t = t2
    return t


def means_nothing(text: str) -> bool:
    return bool(NOTHING.match(strip(text).removeprefix("um ").strip()))


@dataclass
class Edit:
    """A step edit by reference, as read from the words."""

    verb: str  # delete, replace, insert, move
    ref: str  # the phrase that names the step
    new: str = ""  # the new step's words (replace, insert)
    position: str = ""  # before, after, start, end (insert, move)
    ref2: str = ""  # the step the position is relative to (move)


@dataclass
class Reading:
    act: str
    score: float
    scores: dict[str, float] = field(default_factory=dict)
    edit: Edit | None = None
    payload: str = ""  # a correction's new words, an answer's words
    name: str = ""  # save / use / query: the task's name
    count: int = 0  # repeat: how many more times

    def runner_up(self) -> tuple[str, float]:
        ranked = sorted(self.scores.items(), key=lambda kv: -kv[1])
        return ranked[1] if len(ranked) > 1 else ("", 0.0)


# -- the shapes of edits ------------------------------------------------------------------
DELETE = re.compile(r"^(?:(?:please )?(?:delete|deleting|remove|removing|drop|dropping|lose|losing|ditch|ditching|"
                    r"cut(?: out)?|cutting(?: out)?|scrap|scrapping|scratch|scratching|skip|skipping|erase|erasing|"
                    r"get rid of|getting rid of|take out|taking out|throw out|bin|nix|strike|omit|omitting|leave out|"
                    r"leaving out|kill|forget about|axe|cancel|cancelling|canceling|take away|rm|del)|"
                    r"(?:there's |there is )?(?:really |actually |even )?no need for|we don't (?:really )?need|"
                    r"don't (?:really )?need|i don't want|forget|you can skip|you can drop|you can lose|no more|"
                    r"leave off|we can do without|do without) (?P<ref>.+)$")
REF_TAIL = re.compile(r"(?:,|\s+(?:so|as|because|since|we|it's|that's)\b).*$")
STEP_NOUNS = (r"turn|move|wait|pause|photo|picture|snap|drive|trip|spin|rotation|greeting|message|step|backup|"
              r"back up|reverse|visit|walk|stop")
REPLACE = [
    # "the turn should be left not right", "actually the turn should be 30 degrees", "the wait needs to be 5 s"
    re.compile(r"^(?P<ref>the (?:\w+ ){0,2}?(?:" + STEP_NOUNS + r")) (?:should|needs to|has to|ought to|must|"
               r"wants to)(?: really| actually)? (?:be|go|turn|face|last|take|head)(?: to(?: the)?)? (?P<new>.+)$"),
    re.compile(r"^(?:swap|replace|change|switch|exchange|substitute|trade|sub|swapping|replacing|changing)"
               r"(?: out)? (?P<ref>.+?) (?:out )?"
               r"(?:for|with|to|into|by|so it's|so that it's|so it is|so that it is) (?P<new>.+)$"),
    # "turn the wait into a photo" (never "turn left … then go to the kitchen": a turn, then more steps)
    re.compile(r"^turn (?!left\b|right\b|around\b|round\b|back\b)(?P<ref>.+?) into (?P<new>.+)$"),
    re.compile(r"^(?:instead of|rather than) (?P<ref>[^,]+), (?P<new>.+)$"),
    re.compile(r"^(?:instead of|rather than) (?P<ref>.+?) (?P<new>.+)$"),
    re.compile(r"^(?:in|for|at|on) (?P<ref>step \w+|the \w+ step|number \w+)[,:]? (?P<new>.+?)(?:,? instead)?$"),
    re.compile(r"^(?P<ref>step \w+)[,:]? (?P<new>.+?),? instead$"),
    re.compile(r"^(?P<new>.+?),? (?:instead of|rather than) (?P<ref>.+)$"),
    # "make the second turn a right one": the new part starts at "a"/"an" when there is one (before "… one")
    re.compile(r"^make (?P<ref>.+?) (?:into )?(?P<new>(?:a|an) .+)$"),
    re.compile(r"^make (?P<ref>.+?) (?:into )?(?P<new>(?:a|an) .+|left|right|longer|shorter|.+ one|\d.*|"
               r"(?:one|two|three|four|five|six|seven|eight|nine|ten|twenty|thirty|forty|fifty|sixty|ninety)\b.*)$"),
    re.compile(r"^(?P<ref>(?:step|number) \w+|the (?:first|second|third|fourth|fifth|last|\w+th) .+?) should be "
               r"(?P<new>.+)$"),
    re.compile(r"^(?P<ref>.+?) should (?:really )?be (?P<new>.+?) instead$"),
]
ADDING = r"(?:insert|add|put|stick|throw in|slip in|include|squeeze in|pop in|place|i want|have)"
NUMBERED = r"(?:step|number) \w+|the (?:first|second|third|fourth|fifth|last|final|\w+th) (?:step|one)"  # "step 3"
INSERT = [
    re.compile(r"^" + ADDING + r" (?P<new>.+?) as (?:the new |a new )?(?P<ref>step \w+|the \w+ step|number \w+)$"),
    re.compile(r"^(?:" + ADDING + r"|do) (?P<new>.+?) " + POSITION + r" (?P<ref>.+)$"),
    re.compile(r"^(?P<new>.+?) " + POSITION + r" (?P<ref>" + NUMBERED + r")$"),
    re.compile(r"^(?:and )?" + POSITION + r" (?P<rest>.+)$"),
    re.compile(r"^(?:at the (?P<start>start|beginning|very start|very beginning)|(?P<first>first of all)),? "
               r"(?:(?:add|insert|put) )?(?P<new>.+)$"),
]
MOVE = [
    re.compile(r"^(?:move|put|shift|bring|place|push|pull|do|moving) (?P<ref>.+?) "
               r"(?P<pos>to the end|to the start|to the beginning|at the end|at the start|at the beginning|"
               r"to the front|to the back|first|last|up front|before|after|ahead of|in front of|right after|"
               r"right before|to before|to after|to position|into position|to number|to step|to slot)"
               r"(?: (?P<ref2>.+))?$"),
    re.compile(r"^(?P<ref>.+?),? (?:should|must|needs to|has to|can|will|ought to)? ?(?:really |actually )?"
               r"(?:come|go|goes|be|happen|happens|comes|be done|get done|be taken|go in|sit)"
               r" (?P<pos>before|after|first|last|at the end|at the start|at the beginning|the very first thing|"
               r"the first thing|the very last thing|the last thing|very first|very last|right at the end|"
               r"right at the start)(?: (?P<ref2>.+))?$"),
    re.compile(r"^swap (?:the order of )?(?P<ref>.+?) and (?P<ref2>.+?)(?: around| over| round)?$"),
]
SAVE = [
    re.compile(r"^(?:please )?(?:call|name) (?:this|it|that|the task)(?: task| one| routine| job| whole thing)? "
               r"(?:as )?(?P<name>.+)$"),
    re.compile(r"^(?:save|store|remember|keep|file) (?:this|it|that|the task)(?: task| one| routine| job)?"
               r"(?: (?:as|under|with the name|by the name))? (?P<name>.+)$"),
    re.compile(r"^(?:let's |we'll |i'll )?(?:call|name) (?:this|it|that)(?: one| task)? (?P<name>.+)$"),
    re.compile(r"^(?:this|that|it) (?:task )?(?:is|will be|shall be) (?:called|named|known as) (?P<name>.+)$"),
    re.compile(r"^(?:the )?name (?:of (?:this|it|the task) )?(?:is|it) (?P<name>.+)$"),
    re.compile(r"^(?:save|store) (?:as|under) (?P<name>.+)$"),
]
SAVE_BARE = re.compile(r"^(?:save|store|remember|keep) (?:this|it|that|the task)(?: task| one| for later| please)*$|"
                       r"^save$")
QUERY = re.compile(r"^(?:what(?:'s| is| was| does| did| are| were)|whats|remind me (?:what|of|how)|"
                   r"tell me (?:what|about|how)|describe|explain|what's in|what is in|show me what|show me how|"
                   r"how does|how do you do|how do i do|what happens in|what do you do (?:in|for|during)|"
                   r"what goes into|what was in|what steps are in|read me|read back) (?P<name>.+?)"
                   r"(?: (?:is|do|does|involve|involves|contain|contains|again|do again|go|goes|work|works|look like|"
                   r"looks like|was|mean|means|consist of|has in it|again please))?$")
REPEAT = re.compile(r"(?:^|\b)(?<!thanks )(?<!thank you )(?<!cheers )(?<!begin )(?<!start )(?<!over )(?<!all over )"
                    r"(?:again|once more|one more time|same again|repeat|x ?\d+|\d+ ?x|more times?|"
                    r"more of (?:those|that|them|it)|twice more|another (?:one|time|go|round))\b")


CORRECTION_CUE = re.compile(r"^\W*(?:(?:uh+|um+|er+m?|hmm+|oh|oops|whoops|ah|sorry|my bad)[, ]+)*(?:no+\b|nope\b|nah\b|"
                            r"actually\b|sorry\b|oops\b|whoops\b|wait[, ]+(?:no|i meant|i mean|make)|i meant\b|"
                            r"i mean\b|make (?:it|that)\b|correction\b|rather\b|not (?:that|left|right|the)\b)"
                            r"|,\s*not\s+(?:the\s+)?[\w ]+$|\bthe other (?:way|one|direction|side|\w+)\b|"
                            r"\bi (?:said|meant)\b")


def repeat_count(text: str) -> int:
    return _count(text)


def _count(text: str) -> int:
    """How many more times a repeat asks for: "again" 1, "three more of those" 3, "repeat that four times" 3."""
    t = f" {text} "
    number = None
    for m in re.finditer(r"\b(\d+|once|twice|thrice|one|two|three|four|five|six|seven|eight|nine|ten|a couple|"
                         r"couple|a few)\b", t):
        number = int(m.group(1)) if m.group(1).isdecimal() else NUMBER_WORDS[m.group(1)]
        word = m.group(1)
        after = t[m.end():m.end() + 12]
        if re.match(r"\s*(?:steps?|things?|of them|bits?|moves?|turns?)\b", after):
            number = None
            continue
        if re.match(r"\s*more|\s*extra|\s*additional", after) or (word in ("once", "twice", "thrice") and "more" in t):
            return number
        if re.match(r"\s*(?:times|time|x)\b", after) or re.search(r"x\s*" + re.escape(word) + r"\b", t) or \
                word in ("twice", "thrice"):
            return max(number - 1, 1) if "again" not in t else number
    return number or 1


AFTER_THAT = re.compile(r"^(?:and )?(?:after|before) (?:that|this|which|it|you're done|you are done|doing that|those|"
                        r"you finish|you've done that|you have done that|all that|everything)\b")


POLITE = re.compile(r"\b(?:thanks|thank you|thank u|thx|ta|cheers|please|great|good job|nice|cool|perfect|"
                    r"brilliant|awesome|lovely|mate|robot|buddy|pal|very much|so much|kindly|much appreciated)\b[!,.]*")


def without_politeness(text: str) -> str:
    """ "done, thanks robot" → "done": the act inside the politeness around it."""
    return " ".join(POLITE.sub(" ", text.lower()).replace(" ,", ",").split()).strip(" ,.!")


def read_shape(text: str) -> tuple[str, Edit | None, str, str, int]:
    """The act the words' shape shows (or ""), with the edit, the payload, a name and a count."""
    t = strip(text)
    for pattern in SAVE:
        m = pattern.match(t)
        if m:
            return "save", None, "", clean_name(m.group("name")), 0
    if SAVE_BARE.match(t):
        return "save", None, "", "", 0
    for pattern in MOVE:
        m = pattern.match(t)
        if m and re.match(r"(?:put|place|do|bring|pop|stick) (?:a|an|another|one more|some|a new)\b", t):
            continue  # "put a wait of 3 s after the photo": a new step (an insert), not the wait there is
        if m:
            pos = m.groupdict().get("pos") or "swap"
            ref2 = self_corrected(m.group("ref2") or "")
            ref2 = re.sub(r"^(?:before|after|to before|to after) ", "", ref2)
            position = _position(pos)
            fixed = re.search(r"(?:before|after)\s*$", (m.group("ref2") or "")[: -len(ref2) or None])
            if fixed and position in ("before", "after"):
                position = fixed.group(0).strip()
            return "move", Edit("move", self_corrected(m.group("ref")), position=position, ref2=ref2), "", "", 0
    m = DELETE.match(t)
    if m:
        ref = self_corrected(m.group("ref"))
        return "delete", Edit("delete", REF_TAIL.sub("", ref) or ref), "", "", 0
    for pattern in REPLACE:
        m = pattern.match(t)
        if m and re.search(r"\b(?:and then|then|after that)\b", m.group("ref")):
            continue  # "… and then …" inside what a step is called: steps said one after another, not an edit
        if m:
            ref, new = m.group("ref"), m.group("new")
            fixed = re.search(r"[, ]+(?:no|sorry|i mean|i meant|no i mean|no sorry)[, ]+(?P<ref>(?:step|number) "
                              r"\w+)$", new)
            if fixed:  # "swap step 3 for a photo, no I mean step 4"
                ref, new = fixed.group("ref"), new[:fixed.start()]
            new = re.sub(r",?\s+(?:and\s+)?not\s+(?:the\s+)?[\w°' ]+$", "", new) or new  # "… two metres not three"
            return "replace", Edit("replace", self_corrected(ref), new=as_instruction(new)), "", "", 0
    for i, pattern in enumerate(INSERT):
        m = pattern.match(t) if not AFTER_THAT.match(t) else None
        if not m:
            continue
        if i == 0:
            return "insert", Edit("insert", m.group("ref"), new=as_instruction(m.group("new")), position="before"), \
                "", "", 0
        if i in (1, 2):
            ref = self_corrected(m.group("ref"))
            return "insert", Edit("insert", re.sub(r"^(?:before|after|ahead of) ", "", ref),
                                  new=as_instruction(m.group("new")), position=_position(m.group("pos"))), "", "", 0
        if i == 3:  # "before the photo(,) face north": where the reference ends is found against the task
            return "insert", Edit("insert", m.group("rest"), position=_position(m.group("pos"))), "", "", 0
        return "insert", Edit("insert", "", new=m.group("new"), position="start"), "", "", 0
    return "", None, "", "", 0


def _position(pos: str) -> str:
    if pos.startswith(("right", "just", "to b", "to a")):
        pos = pos.replace("right ", "").replace("just ", "").replace("to ", "", 1)
    if pos in ("to position", "into position", "to number", "to step", "to slot"):
        return "position"
    if pos in ("the very first thing", "the first thing", "very first", "at start", "at the start"):
        return "start"
    if pos in ("the very last thing", "the last thing", "very last", "at end"):
        return "end"
    if pos in ("before", "ahead of", "in front of", "prior to"):
        return "before"
    if pos in ("after", "following"):
        return "after"
    if pos in ("between",):
        return "between"
    if pos in ("to the end", "at the end", "last", "to the back"):
        return "end"
    if pos in ("to the start", "to the beginning", "at the start", "at the beginning", "first", "to the front",
               "up front"):
        return "start"
    return pos


SELF_CORRECTION = re.compile(r"(?:,\s*|\s+)(?:no wait|no sorry|no i mean|no i meant|sorry i mean|sorry i meant|i mean|"
                             r"i meant|or rather|make that)[, ]+|,\s*(?:no+|sorry|wait|actually|correction|oops)[, ]+")


def self_corrected(phrase: str) -> str:
    """ "step 2, no sorry, step 1" → "step 1": a reference corrected as it is said keeps its last form."""
    parts = [p for p in SELF_CORRECTION.split(phrase) if p.strip()]
    return parts[-1].strip(" ,") if parts else phrase


AS_INSTRUCTION = [
    (re.compile(r"^(?:an? |another |one more )?(?:quick |little |short )?(?:photo|picture|pic|snapshot|shot|snap|"
                r"photograph)(?: (?P<rest>.*))?$"), "take a photo {rest}"),
    (re.compile(r"^(?:an? )?(?P<n>[\w.]+)[ -](?P<unit>second|sec|s|minute|min)s? (?:wait|pause|break|rest|delay|"
                r"stop)$"),
     "wait {n} {unit}s"),
    (re.compile(r"^(?:an? )?(?:wait|pause|break|rest|delay)(?: of| for)? (?P<rest>.+)$"), "wait {rest}"),
    (re.compile(r"^(?:an? )?(?P<dir>left|right)(?: turn| one)?$"), "turn {dir}"),
    (re.compile(r"^(?:an? )?(?P<n>[\w.]+)[ -]degree (?P<dir>left|right)(?: turn)?$"), "turn {dir} {n} degrees"),
    (re.compile(r"^(?:an? )?(?:u-?turn|about turn|about-face)$"), "turn around"),
]


GERUNDS = {"backing": "back", "going": "go", "turning": "turn", "taking": "take", "saying": "say", "waiting": "wait",
           "moving": "move", "driving": "drive", "heading": "head", "reversing": "reverse", "rotating": "rotate",
           "spinning": "spin", "pausing": "pause", "stopping": "stop", "snapping": "snap", "asking": "ask",
           "looking": "look", "facing": "face", "stepping": "step", "rolling": "roll", "telling": "tell"}
GERUND = re.compile(r"^(" + "|".join(GERUNDS) + r")\b")


def as_instruction(words: str) -> str:
    """A step named as a noun phrase ("a photo", "a 2 second pause", "a right turn") as an instruction."""
    w = strip(words) or words
    w = re.sub(r"^(?:i'd (?:rather|like) (?:you|it) (?:to )?|i would (?:rather|like) (?:you|it) (?:to )?|"
               r"i want you to |you should |you could |just |please |have it |have you |it should )", "", w)
    w = re.sub(r"^(?:said|says)\b", "say", w)
    w = GERUND.sub(lambda m: GERUNDS[m.group(1)], w)  # "swap it for backing up two metres": "back up two metres"
    for pattern, template in AS_INSTRUCTION:
        m = pattern.match(w)
        if m:
            return template.format(**{k: (v or "") for k, v in m.groupdict().items()}).strip()
    return w


def clean_name(name: str) -> str:
    name = name.strip(" .!?\"'“”‘’")
    name = re.sub(r"^(?:the task |task |the routine |routine )", "", name)
    name = TRAILING.sub("", name).strip(" .!?\"'“”‘’,")
    if name.lower() in ("task", "the task", "routine", "it", "this", "that", "this task", "this one"):
        return ""  # "call this task ..": the name is still to come
    return name.removeprefix("the ") if len(name.split()) > 1 else name


CORRECTION_START = re.compile(r"^(?:no+[, ]+)+|^(?:nope|nah|actually|sorry|oops|whoops|wait|hmm+|correction|"
                              r"my bad|scratch that|rather|i meant|i mean|i said|no i meant|no i mean|make (?:it|that)|"
                              r"change (?:it|that) to|not that)\b[, ]*")


PAYLOAD_LEADING = re.compile(LEADING.pattern.replace("right(?=,)|", ""))


def correction_payload(text: str) -> str:
    """The new words of a correction: "no no, the blue cone" → "the blue cone"; "four feet, not three" → "four feet"."""
    t = " ".join(text.lower().replace("—", ",").replace("–", ",").split()).strip(" .!?")
    t = PAYLOAD_LEADING.sub("", t)
    for _ in range(4):
        t2 = CORRECTION_START.sub("", t).strip(" ,")
        t2 = PAYLOAD_LEADING.sub("", t2).strip(" ,")
        if t2 == t:
            break
        t = t2
    m = re.match(r"^not (?P<old>.+?),? (?:but )?(?P<new>.+)$", t)
    if m:
        t = m.group("new")
    m = re.match(r"^(?P<new>.+?),? not (?:the )?(?P<old>[\w ]+)$", t)
    if m:
        t = m.group("new")
    t = re.sub(r"[, ]+(?:instead|sorry|please|then|i meant|i mean|rather)$", "", t).strip(" ,")
    t = re.sub(r"^(?:i meant|i mean|it should be|it's|make it|make that|should be|it was meant to be)\s+", "", t)
    return t.strip(" ,.")
