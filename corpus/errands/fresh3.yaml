# Errands (tuned part): 60 more of every kind, by a fourth author who had not read the builder.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: hey quick one, can u ask Lena if she's still ok to do the fire warden training on thurs? thx
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you still OK to do the fire warden training on Thursday?", ["yes", "no"]) -> "training/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, chatty, terse, typo]
- text: Could you ask Wei, sorry, I mean Sofia, whether she's booked the boardroom for Friday's client visit? If she hasn't, tell her not to worry, Hannah will sort it.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Have you booked the boardroom for Friday's client visit?", ["yes", "no"]) -> "boardroom/Sofia" then 3)
    ::V(3, if Is("boardroom/Sofia", "no") then 4 else 5)
    ::V(4, do Say("Don't worry, Hannah will sort it") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, self_correction, polite, several_sentences]
- text: Marco's office pls. Ask him does he want the window or the aisle seat for the Milan flight. Report back.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want the window or the aisle seat for the Milan flight?", ["window", "aisle"]) -> "seat/Marco" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Marco wants the {seat/Marco} seat") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, terse, several_sentences]
- text: So yeah, the fridge is being cleared out at 4 today and anything left in it gets binned. Can you let Hannah know? And Ben.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Say("The fridge is being cleared out at 4 today, and anything left in it gets binned") then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Say("The fridge is being cleared out at 4 today, and anything left in it gets binned") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, message, list, filler, british, several_sentences]
  note: The first sentence is the message itself, not an instruction; Hannah first, then Ben, as given.
- text: Can you find out if Jun's finished with the design lab printer? He's been on it all morning lol. If he has, tell Maya she can use it now.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Have you finished with the printer?", ["yes", "no"]) -> "printer/Jun" then 3)
    ::V(3, if Is("printer/Jun", "yes") then 4 else 5)
    ::V(4, do Say("Maya, you can use the printer now") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, design_lab, context, chatty, several_sentences]
  note: Maya is in the design lab with Jun, so there is no second Navigate.
- text: Is the kitchen empty? I need to take a call in there.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("person") -> "person/kitchen" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/kitchen", "no") then 5 else 7)
    ::V(5, do Say("The kitchen is empty") then 6)
    ::V(6, end)
    ::V(7, do Say("Someone is in the kitchen") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, context, several_sentences]
  note: 'A question to the robot: it goes, looks, comes back and answers.'
- text: The contractors want to see what state the workbench is in, could you snap a photo of it? It's in the robotics lab.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookAt("workbench") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, context, polite, several_sentences]
- text: How many of the meeting rooms are in use right now?
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("person") -> "person/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("person") -> "person/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("person") -> "person/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count person = yes} of the {count person} meeting rooms are in use") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, person, count, come_back, report, terse]
  note: 'A question to the robot about every meeting room: nearest first (4, 3, 1, 2), then home to answer.'
