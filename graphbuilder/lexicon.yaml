# The words the graph builder knows, as data (validated by graphbuilder/lexicon.py).
# Lower case; multi-word entries are matched as phrases.

# Spoken-style noise, dropped before parsing.
fillers: [uh, uhh, uhm, um, umm, umm, er, erm, hmm, mm, ah, oh, ugh, like, okay, ok, alright, so, robot, please,
          well, now, just, maybe, kindly, yeah, yep, right]
filler_phrases:
  - can you
  - could you
  - would you
  - will you
  - can you please
  - i need you to
  - i want you to
  - i'd like you to
  - i would like you to
  - go ahead and
  - you can
  - you should
  - you need to
  - i need you
  - let me think
  - let me see
  - let me think about it
  - let's
  - let us
  - try to
  - see if you can
  - see if you could
  - for me
  - i think
  - all right
  - now i want you to
  - you know
# Spoken idioms said another way before parsing (regular expression: replacement), so the reader meets one
# phrasing of each: "make your way to the lab" is "go to the lab".
rewrites:
  "\\bmake (?:your|ur|yer) way\\b": "go"
  "\\bpop (?:over |round |down |up |back )?to\\b": "go to"
  "\\bnip (?:over |round |down |back )?to\\b": "go to"
  "\\bhave a (?:look|scout|hunt|search|peek)(?: around| round| about)?\\b": "look around"
  "\\btake a look (?:around|round|about)\\b": "look around"
  "\\bdo a (?:360|three sixty|full circle|full turn|full spin)\\b": "spin around"
  "\\bso long as\\b": "as long as"
  # "until you reach the dock, go forward": the until said first belongs after what it ends
  "(?:^|(?<=[.!?] ))(?:(?:and|then|so|ok|okay|now)[, ]+)*(until|till|til|'til)\\s+([^,.;]+?),\\s*(?:then\\s+)?([^.;!?]+)": "\\3 \\1 \\2"
  "\\b(?:keep|carry|go) on (?=\\w+ing\\b)": "keep "
  "\\b(?:is|are) nowhere to be (?:seen|found)\\b": "is not in view"
  "\\b(?:so )?what (?:you do|you're gonna do|you are going to do|i want you to do|you'll do) is(?: that)?(?: you)?\\b": ""
  "^(?:so )?(?:basically )?you(?:'re| are) (?:gonna|going to)\\b": ""
# Common slips of typing, read as the word meant (whole words only).
misspellings: {teh: the, hte: the, u: you, ur: your, pls: please, plz: please, thx: thanks, fwd: forward,
               frwd: forward, foward: forward, forwrd: forward, untill: until, rigth: right, rihgt: right,
               lfet: left, whilst: while}
# "right" is also a direction: it is only a filler at the very start ("right, go forward").
start_only_fillers: [right, and, alright, so, okay, ok, now, listen, hey, hiya, hi, hello, morning, afternoon, evening, howdy, yo]

# Transcript markers (regular expressions), removed.
markers:
  - '<[^<>]*>'
  - '\[[^\[\]]*\]'
  - '\(\([^()]*\)\)'
  - '\bx{3,}\b'
  # "what I'd like you to do first is (to) go …": the framing around an instruction, not part of it
  - "\\bwhat (?:i'd|i would|i|we'd|we) (?:really |actually )?(?:like|want|need)(?: you| for you)?(?: to do)?(?: first| next| now| then)? is (?:for you )?(?:to )?"
  - "\\b(?:so )?(?:here's|here is|this is) (?:the|my|our) (?:plan|idea|task|deal)\\b(?: for you)?:?"
  - "\\b(?:so )?(?:the|my) (?:plan|idea) is(?: that| to| for you to)?\\b"
  - "\\bthe (?:first|next|last) thing (?:i want|i'd like|i would like|i need)(?: you)?(?: to do)? is (?:to )?"

# Action verbs (lemmas or surface forms) and what they are.
verbs:
  move: [go, move, drive, walk, roll, travel, slide, shift, strafe, sidestep, proceed, continue, advance, head, come, creep, scoot, inch, keep, get, pull, step, run, back, reverse, return, navigate, approach, visit, tour]
  turn: [turn, rotate, spin, pivot, swivel, swing, veer, yaw]
  face: [face, point, orient]
  photo: [photograph, snap, capture, shoot]
  say: [say, tell, announce, speak, shout, yell, ask, greet]
  wait: [wait, pause, stay, hold, sit, idle, rest]
  look: [look, check, search, scan, explore, find, locate, seek, hunt]
# Nouns that make "take/get/send a ___" a photo.
photo_nouns: [picture, pictures, photo, photos, image, images, pic, pics, snapshot, shot, photograph, snap]
photo_verbs: [take, get, send, snap, grab, capture, shoot, make]

