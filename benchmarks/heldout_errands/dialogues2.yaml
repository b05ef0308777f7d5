# Errand dialogues (held out, never tuned on): 12 siblings of corpus/errands/dialogues2.yaml, by its author.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- name: the new logo, maya and jun
  turns:
  - Hey, head over to the design lab for me
  - ask Maya if she's got a minute to look at the new logo
  - same question for Jun
  - then come back and tell me what they both said
  - ok that's it, thanks!
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Have you got a minute to look at the new logo?", ["yes", "no"]) -> "logo/Maya" then 3)
    ::V(3, do Ask("Jun", "Have you got a minute to look at the new logo?", ["yes", "no"]) -> "logo/Jun" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Maya: {logo/Maya}; Jun: {logo/Jun}") then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, people, design_lab, yes_no, come_back, report, american, teacher_answers]
- name: blue mug, office 12
  turns:
  - go to office 12
  - ask whoevers there if theyve seen a blue mug
  - then come back n tell me
  - done
  program: |
    P(V(1, do Navigate("office 12") then 2),
    V(2, do Ask("", "Have you seen a blue mug?", ["yes", "no"]) -> "mug/office 12" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Whoever is in office 12 has seen a blue mug: {mug/office 12}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, whoever, yes_no, come_back, report, terse, typo, teacher_answers]
- name: tea or coffee, and two more after
  turns:
  - ask Priya if she wants tea or coffee
  - then come back and tell me
  - and ask Marco too
  - oh and Ben as well
  - that's all thanks
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Marco" then 5)
    ::V(5, do Navigate("Ben's office") then 6)
    ::V(6, do Ask("Ben", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Ben" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Priya would like {drink/Priya}, Marco {drink/Marco} and Ben {drink/Ben}") then 9)
    ::V(9, end)
    ::nil)
  tags: [dialogue, people, choices, add, list, come_back, report, terse]
- name: fire drill briefing, lena and office 13 added
  turns:
  - Can you ask Hannah if she's coming to the fire drill briefing at 2?
  - come back and let me know
  - Lena too
  - and whoever's in office 13, I think someone new started there
  - done
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Are you coming to the fire drill briefing at 2?", ["yes", "no"]) -> "briefing/Hannah" then 3)
    ::V(3, do Navigate("Lena's office") then 4)
    ::V(4, do Ask("Lena", "Are you coming to the fire drill briefing at 2?", ["yes", "no"]) -> "briefing/Lena" then 5)
    ::V(5, do Navigate("office 13") then 6)
    ::V(6, do Ask("", "Are you coming to the fire drill briefing at 2?", ["yes", "no"]) -> "briefing/office 13" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Hannah: {briefing/Hannah}; Lena: {briefing/Lena}; office 13: {briefing/office 13}") then 9)
    ::V(9, end)
    ::nil)
  tags: [dialogue, people, whoever, yes_no, add, list, come_back, report, context]
- name: pub quiz, and the laptop if she's coming
  turns:
  - ask Sofia if she fancies the pub quiz on Friday
  - tell me when you're back
  - oh and if she says yes, ask her if she can bring her laptop for the scoring
  - that's it
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you fancy the pub quiz on Friday?", ["yes", "no"]) -> "quiz/Sofia" then 3)
    ::V(3, if Is("quiz/Sofia", "yes") then 4 else 8)
    ::V(4, do Ask("Sofia", "Can you bring your laptop for the scoring?", ["yes", "no"]) -> "laptop/Sofia" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Sofia is coming to the pub quiz. She can bring her laptop: {laptop/Sofia}") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Sofia: {quiz/Sofia} to the pub quiz") then 7)
    ::nil)
  tags: [dialogue, people, yes_no, if_so, come_back, report, british, teacher_answers]
- name: black umbrella, east offices but not 6
  turns:
  - Could you ask whoever's in each of the east offices if they've seen a black umbrella? Mine's gone walkabout.
  - skip office 6, Sofia's on a call
  - and then tell me who's seen it
  - that's it
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Have you seen a black umbrella?", ["yes", "no"]) -> "umbrella/office 5" then 3)
    ::V(3, do Navigate("office 7") then 4)
    ::V(4, do Ask("", "Have you seen a black umbrella?", ["yes", "no"]) -> "umbrella/office 7" then 5)
    ::V(5, do Navigate("office 8") then 6)
    ::V(6, do Ask("", "Have you seen a black umbrella?", ["yes", "no"]) -> "umbrella/office 8" then 7)
    ::V(7, do Navigate("office 13") then 8)
    ::V(8, do Ask("", "Have you seen a black umbrella?", ["yes", "no"]) -> "umbrella/office 13" then 9)
    ::V(9, do Navigate("office 14") then 10)
    ::V(10, do Ask("", "Have you seen a black umbrella?", ["yes", "no"]) -> "umbrella/office 14" then 11)
    ::V(11, do Navigate("home") then 12)
    ::V(12, do Say("Seen a black umbrella: {which umbrella = yes}") then 13)
    ::V(13, end)
    ::nil)
  tags: [dialogue, every, rooms, whoever, yes_no, edit, come_back, report, british, context, polite, teacher_answers]