- text: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 1" then 9)
    ::V(9, do Navigate("office 12") then 10)
    ::V(10, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 12" then 11)
    ::V(11, do Navigate("office 11") then 12)
    ::V(12, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 11" then 13)
    ::V(13, do Navigate("office 10") then 14)
    ::V(14, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 10" then 15)
    ::V(15, do Navigate("office 9") then 16)
    ::V(16, do Ask("", "Have you seen a blue umbrella with white spots?", ["yes", "no"]) -> "umbrella/office 9" then 17)
    ::V(17, do Navigate("home") then 18)
    ::V(18, do Say("Seen the umbrella: {which umbrella = yes}") then 19)
    ::V(19, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, come_back, report, context, polite, several_sentences]
  note: 'The west offices (1 to 4 and 9 to 12, west of the lobby) in the nearest-first order of every office: 4, 3, 2, 1, 12, 11, 10, 9. "my umbrella" is said to them as "a blue umbrella with white spots".'
- text: Facilities are asking about the plants. Photo of the one in the lobby, then the one in Sofia's office, then the boardroom one please.
  program: |
    P(V(1, do Navigate("lobby") then 2),
    V(2, do LookAt("plant 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("Sofia's office") then 5)
    ::V(5, do LookAt("plant 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("boardroom") then 8)
    ::V(8, do LookAt("plant 4") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, end)
    ::nil)
  tags: [photo, list, things, context, terse, polite, several_sentences]
  note: A list in the order given (lobby, office 6, boardroom), not the nearest-first order of every plant.
- text: new carpet's gone down in the corridors, can u take a pic in every one so i can see it
  program: |
    P(V(1, do Navigate("west corridor") then 2),
    V(2, do Photo() then 3)
    ::V(3, do Navigate("north corridor") then 4)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("east corridor") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, photo, context, terse, typo]
  note: A photo of a place is just Photo() once there; corridors nearest first (west, north, east).
- text: anyone in either of the labs atm?
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("person") -> "person/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("person") -> "person/robotics lab" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each person}") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, lookfor, person, anyone_in, come_back, report, terse]
- text: Are there any first-aid kits in the store cupboards? Let me know.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/store cupboard 2" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("A first-aid kit in {which kit = yes}") then 7)
    ::V(7, do Say("I left out store cupboard 3: it is locked, and I can't open doors") then 8)
    ::V(8, end)
    ::nil)
  tags: [every, rooms, lookfor, locked, come_back, report, several_sentences]
  note: 'Every store cupboard it can get into; store cupboard 3 is locked, and the report says it was left out.'
- text: Ask each of the design lab lot if they want to be on the pub quiz team on Friday. Anyone who says yes, tell them the first round starts at 7.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want to be on the pub quiz team on Friday?", ["yes", "no"]) -> "quiz/Jun" then 3)
    ::V(3, if Is("quiz/Jun", "yes") then 4 else 5)
    ::V(4, do Say("The first round starts at 7") then 5)
    ::V(5, do Ask("Maya", "Do you want to be on the pub quiz team on Friday?", ["yes", "no"]) -> "quiz/Maya" then 6)
    ::V(6, if Is("quiz/Maya", "yes") then 7 else 8)
    ::V(7, do Say("The first round starts at 7") then 8)
    ::V(8, do Ask("Leo", "Do you want to be on the pub quiz team on Friday?", ["yes", "no"]) -> "quiz/Leo" then 9)
    ::V(9, if Is("quiz/Leo", "yes") then 10 else 11)
    ::V(10, do Say("The first round starts at 7") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, for_each_yes, message, british, several_sentences]
  note: '"the design lab lot" is everyone whose room is the design lab, in the world file''s order (Jun, Maya, Leo).'
- text: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Would you like tea, coffee or nothing?", ["tea", "coffee", "nothing"]) -> "drink/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("{count drink = tea} tea, {count drink = coffee} coffee and {count drink = nothing} nothing") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, whoever, choices, count, come_back, report, context, several_sentences]
  note: 'The teacher does the tea run; the robot only asks. Every office nearest first, asking whoever is in.'
- text: Can you ask Priya, Wei and Hannah if they're coming to Grace's leaving drinks on Friday and let me know who isn't
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Are you coming to Grace's leaving drinks on Friday?", ["yes", "no"]) -> "drinks/Priya" then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Ask("Wei", "Are you coming to Grace's leaving drinks on Friday?", ["yes", "no"]) -> "drinks/Wei" then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Ask("Hannah", "Are you coming to Grace's leaving drinks on Friday?", ["yes", "no"]) -> "drinks/Hannah" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Not coming: {which drinks = no}") then 9)
    ::V(9, end)
    ::nil)
  tags: [people, yes_no, list, come_back, report]
- text: Tom might be back today, not sure. Can you see if he's in his office, and if he is, ask him if he's signed off the budget? If he's not there ask Marco instead.
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do LookFor("person") -> "person/office 2" then 3)
    ::V(3, if Is("person/office 2", "yes") then 4 else 6)
    ::V(4, do Ask("Tom", "Have you signed off the budget?", ["yes", "no"]) -> "budget/Tom" then 5)
    ::V(5, end)
    ::V(6, do Navigate("Marco's office") then 7)
    ::V(7, do Ask("Marco", "Have you signed off the budget?", ["yes", "no"]) -> "budget/Marco" then 5)
    ::nil)
  tags: [mixed, people, anyone_in, lookfor, yes_no, if_so, if_not, away, context, several_sentences]
  note: 'Tom is away today, so the run takes the Marco branch. "ask Marco instead" is the same question, put to Marco.'
