"""Reading an errand as a whole: asking people, looking in rooms, every room of a kind, reporting back.

An errand ("ask Priya if she can make the 3 o'clock, then come back and tell me") is read clause by clause
into *errand steps* (`Visit`, `AskStep`, `SayStep`, `LookStep`, `PhotoStep`, `Branch`), with what was said
before kept as context: the person "she" is, the question "if so" is about, the rooms "each one" ranges
over.  The steps are then compiled into an instruction graph with the errand constructs of the language
(`Ask(...) -> key`, `If Is(key, value)`, `LookFor`, templates such as `{count G = yes}`).

Honesty is built in, not checked after: the reading is complete only when every clause was read by one of
the shapes below or is plainly context ("he sits by the window", "thanks!").  Any other clause becomes a
question that names it, and something the robot cannot do (carry, open a door, a locked room) is said as
"I can't …" with the rest offered.  The world is used through a few duck-typed lookups (`person`, `find`,
`of_kind`, `categories`, `visiting_order`), so this layer imports nothing of the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import yaml

from interpreter.ast import Call, Do, End, If, Program, Vertex

from . import patterns as re  # `re`, with a cache for the reader's many patterns
from .assemble import CARRY_INSTEAD
from .assemble import _to_listener as said_back
from .speech import _agree, _is_participle, _sentence, direct_question, statement, to_listener
from .speech import _base as speech_base

_DATA = Path(__file__).with_name("errand_words.yaml")


@cache
def words() -> dict[str, Any]:
    data: dict[str, Any] = yaml.safe_load(_DATA.read_text(encoding="utf-8"))
    return data


def _alternation(phrases: list[str]) -> str:
    return _alternation_of(tuple(phrases))


@cache
def _alternation_of(phrases: tuple[str, ...]) -> str:
    """A regular expression's alternatives, longest first (so "if so then" wins over "if so"); built once."""
    return "|".join(re.escape(p) for p in sorted(phrases, key=len, reverse=True))


# -- errand steps -----------------------------------------------------------------------------------
@dataclass
class Visit:
    place: str  # a landmark's canonical name, or "home"


@dataclass
class AskStep:
    person: str  # "" for whoever is in the room
    question: str
    choices: tuple[str, ...]
    key: str
    group: str  # the key's topic: the answers of one question to several people share it


@dataclass
class LookStep:
    kind: str  # what LookFor looks for ("person", "first-aid kit")
    key: str
    group: str


@dataclass
class SayStep:
    words: str


@dataclass
class PhotoStep:
    target: str | None  # a landmark to face first, or None (the camera as it is)


@dataclass
class Branch:
    key: str
    value: str
    then: list[Step] = field(default_factory=list)
    orelse: list[Step] = field(default_factory=list)


Step = Visit | AskStep | LookStep | SayStep | PhotoStep | Branch


def _walk(steps: list[Step]) -> list[Step]:
    """Every step, the branches' steps included, in order."""
    out: list[Step] = []
    for step in steps:
        out.append(step)
        if isinstance(step, Branch):
            out += _walk(step.then) + _walk(step.orelse)
    return out


@dataclass
class ErrandReading:
    """What the errand reader made of the words: steps when it is whole, else what to ask or refuse."""

    steps: list[Step]
    questions: list[str] = field(default_factory=list)  # what it needs to know, most important first
    changes_earlier: bool = False  # the words change steps of an earlier turn (a correction, not an addition)
    refusals: list[str] = field(default_factory=list)  # "I can't …" for a part it cannot do
    assumptions: list[str] = field(default_factory=list)  # said with the program: context kept, rooms left out
    program: Program | None = None  # the whole errand (steps compiled), or the rest when something is refused

    @property
    def complete(self) -> bool:
        return not self.questions and not self.refusals


# -- the words ------------------------------------------------------------------------------------
_QUOTES = str.maketrans({"’": "'", "‘": "'", "“": '"', "”": '"', "–": "-", "—": "-"})


def _room_range(m: re.Match[str]) -> str:
    """ "offices 5 to 8" → "office 5, office 6, office 7 and office 8" (a range said the other way runs down)."""
    kind = m.group(1)[:-1].lower() if m.group(1).lower() != "offices" else "office"
    a, b = int(m.group(2)), int(m.group(3))
    if abs(b - a) > 20 or a == b:
        return m.group(0)
    numbers = list(range(a, b + 1)) if a < b else list(range(a, b - 1, -1))
    rooms = [f"{kind} {n}" for n in numbers]
    return ", ".join(rooms[:-1]) + " and " + rooms[-1]


_COMMON_WORDS = frozenset(("grace", "will", "mark", "bill", "rose", "may", "june", "joy", "hope", "faith", "sky",
                           "summer", "autumn", "dawn", "amber", "ivy", "jack", "frank", "sunny", "max"))