# Verbs a person might use that the robot cannot do (answered with what it can do).
# Of those, the ones that carry something: the TurtleBot has no arm, and says so, with what it can do instead.
carry: [pick, grab, lift, carry, bring, fetch, hand, give, deliver, put, place, drop, take, collect]
unable: [put, place, drop, collect, dance, jump, fly, swim, sing, climb, eat, drink, cook, open, close, pick, grab, lift, carry, bring, fetch, throw, push, kick, clean, sweep, vacuum, wash, sleep, call, text, email, draw, write, read, play, knock, follow, chase, hand, give, deliver, unlock, lock, press, switch, plug, charge, measure, feel, smell, touch, hug]

directions:
  forward: [forward, forwards, ahead, straight, up, onward, onwards, further, farther, front]
  back: [back, backward, backwards, reverse, behind]
  left: [left, counterclockwise, counter-clockwise, anticlockwise, anti-clockwise]
  right: [right, clockwise]
  around: [around, round]

compass:
  east: 0.0
  north: 1.5708
  west: 3.1416
  south: -1.5708
  northeast: 0.7854
  north-east: 0.7854
  northwest: 2.3562
  north-west: 2.3562
  southwest: -2.3562
  south-west: -2.3562
  southeast: -0.7854
  south-east: -0.7854

# Units: what they measure and their factor to metres, radians or seconds.
units:
  feet: [length, 0.3048]
  foot: [length, 0.3048]
  ft: [length, 0.3048]
  inch: [length, 0.0254]
  inches: [length, 0.0254]
  in: [length, 0.0254]
  yard: [length, 0.9144]
  yards: [length, 0.9144]
  yd: [length, 0.9144]
  yds: [length, 0.9144]
  meter: [length, 1.0]
  meters: [length, 1.0]
  metre: [length, 1.0]
  metres: [length, 1.0]
  m: [length, 1.0]
  centimeter: [length, 0.01]
  centimeters: [length, 0.01]
  centimetre: [length, 0.01]
  centimetres: [length, 0.01]
  cm: [length, 0.01]
  millimeter: [length, 0.001]
  millimeters: [length, 0.001]
  millimetre: [length, 0.001]
  millimetres: [length, 0.001]
  mm: [length, 0.001]
  step: [length, 0.5]
  steps: [length, 0.5]
  degree: [angle, 0.017453292519943295]
  degrees: [angle, 0.017453292519943295]
  deg: [angle, 0.017453292519943295]
  "°": [angle, 0.017453292519943295]
  radian: [angle, 1.0]
  radians: [angle, 1.0]
  rad: [angle, 1.0]
  second: [time, 1.0]
  seconds: [time, 1.0]
  sec: [time, 1.0]
  secs: [time, 1.0]
  s: [time, 1.0]
  minute: [time, 60.0]
  minutes: [time, 60.0]
  min: [time, 60.0]
  mins: [time, 60.0]

# Words the frames reader keys on beyond the lists above (idioms, counts, loops, sensing): a word here is
# read, not ignored, so the coverage check does not report it.
reader_words: [hang, hook, bang, chuck, long, twice, thrice, repeat, start, over, away, visible, bump, try, again,
               finally, lastly, first, next, quarter, view, sight, show, shows, appear, appears, present, clear,
               blocked, stuck, once, more, another, couple, number, landmark, landmarks, times, time, until, till,
               each, every, far, farther, further, possible, able, go, keep, stop, make, instead, sorry, actually,
               mean, wait, rather, scratch, correction, oops, nope, last, previous, beginning, top, loop, forever,
               continuously, constantly, infinitely, anymore, longer, whole, full, complete, circle, half, quarter,
               ninety, degrees, picture, face, facing, heading, direction, side, u-turn, uey, in, out, view, ahead,
               meter, distance, spot, turn, around, everywhere, place, places, room, rooms, area, exactly, roughly,
               about, approximately, around, nearly, almost, precisely, little, small, tiny, bit, big, large, lot,
               few, several, many, some, one, slightly, tad, more, less, okay, fine, good, thank, thanks, object,
               objects, item, items, thing, things, stuff]
# How a person says to do something (speed, care): the robot keeps its own speed, so these are heard, not used.
manner: [slowly, slow, quickly, quick, fast, carefully, careful, gently, gentle, rapidly, speedily, softly, loudly,
         quietly, immediately, straight, directly, right, away, smoothly, steadily, safely, cautiously, politely,
         nicely, clearly, now, soon, asap, already, still, simply, basically, really, very, super, totally,
         kindly, literally, probably, maybe, perhaps, please]

# Condition verbs.
see: [see, spot, find, notice, detect, spy, view, recognize, recognise, sight, observe]
reach: [reach, arrive, hit, meet]
blocked: [wall, obstacle, something, anything, obstruction, barrier]

# Words that end the task.
end_phrases: ["that's it", "that's all", "that is it", "that is all", "that's everything", "done", "i'm done",
              "we're done", "then stop", "and stop", "stop", "stop there", "finish", "the end", "end", "nothing else",
              "that will be all", "that'll be all", "that's all for now", "you're done"]
