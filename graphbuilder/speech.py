"""What the robot says to a person, made from the teacher's words about them.

"ask her if she'd like a coffee" → "Would you like a coffee?"; "tell him his parcel is here" → "Your parcel
is here".  The request's words are all kept: only the person spoken about becomes the person spoken to, and
an indirect question becomes a direct one (the auxiliary in front, or do-support).  Rules on words, not a
parse: a clause is a handful of words, and the rules are the grammar's own (English subject-auxiliary
inversion), so they are exact where a tagger guesses.
"""

from __future__ import annotations

from . import patterns as re  # `re`, with a cache for the reader's many patterns

AUX = {"can", "could", "will", "would", "should", "shall", "may", "might", "must", "is", "are", "was", "were",
       "has", "have", "had", "does", "do", "did", "'s", "'re", "'d", "'ll", "'ve", "can't", "won't", "isn't",
       "aren't", "wasn't", "weren't", "hasn't", "haven't", "doesn't", "don't", "didn't", "couldn't", "wouldn't",
       "shouldn't"}
_CONTRACTED = {"'s": "is", "'re": "are", "'d": "would", "'ll": "will", "'ve": "have"}
_SUBJECT = {"he": "you", "she": "you", "they": "you", "it": "it", "you": "you", "i": "I", "we": "we"}
_IRREGULAR_PAST = {"heard": "hear", "got": "get", "saw": "see", "made": "make", "took": "take", "went": "go",
                   "came": "come", "left": "leave", "sent": "send", "found": "find", "had": "have", "did": "do",
                   "said": "say", "told": "tell", "read": "read", "put": "put", "set": "set", "knew": "know",
                   "thought": "think", "brought": "bring", "bought": "buy", "ate": "eat", "drank": "drink",
                   "forgot": "forget", "gave": "give", "kept": "keep", "lost": "lose", "met": "meet",
                   "paid": "pay", "ran": "run", "sat": "sit", "spoke": "speak", "wrote": "write", "booked": "book",
                   "ordered": "order", "finished": "finish", "received": "receive", "printed": "print",
                   "signed": "sign", "checked": "check", "emailed": "email", "called": "call", "moved": "move",
                   "picked": "pick", "fixed": "fix", "tried": "try", "used": "use", "watered": "water"}
_NOT_VERBS_ENDING_S = {"is", "was", "has", "his", "this", "yes", "us", "its", "always", "perhaps", "sometimes",
                       "afterwards", "towards", "less", "unless", "plus", "thus", "news", "bus", "class", "glass",
                       "nervous", "famous", "various", "serious", "as", "crisps", "chips", "biscuits", "sweets"}


def _listener_word(word: str, following: str | None, group: bool = True) -> str:
    """One word of the teacher's sentence about a person, as said to that person ("they" is the listener only
    when `group`: "tell him they're in the kitchen" is about the biscuits)."""
    low = word.lower()
    if not group and low in ("they", "them", "their", "theirs", "themselves", "they're", "they'd", "they'll",
                             "they've"):
        return word
    if low in ("he", "she", "they"):
        return "you"
    if low in ("him", "them"):
        return "you"
    if low == "her":  # possessive before a noun or adjective, else the object
        return "your" if following is not None and following.lower() not in _FUNCTION_WORDS else "you"
    if low in ("his", "their"):
        return "your" if following is not None and following.lower() not in _FUNCTION_WORDS else "yours"
    if low in ("hers", "theirs"):
        return "yours"
    if low in ("himself", "herself", "themselves", "themself"):
        return "yourself"
    if low in ("he's", "she's", "they're"):
        return "you're"
    if low in ("he'd", "she'd", "they'd"):
        return "you'd"
    if low in ("he'll", "she'll", "they'll"):
        return "you'll"
    if low in ("they've",):
        return "you've"
    return word


_FUNCTION_WORDS = {"a", "an", "the", "to", "if", "whether", "and", "or", "but", "that", "this", "at", "in", "on",
                   "for", "with", "about", "from", "of", "by", "is", "are", "was", "were", "can", "could", "will",
                   "would", "know", "up", "back", "out", "off", "over", "there", "here", "now", "then", "too",
                   "again", "later", "soon", "first", "tomorrow", "today", "yet", "still", "please", "why",
                   "when", "what", "which", "who", "how", "some", "any"}


def _words(text: str) -> list[str]:
    return re.findall(r"\d+(?:[:.]\d+)+|[\w'’-]+|[^\w\s]", text.replace("’", "'"))  # "3:30", "1:1", "2.5" whole


def _join(words: list[str]) -> str:
    out = ""
    for w in words:
        if out and not re.fullmatch(r"[,.;:?!)]|'\w*", w):
            out += " "
        out += w
    return out


