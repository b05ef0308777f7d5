# Words the errand reader (graphbuilder/errands.py) knows, as data.  Every list is matched on whole words,
# lower case; longer phrases are tried first.

# typing slips seen in errands, written as people type them
slips:
  u: you
  r: are
  lmk: let me know
  rn: right now
  nvm: never mind
  asap: now
  every1: everyone
  evry1: everyone
  any1: anyone
  some1: someone
  no1: no one
  ur: your
  shes: she's
  hes: he's
  theyre: they're
  whos: who's
  whats: what's
  wether: whether
  oclock: o'clock
  o clock: o'clock
  anyones: anyone's
  anybodys: anybody's
  wich: which
  frist: first
  bordroom: boardroom
  pic: photo
  pics: photos
  picture: photo
  pictures: photos
  dont: don't
  doesnt: doesn't
  isnt: isn't
  cant: can't
  wont: won't
  didnt: didn't
  hasnt: hasn't
  im: I'm
  first aid: first-aid
  thankyou: thank you
  chek: check
  ther: there
  tmrw: tomorrow
  whilst: while
  thurs: Thursday
  thur: Thursday
  tues: Tuesday
  weds: Wednesday
  '1-to-1': one-to-one
  comming: coming
  tommorow: tomorrow
  tomorow: tomorrow
  recieve: receive
  teh: the
  adn: and
  meetng: meeting
  plz: please
  corridoor: corridor
  corridoors: corridors
  corrider: corridor
  corriders: corridors
  stationary cupboard: store cupboard
  pls: please
  cna: can
  offce: office
  ofice: office
  lmk: let me know
  whats: what's
  theres: there's
  thats: that's
  ya: you
  # text-speak: one meaning each in an errand
  wud: would
  cud: could
  shud: should
  r u: are you
  wanna: want to
  gonna: going to
  2moro: tomorrow
  2morrow: tomorrow
  tmw: tomorrow
  tmrrw: tomorrow
  b4: before
  thnx: thanks
  tnx: thanks
  ppl: people
  abt: about
  mtg: meeting
  mtgs: meetings
  mtg rm: meeting room
  msg: message
  ofc: office
  hv: have
  bc: because
  cos: because
  coz: because

# whole sentences or leading words that are politeness, greeting or filler: never a step
greetings: [hi, hello, hey, hiya, morning, good morning, afternoon, good afternoon, hi robot, hey robot,
            hello robot, hi there, hey there, thanks, thank you, thanks a lot, cheers, ta, thx, many thanks,
            thanks so much, much appreciated, please, ok, okay, right, so, um, uh, er, erm, well, fair enough,
            ok fair enough, okay fair enough, no problem, no worries, never mind, oh well, fine, ok then,
            okay then, right then, sure, great, perfect, lovely, cool, howdy, yo, yo robot, dear robot,
            hey buddy, hi buddy, do me a favour, do me a favor, sorry to bother you, sorry, one more thing,
            sorry one more thing, oh one more thing, hello there, good day, evening, good evening]
openers: [um, uh, er, erm, so, right, right so, ok, okay, ok so, okay so, well, hey, hi, please, oh, oh and, and,
          also, then, first, firstly, next, after that, afterwards, finally, lastly, now, actually, oh and also,
          and also, hi robot, hey robot, hiya, morning, alright, all right, on your way back, on the way back,
          while you're there, when you're there, while you're at it, and while you're there, at the end,
          in the end, when you're done, once you're done, when you've finished, once you've finished,
          anyway, quick one, quick question, fyi, by the way, btw, oh by the way, one more thing, also,
          either way, whatever he says, whatever she says, whatever they say, whatever the answer, whatever the answer is,
          whatever answer you get, regardless, in any case, in either case, both ways, whichever it is,
          howdy, yo, yo robot, dear robot, hi there, hey there, hello there, do me a favour and, do me a favor and,
          do me a favour, do me a favor, sorry to bother you but, sorry to bother you, sorry to bug you but,
          sorry one more thing, sorry, one more thing, one more thing, oh one more thing, evening, good evening,
          but]
politeness: [could you please, could you possibly, could you just, could you, can you please, can you just,
             can you, would you mind, would you please, would you be able to, would you, will you, please could
             you, please can you, i need you to, i'd like you to, i want you to, i'd love it if you could,
             do you mind, if you could, if you can, go ahead and, be a dear and, kindly, please, just, quickly,
             would you be a love and, be a love and, would you be a dear and, be an angel and, would you be an angel and,
             are you able to, could you be able to, can you be able to, is it possible to, is it possible for you to,
             any chance you could, any chance you can, any chance of you, do you think you could, think you could,
             would it be possible to, would it be possible for you to, mind if you, could i ask you to,
             can i ask you to, i was wondering if you could, i wondered if you could, wonder if you could,
             when you get a chance, when you get a sec, when you have a minute, when you've got a minute,
             would you possibly be able to, would you be able to possibly, could you possibly be able to,
             would it be all right if i asked you to, would it be ok if i asked you to, would it be okay to ask you to,
             i was hoping you could, i was hoping that you could, i wonder if you could possibly, could you perhaps,
             would you perhaps, could you maybe, can you maybe, perhaps, possibly, maybe]

