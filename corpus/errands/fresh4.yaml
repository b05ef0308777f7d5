# Errands (tuned part): 60 more of every kind, by a fifth author who had not read the builder.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: can u ask daniel if hes still ok to do the fire drill walkthrough tmrw
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Are you still OK to do the fire drill walkthrough tomorrow?", ["yes", "no"]) -> "walkthrough/Daniel" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, text_speak, typo, terse]
- text: Hiya! Would you mind nipping up to Lena's office and asking whether she's booked the boardroom for Thursday's client call? Cheers.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you booked the boardroom for Thursday's client call?", ["yes", "no"]) -> "boardroom/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, polite, british, chatty, teacher_answers, several_sentences]
- text: Could you ask Marco whether he'd like a window or an aisle seat on the train to Leeds on Friday? I'm booking the tickets now.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Would you like a window or an aisle seat on the train to Leeds on Friday?", ["window", "aisle"]) -> "seat/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, polite, context, british, teacher_answers, several_sentences]
- text: Ask Lena if she's done with the laminator. If she has, tell her Ben's waiting to use it.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you done with the laminator?", ["yes", "no"]) -> "laminator/Lena" then 3)
    ::V(3, if Is("laminator/Lena", "yes") then 4 else 5)
    ::V(4, do Say("Ben is waiting to use the laminator") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, teacher_answers, several_sentences]