def to_listener(text: str, name: str | None = None, group: bool = True, *, request: bool = False) -> str:
    """The teacher's words about a person (by pronoun or `name`) said to that person, with the verb agreeing:
    "her 2 o'clock has been moved" → "your 2 o'clock has been moved", "she is late" → "you are late".
    A `request` is said to the listener ("tell them to put them outside"): its objects are never the
    listener (that would be "yourself"), so "put them outside" keeps them."""
    words = _words(text)
    out: list[str] = []
    for i, w in enumerate(words):
        following = words[i + 1] if i + 1 < len(words) else None
        if name and w.lower() == name.lower():
            out.append("you")
            continue
        said = _listener_word(w, following, group)
        if request and said.lower() == "you" and w.lower() in ("him", "her", "them"):
            said = w
        if said.lower() == "you're" and w.lower() in ("she's", "he's") and following is not None and \
                _is_participle(following) and (following.lower() in ("got", "been") or i + 2 >= len(words) or
                                               words[i + 2].lower() not in ("in", "at", "on", "by", "for", "to")):
            said = "You've" if said[:1].isupper() else "you've"  # "she's got a parcel" → "you've got a parcel"
        out.append(said)
    for i in range(1, len(out)):  # agreement after a subject that became "you"
        if out[i - 1].lower() == "you" and words[i - 1].lower() in ("he", "she", "they", (name or "").lower()) \
                and out[i - 1] != words[i - 1]:
            out[i] = _agree(out[i])
        if out[i].lower() == "you" and words[i].lower() in ("he", "she", (name or "").lower()) and \
                out[i] != words[i] and out[i - 1].lower() in _INVERTED:  # "is she free" → "are you free"
            agreed = _agree(out[i - 1])
            out[i - 1] = agreed.capitalize() if out[i - 1][:1].isupper() else agreed
    return _join(out)


_INVERTED = frozenset(("is", "was", "has", "does", "isn't", "wasn't", "hasn't", "doesn't"))
"""Auxiliaries put before a subject ("is she", "has he") that agree with it when it becomes "you"."""


def _agree(verb: str) -> str:
    low = verb.lower()
    table = {"is": "are", "was": "were", "has": "have", "does": "do", "doesn't": "don't", "isn't": "aren't",
             "wasn't": "weren't", "hasn't": "haven't", "'s": "'re"}
    if low in table:
        return table[low]
    if low.endswith("ies") and len(low) > 4:
        return low[:-3] + "y"
    if low.endswith(("ches", "shes", "sses", "xes", "zes")):
        return low[:-2]
    if low.endswith("s") and not low.endswith("ss") and low not in _NOT_VERBS_ENDING_S and len(low) > 3:
        return low[:-1]
    return verb


_ENDS_IN_ED = frozenset({"need", "feed", "bleed", "breed", "speed", "proceed", "succeed", "exceed", "heed", "seed",
                         "shed", "shred", "embed", "plead", "spread", "bed", "wed", "lead", "read", "head",
                         "dread", "tread", "weed", "deed", "reed", "steed", "greed"})
"""Words ending in "ed" that are no past tense ("do they need it" is not "did they ne it")."""


def _base(verb: str) -> str:
    """A finite verb's base form: "wants" → "want", "heard" → "hear"."""
    low = verb.lower()
    if low in _ENDS_IN_ED:
        return low
    if low in _IRREGULAR_PAST:
        return _IRREGULAR_PAST[low]
    if low.endswith("ied"):
        return low[:-3] + "y"
    if low.endswith("ed"):
        stem = low[:-2]
        if len(stem) > 2 and stem[-1] == stem[-2] and stem[-1] not in "ls":
            return stem[:-1]  # "planned" → "plan"
        if stem.endswith(("at", "iv", "ar", "ur", "ag", "ok", "ov", "uc", "ir", "ak")):
            return stem + "e"  # "used", "moved", "received"
        return stem
    return _agree(verb)


def _is_past(verb: str) -> bool:
    low = verb.lower()
    return low in _IRREGULAR_PAST or (low.endswith("ed") and len(low) > 3 and low not in _ENDS_IN_ED)


def _is_present_s(verb: str) -> bool:
    low = verb.lower()
    return low.endswith("s") and not low.endswith("ss") and low not in _NOT_VERBS_ENDING_S and len(low) > 2


_AFTER_IS = frozenset(("free", "empty", "ready", "broken", "there", "here", "still", "in", "on", "at", "back", "out",
                       "off", "open", "closed", "locked", "full", "available", "busy", "ok", "okay", "fine", "late",
                       "early", "done", "finished", "not", "a", "an", "the", "very", "really", "too", "all", "working",
                       "running", "leaking", "going", "coming", "jamming", "missing", "gone", "up", "down", "over",
                       "clean", "dirty", "tidy", "messy", "safe", "booked", "taken", "any", "still"))