# words that go to a person or a place first ("pop over to Aisha and ask"), read as a visit
visit_verbs: [pop by, pop by to, nip by, swing past, go past, stop in at, walk down, walk along, walk to, walk over to, walk round, walk around, walk, wander down, wander along,
              wander round, wander to, wander over to, head over to, go and see, go see, go to, go and, go into, go round to, go over to, go down to, pop over to,
              pop along to, pop into, pop in to, pop to, pop round to, nip to, nip over to, nip into, swing by,
              head to, head over to, visit, drop by, drop in on, stop by, call in on, pop in on, pop along,
              wander over to, run over to, go find, find, look for, nip up to, nip down to, pop up to, pop down to,
              run up to, head up to, head down to, go up to, nip along to, pop across to, nip across to]

# leading a question put to a person: "ask Priya if", "check with Priya whether", "find out from Priya if"
ask_verbs: [ask, check with, find out from, see with, enquire with, inquire with, poll, quiz]
tell_verbs: [tell, let, remind, inform, warn, say to]
# what the person should be told comes after one of these (or directly)
that_words: [that]

# the robot reports back to the teacher
report_phrases: [come back and tell me, come back and let me know, come back and report, come tell me,
                 come and tell me, report back, report back to me, let me know, tell me, then tell me,
                 get back to me, come back to me, back to me with everything, back to me, and tell me,
                 tell me when you're back, tell me when you get back, report to me, ping me, fill me in,
                 keep me posted, give me a shout, give me a shout back, drop me a message, message me, update me,
                 let me have the answer, let me have the answers, then report, and report, report]
come_back: [come back, come back here, come back to me, return, return to me, go back, head back, get back,
            then back, back here, come straight back, and come back]