- name: which meeting room for the 2 o'clock
  turns:
  - can you check the meeting room's free for my 2 o'clock
  - sorry, meeting room 2
  - then come back and tell me
  - cheers
  asks:
  - turn: 1
    about: which meeting room (there are four)
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookFor("person") -> "person/meeting room 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/meeting room 2", "no") then 5 else 7)
    ::V(5, do Say("Meeting room 2 is free") then 6)
    ::V(6, end)
    ::V(7, do Say("Someone is in meeting room 2") then 6)
    ::nil)
  tags: [dialogue, ambiguous, answer, anyone_in, lookfor, come_back, report, british]
- name: jun's sandwich, no bringing
  turns:
  - ask Jun if he wants a sandwich from the deli
  - if he does, bring it up to him
  - ok no worries, just come back and tell me what he said
  - that's all
  refuses:
  - turn: 2
    what: bringing Jun a sandwich (no arm)
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want a sandwich from the deli?", ["yes", "no"]) -> "sandwich/Jun" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Jun wants a sandwich from the deli: {sandwich/Jun}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, refused, carrying, people, design_lab, yes_no, come_back, report, american, teacher_answers]
- name: tea round numbers
  turns:
  - I'm doing the tea round in a bit
  - can you ask Priya, Aisha and Wei whether they want tea or coffee
  - then come back and tell me how many teas and how many coffees
  - that's all
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Aisha" then 5)
    ::V(5, do Navigate("Wei's office") then 6)
    ::V(6, do Ask("Wei", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Wei" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count drink = tea} tea and {count drink = coffee} coffee") then 9)
    ::V(9, end)
    ::nil)
  tags: [dialogue, context, people, choices, list, count, come_back, report, british]
- name: first-aid kits, how many and which missing
  turns:
  - Check the kitchen, the lobby and the design lab for a first-aid kit
  - and come back and tell me how many you found
  - oh and which ones were missing one
  - that's it
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, do Navigate("lobby") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/lobby" then 5)
    ::V(5, do Navigate("design lab") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/design lab" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("I found {count kit = yes} first-aid kits") then 9)
    ::V(9, do Say("Missing from: {which kit = no}") then 10)
    ::V(10, end)
    ::nil)
  tags: [dialogue, list, lookfor, count, add, come_back, report]
- name: who's in on the west side, not office 2
  turns:
  - can u go round all the offices on the west side and check if anyone's in
  - leave out office 2, Tom's on holiday
  - then come back and tell me which ones are empty
  - that's it
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do LookFor("person") -> "in/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do LookFor("person") -> "in/office 3" then 5)
    ::V(5, do Navigate("office 1") then 6)
    ::V(6, do LookFor("person") -> "in/office 1" then 7)
    ::V(7, do Navigate("office 12") then 8)
    ::V(8, do LookFor("person") -> "in/office 12" then 9)
    ::V(9, do Navigate("office 11") then 10)
    ::V(10, do LookFor("person") -> "in/office 11" then 11)
    ::V(11, do Navigate("office 10") then 12)
    ::V(12, do LookFor("person") -> "in/office 10" then 13)
    ::V(13, do Navigate("office 9") then 14)
    ::V(14, do LookFor("person") -> "in/office 9" then 15)
    ::V(15, do Navigate("home") then 16)
    ::V(16, do Say("Empty: {which in = no}") then 17)
    ::V(17, end)
    ::nil)
  tags: [dialogue, every, rooms, lookfor, person, edit, come_back, report, typo, context]
- name: toolbox, robotics lab or cupboard 2
  turns:
  - where's the toolbox got to? have a look in the robotics lab for it
  - if it's not there try store cupboard 2
  - when you find it come back and tell me where it is
  - cheers
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("toolbox") -> "toolbox/robotics lab" then 3)
    ::V(3, if Is("toolbox/robotics lab", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("The toolbox is in the robotics lab") then 6)
    ::V(6, end)
    ::V(7, do Navigate("store cupboard 2") then 8)
    ::V(8, do LookFor("toolbox") -> "toolbox/store cupboard 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("toolbox/store cupboard 2", "yes") then 11 else 12)
    ::V(11, do Say("The toolbox is in store cupboard 2") then 6)
    ::V(12, do Say("I could not find the toolbox") then 6)
    ::nil)
  tags: [dialogue, when_found, lookfor, if_not, come_back, report]