_ING_NOUNS = frozenset(("meeting", "morning", "evening", "building", "ceiling", "wedding", "booking", "briefing",
                        "training", "thing", "something", "anything", "nothing", "everything", "ring", "spring",
                        "parking", "catering", "heating", "lighting", "wiring", "ending", "opening", "outing",
                        "painting", "recording", "setting", "timing", "wing", "king", "clothing", "seating",
                        "offering", "reading", "hearing", "filing", "printing", "ordering", "planning", "funding"))


def _contractions_opened(words: list[str]) -> list[str]:
    """ "the charging dock's free" → "the charging dock is free", "the parcel's arrived" → "… has arrived": a
    thing's "'s" before what is said of it is "is" or "has", not a possessive (a name's is left to the caller)."""
    out: list[str] = []
    for i, w in enumerate(words):
        m = re.fullmatch(r"([a-z][\w-]*)'s", w)
        nxt = words[i + 1].lower() if i + 1 < len(words) else ""
        if m and i > 0 and (nxt in _AFTER_IS or (nxt.endswith("ing") and nxt not in _ING_NOUNS) or _is_past(nxt) or
                            nxt in ("been", "got")):
            out += [m.group(1), "has" if (_is_past(nxt) and nxt not in _AFTER_IS) or nxt in ("been", "got") else "is"]
        else:
            out.append(w)
    return out


def direct_question(clause: str, name: str | None = None) -> str:
    """An indirect yes/no question put as the robot asks it: "she can make it" → "Can you make it?",
    "he wants a coffee" → "Do you want a coffee?", "the parcel is his" → "Is the parcel yours?"."""
    words = _words(clause.strip().rstrip("?.!"))
    if not words:
        return ""
    words = _contractions_opened(words)
    low = [w.lower() for w in words]
    if name and low[0] == f"{name.lower()}'s" and len(low) > 1:  # "Lena's lost her badge": Lena has lost …
        words = [name, "has" if _is_past(low[1]) or low[1] in ("got", "been") else "is", *words[1:]]
        low = [w.lower() for w in words]
    if len(low) > 3 and low[0] in ("either", "any", "one") and low[1] == "of" and low[2] in ("them", "you"):
        words, low = ["you", *words[3:]], ["you", *low[3:]]  # "if either of them can": each one is asked "can you"
    # the subject: a pronoun or the person's name, else the words up to the first auxiliary
    if low[0] in ("he", "she", "they", "you", "it", "i", "we") or (name and low[0] == name.lower()):
        subject, rest = [words[0]], words[1:]
        addressed = low[0] in ("he", "she", "they", "you") or (name is not None and low[0] == name.lower())
    elif low[0] in ("he's", "she's", "they're", "it's", "there's", "he'd", "she'd", "they'd", "he'll", "she'll",
                    "they'll", "they've", "you're", "you'd", "that's", "that'd", "that'll", "this's"):
        pron, aux = low[0].split("'")
        subject, rest = [pron], ["'" + aux, *words[1:]]
        addressed = pron in ("he", "she", "they", "you")
    elif low[0] == "there" and len(low) > 1 and low[1] in AUX:
        subject, rest = ["there"], words[1:]
        addressed = False
    else:
        cut = next((i for i, w in enumerate(low) if w in AUX and i > 0), None)
        if cut is None:
            cut = next((i for i, w in enumerate(low) if i > 0 and (_is_present_s(w) or _is_past(w))
                        and low[i - 1] not in ("the", "a", "an", "my", "your", "his", "her")), None)
        if cut is None:
            return _sentence(to_listener(clause, name)) + "?" if clause else ""
        subject, rest = words[:cut], words[cut:]
        addressed = False
    if not rest:
        return _sentence(to_listener(clause, name)).rstrip(".") + "?"
    adverbs: list[str] = []
    main_have = False
    while len(rest) > 1 and rest[0].lower() in _ADVERBS:
        if rest[1].lower() in AUX:
            if rest[1].lower() in ("has", "have", "had") and not (len(rest) > 2 and _is_participle(rest[2])):
                adverbs.append(rest[0])  # "he still has the key" → "do you still have the key"
                rest, main_have = rest[1:], True
            else:
                rest = [rest[1], rest[0], *rest[2:]]  # "she really is free" → "are you really free"
            break
        adverbs.append(rest[0])  # "she still wants" → "do you still want"
        rest = rest[1:]
    first = rest[0]
    you = addressed
    subj_words = ["you"] if you else [_listener_word(w, subject[j + 1] if j + 1 < len(subject) else None)
                                      if w.lower() in ("his", "her", "their") else w
                                      for j, w in enumerate(subject)]  # "his 1:1" → "your 1:1", alone "yours"
    tail = [_listener_word(w, rest[j + 2] if j + 2 < len(rest) else None) for j, w in enumerate(rest[1:])]
    if name:
        tail = ["you" if w.lower() == name.lower() else w for w in tail]
    if first.lower() in ("has", "have") and tail and not _is_participle(tail[0]) and \
            tail[0].lower() not in ("not", "n't", "never"):
        main_have = True  # "he has a spare charger": "do you have a spare charger", not "have you a …"
    if first.lower() in AUX and not main_have:
        aux = _CONTRACTED.get(first.lower(), first.lower())
        if (aux == "would" and tail and tail[0].lower() in ("been", "got", "had")) or \
                (first.lower() == "'s" and tail and _is_participle(tail[0]) and
                 (tail[0].lower() in ("been", "got") or
                  not (len(tail) == 1 or tail[1].lower() in ("in", "at", "on", "by", "for", "to", "with", "from")))):
            aux = "had" if first.lower() == "'d" else "has"  # "he's signed off the budget": has he signed
        if you:
            aux = _agree(aux) if aux in ("is", "was", "has", "does", "isn't", "wasn't", "hasn't", "doesn't") else aux
        out = [aux.capitalize(), *subj_words, *adverbs, *tail]
    else:
        verb = first
        if _is_past(verb):
            out = ["Did", *subj_words, *adverbs, _base(verb), *tail]
        else:
            does = "Do" if you or not _is_present_s(verb) else "Does"
            out = [does, *subj_words, *adverbs, _base(verb), *tail]
    return _join(out) + "?"