- text: Daniel's visitor has arrived. Go and tell him she's waiting on the sofa in the lobby, then come straight back here.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Say("Your visitor has arrived and is waiting on the sofa in the lobby") then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, end)
    ::nil)
  tags: [people, message, come_back, context, several_sentences]
  note: 'Come back with nothing to tell: Navigate home and no Say.'
- text: cna you go to offce 13 and see if the new guy is there yet, lmk
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Someone in office 13: {person/office 13}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, typo, terse]
  note: 'Whether "the new guy" is there is read as whether anyone is in office 13 (nobody works there).'
- text: 'Hannah''s got interviews this afternoon. Ask her which room she wants: meeting room 1, 2 or 3?'
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Which room do you want for your interviews: meeting room 1, 2 or 3?", ["meeting room 1", "meeting room 2", "meeting room 3"]) -> "room/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, context, several_sentences]
- text: Would you be a love and nip up to the design lab and ask Maya if she's got a spare HDMI cable? Cheers.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Have you got a spare HDMI cable?", ["yes", "no"]) -> "cable/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, design_lab, british, polite, chatty, several_sentences]
  note: Only asking; nobody asked the robot to bring the cable.
- text: is the toolbox still in the robot lab? if it is take a pic of it, if not come back and tell me
  program: |
    P(V(1, do Navigate("robot lab") then 2),
    V(2, do LookFor("toolbox") -> "toolbox/robotics lab" then 3)
    ::V(3, if Is("toolbox/robotics lab", "yes") then 4 else 6)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::V(6, do Navigate("home") then 7)
    ::V(7, do Say("The toolbox is not in the robotics lab") then 5)
    ::nil)
  tags: [mixed, lookfor, when_found, if_so, if_not, photo, come_back, report, terse]
  note: After a LookFor that found it, just Photo(). The key names the room by its name, not the alias used.
- text: Ask whoever's in the print room if they're nearly done, I've got a massive job to print.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do Ask("", "Are you nearly done?", ["yes", "no"]) -> "done/print room" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, whoever, yes_no, context]
- text: Morning! FYI the coffee machine's broken again, facilities already know. Anyway, can you ask Sofia if she still wants to do the 1:1 at 11?
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you still want to do the 1:1 at 11?", ["yes", "no"]) -> "meeting/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, chatty, several_sentences]
  note: The coffee machine sentence is context, not an instruction; nothing is reported.