- text: Tell Daniel his 11 o'clock with the auditors is cancelled.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Say("Your 11 o'clock with the auditors is cancelled") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message]
- text: Could you snap a photo of the whiteboard in meeting room 1 before the cleaners wipe it?
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookAt("whiteboard 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, polite, context]
  note: 'The whiteboard is named by its room: go to the room, then LookAt the whiteboard and take the photo.'
- text: Ask him if the 3 o'clock's still on.
  asks: Who should I ask? I don't know who 'him' is.
  about: which person 'him' is
  tags: [people, ambiguous, pronoun]
- text: find out from Jun if he'd prefer tuesday or thursday for the design review
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Would you prefer Tuesday or Thursday for the design review?", ["Tuesday", "Thursday"]) -> "day/Jun" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab, terse]
- text: Check the lobby, meeting room 2 and then meeting room 4 for a first aid kit, and tell me which don't have one.
  program: |
    P(V(1, do Navigate("lobby") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/lobby" then 3)
    ::V(3, do Navigate("meeting room 2") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 2" then 5)
    ::V(5, do Navigate("meeting room 4") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/meeting room 4" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("No first-aid kit in {which kit = no}") then 9)
    ::V(9, end)
    ::nil)
  tags: [list, rooms, lookfor, come_back, report]
  note: A list in the order given, not the nearest-first order.
- text: pls let Priya, Wei and Hannah know the fire alarm test is at 11 today
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Say("The fire alarm test is at 11 today") then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Say("The fire alarm test is at 11 today") then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Say("The fire alarm test is at 11 today") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, message, list, text_speak, terse]
- text: Check every meeting room still has its table and tell me if any are missing one, stuff keeps walking off round here.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("table") -> "table/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("table") -> "table/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("table") -> "table/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("table") -> "table/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("No table in {which table = no}") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, come_back, report, context, british]
- text: Pop in on Aisha and ask if she's coming to the pub quiz tonight; if she is, tell her we're meeting in the lobby at 6, otherwise just say no worries.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Are you coming to the pub quiz tonight?", ["yes", "no"]) -> "quiz/Aisha" then 3)
    ::V(3, if Is("quiz/Aisha", "yes") then 4 else 6)
    ::V(4, do Say("We're meeting in the lobby at 6") then 5)
    ::V(5, end)
    ::V(6, do Say("No worries") then 5)
    ::nil)
  tags: [people, yes_no, if_so, otherwise, message, british, teacher_answers]
- text: fetch me a glass of water pls
  refuses: I have no arm, so I can't carry or pick up things
  what: fetching a glass of water
  tags: [refused, carrying, terse, text_speak]
- text: Go to office 7, then office 5, then office 3 and ask whoever's in if they've seen a black laptop bag.
  program: |
    P(V(1, do Navigate("office 7") then 2),
    V(2, do Ask("", "Have you seen a black laptop bag?", ["yes", "no"]) -> "bag/office 7" then 3)
    ::V(3, do Navigate("office 5") then 4)
    ::V(4, do Ask("", "Have you seen a black laptop bag?", ["yes", "no"]) -> "bag/office 5" then 5)
    ::V(5, do Navigate("office 3") then 6)
    ::V(6, do Ask("", "Have you seen a black laptop bag?", ["yes", "no"]) -> "bag/office 3" then 7)
    ::V(7, end)
    ::nil)
  tags: [list, rooms, whoever, yes_no, teacher_answers]
- text: pop into the kitchen and take a pic of the coffee machine pls, someone said its leaking
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookAt("coffee machine") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, text_speak, typo, context, british]
- text: Check with Marco whether he's driving to the offsite tomorrow. If yes, ask if he's got room for two more. If no, never mind.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you driving to the offsite tomorrow?", ["yes", "no"]) -> "driving/Marco" then 3)
    ::V(3, if Is("driving/Marco", "yes") then 4 else 5)
    ::V(4, do Ask("Marco", "Have you got room for two more?", ["yes", "no"]) -> "room/Marco" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, teacher_answers, several_sentences]
  note: '''If no, never mind'': nothing to do on the other branch.'
- text: 'Look for the step ladder: try store cupboard 2 first, then store cupboard 1. When you find it, take a photo, and then come back.'
  program: |
    P(V(1, do Navigate("store cupboard 2") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 2" then 3)
    ::V(3, if Is("ladder/store cupboard 2", "yes") then 4 else 7)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, end)
    ::V(7, do Navigate("store cupboard 1") then 8)
    ::V(8, do LookFor("ladder") -> "ladder/store cupboard 1" then 9)
    ::V(9, if Is("ladder/store cupboard 1", "yes") then 10 else 5)
    ::V(10, do Photo() then 5)
    ::nil)
  tags: [when_found, list, lookfor, photo, come_back, several_sentences]
  note: The order the person gives; the photo straight after the LookFor that found it; back home either way.
- text: Ask Sofia, then Wei, then Priya whether they're coming to the all-hands on Monday.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Are you coming to the all-hands on Monday?", ["yes", "no"]) -> "all-hands/Sofia" then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Ask("Wei", "Are you coming to the all-hands on Monday?", ["yes", "no"]) -> "all-hands/Wei" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Are you coming to the all-hands on Monday?", ["yes", "no"]) -> "all-hands/Priya" then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, list, teacher_answers]
- text: Can you bring the first-aid kit from the kitchen to meeting room 2? Someone's cut their finger.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing the first-aid kit to meeting room 2
  tags: [refused, carrying, context, polite, several_sentences]
- text: Go round offices 10, 11 and 12 and ask whoever's there if they'll bake something for the charity sale. How many said yes?
  program: |
    P(V(1, do Navigate("office 10") then 2),
    V(2, do Ask("", "Will you bake something for the charity sale?", ["yes", "no"]) -> "bake/office 10" then 3)
    ::V(3, do Navigate("office 11") then 4)
    ::V(4, do Ask("", "Will you bake something for the charity sale?", ["yes", "no"]) -> "bake/office 11" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do Ask("", "Will you bake something for the charity sale?", ["yes", "no"]) -> "bake/office 12" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count bake = yes} said yes") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, list, rooms, whoever, yes_no, come_back, teacher_answers, several_sentences]
- text: Check office 15 for a first-aid kit.
  asks: 'There is no office 15 here: the offices are 1 to 14. Which office did you mean?'
  about: which office (there is no office 15)
  tags: [lookfor, ambiguous, unknown_room, terse]
- text: tell wei his parcels arrived
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Say("Your parcels have arrived") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, terse]
- text: Can you check whether the kitchen's empty? I want to run a quick stand-up in there.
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
- text: I need a first-aid kit. Check the boardroom, and if there isn't one there, meeting room 3. When you find one, come back and tell me where it is.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 4" then 3)
    ::V(3, if Is("kit/meeting room 4", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("There is a first-aid kit in the boardroom") then 6)
    ::V(6, end)
    ::V(7, do Navigate("meeting room 3") then 8)
    ::V(8, do LookFor("first-aid kit") -> "kit/meeting room 3" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("kit/meeting room 3", "yes") then 11 else 12)
    ::V(11, do Say("There is a first-aid kit in meeting room 3") then 6)
    ::V(12, do Say("I could not find a first-aid kit in the boardroom or meeting room 3") then 6)
    ::nil)
  tags: [when_found, list, lookfor, if_not, come_back, report, several_sentences]
- text: 'Ask Sofia how she takes her coffee: black, with milk, or with oat milk?'
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "How do you take your coffee: black, with milk, or with oat milk?", ["black", "with milk", "with oat milk"]) -> "coffee/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, teacher_answers]
  note: 'Sofia''s ''coffee'' answer is yes, which is not a choice: the teacher is asked.'
- text: Look in all the store cupboards for a first-aid kit, and report back which have one.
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
  tags: [every, rooms, lookfor, locked, come_back, report]
  note: 'Store cupboard 3 is locked: every store cupboard the robot can get into, and it says so in its report.'
- text: Take a picture of every table in the building, the facilities team want to see what state they're in.
  program: |
    P(V(1, do Navigate("kitchen table") then 2),
    V(2, do LookAt("kitchen table") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting table 1") then 5)
    ::V(5, do LookAt("meeting table 1") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("boardroom table") then 8)
    ::V(8, do LookAt("boardroom table") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("meeting table 3") then 11)
    ::V(11, do LookAt("meeting table 3") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("design table") then 14)
    ::V(14, do LookAt("design table") then 15)
    ::V(15, do Photo() then 16)
    ::V(16, do Navigate("meeting table 2") then 17)
    ::V(17, do LookAt("meeting table 2") then 18)
    ::V(18, do Photo() then 19)
    ::V(19, end)
    ::nil)
  tags: [every, things, photo, context, british]
  note: Every thing of the kind table, nearest first (desks are their own kind).
- text: Ask Wei if he's free at 4. If not, ask whether half 4 works instead. Let me know.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you free at 4?", ["yes", "no"]) -> "free/Wei" then 3)
    ::V(3, if Is("free/Wei", "no") then 4 else 8)
    ::V(4, do Ask("Wei", "Does half 4 work instead?", ["yes", "no"]) -> "instead/Wei" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Wei is not free at 4. Half 4 instead: {instead/Wei}") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Wei said {free/Wei} to 4 o'clock") then 7)
    ::nil)
  tags: [people, yes_no, if_not, come_back, report, british, teacher_answers, several_sentences]
  note: The second answer exists only when he said no, so each branch comes back and reports on its own.
- text: Is Tom in today? Have a look in his office.
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do LookFor("person") -> "person/office 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/office 2", "yes") then 5 else 7)
    ::V(5, do Say("Someone is in Tom's office") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in Tom's office") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, people, come_back, several_sentences]
  note: 'A question to the robot: it looks in his office (office 2), comes back and answers.'
- text: Take a photo of the whiteboard.
  asks: Which whiteboard? There is one in each meeting room (meeting rooms 1 to 4).
  about: which whiteboard (there are four)
  tags: [photo, ambiguous, things, terse]
- text: OK so we're trying to work out how many people actually use the kitchen at lunchtime. Could you go round every office on the east side and ask whoever's there if they eat lunch in the kitchen? Then come back and tell me how many said yes and how many said no. Thanks a million.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Do you eat lunch in the kitchen?", ["yes", "no"]) -> "kitchen/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do Ask("", "Do you eat lunch in the kitchen?", ["yes", "no"]) -> "kitchen/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do Ask("", "Do you eat lunch in the kitchen?", ["yes", "no"]) -> "kitchen/office 7" then 7)
    ::V(7, do Navigate("office 8") then 8)
    ::V(8, do Ask("", "Do you eat lunch in the kitchen?", ["yes", "no"]) -> "kitchen/office 8" then 9)
    ::V(9, do Navigate("office 13") then 10)
    ::V(10, do Ask("", "Do you eat lunch in the kitchen?", ["yes", "no"]) -> "kitchen/office 13" then 11)
    ::V(11, do Navigate("office 14") then 12)
    ::V(12, do Ask("", "Do you eat lunch in the kitchen?", ["yes", "no"]) -> "kitchen/office 14" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("{count kitchen = yes} said yes and {count kitchen = no} said no") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, count, come_back, report, context, chatty, polite, several_sentences]
  note: 'The east side: offices 5 to 8, 13 and 14, in the nearest-first order of every office.'
- text: Go to the boardroom and photograph the whiteboard, then do the same in meeting room 3.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookAt("whiteboard 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 3") then 5)
    ::V(5, do LookAt("whiteboard 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, end)
    ::nil)
  tags: [photo, list, rooms]
- text: Ask Lena if she fancies a biscuit and if she does, grab her one from the kitchen.
  refuses: I have no arm, so I can't carry or pick up things
  what: grabbing Lena a biscuit
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Do you fancy a biscuit?", ["yes", "no"]) -> "biscuit/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, if_so, british]
  note: The question makes sense on its own; the fetching is left out.
- text: Ask everyone in the design lab if they can make the user testing session on Friday. Anyone who says no, tell them the recording will be shared afterwards.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Can you make the user testing session on Friday?", ["yes", "no"]) -> "testing/Jun" then 3)
    ::V(3, if Is("testing/Jun", "no") then 4 else 5)
    ::V(4, do Say("The recording will be shared afterwards") then 5)
    ::V(5, do Ask("Maya", "Can you make the user testing session on Friday?", ["yes", "no"]) -> "testing/Maya" then 6)
    ::V(6, if Is("testing/Maya", "no") then 7 else 8)
    ::V(7, do Say("The recording will be shared afterwards") then 8)
    ::V(8, do Ask("Leo", "Can you make the user testing session on Friday?", ["yes", "no"]) -> "testing/Leo" then 9)
    ::V(9, if Is("testing/Leo", "no") then 10 else 11)
    ::V(10, do Say("The recording will be shared afterwards") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, if_not, for_each, teacher_answers, several_sentences]
  note: One If after each person's question; Leo is away ('not here'), so he is told nothing.
- text: Tell Ben his visitor's waiting in reception. Thanks!
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Say("Your visitor is waiting in reception") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, polite, several_sentences]
- text: Go through the meeting rooms one by one until you find an empty one, then come back and tell me which it is.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, if Is("person/meeting room 4", "no") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Meeting room 4 is empty") then 6)
    ::V(6, end)
    ::V(7, do Navigate("meeting room 3") then 8)
    ::V(8, do LookFor("person") -> "person/meeting room 3" then 9)
    ::V(9, if Is("person/meeting room 3", "no") then 10 else 12)
    ::V(10, do Navigate("home") then 11)
    ::V(11, do Say("Meeting room 3 is empty") then 6)
    ::V(12, do Navigate("meeting room 1") then 13)
    ::V(13, do LookFor("person") -> "person/meeting room 1" then 14)
    ::V(14, if Is("person/meeting room 1", "no") then 15 else 17)
    ::V(15, do Navigate("home") then 16)
    ::V(16, do Say("Meeting room 1 is empty") then 6)
    ::V(17, do Navigate("meeting room 2") then 18)
    ::V(18, do LookFor("person") -> "person/meeting room 2" then 19)
    ::V(19, do Navigate("home") then 20)
    ::V(20, if Is("person/meeting room 2", "no") then 21 else 22)
    ::V(21, do Say("Meeting room 2 is empty") then 6)
    ::V(22, do Say("None of the meeting rooms is empty") then 6)
    ::nil)
  tags: [when_found, every, rooms, lookfor, person, come_back, report]
  note: '''Until you find'' stops at the first empty one; the meeting rooms in the nearest-first order (4, 3, 1, 2).'