# words of a yes/no question that bind "if so" to the question just asked
if_yes: [if so, if yes, if they do, if he does, if she does, if they are, if he is, if she is, if they can,
         if he can, if she can, if it is, if there is, if there is one, if there are, if it does, if he has,
         if she has, if they have, if they will, if he will, if she will, if they would, if he would,
         if she would, if they say yes, if he says yes, if she says yes, if the answer is yes, if that's a yes,
         if he wants one, if she wants one, if they want one, if he wants to, if she wants to, if they want to,
         if he does want one, if she does want one, if they're in, if he's in, if she's in, if anyone is,
         if anyone's there, if anyone is there, if there's anyone, if there's someone, if someone is there,
         if so then, if yes then, if it's free, if it is free, if he's free, if she's free, if they're free,
         if he said yes, if she said yes, if they said yes, if the answer was yes, if it's a yes, if he did,
         if she did, if they did, if he was, if she was, if they were, if he could, if she could,
         if they could, if he says he can, if she says she can, if they say they can, if it's there,
         if it is there, if he's there, if she's there, if they're there, if it's still there,
         if somebody is, if someone is, if anybody is, if anybody's there, if somebody's there,
         if there is someone, if there's somebody, if it's busy, if it's occupied, wherever there is one,
         wherever there's one, where there is one, where there's one, wherever you find one, wherever there is,
         wherever there are some, if you find one, if you find it, if you see one, if you spot one,
         if anyone's in there, if anyone is in there, if anyone's in, if anybody's in there, if anybody is in there,
         if someone's in there, if someone is in there, if somebody's in there, if there's anyone in there,
         if there is anyone in there, if there's someone in there, if anyone's in it, if it's taken,
         if anyone's using it, if someone's using it, if it's in use]
if_no: [if not, if no, if they don't, if he doesn't, if she doesn't, if they aren't, if he isn't, if she isn't,
        if they can't, if he can't, if she can't, if it isn't, if there isn't, if there isn't one,
        if there aren't any, if it doesn't, if he hasn't, if she hasn't, if they haven't, if they won't,
        if he won't, if she won't, if they say no, if he says no, if she says no, if the answer is no,
        otherwise, if not then, or else, else, if there's nobody, if nobody's there, if nobody is there,
        if there's no one, if it's missing, if it is missing, if he hasn't got it, if she hasn't got it,
        if he doesn't know, if she doesn't know, if he said no, if she said no, if they said no,
        if the answer was no, if it's a no, if that's a no, if he didn't, if she didn't, if they didn't,
        if he wasn't, if she wasn't, if they weren't, if he's not, if she's not, if they're not,
        if he couldn't, if she couldn't, if they couldn't, if not then, if he says he can't,
        if she says she can't, if they say they can't, if it isn't there, if it's not there, if it is not there,
        if he isn't there, if she isn't there, if he's not there, if she's not there, if they aren't there,
        if they're not there, if it's not in there, if it isn't in there, if there's none, if you can't find it,
        if you don't find it, if it's gone, if nobody is, if no one is, if no one's there, if it's empty,
        if empty, if nobody's in, if no one's in, if there's nobody there, if there's no one there]

# "every office", "all the labs", "each of the meeting rooms"
every_words: [every single, every one of the, each one of the, each of the, all of the, all the, every, each, all,
              round all the, round the, around the, round every, around every]
plural_kinds:
  offices: office
  labs: lab
  meeting rooms: meeting room
  rooms: room
  store cupboards: store cupboard
  cupboards: store cupboard
  corridors: corridor
  first-aid kits: first-aid kit
  fire extinguishers: fire extinguisher
  extinguishers: fire extinguisher
  plants: plant
  whiteboards: whiteboard
  printers: printer
  desks: desk
  tables: table
  kitchens: kitchen
  boardrooms: meeting room
kind_synonyms:
  laboratory: lab
  cupboard: store cupboard
  extinguisher: fire extinguisher
  kit: first-aid kit
  first-aid box: first-aid kit
  ladder: ladder
  step ladder: ladder
  stepladder: ladder
  chair: chairs
  spare chairs: chairs
  whiteboard: whiteboard
  studio: lab

# "anyone in office 13", "who's in", "is anybody there": looking for a person
someone_words: [anyone, anybody, someone, somebody, people, any people, anyone at all, who's in, who is in,
                whoever, a person, no one, nobody]
# "ask whoever is there", "ask the person in office 5"
whoever_words: [whoever is there, whoever's there, whoever is in, whoever's in, whoever is, whoever's, whoever,
                the person there, the person in, the people in, people, whoever sits there, them]
everyone_words: [everyone, everybody, each person, every person, all the people, all of them, the people,
                 each of them, all]

# what the robot cannot do: carrying, handing over, opening doors, watering, singing
cannot:
  carry: [bring, fetch, carry, take this, take these, take the post, take the printouts, take it, deliver,
          drop this, drop off, drop these, hand, give, grab, pick up, get me, get the, leave it, put it,
          collect, pass this, pass these, pass the, pass it, pass on the]
  open: [open]
  water: [water]
  sing: [sing]
  phone: [ring, phone, call up, give a ring, give a call, give a buzz, email, e-mail, text, whatsapp, slack,
          dm, send an email to, send a text to, send a message to]
  handle: [empty the, empty a, empty my, empty his, empty her, empty all, empty out, empty it, empty them,
           empty those, empty these, shove, clean, wipe, tidy, tidy up, fix, repair, plug in, unplug, switch on, switch off, press, push, pull,
           lift, move the, move these, move those, move this, put away, hang up, sign, write, staple, pour, cook,
           wash, make me a cup, make a cup, make some tea, make some coffee, make tea, make coffee, refill, restock,
           replace the]

# words an errand's shapes consume (a verb of asking, a report, a visit, a look): never left unaccounted
shape_words: [ask, asking, asks, tell, telling, told, let, know, check, checking, look, looking, see, seeing, find,
              found, out, visit, go, going, come, coming, back, return, report, pop, nip, swing, head, round, around,
              over, along, into, in, to, by, for, from, with, whether, wether, if, so, not, "yes", "no", otherwise, then,
              after, that, first, next, each, every, all, everyone, everybody, anyone, anybody, someone, somebody,
              nobody, one, ones, whoever, who, whose, which, what, how, many, much, there, here, it, them, they, he,
              she, him, her, his, hers, their, me, my, i, you, your, we, us, our, please, thanks, thank, could, can,
              would, will, should, might, may, must, do, does, did, done, is, are, was, were, be, been, being, am,
              has, have, had, got, get, the, a, an, and, or, but, also, too, as, well, just, quickly, quick, again,
              way, when, while, once, still, want, wants, like, like, said, say, says, answer, answers, either,
              both, mind, possibly, maybe, okay, ok, right, hi, hey, hello, hiya, morning, um, uh, er, erm, oh, ah,
              this, these, those, at, "on", of, about, up, down, "off", let's, i'd, i'm, you're, he's, she's, they're,
              it's, there's, that's, what's, who's, don't, doesn't, didn't, isn't, aren't, can't, won't, wouldn't,
              haven't, hasn't, shouldn't, couldn't, ta, cheers, thx, go, robot, any, some, is, free, empty, missing,
              have, has, there, anyone's, anybody's, someone's, sure, find, give, shout, drop, stop, swing, wander,
              knock, try, same, question, between, number, numbers, total, totals, votes, tally, count, end, results,
              result, everything, which, where, people, person, room, rooms, building, floor, here, now, later,
              soon, straight, away, quick, bit, thing, things, things, kindly, also, plus, instead, actually, sorry,
              mean, wait, skip, except, leave, apart, those, them, myself, yourself, everyone's, hang, take, photo,
              photos, picture, pictures, pic, snap, photograph, both, walk, walking, wander, announce, aloud, loud,
              remind, inform, warn, currently, nip, pop]