- text: We've got visitors at 2 and I need someone to do the robot demo. Ask Wei and Daniel if either of them can, and tell me who can.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Can you do the robot demo for the visitors at 2?", ["yes", "no"]) -> "demo/Wei" then 3)
    ::V(3, do Navigate("Daniel's office") then 4)
    ::V(4, do Ask("Daniel", "Can you do the robot demo for the visitors at 2?", ["yes", "no"]) -> "demo/Daniel" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Can do the demo: {which demo = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, list, come_back, report, context, several_sentences]
- text: Check meeting room 2, no wait, meeting room 3 for the first aid kit, and if it's there take a photo of it.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 3" then 3)
    ::V(3, if Is("kit/meeting room 3", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, lookfor, when_found, if_so, photo, self_correction]
- text: ask priya if she's coming to the offsite next month - yes, no or maybe - and tell me
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Are you coming to the offsite next month?", ["yes", "no", "maybe"]) -> "offsite/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya: {offsite/Priya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, terse]
- text: Tom, Grace and Omar are all meant to be off today. Can you check their offices are empty and tell me if anyone's in?
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do LookFor("person") -> "person/office 2" then 3)
    ::V(3, do Navigate("Grace's office") then 4)
    ::V(4, do LookFor("person") -> "person/office 8" then 5)
    ::V(5, do Navigate("Omar's office") then 6)
    ::V(6, do LookFor("person") -> "person/office 9" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{each person}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, anyone_in, lookfor, list, people, come_back, away, context, several_sentences]
  note: 'Their offices in the order the people are named (Tom''s office 2, Grace''s office 8, Omar''s office 9).'
- text: grab a photo of whats on the whiteboard in meeting room 1 before the cleaners wipe it
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookAt("whiteboard 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, terse, typo, context]
  note: '"grab a photo" is taking a picture, not carrying anything.'
- text: Team day planning! Ask Jun and Maya whether they'd rather go bowling, karting or paintballing, then come back with the votes.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Would you rather go bowling, karting or paintballing?", ["bowling", "karting", "paintballing"]) -> "activity/Jun" then 3)
    ::V(3, do Ask("Maya", "Would you rather go bowling, karting or paintballing?", ["bowling", "karting", "paintballing"]) -> "activity/Maya" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("{count activity = bowling} bowling, {count activity = karting} karting and {count activity = paintballing} paintballing") then 6)
    ::V(6, end)
    ::nil)
  tags: [people, choices, design_lab, count, come_back, report, chatty, several_sentences]
- text: If the boardroom's empty, go and tell Priya she can have it now. Otherwise just come back.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, if Is("person/meeting room 4", "no") then 4 else 7)
    ::V(4, do Navigate("Priya's office") then 5)
    ::V(5, do Say("The boardroom is free, so you can have it now") then 6)
    ::V(6, end)
    ::V(7, do Navigate("home") then 6)
    ::nil)
  tags: [mixed, anyone_in, lookfor, if_so, otherwise, message, come_back, several_sentences]
  note: 'To know whether it is empty the robot has to look first; "otherwise just come back" is a Navigate home with no report.'
- text: Go to Ben. Ask him if he's done the holiday rota, and whether he wants me to print it. Tell me both answers when you're back.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Have you done the holiday rota?", ["yes", "no"]) -> "rota/Ben" then 3)
    ::V(3, do Ask("Ben", "Do you want the holiday rota printed?", ["yes", "no"]) -> "print/Ben" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Holiday rota done: {rota/Ben}. Wants it printed: {print/Ben}") then 6)
    ::V(6, end)
    ::nil)
  tags: [people, yes_no, come_back, report, terse, several_sentences]
  note: '"whether he wants me to print it" is asked of Ben as whether he wants the rota printed (by the teacher, not the robot).'
- text: Can you check with Lena if she's still good for the 4pm call with the client? Let me know either way, thanks!
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you still good for the 4pm call with the client?", ["yes", "no"]) -> "call/Lena" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Lena is still good for the 4pm call: {call/Lena}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, american, polite, several_sentences]
- text: 'Christmas party poll: ask Marco, Aisha, Priya and Wei if they want the Italian place or the Thai place, and tell me which one''s winning.'
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want the Italian place or the Thai place?", ["Italian", "Thai"]) -> "venue/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Do you want the Italian place or the Thai place?", ["Italian", "Thai"]) -> "venue/Aisha" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Do you want the Italian place or the Thai place?", ["Italian", "Thai"]) -> "venue/Priya" then 7)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Do you want the Italian place or the Thai place?", ["Italian", "Thai"]) -> "venue/Wei" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count venue = Italian} for the Italian place and {count venue = Thai} for the Thai place") then 11)
    ::V(11, end)
    ::nil)
  tags: [people, choices, list, count, come_back, report, british]
  note: '"which one''s winning" is reported as the two counts; the people in the order given.'