- text: So Aisha's organising the summer party. Could you ask her whether it's Friday the 12th or Saturday the 13th, and then tell Lena whichever she says? Lena's doing the invitations.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Is the summer party on Friday the 12th or Saturday the 13th?", ["Friday the 12th", "Saturday the 13th"]) -> "date/Aisha" then 3)
    ::V(3, do Navigate("Lena's office") then 4)
    ::V(4, do Say("The summer party is on {date/Aisha}") then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, people, choices, message, context, polite, teacher_answers, several_sentences]
- text: Check the server room's empty and then tell me.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room
  tags: [refused, locked, anyone_in, several_sentences]
- text: um so could you check with Maya whether the new monitors have arrived yet? she's in the design lab i think
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Have the new monitors arrived yet?", ["yes", "no"]) -> "monitors/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, design_lab, filler, context, teacher_answers, several_sentences]
- text: Visit meeting room 3, then the design lab, then the robotics lab, and see if there's anyone in each. Report back.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("person") -> "person/meeting room 3" then 3)
    ::V(3, do Navigate("design lab") then 4)
    ::V(4, do LookFor("person") -> "person/design lab" then 5)
    ::V(5, do Navigate("robotics lab") then 6)
    ::V(6, do LookFor("person") -> "person/robotics lab" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Someone in {which person = yes}; nobody in {which person = no}") then 9)
    ::V(9, end)
    ::nil)
  tags: [list, rooms, lookfor, anyone_in, come_back, report, several_sentences]