def _is_participle(word: str) -> bool:
    """A past participle after "'s" makes it "has": "he's signed off the budget", "she's got a minute"."""
    low = word.lower()
    return low in ("got", "been", "done", "seen", "gone", "had", "made", "taken", "given", "written", "heard",
                   "read", "sent", "told", "left", "found", "paid", "lost", "bought", "brought", "forgotten",
                   "broken", "eaten", "spoken", "chosen", "put", "won", "kept", "met", "thought", "taught",
                   "shown", "known", "grown", "drawn", "driven", "ridden", "sold", "held", "run", "come",
                   "become", "begun", "understood", "felt", "lent", "spent", "built", "set", "cut", "hit",
                   "let", "shut", "sat", "stood", "slept", "fallen", "forgiven", "hidden", "stolen", "woken",
                   "worn", "torn", "thrown", "flown", "blown", "sung", "swum", "rung", "drunk", "gotten") or \
        (low.endswith("ed") and len(low) > 3 and low not in _ENDS_IN_ED)


_ADVERBS = frozenset(("still", "really", "actually", "definitely", "already", "also", "just", "ever", "even",
                      "probably", "usually", "normally", "maybe", "honestly", "genuinely", "seriously", "always",
                      "never", "mostly"))
"""Words between a subject and its verb that stay beside the subject when the question is turned round."""


def _sentence(text: str) -> str:
    text = text.strip()
    return text[:1].upper() + text[1:] if text else text


_PARTICIPLES = {"send": "sent", "give": "given", "bring": "brought", "tell": "told", "show": "shown", "get": "got",
                "leave": "left", "take": "taken", "lend": "lent", "buy": "bought", "find": "found", "pay": "paid",
                "put": "put", "let": "let", "keep": "kept", "teach": "taught", "write": "written", "sell": "sold"}


def _participle(verb: str) -> str:
    low = verb.lower()
    if low in _PARTICIPLES:
        return _PARTICIPLES[low]
    return low + "d" if low.endswith("e") else low[:-1] + "ied" if re.search(r"[^aeiou]y$", low) else low + "ed"


def statement(text: str, name: str | None = None, group: bool = False) -> str:
    """A message passed on: "her 2 o'clock has moved" → "Your 2 o'clock has moved"; "they" is the listeners
    only when the message goes to several people.  The teacher's promise to the listener is said without an
    "I" the robot would be making it in: "I'll send him the notes" → "You'll be sent the notes"."""
    said = _sentence(to_listener(text.strip().rstrip(".!"), name, group))
    said = re.sub(r"(?<=\w)'s (?=been|got|gone|moved|finished|arrived|changed|started|left)", " has ", said)
    promise = re.match(r"^(?:I'll|I will|I'm going to|I am going to)\s+([a-z]+)\s+you\s+(\S.*)$", said)
    if promise and promise.group(1) not in ("be", "have", "see", "meet", "ring", "join", "miss", "owe"):
        said = f"You'll be {_participle(promise.group(1))} {promise.group(2)}"
    return said