- text: ur battery's looking low, go to the charging dock
  program: |
    P(V(1, do Navigate("charging dock") then 2),
    V(2, end)
    ::nil)
  tags: [navigate, terse, context, typo]
- text: Take a picture of the doormat by the front door. Think someone's nicked it again.
  program: |
    P(V(1, do Navigate("doormat") then 2),
    V(2, do LookAt("doormat") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, things, context, british, several_sentences]
  note: 'No room is named, so the robot goes to the thing itself (it is in the lobby, by the front door).'
- text: 'Three things, in this order: take a photo of the whiteboard in meeting room 2, ask Daniel if he wants what''s on it kept, and then tell me what he said.'
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookAt("whiteboard 2") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("Daniel's office") then 5)
    ::V(5, do Ask("Daniel", "Do you want what's on the whiteboard in meeting room 2 kept?", ["yes", "no"]) -> "keep/Daniel" then 6)
    ::V(6, do Navigate("home") then 7)
    ::V(7, do Say("Daniel wants the whiteboard kept: {keep/Daniel}") then 8)
    ::V(8, end)
    ::nil)
  tags: [mixed, photo, people, yes_no, list, come_back, report]
- text: Go round all the meeting rooms and ask anyone in there if they've actually booked it. The booking system's been playing up.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do Ask("", "Have you booked this room?", ["yes", "no"]) -> "booked/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do Ask("", "Have you booked this room?", ["yes", "no"]) -> "booked/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do Ask("", "Have you booked this room?", ["yes", "no"]) -> "booked/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do Ask("", "Have you booked this room?", ["yes", "no"]) -> "booked/meeting room 2" then 9)
    ::V(9, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, context, british, several_sentences]
  note: 'Every meeting room nearest first (4, 3, 1, 2), asking whoever is there; nothing is reported.'