- text: Find out from Marco and Sofia whether they've sent in their expense claims, then come and tell me.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Have you sent in your expense claims?", ["yes", "no"]) -> "expenses/Marco" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Have you sent in your expense claims?", ["yes", "no"]) -> "expenses/Sofia" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each expenses}") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, list, come_back, report, teacher_answers]
- text: Hey! Awesome job yesterday btw. Could you swing by Sofia's office and ask her if she's gotten the updated floor plan? If she hasn't, tell her it'll be emailed over this afternoon.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Have you gotten the updated floor plan?", ["yes", "no"]) -> "plan/Sofia" then 3)
    ::V(3, if Is("plan/Sofia", "no") then 4 else 5)
    ::V(4, do Say("The updated floor plan will be emailed over this afternoon") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, american, chatty, context, text_speak, teacher_answers, several_sentences]
- text: Take a pic of the plant in the boardroom, it's looking a bit sad.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookAt("plant 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, context, text_speak]
  note: 'The plant is named by its room: go to the room, then LookAt the plant (plant 4) and take the photo.'
- text: Check store cupboard 3 and then the print room for the shredder, let me know where it is.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: store cupboard 3
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("shredder") -> "shredder/print room" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("The shredder in the print room: {shredder/print room}") then 5)
    ::V(5, end)
    ::nil)
  tags: [refused, locked, list, lookfor, come_back, report]
  note: The print room part makes sense on its own.