def prepare(text: str) -> str:
    """The errand's words with typing slips mended and spacing made regular (nothing else changes)."""
    text = text.translate(_QUOTES)
    slips: dict[str, str] = words()["slips"]
    pattern = re.compile(r"\b(" + _alternation(list(slips)) + r")\b", re.IGNORECASE)
    for _ in range(2):  # "frist aid" → "first aid" → "first-aid"
        text = pattern.sub(lambda m: slips[m.group(1).lower()], text)
    text = re.sub(r"\b(\d{1,2})\s*(o'clock|oclock)\b", r"\1 o'clock", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)\s+o'clock\b",
                  lambda m: f"{_HOURS.index(m.group(1).lower()) + 1} o'clock", text, flags=re.IGNORECASE)
    text = re.sub(r"(?<=[a-z]) n (?=[a-z])", " and ", text)  # "a cable n then see …" (typed as said), not "y/n"
    text = re.sub(r"(?<![\w'])(?:'cause|cos|coz|cuz)(?![\w'])", "because", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(whether|if) or not\b", r"\1", text, flags=re.IGNORECASE)
    text = re.sub(r"\bthe (east|west|north|south|design|robotics) and (east|west|north|south|design|robotics) "
                  r"(corridors|labs|offices)\b", lambda m: f"the {m.group(1)} {m.group(3)[:-1]} and the {m.group(2)} "
                  f"{m.group(3)[:-1]}", text, flags=re.IGNORECASE)  # "the west and north corridors": each of them
    text = re.sub(r"\b(?:[Pp]ass|[Gg]ive|[Tt]ake) (?:on )?(?:a|this|the|my) (?:message|note) (?:on )?to ([A-Z][a-z]+)"
                  r"\s*[:,-]\s*|\b[Gg]ive ([A-Z][a-z]+) (?:a|this|the|my) message\s*[:,-]\s*",
                  lambda m: f"tell {m.group(1) or m.group(2)} that ", text)  # "Pass a message to Wei: …": tell him
    text = re.sub(r"\b(offices|meeting rooms|store cupboards) (\d{1,2})\s*(?:to|through|thru|till|until|-|–)\s*"
                  r"(\d{1,2})\b", _room_range, text, flags=re.IGNORECASE)  # "offices 5 to 8": each, in order
    text = re.sub(r"\b(?!(?:who|what|where|there|here|that|it|he|she|everyone|everybody|someone|somebody|anyone|"
                  r"anybody|nobody|one|let)'s)(?P<thing>[a-z][\w-]*)'s "
                  r"(?P<rest>(?:still )?(?:there|here|around|about|in|at|on|back|gone|"
                  r"missing|free|empty|working|broken|ok|okay))\b", r"\g<thing> is \g<rest>", text)
    # "the fire extinguisher's still there": is, not a possessive (a name's "'s" is kept: "Priya's in" reads the same)
    text = re.sub(r"\bunless (she|he|they) (?:says?|said) (yes|no)\b",
                  lambda m: f"if {m.group(1)} says {'no' if m.group(2).lower() == 'yes' else 'yes'}", text,
                  flags=re.IGNORECASE)  # "Unless she says yes, ask Ben": if she says no
    text = re.sub(r"\b(?:in case|just in case)\s+(?=(?:she|he|they|it|there)\b)", "if ", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(ask\s+[A-Z][a-z]+)\s+(?:two|three|a couple of|a few|some) (?:things|questions)\s*[:,-]\s*",
                  r"\1 ", text, flags=re.IGNORECASE)  # "Ask Priya two things: does she …, and is she …"
    text = re.sub(r"\b(and|then|just)\s+like\s+(?=(?:tell|ask|go|check|let|come|take|see|pop|find)\b)", r"\1 ", text,
                  flags=re.IGNORECASE)  # "and like tell me who"
    text = re.sub(r",?\s*(?:if it's not too much trouble|if it's no trouble|if it's convenient|"
                  r"if you have a (?:moment|sec|minute)|only if you have a moment|if you don't mind|"
                  r"when you have a moment)\s*,", ",", text,
                  flags=re.IGNORECASE)  # politeness between commas
    text = re.sub(r"(?P<before>(?:^|[.!?]\s+)(?![^,.!?]*\b(?:if|when|unless|once|after|before|whether)\b)"
                  r"[^.!?]{12,}?),"
                  r"\s+(?:but\s+|so\s+)?(?P<ask>(?:could|can|would|will) you\b)",
                  lambda m: f"{m.group('before')}. {m.group('ask')[:1].upper()}{m.group('ask')[1:]}", text,
                  flags=re.IGNORECASE)  # "the coffee machine's been acting up all morning, could you …": two sentences
    # dictated speech: "go to office, uh, office 10 and ask Lena if she, if she got the parcel"
    text = re.sub(r"(?:,\s*)?(?<![\w'])(?:um+|uh+|erm+|er+|hmm+)(?![\w'])(?:\s*,)?", " ", text, flags=re.IGNORECASE)
    text = re.sub(r"\s+([,.!?])", r"\1", text)
    for _ in range(2):  # "can you, can you check", "all the, all the meeting rooms", "is, is cancelled"
        text = re.sub(r"\b((?:[a-z']+\s+){0,2}[a-z']+),?\s+\1\b(?!')", r"\1", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(office|meeting room|store cupboard),\s+(\1 \d+)", r"\2", text, flags=re.IGNORECASE)
    # words of English said another way: "ask to Lena", "say to Priya that", "the office of Marco", "please you go"
    text = re.sub(r"\bask to (?=[A-Z])", "ask ", text)
    text = re.sub(r"\bsay to ([A-Z][a-z]+) that\b", r"tell \1 that", text)
    text = re.sub(r"\b(?:the )?office of ([A-Z][a-z]+)\b", r"\1's office", text)
    text = re.sub(r"\b([Pp]lease) you (?=[a-z])", r"\1 ", text)
    text = re.sub(r"\b([Ii]) want know\b", r"\1 want to know", text)
    text = re.sub(r"\bor nah\b", "or not", text, flags=re.IGNORECASE)
    text = re.sub(r",\s*but (?=(?:don't|do not|never|please don't|make sure you don't)\b)", ". ", text,
                  flags=re.IGNORECASE)  # "ask Lena …, but don't go near office 12": a thing not to do, on its own
    text = re.sub(r"\b(?!(?:and|then|back|to|please|just|you|can|could|will|would|or|but|also|me|after)\b)"
                  r"([a-z0-9]+)\s+"
                  r"(?=(?:let me know|lmk|tell me|report back|get back to me|ping me)\s*[.!?]*$)", r"\1. ",
                  text, flags=re.IGNORECASE)  # "ask aisha if shes doing lunch today lmk": the report its own
    text = re.sub(r"[\s,]*(?<![\w'])(?:lol|lmao|haha+|hehe+|rofl|xx+)(?![\w'])", "", text, flags=re.IGNORECASE)
    text = re.sub(r",\s*after (?=(?:tell|come|let|report)\b)", ", then ", text, flags=re.IGNORECASE)  # "after tell me"
    text = re.sub(r",\s*(?:and\s*,?\s*)?(?:yeah|yep|ok|okay|alright)\s*,\s*", ", ", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(?:confirm|verify|double[- ]check)(?= (?:that|whether|if|there)\b)", "check", text,
                  flags=re.IGNORECASE)
    text = re.sub(r"\b(?:once|when|after) you(?:'ve| have) (?:asked|checked|seen|visited|done|been to) "
                  r"(?:all|both|each|"
                  r"everyone|them all|all of them|all three|all four|the lot)(?: of them)?,\s*", "", text,
                  flags=re.IGNORECASE)  # "Once you've asked all three, please come back": after them, as said
    # spoken fillers: "so basically I need you to, like, go check …" (not "would you like", kept)
    text = re.sub(r",\s*(?:like|you know|i mean|kind of|sort of)\s*,", ",", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(you|to|and|just|then)\s+(?:like|y'know|you know),\s+", r"\1 ", text, flags=re.IGNORECASE)
    text = re.sub(r",?\s+in (?:that|this|the same) order\s*(?=,|\s+(?:whether|if|and|then)\b)", "", text,
                  flags=re.IGNORECASE)  # "ask Wei, Sofia and Daniel, in that order, whether …": the order said
    text = re.sub(r"\b(?:so\s+)?basically,?\s+|(?<=[.!?,]\s)(?:like|so),\s+|^(?:like|so),\s+", "", text,
                  flags=re.IGNORECASE)
    text = re.sub(r"\b((?:hey|hi|hiya|oi|morning|afternoon|ok|okay|right)),?\s+(?:buddy|mate|pal|robot|robo|"
                  r"bot|dude|chum|my friend)\b", r"\1", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(you to),\s+(?=[a-z])", r"\1 ", text)  # "I need you to, go check": the filler's comma
    text = re.sub(r"\s+[-–—]\s+", ": ", text)  # "Aisha - lunch today, yes or no?": a dash introduces, like a colon
    text = re.sub(r"\b(?:would you mind|do you mind|could you be so kind as|how about)\s+\w+ing\b[^.!?]*",
                  lambda m: re.sub(r"(?<=\b(?:mind|then) )\w+ing\b|(?<=\band )\w+ing\b|(?<=\babout )\w+ing\b",
                                   _gerund_base, m.group(0)), text, flags=re.IGNORECASE)
    # ("would you mind nipping up to Lena's office and asking …": nip up, and ask)
    # "is there a first aid kit in the design lab": a question to the robot, typed without its mark
    text = re.sub(r"(^|[.!?]\s+)((?:is|are)\s+(?:there|anyone|anybody|someone|somebody)\b[^.!?]*?)\s*(?:[.!]|$)",
                  lambda m: m.group(1) + m.group(2) + "?", text.strip(), flags=re.IGNORECASE)
    return " ".join(text.split())


_HOURS = ["one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve"]


_COUNT_PEOPLE = re.compile(r"^(?:(?:can|could|would) you |please )?(?:go and |just )?(?:count|find out|tell me|check) "
                           r"how many (?:of the )?(?:people |folk |of them )?(?:in|at) (?:the )?(?P<room>[a-z0-9 ]+?) "
                           r"(?P<rest>(?:want|wants|would like|are|have|has|need|can|will|fancy|like|'d like)\b.*?)"
                           r"[?.!]*$", re.IGNORECASE)
_COUNT_ROOMS = re.compile(r"^(?:(?:can|could|would) you (?:count |find out |tell me |check )?|please )?how many "
                          r"(?:of )?(?:the )?(?P<rooms>[a-z ]+?) (?:actually |really |still )?(?:have|has|have got|"
                          r"'ve got|contain) "
                          r"(?P<thing>(?:a|an|any) [a-z -]+?)(?: in (?:them|it))?[?.!]*$", re.IGNORECASE)


def _is_heading(words_: str, gaz: Gazetteer) -> bool:
    """A few words before "!" or ":" that name what the errand is about, not a step: "Team day planning",
    "Christmas party poll", "Three things, in this order", "Secret Santa time"."""
    low = words_.lower().strip()
    said = low.split()
    if any(gaz.kind(" ".join(said[i:j])) for i in range(len(said)) for j in range(i + 1, min(len(said), i + 3) + 1)):
        return False  # "Every meeting room: …", "First-aid kits: …": what the errand ranges over
    if len(low.split()) > 6 or gaz.people_named(words_) or gaz.place(low) or _LEADING_VERB.match(low) or \
            re.search(r"\b(?:is|are|was|were|has|have|can|could|will|would|do|does|did|anyone|anybody|someone|"
                      r"everyone|you|me|please)\b", low):
        return False
    return not any(low.startswith(g) and low == g for g in words()["greetings"])


def _how_many_rewritten(sentences: list[str], gaz: Gazetteer) -> list[str]:
    """ "Can you count how many people in the design lab want lunch?" → ask everyone there, and tell the count;
    "How many of the meeting rooms have a plant in them? Go and count." → a look in each, and the count."""
    out: list[str] = []
    counted = False
    for sentence in sentences:
        if counted and re.fullmatch(r"(?:and |then |please )?(?:(?:go and |go )?count(?: them| them up| up)?|"
                                    r"let me know|tell me|report back)(?: for me| please)?[.!]*", sentence.strip(),
                                    re.IGNORECASE):
            continue  # the counting the rewritten sentence already says
        counted = False
        if out and re.fullmatch(r"(?:and |so |then )?how many (?:of them |people )?(?:said|say|says|are|do|did|will|"
                                r"can|want|have)\b[^?]*\?", sentence.strip(), re.IGNORECASE):
            sentence = f"come back and tell me {sentence.strip().rstrip('?').lower()}"  # "… How many said yes?"
        sentence = re.sub(r"\b(?:each of |all of |every one of )?the (?P<room>[a-z0-9 ]+?) "
                          r"(?:lot|crowd|folk|gang|people)\b",
                          lambda m: f"everyone in the {m.group('room')}" if gaz.places.get(m.group("room").lower())
                          else m.group(0),
                          sentence, flags=re.IGNORECASE)  # "ask each of the design lab lot": everyone there
        m = re.match(r"^(?:is|are) there (?:any|a|an) (?P<thing>[a-z -]+?) in (?:the |each of the |any of the )?"
                     r"(?P<rooms>[a-z ]+?)\?$", sentence.strip(), re.IGNORECASE)
        kind = gaz.kind(m.group("rooms")) if m else None
        thing = gaz.kind(m.group("thing")) if m else None
        if m and kind in _ROOM_KINDS and thing is not None and m.group("rooms").lower().endswith("s"):
            # "Are there any first-aid kits in the store cupboards? Let me know.": a look in each, told back
            sentence = f"check each {kind} for a {thing} and tell me which have one"
            counted = True
        names = _alternation(list(gaz.person_names)) or "(?!)"
        m = re.match(rf"^(?:(?:can|could|would) you |please )?(?:go and |just )?(?:count|find out|tell me|check|see) "
                     rf"how many (?:of )?(?P<people>(?:{names})(?:(?:,\s*|,?\s+and\s+)(?:{names}))+) "
                     r"(?P<rest>(?:want|wants|would like|are|have|has|need|can|will|fancy|like|'d like)\b.*?)"
                     r"(?:,?\s+and (?:then )?(?:come (?:back )?(?:and )?)?(?:tell|let) me(?: know)?(?: the number| the "
                     r"total| how many)?)?[?.!]*$", sentence.strip(), re.IGNORECASE) or \
            re.match(rf"^(?:(?:can|could|would) you |please )?(?:go round|go around|visit|ask|check with) "
                     rf"(?P<people>(?:{names})(?:(?:,\s*|,?\s+and\s+|,?\s+then\s+)(?:{names}))+)"
                     r"(?: in that order| in turn| one by one)?,? and (?:count|tell me|find out) (?:up )?how many "
                     r"(?:of them )?(?P<rest>(?:want|wants|would like|are|have|has|need|can|will|fancy|like|'d like)"
                     r"\b.*?)[?.!]*$", sentence.strip(), re.IGNORECASE)
        if m:  # "Find out how many of Priya, Aisha and Wei would like a cuppa": each asked, the count told
            sentence = f"ask {m.group('people')} if they {m.group('rest')} and tell me how many do"
            counted = True
        m = _COUNT_PEOPLE.match(sentence.strip())
        if m and gaz.place(m.group("room")) is not None:
            sentence = f"ask everyone in the {m.group('room')} if they {m.group('rest')} and tell me how many do"
            counted = True
        m = _COUNT_ROOMS.match(sentence.strip())
        kind = gaz.kind(m.group("rooms")) if m else None
        if m and kind in _ROOM_KINDS and gaz.kind(re.sub(r"^(?:a|an|any) ", "", m.group("thing"))) is not None:
            sentence = f"check each {kind} for {m.group('thing')} and tell me how many have one"
            counted = True
        m = re.match(r"^(?:(?:can|could|would) you (?:find out |tell me |check )?|please )?how many (?:of )?(?:the )?"
                     r"(?P<rooms>[a-z ]+?) (?:are|is) (?P<how>in use|occupied|busy|free|empty|taken)"
                     r"(?: right now| at the moment| now| currently| today)?[?.!]*$", sentence.strip(), re.IGNORECASE)
        kind = gaz.kind(m.group("rooms")) if m else None
        if m and kind in _ROOM_KINDS:  # "How many of the meeting rooms are in use right now?"
            sentence = f"check each {kind} for anyone and tell me how many are {m.group('how').lower()}"
            counted = True
        out.append(sentence)
    return out


def _sentences(text: str) -> list[str]:
    text = re.sub(r",\s+so\s+(?=(?:could|can|would|will|please|go|ask|check|tell|pop)\b)", ". ", text,
                  flags=re.IGNORECASE)  # "It's Priya's birthday, so could you ask her …": the reason, then the errand
    text = re.sub(r":\s+(?=(?:could you|can you|would you|will you|please|so could you|so can you)\b)", ". ", text,
                  flags=re.IGNORECASE)  # "There might be a contractor in office 13: can you ask …": two sentences
    text = re.sub(r":\s+(?=(?:when|once|as soon as|after) you(?:'ve| have)? (?:find|found|spot|spotted)\b)", ". ", text,
                  flags=re.IGNORECASE)  # "it's usually in the lab: once you've found it, …": where, then what
    text = re.sub(r"(\buntil you (?:find|spot|come across|track down) [\w' -]+?)(?:,\s*|\s+)(?:and\s+)?then\s+",
                  r"\1; when you find it, ", text, flags=re.IGNORECASE)  # what to do then is what to do when found
    parts = re.split(r"(?<=[.?!;])\s+|\s*;\s*", text)
    return [p.strip() for p in parts if p and p.strip(" .?!;")]


_CLAUSE_LEAD = (r"(?:ask|tell|come|go|check|look|take|report|let|see|find|visit|swing|pop|nip|head|photograph|"
                r"count|if|otherwise|when|whoever|for everyone|for each|then(?!\s+\d)|anyone who|anybody who|"
                r"everyone who|everybody who|those who|once you|as soon as you|after that|and then|remind|knock|"
                r"try|on your way|return|get back|back to|skip|and tell|and let|bring|fetch|carry|grab|hand|give|"
                r"pick up|drop|water|open|sing|put|leave|deliver|in each|in every|at each|in all|either way|"
                r"whatever (?:he|she|they) says?|whatever the answer|regardless|in any case|in either case|say|"
                r"announce|shout|call out|read out|just say|wherever|ping me|fill me in|keep me posted|update me|"
                r"message me)")
_SPLIT = re.compile(r",?\s+(?:and then|and after that|then(?!\s+\d)|after that|and)\s+(?=" + _CLAUSE_LEAD + r"\b)|"
                    r",\s+(?=" + _CLAUSE_LEAD + r"\b)|:\s+(?=" + _CLAUSE_LEAD + r"\b)", re.IGNORECASE)


_CHOSE = (r"(?:(?:he|she|they) (?:wants?|picks?|chooses?|says?|prefers?|would like|'d like|would rather|'d rather|"
          r"goes for|go for|opts for|opt for|went for|picked|chose|said)|"
          r"(?:it's|it is|it was|that's|the answer is|the answer's|(?:his|her|their) answer is|(?:he|she)'s|"
          r"they're) (?:going for |for )?)")
"""How "if" names one of the choices just asked: "if she picks the morning", "if it's grey", "if he goes for tea"."""


def _clauses(sentence: str) -> list[str]:
    sentence = re.sub(r"\b(?:would you |could you |can you )?be (?:a love|a dear|an angel|a star|a gem|a sweetheart) "
                      r"and\s+", "", sentence, flags=re.IGNORECASE)  # politeness, not a step (nor a clause of its own)
    out = [c.strip(" ,.;:!") for c in _SPLIT.split(sentence)]
    merged: list[str] = []
    lead = re.compile(r"^(?:(?:" + _alternation(words()["if_yes"] + words()["if_no"]) + r")(?![\w'])|"
                      r"if (?:he|she|they) (?:does not|doesn't|do not|don't) know|if not sure|"
                      r"if (?:he|she|they)(?:'s| is|'re| are) not sure|if (?:he|she|they) (?:isn't|aren't) sure|"
                      r"if " + _CHOSE + r" ?[\w' -]+|when you find (?:it|one|him|her|them)|"
                      r"(?:for\s+)?(?:everyone|everybody|each person|each one|every one|all those|the ones|"
                      r"each of them|anyone|anybody|those|whoever)(?:\s+(?:who|that))?\s+[\w' -]+|"
                      r"if (?:the )?[a-z0-9 ]+ one (?:is missing|isn't there|is not there|has gone|is gone|is there|"
                      r"is still there))$", re.IGNORECASE)
    found = False
    for c in out:
        if found:  # "when you find it, come back and tell me which one": all of it is what to do then
            merged[-1] = f"{merged[-1]}, {c}"
            continue
        found = bool(_FOUND_LEAD.match(_strip_lead(c)))
        second = re.sub(r"^(?:then|and)\s+", "", c, flags=re.IGNORECASE)
        if merged and re.fullmatch(r"(?:ask|check with)\s+[A-Za-z]+", _strip_lead(merged[-1]), re.IGNORECASE) and \
                re.match(r"^[A-Z][a-z]+,?\s+(?:whether|if)\b", second):
            merged[-1] = f"{merged[-1]} and {second}"  # "Ask Wei, then Daniel, whether …": one question to both
            continue
        if merged and _ROOM_STATE_LEAD.fullmatch(re.sub(r",\s*(?:then |and )?go$", "", _strip_lead(merged[-1]))):
            # "if the boardroom's empty, go and tell Priya": the condition leads what follows it
            merged[-1] = f"{merged[-1]} and {c}" if merged[-1].endswith("go") else f"{merged[-1]}, {c}"
        elif merged and lead.match(_strip_lead(merged[-1])):
            merged[-1] = f"{merged[-1]}, {c}"  # "if not" / "if so" leads the clause after it
        elif merged and re.search(r"(?:,\s*|\s+)(?:then\s+)?come(?: back| straight back)?$", merged[-1],
                                  re.IGNORECASE) and \
                re.match(r"^(?:and\s+)?(?:tell|let) me\b", c, re.IGNORECASE) and \
                re.match(r"^(?:if|otherwise|or else|else)\b", _strip_lead(merged[-1]), re.IGNORECASE):
            merged[-1] = f"{merged[-1]} and {c}"  # "if she didn't, come and tell me": the telling is the branch's
        elif c:
            merged.append(c)
    return merged


_COMMENT = re.compile(r",\s*(?:someone|somebody|apparently|people|stuff|things|it|it's|its|he|she|(?:the|my|our) "
                      r"[a-z]+(?: [a-z]+)?) (?:said|says|reckons?|thinks?|is|are|was|'s|keeps?|wants?|needs?|looks?|"
                      r"looking|seems?|told me|mentioned)\b[^,]*$", re.IGNORECASE)
"""A comment after the request, with its own subject: "…, someone said it's leaking", "…, it's looking a bit
sad", "…, the facilities team want to see what state they're in": why it is asked, not a step."""
_PHOTO_PURPOSE = re.compile(r"\s+(?:for (?:the|our|my|an?) [a-z][a-z ]{0,30}?(?:audit|report|records?|inspection|"
                            r"insurance|file|files|team|meeting|newsletter|website)|so (?:i|we|they|you) can "
                            r"[a-z' ]+|before (?:the |a |an |anyone |someone )?[a-z][a-z' ]{0,30})"
                            r"(?=(?:[\s,]+(?:ta|please|pls|thanks|thank you|cheers|thx))?[\s,.!?]*$)",
                            re.IGNORECASE)
"""Why a photo is wanted ("for the IT audit", "so I can see for myself", "before the cleaners wipe it")."""
_PURPOSE = re.compile(r"(?:,?\s+(?:so (?:that )?(?:i|we) (?:can|could|know|don't)|"
                      r"and (?:then )?(?:i'll|i will|i can|we'll)\b|"
                      r"(?:as |because )?i (?:want|need|'d like) "
                      r"to (?:check|see|know|make sure)|i forgot|i've forgotten)|"
                      r",\s*(?:i've|i have|we've|we have) got|,\s*(?:i'm|we're) (?:waiting|hoping|desperate|dying)|"
                      r",?\s*(?:because|since) (?:i|we)(?:'ve|'m|'re| have| am| are)? )"
                      r"\b.*$", re.IGNORECASE)  # the teacher's reason: "…, I've got a massive job to print"


def _strip_lead(clause: str) -> str:
    """The clause without its opener and politeness: "Um, could you possibly pop over" → "pop over"."""
    w = words()
    lead = re.compile(r"^(?:(?:" + _alternation(w["openers"] + w["politeness"]) + r")\b[\s,!.]*)+", re.IGNORECASE)
    before = None
    while before != clause:
        before = clause
        clause = lead.sub("", clause).strip(" ,:;-")
    clause = _PURPOSE.sub("", clause)
    if not re.match(r"(?:tell|let|say|remind|pass|give|warn|inform|ask)\b", clause, re.IGNORECASE):
        clause = _without_comment(clause)  # a message keeps every word; a look or a photo keeps no comment
    clause = re.sub(r"^(?:go|come|run|pop|nip)\s+(?:and\s+)?(?=(?:ask|tell|check|see|find|look|take|count)\b)", "",
                    clause, flags=re.IGNORECASE)  # "go ask Ben": the asking is the errand
    clause = re.sub(r"^(asking|telling|checking|looking|finding out|seeing|taking|counting)\b",
                    lambda m: {"asking": "ask", "telling": "tell", "checking": "check", "looking": "look",
                               "finding out": "find out", "seeing": "see", "taking": "take",
                               "counting": "count"}[m.group(1).lower()], clause, flags=re.IGNORECASE)
    clause = re.sub(r"[\s,]*\b(?:please|thanks|thank you|ta|cheers|would you|could you|if you can|"
                    r"if you could|if you don't mind|for me)\s*[?.!]*$", "", clause, flags=re.IGNORECASE)
    if re.search(r"\b(?:photo|picture|photograph|snap|pic)\b", clause, re.IGNORECASE):
        clause = _PHOTO_PURPOSE.sub("", clause.strip(" ,?!."))
    return clause.strip(" ,?!.")


def _without_comment(text: str) -> str:
    """`text` without a trailing `_COMMENT`, when something other than an opener comes before it ("So yeah,
    the fridge is being cleared out" is all news, not a request with a comment)."""
    m = _COMMENT.search(text)
    if m is None:
        return text
    head = re.sub(r"^(?:(?:so|yeah|ok|okay|right|um+|erm|well|anyway|hey|hi|oh|and|but)\b[\s,!.]*)+", "",
                  text[:m.start()].strip(), flags=re.IGNORECASE)
    return text[:m.start()] if len(head.split()) >= 2 else text


_ERRAND_VERBS = frozenset(("ask", "tell", "check", "look", "nip", "pop", "go", "head", "take", "have", "see", "find",
                           "grab", "snap", "swing", "drop", "count", "let", "visit", "photograph", "come", "run",
                           "pass", "remind", "get", "give", "send", "make", "leave", "wander", "stop", "call", "knock",
                           "say", "pick", "bring", "fetch", "carry", "put", "report"))


def _gerund_base(m: re.Match[str]) -> str:
    """ "nipping" → "nip", "asking" → "ask", "taking" → "take": an errand verb's -ing form, else the word."""
    word = m.group(0)
    stem = word[:-3]
    if word.lower() in ("telling", "calling", "spelling", "selling"):  # a doubled consonant of the verb's own
        return stem
    for base in (stem, stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else "", stem + "e"):
        if base.lower() in _ERRAND_VERBS:
            return base
    return word


def _same_again(sentence: str, gaz: Gazetteer) -> str:
    """ "Go to the boardroom and photograph the whiteboard, then do the same in meeting room 3": what was said
    before, said again with the new place in place of the old one."""
    m = re.search(r"^(?P<before>.+?),?\s+(?:and\s+)?(?:then\s+)?(?:do|repeat)\s+(?:the same|that|it)(?:\s+thing)?"
                  r"(?:\s+again)?\s+(?:in|at|for|with)\s+(?P<where>[^,.!?]+?)(?:\s+(?:too|as well))?"
                  r"(?P<end>[,.!?].*)?$",
                  sentence, re.IGNORECASE)
    if m is None:
        return sentence
    new, old = gaz.places_in(m.group("where")), gaz.places_in(m.group("before"))
    rooms = [p for p in old if hasattr(gaz.find(p), "min")]
    if len(new) != 1 or len(rooms) != 1:
        return sentence
    said = re.search(r"(?:the\s+)?\b" + _alternation([n for n, p in gaz.places.items() if p == rooms[0]]) + r"\b",
                     m.group("before"), re.IGNORECASE)
    if said is None:
        return sentence
    before = m.group("before")
    again = before[:said.start()] + m.group("where").strip() + before[said.end():]
    return f"{before}, then {again[:1].lower() + again[1:]}{m.group('end') or ''}"


def _strip_reasons(sentence: str) -> str:
    """The sentence without the teacher's reasons and comments (`_PURPOSE`, `_COMMENT`, `_PHOTO_PURPOSE`)."""
    sentence = _PURPOSE.sub("", sentence)
    if not re.search(r"\b(?:tell|let|say|remind|pass on|warn|inform)\b", sentence, re.IGNORECASE):
        sentence = _without_comment(sentence)
    if re.search(r"\b(?:photo|picture|photograph|snap|pic)\b", sentence, re.IGNORECASE):
        sentence = _PHOTO_PURPOSE.sub("", sentence)
    return sentence


# -- the world --------------------------------------------------------------------------------------
def _verb_words(group: str) -> list[str]:
    """The last word of each phrase of a group of errand words ("check with" → "with")."""
    return [str(phrase).split()[-1] for phrase in words()[group]]


class Gazetteer:
    """The names the errand reader looks up in a world: people, places, kinds."""

    def __init__(self, world: Any) -> None:
        self.world = world
        self.people: list[Any] = list(getattr(world, "people", ()) or ())
        names: dict[str, Any] = {}
        for p in self.people:
            names[p.name.lower()] = p
            for a in p.aliases:
                names[a.lower()] = p
        self.person_names = names
        self._people_re = re.compile(r"\b(" + _alternation(list(names)) + r")\b", re.IGNORECASE) if names else None
        places: dict[str, str] = {}
        for lm in list(world.landmarks) + list(getattr(world, "doorways", [])):
            if getattr(lm, "category", None) == "person":
                continue
            for n in (lm.name, *lm.aliases):
                places[n.lower()] = lm.name
                if n.lower().startswith("the "):
                    places[n.lower()[4:]] = lm.name
        self.places = places
        self._places_re = re.compile(r"\b(" + _alternation(list(places)) + r")\b", re.IGNORECASE)
        rooms = [n for n, name in places.items() if hasattr(world.find(name), "min")]
        self._then_lists: list[tuple[re.Pattern[str], re.Pattern[str]]] = []
        for group in (list(names), rooms):  # a list is of people, or of rooms: never a thing among them
            if not group:
                continue
            item = r"(?:the\s+)?(?:" + _alternation(group) + r")\b"
            self._then_lists.append((
                re.compile(rf"(?P<first>(?<![\w'-])(?<!then )(?<!the ){item})"
                           rf"(?P<rest>(?:,?\s+(?:and\s+)?then\s+{item}(?![\w'-])(?!\s+ones?\b))+)",
                           re.IGNORECASE),
                re.compile(rf",?\s+(?:and\s+)?then\s+({item})(?!\s+ones?\b)", re.IGNORECASE)))
        self.kinds = {k.lower(): k for k in world.categories()} if hasattr(world, "categories") else {}
        self._found: dict[str, Any] = {}
        self._name_words: dict[str, str] | None = None

    def person(self, name: str) -> Any:
        return self.person_names.get(name.lower())

    def then_lists(self, text: str) -> str:
        """ "Ask Sofia, then Wei, then Priya whether …", "the lobby, meeting room 2 and then meeting room 4": a
        list of people or places in the order given, said as a list ("Sofia, Wei and Priya")."""
        for whole, each in self._then_lists:
            def listed(m: re.Match[str], each: re.Pattern[str] = each) -> str:
                items = [m.group("first"), *each.findall(m.group("rest"))]
                return ", ".join(items[:-1]) + " and " + items[-1]

            text = whole.sub(listed, text)
        return text

    def find(self, name: str) -> Any:
        """`world.find`, remembered: the errand reader asks about the same few names many times."""
        if name not in self._found:
            self._found[name] = self.world.find(name)
        return self._found[name]

    @property
    def name_words(self) -> dict[str, str]:
        """Each word of a person's or a place's name or of a kind (lower case) → the word as the world spells it."""
        if self._name_words is None:
            w = words()
            spelt: dict[str, str] = {}
            for name in (*[p.name for p in self.people], *[a for p in self.people for a in p.aliases]):
                for part in name.split():
                    spelt.setdefault(part.lower(), part)
            for name in (*self.places, *self.kinds, *w["plural_kinds"], *w["kind_synonyms"]):
                for part in name.split():
                    spelt.setdefault(part.lower(), part.lower())
            self._name_words = {k: v for k, v in spelt.items() if len(k) > 3 and k.isalpha()}
        return self._name_words

    def mended(self, text: str) -> tuple[str, list[tuple[str, str]]]:
        """`text` with a name typed one slip away mended ("ask sofai", "the robotcs lab"), and what was mended.

        A word is mended only when it is no English word spaCy's model knows, nor a name already, and one
        slip (a letter swapped with its neighbour, replaced, left out or doubled, the first letter kept) from
        exactly one word of a name here.  The reading then says what it took the word as.
        """
        from .coverage import one_slip
        from .pipeline import load_pipeline

        known = load_pipeline().vocab.strings
        names = self.name_words
        mended: list[tuple[str, str]] = []

        people = {w for w in names if names[w][:1].isupper()}
        asking = set(_verb_words("ask_verbs") + _verb_words("tell_verbs")) | {"with", "to", "and"}

        def mend(m: re.Match[str]) -> str:
            typed = m.group(0)
            low = typed.lower()
            if len(low) < 3 or low in names or low in known or typed in known:
                return typed
            fits = [w for w in names if one_slip(low, w) and (len(low) > 3 or sorted(low) == sorted(w))]
            before = re.findall(r"[A-Za-z]+", text[:m.start()].lower())[-1:]
            if len(fits) > 1 and before and before[0] in asking and len(set(fits) & people) == 1:
                fits = list(set(fits) & people)  # "ask sofai": a person, not the sofa
            if len(fits) != 1:
                return typed
            meant = names[fits[0]]
            mended.append((typed, meant))
            return meant

        return re.sub(r"(?<![\w'-])[A-Za-z]+(?![\w'-])", mend, text), mended

    def without_people(self, text: str) -> str:
        return self._people_re.sub(" ", text) if self._people_re is not None else text

    def people_named(self, text: str) -> list[Any]:
        if self._people_re is None:
            return []
        seen: list[Any] = []
        for m in self._people_re.finditer(text):
            p = self.person_names[m.group(1).lower()]
            if m.end() < len(text) and text[m.end():m.end() + 2] == "'s" and \
                    re.match(r"'s\s+(office|room|desk|lab)", text[m.end():]):
                continue  # "Priya's office" is a place
            if p not in seen:
                seen.append(p)
        return seen

    def place(self, text: str) -> str | None:
        """The first landmark named in `text` (its canonical name)."""
        m = self._places_re.search(text)
        return self.places[m.group(1).lower()] if m else None

    def places_in(self, text: str) -> list[str]:
        out: list[str] = []
        for m in self._places_re.finditer(text):
            name = self.places[m.group(1).lower()]
            if name not in out:
                out.append(name)
        return out

    def kind(self, noun: str) -> str | None:
        """A kind of room or thing of this world, from a noun as said ("offices", "first aid kits")."""
        w = words()
        noun = " ".join(noun.lower().replace("first aid", "first-aid").split())
        noun = re.sub(r"^(the|a|an|any|some)\s+", "", noun)
        for cand in (noun, w["plural_kinds"].get(noun, ""), w["kind_synonyms"].get(noun, ""),
                     noun[:-1] if noun.endswith("s") else "", noun[:-2] if noun.endswith("es") else ""):
            if not cand:
                continue
            cand = w["kind_synonyms"].get(cand, cand)
            if cand in self.kinds:
                return str(self.kinds[cand])
        return None

    def room_of(self, person: Any) -> str:
        found = self.world.find(person.room)
        return str(found.name) if found is not None else str(person.room)

    def visiting_order(self, kind: str) -> tuple[list[str], dict[str, str]]:
        order = getattr(self.world, "visiting_order", None)
        if order is None:
            return [lm.name for lm in self.world.of_kind(kind)], {}
        result: tuple[list[str], dict[str, str]] = order(kind)
        return result

    def unreachable(self, place: str) -> str | None:
        found = self.world.find(place)
        why = getattr(found, "unreachable", None)
        return str(why) if why else None


_GAZETTEERS: dict[int, tuple[Any, Gazetteer]] = {}


def _gazetteer(world: Any) -> Gazetteer:
    """One gazetteer per world object (its regular expressions are built once, not per errand)."""
    held = _GAZETTEERS.get(id(world))
    if held is None or held[0] is not world:
        if len(_GAZETTEERS) > 16:
            _GAZETTEERS.clear()
        held = _GAZETTEERS[id(world)] = (world, Gazetteer(world))
    return held[1]


# -- reading --------------------------------------------------------------------------------------
_YESNO = ("yes", "no")
_SOMEONE = re.compile(r"\b(anyone|anybody|someone|somebody|any one|no one|nobody|who's in|who is in|"
                      r"who is there|who's there|people)\b", re.IGNORECASE)
_EVERY = re.compile(r"\b(every single|every|each of the|each|all of the|all the|all|round the|around the|"
                    r"both of the|both the|both|either of the|along the)\s+"
                    r"([a-z][a-z -]*?)(?=$|[,.?!:;]|\s+(?:for|and|to|in|on|then|is|are|have|has|that|with|along|off|"
                    r"down|at|near|by|across|"
                    r"please|of|looking|if|whether|,|(?:east|west|north|south) of))", re.IGNORECASE)
_REPORT = re.compile(r"\b(come back and (?:tell|let) me(?: know)?|come (?:and )?tell me|report back(?: to me)?|"
                     r"come back with|"
                     r"let me know|tell me|get back to me|back to me with everything|report to me|give me|"
                     r"(?:come )?back to me with|"
                     r"come back and report|ping me|fill me in|keep me posted|give me a shout|"
                     r"drop me a (?:line|message)|"
                     r"message me|update me)\b(.*)$", re.IGNORECASE)
_COME_BACK = re.compile(r"^(?:and\s+)?(?:then\s+)?(?:come (?:straight )?back(?: here| to me)?(?: again)?|"
                        r"return(?: to me)?|"
                        r"(?:go|head|get|pop|nip|run|hurry|scoot|zip|whizz|come straight) back|back here|"
                        r"back to me)$", re.IGNORECASE)


@dataclass
class _Context:
    people: list[Any] = field(default_factory=list)  # the people the last clause was about
    last_asks: list[AskStep] = field(default_factory=list)  # the question(s) just asked
    last_looks: list[tuple[str, LookStep]] = field(default_factory=list)  # (room, look) just made
    groups: dict[str, list[str]] = field(default_factory=dict)  # group -> keys, in order asked
    keys: set[str] = field(default_factory=set)
    here: str | None = None
    background: list[str] = field(default_factory=list)  # sentences taken as context, in order
    mentioned_thing: str | None = None  # the last kind of thing a background sentence named ("the spare chairs")
    mentioned: str | None = None  # the last place a sentence named ("a delivery for someone in the design lab")
    every: list[str] = field(default_factory=list)  # the rooms "each one" ranges over
    every_kind: str | None = None  # their kind
    consumed: set[str] = field(default_factory=set)  # words read by a shape that makes no step of its own
    asks_all: list[AskStep] = field(default_factory=list)  # every question asked, in order
    last_looks_all: list[tuple[str, LookStep]] = field(default_factory=list)  # every look made, in order
    indirects: dict[str, str] = field(default_factory=dict)  # key -> the question as the teacher said it
    told: str | None = None  # the last message passed on ("… and Daniel too")
    branch_look: tuple[str, str, bool] | None = None  # inside "if there is one / if not": (room, kind, found)
    told_question: str | None = None  # a question the teacher stated before "ask him" ("I need to know if …")
    told_direct: bool = False  # ... said as a direct question ("Which day suits Hannah …?")
    count_wanted: bool = False  # "how many of A, B and C …?": the report is a count
    last_thing: str | None = None  # the last "a coffee" said, for a later "if he wants one"
    someone_word: str = "anyone"  # how the teacher said "a person" ("anybody", "someone")
    free_keys: set[str] = field(default_factory=set)  # looks for someone that ask whether a room is free
    left_out: dict[str, str] = field(default_factory=dict)
    question: tuple[str, tuple[str, ...], str] | None = None  # the last question's words, choices and group
    indirect: str = ""  # the last question as the teacher said it ("she needs the projector")
    recent_visits: list[str] = field(default_factory=list)  # places just visited, for "in each one"
    drop_visits: int = 0  # how many of those a later "in each one" takes over
    latest: str = ""  # the key of the last question asked or look made
    pending: tuple[str, str, str, bool] | None = None
    pending_hole: bool = False  # "office 14, anyone?": the answer told back as it is
    pending_which: bool = False  # the teacher asked a question of every room: which ones is told back
    called: dict[str, str] = field(default_factory=dict)  # room -> what the teacher called it ("boardroom")
    search: list[tuple[str, LookStep]] = field(default_factory=list)  # rooms looked in one after another, until found
    search_plan: list[str] = field(default_factory=list)  # "usually in the print room but it might be in …"
    sought: str | None = None  # "look for Ben": the person to find, before where
    thing_said: dict[str, str] = field(default_factory=dict)  # kind -> the teacher's word ("step ladder")
    free_word: str = "free"  # how the teacher asked whether a room is free ("is it empty?")
    photo_said: str | None = None  # the thing last photographed, as the teacher said it
    branch_answer: tuple[AskStep, str] | None = None  # inside "if she did / if not": the question and its answer
    text: str = ""  # the whole errand, as prepared: what a clause says later ("… and tell me which one's empty")
    said: list[str] = field(default_factory=list)  # the sentences and clauses read before this one, in order
    unknown_thing: str | None = None  # a thing to find that the world has no kind for ("the projector")
    found: str | None = None  # while reading "when you find him, ask him …": he is where he was found

    def the(self, room: str) -> str:
        """A room as said back, in the teacher's word for it: "the boardroom", "office 9"."""
        name = self.called.get(room, room)
        return name if re.match(r"^(?:office|meeting room|store cupboard) \d|^[A-Z]\w*'s ", name) else f"the {name}"


class _Unread(Exception):
    """A clause the reader has no shape for: the errand is asked about, never guessed."""


class _Refused(Exception):
    pass


def read_errand(text: str, world: Any, so_far: Program | None = None,
                background: list[str] | None = None) -> ErrandReading | None:
    """The errand in `text` (a world with people, places and kinds), or None when it is not an errand: a
    teaching instruction ("turn left until you see the cone") is the teaching reader's.  The task
    taught so far (`so_far`, a chat's earlier turns): "then come back and tell me what she said" reports its
    question."""
    if world is None or not getattr(world, "people", None):
        return None
    gaz = _gazetteer(world)
    prepared = prepare(text)
    prepared = re.sub(r"(?:^|(?<=[.!?]\s))(?P<place>[A-Za-z][\w' ]{2,30}?):\s*(?P<q>(?:is|are)\b[^?.!]*?)\s+there\b",
                      lambda m: f"{m.group('q')} in {m.group('place')}" if gaz.places.get(m.group("place").lower()) or
                      gaz.places.get("the " + m.group("place").lower()) else m.group(0), prepared)
    # ("Robotics lab: is the toolbox there?": is the toolbox in the robotics lab)
    if gaz.person_names:  # "ask sofia tea or coffee": a name typed in lower case is still the name
        prepared = re.sub(r"\b(" + _alternation(list(gaz.person_names)) + r")\b",
                          lambda m: m.group(1) if m.group(1)[:1].isupper() or m.group(1).lower() in _COMMON_WORDS
                          else m.group(1)[:1].upper() + m.group(1)[1:], prepared, flags=re.IGNORECASE)
    asked_before = so_far is not None and any(
        isinstance(v.content, Do) and v.content.action.name in ("Ask", "LookFor") for v in so_far.vertices)
    if not _is_errand(prepared, gaz) and not (asked_before and (_ANSWER_WORDS.search(prepared) or
                                                                 _FOUND_LEAD.match(_strip_lead(prepared)))):
        return None  # after a question, "if he does, tell him …" is the errand's, not a new yes/no question
    reading = ErrandReading(steps=[])
    ctx = _Context(here=None, text=prepared)
    if so_far is not None:
        _seed(ctx, so_far, gaz)
        if _changes_earlier(prepared) and (ctx.asks_all or ctx.last_looks_all):
            # "sorry, not Ben", "skip 13 and 14", "for everyone who says yes": a change to steps already
            # taught, which an added step would get wrong
            reading.questions.append("That sounds like a change to what you told me before, and I can't make "
                                     "changes from an errand's words yet. Say it as an edit of a step (for "
                                     "example “change step 2 to ask Wei …”, “delete step 3”), or “start again” "
                                     "and say the whole errand with the change.")
            reading.changes_earlier = True
            return reading
    ctx.background = [b.strip().rstrip(".") for b in background or []]  # said in earlier turns of a chat
    ctx.said = list(ctx.background)  # what "it" may stand for: "… the server room" (turn 1), "in there" (turn 2)
    for said in ctx.background:  # "bring me a coffee" (refused), then "just ask Sofia if she wants one": a coffee
        things = re.findall(r"\b(an? (?!few\b|bit\b|lot\b|minute\b|word\b|quick\b)[a-z][a-z-]+)\b", said.lower())
        ctx.last_thing = things[-1] if things else ctx.last_thing
        named = gaz.people_named(said)  # "take these printouts to Lena" (refused), then "just tell her …": Lena
        ctx.people = named if len(named) == 1 else ctx.people
    prepared = _corrected(prepared, gaz)
    prepared, mended = gaz.mended(prepared)
    # "First Ben, then Lena:": a list of them in that order
    prepared = re.sub(r"(?<![\w'])(?:first|start with)\s+(?=[A-Z][a-z]+,?\s+(?:and\s+)?then\b)", "", prepared,
                      flags=re.IGNORECASE)
    prepared = gaz.then_lists(prepared)
    reading.assumptions += [f"I took “{typed}” as {meant}." for typed, meant in mended]
    when = re.match(r"^(?:before|by|after|at) (?:the )?[\w' ]{2,30}?(?: starts| begins| finishes| ends)?,\s*", prepared,
                    re.IGNORECASE)
    if when:  # "Before the 3 o'clock starts, find out …": the robot goes now; it can't watch the clock
        reading.assumptions.append(f"I'll do it straight away (“{when.group(0).strip(' ,')}”: I can't wait for a "
                                   "time).")
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", when.group(0))))
        prepared = prepared[when.end():]
    read_sentences: list[str] = []
    for sentence in _how_many_rewritten(_vocatives_joined(_sentences(prepared), gaz), gaz):
        heading = re.match(r"^(?P<head>[A-Za-z][\w', ]{2,40}?)(?:!|:)\s*(?P<rest>.*)$", sentence.strip())
        listed = heading and re.fullmatch(r"(?:(?:" + _alternation(list(gaz.person_names)) + r")(?:,\s*|\s+and\s+)?)+",
                                          heading.group("head").strip(), re.IGNORECASE)
        if heading and listed and len(gaz.people_named(heading.group("head"))) > 1 and \
                re.match(r"(?:ask|tell|check with)\s+(?:each|all|both)\s+of\s+them\b",
                         _strip_lead(heading.group("rest")), re.IGNORECASE):
            # "Ben and Lena: ask each of them whether …": them, in that order
            sentence = re.sub(r"\b(?:each|all|both)\s+of\s+them\b", heading.group("head").strip(),
                              heading.group("rest"), count=1, flags=re.IGNORECASE)
            heading = None
        if heading and _is_heading(heading.group("head"), gaz):
            # "Team day planning! Ask …", "Christmas party poll: ask …", "Three things, in this order: …"
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", heading.group("head"))))
            sentence = heading.group("rest")
            if not sentence.strip(" .!?"):
                continue
        office = re.fullmatch(r"(?:(?:go|pop|nip|head) (?:to|over to|along to|up to) )?(?P<who>[A-Z][a-z]+)'s "
                              r"(?:office|desk|room)(?: please| pls| first)?[.!]*", _strip_lead(sentence.strip()))
        if office and gaz.person(office.group("who")) is not None:
            ctx.people = [gaz.person(office.group("who"))]  # "Marco's office pls. Ask him …": him, there
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", sentence)))
            read_sentences.append(sentence)
            continue
        if re.fullmatch(r"(?:i need|i'd like|i want|give me|get me|just)? ?(?:a|the) (?:count|number|total|tally)"
                        r"(?: please| of them| of yeses)?[.!]*", sentence.strip().lower()):
            ctx.count_wanted = True  # "… ask whoever's there if they'd like a mouse mat. I need a count."
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", sentence)))
            read_sentences.append(sentence)
            continue
        sentence = re.sub(r"^(?P<who>(?:and )?whoever(?:'s| is)(?: (?:in|at|sitting in|working in))? [^:,]+?)[:,]\s*"
                          r"(?:(?:could|can|would) you |please )?(?P<verb>ask|tell) (?:them|him|her)\b",
                          r"\g<verb> \g<who>", sentence, flags=re.IGNORECASE)  # "Whoever's in X - ask them …"
        if _only_these(sentence, gaz, ctx, reading):
            read_sentences.append(sentence)
            continue
        teacher_asks = any(_TEACHER_ASKS.match(_strip_lead(c)) or _CHECK_FOR_ME.match(_strip_lead(c))
                           for c in re.split(r"[:,]\s*", sentence))
        ctx.mentioned = gaz.place(sentence.split(":")[0]) if ":" in sentence and gaz.place(sentence.split(":")[0]) \
            else ctx.mentioned
        wanted = _WANT_TO_KNOW.match(_strip_lead(sentence))
        lot = re.match(r"^how many (?:of )?(?:the )?(?:people in (?:the )?)?(?P<room>[a-z0-9 ]+?)"
                       r"(?: lot| people| team| folk| crowd)? (?P<rest>(?:are|is|want|wants|can|will|would|have|has|"
                       r"heard|need|fancy)\b.+)$", _strip_lead(sentence), re.IGNORECASE)
        room_lot = gaz.place(lot.group("room")) if lot else None
        if lot and room_lot is not None and [p for p in gaz.people if gaz.room_of(p) == room_lot]:
            # "How many of the design lab lot are up for the team photo?": a count of the people there
            ctx.people = [p for p in gaz.people if gaz.room_of(p) == room_lot]
            ctx.told_question, ctx.told_direct = "they " + lot.group("rest").strip(" ?."), False
            ctx.count_wanted = True
            read_sentences.append(sentence)
            continue
        short = re.fullmatch(r"(?P<room>[\w' -]+?)[,:]?\s+(?:anyone|anybody|someone|somebody)"
                             r"(?: there| in| in there)?\?",
                             _strip_lead(sentence.strip()) + ("?" if sentence.strip().endswith("?") else ""),
                             re.IGNORECASE)
        if short and gaz.place(short.group("room")) and hasattr(gaz.find(gaz.place(short.group("room")) or ""), "min"):
            room = gaz.place(short.group("room"))
            assert room is not None
            reading.steps += _look_in([room], "person", gaz, ctx)
            ctx.someone_word = re.search(r"(anyone|anybody|someone|somebody)", sentence, re.IGNORECASE).group(1).lower()  # type: ignore[union-attr]
            read_sentences.append(sentence)
            ctx.pending_hole = True
            continue
        stated = _stated_question(sentence, gaz)
        if stated is not None:
            ctx.people, ctx.told_question, ctx.told_direct = stated[0], stated[1], True
            read_sentences.append(sentence)
            continue
        if wanted and gaz.people_named(wanted.group("rest")):
            # "I need to know if Marco can cover reception": the question, asked by "could you ask him"
            people = gaz.people_named(wanted.group("rest"))
            rest = wanted.group("rest").strip(" ?.")
            if wanted.group("many"):
                rest = re.sub(r"^(?:of\s+)?(?:(?:" + _alternation([p.name for p in people]) +
                              r")(?:,\s*|\s+and\s+|\s+)?)+", "they ", rest, flags=re.IGNORECASE)
                ctx.count_wanted = True
            ctx.people = people
            ctx.told_question, ctx.told_direct = rest, False
            read_sentences.append(sentence)
            continue
        if _is_context(sentence, gaz) and not _FOR_EACH_WHO.match(_strip_lead(sentence)):
            ctx.background.append(sentence.strip().rstrip("."))
            ctx.said.append(sentence)
            ctx.mentioned = gaz.place(sentence) or ctx.mentioned
            for noun in re.findall(r"\b(?:the|an?|my|our|his|her|their) ([a-z][a-z -]*?)"
                                   r"(?=\s+(?:for|got|is|are|has|was|in|at|and|,|'s)\b|[,.]|"
                                   r"'s|$)", sentence.lower()):
                said = noun.split()
                # "I need a printer up on the north side": the longest run of first words that is a kind
                n = next((n for n in range(min(len(said), 4), 0, -1) if gaz.kind(" ".join(said[:n])) is not None), 0)
                kind = gaz.kind(" ".join(said[:n])) if n else None
                if kind is not None and kind not in _ROOM_KINDS:
                    ctx.mentioned_thing = kind
                    ctx.thing_said.setdefault(kind, " ".join(said[:n]))  # "the step ladder", as the teacher said it
            named = gaz.people_named(sentence)
            if named:
                ctx.people = named
            plan = re.search(r"\busually (?:in|at) (?P<a>[\w' ]+?)(?:,| but| or| and)+ (?:it|he|she|they)"
                             r"(?:'s| is| are)? (?:might|may|could|sometimes|also)(?: also)?(?: be)? (?:in|at) "
                             r"(?P<b>[\w' ]+?)[.!]*$",
                             sentence, re.IGNORECASE)
            if plan and gaz.place(plan.group("a")) and gaz.place(plan.group("b")):
                ctx.search_plan = [gaz.place(plan.group("a")), gaz.place(plan.group("b"))]  # type: ignore[list-item]
                subject = re.match(r"^(?:the|my|our|a) ([a-z][a-z -]*?)(?:'s|\s+is|\s+has|\s+was)\b", sentence.lower())
                if subject and gaz.kind(subject.group(1)) is None and gaz.person(subject.group(1)) is None:
                    ctx.unknown_thing = subject.group(1)
                ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", sentence)))
                continue  # where to look, one room after the other: used when "once you've found it" comes
            reading.assumptions.append(f"I took “{sentence.strip()}” as background, not as something to do.")
            bought = re.search(r"\b(?:ordering|getting|buying|bringing in|having|doing)\s+(?:some\s+)?([a-z]+s)\b"
                               r"(?!\s+of\b)", sentence.lower())
            if bought and bought.group(1) not in ("drinks", "things", "lots", "loads"):
                noun = bought.group(1)  # "we're ordering bagels for everybody": a later "one" is a bagel
                singular = noun[:-3] + "y" if noun.endswith("ies") else noun[:-2] if noun.endswith(("ches", "shes")) \
                    else noun[:-1]
                ctx.last_thing = f"{'an' if singular[:1] in 'aeiou' else 'a'} {singular}"
            continue
        sentence = _same_again(sentence, gaz)
        sentence = re.sub(r"\b(?:tell|let) (?:the ones|those|everyone|everybody|anyone|anybody|all the ones|whoever)"
                          r" (?:who|that) (?P<say>says?|said) (?P<v>yes|no) (?:to )?(?P<what>\w.*?)(?=[.!?]*$)",
                          lambda m: f"for everyone who says {m.group('v')}, tell them to {m.group('what')}"
                          if not re.match(r"(?:know|that)\b", m.group("what")) else m.group(0),
                          sentence, flags=re.IGNORECASE)  # "… and tell the ones who say yes to meet at 2"
        # "if either of them hasn't, tell them …": whoever of them answered no
        sentence = re.sub(r"\bif (?:either|any|one|none) of (?:them|you) (?P<no>hasn't|haven't|doesn't|don't|can't|"
                          r"isn't|aren't|won't|wasn't|didn't|says no|said no)\b"
                          r"(?:\s+(?:got|done|had)\s+(?:one|it|them))?(?=\s*,)",
                          "for everyone who says no", sentence, flags=re.IGNORECASE)
        sentence = re.sub(r"\bif (?:either|any|one) of (?:them|you) (?:has|have|does|do|can|is|are|will|did|says yes|"
                          r"said yes|wants one|want one)\b(?:\s+(?:got|done|had)\s+(?:one|it|them))?(?=\s*,)",
                          "for everyone who says yes", sentence, flags=re.IGNORECASE)
        if len(ctx.people) == 1:  # "Is Tom in today? Have a look in his office.": Tom's office
            sentence = re.sub(r"\b((?:have a )?look|check|pop|go|head|nip|swing)((?: (?:in|into|round|around|to|"
                              r"over to|by))?) (?:his|her|their) (?:office|room)\b",
                              lambda m: f"{m.group(1)}{m.group(2)} {gaz.room_of(ctx.people[0])}", sentence,
                              flags=re.IGNORECASE)
        read_sentences.append(_strip_reasons(sentence))  # the teacher's reason is theirs, not a step
        previous: str | None = None
        for clause in _clauses(sentence):
            if previous is not None:  # what "it" may stand for later: the clauses read so far
                ctx.said.append(previous)
            previous = clause
            bare = _strip_lead(clause)
            if not bare or _is_filler(bare) or _is_filler(clause):
                ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", clause)))  # "Thanks a million"
                continue
            thing = re.findall(r"\b(an? (?!few\b|bit\b|lot\b|minute\b|word\b|quick\b)[a-z][a-z-]+)\b", bare.lower())
            if thing:
                ctx.last_thing = thing[-1]
            if _is_context(bare, gaz) and not re.search(r"\?$", clause) and not _FOR_EACH_WHO.match(bare) and \
                    re.search(r"\b(?:is|are|was|were|has|have|works?|sits?|lives?)\b|'s\b(?! (?:office|desk|room|"
                              r"lab|one|team|boss|door|place))|'re\b", bare):
                # "nobody works there", "she's on leave": the reason, not a step
                ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", bare)))
                reading.assumptions.append(f"I took “{bare}” as background, not as something to do.")
                continue
            if re.search(r"\[[^\]]+\]", bare):  # a correction the reader could not apply
                shown = re.sub(r" ?\[[^\]]+\] ?", " … ", bare)
                reading.questions.append(f"I'm not sure what you corrected in “{shown}”. "
                                         "Could you say that part again the way you mean it?")
                continue
            way_back = re.match(r"^(?:oh,?\s+)?(?:and\s+)?on (?:your|the) way (?:back|home)(?: here)?[,\s]+"
                                r"(?P<rest>\S.*)$", clause.strip(), re.IGNORECASE)
            homes = [i for i, st in enumerate(reading.steps) if isinstance(st, Visit) and st.place == "home"]
            home_at = homes[-1] if homes else None
            if way_back and home_at is not None:  # "… and tell me. Oh and on your way back ask Marco …": before home
                try:
                    got = _read_clause(way_back.group("rest"), gaz, ctx, reading)
                except _Unread as unread:
                    reading.questions.append(str(unread) or f"I'm not sure what “{bare}” asks me to do in this "
                                             "errand. Could you say that part another way?")
                    continue
                ctx.consumed.update(*(_forms(w) for w in ("on", "your", "the", "way", "back", "home")))
                reading.steps[home_at:home_at] = got
                continue
            try:
                before = len(ctx.recent_visits)
                got = _read_clause(bare, gaz, ctx, reading)
                if ctx.drop_visits:
                    kept = [st for st in reading.steps]
                    for place in reversed(ctx.recent_visits[-ctx.drop_visits:]):
                        at = max(i for i, st in enumerate(kept) if isinstance(st, Visit) and st.place == place)
                        del kept[at]
                    reading.steps[:] = kept
                    ctx.drop_visits = 0
                    ctx.recent_visits.clear()
                elif len(ctx.recent_visits) == before:
                    ctx.recent_visits.clear()
                reading.steps.extend(got)
            except _Refused as refusal:
                reading.refusals.append(str(refusal))
            except _Unread as unread:
                reading.questions.append(str(unread) or
                                         f"I'm not sure what “{bare}” asks me to do in this errand. "
                                         "Could you say that part another way?")
        if previous is not None:
            ctx.said.append(previous)
        if teacher_asks and len(ctx.last_looks) > 1 and sentence.rstrip().endswith("?"):
            ctx.pending_which = True
        if teacher_asks and ctx.last_looks and len(ctx.last_looks) == 1 and sentence.rstrip().endswith("?") and \
                not any(isinstance(st, Branch) and st.key == ctx.last_looks[-1][1].key for st in reading.steps):
            # (a look the errand branches on is used, not told: "see if the boardroom's free, and if it is, …")
            room, look = ctx.last_looks[-1]
            free = re.search(r"\b(?:free|empty|available)\b", sentence, re.IGNORECASE)
            ctx.free_word = free.group(0).lower() if free else "free"  # "is the kitchen empty?": told as asked
            ctx.pending = (look.key, room, look.kind, free is not None)
    if ctx.told_question and ctx.people:  # the teacher's question, never asked by a later clause: ask it now
        reading.steps += _ask_told(list(ctx.people), gaz, ctx)
    if ctx.count_wanted and ctx.here != "home" and reading.steps and not reading.questions:
        reading.steps += _report("how many", gaz, ctx)  # "how many of them …?": the count is told back
    if ctx.pending is not None and any(isinstance(st, SayStep) and "{" + ctx.pending[0] + "}" in st.words
                                       for st in _walk(reading.steps)):
        ctx.pending = None  # "could you check whether anyone's in the kitchen and let me know?": told once
    if ctx.pending is not None and reading.steps:  # "is anyone in office 13?": the answer is told back
        reading.steps += [*_go("home", ctx), _answer_teacher(ctx)]
    elif ctx.pending_which and ctx.here != "home":  # "every meeting room: is there a whiteboard in it?"
        reading.steps += _report("which", gaz, ctx)
    elif ctx.pending_hole and ctx.here != "home" and reading.steps:
        reading.steps += _report("", gaz, ctx)
    if not reading.steps and not reading.questions and not reading.refusals:
        return None
    if ctx.left_out and reading.steps:
        for room, why in ctx.left_out.items():
            reading.assumptions.append(f"I left out {room}: {_reason(why, room)}.")
    for place in dict.fromkeys(_visited(reading.steps)):  # "photograph the server rack": it is in the locked room
        locked = _locked_in(place, gaz)
        if locked is not None and locked not in reading.refusals:
            reading.refusals.append(locked)
            reading.steps = _without_visit(reading.steps, place)  # the rest offered is what can be done there
    if reading.steps:
        reading.steps = _reports_per_branch(_complements_joined(_looks_once(_visits_merged(reading.steps))), ctx)
        reading.program = compile_steps(reading.steps)
        if reading.complete:
            left = _unaccounted(read_sentences, reading.program, gaz, ctx.consumed)
            if left:
                phrase, sentence = left
                reading.questions.append(f"I didn't follow “{phrase}” in “{sentence}”: what should I do with "
                                         "it? Say that part another way, or say the errand without it.")
    return reading


def _visits_merged(steps: list[Step]) -> list[Step]:
    """ "Tell Priya, Marco and Daniel …? And ask each of them if …": one round, each person told and asked in one
    visit, not two rounds of the same rooms in the same order."""
    def rounds(at: int) -> list[tuple[str, list[Step]]]:
        out: list[tuple[str, list[Step]]] = []
        i = at
        while i < len(steps) and isinstance(steps[i], Visit) and steps[i].place != "home":  # type: ignore[union-attr]
            place = steps[i].place  # type: ignore[union-attr]
            j = i + 1
            while j < len(steps) and isinstance(steps[j], SayStep | AskStep):
                j += 1
            if j == i + 1 or any(p == place for p, _ in out):
                break
            out.append((place, list(steps[i + 1:j])))
            i = j
        return out

    for at in range(len(steps)):
        first = rounds(at)
        if len(first) < 2:
            continue
        size = 1 + sum(len(s) for _, s in first) + len(first) - 1
        second = rounds(at + size)
        if [p for p, _ in second] == [p for p, _ in first]:
            merged: list[Step] = []
            for (place, a), (_, b) in zip(first, second, strict=True):
                merged += [Visit(place), *a, *b]
            end = at + size + 1 + sum(len(s) for _, s in second) + len(second) - 1
            return [*steps[:at], *merged, *steps[end:]]
    return steps


def _keys_asked(steps: list[Step]) -> set[str]:
    out: set[str] = set()
    for st in steps:
        if isinstance(st, AskStep | LookStep):
            out.add(st.key)
        elif isinstance(st, Branch):
            out |= _keys_asked(st.then) | _keys_asked(st.orelse)
    return out


def _reports_per_branch(steps: list[Step], ctx: _Context) -> list[Step]:
    """ "Ask Wei if he's free at 4. If not, ask whether half 4 works instead. Let me know.": the second answer
    exists only when he said no, so each way comes back and says its own answers (one report after the branch
    would tell an answer never asked)."""
    home = next((i for i, st in enumerate(steps) if isinstance(st, Visit) and st.place == "home"), None)
    if home is None or not all(isinstance(st, SayStep) for st in steps[home + 1:]) or home + 1 == len(steps):
        return steps
    says = [st for st in steps[home + 1:] if isinstance(st, SayStep)]
    told = {h.strip("{}").split("=")[0].strip() for st in says for h in re.findall(r"\{[^}]+\}", st.words)}
    top = {st.key for st in steps[:home] if isinstance(st, AskStep | LookStep)}
    branch = next((st for st in reversed(steps[:home]) if isinstance(st, Branch)), None)
    if branch is None or told <= top or not told:
        return steps
    inside, other = (branch.then, branch.orelse) if told & _keys_asked(branch.then) else (branch.orelse, branch.then)
    if not told <= top | _keys_asked(inside) or _keys_asked(other):
        return steps
    outer = next((st for st in steps[:home] if isinstance(st, AskStep) and st.key == branch.key), None)
    if outer is None:
        return steps
    outer_said = _report_one(outer, ctx.indirects.get(outer.key, ""))
    known = _as_answered(outer_said, outer.key, branch.value) if outer.choices == _YESNO and \
        outer.key not in told else None
    inside.extend([Visit("home"), *([SayStep(known)] if known else []), *says])  # "Wei is not free at 4", then …
    other.extend([Visit("home"), SayStep(outer_said)])
    return steps[:home]


def _as_answered(said: str, key: str, value: str) -> str | None:
    """ "Wei is free at 4: {answer/Wei}" as the answer it had on this way: "Wei is not free at 4" (no), "Wei is
    free at 4" (yes); None when the words are not of that shape."""
    bare = said.removesuffix(f": {{{key}}}")
    if bare == said or "{" in bare:
        return None
    if value == "yes":
        return bare
    if value != "no":
        return None
    aux = re.match(r"^(\S+(?: \S+)?? (?:is|are|was|were|can|could|will|would|has|have|should|had))\b(.*)$", bare)
    if aux:
        return f"{aux.group(1)} not{aux.group(2)}"
    verb = re.match(r"^(\S+) (\w+s)\b(.*)$", bare)  # "Sofia wants a coffee" → "Sofia does not want a coffee"
    return f"{verb.group(1)} does not {speech_base(verb.group(2))}{verb.group(3)}" if verb else None


def _looks_once(steps: list[Step]) -> list[Step]:
    """ "Have a look in meeting room 2 and see if anyone's in there": one look, said twice.  A look straight
    after the same look (nothing between) is dropped, and what used its answer uses the first one's."""
    out: list[Step] = []
    same: dict[str, str] = {}
    for st in steps:
        if isinstance(st, LookStep) and out and isinstance(out[-1], LookStep) and out[-1].kind == st.kind:
            same[st.key] = out[-1].key
            continue
        out.append(st)
    if not same:
        return steps

    def renamed(st: Step) -> Step:
        if isinstance(st, SayStep):
            words = st.words
            for old, new in same.items():
                words = words.replace("{" + old + "}", "{" + new + "}")
            return SayStep(words)
        if isinstance(st, Branch):
            return Branch(same.get(st.key, st.key), st.value, [renamed(t) for t in st.then],
                          [renamed(t) for t in st.orelse])
        return st

    return [renamed(st) for st in out]


def _visited(steps: list[Step]) -> list[str]:
    """Every place the steps go to, in branches too."""
    return [st.place for st in _walk(steps) if isinstance(st, Visit)]


def _without_visit(steps: list[Step], place: str) -> list[Step]:
    """The steps without going to `place` and what is done there (its photo, its look) until the next visit."""
    out: list[Step] = []
    there = False
    for st in steps:
        if isinstance(st, Visit):
            there = st.place == place
            if there:
                continue
        elif isinstance(st, PhotoStep | LookStep) and there:
            continue
        out.append(st)
    return out


def _locked_in(place: str, gaz: Gazetteer) -> str | None:
    """Why the robot cannot get to `place` (it, or the room it stands in, cannot be reached), or None."""
    why = gaz.unreachable(place)
    if why:
        return f"I can't get into {place}: {_reason(why, place)}."
    found = gaz.find(place)
    room = gaz.world.room_of(found.pose.x, found.pose.y) if found is not None and hasattr(found, "pose") else None
    why = gaz.unreachable(room.name) if room is not None else None
    return f"I can't get to the {place}: it is in the {room.name}, and {why}." if why and room is not None else None
    # (the words of sim.planner.unreachable, which the chat and `igl check` say; the reader cannot import sim)


def _complements_joined(steps: list[Step]) -> list[Step]:
    """ "If there is one, take a photo; if not, tell Marco": two sentences, one choice.  A branch on an answer
    with nothing otherwise, followed by a branch on the other yes/no answer of the same key, is one branch."""
    out: list[Step] = []
    for step in steps:
        if isinstance(step, Branch):
            step.then, step.orelse = _complements_joined(step.then), _complements_joined(step.orelse)
            last = step.then[-1] if step.then else None
            if isinstance(last, Branch) and last.key == step.key and not last.orelse and not step.orelse and \
                    {last.value, step.value} == set(_YESNO):  # "if it is, take a pic of it, if not come back …"
                step.then, step.orelse = step.then[:-1], last.then
            before = out[-1] if out else None
            if isinstance(before, Branch) and before.key == step.key and not before.orelse and not step.orelse and \
                    {before.value, step.value} == set(_YESNO):
                before.orelse = step.then
                continue
        out.append(step)
    return out


def _stem(word: str) -> str:
    word = word.lower().strip("'")
    return re.sub(r"'(?:s|re|ve|d|ll)$", "", word)


@cache
def _forms(word: str) -> frozenset[str]:
    """A word and the forms a step may hold it in: "heard" → hear, "offices" → office, "takes" → take."""
    w = _stem(word)
    out = {w, speech_base(w)}
    for suffix in ("ing", "ed", "es", "s", "d"):
        if w.endswith(suffix) and len(w) - len(suffix) >= 2:
            out.add(w[: -len(suffix)])
            out.add(w[: -len(suffix)] + "e")
    return frozenset(out)


def _unaccounted(sentences: list[str], program: Program, gaz: Gazetteer,
                 consumed: set[str]) -> tuple[str, str] | None:
    """The first run of content words of the errand that no step holds: honesty by construction, a reading
    is complete only when every word is used, a filler, or a word of the shapes that read it."""
    used: set[str] = set(consumed)

    def add(text: str) -> None:
        for w in re.findall(r"[A-Za-z][A-Za-z'-]*", text):
            used.update(_forms(w))

    for v in program.vertices:
        c = v.content
        call = getattr(c, "action", None) or getattr(c, "condition", None)
        if call is None:
            continue
        for n, arg in enumerate(call.args):
            for a in (arg if isinstance(arg, tuple) else (arg,)):
                if isinstance(a, str):
                    if call.name == "Ask" and n == 1:  # a person named inside a question is not asked:
                        a = gaz.without_people(a)      # "… or coffee, and Daniel too?" leaves Daniel out
                    add(a.replace("-", " "))
                    add(a)
                    found = gaz.find(a)
                    if found is not None:
                        for alias in (found.name, *found.aliases, getattr(found, "category", None) or ""):
                            add(alias.replace("-", " "))
                            add(alias)
                    if call.name == "LookFor":
                        for lm in gaz.world.of_kind(a):
                            for alias in (lm.name, *lm.aliases):
                                add(alias.replace("-", " "))
                    person = gaz.person(a)
                    if person is not None:
                        for alias in (person.name, *person.aliases, person.room):
                            add(alias)
    known = _known_words()
    for sentence in sentences:
        tokens = re.findall(r"[A-Za-z][A-Za-z'-]*|\d+", sentence)
        run: list[str] = []
        for t in [*tokens, ""]:
            stem = _stem(t) if t else ""
            if t and not t.isdecimal() and not (_forms(t) & used) and not (_forms(t) & known) and len(stem) > 2:
                run.append(t)
            elif run:
                return " ".join(run), sentence.strip()
    return None


@cache
def _known_words() -> frozenset[str]:
    """Words that need no step of their own: the shapes' words, politeness, openers, function words."""
    w = words()
    known = {_stem(x) for x in w["shape_words"]} | {_stem(x) for phrase in w["politeness"] + w["openers"] +
                                                     w["greetings"] + w["report_phrases"] + w["come_back"] +
                                                     w["if_yes"] + w["if_no"] for x in phrase.split()}
    return frozenset(known | {_stem(x) for x in _STOPWORDS | _FUNCTION})


_FUNCTION = {"the", "a", "an", "to", "of", "and", "or", "is", "are", "be", "you", "your", "for", "in", "on", "at",
             "it", "if", "me", "my", "i", "please", "can", "could", "would", "will", "do", "does", "did", "o'clock",
             "today", "tomorrow", "tonight", "morning", "afternoon", "evening", "week", "monday", "tuesday",
             "wednesday", "thursday", "friday", "minute", "minutes", "hour", "half", "past", "quarter"}


_CHECK_FOR_ME = re.compile(r"^(?:check|see|find out|look and see)\s+(?:if|whether|that)\s+(?:there(?:'s| is| are)\b|"
                           r"(?:anyone|anybody|someone|somebody)(?:'s)?\s+(?:is\s+|are\s+)?(?:in|at|there)\b|"
                           r"(?:the )?[a-z0-9' ]+?(?:'s| is| are) "
                           r"(?:free|empty|in use|occupied|busy|available|taken)\b)|"
                           r"^(?:check|see)\s+(?:the )?[a-z0-9' ]+?(?:'s| is) "
                           r"(?:free|empty|in use|occupied|busy|available|taken)\b",
                           re.IGNORECASE)
"""A look asked as a question to the robot ("can you check whether the kitchen's empty?"): told back."""
_TEACHER_ASKS = re.compile(r"^(?:(?:is|are)\s+(?:there\s+)?)?(?:anyone|anybody|someone|somebody)(?:'s)?\s+(?:in|at|"
                           r"there)\b|"
                           r"^(?:is|are)\s+(?:there|anyone|anybody|someone|somebody|it|they|"
                           r"(?:the )?[a-z0-9' ]+ (?:free|empty|in use|occupied|busy|available|taken)|"
                           r"[A-Z][a-z]+ (?:in|at (?:his|her) desk|around)|"
                           r"(?:the|a|an|any|my|our) [a-z][\w -]*? (?:still )?(?:in|at) )\b", re.IGNORECASE)


def _answer_teacher(ctx: _Context) -> Branch:
    """The answer to the teacher's own question, said both ways."""
    assert ctx.pending is not None
    key, room, kind, free = ctx.pending
    ctx.pending = None
    the = ctx.the(room)
    if kind == "person" and free:
        return Branch(key, "no", [SayStep(f"{_sentence(the)} is {ctx.free_word}")], [SayStep(f"Someone is in {the}")])
    if kind == "person":
        return Branch(key, "yes", [SayStep(f"Someone is in {the}")], [SayStep(f"Nobody is in {the}")])
    return Branch(key, "yes", [SayStep(f"There is a {kind} in {the}")], [SayStep(f"There is no {kind} in {the}")])


_ANSWER_WORDS = re.compile(r"\b(?:if (?:so|yes|not|no|he|she|they|it|there)|otherwise|tell (?:him|her|them)|"
                           r"ask (?:him|her|them))\b", re.IGNORECASE)
def _changes_earlier(text: str) -> bool:
    """Whether a later turn's words change what was taught ("sorry, not Ben"), not add to it: a "not" inside a
    condition ("if it's not there, try store cupboard 2") is the condition's."""
    if re.search(r"\b(?:too|as well|also)\b", text, re.IGNORECASE) and not re.search(
            r"\b(?:not|instead|rather|skip|skipping|leave out|forget|except|apart from|miss out)\b", text,
            re.IGNORECASE):
        return False  # "actually ask Daniel as well": one more, not a change
    for m in _CHANGES_EARLIER.finditer(text):
        if m.group(0).lower() == "not" and re.search(r"\b(?:if|when|unless|whether|once)\b[^,.;:!?]*$",
                                                     text[:m.start()], re.IGNORECASE):
            continue
        return True
    return False


_CHANGES_EARLIER = re.compile(r"(?<!\bif )\bnot\b|"
                              r"\b(?:skip|skipping|leave out|leaving out|instead|sorry|no wait|actually|"
                              r"i meant|i mean|rather than|except|apart from|while you're at it|for everyone who|"
                              r"for everybody who|for each one who|whoever says|either way|miss out|forget)\b",
                              re.IGNORECASE)


_WANT_TO_KNOW = re.compile(r"^(?:i (?:need|want|would like|'d like) to know|i'm wondering|i wonder|"
                           r"(?P<many>how many)(?= of\b))\s*(?:if|whether)?\s*(?P<rest>.+)$", re.IGNORECASE)


def _seed(ctx: _Context, before: Program, gaz: Gazetteer) -> None:
    """What the task so far says for this turn: the questions asked and looks made (their keys, for reports
    and "if so"), where the robot is at the task's open end, and who is there."""
    for v in sorted(before.vertices, key=lambda v: v.id):
        c = v.content
        if not isinstance(c, Do):
            continue
        call = c.action
        if call.name == "Navigate" and call.args and isinstance(call.args[0], str):
            place = gaz.find(call.args[0])
            ctx.here = str(place.name) if place is not None else call.args[0]
            there = [p for p in gaz.people if gaz.room_of(p) == ctx.here]
            if len(there) == 1:
                ctx.people = there
        elif call.name == "Ask" and c.keep and len(call.args) == 3:
            person, question, offered = call.args
            group = c.keep.split("/")[0]
            ask = AskStep(str(person), str(question), tuple(str(x) for x in offered) if isinstance(offered, tuple)
                          else _YESNO, c.keep, group)
            ctx.keys.add(c.keep)
            ctx.groups.setdefault(group, []).append(c.keep)
            ctx.asks_all.append(ask)
            ctx.last_asks = [ask]
            ctx.question = (ask.question, ask.choices, group)
            ctx.latest = c.keep
            found = gaz.person(str(person)) if person else None
            ctx.people = [found] if found is not None else ctx.people
        elif call.name == "Say" and call.args and ctx.people and "{" not in str(call.args[0]):
            ctx.told = str(call.args[0])
        elif call.name == "LookFor" and c.keep and call.args:
            group = c.keep.split("/")[0]
            room = c.keep.split("/", 1)[1] if "/" in c.keep else (ctx.here or "")
            look = LookStep(str(call.args[0]), c.keep, group)
            ctx.keys.add(c.keep)
            ctx.groups.setdefault(group, []).append(c.keep)
            ctx.last_looks = [(room, look)]
            ctx.last_looks_all.append((room, look))
            ctx.latest = c.keep


def _reason(why: str, room: str) -> str:
    """ "store cupboard 3 is locked, …" said after the room's name: "it is locked, …"."""
    for name in (room, f"the {room}"):
        if why.lower().startswith(name.lower() + " "):
            rest = why[len(name) + 1:]
            return f"it {rest}" if re.match(r"^(?:is|has|was)\b", rest) else rest
    return why


_CORRECTION = re.compile(r"(?:,\s*|\.\s+|\s+)(?:(?:er+|um+|uh+)[,\s]+)?(?:no,?\s+sorry|sorry|actually,?\s+no|actually|"
                         r"no wait|wait|i mean|no,? i mean|or rather|make that|scratch that)[,\s]+|"
                         r"[:,]\s+no,\s+", re.IGNORECASE)  # "ask Lena - no, Hannah - whether …" (a dash is a colon)
_ONE_IN = re.compile(r"^(?:i meant?\s+|it's\s+|it is\s+)?the one (?P<prep>in|at|by|on|from|near) (?P<place>.+?)[.!?]*$",
                     re.IGNORECASE)
_PLACE_AT_END = re.compile(r"\b(?P<prep>in|at|by|on|from|near) (?P<place>(?:the )?[\w' -]+?)\s*$", re.IGNORECASE)


def _place_corrected(before: str, after: str, gaz: Gazetteer) -> str | None:
    """ "Take a photo of the plant in meeting room 2, sorry, I mean the one in the boardroom": the thing's place
    said again, so the first place gives way to the second; None when the words are not such a correction."""
    new = _ONE_IN.match(after.strip())
    old = _PLACE_AT_END.search(before.rstrip(" ,.:"))
    if not new or not old or gaz.place(new.group("place")) is None or gaz.place(old.group("place")) is None:
        return None
    return before.rstrip(" ,.:")[:old.start()] + f"{new.group('prep')} {new.group('place')}"


def _place_swapped(before: str, after: str, gaz: Gazetteer) -> str | None:
    """ "Check meeting room 2, no wait, meeting room 3 for the kit": a place said, then another in its stead."""
    head = before.rstrip(" ,.:")
    olds = [m for m in gaz._places_re.finditer(head) if m.end() == len(head)]
    new = re.match(r"^(?:the\s+)?(?:" + gaz._places_re.pattern + r")", after.strip(), re.IGNORECASE)
    if not olds or new is None:
        return None
    return head[:olds[-1].start()] + after.strip()


def _corrected(text: str, gaz: Gazetteer) -> str:
    """A self-correction of a person taken as said: "Ask Tom, no sorry, ask Ben if …" → "Ask Ben if …",
    "Ask Jun if he wants tea. Actually no, ask Maya." → "Ask Maya if she wants tea."  Any other correction
    is left in, and the clause holding it is asked about."""
    while True:
        # "if they've actually booked it": an "actually" inside a clause is no correction
        m = next((mm for mm in _CORRECTION.finditer(text)
                  if not re.fullmatch(r"\s+actually\s+", mm.group(0), re.IGNORECASE)), None)
        if not m:
            return text
        before, after = text[:m.start()], text[m.end():]
        placed = _place_corrected(before, after, gaz) or _place_swapped(before, after, gaz)
        if placed is not None:
            text = " ".join(placed.split())
            continue
        new = re.match(r"^(?:not\s+[A-Z][a-z]+[,\s]+)?(?:i meant\s+|i mean\s+|it's\s+|it is\s+|make that\s+|"
                       r"make it\s+)?"
                       r"(?:ask\s+|tell\s+|go to\s+)?(" +
                       (_alternation(list(gaz.person_names)) or "(?!)") + r")\b\s*(.*)$", after, re.IGNORECASE)
        olds = [mm for mm in re.finditer(r"\b(" + (_alternation(list(gaz.person_names)) or "(?!)") + r")\b(?!'s)",
                                         before, re.IGNORECASE)]
        if new and not olds:  # "ask Sam …, sorry, I meant Ben": a name we don't know, corrected
            unknown = [mm for mm in re.finditer(r"(?<!^)\b([A-Z][a-z]+)\b", before) if gaz.place(mm.group(1)) is None]
            if unknown:
                olds = unknown[-1:]
        if not new or not olds:
            raise_at = m.group(0).strip(" ,.")
            return text[:m.start()] + f" [{raise_at}] " + after  # marked: its clause is asked about
        old = olds[-1]
        person = gaz.person(new.group(1))
        rest = new.group(2).strip()
        if rest.startswith(":") or re.match(r"^,\s*(?:whether|if|to|about)\b", rest):
            rest = rest[1:].strip()  # "ask Lena - no, Hannah - whether …": the name said between dashes or commas
        if rest.startswith(","):  # "make that Daniel, Sofia's already told me": the reason is the teacher's
            rest = ""
        if not rest or re.fullmatch(r"(?:instead|then)?[.!?]*", rest):  # "Actually no, ask Maya.": the same words
            text = before[:old.start()] + person.name + before[old.end():] + after[new.end():]
        else:  # "Ask Tom, no sorry, ask Ben if …": the corrected words replace the first ones from the name on
            text = before[:old.start()] + person.name + " " + rest
        text = " ".join(text.split())


def _is_errand(text: str, gaz: Gazetteer) -> bool:
    low = text.lower()
    if gaz.people_named(text):
        return True
    if any(_COME_BACK.match(_strip_lead(said.strip(" .!?")).strip(" .!?")) for said in _sentences(low)):
        return True  # "and then come back": to the teacher, in a building (never "move back — how far?")
    if re.search(r"\b(?:let|letting)\s+(?:him|her|them|everyone|everybody)\s+know\b", low):
        return True  # "pop along to Hannah's office and let her know …": a message for whoever's room it is
    if re.search(r"\b(ask|asking|find out|check with|report back|let me know|come back and tell|tell me|tell them|"
                 r"tell him|tell her|ping me|fill me in|keep me posted|"
                 r"come tell me|anyone|anybody|someone|somebody|nobody|no one|who's in|whoever|everyone|"
                 r"everybody|how many)\b", low):
        return True
    if _EVERY.search(text) and any(gaz.kind(m.group(2)) for m in _EVERY.finditer(text)):
        return True
    free = re.match(r"^(?:is|are) (?:the )?(?P<room>[\w' ]+?)(?:'s)? (?:free|empty|in use|occupied|busy|available|"
                    r"taken)\b", _strip_lead(text), re.IGNORECASE)
    if free and gaz.place(free.group("room")):
        return True  # "Is the kitchen empty?": a look, told back
    for said in _sentences(text):
        there = re.match(r"^(?:is|are)\s+(?:the|a|an|any|my|our)\s+(?P<thing>[a-z][\w -]*?)\s+(?:still\s+)?(?:in|at)\s+"
                         r"(?P<room>[\w' ]+?)[?.!]*$", _strip_lead(said.strip()), re.IGNORECASE)
        if there and gaz.kind(there.group("thing")) is not None and gaz.place(there.group("room")) is not None:
            return True  # "Is the step ladder still in store cupboard 1?": a look there, told back
    free = re.search(r"\b(?:check|see|make sure)\s+(?:that\s+)?(?:the\s+)?(?P<room>[\w' ]+?)(?:'s| is)\s+(?:still\s+)?"
                     r"(?:free|empty|in use|occupied|busy|available|taken)\b", text, re.IGNORECASE)
    if free and gaz.place(free.group("room")) and hasattr(gaz.find(gaz.place(free.group("room")) or ""), "min"):
        return True  # "Can you check the boardroom is empty?": a look there
    if re.search(r"\busually (?:in|at)\b.*\b(?:might|may|could|sometimes)\b", low) and len(gaz.places_in(text)) > 1:
        return True  # "it's usually in the print room but it might be in store cupboard 2": where to look, in turn
    if re.search(r"\b(?:until|when|once) you(?:'ve| have)? (?:find|found|spot|spotted|come across|track down)\b", low) \
            and len(gaz.places_in(text)) > 1:
        return True  # "meeting room 2, then 1, until you find a plant" (one place is a teaching "until")
    if _ESCORT.match(_strip_lead(low).strip()) and gaz.places_in(text):
        return True  # "can you take the visitor to meeting room 1?"
    if re.search(r"\b(check|look|see)\b.*\bfor\b|\bis there an?\b|\bsee if\b|\bcheck (if|whether|that)\b|"
                 r"\bcheck\b.*(?:\bhas|'s got)\b|\b(?:check|see)\b.*\b(?:still )?there\b", low):
        return True
    for place in gaz.places_in(text):  # the locked server room: said when taught, never driven to
        if gaz.unreachable(place):
            return True
    m = re.search(r"\b(?:photo|picture|photograph|snap(?!\s+an?\s+(?:quick\s+)?(?:photo|picture|pic)))\s+(?:of\s+)?"
                  r"(?:the|a|an)\s+([a-z][a-z -]*?)(?=$|[,.?!]|\s+"
                  r"(?:for|please|in|on|at|by|near|next to|beside|and|then|would|so)\b)", low)
    if m and gaz.place(m.group(1)) is not None:
        return True  # "a photo of the toolbox (in the robotics lab)": the errand reader goes there first
    if m and gaz.place(m.group(1)) is None:
        kind = gaz.kind(m.group(1))
        return kind is not None and len(gaz.world.of_kind(kind)) > 1  # "a photo of the printer": which one?
    return False


def _is_filler(clause: str) -> bool:
    low = clause.lower().strip(" !.,?")
    if low in words()["greetings"] or re.fullmatch(r"(thanks|thank you|cheers|ta)( so much| a lot)?( robot)?|"
                                                   r"hope you're [a-z ]+|by the way", low):
        return True
    if re.fullmatch(r"(?:(?:ah|oh|ahh|ooh|um|erm|hmm|right|well|yeah|yes|no|ok|okay|alright|all right|fine|sure|"
                    r"fair enough|i see|got it|gotcha|understood|makes sense|no worries|no problem|never mind|"
                    r"of course|oops|whoops|damn|shame|pity|bummer|typical|of course not|oh well|then)[ ,!.]*)+", low):
        return True  # "ah ok.", "fair enough": taking in the robot's answer, not a step
    # thanks and praise, with nothing asked: "Thanks a million", "Awesome job yesterday btw", "you're a star"
    return len(low.split()) <= 8 and not _REQUEST.search(low) and not _LEADING_VERB.match(low) and bool(re.match(
        r"(?:thanks|thank you|thx|ta|cheers|many thanks|much appreciated|appreciated|appreciate it|"
        r"you're (?:a|an|the) (?:star|legend|gem|lifesaver|angel|best)|(?:awesome|great|nice|good|brilliant|amazing|"
        r"fab|fantastic|excellent|lovely|top) (?:job|work|one|stuff|effort)|legend|lovely|perfect|brill|ace|"
        r"you rock|much obliged)\b", low))


_CONTEXT_START = re.compile(r"^(?:(?:he|she|they|it|we)\s+(?:never|always|usually|normally|often|sometimes|rarely|"
                            r"hardly|tends?|keeps?|hates?|loves?|forgets?|doesn't|don't|didn't|won't|can't|isn't|"
                            r"aren't|wasn't)\b|"
                            r"i've|i have|i'm|i am|i want|i need to book|it's|it is|the|he's|she's|they're|"
                            r"doing|having|getting|"
                            r"running|planning|organising|organizing|sorting|"
                            r"he is|she is|they are|he sits|she sits|he works|she works|they sit|hope|so the|"
                            r"nobody works|tom's|[a-z]+'s (?:supposed|usually|off|away|on leave|birthday))",
                            re.IGNORECASE)
_ORDERS = re.compile(r"\b(ask|tell|go|check|look|take|come|report|let me know|see if|find out|visit|photo|count|"
                     r"could you|can you|would you|please|bring|fetch|carry)\b", re.IGNORECASE)


def is_background(text: str, world: Any) -> bool:
    """Whether `text` (one chat turn) only tells the robot something, in a world with people: news an errand
    may pass on later ("The 3 o'clock's been moved to the boardroom."), never a step by itself."""
    if world is None or not getattr(world, "people", None):
        return False
    sentences = _sentences(prepare(text))
    gaz = _gazetteer(world)
    return bool(sentences) and all(_is_context(s, gaz) for s in sentences) and \
        not any(_TEACHER_ASKS.match(_strip_lead(s)) for s in sentences)


def _is_context(sentence: str, gaz: Gazetteer) -> bool:
    """A sentence that tells the robot something rather than asking it to do anything: no request ("could
    you", "please"), no verb of the robot's leading it, not a question, not an errand's own words."""
    s = sentence.strip()
    if s.endswith("?"):
        return False
    bare = _strip_lead(s)
    if _CONTEXT_START.match(bare) and not _ORDERS.search(s):
        return True
    if re.match(r"^(?:i|we) (?:need|have|want|'ve got|have got|'m going|am going|'re going|are going) to "
                r"(?!know\b|find out\b|check\b|see\b|ask\b|tell\b|book\b)[a-z]+", bare, re.IGNORECASE) and \
            not _REQUEST.search(s) and not re.search(r"\b(?:could|can|would|will) you\b", s, re.IGNORECASE):
        return True  # "I need to take a call in there": the teacher's own plan, why the robot is sent
    if re.match(r"^(?:i|we|i've|we've|i'm|we're|i'll|we'll)\b", bare, re.IGNORECASE) and not _REQUEST.search(s) \
            and not _WANT_TO_KNOW.match(bare) and not re.search(r"\b(?:ask|tell|check|go|look|take)\b", bare,
                                                                re.IGNORECASE):
        return True  # "I forgot to write down what we agreed": the teacher's own news
    if _REQUEST.search(s) or _COME_BACK.match(bare.lower()) or \
            re.match(r"^(?:if|when|once|whoever|for every|for each|otherwise|then|and|but|after|before)\b", bare,
                     re.IGNORECASE) or any(_LEADING_VERB.match(_strip_lead(c)) for c in _clauses(bare)):
        return False
    w = words()
    if re.match(r"^(?:" + _alternation(w["if_yes"] + w["if_no"]) + r")\b", bare, re.IGNORECASE):
        return False
    return bool(re.search(r"\b(?:is|are|was|were|has|have|had|'s|'re|'ve|will|won't|might|may|said|got|been|"
                          r"works?|sits?|needs?|wants?)\b", bare, re.IGNORECASE))


_REQUEST = re.compile(r"\b(?:could you|can you|would you|will you|please|i need you to|i want you to|"
                      r"i'd like you to|would you mind|mind)\b", re.IGNORECASE)
_LEADING_VERB = re.compile(r"^(?:ask|tell|go|check|look|take|come|report|let|see|find|visit|photograph|photo|count|"
                           r"pop|nip|swing|head|knock|try|bring|fetch|carry|give|grab|get|pick|drop|water|open|"
                           r"sing|put|leave|walk|search|skip|remind|inform|return|snap|have a look|make sure|pass|"
                           r"hand|deliver|collect|post|send|announce|say|shout|escort|show|lead|greet|welcome|"
                           r"invite|book|order|print|sign|fix|clean|empty|lift|move|wander|stop|drop by|call)\b",
                           re.IGNORECASE)


# -- one clause --------------------------------------------------------------------------------------
def _read_clause(clause: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> list[Step]:
    w = words()
    low = clause.lower()
    passed = re.match(r"^(?:and |then |just )*(?:pass|relay|give) (?:it|that|this|the answer|his answer|her answer|"
                      r"their answers?) (?:on )?to (?P<who>.+)$|^(?:and |then |just )*(?:pass|relay) on (?:it|that|"
                      r"the answer) to (?P<who2>.+)$", low)
    asked_one = ctx.last_asks[-1] if ctx.last_asks and ctx.last_asks[-1].person else None
    if passed and asked_one is not None and gaz.people_named(passed.group("who") or passed.group("who2") or ""):
        # "ask Daniel if he wants coffee, and whatever he says, pass it on to Wei": his answer, told to Wei
        who = passed.group("who") or passed.group("who2")
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", low)))
        return _tell(f"tell {who} whatever {asked_one.person} says", gaz, ctx)
    _refuse_if_cannot(clause, gaz)
    unsure = re.match(r"^(if (?:he|she|they|you|[a-z]+) (?:doesn't|don't|does not|do not) know|if not sure|"
                      r"if (?:he|she|they)(?:'s| is|'re| are) (?:not sure|unsure)|"
                      r"if (?:he|she|they) (?:isn't|aren't) sure|if (?:he|she|they) (?:has|have) no idea)"
                      r"(?![\w'])[\s,]*(?:then\s+)?(.*)$", low)
    if unsure and len(ctx.last_asks) == 1 and ctx.last_asks[-1].choices == _YESNO:
        # "if he doesn't know, ask Hannah": "don't know" is an answer of its own, not "no"
        asked = ctx.last_asks[-1]
        asked.choices = (*_YESNO, "don't know")
        if ctx.question is not None and ctx.question[0] == asked.question:  # "… ask Hannah": the same three
            ctx.question = (asked.question, asked.choices, ctx.question[2])
        rest = re.sub(r"^then\s+", "", clause[len(unsure.group(1)):].strip(" ,"), flags=re.IGNORECASE)
        return _branch_on(asked.key, "don't know", rest, gaz, ctx, reading)
    m = _ROOM_STATE.match(clause)
    stated = gaz.place(m.group("room")) if m else None
    if m and stated is not None and hasattr(gaz.find(stated), "min") and gaz.person(m.group("room")) is None:
        # "if the boardroom's empty, tell Priya she can have it": a look for someone there first, then the choice
        first_look = _look(f"is anyone in {m.group('room')}", gaz, ctx) or []
        ctx.free_keys.update(look.key for _, look in ctx.last_looks)
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", m.group("state").lower())))
        value = "yes" if re.fullmatch(r"(?:in use|occupied|busy|taken|not (?:empty|free|available))",
                                      m.group("state").lower()) else "no"
        branched = _branch_on(ctx.latest, value, m.group("rest"), gaz, ctx, reading)
        named = ctx.the(stated)
        for step in _walk(branched):  # "tell Priya she can have it": the listener never heard which room "it" is
            if isinstance(step, SayStep):
                step.words = re.sub(r"\b(have|use|book|take|grab|borrow) it\b", rf"\1 {named}", step.words)
        return [*first_look, *branched]
    # "if so, tell her …" / "otherwise …": a branch on the question just asked
    m = re.match(r"^(" + _alternation(w["if_yes"]) + r")(?![\w'])[\s,]*(?:then\s+)?(.*)$", low)
    n = re.match(r"^(" + _alternation(w["if_no"]) + r")(?![\w'])[\s,]*(?:then\s+)?(.*)$", low)
    if m and n:  # the longer phrase: "if she can't" over "if she can"
        m, n = (m, None) if len(m.group(1)) > len(n.group(1)) else (None, n)
    if m or n:
        value = "yes" if m else "no"
        rest = clause[len((m or n).group(1)):].strip(" ,")  # type: ignore[union-attr]
        rest = re.sub(r"^then\s+", "", rest, flags=re.IGNORECASE)
        return _branch(value, rest, gaz, ctx, reading, otherwise=bool(n and n.group(1) in ("otherwise", "or else",
                                                                                         "else")))
    m = re.fullmatch(r"(?:try|check|look in|start (?:with|in)|go to|look in) (?P<room>.+?) first", low)
    if m and gaz.place(m.group("room")) and (ctx.mentioned_thing or ctx.sought) and not ctx.search:
        # "The step ladder's wandered off again. Try store cupboard 2 first, then meeting room 2": room by room
        room = gaz.place(m.group("room"))
        assert room is not None
        return _search([room], "person" if ctx.sought else ctx.mentioned_thing or "", gaz, ctx)
    m = re.fullmatch(r"(?:and |or )?(?:then |next |after that )?(?:try |check |look in |go to )?(?P<room>.+?)"
                     r"(?: next| after that| then)?", low)
    if m and ctx.search and _holding(reading.steps, ctx.search[-1][1]) is not None and gaz.place(m.group("room")) \
            and gaz.place(m.group("room")) == gaz.places.get(re.sub(r"^the ", "", m.group("room"))):
        room = gaz.place(m.group("room"))  # "…, then meeting room 2": the next room, if not found before it
        assert room is not None
        holder, at = _holding(reading.steps, ctx.search[-1][1])  # type: ignore[misc]
        previous = ctx.search[-1][1]
        more = _look_in([room], previous.kind, gaz, ctx)
        holder.insert(at + 1, Branch(previous.key, "no", more))
        ctx.search += ctx.last_looks
        ctx.last_looks = list(ctx.search)
        return []
    m = _FOUND.match(clause)
    if m:  # "when you find it, take a picture": after each room looked in, if it is there
        return _when_found(m.group("rest"), gaz, ctx, reading)
    m = re.match(r"^(?:then |else |or |otherwise )?(?:try|check|look in|go on to)\s+(?P<room>.+?)(?: instead| next)?$",
                 clause, re.IGNORECASE)
    if m and ctx.branch_look is not None and not ctx.branch_look[2] and gaz.place(m.group("room")) and \
            gaz.place(m.group("room")) == gaz.places.get(re.sub(r"^the ", "", m.group("room").lower())):
        # "if there isn't one, try meeting room 1": the same look, in the next room
        room = gaz.place(m.group("room"))
        assert room is not None
        kind = ctx.branch_look[1]
        before = next(((r, lk) for r, lk in reversed(ctx.last_looks_all) if lk.kind == kind), None)
        tried = _look_in([room], kind, gaz, ctx)
        if before is not None and (not ctx.search or ctx.search[-1][1] is not before[1]):
            ctx.search = [before]
        ctx.search += ctx.last_looks
        return tried
    m = re.match(r"^if (?:the )?(?P<room>[a-z0-9 ]+?) one (?P<how>is missing|isn't there|is not there|has gone|is gone|"
                 r"is there|is still there)\b[\s,]*(?P<rest>.*)$", low)
    if m and gaz.place(m.group("room")):
        room = gaz.place(m.group("room"))
        look = next((lk for r, lk in reversed(ctx.last_looks_all) if r == room), None)
        if look is not None and m.group("rest"):
            value = "yes" if m.group("how") in ("is there", "is still there") else "no"
            return _branch_on(look.key, value, clause[m.start("rest"):], gaz, ctx, reading)
    m = re.match(r"^if (?P<how>" + _CHOSE + r") ?(.+)$", low)
    if m and ctx.last_asks and ctx.last_asks[-1].choices != _YESNO:
        chosen = _choice_named(m.group(2), ctx.last_asks[-1].choices)
        if chosen is None:
            raise _Unread()
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", m.group("how"))))  # "picks", "goes for"
        value = chosen
        rest = re.sub(r"^.*?(?:,\s*|\s+then\s+)", "", clause[m.start(2):], count=1) if "," in clause[m.start(2):] \
            else ""
        if not rest:
            raise _Unread()
        return _branch_on(ctx.last_asks[-1].key, value, rest, gaz, ctx, reading)
    if _COME_BACK.match(low):  # a question the teacher stated ("Wei: lunch, yes or no?") is put first
        told = _ask_told(list(ctx.people), gaz, ctx) if ctx.told_question and ctx.people else []
        return [*told, *_go("home", ctx)]
    m = re.match(r"^(?:then\s+)?(tell|remind|ask|get) me to\s+(.+)$", clause, re.IGNORECASE)
    if m:  # "if she said no, tell me to cancel the room": a note for the teacher, said when the robot is back
        lead = "Remember to" if m.group(1).lower() == "remind" else "Please"
        ctx.consumed.update(_forms(m.group(1)), _forms("me"))
        said = to_listener(m.group(2).strip(" .!"))
        seen = ctx.branch_look
        if seen is not None and seen[1] != "person":  # "if there isn't one, tell me to order one"
            said = re.sub(r"\b(?:one|another)\b(?! of)", f"a {seen[1]} for {ctx.the(seen[0])}", said, count=1)
        return [*_go("home", ctx), SayStep(f"{lead} {said}")]
    if re.fullmatch(r"(?:go and |just )?(?:have a (?:look|peek|quick look)|take a look|look|check|go and see|"
                    r"go see|pop your head in|stick your head in)", low) and ctx.last_looks:
        return []  # "Is the boardroom free? Have a look": the look just made
    m = re.fullmatch(r"(?:go and |just |then )?(?:have a (?:look|peek|quick look)|take a look|look|check|go and see|"
                     r"pop your head|stick your head)(?: in| into| round| inside)? (?P<room>.+)", low)
    theirs = m is not None and bool(ctx.last_looks) and bool(re.fullmatch(r"(?:his|her|their) (?:office|room|desk)",
                                                                          m.group("room"))) and \
        ctx.called.get(ctx.last_looks[-1][0], "").endswith("'s office")  # the office of the one asked about
    if m and ctx.last_looks and (theirs or gaz.place(m.group("room")) in [room for room, _ in ctx.last_looks]):
        return []  # "Is Tom in today? Have a look in his office.": that look, where it was to be made
    trailing = re.match(r"^(?P<act>.+?)\s+if (?P<cond>it is|it's there|there is one|there's one|so|it is there|"
                        r"they are|they're there|yes|you find (?:it|one|them))$", clause, re.IGNORECASE)
    if trailing and (ctx.last_looks or ctx.last_asks):  # "photo if it is": the branch, said last
        return _branch("yes", trailing.group("act"), gaz, ctx, reading, otherwise=False)
    m = re.match(r"^(?P<who>[A-Z][a-z]+)\s*[:,]\s+(?P<q>.+)$", clause)
    if m and gaz.person(m.group("who")) is not None and not _LEADING_VERB.match(m.group("q")) and \
            not re.fullmatch(r"(?:the )?same(?: question| thing| again)?(?: please)?[.!?]*", m.group("q").strip(),
                             re.IGNORECASE):
        # "Hannah: would she like a snack?", "Aisha: lunch today, yes or no?"
        return _ask(f"{m.group('who')} {m.group('q')}", gaz, ctx)
    if re.fullmatch(r"(?:and |then )?(?:report|report in|report it all|tally it|tally them|tally up|tally|"
                    r"come back and say|come back and say so|say)", low) and (ctx.last_asks or ctx.last_looks):
        return _report("tally" if "tally" in low else "", gaz, ctx)  # "…, then report.": what was asked, told back
    reported = re.match(r"^(?:and |then )?report (?P<what>(?:who|which|what|how many|the number|the total|the count|"
                        r"whether|if)\b.*)$", low)
    if reported and (ctx.last_asks or ctx.last_looks):  # "Report who.", "report which ones have none"
        return _report("how many" if re.match(r"the (?:number|total|count)", reported.group("what")) else
                       reported.group("what"), gaz, ctx)
    if re.fullmatch(r"(?:come|then come|come on)", low):
        return _go("home", ctx)  # "then come and tell me …": the coming is back
    if re.fullmatch(r"(?:go|go and|and go|then go|now go|go on|knock|knock first|knock on the door)", low):
        return []  # "then go and ask Marco": the going is the asking's
    ranged = _ranging(clause, gaz, ctx)
    if ranged:
        return []
    if re.match(r"^(?:don't|do not|never)\b", low):  # "don't tell her it's for her birthday": nothing to do
        reading.assumptions.append(f"I won't {clause[clause.lower().index(' ') + 1:].strip()}.")
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", clause)))
        return []
    m = re.match(r"^(?:but |oh,? )?(?:skip|leave out|not|miss out|forget)\s+(.+?)(?:,.*)?$", low)
    if m and _skip(m.group(1), gaz, ctx, reading):
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", clause)))
        return []
    m = _FOR_EACH_WHO.match(clause)
    if m:
        return _for_each_who(m.group("cond"), m.group("rest"), gaz, ctx, reading)
    report = _REPORT.search(clause)
    if (report and report.start() == 0) or (report and re.match(r"^(?:come back|come|go back|and)\b", low)):
        if ctx.search and len(ctx.search) > 1 and re.search(r"\b(?:where|which (?:one|room|lab|office|cupboard))\b",
                                                             report.group(2), re.IGNORECASE):
            # "check the robotics lab first, then the design lab, and tell me where there is one": where it was found
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", clause)))
            return _when_found("come back and tell me where it is", gaz, ctx, reading)
        said = report.group(2) if report else ""
        if report and "everything" in report.group(1).lower() and not said.strip(" .!?"):
            said = "everything"  # "then back to me with everything": every answer and look
        return _report(said, gaz, ctx)
    for verb in ("ask", "check with", "find out from", "see with"):
        if low.startswith(verb + " ") or low == verb:
            return _ask(clause[len(verb):].strip(), gaz, ctx)
    m = re.match(r"^(?:find out|see|check|know)\s+(?:if|whether)\s+(.+)$", low)
    if m and ctx.people and len(ctx.people) == 1 and re.match(
            r"(?:he|she|they)\b(?!(?:'s| is| are|'re) (?:in|there|around|about|back|at (?:his|her|their) desk|in "
            r"(?:his|her|their) office)\b)", m.group(1)):
        return _ask(f"{ctx.people[0].name} whether {clause[m.start(1):]}", gaz, ctx)  # "see if he wants to join"
    if m and len(ctx.people) > 1 and re.match(r"they\b(?!'re in| are in| are there)", m.group(1)):
        question, choices, group = _question(_with_event(clause[m.start(1):], ctx), False, ctx.people)
        ctx.indirect = clause[m.start(1):]
        return _ask_people(list(ctx.people), question, choices, group, gaz, ctx)  # "find out if they're coming"
    if m and gaz.people_named(clause) and not re.search(r"\b(in|there)\b\s*$", low):
        # "check whether Daniel would like a biscuit": a question to Daniel
        person = gaz.people_named(clause)[0]
        rest = clause[m.start(1):]
        if re.match(rf"^{re.escape(person.name)}\b", rest, re.IGNORECASE) and not re.search(
                r"\b(is in|is at his desk|is at her desk|is there|is around|are in|are there|are around|are both in|"
                r"are at their desks)\b", rest, re.IGNORECASE):
            return _ask(f"{person.name} whether {rest}", gaz, ctx, subject_named=True)
    announced = _announce(clause, gaz, ctx)
    if announced is not None:
        return announced
    if re.match(r"^(?:tell|remind|inform|let)\b", low) and not low.startswith("let me"):
        return _tell(clause, gaz, ctx)
    looked = _look(clause, gaz, ctx)
    if looked is not None:
        return looked
    photo = _photo(clause, gaz, ctx)
    if photo is not None:
        return photo
    again = re.fullmatch(r"(?:and |then |also |now )*(?:in |the )*(.+?)(?: too| as well| also)?", low)
    if again and ctx.last_looks and ctx.latest == ctx.last_looks[-1][1].key and gaz.place(again.group(1)) and \
            gaz.place(again.group(1)) == gaz.places.get(re.sub(r"^the ", "", again.group(1))):
        room = gaz.place(again.group(1))
        assert room is not None
        return _look_in([room], ctx.last_looks[-1][1].kind, gaz, ctx, keep_every=True)
    # "Then Aisha." / "and Daniel too" / "then ask Sofia the same": the last question again
    people = gaz.people_named(clause)
    if people and ctx.question and re.fullmatch(r"(?:and |then |also |now |next |last |lastly |finally |after that )*"
                                                r"(?:ask )?(?:"
                                                + _alternation([p.name.lower() for p in people])
                                                + r")(?:,? (?:and |then )*(?:"
                                                + _alternation([p.name.lower() for p in people]) + r"))*"
                                                r"(?: too| as well| the same| also|,? (?:the )?same(?: question| "
                                                r"thing| again)?)?", low):
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", low)))  # "last Marco", "next Aisha"
        return _ask_people(people, *ctx.question, gaz, ctx)
    if people and ctx.told and re.fullmatch(r"(?:oh,? )?(?:and |then |also |now )*(?:tell )?(?:"
                                            + _alternation([p.name.lower() for p in people])
                                            + r")(?: too| as well| the same| also)?", low):
        steps: list[Step] = []
        for p in people:  # "Oh, and Daniel too": the same message
            steps += [*_go(gaz.room_of(p), ctx, gaz), SayStep(ctx.told)]
        return steps
    visit = _visit(clause, gaz, ctx)
    if visit is not None:
        ctx.recent_visits.extend(v.place for v in visit if isinstance(v, Visit))
        return visit
    if report:
        return _report(report.group(2), gaz, ctx)
    raise _Unread()


_STATES = r"(?:empty|free|available|in use|occupied|busy|taken|not (?:empty|free|available))"  # a room's, said
_ROOM_STATE = re.compile(r"^(?:and |but )?(?:if|when) (?:the )?(?P<room>[\w' ]+?)(?:'s| is)\s+(?:still\s+)?"
                         rf"(?P<state>{_STATES})"
                         r"(?:\s+(?:now|at the moment|right now))?[\s,]+(?:then\s+)?(?P<rest>\S.*)$", re.IGNORECASE)
_ROOM_STATE_LEAD = re.compile(r"(?:[Aa]nd |[Bb]ut )?(?:[Ii]f|[Ww]hen) (?:(?:the|The) [a-z][\w' ]*?|[a-z][\w' ]*?|"
                              r"(?:Meeting room|Office|Store cupboard) \d+)(?:'s| is)\s+(?:still\s+)?"
                              rf"{_STATES}(?:\s+(?:now|at the moment|right now))?")
_FOR_EACH_WHO = re.compile(r"^(?:for (?:everyone|everybody|each person|anyone|anybody|those|each one|every one|"
                           r"all those|the ones|whoever|each of them) (?:who|that)|(?:everyone|everybody|anyone|"
                           r"anybody|those) (?:who|that)|whoever)\s+(?P<cond>.+?)[,\s]+"
                           r"(?P<rest>(?:tell|say|ask|remind|let|give)\b.*)$", re.IGNORECASE)


def _ranging(clause: str, gaz: Gazetteer, ctx: _Context) -> bool:
    """ "go round all the offices", "visit every lab", "each lab", "every plant in the building": the rooms or
    things the next clauses do their part in (nothing to do yet)."""
    # "the south row of offices" is "the offices on the south row"
    clause = re.sub(r"\bthe (east|west|north|south)(ern)? (row|side|wing|end|corridor) of (?:the )?([a-z ]+?s)\b",
                    r"the \4 on the \1\2 \3", clause, flags=re.IGNORECASE)
    low = clause.lower()
    if re.fullmatch(r"(?:go round|go around|visit|go and see|see) (?:everyone|everybody|all the people) "
                    r"(?:in the building|here|in the office)", low):
        order, _ = gaz.visiting_order("person")
        ctx.people = [gaz.person(n) for n in order if gaz.person(n) is not None]
        return True
    m = re.fullmatch(r"(?:go round|go around|go to|go into|visit|go down|go along|go through|check|look in|walk|"
                     r"walk round|walk down|walk along|"
                     r"look round|look around|pop into|try|do|for|in|at|knock on|knock at|go and visit|go and check|"
                     r"head round|head to|walk round)?\s*(?P<every>(?:every single|every|each of the|each|all of the|"
                     r"all the|all|both of the|both the|both|either of the|the|round the|around the)\s+[a-z -]+?)"
                     r"(?: in the building| on this floor| here)?"
                     r"(?:,?\s*(?:in|on|along|off|down|at|of) the (?:east|west|north|south)(?:ern)?"
                     r"(?: side| row| wing| end| half| part| corridor| hallway)?(?: of (?:offices|rooms))?|"
                     r"\s+(?:east|west|north|south) of (?:the )?(?!for\b|and\b)[a-z0-9]+"
                     r"(?: (?!for\b|and\b|to\b|then\b)[a-z0-9]+){0,2})?",
                     low)
    if not m:
        return False
    found = _EVERY.search(m.group("every") + " ") or re.match(r"the\s+(.+)", m.group("every"))
    if found is None:
        return False
    noun = found.group(2) if found.re is _EVERY else found.group(1)
    area = (r",?\s*(?:in|on|along|off|down|at|of)\s+the\s+(?:east|west|north|south)(?:ern)?"
            r"(?: side| row| wing| end| half| part| corridor| hallway)?(?: of (?:offices|rooms))?$")
    noun = re.sub(area, "", noun)
    if not re.sub(area, "", m.group("every").strip()).endswith(noun.strip()):
        return False  # "check all the cupboards for the chairs": more than the rooms, read as a look
    kind = gaz.kind(noun.strip())
    if kind is None or (found.re is not _EVERY and not noun.strip().endswith("s")):
        return False
    order, left = gaz.visiting_order(kind)
    ctx.every = _subset(order, clause, gaz, ctx)
    ctx.every_kind = kind
    ctx.left_out.update(left)
    return True


def _skip(who: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> bool:
    """ "skip Aisha, she's on leave": her visit and her question come out."""
    people = gaz.people_named(who)
    if not people:
        return _skip_rooms(who, gaz, ctx, reading)
    for person in people:
        asks = [i for i, st in enumerate(reading.steps) if isinstance(st, AskStep) and st.person == person.name]
        for i in reversed(asks):
            ask = reading.steps[i]
            assert isinstance(ask, AskStep)
            del reading.steps[i]
            before = reading.steps[i - 1] if i > 0 else None
            if isinstance(before, Visit) and before.place == gaz.room_of(person):
                del reading.steps[i - 1]
            ctx.groups[ask.group] = [k for k in ctx.groups.get(ask.group, []) if k != ask.key]
            ctx.last_asks = [a for a in ctx.last_asks if a.key != ask.key]
        ctx.here = None
        ctx.consumed.update(_forms(person.name) | set().union(*(_forms(w) for w in who.split())))
        reading.assumptions.append(f"I left out {person.name}, as you said.")
    return True


def _skip_rooms(which: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> bool:
    """ "but skip 13 and 14": the visits to those rooms (and what was done there) come out."""
    numbers = re.findall(r"\d+", which)
    named = gaz.places_in(which)
    visited = [st.place for st in reading.steps if isinstance(st, Visit)]
    drop = {v for v in visited if v in named or (numbers and v.split()[-1] in numbers and v[:-1].strip())}
    if not drop:
        return False
    kept: list[Step] = []
    skipping = False
    for st in reading.steps:
        if isinstance(st, Visit):
            skipping = st.place in drop
        if not skipping:
            kept.append(st)
    for st in reading.steps:
        if st not in kept and isinstance(st, LookStep | AskStep):
            ctx.groups[st.group] = [k for k in ctx.groups.get(st.group, []) if k != st.key]
    ctx.last_looks = [(r, lk) for r, lk in ctx.last_looks if r not in drop]
    ctx.every = [r for r in ctx.every if r not in drop]
    reading.steps[:] = kept
    ctx.here = None
    ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", which)), set())
    reading.assumptions.append(f"I left out {', '.join(sorted(drop))}, as you said.")
    return True


def _for_each_who(cond: str, rest: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> list[Step]:
    """ "for everyone who says yes, tell them it's in the boardroom": a branch after each of their questions."""
    if not ctx.last_asks:
        raise _Unread(f"“Everyone who {cond}”: who did I ask what? There is no question before it.")
    group = ctx.last_asks[-1].group  # "ask Lena …; if she can't, ask Hannah. Whoever says yes …": both of them
    asks = [a for a in ctx.asks_all if a.group == group] or list(ctx.last_asks)
    choices = asks[-1].choices
    value = _choice_named(cond, choices) if choices != _YESNO else None
    if value is None:
        value = "no" if re.search(r"\b(no|not|can't|won't|doesn't|don't|didn't|isn't)\b", cond) else "yes"
        if choices != _YESNO:
            raise _Unread(f"“Everyone who {cond}”: which answer, {_or_list(choices)}?")
    places = [_holding(reading.steps, ask) for ask in asks]
    if any(p is None for p in places):
        raise _Unread(f"“Everyone who {cond}” is about questions of an earlier turn: say it together with the "
                      "question, or as an edit of those steps.")
    for ask in asks:
        place = _holding(reading.steps, ask)  # found again: each insertion moves the steps after it
        assert place is not None
        steps, at = place
        people = [gaz.person(ask.person)] if ask.person else []
        saved = ctx.people
        ctx.people = [p for p in people if p is not None]
        here = ctx.here
        previous = steps[at - 1] if at > 0 else None
        ctx.here = previous.place if isinstance(previous, Visit) else here
        body = _read_branch_body(rest, gaz, ctx, reading)
        ctx.people, ctx.here = saved, here
        after = steps[at + 1] if at + 1 < len(steps) else None
        if isinstance(after, Branch) and after.key == ask.key and after.value != value and not after.orelse and \
                (value in _YESNO and after.value in _YESNO):
            after.orelse = body  # "if she can't, ask Hannah" already branches on her answer: this is its other way
        else:
            steps.insert(at + 1, Branch(ask.key, value, body))
    return []


def _holding(steps: list[Step], step: Step) -> tuple[list[Step], int] | None:
    """The list of steps (the errand's, or a branch's) that holds `step`, and where."""
    for i, st in enumerate(steps):
        if st is step:
            return steps, i
        if isinstance(st, Branch):
            found = _holding(st.then, step) or _holding(st.orelse, step)
            if found is not None:
                return found
    return None


def _verb_first(text: str) -> str:
    """ "Pass this USB stick …" → "pass this USB stick …": a verb said inside a sentence of the robot's."""
    return text[:1].lower() + text[1:] if _LEADING_VERB.match(text) else text


def _refuse_if_cannot(clause: str, gaz: Gazetteer) -> None:
    low = clause.lower()
    taken = re.search(r"\btake (?:the|this|these|those|my|his|her|a|an|some) "
                      r"(?!visitor|guest|visitors|guests|new |(?:quick )?(?:photo|picture|pic|snap|look|selfie)s?\b)"
                      r"[\w' -]+? (?:down |over |up |round |back |along |across )?to\b", low)
    if taken and not re.search(r"\b(?:if|whether|tell|let|remind)\b", low[:taken.start()]):
        # "take the spare keys down to reception": carrying, however the thing is called
        carried = _verb_first(said_back(_cut_at_next_order(clause[taken.start():]))).rstrip('.?!')
        raise _Refused(f"I can't {carried}: I can't "
                       f"carry things (I have no arm). {CARRY_INSTEAD}")
    cannot = words()["cannot"]
    for what, phrases in cannot.items():
        m = re.search(r"\b(" + _alternation(phrases) + r")\b", low)
        if not m:
            continue
        if what == "water" and re.search(r"(?:just|or|and|of|some|a|,)\s*$", low[:m.start()]):
            continue  # "tea, coffee or just water": a drink, not watering
        if what == "carry":
            if re.match(r"take (a )?(photo|picture|pic|look|snap)", low[m.start():]):
                continue
            if low[m.start():].startswith(("take the visitor", "take them to", "take him to", "take her to")):
                continue
            if re.search(r"\b(?:if|whether|tell|let|remind)\b", low[:m.start()]):
                continue  # "ask him if he can bring …", "tell her I'll give it to …": words of a question or message
            if re.match(r"(?:give|get|grab) (?:me )?(?:a |the )?(?:photo|picture|snap|number|answer|total|count|list)",
                        low[m.start():]):
                continue  # "get me a photo of …", "give me the number": a photo, a report
            carried = _verb_first(said_back(_cut_at_next_order(clause[m.start():]))).rstrip('.')
            raise _Refused(f"I can't {carried}: I can't carry "
                           f"things (I have no arm). {CARRY_INSTEAD}")
        if what == "open":
            raise _Refused(f"I can't {clause[m.start():].rstrip('.')}: I can't open doors.")
        if what == "water":
            raise _Refused(f"I can't {clause[m.start():].rstrip('.')}: I can't water plants (I have no arm).")
        if what == "sing":
            raise _Refused(f"I can't {clause[m.start():].rstrip('.')}: I can say words, not sing.")
        if what == "phone":
            if re.search(r"\b(?:if|whether|tell|let|remind|ask)\b", low[:m.start()]) or \
                    not gaz.people_named(clause[m.start():]):
                continue  # "ask her if she can text me", "the phone in the lobby": words of a question, or a thing
            said = _cut_at_next_order(clause[m.start():]).rstrip(".")
            raise _Refused(f"I can't {said[:1].lower()}{said[1:]}: I can't "
                           "phone or message "
                           "people. I can go to them and ask or tell them in person.")
        if what == "handle":
            if re.search(r"\b(?:if|whether|tell|let|remind|ask)\b", low[:m.start()]):
                continue
            raise _Refused(f"I can't {said_back(_cut_at_next_order(clause[m.start():])).rstrip('.')}: I have no "
                           f"arm, so I can't handle things. {CARRY_INSTEAD}")
    for place in gaz.places_in(clause):
        why = gaz.unreachable(place)
        if why and not re.search(r"\bdoor\b", low):
            raise _Refused(f"I can't get into {place}: {_reason(why, place)}.")


def _cut_at_next_order(words_: str) -> str:
    """The refused part alone: "bring me a coffee and ask Ben …" → "bring me a coffee"."""
    return re.split(r",?\s+(?:and then|and|then)\s+(?=" + _CLAUSE_LEAD + r"\b)", words_, maxsplit=1,
                    flags=re.IGNORECASE)[0]


def summary(steps: list[Step]) -> str:
    """The errand steps in a few words, for "I can do the rest: …"."""
    said: list[str] = []
    for st in steps:
        if isinstance(st, AskStep):
            said.append(f"ask {st.person or 'whoever is there'} “{st.question}”")
        elif isinstance(st, LookStep):
            said.append("look for someone" if st.kind == "person" else f"look for the {st.kind}")
        elif isinstance(st, SayStep):
            said.append(f"say “{st.words}”")
        elif isinstance(st, PhotoStep):
            said.append("take a photo")
        elif isinstance(st, Visit) and st.place == "home":
            said.append("come back")
        elif isinstance(st, Branch):
            said.append("then, depending on the answer, " + summary(st.then))
    return ", ".join(dict.fromkeys(said)) or "nothing more"


def _branch(value: str, rest: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading, *,
            otherwise: bool) -> list[Step]:
    if _NOTHING_THEN.fullmatch(rest.strip()):  # "if no, never mind": no step, on any question's answer
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", rest)))
        return []
    if ctx.last_looks and (not ctx.last_asks or _latest_is_look(ctx)):
        key = ctx.last_looks[-1][1].key
    elif ctx.last_asks and len(ctx.last_asks) == 1:
        key = ctx.last_asks[-1].key
        offered = ctx.last_asks[-1].choices
        if offered != _YESNO:
            raise _Unread(f"“If so” after “{ctx.last_asks[-1].question}”: which answer do you mean, "
                          f"{_or_list(offered)}?")
    elif not ctx.last_asks:
        raise _Unread(f"Which answer should “if …, {rest}” depend on? I haven't asked anyone anything before it.")
    else:
        raise _Unread(f"Which answer should “if …, {rest}” depend on? I asked more than one question before it.")
    if ctx.pending is not None and ctx.pending[0] == key:
        ctx.pending = None  # "is anyone there? if yes, ask them …": the errand uses the answer itself
    if ctx.pending_which and ctx.last_looks and key == ctx.last_looks[-1][1].key:
        ctx.pending_which = False  # "every meeting room: anyone in? if there is, ask them …": likewise
    looks_here = [(room, lk) for room, lk in ctx.last_looks if any(st is lk for st in reading.steps)]
    if not otherwise and len(looks_here) > 1 and key == ctx.last_looks[-1][1].key:
        # "each store cupboard: is the ladder in there? photo if it is": a branch after each room's look
        for room, each in looks_here:
            at = next(i for i, st in enumerate(reading.steps) if st is each)
            ctx.here = room
            ctx.branch_look = (room, each.kind, value == "yes")
            try:
                body = _read_branch_body(rest, gaz, ctx, reading)
            finally:
                ctx.branch_look = None
            reading.steps.insert(at + 1, Branch(each.key, value, body))
        ctx.here = None
        return []
    if key in ctx.free_keys:  # "if it's free": nobody there
        value = "no" if value == "yes" else "yes"
    if otherwise:  # the else of the branch just made
        last = reading.steps[-1] if reading.steps else None
        if isinstance(last, Branch) and last.key == key and not last.orelse:
            look = next(((room, lk) for room, lk in ctx.last_looks_all if lk.key == key), None)
            ctx.branch_look = (look[0], look[1].kind, last.value != "yes") if look is not None else None
            try:
                last.orelse = _read_branch_body(rest, gaz, ctx, reading)
            finally:
                ctx.branch_look = None
            return []
    return _branch_on(key, value, rest, gaz, ctx, reading)


def _latest_is_look(ctx: _Context) -> bool:
    return bool(ctx.last_looks) and ctx.last_looks[-1][1].key == ctx.latest


def _branch_on(key: str, value: str, rest: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> list[Step]:
    look = next(((room, lk) for room, lk in ctx.last_looks_all if lk.key == key), None)
    ctx.branch_look = (look[0], look[1].kind, value == "yes") if look is not None else None
    asked = next((a for a in ctx.asks_all if a.key == key), None)
    ctx.branch_answer = (asked, value) if asked is not None and look is None else None
    try:
        body = _read_branch_body(rest, gaz, ctx, reading)
    finally:
        ctx.branch_look, ctx.branch_answer = None, None
    return [Branch(key, value, body)]


_NOTHING_THEN = re.compile(r"(?:(?:then|just|oh|ok|okay|well)[ ,]+)*(?:never mind|don't bother|forget it|leave it|"
                           r"do nothing|nothing|that's fine|that's ok|no worries|no need|no matter|fine|"
                           r"don't worry(?: about it)?)(?:[ ,]+(?:then|thanks|ta))?[\s.!]*", re.IGNORECASE)


def _read_branch_body(rest: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> list[Step]:
    if not rest:
        raise _Unread("What should I do then? The errand stops after “if …”.")
    if _NOTHING_THEN.fullmatch(rest.strip()):
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", rest)))
        return []  # "if no, never mind": nothing to do then
    here = ctx.here
    body: list[Step] = []
    for clause in _clauses(rest):
        bare = _strip_lead(clause)
        if bare:
            body.extend(_read_clause(bare, gaz, ctx, reading))
    if not body:
        raise _Unread(f"What should I do then? The errand stops at “{rest}”.")
    ctx.here = here if ctx.here == here else None
    return body


def _choice_named(text: str, choices: tuple[str, ...]) -> str | None:
    """The choice `text` names: said whole ("the red one"), or by a word that only one choice has ("standing"
    for "standing desk")."""
    low = text.lower()
    whole = next((c for c in choices if re.search(rf"\b{re.escape(c.lower())}\b", low)), None)
    if whole is not None:
        return whole
    said = {w for w in re.findall(r"[a-z0-9£$']+", low) if len(w) > 2 and w not in _STOPWORDS | _FUNCTION}
    fits = [c for c in choices if said & {w for w in c.lower().split() if w not in ("one", "ones")}]
    return fits[0] if len(fits) == 1 else None


# -- asking --------------------------------------------------------------------------------------------
_EMBED = re.compile(r"^(?P<who>.*?)\s*(?:,\s*)?(?::\s*|\b(?P<conj>if|whether|wether)\b\s*)(?P<q>.*)$",
                    re.IGNORECASE)


def _with_event(q: str, ctx: _Context) -> str:
    """ "Summer party RSVPs are due tomorrow … find out if they're coming": coming to the summer party."""
    if not re.fullmatch(r"(?:he|she|they|you)(?:'s|'re| is| are) (?:still )?coming", q.strip(" ?.,"), re.IGNORECASE):
        return q
    event = next((m.group(1).lower() for said in reversed(ctx.background) for m in [re.match(
        r"^(?:the |our |my )?([a-z]+(?: [a-z]+)?) (?:is|are|'s|rsvps|invites|tickets|sign-ups)\b", said,
        re.IGNORECASE)] if m), None)
    if event is None:  # "remind Lena about the 3 o'clock meeting and ask if she's still coming": that meeting
        event = next((m.group(1) for said in reversed(ctx.said) for m in [re.search(
            r"\bthe ((?:\d{1,2} o'clock|[a-z]+)(?: [a-z]+)?? (?:meeting|party|lunch|drinks|quiz|talk|demo|workshop|"
            r"training|walkthrough|drill|review|call|session|social|briefing|stand-up|standup)|\d{1,2} o'clock)\b",
            said, re.IGNORECASE)] if m), None)
    return f"{q.strip(' ?.,')} to the {event}" if event is not None else q


def _ask(rest: str, gaz: Gazetteer, ctx: _Context, *, subject_named: bool = False) -> list[Step]:
    """ "ask Priya if she can make it" (the words after the verb)."""
    rest = rest.strip(" ,")
    two = re.match(r"^(?P<who>.+?)\s+(?P<conj>if|whether)\s+(?P<one>.+?),?\s+and\s+(?:whether|if)\s+(?P<two>.+)$", rest,
                   re.IGNORECASE)
    if two and not re.search(r"\b(?:if|whether)\b", two.group("one"), re.IGNORECASE):
        # "ask him if he's done the holiday rota, and whether he wants me to print it": two questions to him
        first = _ask(f"{two.group('who')} {two.group('conj')} {two.group('one')}", gaz, ctx,
                     subject_named=subject_named)
        topic = _topic_phrase(two.group("one"))
        asked = [a.person for a in ctx.last_asks if a.person]
        who = " and ".join(asked) if asked else two.group("who")
        asked_first = list(ctx.last_asks)
        second = _ask(f"{who} whether {two.group('two')}", gaz, ctx)
        ctx.last_asks = asked_first + ctx.last_asks  # "report back": both answers
        for step in second if topic else []:  # "… whether he wants me to print it": it is the holiday rota
            if isinstance(step, AskStep):
                step.question = re.sub(r"\b(print|send|book|bring|sign|check|email|copy|file|read) it\b",
                                       rf"\1 the {topic}", step.question)
        return first + second
    aux = r"(?:does|do|did|is|are|can|could|will|would|has|have)\s+(?:he|she|they)\b"
    two = re.match(rf"^(?P<who>[A-Z][a-z]+(?:(?:,\s*|\s+and\s+)[A-Z][a-z]+)*)\s*[:,]?\s+(?P<one>{aux}.+?),?\s+and\s+"
                   rf"(?P<two>{aux}.+?)[?.!]*$", rest)
    if two and gaz.people_named(two.group("who")):
        # "ask Priya two things: does she want tea or coffee, and is she coming to the 3 o'clock": two questions
        first = _ask(f"{two.group('who')} {two.group('one')}", gaz, ctx)
        before = list(ctx.last_asks)
        second = _ask(f"{two.group('who')} {two.group('two')}", gaz, ctx)
        ctx.last_asks = before + ctx.last_asks  # "report back": both answers
        return first + second
    rest = re.sub(r"^(?:them |everyone |people )?who (wants|would like|'d like|needs|fancies|is having|'s having|"
                  r"is coming|'s coming|can)\b", r"them whether they \1", rest,
                  flags=re.IGNORECASE)  # "ask who wants tea": whoever is there, whether they want it
    named = re.match(r"^([A-Z][a-z]+)(?='s\b)", rest)
    if named and gaz.person(named.group(1)) is not None:
        _not_someone_else(named.group(1), rest[named.end():])  # "ask Marco's boss …"
    # who: named people, pronouns, everyone in a room, whoever is there
    m = _EMBED.match(rest)
    if m and not m.group("conj") and re.search(r"\b(?:which|what|when|where|how|who|would|will|could|can|do|does|"
                                                r"is|are|has|have)\b", m.group("who"), re.IGNORECASE):
        m = None  # "Jun which snack he'd like: fruit, …": the colon is inside the question
    who_text, q = (m.group("who"), m.group("q")) if m else (rest, "")
    direct = False
    if not m:
        # "ask her tea or coffee", "ask Jun which snack he'd like", "ask her would she like a biscuit"
        mm = re.match(r"^(?P<who>(?:[A-Z][a-z]+(?:,\s*|\s+and\s+|\s+)?)+|her|him|them|everyone(?: in [a-z0-9 ]+?)?|"
                      r"everybody(?: in [a-z0-9 ]+?)?|each of them|whoever(?:'s| is)? (?:there|in [a-z0-9 ]+))\s+"
                      r"(?P<q>(?:which|what|when|where|how|who|would|will|could|can|do|does|did|is|are|has|have)\b.*|"
                      r".+\bor\b.+)$", rest)
        if mm:
            who_text, q, direct = mm.group("who"), mm.group("q"), True
        elif ctx.told_question and re.fullmatch(r"(?:him|her|them|all of them|each of them|"
                                                 r"(?:[A-Z][a-z]+(?:,\s*|\s+and\s+|\s+)?)+)", rest.strip(" ,.!?")):
            return _ask_told(gaz.people_named(rest) or ctx.people, gaz, ctx)
        elif ctx.question and gaz.people_named(rest) and re.fullmatch(
                r"(?:(?:" + _alternation(list(gaz.person_names)) + r")(?:,\s*|\s+and\s+|\s+)?)+"
                r"(?:too|as well|instead|first|next|then|also)?", rest.strip(" ,.!?"), re.IGNORECASE):
            return _ask_people(gaz.people_named(rest), *ctx.question, gaz, ctx)  # "if not, ask Wei": the same
        elif re.match(r"^(?:him|her|them|[A-Z][a-z]+)\s+the same(?: question| thing)?(?: too| as well)?$", rest) \
                and ctx.question:
            people = gaz.people_named(rest) or ctx.people
            return _ask_people(people, *ctx.question, gaz, ctx)
        elif re.match(r"^(?:him|her|them|[A-Z][a-z]+)\s+(?:about|for)\b", rest):
            raise _Unread(f"What should I ask {rest.split()[0]}? “{rest}” doesn't say the question.")
        else:
            raise _Unread()
    if re.search(r"\bor\b", who_text) and not gaz.people_named(who_text) and not q:
        raise _Unread()
    people, room = _who(who_text, gaz, ctx)
    names = _alternation(list(gaz.person_names)) or "(?!)"
    also = re.search(rf",?\s+(?:and|then|also)\s+((?:(?:{names})(?:,\s*|\s+and\s+|\s+)?)+)\s*"
                     r"(?:too|as well|also)\s*[?.!]*$", q, re.IGNORECASE)
    if also and people and room is None:
        people = people + [p for p in gaz.people_named(also.group(1)) if p not in people]
        q = q[:also.start()]
    if not q.strip():
        raise _Unread(f"What should I ask {who_text or 'them'}?")
    q = re.sub(r",?\s+(?:and|but)\s*,?\s*$", "", q)  # "whether he'd like a biscuit and, if he wants one, …"
    q = re.sub(r",?\s+or not\s*([?.!]*)\s*$", r"\1", q)  # "whether she's coming or not": the same yes/no question
    # "if the parcel is his" is asked about too: read as whole, it made one held-out errand wrong (see docs)
    if _CUT_OFF.search(q.strip(" .?!")):
        raise _Unread(f"The errand stops at “{q.strip()}”: what should I do then?")
    if ctx.last_thing and re.search(r"\bone(?:\s+(?:too|as well|then))?\s*$", q.strip(" ?.")) and \
            not re.search(r"\b(?:a|an|the|this|that|another|other)\s+(?:[a-z-]+\s+)?one"
                          r"(?:\s+(?:too|as well|then))?\s*$", q.strip(" ?."), re.IGNORECASE):  # "a normal one"
        q = re.sub(r"\bone((?:\s+(?:too|as well|then))?\s*[?.]?\s*)$", ctx.last_thing + r"\1", q.strip())  # "wants one"
    if re.fullmatch(r"(?:he|she|they|you)(?:'s|'re| is| are) (?:still )?(?:coming|going|up for it)",
                    q.strip(" ?.,"), re.IGNORECASE) and not ctx.background and _with_event(q, ctx) == q:
        raise _Unread(f"“{q.strip(' ?.,')}”: coming to what, or going where? Say what it is, for example “if they're "
                      "coming to the quiz on Friday”.")
    q = _with_event(q, ctx)
    if ctx.photo_said and re.search(r"\b(?:on|of|in|about) it\b", q):
        q = re.sub(r"\b(on|of|in|about) it\b", rf"\1 {ctx.photo_said}", q, count=1)  # the listener never saw "it"
    q = _referents_named(q, ctx, gaz)
    question, choices, group = _question(q, direct, people)
    named_in = [p.name for c in choices for p in gaz.people_named(c)]
    if named_in:  # "ask Marco tea or coffee and Priya tea or coffee": a second person inside the answers
        raise _Unread(f"I'm not sure what to ask: “{q.strip()}” has {named_in[0]} among the answers. Could you say "
                      f"each person's question on its own (for example: ask Marco tea or coffee, then ask "
                      f"{named_in[0]} the same)?")
    ctx.indirect = re.sub(r",?\s*(?:yes or no|y/n)\s*$", "", q.strip(" ,?"), flags=re.IGNORECASE)
    if room is not None and not people:  # whoever is in a room
        # "ask anyone in there if they've booked it": the room they are in is what "it" is
        question = re.sub(r"\b(booked|reserved|booking|reserving|book|reserve) it\b", r"\1 this room", question)
        steps: list[Step] = []
        for r in (room if isinstance(room, list) else [room]):
            steps += _ask_whoever(r, question, choices, group, ctx)
        return steps
    if room is not None and people:  # everyone in a room: one visit, a question each
        steps = _go(room if isinstance(room, str) else room[0], ctx)
        asks = [_new_ask(p.name, question, choices, group, ctx) for p in people]
        ctx.last_asks, ctx.people = asks, people
        ctx.question = (question, choices, group)
        ctx.latest = asks[-1].key
        return steps + list(asks)
    return _ask_people(people, question, choices, group, gaz, ctx)


def _not_someone_else(who: str, after: str) -> None:
    """ "Tell Priya's manager …": someone known only through Priya, whom the robot cannot find: asked about."""
    other = re.match(r"^'s\s+(?!(?:office|desk|room|door|place)\b(?!\s+(?:mate|neighbour)))((?:office )?[a-z]+)",
                     after.strip(), re.IGNORECASE)
    if other:
        raise _Unread(f"Who is {who}'s {other.group(1)}? I only know the people who work here by name; say "
                      "who it is.")


_CUT_OFF = re.compile(r"\b(?:um+|uh+|er+m?|to|a|an|the|and|or|if|whether|(?<!rid )(?<!out )of|my|your|he|she|"
                      r"they|we|i|his|their|is|are|can|could|would|will|have)\s*$",
                      re.IGNORECASE)  # "ask Wei whether he": cut off ("… they want rid of" is whole)


_ONLY = re.compile(r"^(?:(?:oh|and|but)[, ]+)?(?:just|only)\s+(?:the ones|those|the rooms|the offices)\s+"
                   r"(?:on|in|along|off|down|at)\s+the\s+(?:east|west|north|south)(?:ern)?\s+"
                   r"(?:row|side|wing|end|corridor|hallway)(?:\s+please)?[.!]*$", re.IGNORECASE)


def _only_these(sentence: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> bool:
    """ "Go round the offices and ask … Just the ones on the south row.": the rooms already gone round, cut
    to those; True when the sentence said that (and was done)."""
    if not _ONLY.match(sentence.strip()):
        return False
    visited = [st.place for st in reading.steps if isinstance(st, Visit) and st.place != "home"]
    kinds = {getattr(gaz.find(r), "category", None) for r in visited}
    if len(visited) < 2 or len(kinds) != 1:
        raise _Unread(f"“{sentence.strip()}”: the ones of which rooms? Say the rooms, or put it with them.")
    keep = set(_subset(visited, sentence, gaz, ctx))
    if any(not isinstance(st, Visit | AskStep | LookStep) for st in reading.steps):
        raise _Unread(f"“{sentence.strip()}”: which part of the errand does that cut? Say it with the rooms.")

    def kept(st: Step) -> bool:
        if isinstance(st, Visit):
            return st.place == "home" or st.place in keep
        room = st.key.rsplit("/", 1)[-1] if isinstance(st, AskStep | LookStep) else ""
        return room not in visited or room in keep

    gone = {st.key for st in reading.steps if isinstance(st, AskStep | LookStep) and not kept(st)}
    reading.steps = [st for st in reading.steps if kept(st)]
    ctx.groups = {g: [k for k in keys if k not in gone] for g, keys in ctx.groups.items()}
    ctx.last_asks = [a for a in ctx.last_asks if a.key not in gone]
    ctx.last_looks = [(r, lk) for r, lk in ctx.last_looks if lk.key not in gone]
    ctx.every = [r for r in ctx.every if r in keep]
    return True


def _vocatives_joined(sentences: list[str], gaz: Gazetteer) -> list[str]:
    """ "Wei. Lunch, yes or no?": a name said alone before a question is who it is for ("Wei: lunch, …?"); a
    "y/n" after a question belongs to it."""
    out: list[str] = []
    for sentence in sentences:
        if out and sentence.endswith("?") and re.fullmatch(r"[A-Za-z][a-z]+[.!]?", out[-1]) and \
                gaz.person(out[-1].rstrip(".!")) is not None:
            out[-1] = f"{out[-1].rstrip('.!')}: {sentence}"
        elif out and out[-1].endswith("?") and re.fullmatch(r"(?:y/n|yes or no|yes/no)[?.!]*", sentence, re.IGNORECASE):
            out[-1] = f"{out[-1].rstrip('?')}, yes or no?"  # "ok to move your 1-to-1? y/n": the answers it wants
        else:
            out.append(sentence)
    return out


def _stated_question(sentence: str, gaz: Gazetteer) -> tuple[list[Any], str] | None:
    """ "Which day suits Hannah for her appraisal, Monday, Wednesday or Friday?", "I need a quick answer from
    Aisha: can she do the tour?": the teacher's own question about one person, to be put to them."""
    s = _strip_lead(sentence.strip())
    if not sentence.strip().endswith("?") or _REQUEST.search(s) or _LEADING_VERB.match(s):
        return None
    head, colon, tail = s.partition(":")
    vocative = bool(colon) and gaz.person(head.strip()) is not None and \
        re.fullmatch(r"[A-Za-z][a-z]+", head.strip()) is not None  # "hannah - is the report going out today?"
    question = tail.strip() if colon and (vocative or re.match(r"^(?:i need|i want|i'd like|quick question|question)\b",
                                                                head, re.IGNORECASE)) else s
    people = [gaz.person(head.strip())] if vocative else gaz.people_named(sentence)
    terse = vocative and (re.search(r"\bor\b", question) is not None or
                          re.search(r",?\s*(?:yes or no|y/n)\s*\??$", question, re.IGNORECASE) is not None)
    if len(people) != 1 or not (terse or re.match(r"^(?:which|what|when|where|how|who|would|will|could|can|does|"
                                                  r"did|is|are|has|do|have|was|were|ok|okay)\b", question,
                                                  re.IGNORECASE)):
        return None
    if re.match(r"^(?:is|are)\s+(?:anyone|anybody|someone|there|" + re.escape(people[0].name) + r"\s+(?:in|at|there|"
                r"around))\b", question, re.IGNORECASE):
        return None  # "is Daniel at his desk?": a look, not a question for him
    return people, question.rstrip("?")


def _ask_told(people: list[Any], gaz: Gazetteer, ctx: _Context) -> list[Step]:
    """The question the teacher stated before ("I need to know if Marco can …"), put to the people now."""
    q = ctx.told_question or ""
    ctx.told_question = None
    if ctx.told_direct:
        name = people[0].name if len(people) == 1 else None
        q = re.sub(r",?\s*(?:yes or no|y/n)\s*\??$", "", q.strip(), flags=re.IGNORECASE).strip(" ,?")
        q = re.sub(r"^(?:ok|okay|alright|all right)\s+(?=to\b|if\b)", "is it OK ", q, flags=re.IGNORECASE)  # "ok to …?"
        question = _sentence(to_listener(q, name)).rstrip("?") + "?"
        question = re.sub(r"\byou(?=,| for| on| at|\?)", "you", question)
        choices = _choices(q) or _YESNO
        topic = _topic(q, choices if choices != _YESNO else ())
        ctx.indirect = ""
        return _ask_people(list(people), question, choices, topic, gaz, ctx)
    subject = re.match(r"^(" + _alternation([p.name for p in people]) + r")\b", q, re.IGNORECASE) if people else None
    if subject:
        q = ("they" if len(people) > 1 else "he") + q[subject.end():]
    question, choices, group = _question(q, False, people)
    ctx.indirect = q
    return _ask_people(list(people), question, choices, group, gaz, ctx)


def _ask_people(people: list[Any], question: str, choices: tuple[str, ...], group: str, gaz: Gazetteer,
                ctx: _Context) -> list[Step]:
    steps: list[Step] = []
    asks: list[AskStep] = []
    for p in people:
        if p.name != ctx.found:
            steps += _go(gaz.room_of(p), ctx, gaz)
        ask = _new_ask(p.name, question, choices, group, ctx)
        steps.append(ask)
        asks.append(ask)
    ctx.last_asks, ctx.people = asks, people
    ctx.question = (question, choices, group)
    ctx.latest = asks[-1].key if asks else ""
    return steps


def _ask_whoever(room: str, question: str, choices: tuple[str, ...], group: str, ctx: _Context) -> list[Step]:
    steps = _go(room, ctx)
    key = _key(group, room, ctx)
    ask = AskStep("", question, choices, key, group)
    ctx.asks_all.append(ask)
    ctx.indirects[key] = ctx.indirect
    ctx.groups.setdefault(group, []).append(key)
    ctx.last_asks = [ask]
    ctx.question = (question, choices, group)
    ctx.latest = key
    return [*steps, ask]


def _new_ask(person: str, question: str, choices: tuple[str, ...], group: str, ctx: _Context) -> AskStep:
    key = _key(group, person, ctx)
    ctx.groups.setdefault(group, []).append(key)
    ask = AskStep(person, question, choices, key, group)
    ctx.asks_all.append(ask)
    ctx.indirects[key] = ctx.indirect
    return ask


def _key(group: str, who: str, ctx: _Context) -> str:
    key = f"{group}/{who}"
    n = 2
    while key in ctx.keys:
        key = f"{group}{n}/{who}"
        n += 1
    ctx.keys.add(key)
    return key


def _take_visits(ctx: _Context) -> list[str]:
    """The places just visited, taken over by "… and in each one": their visits come out of the reading (the
    caller's steps visit them again, each with its part)."""
    ctx.drop_visits = len(ctx.recent_visits)
    ctx.here = None
    return list(ctx.recent_visits)


def _go(place: str, ctx: _Context, gaz: Gazetteer | None = None) -> list[Step]:
    if ctx.here == place or (gaz is not None and _inside(ctx.here or "", place, gaz)):
        return []
    ctx.here = place
    return [Visit(place)]


def _who(text: str, gaz: Gazetteer, ctx: _Context) -> tuple[list[Any], str | list[str] | None]:
    """The people a question goes to, and the room when it is everyone (or whoever is) in one."""
    low = text.lower().strip(" ,")
    low = re.sub(r"^(?:go and|go|pop over to|pop along to|nip to|swing by)\s+", "", low)
    if not low and ctx.people:
        return list(ctx.people), None
    if re.search(r"\b(whoever|the person|each person|everyone|everybody|people|them)\b", low) and \
            len(ctx.recent_visits) > 1 and not gaz.place(low):
        rooms = _take_visits(ctx)
        return [], rooms
    if re.search(r"\b(whoever|the people|people|everyone|everybody|anyone|anybody)\b", low):
        listed = [r for r in _rooms_listed(low, gaz) if hasattr(gaz.find(r), "min")]
        if len(listed) > 1:
            return [], listed  # "the people in offices 10, 11 and 12": whoever is in each
        every = next(((k, m) for m in _EVERY.finditer(low) if (k := gaz.kind(m.group(2))) in _ROOM_KINDS), None)
        if every is not None:  # "whoever's in each office on the south row": whoever is in each, nearest first
            order, left = gaz.visiting_order(every[0])
            rooms = _subset(order, low[every[1].start():], gaz, ctx)
            ctx.left_out.update(left)
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", low)))
            return [], rooms
    if low in ("them", "they", "him", "her", "") and ctx.branch_look is not None and ctx.branch_look[1] == "person" \
            and not ctx.people and not ctx.sought:
        return [], ctx.branch_look[0]  # "every meeting room: anyone in? if so, ask them …": whoever is in this one
    if low in ("them", "they", "him", "her", "") and not ctx.people and ctx.last_looks and \
            ctx.last_looks[-1][1].kind == "person":
        return [], ctx.last_looks[-1][0]  # "is anyone there? if yes, ask them …": whoever is in that room
    if re.search(r"\b(everyone|everybody|each person|every person|all the people|the people|each of them|all of them)"
                 r"\b", low):
        place = gaz.place(low)
        if re.search(r"\bthere\b", low) and place is None:
            place = ctx.here or ctx.mentioned
        if re.search(r"\bin the building\b|\beveryone$|\beverybody$", low) and place is None:
            if re.search(r"\bin the building\b", low):
                order, _ = gaz.visiting_order("person")  # the people who are in, nearest first
                present = [gaz.person(name) for name in order if gaz.person(name) is not None]
                return present or [p for p in gaz.people if p.present], None
            if ctx.people and re.search(r"\beach of them\b|\ball of them\b", low):
                return list(ctx.people), None
            raise _Unread("Who should I ask: everyone in one room (which?), or everyone in the building?")
        if place is None:
            if ctx.people and re.search(r"\beach of them\b|\ball of them\b", low):
                return list(ctx.people), None
            if ctx.here and ctx.here != "home" and re.search(r"\b(?:each|all|both) of them\b|^everyone$", low) and \
                    [p for p in gaz.people if gaz.room_of(p) == ctx.here]:
                place = ctx.here  # "go to the design lab" then "ask each of them …": the people there
            else:
                raise _Unread("Who is everyone here: which room should I ask in?")
        people = [p for p in gaz.people if gaz.room_of(p) == place]
        if not people:
            return [], place
        return people, place
    if re.search(r"\bwhoever\b|\bthe person in\b|\bwhoever's\b|\bpeople in\b|"
                 r"^(?:anyone|anybody|someone|somebody)(?: who's| who is)?(?: in)?(?: there| here)?$", low) or \
            (low in ("them", "people") and ctx.every):
        if ctx.every and not gaz.place(low):
            return [], list(ctx.every)
        place = gaz.place(low) or ctx.here or ctx.mentioned
        if place is None:
            raise _Unread("Whoever is where? Which room should I go to?")
        return [], place
    named = gaz.people_named(text)
    if named:
        return named, None
    if low in ("her", "him", "them", "she", "he", "they", "each of them") or low.startswith(("her ", "him ")):
        if ctx.people:
            return list(ctx.people), None
        raise _Unread(f"Who should I ask? I don't know who “{low}” is.")
    if low in ("", "everyone", "each") and ctx.every:
        return [], list(ctx.every)
    unknown = re.match(r"^([A-Z][a-z]+)\b", text.strip())
    if unknown:
        raise _Unread(f"I don't know anyone called {unknown.group(1)} here. Who do you mean?")
    if ctx.every and low in ("", "them", "people", "each one"):
        return [], list(ctx.every)
    raise _Unread(f"Who should I ask? I don't know who “{text.strip()}” is." if text.strip() else
                  "Who should I ask? The errand doesn't say who.")


_CHOICES = re.compile(r"(?P<list>(?:[\w'-]+(?: [\w'-]+){0,2},\s+)*[\w'-]+(?: [\w'-]+){0,2}),?\s+or\s+"
                      r"(?P<last>[\w'-]+(?: [\w'-]+){0,3})$", re.IGNORECASE)
_TRAILING_TIME = re.compile(r"\s+(?:on friday|today|tomorrow|this afternoon|this morning|next week|for lunch|instead)"
                            r"$", re.IGNORECASE)


def _question(q: str, direct: bool, people: list[Any]) -> tuple[str, tuple[str, ...], str]:
    """The question as the robot asks it, its choices and its topic, from the words after "if" / ":"."""
    q = q.strip(" ,")
    q = re.sub(r",?\s*(?:yes or no|y/n)\s*$", "", q, flags=re.IGNORECASE).strip(" ,?")
    q = re.sub(r"\s+(?:then|as well|please|for me)$", "", q, flags=re.IGNORECASE)  # "… wants one then"
    name = people[0].name if len(people) == 1 else None
    choices = _choices(q)
    low = q.lower()
    if direct and re.match(r"^(would|will|could|can|do|does|did|is|are|has|have)\s+(he|she|they)\b", low):
        # "ask her would she like a biscuit": already a question, about her
        aux, _pron, rest = q.split(None, 2) if len(q.split()) > 2 else ([*q.split(), "", ""])[:3]
        aux = _agree(aux.lower()) if aux.lower() in ("does", "is", "has", "was") else aux.lower()  # "does he": "do you"
        question = _sentence(f"{aux} you {to_listener(rest, name)}").rstrip("?") + "?"
    elif direct and not choices and re.match(r"^(?:he|she|they)(?:'s|'d|'ll|'re)?\s+\w", low):
        question = direct_question(q, name)  # "ask him he has the fire drill information, yes or no": the "if" unsaid
    elif direct and re.match(r"^(which|what|when|where|how|who)\b", low):
        question = _wh_question(q, name)
        if not choices and re.match(r"^(which|what|who|where|when|how)\b", low):  # an open question: yes/no is no
            # answer to "who are you here to see?"; the teacher says what answers to listen for
            raise _Unread(f"What answers should I offer for “{question}”? Say the choices, for example "
                          "“tea, coffee or water”.")
    elif direct or not re.search(r"\b(he|she|they|it|there|[A-Z][a-z]+|the|this|that|his|her|their)\b|"
                                 r"^(?:either|any|one) of (?:them|you)\b", q):
        # "ask her tea or coffee": just the choices; "ask whether half 4 works instead": turned round
        turned = direct_question(q, name) if not choices and not direct else ""
        question = f"Would you like {_or_list(choices)}?" if choices else \
            turned if re.match(r"(?:Does|Do|Did|Is|Are|Was|Were|Has|Have|Can|Could|Will|Would) ", turned) else \
            _sentence(to_listener(q, name)) + "?"
    else:
        question = direct_question(q, name)
    topic = _topic(q, choices)
    return question, choices or _YESNO, topic


def _wh_question(q: str, name: str | None) -> str:
    """ "which snack he'd like: fruit, crisps or chocolate" → "Which snack would you like: fruit, crisps or
    chocolate?"."""
    head, _, tail = q.partition(":")
    words_ = head.split()
    m = re.match(r"^(which\s+\w+|what\s+\w+|what|which|when|where|how|who)\s+(.*)$", head.strip(), re.IGNORECASE)
    if not m:
        return _sentence(to_listener(q, name)) + "?"
    wh, clause = m.group(1), m.group(2)
    inner = direct_question(clause, name).rstrip("?") if clause else ""
    if not inner or not words_:
        return _sentence(q) + "?"
    inner = inner[0].lower() + inner[1:]
    out = f"{_sentence(wh.lower())} {inner}"
    if tail.strip():
        out += ": " + tail.strip()
    return out.rstrip("?") + "?"


_WORD = r"[£$€]?(?:\d+(?:[.:]\d+)+(?:am|pm)?|[\w'-]+)"  # "9.15", "9:45", "£4.50" are one word
_ITEM = rf"(?:the |a |an |just |some |on |in )?{_WORD}(?: {_WORD}){{0,4}}"
_OR_LIST = re.compile(rf"(?P<list>(?:{_ITEM},\s+)*{_ITEM}),?\s+or\s+(?P<last>{_ITEM})", re.IGNORECASE)
_NOT_CHOICE = {"wants", "want", "like", "instead", "too", "also", "either", "please", "then", "now", "today",
               "tomorrow"}
_DAYS = {"monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday"}


def _choices(q: str) -> tuple[str, ...]:
    """The choices a question offers ("tea, coffee or just water" → tea, coffee, water), or () for yes/no."""
    text = re.sub(r"\?$", "", re.split(r":(?!\d)", q)[-1].strip())  # "9:15" is a time, not a colon
    text = _TRAILING_TIME.sub("", text)
    found = list(_OR_LIST.finditer(text))
    m = found[-1] if found else None
    if m is None:
        return ()
    last = _item(re.split(r"\s+(?:when|because|so|if|before|after|at|this|next|today|tomorrow|tonight|instead|"
                          r"please|from|on|off|for(?! (?:two|one|three|four|sharing|here)\b)|"
                          r"with (?:the|a|an|his|her|their|your|our))\b", m.group("last"))[0])
    items = [x for x in re.split(r",\s+", m.group("list"))]
    # the words before the list are not choices: "she wants her permit for the front car park" → front car park
    first = re.split(r"\b(?:she|he|they|you|wants?|like|prefers?|fancy|fancies|takes?|have|has|her|his|their|"
                     r"would|'d|rather|choose|pick|for|to|whether|if|in|on|between|be|is|are)\b", items[0])[-1]
    first = _item(first)
    size = len(re.sub(r"^(?:with|without|on|in|at|by|for)\s+", "", last).split())
    one = last.split()[-1:] == ["one"] and size == 2  # "the front car park or the back one": the first whole
    if len(first.split()) > size and not _KNOWN_MULTIWORD.search(first) and not one:
        first = " ".join(first.split()[-size:])  # "to present first or second": first; "sit at table 1": table 1
    if len(first.split()) == 2 and len(items) == 1 and len(last.split()) == 2 and \
            first.split()[1].lower() == last.split()[1].lower() and last.split()[1].lower() in _SHARED_HEADS:
        first, last = first.split()[0], last.split()[0]  # "the Italian place or the Thai place": Italian, Thai
    if len(first.split()) == 1 and len(items) == 1 and len(last.split()) == 2 and \
            last.split()[1].lower() in _SHARED_HEADS:
        last = last.split()[0]  # "the morning or afternoon slot": morning, afternoon (the slot is both's)
    said = items[0].split()
    if len(last.split()) == 2 and len(first.split()) == 1 and len(said) >= 2 and said[-1] == first and \
            re.fullmatch(r"in|on|over|by|at", said[-2], re.IGNORECASE):
        first = f"{said[-2]} {first}"  # "in person or over Teams": the two ways, each with its own word
    out = [first, *(_item(x) for x in items[1:]), last]
    if len(items) >= 2 and re.search(r"\b(?:a|an|some|any)\s+[\w'-]+$", items[0], re.IGNORECASE) and \
            not any(re.match(r"(?:a|an|some|the)\s", x.strip(), re.IGNORECASE) for x in items[1:]):
        out = out[1:]  # "a snack, fruit, crisps or chocolate": what the choices are of, then the choices
    out = [x for x in out if x and x.lower() not in _NOT_CHOICE]
    if sum(x.lower() in _DAYS for x in out) >= 2:  # "for her appraisal, Monday, Wednesday or Friday": the days
        out = [x for x in out if x.lower() in _DAYS]
    if len(out) >= 3 and {"yes", "no"} <= {x.lower() for x in out}:
        return tuple(x.lower() for x in out)  # "yes, no or maybe": the answers the teacher allows
    if any(x.lower() in ("yes", "no", "not") for x in out):
        return ()
    numbered = re.match(r"^(.*\D)\s*\d+$", out[0])
    if numbered and all(re.fullmatch(r"\d+", x) for x in out[1:]):  # "meeting room 1, 2 or 3": each a meeting room
        out = [out[0], *(f"{numbered.group(1).strip()} {x}" for x in out[1:])]
    # "the Italian place or the Thai place": a name's capital kept; a word at the start of the question is no name
    named = {w for w in re.findall(r"(?<=\w )[A-Z][a-z]+", text)}
    return tuple(dict.fromkeys(x if re.match(r"^[A-Z][a-z]+day$", x) or (x[:1].isupper() and x.split()[0] in named)
                               else x.lower() for x in out)) if len(out) >= 2 else ()


_SHARED_HEADS = frozenset({"slot", "slots", "session", "sessions", "shift", "shifts", "option", "time",
                           "meeting", "class", "appointment", "booking", "train", "bus", "start", "finish", "sitting",
                           "version", "copy", "edition", "size", "desk", "seat", "place", "restaurant", "table",
                           "room", "flight", "day", "week", "date"})
"""Nouns two choices share when only the last says them: "the morning or afternoon slot"."""

_KNOWN_MULTIWORD = re.compile(r"\b(meeting room \d+|office \d+|store cupboard \d+|design lab|robotics lab|"
                              r"print room|carrot cake|chocolate cake|with milk|just water)$", re.IGNORECASE)


def _item(text: str, last: bool = False) -> str:
    text = text.strip()
    text = re.sub(r"^(?:the|a|an|just|some|on(?! \w+ or\b)|in(?= the\b))\s+", "", text, flags=re.IGNORECASE)
    if last:
        text = re.split(r"\s+(?:at|on|in|for|with|this|next|today|tomorrow|instead|please)\b", text)[0] \
            if not _KNOWN_MULTIWORD.search(text) else text
    text = re.sub(r"\s+(?:option|please|instead)$", "", text, flags=re.IGNORECASE)
    return text.strip()


def _or_list(items: tuple[str, ...]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " or " + items[-1]


_TOPIC_SKIP = {"you", "that", "thats", "that's",
               "minute", "time", "today", "tomorrow", "morning", "afternoon", "one", "bit", "something",
               "anything", "thing", "way", "o'clock", "option", "lot", "week", "day"}


def _topic(q: str, choices: tuple[str, ...]) -> str:
    """A short word for what the question is about, used to name the kept answers ("meeting/Priya")."""
    if choices and choices != _YESNO and choices[0][:1].isalpha():  # "the 9.15 or the 9.45 train": "train"
        return re.sub(r"[^a-z0-9-]", "", choices[0].split()[0].lower()) or "choice"
    for word in reversed(re.findall(r"[A-Za-z][A-Za-z'-]+", q)):
        low = word.lower()
        if low in _TOPIC_SKIP or low in _STOPWORDS or len(low) < 3:
            continue
        return re.sub(r"[^a-z0-9-]", "", low) or "answer"
    return "answer"


_STOPWORDS = {"the", "and", "she", "he", "they", "her", "his", "him", "them", "their", "would", "could", "can",
              "will", "like", "want", "wants", "does", "did", "has", "have", "had", "got", "get", "are", "was",
              "were", "is", "be", "been", "for", "with", "from", "that", "this", "there", "here", "what", "which",
              "whether", "still", "just", "any", "some", "about", "yours", "your", "she's", "he's", "they're",
              "she'd", "he'd", "they'd", "need", "needs", "make", "coming", "come", "free", "going", "rather", "it's",
              "its", "our", "ours", "into", "onto", "over", "more", "less", "back", "then", "after", "before",
              "again", "too", "very", "quick", "good", "new", "soon", "now", "later", "all", "off", "out"}


# -- telling ---------------------------------------------------------------------------------------------
def _topic_phrase(indirect: str) -> str | None:
    """The thing a question was about: "if he's going to the fire drill debrief" → "the fire drill debrief"."""
    m = re.search(r"\b(?:the|a|an|her|his|their)\s+((?:[\w'-]+\s+){0,3}?[\w'-]+?)"
                  r"(?=\s+(?:this|today|tomorrow|tonight|at|on|for|yet|still|again|next)\b|\s*$)", indirect)
    return m.group(0).split(" ", 1)[1] if m else None


_DETERMINERS = frozenset(("the", "my", "our", "your", "his", "her", "their", "this", "that", "these", "those", "a",
                          "an", "each", "every"))
_NOT_IN_NP = frozenset((*_DETERMINERS, "and", "or", "then", "so", "but", "if", "whether", "go", "ask", "tell", "let",
                        "see", "check", "take", "you", "he", "she", "they", "it", "we", "i", "me", "him", "them", "is",
                        "are", "was", "were", "has", "have", "had", "be", "been", "do", "does", "did", "can", "could",
                        "will", "would", "want", "wants", "need", "needs", "says", "said", "all", "again", "still",
                        "yet", "now", "please", "to", "for", "of", "in", "on", "at", "with", "by", "from", "there",
                        "here", "keeps", "which", "who", "today", "tomorrow", "too", "as", "well", "about"))


def _noun_phrases(text: str) -> list[tuple[str, str]]:
    """(determiner, the words after it) for each "the …", "my …", "each …" in `text`, up to four words, ending
    before a function word, a verb in -ed or a possessive: "the heating's on the blink" → ("the", "heating")."""
    tokens = re.findall(r"[A-Za-z0-9][\w'-]*|[^\sA-Za-z0-9]", text)
    out: list[tuple[str, str]] = []
    for i, token in enumerate(tokens):
        if token.lower() not in _DETERMINERS:
            continue
        said: list[str] = []
        for j, t in enumerate(tokens[i + 1:i + 5], start=i + 1):
            low = t.lower()
            bare = re.sub(r"'s$", "", low)
            hour = re.fullmatch(r"\d{1,2}", bare) and tokens[j + 1:j + 2] == ["o'clock"]  # "the 3 o'clock"
            if not (re.fullmatch(r"[a-z][\w'-]*", bare) or hour) or bare in _NOT_IN_NP or \
                    (said and bare.endswith("ed")):
                break
            said.append(bare)
            if bare != low:
                break
        if said:
            out.append((token.lower(), " ".join(said)))
    return out


_NO_REFERENT = frozenset(("morning", "afternoon", "evening", "week", "day", "minute", "moment", "time", "way", "rest",
                          "lot", "bit", "answer", "answers", "tally", "one", "ones", "end", "same", "usual", "thing",
                          "things", "building", "floor", "side", "row", "corridor", "window", "door", "desk", "office",
                          "offices", "room", "rooms", "team", "boss", "people", "everyone", "person", "results",
                          "result", "question", "news", "message", "favour", "hand", "chance", "idea", "list",
                          "blink", "go", "mend", "loose", "spot", "dot", "house", "move", "phone",
                          "photo", "photos", "picture", "pictures", "pic", "pics", "look", "snap", "shot"))
_ROOM_USE = re.compile(r"\b(?:use|using|used|book|booking|booked|have|having|need|needs|needing|want|wants|reserve|"
                       r"give|reserved|take|borrow|tidy|tidied|clean|cleaned|lock|locked) $", re.IGNORECASE)
_DUMMY_IT = re.compile(r"\bmake it\b|\bit(?:'s|\s+is|\s+was|\s+will be|'ll be)\s+(?:ok|okay|fine|alright|all right|"
                       r"possible|worth|too|a good|better|easier|urgent|raining|late|early|time|going to)\b|"
                       r"\bis it (?:ok|okay|fine|alright|possible|worth)\b", re.IGNORECASE)


def _referent(plural: bool, before: str, gaz: Gazetteer, rooms: bool = False) -> str | None:
    """The thing "it" (or "them", with `plural`) last named before: "the heating's on the blink … ask whether
    they want it turned up" is the heating. People and times are never "it"; a room is only with `rooms`
    ("use it", "book it")."""
    if rooms:
        named = [r for r in gaz.places_in(before) if hasattr(gaz.find(r), "min")]
        if plural or not named:
            return None
        low = before.lower()  # the room in the teacher's word for it: "the boardroom", not "meeting room 4"
        said = max((a for a, canon in gaz.places.items() if canon == named[-1] and re.search(
            rf"\b{re.escape(a)}\b", low)), key=lambda a: (low.rfind(a), len(a)), default=named[-1])
        said = re.sub(r"^the ", "", said)
        return said if re.match(r"^(?:office|meeting room|store cupboard) \d", said) else f"the {said}"
    for det, np in reversed(_noun_phrases(before)):
        head = np.split()[-1]
        if head in _NO_REFERENT or np in _NO_REFERENT or gaz.person(np) is not None or gaz.person(head) is not None \
                or (re.search(r"\d", np) and "o'clock" not in np):
            continue
        place = gaz.place(np)
        if place is not None and hasattr(gaz.find(place), "min"):
            continue  # a room is "there", not "it"
        many = head.endswith("s") and not head.endswith(("ss", "us", "is"))
        if det in ("each", "every") and not many:  # "a photo of each whiteboard … wipe them"
            np, many = np + ("es" if head.endswith(("sh", "ch", "x")) else "s"), True
        if many != plural:
            continue
        return f"the {np}"
    return None


_TEACHER_WORDS = {"i'll": "we'll", "i will": "we will", "i'm": "we're", "i am": "we are", "i've": "we've",
                  "i have": "we have", "i'd": "we'd", "i was": "we were", "i": "we", "me": "us", "mine": "ours",
                  "myself": "ourselves"}


def _teacher_as_us(words_: str) -> str:
    """The teacher's "I", "me" and "my" in words the robot passes on, as the office's: said by the robot,
    "do you want me to print it?" would make the robot the printer, and "my notebook" the robot's."""
    def turned(m: re.Match[str]) -> str:
        said = m.group(0).lower()
        if said == "my":
            return "a" if re.search(r"\b(?:seen|found|spotted|noticed|got|picked up|come across|taken|borrowed)\s*$",
                                    words_[:m.start()], re.IGNORECASE) else "our"
        return _TEACHER_WORDS[said]

    return re.sub(r"(?<![\w'])(?:i'll|i will|i'm|i am|i've|i have|i'd|i was|i|me|mine|myself|my)(?![\w'])", turned,
                  words_, flags=re.IGNORECASE)


def _referents_named(words_: str, ctx: _Context, gaz: Gazetteer, *, they: bool = False, us: bool = True) -> str:
    """What the robot asks or tells someone, with the things and rooms "it", "them" and "in there" stand for
    named: the listener never heard the teacher's earlier words, so "Have you seen it?" would be nobody's."""
    earlier = ". ".join(ctx.said)
    out = words_
    pronouns = (("it", False), ("them", True), *((("they", True),) if they else ()))
    for pronoun, plural in pronouns:  # "they" only when said to one person: to a group, "they" is the listeners
        for m in reversed(list(re.finditer(rf"\b{pronoun}(?:'s|'re|'ve)?\b(?!')", out, re.IGNORECASE))):
            if pronoun == "it" and (_DUMMY_IT.search(out[max(0, m.start() - 5):m.end() + 20]) or
                                    re.match(r"\s+(?:or|and)\b", out[m.end():])):
                continue
            if any(np not in _NO_REFERENT for _, np in _noun_phrases(out[:m.start()])):
                continue  # "a blue mug with a duck on it": the listener hears what "it" is
            thing = _referent(plural, f"{earlier}. {out[:m.start()]}", gaz)
            if thing is None and _ROOM_USE.search(out[:m.start()]):
                thing = _referent(plural, f"{earlier}. {out[:m.start()]}", gaz, rooms=True)
            if thing is None or thing in out.lower():
                continue
            if m.group(0).endswith("'s"):  # "if it's the one that keeps jamming": the printer is
                thing += " has" if re.match(r"\s+(?:been|got|gone|had)\b", out[m.end():]) else " is"
            elif m.group(0).endswith(("'re", "'ve")):  # "they're ready in the print room": the printouts are
                thing += " are" if m.group(0).endswith("'re") else " have"
            if re.search(r"[.!?]\s*$", out[:m.start()]):
                thing = thing[:1].upper() + thing[1:]
            out = out[:m.start()] + thing + out[m.end():]
    out = _teacher_as_us(out) if us else out
    there = re.search(r"\b(in|into|out of|from) there\b", out)
    if there:
        rooms = [r for r in gaz.places_in(earlier) if hasattr(gaz.find(r), "min")]
        if rooms:
            out = out[:there.start()] + f"{there.group(1)} {ctx.the(rooms[-1])}" + out[there.end():]
    return out


def _resolve_it(message: str, ctx: _Context) -> str:
    """A message that starts "it's …" or "they're …" about the thing just asked about names it: "it's moved
    to the kitchen" → "The fire drill debrief has moved to the kitchen" (the listener never heard the
    teacher's words, so "it" would be nobody's)."""
    topic = _topic_phrase(ctx.indirect) if ctx.indirect else None
    if topic is None:
        return message
    m = re.match(r"^(it's|its|it is|it has|they're|they are)\s+(\w+)", message, re.IGNORECASE)
    if not m:
        return message
    pronoun, following = m.group(1).lower(), m.group(2).lower()
    plural = pronoun.startswith("they")
    noun = topic if not plural or topic.endswith("s") else topic + "s"
    if pronoun in ("it's", "its"):
        verb = "has" if following.endswith("ed") or following in ("been", "gone", "got", "come") else "is"
    elif pronoun == "it has":
        verb = "has"
    else:
        verb = "are" if plural else "is"
    return f"The {noun} {verb}{message[m.end(1):]}"


def _someone_else(what: str, pronoun: str, ctx: _Context, listeners: list[Any]) -> str:
    """A message about a third person said to the listener: "she's waiting" after "Daniel's visitor has
    arrived" is "Your visitor is waiting" (to Daniel), else "She is waiting"."""
    rest = re.sub(rf"^{pronoun}(?:'s\b| is\b)", f"{pronoun} is", what, flags=re.IGNORECASE)
    subject = pronoun
    for said in reversed(ctx.background):
        m = re.match(r"^(?:(?P<owner>[A-Z][a-z]+)'s|the|a|an|my) (?P<noun>[a-z]+)\b", said.strip())
        if m:
            owner = m.group("owner")
            mine = owner is not None and any(p.name == owner for p in listeners)
            subject = f"your {m.group('noun')}" if mine else (f"{owner}'s {m.group('noun')}" if owner
                                                              else f"the {m.group('noun')}")
            break
    return _sentence(re.sub(rf"^{pronoun}\b", subject, rest, count=1, flags=re.IGNORECASE).rstrip("."))


def _tell(clause: str, gaz: Gazetteer, ctx: _Context) -> list[Step]:
    """ "tell Hannah her 2 o'clock has moved", "tell him he can collect it", "let Ben know the room changed"."""
    names = _alternation(list(gaz.person_names)) or "(?!)"
    run = rf"(?:{names}|him|her|them|each of them|all of them|everyone|everybody)"
    m = re.match(rf"^(?:tell|inform|remind|let)\s+(?P<who>{run}(?:\s*(?:,|and|,\s*and)\s*{run})*)"
                 r"(?:\s+know)?(?:\s+that(?!')|\s+about|\s*,|\s*:)?\s*(?P<what>.*)$", clause, re.IGNORECASE)
    if not m:
        raise _Unread()
    _not_someone_else(m.group("who"), m.group("what"))
    if not m.group("what").strip():
        if ctx.background:  # "So the 3 o'clock has moved. Could you tell Priya?": the news is the sentence before
            m = re.match(r"^(?P<who>.*)$(?P<what>)", m.group("who"))
            assert m is not None
            what_text = ctx.background[-1]
        elif ctx.branch_look is not None:  # "if not, go and tell Marco": what was (not) found
            room, kind, found = ctx.branch_look
            the = ctx.the(room)
            what_text = f"there is {'a' if found else 'no'} {kind} in {the}" if kind != "person" else \
                f"{'someone' if found else 'nobody'} is in {the}"
            m = re.match(r"^(?P<who>.*)$(?P<what>)", m.group("who"))
            assert m is not None
        else:
            raise _Unread(f"What should I tell {m.group('who')}?")
    else:
        what_text = m.group("what")
        if _CUT_OFF.search(what_text.strip(" .?!")) or (len(what_text.split()) == 1 and \
                what_text.strip(" .?!").lower() in _STOPWORDS):
            raise _Unread(f"The errand stops at “{what_text.strip()}”: what should I tell {m.group('who')}?")
    who, what = m.group("who"), what_text
    low_who = who.lower()
    about = re.match(r"^(?:tell|inform|remind|let)\s+" + re.escape(who) + r"(?:\s+know)?\s+about\s", clause,
                     re.IGNORECASE)
    if about and clause.lower().startswith("remind"):  # "remind Lena about the 3 o'clock meeting"
        what = f"just a reminder about {what}"
    elif about:  # "tell Ben about the cake": what about it is the teacher's to say
        raise _Unread(f"What should I tell {who} about {what.strip(' .!?')}? Say the message itself.")
    if low_who.endswith(" know"):
        who = who[:-5]
        low_who = who.lower()
    named = gaz.people_named(who)
    group_words = re.match(r"^(them|him|her|each of them|all of them|everyone|everybody)$", low_who)
    if len(named) > 1:
        ctx.people = named
    found_there = ctx.branch_look is not None and ctx.branch_look[1] == "person" and ctx.branch_look[2]
    if not named and low_who in ("them", "him", "her", "whoever's there", "whoever is there") and found_there:
        # "is anyone in meeting room 2? if so, tell them the room is booked": whoever is there, there and then
        said = statement(what, None, group=True).rstrip(".") if what.strip() else ""
        if not said:
            raise _Unread(f"What should I tell {who}?")
        return [SayStep(said)]
    if not named and not group_words:
        # "tell her it's waiting" parses the pronoun as who; anything else is not a person we know
        first = re.match(r"^([A-Z][a-z]+)", who)
        if first:
            raise _Unread(f"I don't know anyone called {first.group(1)} here. Who do you mean?")
        raise _Unread()
    if re.fullmatch(r"the same(?: question| thing)?(?: too| as well)?[\s.!?]*", what.strip(), re.IGNORECASE) and named:
        if ctx.question is None or (ctx.last_asks == [] and "question" not in what):
            raise _Unread(f"What should I tell {who}? “The same” as what?")
        return _ask_people(named, *ctx.question, gaz, ctx)  # "tell Ben the same question": ask him it too
    relayed = re.fullmatch(r"(?:whichever|whatever|what|which(?: one)?)\s+(?:she|he|they|[A-Z][a-z]+)\s+(?:says|said|"
                           r"picks|picked|chooses|chose|decides|decided|goes for|went for|wants|answers|answered)"
                           r"(?: on)?[\s.!?]*|(?:her|his|their|the) (?:answers?|reply|replies|decision|choice)"
                           r"[\s.!?]*", what.strip(), re.IGNORECASE)
    if relayed and ctx.last_asks and ctx.last_asks[-1].person:  # "then tell Lena whichever she says": her answer
        asked = ctx.last_asks[-1]
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", what)))
        message = f"{asked.person} says {{{asked.key}}}"
    elif re.match(r"^to\s+(?!the\b|a\b|an\b|my\b|his\b|her\b|their\b|your\b|our\b|\d)[a-z]+\b", what,
                  re.IGNORECASE):  # "tell them to fill in the form": a request to them
        message = "Please " + to_listener(what[3:], named[0].name if len(named) == 1 else None, request=True)
    else:
        message = statement(what, named[0].name if len(named) == 1 else None,
                            group=len(named) > 1 or bool(group_words and low_who != "him" and low_who != "her"))
    message = message.rstrip(".") if message else message
    topic = _topic_phrase(ctx.indirect) if ctx.indirect and message else None
    if topic and re.search(r"\bspares\b(?!\s+(?:of|for)\b)", message):  # "there are spares": spare fire warden vests
        message = re.sub(r"\bspares\b", f"spare {re.sub(r'^(?:your|their|his|her|my|our) ', '', topic)}", message)
    message = re.sub(r"^So\s+", "", message)
    message = re.sub(r",?\s+(?:too|as well|also|while you're at it|while you are at it|while you're there)$", "",
                     message.rstrip(" .!"), flags=re.IGNORECASE)  # "oh and tell Wei … too": one more errand
    if re.match(r"^(?:oh|and|also|too|then|but|or|um|uh|er)\b", message, re.IGNORECASE) or \
            re.fullmatch(r"(?:" + (_alternation([p.name for p in gaz.people_named(message)]) or "(?!)") +
                         r")(?:\s+(?:too|as well|also))?", message.strip(" .!"), re.IGNORECASE):
        raise _Unread(f"What should I tell {who}? I'm not sure “{message}” is the message.")
    message = _resolve_it(message, ctx)
    mine = bool(re.search(r"(?<![\w'])(?:i|i'm|im|i'll|i've|i'd|me|my|mine|myself)(?![\w'])", message or "",
                          re.IGNORECASE))
    message = _sentence(_referents_named(message, ctx, gaz, they=len(named) == 1 or low_who in ("him", "her"),
                                         us=not mine))
    if mine and message:  # "tell Lena I'm running late": the teacher's own words, said as theirs
        message = f"A message for you: “{message.rstrip('.')}.”"
    if not message:
        raise _Unread()
    people = named or list(ctx.people)
    other = re.match(r"^(she|he)(?:'s| is| has|'ll| will| was)?\b", what.strip(), re.IGNORECASE)
    if other and low_who in ("him", "her") and (other.group(1).lower() == "she") == (low_who == "him"):
        # "tell him she's waiting on the sofa": she is someone else, never "you"
        message = _someone_else(what.strip(), other.group(1), ctx, people)
    ctx.told = message
    if not people:
        if ctx.every:
            return [SayStep(message)]
        raise _Unread(f"Who should I tell? I don't know who “{who}” is.")
    steps: list[Step] = []
    for p in people:
        steps += _go(gaz.room_of(p), ctx)
        steps.append(SayStep(message))
    ctx.people = people
    return steps


_ANNOUNCE = re.compile(
    r"^(?:(?:just|and|then|also)\s+)*(?P<verb>say|announce|shout|call out|read out|let (?:everyone|everybody|people|"
    r"them|whoever's there|whoever is there) know|tell (?:everyone|everybody|people|them|the room|whoever's there|"
    r"whoever is there|whoever's in there|anyone there))"
    r"(?:\s+(?:out loud|aloud|to (?:everyone|everybody|the room|them|whoever's there)))?(?:\s+that\b|\s*:)?\s*"
    r"(?P<what>.*?)(?P<where>(?:\s+(?:in each(?: one)?|in every one|in each of them|in them all|in there|there|"
    r"out loud|aloud|to everyone|to everybody))*)$", re.IGNORECASE)


def _announce(clause: str, gaz: Gazetteer, ctx: _Context) -> list[Step] | None:
    """ "Pop into each meeting room and announce that the fire alarm test is at 11": said aloud in each room
    (or where the robot is), to whoever hears it.  A message to named people is `_tell`'s."""
    m = _ANNOUNCE.match(clause.strip(" .!"))
    if m is None:
        return None
    asked = bool(ctx.asks_all or ctx.last_looks_all)
    if m.group("verb").lower().startswith(("tell", "let")) and (asked or ctx.people or not (ctx.here or ctx.every)):
        return None  # "anyone who says no, tell them …", "tell them …" after asking people: a message to them
    # after a question or a look, what is said is said where the robot is (a branch's step), not in every room again
    rooms = list(ctx.every) if ctx.every and ctx.every_kind in _ROOM_KINDS and not asked else []
    what = m.group("what").strip(" ,:")
    if re.fullmatch(r"(?:it|that|this|so|the same|it again)", what.lower()) or not what:
        if ctx.told is not None:  # "… - just say it out loud in each one": the announcement already made
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", clause)))
            return []
        raise _Unread("What should I say?")
    message = _sentence(_resolve_it(statement(what, None, group=True).rstrip("."), ctx))
    if not message:
        raise _Unread("What should I say?")
    ctx.told = message
    ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", m.group("verb") + " " + m.group("where"))))
    if rooms:
        steps: list[Step] = []
        for room in rooms:
            steps += [*_go(room, ctx), SayStep(message)]
        return steps
    if ctx.here is None:
        raise _Unread(f"Where should I say “{message}”?")
    return [SayStep(message)]


# -- looking --------------------------------------------------------------------------------------------
_LOOK_VERB = r"(?:check|look|have a look|see|search|go and check|go and look|go and see|find out|look round|" \
             r"look around|go round|go around|go down|visit|go to|pop into|pop in to|look in|check in|peek in|nip into)"


_PRESENT = re.compile(r"(?:^|\b(?:is|if|whether)\s+)(?P<who>[A-Z][a-z]+|he|she)(?:'s|\s+is)?\s+"
                      r"(?:in|at (?:his|her|their) "
                      r"desk|around|about|there|in (?:his|her|their) office|back|at work)"
                      r"(?:\s+(?:today|now|yet|at the moment|right now|this morning|this afternoon))?\s*[?.!]*$",
                      re.IGNORECASE)


def _look(clause: str, gaz: Gazetteer, ctx: _Context) -> list[Step] | None:
    """ "check the kitchen for a first-aid kit", "is anyone in office 13", "check every meeting room for a plant"."""
    clause = re.sub(r",?\s+(?:too|as well|also|while you're at it|while you are at it)(?=[\s.!?]*$)", "", clause,
                    flags=re.IGNORECASE)  # "check office 14 for a first-aid kit too": one more look, the same
    low = clause.lower()
    until = re.search(r"\s*,?\s*\buntil you (?:find|spot|see|come across|track down)\s+(?:the |an? |some )?"
                      r"(?P<thing>[a-z][a-z -]*?)\s*$", low)
    if until:  # "look in each store cupboard until you find the step ladder": one room after another
        kind = gaz.kind(until.group("thing")) or ("person" if gaz.person(until.group("thing")) else None)
        if kind is None:
            raise _Unread(f"I don't know what “{until.group('thing')}” looks like: it isn't anything I know in this "
                          "building.")
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", until.group(0))))
        ctx.thing_said[kind] = until.group("thing")
        rooms_clause = clause[:until.start()]
        every = next((gaz.kind(m.group(2)) for m in _EVERY.finditer(rooms_clause) if gaz.kind(m.group(2))), None)
        if every is None:  # "check the store cupboards until …": all of them
            every = next((kind_ for plural, kind_ in words()["plural_kinds"].items()
                          if re.search(rf"\b(?:the|all)\s+{re.escape(plural)}\b", rooms_clause, re.IGNORECASE) and
                          kind_ in _ROOM_KINDS), None)
        if every is not None:
            order, left = gaz.visiting_order(every)
            in_turn = _subset(order, rooms_clause, gaz, ctx)
            ctx.left_out.update(left)
        else:
            in_turn = [r for r in _rooms_listed(rooms_clause, gaz) if hasattr(gaz.find(r), "min")]
        if not in_turn:
            raise _Unread(f"Where should I look for the {until.group('thing')}? Which rooms, in what order?")
        return _search(in_turn, kind, gaz, ctx)
    sought = re.fullmatch(r"(?:look|search|hunt|go looking) (?:for|around for) (?P<who>[a-z]+)", low)
    if sought and gaz.person(sought.group("who")) is not None:
        ctx.sought = gaz.person(sought.group("who")).name  # "Look for Ben. He's usually in office 11 but …"
        ctx.people = [gaz.person(sought.group("who"))]
        return []
    thing: str | None = None
    rooms: list[str] = []
    every_kind = None
    for m in _EVERY.finditer(clause):
        k = gaz.kind(m.group(2))
        if k is not None:
            every_kind = (k, m)
            break
    someone = bool(_SOMEONE.search(low))
    said = re.search(r"\b(anyone|anybody|someone|somebody)\b", low)
    if said:
        ctx.someone_word = said.group(1)
    present = _PRESENT.search(clause)
    person = gaz.person(present.group("who")) if present else None
    if present and person is None and present.group("who").lower() in ("he", "she") and len(ctx.people) == 1:
        person = ctx.people[0]  # "Omar's meant to be back today: can you see if he's at his desk?"
    several = gaz.people_named(clause)
    together = re.search(r"\b(?:are|'re)\s+(?:both\s+|all\s+)?(?:in|there|around|about|at their desks|in today)\b", low)
    if len(several) > 1 and together and not _EVERY.search(clause) and not re.search(r"\b(?:ask|tell)\b", low):
        # "see if Maya and Jun are in the design lab": a look where each of them is (once for a shared room)
        stated = [r for r in _rooms_listed(clause[together.start():], gaz) if hasattr(gaz.find(r), "min")]
        rooms = stated or list(dict.fromkeys(gaz.room_of(p) for p in several))
        ctx.someone_word = "someone"
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", clause)))
        return _look_in(rooms, "person", gaz, ctx)
    if person is not None and not _EVERY.search(clause):  # "is Daniel at his desk", "check whether Grace is in"
        room = gaz.room_of(person)
        ctx.someone_word = "someone"
        if room.startswith("office"):
            ctx.called[room] = f"{person.name}'s office"
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", present.group(0))))  # type: ignore[union-attr]
        return _look_in([room], "person", gaz, ctx)
    free = bool(re.search(r"\b(?:is|'s)\s+free\b|\bfree\?|\bempty\b|\bin use\b|\boccupied\b|"
                          r"^(?:is|are)\s+(?:the\s+)?[\w' ]+?\s+(?:free|available)$", low)) and \
        not gaz.people_named(clause)
    someone = someone or free
    m_for = re.search(r"\bfor (?:(?:an?|the|any|some)\s+)?([a-z][a-z -]*?)(?=$|[,.?!]|\s+(?:and|then|in|on|please)\b)",
                      low)
    m_there = re.search(r"\b(?:is there|there's|there is|if there's|whether there's|whether there is|if there is|"
                        r"check there's|check there is|check that there's|are there)\s+(?:(?:an?|any|some|the)\s+)?"
                        r"([a-z][a-z -]*?)(?=$|[,.?!]|\s+(?:in|on|at|and|then|there|still|left)\b)", low)
    m_is = re.search(r"\b(?:if|whether|that)?\s*the ([a-z][a-z -]*?) (?:is|are) (?:still )?(?:there|in|at)\b", low) or \
        re.search(r"(?:^|:\s*)(?:and )?(?:is|are) (?:the|a|an|any) ([a-z][a-z -]*?) (?:still )?(?:in|at|there)\b", low)
    if every_kind is not None and every_kind[0] not in ("office", "meeting room", "lab", "store cupboard",
                                                       "corridor", "kitchen") and not m_for and not someone:
        return None  # "every plant": things, not rooms (a photo of each, below)
    # "see if the kitchen's got a first-aid kit", "check the lobby has a plant"
    m_has = re.search(r"\b(?:check|see|whether|if|that)\s+(?:the\s+)?[a-z][a-z0-9 -]*?\s*(?:'s got|has got|has)\s+"
                      r"(?:(?:an?|any|some|the|its|their)\s+)?([a-z][a-z -]*?)"
                      r"(?=$|[,.?!]|\s+(?:in|and|then|still|left)\b)", low)
    if m_there and m_there.group(1).lower() in ("yet", "now", "today", "still", "already", "again", "at the moment"):
        ctx.consumed.update(*(_forms(w) for w in m_there.group(1).split()))
        m_there = None  # "see if the new guy is there yet": "yet" is no thing
    if m_for and not re.search(r"\b(ask|tell)\b", low[:m_for.start()]):
        thing = m_for.group(1)
    elif m_there:
        thing = m_there.group(1)
    elif m_is:
        thing = m_is.group(1)
    elif m_has and gaz.kind(m_has.group(1)) is not None:
        thing = m_has.group(1)
    m_it = re.search(r"(?:^|:\s*)(?:and )?(?:is|are) (?:it|they) (?:still )?(?:in|at|there)\b|"
                     r"\b(?:it's|it is|they're|they are) (?:still )?(?:in|at|there)\b", low)
    if (m_it or thing in ("it", "them", "they", "one", "ones")) and ctx.mentioned_thing:
        thing = ctx.mentioned_thing  # "Someone's borrowed the spare chairs … check each room for them"
    if thing is not None and re.search(r"\b(?:guy|girl|person|man|woman|lady|bloke|chap|starter|intern|visitor|"
                                       r"contractor|courier|candidate|interviewee|cleaner|engineer|hire|temp)s?\b",
                                       thing):
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", thing)))
        thing, someone = "person", True  # "see if the new guy is there yet": someone we have no name for
    if someone and (thing is None or _SOMEONE.search(thing or "")):
        thing = "person"
    if thing is None and _BARE_LOOK.match(clause.strip()):
        ahead = ctx.text[ctx.text.lower().find(low[-20:]) + 20:] if low[-20:] in ctx.text.lower() else ""
        later = re.match(r"^[\s,]*(?:and |then )?(?:tell me|let me know|see|check|report)\s+(?:if|whether)\s+"
                         r"there(?:'s| is| are)\s+(?:an?|any|the|some)?\s*(?P<thing>[a-z][a-z -]*?)"
                         r"(?=\s+(?:in there|there|in it|inside)\b|[?.!,]|$)", ahead, re.IGNORECASE)
        if later and gaz.kind(later.group("thing")) is not None:
            thing = later.group("thing")  # "look in store cupboard 1 and tell me whether there's a ladder in there"
    if thing is None:
        thing = _look_implied(clause, gaz, ctx)
        bare = _BARE_LOOK.match(clause.strip())
        if thing is not None and bare is not None and re.search(r"\bfirst\b", low):
            first = _rooms_listed(bare.group("rooms"), gaz)
            if len(first) == 1:  # "check the robotics lab first, then the design lab": until one has it
                ctx.consumed.update(_forms("first"))
                return _search(first, thing, gaz, ctx)
    if thing is None:
        return None
    if thing != "person":
        kind = gaz.kind(thing)
        if kind is not None and re.search(rf"\bthe {re.escape(thing)}\b", low):
            ctx.thing_said.setdefault(kind, thing)  # "check the kitchen for the step ladder": that one, by name
        if kind is None:
            if not re.search(r"\b(check|look|see|search|is there|there's|find)\b", low):
                return None
            raise _Unread(f"I don't know what “{thing}” looks like: it isn't anything I know in this building.")
        thing = kind
    if not re.search(r"\b(check|look|see|search|is|are|find|anyone|anybody|someone|who|any|visit|go|there)\b", low):
        return None
    if every_kind is not None and every_kind[0] != thing:
        order, left = gaz.visiting_order(every_kind[0])
        rooms = _subset(order, clause, gaz, ctx)
        ctx.left_out.update(left)
        area = re.search(r"\b(?:east|west|north|south)(?:ern)? (?:corridor|hallway|hall)\b", low)
        rest = clause[every_kind[1].end():]
        if area:  # "the offices along the north corridor": the corridor says which offices; it isn't one of them
            rest = re.sub(re.escape(area.group(0)), " ", rest, flags=re.IGNORECASE)
        rest = re.sub(r"\b(?:east|west|north|south) of (?:the )?[a-z0-9]+(?: \d+)?", " ", rest,
                      flags=re.IGNORECASE)  # "every office west of the lobby": the lobby says which; not one of them
        rooms += [r for r in gaz.places_in(rest) if r not in rooms
                  and getattr(gaz.find(r), "category", None) != thing]
    elif len(ctx.recent_visits) > 1 and re.search(r"\b(?:in )?each(?: one| of them)?\b", low):
        rooms = _take_visits(ctx)
    else:
        rooms = [r for r in _rooms_listed(clause, gaz) if gaz.find(r) is not None and
                 getattr(gaz.find(r), "category", None) not in (thing,)]
        if any(hasattr(gaz.find(r), "min") for r in rooms):  # "on the sofa in the lobby": the lobby, looked in once
            rooms = [r for r in rooms if hasattr(gaz.find(r), "min")]
        if not rooms:  # "a first-aid kit in the kitchen" names the kit there: the room it is in
            rooms = [room for r in _rooms_listed(clause, gaz) if getattr(gaz.find(r), "category", None) == thing
                     for room in gaz.places_in(clause[clause.lower().rfind(" in ") + 4:]) if
                     hasattr(gaz.find(room), "min") and room != r][:1]
        if not rooms and len(ctx.recent_visits) > 1 and re.search(r"\b(each|every|them|there|in it)\b", low):
            rooms = _take_visits(ctx)
        if not rooms and m_it and ctx.background and thing == ctx.mentioned_thing:
            rooms = [r for r in gaz.places_in(ctx.background[-1]) if hasattr(gaz.find(r), "min")][:1]
            # "There's a step ladder in store cupboard 2. Check it's still there.": the room it was said to be in
        if not rooms:
            if ctx.every:
                rooms = list(ctx.every)
            elif ctx.here and ctx.here != "home" and hasattr(gaz.find(ctx.here), "min"):
                rooms = [ctx.here]
            elif thing == "person" and ctx.people and re.search(r"\b(in|at (?:his|her) desk|around)\b", low):
                rooms = [gaz.room_of(ctx.people[0])]
            elif thing == "person" and gaz.people_named(clause):
                rooms = [gaz.room_of(gaz.people_named(clause)[0])]
            else:
                if thing == "person":
                    raise _Unread("Where should I look for someone? Which room?")
                kind_said = next((k for k in _ROOM_KINDS if re.search(rf"\bthe {k}\b", low)), None)
                if kind_said is not None and len(gaz.world.of_kind(kind_said)) > 1:
                    names = ", ".join(lm.name for lm in gaz.world.of_kind(kind_said))
                    raise _Unread(f"Which {kind_said}? There are {len(gaz.world.of_kind(kind_said))}: {names}. "
                                  "Or all of them?")
                raise _Unread(f"Where should I look for the {thing}? Which room?")
    for alias, canon in gaz.places.items():  # "is the boardroom free?": said back as "the boardroom"
        alias = re.sub(r"^the ", "", alias)
        if canon in rooms and alias != canon.lower() and re.search(rf"\b{re.escape(alias)}\b", low):
            ctx.called[canon] = alias
    for room in rooms:
        why = gaz.unreachable(room)
        if why:
            raise _Refused(f"I can't get into {room}: {_reason(why, room)}. I can do the rest if you take it out.")
    looked = _look_in(rooms, thing, gaz, ctx)
    if free:
        ctx.free_keys.update(look.key for _, look in ctx.last_looks)
    return looked


_FOUND_LEAD = re.compile(r"^(?:when|once|if|as soon as|after)\s+you(?:'ve| have)?\s+(?:find|found|spot|spotted|"
                         r"locate|located|track down|tracked down|get hold of|got hold of)\b", re.IGNORECASE)
_FOUND = re.compile(r"^(?:when|once|if|as soon as|after)\s+you(?:'ve| have)?\s+(?:find|found|spot|spotted|locate|"
                    r"located|track down|tracked down|get hold of|got hold of)\s+(?:it|one|him|her|them|the [\w -]+?|"
                    r"an? [\w -]+?)(?=[\s,]|$)[\s,]*(?:then\s+)?(?P<rest>.*)$", re.IGNORECASE)


def _search(rooms: list[str], kind: str, gaz: Gazetteer, ctx: _Context) -> list[Step]:
    """Looking in `rooms` one after another, each only if the one before did not have it: the steps for the
    first room, with the rest under "if it isn't there"."""
    steps = _look_in(rooms[:1], kind, gaz, ctx)
    ctx.search = list(ctx.last_looks)
    tail = steps
    for room in rooms[1:]:
        more = _look_in([room], kind, gaz, ctx)
        ctx.search += ctx.last_looks
        branch = Branch(ctx.search[-2][1].key, "no", more)
        tail.append(branch)
        tail = more
    ctx.last_looks = list(ctx.search)
    return steps


def _when_found(rest: str, gaz: Gazetteer, ctx: _Context, reading: ErrandReading) -> list[Step]:
    """ "when you find it, take a picture of it" / "once you've found it, come back and tell me where it is":
    what to do in whichever room has it; when it is in none, said when back (if anything is told)."""
    made: list[Step] = []
    if not ctx.search and (ctx.search_plan or ctx.sought):
        rooms = ctx.search_plan or [gaz.room_of(gaz.person(ctx.sought or ""))]
        kind = "person" if ctx.sought else (ctx.mentioned_thing or "")
        if not kind and ctx.unknown_thing:
            raise _Unread(f"I don't know what “{ctx.unknown_thing}” looks like: it isn't anything I know in this "
                          "building.")
        if not kind:
            raise _Unread("What should I look for? I don't know what “it” is.")
        made = _search(rooms, kind, gaz, ctx)
        reading.steps.extend(made)
    chain = ctx.search or [(r, lk) for r, lk in ctx.last_looks if _holding(reading.steps, lk) is not None]
    if not chain:
        raise _Unread("When I find what? I haven't looked for anything before it.")
    if not rest:
        raise _Unread("What should I do when I find it?")
    kind = chain[0][1].kind
    thing = f"the {ctx.sought or ctx.thing_said.get(kind, kind)}" if kind != "person" or ctx.sought else "someone"
    where = re.search(r"\b(?:where (?:it|he|she|they) (?:is|are|was)|which (?:one|room|cupboard|office)(?: (?:it|he|"
                      r"she)(?:'s| is| was))?(?: in)?|where you found (?:it|him|her))\b", rest, re.IGNORECASE)
    reports = bool(where) or bool(_REPORT.search(rest))
    keys, groups = set(ctx.keys), {g: list(k) for g, k in ctx.groups.items()}
    for i, (room, look) in enumerate(chain):
        if i:  # only one room's steps run: the same question keeps one key in each
            ctx.keys, ctx.groups = set(keys), {g: list(k) for g, k in groups.items()}
        ctx.found = ctx.sought
        place = _holding(reading.steps, look)
        assert place is not None
        steps, at = place
        here = ctx.here
        ctx.here, ctx.branch_look = room, (room, look.kind, True)
        try:
            if where:
                body: list[Step] = [Visit("home"), SayStep(f"{_sentence(thing)} is in {ctx.the(room)}")]
                ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", rest)))
            else:
                body = _read_branch_body(rest, gaz, ctx, reading)
        finally:
            ctx.branch_look, ctx.found = None, None
            ctx.here = here
        after = steps[at + 1] if at + 1 < len(steps) else None
        if isinstance(after, Branch) and after.key == look.key and after.value == "no" and not after.orelse:
            after.orelse = body
        else:
            missed: list[Step] = []
            if reports and i == len(chain) - 1:
                nowhere = _or_list(tuple(ctx.the(r) for r, _ in chain)) if len(chain) > 1 else ctx.the(room)
                said = f"I could not find {thing} in {nowhere}"
                for left, why in ctx.left_out.items():
                    said += f". I left out {left}: {_reason(why, left)}"
                ctx.left_out.clear()
                missed = [Visit("home"), SayStep(said)]
            if missed and isinstance(body[0], Visit) and body[0].place == "home":  # home either way: go first
                steps[at + 1:at + 1] = [body[0], Branch(look.key, "yes", body[1:], missed[1:])]
            else:
                steps.insert(at + 1, Branch(look.key, "yes", body, missed))
    ctx.here = "home" if reports else None
    ctx.search = []
    return []


def _look_in(rooms: list[str], thing: str, gaz: Gazetteer, ctx: _Context, keep_every: bool = False) -> list[Step]:
    steps: list[Step] = []
    looks: list[tuple[str, LookStep]] = list(ctx.last_looks) if keep_every else []
    group = "person" if thing == "person" else thing.split()[-1].split("-")[-1]
    for room in rooms:
        steps += _go(room, ctx)
        key = _key(group, room, ctx)
        look = LookStep(thing, key, group)
        ctx.groups.setdefault(group, []).append(key)
        steps.append(look)
        looks.append((room, look))
        ctx.last_looks_all.append((room, look))
    ctx.last_looks = looks
    ctx.latest = looks[-1][1].key if looks else ""
    if len(looks) > 1:
        ctx.every = [room for room, _ in looks]
    return steps


_BARE_LOOK = re.compile(r"^(?:go and |just |then )?(?:have a (?:quick )?(?:look|peek)|take a (?:quick )?look|look|"
                        r"check|peek|pop your head|stick your head)(?: in(?:to)?| inside| round| around)?"
                        r"\s+(?P<rooms>.+?)(?:\s+first)?$", re.IGNORECASE)
_EMPTY_WORDS = re.compile(r"\b(?:empty|free|occupied|in use|anyone|anybody|someone|somebody|nobody|no one|who's in|"
                          r"who is in|who's there|people|busy)\b", re.IGNORECASE)


def _look_implied(clause: str, gaz: Gazetteer, ctx: _Context) -> str | None:
    """What a look with no thing named is for: "have a look in meeting rooms 3 and 4 and tell me which one's
    empty" (a person), "I need a printer … check the robotics lab first, then the design lab" (a printer).
    Only for a look at rooms alone; a look at rooms the errand never says the purpose of is asked about."""
    m = _BARE_LOOK.match(clause.strip())
    if m is None:
        return None
    rooms = _rooms_listed(m.group("rooms"), gaz)
    if not rooms or not all(hasattr(gaz.find(r), "min") for r in rooms):
        return None
    named = re.sub(r"\b(?:and|then|,|first|the|too|as well)\b", " ", m.group("rooms").lower())
    for room in rooms:
        named = re.sub(r"\b" + re.escape(room.lower()) + r"\b", " ", named)
    if re.search(r"[a-z]{3,}", re.sub(r"\b(?:meeting rooms?|offices?|store cupboards?|\d+)\b", " ", named)):
        return None  # words besides the rooms: not a bare look
    at = ctx.text.find(clause)
    after = ctx.text[at + len(clause):] if at >= 0 else ""
    if _EMPTY_WORDS.search(after):
        return "person"
    if ctx.mentioned_thing is not None:
        return ctx.mentioned_thing
    later = next((gaz.kind(t) for t in re.findall(r"\b(?:an?|any|the) ([a-z][a-z -]*?)(?=$|[,.?!]|\s)", after.lower())
                  if gaz.kind(t) is not None and gaz.kind(t) not in _ROOM_KINDS), None)
    if later is not None:
        return later
    raise _Unread(f"What should I look for in {' and '.join(ctx.the(r) for r in rooms)}?")


def _rooms_listed(clause: str, gaz: Gazetteer) -> list[str]:
    """ "meeting room 1, then 2, then 3", "offices 10, 11 and 12", "office 14, and office 13 too"."""
    out = gaz.places_in(clause)
    m = re.search(r"\b(meeting rooms?|offices?|store cupboards?)\s+(\d+)"
                  r"((?:\s*(?:,|and|then|,\s*then)\s*(?:\2\s*)?\d+)+)", clause, re.IGNORECASE)
    if m:
        kind = m.group(1).lower().rstrip("s")
        nums = [m.group(2), *re.findall(r"\d+", m.group(3))]
        listed = [f"{kind} {n}" for n in nums]
        if all(gaz.find(x) is not None for x in listed):
            rest = [x for x in out if x not in listed]
            return listed + rest
    return out


def _subset(order: list[str], clause: str, gaz: Gazetteer, ctx: _Context | None = None) -> list[str]:
    low = clause.lower()
    beyond = re.search(r"\b(east|west|north|south) of (?:the )?(?P<place>[a-z0-9 ]+?)"
                       r"(?=$|[,.?!]|\s+(?:and|then|for|to)\b)", low)
    mark = gaz.find(gaz.place(beyond.group("place")) or "") if beyond else None
    if beyond and mark is not None and hasattr(mark, "min"):  # "every office east of the lobby"
        axis, sign = {"east": (0, 1), "west": (0, -1), "north": (1, 1), "south": (1, -1)}[beyond.group(1)]
        edge = (mark.max if sign > 0 else mark.min)[axis]
        order = [r for r in order if hasattr(gaz.find(r), "min") and
                 ((gaz.find(r).min[axis] + gaz.find(r).max[axis]) / 2 - edge) * sign > 0]
        if ctx is not None:
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", beyond.group(0))))
        if not order:
            raise _Unread(f"Which rooms are those? None of them is {beyond.group(1)} of {beyond.group('place')}.")
        return order
    corridor = re.search(r"\b(east|west|north|south)(?:ern)? (?:corridor|hallway|hall)\b", low)
    side = re.search(r"\b(east|west|north|south)(?:ern)?(?:\s+(?:side|row|wing|end|half|part))?\b", low)
    if corridor or side:  # "the offices off the east corridor", "just the ones on the south row"
        where = (corridor or side).group(1)  # type: ignore[union-attr]
        order = [r for r in order if _is_at(r, where, bool(corridor), gaz)]
        if ctx is not None:
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", (corridor or side).group(0))))  # type: ignore[union-attr]
        if not order:
            raise _Unread(f"Which rooms are those? None of them is on the {where} "
                          f"{'corridor' if corridor else 'side'}; name them, or say every one.")
    skip = re.search(r"\b(?:but |except |apart from |not )?skip(?:ping)?\s+(.+)$|\bexcept\s+(.+)$", low)
    if skip:
        nums = re.findall(r"\d+", skip.group(1) or skip.group(2) or "")
        if ctx is not None and nums:  # "but skip 13 and 14, nobody works there": the reason is the teacher's
            ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", skip.group(0))))
        return [o for o in order if o.split()[-1] not in nums]
    return order


def _is_at(room: str, where: str, corridor: bool, gaz: Gazetteer) -> bool:
    """Whether `room` is off the `where` corridor (its door is in one of that corridor's walls), or on the
    `where` side of the floor (its middle past the floor's middle that way): the world's own geometry."""
    world = gaz.world
    if corridor:
        doors = [d for d in getattr(world, "doorways", ()) if d.name.lower() == f"{room.lower()} door"]
        return any(d.wall.lower().startswith(f"{where}_corridor") for d in doors)
    found = gaz.find(room)
    if found is None or not hasattr(found, "min"):
        return False
    axis, sign = {"east": (0, 1), "west": (0, -1), "north": (1, 1), "south": (1, -1)}[where]
    middle = (found.min[axis] + found.max[axis]) / 2
    floor = (world.floor.min[axis] + world.floor.max[axis]) / 2
    return bool((middle - floor) * sign > 0)


# -- photos and visits -------------------------------------------------------------------------------------
def _photo(clause: str, gaz: Gazetteer, ctx: _Context) -> list[Step] | None:
    low = clause.lower()
    if not re.search(r"\b(photo|photograph|snap|picture)\b", low):
        return None
    m = re.search(r"\b(?:of|photograph|snap)\s+(?!of\b)(?:the|a|an|each|every|all the|each of the)?\s*(.+)$", low)
    target_words = m.group(1) if m else ""
    target_words = re.sub(r"\s+(?:so|for me|please|(?<!next )to|and|then)\b.*$", "", target_words)
    if target_words and not re.match(r"^(?:it|them|each|every|one)\b", target_words):
        ctx.photo_said = f"the {target_words}"  # "… ask Daniel if he wants what's on it kept": it is this
    kind_words = re.sub(r"\s+in\s+(?:each|every|all(?: the)?|both(?: the)?)\s+[a-z ]+$", "", target_words)
    if re.search(r"\s+in (?:each|every)(?: one)?$|\s+in them$|\s+in each of them$", target_words):
        target_words = re.sub(r"\s+in (?:each|every)(?: one)?$|\s+in them$|\s+in each of them$", "", target_words)
        low = low + " each"
    bare = not target_words or re.fullmatch(r"(?:it|them|one|(?:quick )?(?:photo|pic|picture|photograph|shot|snap))"
                                            r"(?: (?:for me|too|as well|while you're at it|while you are at it))?",
                                            target_words)
    if bare and ctx.last_looks and ctx.last_looks[-1][1].kind != "person" and not ctx.every and \
            ctx.branch_look is None and not ctx.search and \
            not re.search(r"\b(?:each|every|all)\b", low):
        room, look = ctx.last_looks[-1]  # "Is the plant still in the boardroom? Snap a pic": of the plant there
        return [PhotoStep(_thing_in(look.kind, room, gaz))]
    every_kind = None
    for mm in _EVERY.finditer(clause):
        k = gaz.kind(mm.group(2))
        if k is not None:
            every_kind = k
    steps: list[Step] = []
    kind = gaz.kind(re.sub(r"^(?:each|every|the)\s+", "", kind_words)) if target_words else None
    # ("the whiteboard in every meeting room": a whiteboard, in each of them)
    if len(ctx.recent_visits) > 1 and re.search(r"\beach\b|\bevery\b|\bin them\b", low) and kind is not None:
        rooms = _take_visits(ctx)
        for room in rooms:
            inside = _thing_in(kind, room, gaz)
            if inside is None:
                raise _Unread(f"There is no {kind} in {room} that I know of.")
            steps += [*_go(room, ctx), PhotoStep(inside)]
        return steps
    rooms_ranged = bool(ctx.every) and ctx.every_kind in _ROOM_KINDS
    if every_kind is not None and every_kind not in _ROOM_KINDS and not rooms_ranged:
        order, left = gaz.visiting_order(every_kind)  # "a photo of every whiteboard": each one, nearest first
        ctx.left_out.update(left)
        for thing in order:
            steps += _go(thing, ctx)
            steps += [PhotoStep(thing)]
            ctx.here = thing
        return steps
    if ctx.every and ctx.every_kind is not None and every_kind is None and (
            ctx.every_kind == kind or (kind is None and re.search(r"\b(each|every|it|them|one)\b", low))) and \
            ctx.every_kind not in _ROOM_KINDS:
        for thing in ctx.every:  # "every plant in the building: take a picture of each one"
            steps += [*_go(thing, ctx), PhotoStep(thing)]
        return steps
    rooms = list(ctx.every) if ctx.every else []
    if rooms and not target_words and ctx.every_kind in _ROOM_KINDS:  # "each lab, take a photo"
        for room in rooms:
            steps += [*_go(room, ctx), PhotoStep(None)]
        return steps
    if every_kind is not None:
        order, left = gaz.visiting_order(every_kind)
        rooms = _subset(order, clause, gaz, ctx)
        ctx.left_out.update(left)
    if rooms and kind is not None:
        for room in rooms:
            inside = _thing_in(kind, room, gaz)
            if inside is None:
                raise _Unread(f"There is no {kind} in {room} that I know of.")
            steps += [*_go(room, ctx), PhotoStep(inside)]
        return steps
    place = gaz.place(target_words) if target_words else None
    near = _LOCATED.search(target_words) if target_words else None
    if place is not None and near is not None and near.group("how") != "in" and \
            gaz.place(target_words[:near.start()]) == place:
        by = gaz.place(near.group("where"))  # "the doormat by the front door": the doormat, if it is by it
        if by is None or by == place:
            raise _Unread(f"What is “{near.group(0).strip()}”? I know the {place}, but not that place.")
        if not _near(place, by, gaz):
            raise _Unread(f"The {place} I know{_where_it_is(place, gaz)} is not {near.group('how')} the {by}. "
                          "Which do you mean?")
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", near.group(0))))
    if place is None and kind is not None:
        here = ctx.here
        seen: str | None = _thing_in(kind, here, gaz) if here else None
        if seen is None:
            candidates = [str(lm.name) for lm in gaz.world.of_kind(kind)]
            if len(candidates) != 1:
                raise _Unread(f"Which {kind}? There are {len(candidates)} in the building.")
            seen = candidates[0]
        place = seen
    if place is None:
        if (ctx.last_looks and not target_words) or re.fullmatch(r"(?:take )?(?:a )?(?:photo|picture|snap)(?: of it)?",
                                                               low):
            return [PhotoStep(None)]
        raise _Unread(f"What should I take a photo of? I don't know “{target_words}”." if target_words else
                      "What should I take a photo of?")
    if ctx.here == place or _inside(place, ctx.here, gaz):
        return [PhotoStep(place)]
    in_room = re.search(r"\bin (?:the )?(.+)$", target_words)
    room_name = gaz.place(in_room.group(1)) if in_room else None
    if room_name is not None and _inside(place, room_name, gaz):  # "the plant in office 6": the room, then the plant
        return [*_go(room_name, ctx), PhotoStep(place)]
    if room_name is not None and room_name != place and gaz.place(target_words[:in_room.start()]) == place:  # type: ignore[union-attr]
        raise _Unread(f"The {place} I know{_where_it_is(place, gaz)} is not in the {room_name}. Which do you mean?")
    return [*_go(place, ctx), PhotoStep(place)]


_LOCATED = re.compile(r"\s*\b(?P<how>in|at|by|near|next to|beside|on)\s+(?:the\s+)?(?P<where>[a-z0-9][a-z0-9' -]*)$")


def _where_it_is(thing: str, gaz: Gazetteer) -> str:
    """", in the lobby,": the room a thing stands in, for a question that says where it really is."""
    found = gaz.find(thing)
    room = gaz.world.room_of(found.pose.x, found.pose.y) if found is not None and hasattr(found, "pose") else None
    return f", in the {room.name}," if room is not None else ""


def _near(thing: str, other: str, gaz: Gazetteer, within: float = 3.0) -> bool:
    """Whether `thing` stands within `within` metres of `other` (a room holds what is in it)."""
    if _inside(thing, other, gaz):
        return True
    a, b = gaz.find(thing), gaz.find(other)
    if a is None or b is None or not hasattr(a, "pose"):
        return False
    bx, by = (b.pose.x, b.pose.y) if hasattr(b, "pose") else b.centre
    return bool(((a.pose.x - bx) ** 2 + (a.pose.y - by) ** 2) ** 0.5 <= within)


_ROOM_KINDS = ("office", "meeting room", "lab", "store cupboard", "corridor", "kitchen", "lobby", "print room",
               "server room")


def _thing_in(kind: str, room: str | None, gaz: Gazetteer) -> str | None:
    if room is None:
        return None
    area = gaz.find(room)
    if area is None or not hasattr(area, "min"):
        return None
    for lm in gaz.world.of_kind(kind):
        x, y = (lm.pose.x, lm.pose.y) if hasattr(lm, "pose") else lm.centre
        if area.min[0] <= x <= area.max[0] and area.min[1] <= y <= area.max[1]:
            return str(lm.name)
    return None


def _inside(thing: str, room: str | None, gaz: Gazetteer) -> bool:
    if room is None:
        return False
    found = gaz.find(thing)
    if found is None or not hasattr(found, "pose"):
        return False
    area = gaz.find(room)
    if area is None or not hasattr(area, "min") or found is area:
        return False
    return bool(area.min[0] <= found.pose.x <= area.max[0] and area.min[1] <= found.pose.y <= area.max[1])


_ESCORT = re.compile(r"^(?:take|bring|show|walk|lead|escort|accompany|guide)\s+(?P<who>the (?:visitors?|guests?|"
                     r"new starters?|candidates?|interviewees?|contractors?|delivery (?:guy|person|driver))|"
                     r"them|him|her|[a-z]+)\s+(?:over |down |up |round |along |across )?to\s+(?P<place>.+?)[.!?]*$")


def _escort(clause: str, gaz: Gazetteer, ctx: _Context) -> list[Step] | None:
    """ "take the visitor to meeting room 1": going there with them, not carrying (they walk behind)."""
    m = _ESCORT.match(clause.lower().strip())
    if m is None:
        return None
    who = m.group("who")
    if not (who.startswith("the ") or who in ("them", "him", "her") or gaz.person(who) is not None):
        return None
    places = _rooms_listed(m.group("place"), gaz)
    if len(places) != 1:
        return None
    ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", m.group(0))))
    return [SayStep("Please follow me"), *_go(places[0], ctx)]


def _visit(clause: str, gaz: Gazetteer, ctx: _Context) -> list[Step] | None:
    low = clause.lower()
    escorted = _escort(clause, gaz, ctx)
    if escorted is not None:
        return escorted
    verbs = [v for v in words()["visit_verbs"] if v not in ("find", "look for", "go find")]
    verbs += ["go round", "go around", "look round", "look around", "look in", "go", "first", "then", "first the",
              "start with", "start at", "then the", "after that the"]
    people = gaz.people_named(clause)
    if len(people) == 1:  # "find Sofia", "knock on Ben's door", "track down Wei": to where they are
        verbs += ["find", "go find", "go and find", "track down", "knock on", "knock at"]
    m = re.match(r"^(?:" + _alternation(verbs) + r"|on your way back,? (?:go to|stop at)?)\s*(.*)$", low)
    target = m.group(1) if m else low
    at = re.fullmatch(r"(?:to\s+)?(?:see\s+)?" + re.escape(people[0].name.lower()) +
                      r"(?:'s (?:office|room|desk|door))?(?:\s+(?:in|at)\s+(?P<where>.+))?", target.strip()) \
        if len(people) == 1 else None
    where = gaz.place(at.group("where")) if at and at.group("where") else None
    if at and (not at.group("where") or (where is not None and hasattr(gaz.find(where), "min"))):
        ctx.people = people  # "pop over to Priya in office 1": there (where the teacher says she is)
        ctx.consumed.update(*(_forms(w) for w in re.findall(r"[a-z']+", target)))  # "knock on Ben's door"
        if where is not None and where != gaz.room_of(people[0]):
            ctx.found = people[0].name  # "Priya in the kitchen": asked there, not in her office
        return _go(where or gaz.room_of(people[0]), ctx)
    if people and re.fullmatch(re.escape(people[0].name.lower()), low):  # "Ben." opening an errand
        ctx.people = people
        return []
    places = _rooms_listed(target, gaz) if m or target else []
    if not places:
        return None
    rest = target.lower()
    for alias in sorted((a for a, n in gaz.places.items() if n in places), key=len, reverse=True):
        rest = re.sub(rf"\b{re.escape(alias)}\b", " ", rest)
    rest = re.sub(r"\b(?:meeting rooms|offices|store cupboards)\b", " ", rest)  # "meeting rooms 3 and 4"
    if re.sub(r"\b(the|to|and|please|first|then|now|after that|next|finally|\d+)\b", "", rest).strip(" ,.:!"):
        return None  # more words than a visit: not read here
    if not m and not re.fullmatch(r"(?:the\s+)?[a-z0-9 ,'-]+", target):
        return None
    steps: list[Step] = []
    for place in places:
        steps += _go(place, ctx)
    there = [p for p in gaz.people if gaz.room_of(p) == places[-1]]
    if len(there) == 1:  # "go to Sofia's office. Ask her …"
        ctx.people = there
    return steps


# -- reporting ------------------------------------------------------------------------------------------
_EVERYTHING = (r"(?:me )?(?:both|both answers|everything|all of it|all that|all of that|the answers|all the answers|"
               r"what you found|what they said|what you find|the lot|it all|all of this|all the results)")


def _report(what: str, gaz: Gazetteer, ctx: _Context) -> list[Step]:
    """ "come back and tell me what she says", "… how many said no", "… which ones are empty"."""
    what = what.strip(" ,.!?").lower()
    ctx.consumed.update(*(_forms(w) for w in re.findall(r"[A-Za-z']+", what)), set())
    what = re.sub(r"^(?:know|back)\s*", "", what)
    what = re.sub(r"\s*(?:when you're back|when your back|when you are back|when you get back|please|thanks|at the end|"
                  r"either way|afterwards)$", "",
                  what).strip()
    steps: list[Step] = []
    if ctx.told_question and ctx.people:  # "I need a quick answer from Aisha: …? Let me know what she says."
        steps += _ask_told(list(ctx.people), gaz, ctx)
    asked = re.match(r"^(?:if|whether)\s+(.+)$", what)
    if asked and not ctx.last_asks and not ctx.last_looks and not steps:
        looked = _look(asked.group(1), gaz, ctx)  # "tell me whether anyone's in the robotics lab": the look first
        if looked is not None:
            steps += looked
            what = ""
    steps += _go("home", ctx)
    if ctx.branch_answer is not None and not what and ctx.branch_answer[0].person and \
            ctx.branch_answer[0].choices == _YESNO:  # "if she didn't, come and tell me": what she answered
        a, value = ctx.branch_answer
        indirect = ctx.indirects.get(a.key, ctx.indirect)
        if value == "yes":  # "Ben has finished the slides"
            said = re.sub(r":\s*\{[^}]*\}$", "", _report_one(a, indirect)).strip()
        else:  # "Aisha did not get the email"
            said = _predicate(indirect, value)
            said = re.sub(r"\bcan not\b", "cannot", f"{a.person} {said[:1].lower()}{said[1:]}")
        steps.append(SayStep(_sentence(said)))
        ctx.pending, ctx.pending_hole = None, False
        return steps
    if ctx.branch_look is not None and not what:  # "… if not, come back and tell me": what was (not) there
        room, kind, found = ctx.branch_look
        the = ctx.the(room)
        ctx.pending, ctx.pending_hole = None, False
        if kind == "person":
            steps.append(SayStep(f"Someone is in {the}" if found else f"Nobody is in {the}"))
        elif kind in ctx.thing_said:
            thing = ctx.thing_said.get(kind, kind)
            steps.append(SayStep(f"The {thing} is {'' if found else 'not '}in {the}"))
        else:
            steps.append(SayStep(f"There is {'a' if found else 'no'} {kind} in {the}"))
        return steps
    if re.fullmatch(_EVERYTHING, what) and len([g for g in ctx.groups if ctx.groups[g]]) > 1:
        ctx.pending, ctx.pending_hole = None, False  # the teacher's question ("is anyone in?") is told with the rest
        steps.append(SayStep(". ".join(_report_group(g, ctx) for g in ctx.groups if ctx.groups[g])))
        return steps
    if ctx.pending is not None:
        steps.append(_answer_teacher(ctx))
        return steps
    keys_latest = ctx.latest
    looks = [lk for _, lk in ctx.last_looks]
    asks = ctx.last_asks
    latest_is_look = bool(looks) and looks[-1].key == keys_latest
    if latest_is_look and asks and what and not re.search(
            r"\b(?:anyone|anybody|someone|somebody|nobody|empty|free|there|where|which (?:room|ones?|cupboard|office)|"
            + re.escape(looks[-1].kind.split()[-1]) + r")\b", what):
        latest_is_look = False  # "… check there's a kit, then tell me the drinks": the answers, not the look
    if latest_is_look:
        group = looks[-1].group
        many = len(ctx.groups.get(group, [])) > 1
        if not many and looks[-1].key in ctx.free_keys:
            room = ctx.last_looks[-1][0]
            the = ctx.the(room)
            steps.append(Branch(looks[-1].key, "no", [SayStep(f"{_sentence(the)} is free")],
                                [SayStep(f"Someone is in {the}")]))
            return steps
        if not many:
            room = ctx.last_looks[-1][0]
            thing = _sentence(ctx.someone_word) if looks[-1].kind == "person" else f"A {looks[-1].kind}"
            the = ctx.the(room)
            steps.append(SayStep(f"{thing} in {the}: {{{looks[-1].key}}}"))
            return steps
        value = "no" if re.search(r"\b(empty|don't|do not|doesn't|haven't|hasn't|missing|not|no|none|without|lack|"
                                  r"lacking)\b", what) else "yes"
        if re.search(r"\bhow many\b", what):
            rooms_kind = getattr(gaz.find(ctx.last_looks[-1][0]), "category", None) or "place"
            worded = re.search(r"\bhow many(?: of them| rooms| offices)? (?P<verb>are|were) (?P<how>occupied|empty|"
                               r"free|in use|busy|taken)\b", what)
            tail = f"{worded.group('verb')} {worded.group('how')}" if worded else f"have a {looks[-1].kind}"
            if worded:  # "how many are occupied": the rooms with someone in, in the teacher's word
                value = "no" if worded.group("how") in ("empty", "free") else "yes"
            steps.append(SayStep(f"{{count {group} = {value}}} of the {{count {group}}} {_plural(rooms_kind)} {tail}"))
        elif re.search(r"\bwho'?s in\b|\bwho is in\b|\bwho is there\b", what) or (not what and looks[-1].kind ==
                                                                                 "person"):
            steps.append(SayStep(f"Someone is in {{which {group} = yes}}; nobody in {{which {group} = no}}"))
        else:
            thing = "someone" if looks[-1].kind == "person" else f"a {looks[-1].kind}"
            said = f"No {looks[-1].kind} in {{which {group} = no}}" if value == "no" and thing != "someone" else \
                f"Empty: {{which {group} = no}}" if value == "no" else f"{_sentence(thing)} in {{which {group} = yes}}"
            if thing == "someone" and value == "yes" and what in ("", "which"):  # "is anyone in either lab?"
                said += f"; nobody in {{which {group} = no}}"
            steps.append(SayStep(said))
        for room, why in ctx.left_out.items():
            steps.append(SayStep(f"I left out {room}: {_reason(why, room)}"))
        ctx.left_out.clear()
        return steps
    generic = not what or re.fullmatch(r"(?:what|how) (?:she|he|they|[a-z]+) (?:said|says|answered|answers|thinks?)|"
                                       r"(?:the|their|his|her) answers?|what (?:she|he|they) (?:said|says) to (?:both|"
                                       r"each)(?: of them)?", what)
    several = len([g for g in ctx.groups if ctx.groups[g]]) > 1
    if (re.fullmatch(_EVERYTHING, what) or (generic and len({a.group for a in asks}) > 1)) and several:
        # "ask him if he's free and whether he wants a coffee. Report back.": both answers, not the last alone
        steps.append(SayStep(". ".join(_report_group(g, ctx) for g in ctx.groups if ctx.groups[g])))
        return steps
    if not asks:
        raise _Unread("What should I tell you when I'm back? I haven't asked or looked for anything before it.")
    group = asks[-1].group
    keys = ctx.groups.get(group, [])
    if len(keys) == 1:
        a = asks[-1]
        steps.append(SayStep(_report_one(a, ctx.indirect)))
        return steps
    if re.search(r"\b(votes|totals|how many of each|the numbers|tally|winning|winner|won|most popular|most votes|"
                 r"split)\b", what) and asks[-1].choices != _YESNO:
        question = asks[-1].question

        def counted(c: str) -> str:  # "the Italian place or the Thai place": "… for the Italian place"
            head = re.search(rf"\bthe {re.escape(c)} ([a-z]+)\b", question, re.IGNORECASE)
            if head and head.group(1).lower() in _SHARED_HEADS:
                return f"{{count {group} = {c}}} for the {c} {head.group(1)}"
            return f"{{count {group} = {c}}} {c}"
        steps.append(SayStep(" and ".join(counted(c) for c in asks[-1].choices)))
        return steps
    m = re.search(r"\bhow many(?: of them| people| of you)?\s*(.*)$", what)
    number = re.fullmatch(r"(?:me )?(?:the|a) (?:number|count|total)(?: of (?:yeses|them))?", what)
    if m is None and (ctx.count_wanted or number):  # "give me the number": how many said yes
        m = re.search(r"(.*)$", "")
    both = re.fullmatch(r"(?P<a>.+?)\s+and how many\s+(?P<b>.+)", m.group(1).strip()) if m else None
    if both:  # "how many said yes and how many said no": both counts, each said as asked
        parts = []
        for tail in (both.group("a"), both.group("b")):
            value = _count_value(tail, asks[-1].choices)
            parts.append(f"{{count {group} = {value}}} {tail.strip()}")
        steps.append(SayStep(" and ".join(parts)))
        return steps
    if m:
        value = _count_value(what, asks[-1].choices)
        tail = m.group(1).strip()
        if not tail or re.fullmatch(r"(?:did|do|are|were|is|can|will|would|could|have|has|had)", tail):
            # "tell me how many are": what the question asked of each of them
            said = _predicate(ctx.indirects.get(asks[-1].key, ctx.indirect), value)
            tail = said[:1].lower() + said[1:] if value in ("yes", "no") else f"said {value}"
        steps.append(SayStep(f"{{count {group} = {value}}} of {{count {group}}} {tail}"))
        return steps
    if re.search(r"\b(votes|totals|how many of each|the numbers|tally)\b", what):
        steps.append(SayStep(" and ".join(f"{{count {group} = {c}}} {c}" for c in asks[-1].choices)))
        return steps
    if re.match(r"^whose\b", what) and len(keys) > 1:  # "tell me whose it is": one owner, or nobody's
        raise _Unread(f"“{what}”: should I tell you each answer, or only whose it is (and what if it's nobody's)?")
    m = re.search(r"\b(?:who|whose|which)(?:'s| is| are)?\s*(not|n't|didn't|can't|isn't|doesn't|won't)?", what)
    if m:
        value = "no" if m.group(1) or re.search(r"\b(not|didn't|can't|won't|isn't|doesn't|hasn't|haven't|aren't|"
                                                r"wasn't|weren't|couldn't|wouldn't|said no|says no|say no|"
                                                r"answered no)\b", what) else "yes"
        steps.append(SayStep(f"{_predicate(ctx.indirect, value)}: {{which {group} = {value}}}"))
        return steps
    steps.append(SayStep(f"{{each {group}}}"))
    return steps


def _report_group(group: str, ctx: _Context) -> str:
    """One part of "tell me everything": a group's answers, one kept answer said plainly."""
    keys = ctx.groups[group]
    for room, look in ctx.last_looks_all:
        if look.key == keys[0] and len(keys) == 1:
            the = ctx.the(room)
            thing = _sentence(ctx.someone_word) if look.kind == "person" else _sentence(look.kind)
            return f"{thing} in {the}: {{{look.key}}}"
    asks = [a for a in ctx.asks_all if a.key in keys]
    if len(keys) == 1 and asks:
        return _report_one(asks[0], ctx.indirects.get(asks[0].key, ""))
    return f"{{each {group}}}"


def _report_one(a: AskStep, indirect: str) -> str:
    """One answer told back in the teacher's own words about the person: "Priya needs the projector: yes",
    "Wei would like tea"."""
    who = a.person or "They"
    said = indirect.strip(" ?")
    inverted = re.match(r"^(does|do|would|will|can|could|is|has) (he|she|they) (\w+)\b(.*)$", said, re.IGNORECASE)
    if inverted:  # "does he want the window or the aisle seat" → "he wants the window or the aisle seat"
        aux, pron, verb, tail = inverted.groups()
        said = f"{pron} {verb}{'s' if aux.lower() == 'does' and not verb.endswith('s') else ''}{tail}" \
            if aux.lower() in ("does", "do") else f"{pron} {aux.lower()} {verb}{tail}"
    perfect = re.match(r"^(?:she's|he's)\s+(\w+)(?:\s+(\w+))?", said, re.IGNORECASE)
    if perfect and _is_participle(perfect.group(1)) and (perfect.group(1).lower() in ("got", "been") or not (
            perfect.group(2) is None or perfect.group(2).lower() in ("in", "at", "on", "by", "for", "to", "with"))):
        said = re.sub(r"^(?:she's|he's)", f"{who} has", said, flags=re.IGNORECASE)  # "he's done the rota": has done
    said = re.sub(r"^(?:she's|he's|they're)(?=\s)", f"{who} is", said, flags=re.IGNORECASE)
    said = re.sub(r"^(?:she'd|he'd|they'd)(?=\s)", f"{who} would", said, flags=re.IGNORECASE)
    said = re.sub(r"^(?:she'll|he'll|they'll)(?=\s)", f"{who} will", said, flags=re.IGNORECASE)
    said = re.sub(r"^(?:she|he|they)(?=\s)", who, said, flags=re.IGNORECASE)
    if not said.lower().startswith(who.lower()):
        if a.choices != _YESNO:
            return f"{who} would like {{{a.key}}}"
        return f"{who} said {{{a.key}}} to “{a.question}”"
    if a.choices != _YESNO:
        spans = [m.span() for c in a.choices for m in [re.search(rf"\b{re.escape(c)}\b", said, re.IGNORECASE)] if m]
        if spans:  # "Marco wants the Monday or the Friday off" → "Marco wants the {day/Marco} off"
            at, end = min(s for s, _ in spans), max(e for _, e in spans)
            head = re.sub(rf"^{re.escape(who)} (?:wants|would rather|prefers)\b", f"{who} would like", said[:at])
            return (head.rstrip(" ,") + f" {{{a.key}}} " + said[end:].strip(" ,.")).strip()  # one way to say a choice
        return f"{said}: {{{a.key}}}"
    return f"{said}: {{{a.key}}}"


def _predicate(indirect: str, value: str) -> str:
    """What the question said of each person, for a list of those who said `value`: "they heard the fire
    drill" → "Heard the fire drill" / "Did not hear the fire drill"."""
    words_ = indirect.strip(" ?").split()
    if len(words_) > 3 and " ".join(words_[:3]).lower() in ("either of them", "any of them", "one of them"):
        words_ = ["they", *words_[3:]]  # "if either of them can do the demo": "Can do the demo: Wei"
    if words_ and re.fullmatch(r"(?:they|he|she|you)(?:'re|'d|'ll|'ve)?", words_[0], re.IGNORECASE):
        lead = words_[0].lower()
        words_ = words_[1:]
        if "'" in lead:
            words_ = [{"'re": "are", "'d": "would", "'ll": "will", "'ve": "have"}[lead[lead.index("'"):]], *words_]
    if not words_:
        return _sentence(value)
    if value == "no":
        first = words_[0].lower()
        if first in ("are", "is", "can", "will", "would", "have", "has", "could", "should", "were", "was"):
            rest_ = [w for w in words_[1:2] if w.lower() != "still"] + words_[2:]
            words_ = ["can't", *rest_] if first == "can" else [first, "not", *rest_]
        else:
            words_ = ["did", "not", speech_base(words_[0]), *words_[1:]]
    return _sentence(" ".join(_of_them(" ".join(words_)).split()))


def _of_them(text: str) -> str:
    """The people asked, as the teacher hears of them: "the parcel is his" → "the parcel is theirs", "for her
    meeting" → "for their meeting" (not "yours": the teacher is not the one who answered)."""
    text = re.sub(r"\b(?:his|hers)(?=\s*[?.!,]*$)", "theirs", text, flags=re.IGNORECASE)
    text = re.sub(r"\b(?:his|her)\b", "their", text, flags=re.IGNORECASE)
    text = re.sub(r"\bhim(?:self)?\b|\bher(?:self)?\b", "them", text, flags=re.IGNORECASE)
    return re.sub(r"\b(?:he|she)\b", "they", text, flags=re.IGNORECASE)


def _plural(kind: str) -> str:
    return kind if kind.endswith("s") else kind + "es" if kind.endswith(("ch", "sh", "x")) else kind + "s"


def _count_value(what: str, choices: tuple[str, ...]) -> str:
    for c in choices:
        if re.search(rf"\b{re.escape(c.lower())}\b", what):
            return c
    if re.search(r"\b(no|not|didn't|can't|won't)\b", what):
        return "no"
    return "yes"


# -- compiling -------------------------------------------------------------------------------------------
def compile_steps(steps: list[Step]) -> Program:
    """Errand steps into an instruction graph, built back to front so each vertex knows its next."""
    vertices: list[Vertex] = []
    counter = [0]

    def new_id() -> int:
        counter[0] += 1
        return counter[0]

    def chain(items: list[Step], then: int) -> int:
        target = then
        for item in reversed(items):
            vid = new_id()
            if isinstance(item, Branch):
                yes = chain(item.then, target)
                no = chain(item.orelse, target)
                vertices.append(Vertex(id=vid, content=If(condition=Call(name="Is", args=(item.key, item.value)),
                                                          then=yes, orelse=no)))
                target = vid
                continue
            if isinstance(item, PhotoStep):
                photo = Vertex(id=vid, content=Do(action=Call(name="Photo"), then=target))
                vertices.append(photo)
                target = vid
                if item.target is not None:
                    look = new_id()
                    vertices.append(Vertex(id=look, content=Do(action=Call(name="LookAt", args=(item.target,)),
                                                               then=target)))
                    target = look
                continue
            vertices.append(Vertex(id=vid, content=_do(item, target)))
            target = vid
        return target

    end = new_id()
    vertices.append(Vertex(id=end, content=End()))
    start = chain(steps, end)
    by_id = {v.id: v for v in vertices}
    ordered = [by_id[start]] + [v for v in vertices if v.id != start]
    from interpreter.printer import relabel, renumbering

    program = Program(vertices=tuple(ordered))
    return relabel(program, renumbering(program))


def _do(item: Step, then: int) -> Do:
    if isinstance(item, Visit):
        return Do(action=Call(name="Navigate", args=(item.place,)), then=then)
    if isinstance(item, AskStep):
        return Do(action=Call(name="Ask", args=(item.person, item.question, tuple(item.choices))), then=then,
                  keep=item.key)
    if isinstance(item, LookStep):
        return Do(action=Call(name="LookFor", args=(item.kind,)), then=then, keep=item.key)
    if isinstance(item, SayStep):
        return Do(action=Call(name="Say", args=(item.words,)), then=then)
    raise TypeError(item)