- text: Remind Omar his timesheet is two weeks overdue.
  program: |
    P(V(1, do Navigate("Omar's office") then 2),
    V(2, do Say("Your timesheet is two weeks overdue") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, away, terse]
  note: Omar is away today; the program is the same as for someone who is in.
- text: Ask Aisha and then Marco whether they've got any old monitors they want rid of. Whoever says yes, tell them to put them outside store cupboard 1 on Friday.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Have you got any old monitors you want rid of?", ["yes", "no"]) -> "monitors/Aisha" then 3)
    ::V(3, if Is("monitors/Aisha", "yes") then 4 else 5)
    ::V(4, do Say("Please put them outside store cupboard 1 on Friday") then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Have you got any old monitors you want rid of?", ["yes", "no"]) -> "monitors/Marco" then 7)
    ::V(7, if Is("monitors/Marco", "yes") then 8 else 9)
    ::V(8, do Say("Please put them outside store cupboard 1 on Friday") then 9)
    ::V(9, end)
    ::nil)
  tags: [people, yes_no, list, for_each_yes, message, british, several_sentences]
- text: Oh no, it's ten past already. Go and tell him his taxi's outside, quick!
  asks: Who should I tell? I don't know who 'him' is.
  about: which person 'him' is (nobody is named)
  tags: [people, ambiguous, pronoun, message, context, several_sentences]
- text: Can you ask Rachel in accounts whether she got my expenses form? She sits near the printer I think.
  asks: I don't know a Rachel in this building. Who is she, or who did you mean?
  about: who Rachel is (nobody of that name works here)
  tags: [people, ambiguous, unknown_person, context, polite, several_sentences]
- text: um go to the gym and see if anyones on the rowing machine
  asks: There's no gym in this building. Which room did you mean?
  about: which room 'the gym' is (the building has none)
  tags: [ambiguous, unknown_room, anyone_in, filler, typo, terse]
- text: Take a photo of the vending machine, I think it's eaten my pound coin.
  asks: I don't know of a vending machine in this building. Where is it?
  about: the vending machine (the building has none)
  tags: [ambiguous, unknown_thing, photo, british, context]
- text: The plant's looking really droopy, can you go and take a photo of it?
  asks: 'Which plant? There are four: in the lobby, meeting room 2, office 6 and the boardroom.'
  about: which plant (there are four)
  tags: [ambiguous, things, photo, polite]
- text: Ask them if they want pizza tonight, and tell me how many do.
  asks: Who should I ask? I don't know who 'them' is.
  about: who 'them' is (nobody is named)
  tags: [people, ambiguous, pronoun, count, report]
- text: Is there anyone in office 16?
  asks: There's no office 16; the offices are numbered 1 to 14. Which one did you mean?
  about: office 16 (no such room)
  tags: [ambiguous, unknown_room, anyone_in, terse]
- text: Go to Sofia and ask which one she wants.
  asks: Which one of what? What should Sofia choose between?
  about: the question and choices to put to Sofia
  tags: [people, ambiguous, choices, missing_question]
- text: Check the fire extinguisher's still there and send me a pic
  asks: Which fire extinguisher? There is one in each corridor (west, north and east). Or should I check all three?
  about: which fire extinguisher (there are three)
  tags: [ambiguous, things, photo, terse]
- text: Ask Ben and Hannah if they're coming and let me know.
  asks: Coming to what? What should I ask Ben and Hannah?
  about: what Ben and Hannah are coming to (the question is incomplete)
  tags: [people, ambiguous, missing_question, report]
- text: Can you see if the microwave in the kitchen is free? Need to heat up my lunch.
  asks: "I don't know of a microwave in the kitchen: there's a fridge, a counter, a coffee machine and a table. Did you mean one of those?"
  about: the microwave (the building has none)
  tags: [ambiguous, unknown_thing, context, several_sentences]
- text: Ask Priya and Aisha if they've seen the new rota, and if she hasn't, tell her it's pinned up in the kitchen.
  asks: "Who is 'she': Priya or Aisha? Or should I tell whichever of them hasn't seen it?"
  about: which of Priya and Aisha 'she' is
  tags: [people, ambiguous, pronoun, if_not, message]
- text: Can you take this parcel up to Wei? It's been sat at reception since Monday.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the parcel to Wei
  tags: [refused, carrying, people, british, context, several_sentences]
- text: Ask Hannah whether she fancies a cuppa, and if she does, make her one. Milk, no sugar.
  refuses: I have no arm, so I can't make or carry a tea
  what: making Hannah a tea
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Do you fancy a cup of tea?", ["yes", "no"]) -> "tea/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, if_so, british, several_sentences]
  note: The question on its own makes sense, so it is the program for the rest.
- text: Pop into the server room and check the lights on the rack are all green.
  refuses: The server room is locked, and I can't open doors
  what: checking the server rack in the server room
  tags: [refused, locked, british]
- text: Check store cupboard 3 for the stepladder, and if it's not there try store cupboard 1.
  refuses: Store cupboard 3 is locked, and I can't open doors
  what: looking in store cupboard 3
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, locked, lookfor, list, if_not]
  note: 'Unsure: store cupboard 3 cannot be looked in, so the rest is looking in store cupboard 1.'
- text: Someone's cut their finger in meeting room 1!! grab the first aid kit from the kitchen and bring it over
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing the first-aid kit from the kitchen to meeting room 1
  tags: [refused, carrying, context, typo]
  note: '"grab" here is picking the kit up and carrying it.'
- text: The courier's outside, can you open the front door for him?
  refuses: I have no arm, so I can't open doors
  what: opening the front door
  tags: [refused, door, context, polite]
- text: Could you water the plant in Sofia's office? It's looking a bit sad.
  refuses: I have no arm, so I can't carry water or water a plant
  what: watering the plant in office 6
  tags: [refused, carrying, polite, several_sentences]
- text: ask jun if he's done with the stepladder and if so take it back to store cupboard 1
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the step ladder back to store cupboard 1
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you done with the step ladder?", ["yes", "no"]) -> "ladder/Jun" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, if_so, design_lab, terse]