- text: 'First Ben, then Lena: ask each of them whether they want fruit, crisps or chocolate for this afternoon, and come back and tell me what each said.'
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Do you want fruit, crisps or chocolate for this afternoon?", ["fruit", "crisps", "chocolate"]) -> "snack/Ben" then 3)
    ::V(3, do Navigate("Lena's office") then 4)
    ::V(4, do Ask("Lena", "Do you want fruit, crisps or chocolate for this afternoon?", ["fruit", "crisps", "chocolate"]) -> "snack/Lena" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each snack}") then 7)
    ::V(7, end)
    ::nil)
  tags: [list, people, choices, come_back, report, teacher_answers]
- text: is there a first aid kit in the design lab
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/design lab" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("kit/design lab", "yes") then 5 else 7)
    ::V(5, do Say("There is a first-aid kit in the design lab") then 6)
    ::V(6, end)
    ::V(7, do Say("There is no first-aid kit in the design lab") then 6)
    ::nil)
  tags: [report, lookfor, come_back, terse]
  note: 'A question to the robot: it goes, looks, comes back and answers.'
- text: Ask Daniel, then Sofia, then Wei if they can help move desks on Saturday. Wait, Sofia's off this week. Just Daniel and Wei then.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Can you help move desks on Saturday?", ["yes", "no"]) -> "desks/Daniel" then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Ask("Wei", "Can you help move desks on Saturday?", ["yes", "no"]) -> "desks/Wei" then 5)
    ::V(5, end)
    ::nil)
  tags: [list, people, yes_no, self_correction, context, teacher_answers, several_sentences]
- text: The fire drill is at 2 today, fyi. Can you ask Hannah and Jun whether they've got their fire warden vests? If either of them hasn't, tell them there are spares at reception.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Have you got your fire warden vest?", ["yes", "no"]) -> "vest/Hannah" then 3)
    ::V(3, if Is("vest/Hannah", "no") then 4 else 5)
    ::V(4, do Say("There are spare fire warden vests at reception") then 5)
    ::V(5, do Navigate("design lab") then 6)
    ::V(6, do Ask("Jun", "Have you got your fire warden vest?", ["yes", "no"]) -> "vest/Jun" then 7)
    ::V(7, if Is("vest/Jun", "no") then 8 else 9)
    ::V(8, do Say("There are spare fire warden vests at reception") then 9)
    ::V(9, end)
    ::nil)
  tags: [mixed, people, yes_no, if_not, for_each, message, design_lab, context, text_speak, teacher_answers, several_sentences]
  note: The first sentence is context, not an instruction; one If after each person's question.
- text: Take the post up to the design lab and let Maya know it's there.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the post up (and so telling Maya it's there)
  tags: [refused, carrying, design_lab, message]
  note: 'Telling Maya the post is there makes no sense without taking it: no program.'
- text: Would you ask Daniel how he takes his tea - milk, sugar, or both?
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "How do you take your tea: milk, sugar, or both?", ["milk", "sugar", "both"]) -> "tea/Daniel" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, polite, teacher_answers]
  note: 'Daniel''s ''tea'' answer is coffee, which is not a choice: the teacher is asked.'
- text: Have a look in meeting room 2; if anyone's in there, tell them the room is booked from 2 o'clock.
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookFor("person") -> "person/meeting room 2" then 3)
    ::V(3, if Is("person/meeting room 2", "yes") then 4 else 5)
    ::V(4, do Say("This room is booked from 2 o'clock") then 5)
    ::V(5, end)
    ::nil)
  tags: [anyone_in, lookfor, whoever, if_so, message]
- text: Morning! Right, a few things before the board meeting. First have a look in the boardroom and check there's nobody in there. Then go and ask Marco whether he's printed the agenda, and ask Priya if she wants tea or coffee during the meeting. Come back and tell me all of that.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Have you printed the agenda?", ["yes", "no"]) -> "agenda/Marco" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Would you like tea or coffee during the meeting?", ["tea", "coffee"]) -> "drink/Priya" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Anyone in the boardroom: {person/meeting room 4}. Marco has printed the agenda: {agenda/Marco}. Priya would like {drink/Priya}") then 9)
    ::V(9, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, people, yes_no, choices, come_back, report, chatty, filler, british, teacher_answers, several_sentences]
- text: anyone in the meeting room?
  asks: Which meeting room? There are four (meeting rooms 1 to 4). Or should I check every one?
  about: which meeting room (there are four)
  tags: [anyone_in, ambiguous, rooms, terse]
- text: The cleaners say some of the desks are a right mess. Take a photo of every desk on the west side so I can see for myself.
  program: |
    P(V(1, do Navigate("desk 4") then 2),
    V(2, do LookAt("desk 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("desk 3") then 5)
    ::V(5, do LookAt("desk 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("desk 2") then 8)
    ::V(8, do LookAt("desk 2") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("desk 1") then 11)
    ::V(11, do LookAt("desk 1") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("desk 12") then 14)
    ::V(14, do LookAt("desk 12") then 15)
    ::V(15, do Photo() then 16)
    ::V(16, do Navigate("desk 11") then 17)
    ::V(17, do LookAt("desk 11") then 18)
    ::V(18, do Photo() then 19)
    ::V(19, do Navigate("desk 10") then 20)
    ::V(20, do LookAt("desk 10") then 21)
    ::V(21, do Photo() then 22)
    ::V(22, do Navigate("desk 9") then 23)
    ::V(23, do LookAt("desk 9") then 24)
    ::V(24, do Photo() then 25)
    ::V(25, end)
    ::nil)
  tags: [every, things, photo, context, british, several_sentences]
  note: 'The west side: the desks of offices 1 to 4 and 9 to 12 (west of the lobby), in the nearest-first order of every desk.'
- text: ask sofia if she wants to join the 5-a-side team and if she says yes tell her the first game is monday at 6
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want to join the 5-a-side team?", ["yes", "no"]) -> "team/Sofia" then 3)
    ::V(3, if Is("team/Sofia", "yes") then 4 else 5)
    ::V(4, do Say("The first game is Monday at 6") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, british, terse, teacher_answers]
- text: Go to the gym and see if Marco's there.
  asks: There is no gym in this building. Where did you mean, or should I look in Marco's office?
  about: which room 'the gym' is (there is none)
  tags: [anyone_in, ambiguous, unknown_room, people]
- text: The spare chairs are in one of the store cupboards, not sure which. Find them and take a picture when you do.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("chairs") -> "chairs/store cupboard 1" then 3)
    ::V(3, if Is("chairs/store cupboard 1", "yes") then 4 else 6)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::V(6, do Navigate("store cupboard 2") then 7)
    ::V(7, do LookFor("chairs") -> "chairs/store cupboard 2" then 8)
    ::V(8, if Is("chairs/store cupboard 2", "yes") then 9 else 5)
    ::V(9, do Photo() then 5)
    ::nil)
  tags: [when_found, every, rooms, lookfor, photo, locked, context, several_sentences]
  note: The store cupboards it can get into, nearest first (3 is locked, said when the task is built); no report was asked for.
- text: Photograph the server rack for the IT audit, ta.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room to photograph the server rack
  tags: [refused, locked, photo, british, terse]
- text: wud u ask Lena if she wants the 9.15 or the 9.45 train tmrw
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Do you want the 9.15 or the 9.45 train tomorrow?", ["9.15", "9.45"]) -> "train/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, text_speak, typo, terse, teacher_answers]
- text: Nip over to Daniel and ask him, then let me know.
  asks: What should I ask Daniel?
  about: the question to put to Daniel
  tags: [people, ambiguous, missing_question, come_back, british]
