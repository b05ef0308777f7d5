# Errands, held-out part: scored, never tuned on. All kinds of errand, none a near-copy of a tuned one.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Nip up to Lena's and find out if she's signed up for the quiz night. Cheers.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you signed up for the quiz night?", ["yes", "no"]) -> "quiz/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, british, chatty, several_sentences, polite]
- text: Can you ask Hannah and then Priya, in that order, if either of them has a spare HDMI cable? Report back with whoever has one.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Have you got a spare HDMI cable?", ["yes", "no"]) -> "cable/Hannah" then 3)
    ::V(3, do Navigate("Priya's office") then 4)
    ::V(4, do Ask("Priya", "Have you got a spare HDMI cable?", ["yes", "no"]) -> "cable/Priya" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("A spare HDMI cable: {which cable = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, list, come_back, report, several_sentences]
- text: 'Sofia: decaf or regular? Go find out.'
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Decaf or regular?", ["decaf", "regular"]) -> "coffee/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, terse, several_sentences]
- text: Ask Daniel, er, actually Wei, whether the Thursday boardroom booking is his, and let me know.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Is the Thursday boardroom booking yours?", ["yes", "no"]) -> "booking/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("The Thursday boardroom booking is Wei's: {booking/Wei}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, self_correction, filler, come_back, report]
- text: please ask aisha if she would like to be fire warden for this floor, if she says yes tell her thanks and that the training is on monday
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Would you like to be fire warden for this floor?", ["yes", "no"]) -> "warden/Aisha" then 3)
    ::V(3, if Is("warden/Aisha", "yes") then 4 else 5)
    ::V(4, do Say("Thanks! The training is on Monday") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, polite]
- text: Ask Maya whether she'd rather work from home on Friday or on Monday.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Would you rather work from home on Friday or on Monday?", ["Friday", "Monday"]) -> "wfh/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab]
- text: Tell Wei and Sofia the lifts are out of order today.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Say("The lifts are out of order today") then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Say("The lifts are out of order today") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, message, list]
- text: What's Ben's answer on the 5k this Sunday, is he doing it? Ask him and tell me.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Are you doing the 5k this Sunday?", ["yes", "no"]) -> "5k/Ben" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Ben is doing the 5k: {5k/Ben}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, several_sentences]
- text: Ask Aisha whether she wants to sit by the window or by the door in the new office. Then Marco the same. Then tell me both.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Do you want to sit by the window or by the door in the new office?", ["by the window", "by the door"]) -> "seat/Aisha" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Do you want to sit by the window or by the door in the new office?", ["by the window", "by the door"]) -> "seat/Marco" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Aisha: {seat/Aisha}; Marco: {seat/Marco}") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, choices, come_back, report, several_sentences]
- text: Ask Grace if she's coming to the offsite. If she's not in, ask Daniel instead.
  program: |
    P(V(1, do Navigate("Grace's office") then 2),
    V(2, do Ask("Grace", "Are you coming to the offsite?", ["yes", "no"]) -> "offsite/Grace" then 3)
    ::V(3, if Is("offsite/Grace", "not here") then 4 else 6)
    ::V(4, do Navigate("Daniel's office") then 5)
    ::V(5, do Ask("Daniel", "Are you coming to the offsite?", ["yes", "no"]) -> "offsite/Daniel" then 6)
    ::V(6, end)
    ::nil)
  tags: [people, yes_no, away, if_not, several_sentences]
  note: '''If she''s not in'' is the Ask''s ''not here''.'
- text: Check whether Tom's in. If he is, ask him whether the budget spreadsheet is finished.
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do LookFor("person") -> "person/office 2" then 3)
    ::V(3, if Is("person/office 2", "yes") then 4 else 5)
    ::V(4, do Ask("Tom", "Is the budget spreadsheet finished?", ["yes", "no"]) -> "budget/Tom" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, anyone_in, lookfor, if_so, away, several_sentences]
- text: Ask Lena if the heating's too high for her. It's on 23 right now, which feels like a lot.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Is the heating too high for you?", ["yes", "no"]) -> "heating/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, several_sentences]
- text: tell priya theres cake in the kitchen, then tell aisha the same, then marco
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Say("There's cake in the kitchen") then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Say("There's cake in the kitchen") then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Say("There's cake in the kitchen") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, message, list, typo, terse]
- text: Ask Hannah if she's got the keys to the robotics lab; if yes, come back and tell me; if no, ask Lena.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Have you got the keys to the robotics lab?", ["yes", "no"]) -> "keys/Hannah" then 3)
    ::V(3, if Is("keys/Hannah", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Hannah has the keys to the robotics lab") then 6)
    ::V(6, end)
    ::V(7, do Navigate("Lena's office") then 8)
    ::V(8, do Ask("Lena", "Have you got the keys to the robotics lab?", ["yes", "no"]) -> "keys/Lena" then 6)
    ::nil)
  tags: [people, yes_no, if_so, if_not, come_back, report]
- text: 'Ask Marco which day suits him for the review: Monday, Tuesday or Wednesday? Tell me what he picks.'
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Which day suits you for the review: Monday, Tuesday or Wednesday?", ["Monday", "Tuesday", "Wednesday"]) -> "review/Marco" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Marco picks {review/Marco}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, several_sentences]
- text: Ask Wei if he'd like a croissant. If he would, tell him to grab one from reception before 10.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Would you like a croissant?", ["yes", "no"]) -> "croissant/Wei" then 3)
    ::V(3, if Is("croissant/Wei", "yes") then 4 else 5)
    ::V(4, do Say("Grab one from reception before 10") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, several_sentences]
- text: 'Hannah please: ask her if she''d like her one-to-one on Zoom or in person, and if in person, whether the boardroom is OK.'
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you like your one-to-one on Zoom or in person?", ["on Zoom", "in person"]) -> "where/Hannah" then 3)
    ::V(3, if Is("where/Hannah", "in person") then 4 else 5)
    ::V(4, do Ask("Hannah", "Is the boardroom OK?", ["yes", "no"]) -> "boardroom/Hannah" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, if_so, polite]
- text: find out from daniel if hes parked in the visitor bay, if he is ask him to move
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Are you parked in the visitor bay?", ["yes", "no"]) -> "parked/Daniel" then 3)
    ::V(3, if Is("parked/Daniel", "yes") then 4 else 5)
    ::V(4, do Say("Please could you move your car out of the visitor bay?") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, typo, terse]
- text: Who in the design lab is coming to the leaving do on Friday? Ask them all and come back with the names.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you coming to the leaving do on Friday?", ["yes", "no"]) -> "leaving/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you coming to the leaving do on Friday?", ["yes", "no"]) -> "leaving/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you coming to the leaving do on Friday?", ["yes", "no"]) -> "leaving/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Coming to the leaving do: {which leaving = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, come_back, report, several_sentences]
- text: 'Evey office: is there a plant in it? Tell me which ones.'
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do LookFor("plant") -> "plant/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do LookFor("plant") -> "plant/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do LookFor("plant") -> "plant/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do LookFor("plant") -> "plant/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do LookFor("plant") -> "plant/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do LookFor("plant") -> "plant/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do LookFor("plant") -> "plant/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do LookFor("plant") -> "plant/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do LookFor("plant") -> "plant/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do LookFor("plant") -> "plant/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do LookFor("plant") -> "plant/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do LookFor("plant") -> "plant/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do LookFor("plant") -> "plant/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do LookFor("plant") -> "plant/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("A plant in {which plant = yes}") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, lookfor, come_back, report, terse, typo, several_sentences]
- text: Look for the toolbox in each store cupboard, then in the design lab and the robotics lab. Tell me where you find it.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("toolbox") -> "toolbox/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("toolbox") -> "toolbox/store cupboard 2" then 5)
    ::V(5, do Navigate("design lab") then 6)
    ::V(6, do LookFor("toolbox") -> "toolbox/design lab" then 7)
    ::V(7, do Navigate("robotics lab") then 8)
    ::V(8, do LookFor("toolbox") -> "toolbox/robotics lab" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("The toolbox is in {which toolbox = yes}") then 11)
    ::V(11, do Say("I left out store cupboard 3: it is locked, and I can't open doors") then 12)
    ::V(12, end)
    ::nil)
  tags: [every, rooms, lookfor, locked, come_back, report, several_sentences]
- text: Get me a photo of every table in the building.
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
  tags: [every, things, photo, terse]
  note: 'Every table, nearest first: the kitchen, meeting room 1, the boardroom, meeting room 3, the design lab, meeting room 2.'
- text: In every office, ask whoever's in if they'd like to order lunch from the Thai place or the pizza place. Count them up for me when you're back.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Would you like to order lunch from the Thai place or the pizza place?", ["the Thai place", "the pizza place"]) -> "order/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("{count order = the Thai place} for the Thai place and {count order = the pizza place} for the pizza place") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, whoever, choices, count, come_back, report, several_sentences]
- text: Look for first-aid kits in every meeting room. After that, the design lab and then the robotics lab. Tell me where they're missing.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("first-aid kit") -> "kit/meeting room 2" then 9)
    ::V(9, do Navigate("design lab") then 10)
    ::V(10, do LookFor("first-aid kit") -> "kit/design lab" then 11)
    ::V(11, do Navigate("robotics lab") then 12)
    ::V(12, do LookFor("first-aid kit") -> "kit/robotics lab" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("No first-aid kit in {which kit = no}") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, lookfor, list, come_back, report, several_sentences]
  note: Every meeting room (nearest first from the start), then the two labs in the order given.
- text: Go to each of the east offices and, if someone's in, ask them whether they've seen a blue umbrella. Come back and tell me who has.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do LookFor("person") -> "in/office 5" then 3)
    ::V(3, if Is("in/office 5", "yes") then 4 else 5)
    ::V(4, do Ask("", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/office 5" then 5)
    ::V(5, do Navigate("office 6") then 6)
    ::V(6, do LookFor("person") -> "in/office 6" then 7)
    ::V(7, if Is("in/office 6", "yes") then 8 else 9)
    ::V(8, do Ask("", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/office 6" then 9)
    ::V(9, do Navigate("office 7") then 10)
    ::V(10, do LookFor("person") -> "in/office 7" then 11)
    ::V(11, if Is("in/office 7", "yes") then 12 else 13)
    ::V(12, do Ask("", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/office 7" then 13)
    ::V(13, do Navigate("office 8") then 14)
    ::V(14, do LookFor("person") -> "in/office 8" then 15)
    ::V(15, if Is("in/office 8", "yes") then 16 else 17)
    ::V(16, do Ask("", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do LookFor("person") -> "in/office 13" then 19)
    ::V(19, if Is("in/office 13", "yes") then 20 else 21)
    ::V(20, do Ask("", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/office 13" then 21)
    ::V(21, do Navigate("office 14") then 22)
    ::V(22, do LookFor("person") -> "in/office 14" then 23)
    ::V(23, if Is("in/office 14", "yes") then 24 else 25)
    ::V(24, do Ask("", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/office 14" then 25)
    ::V(25, do Navigate("home") then 26)
    ::V(26, do Say("The blue umbrella was seen in {which umbrella = yes}") then 27)
    ::V(27, end)
    ::nil)
  tags: [every, rooms, lookfor, whoever, if_so, come_back, report, several_sentences]
- text: go to every meeting room and ask whoever is in there if they booked it, then tell me how many did
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do Ask("", "Did you book this room?", ["yes", "no"]) -> "booked/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do Ask("", "Did you book this room?", ["yes", "no"]) -> "booked/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do Ask("", "Did you book this room?", ["yes", "no"]) -> "booked/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do Ask("", "Did you book this room?", ["yes", "no"]) -> "booked/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count booked = yes} of the {count booked} meeting rooms were booked by whoever is in") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, count, come_back, report, terse]
- text: For each meeting room, check for a first-aid kit, and wherever there isn't one, take a photo of the room for facilities.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 4" then 3)
    ::V(3, if Is("kit/meeting room 4", "no") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("meeting room 3") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/meeting room 3" then 7)
    ::V(7, if Is("kit/meeting room 3", "no") then 8 else 9)
    ::V(8, do Photo() then 9)
    ::V(9, do Navigate("meeting room 1") then 10)
    ::V(10, do LookFor("first-aid kit") -> "kit/meeting room 1" then 11)
    ::V(11, if Is("kit/meeting room 1", "no") then 12 else 13)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("meeting room 2") then 14)
    ::V(14, do LookFor("first-aid kit") -> "kit/meeting room 2" then 15)
    ::V(15, if Is("kit/meeting room 2", "no") then 16 else 17)
    ::V(16, do Photo() then 17)
    ::V(17, end)
    ::nil)
  tags: [every, rooms, lookfor, if_not, photo]
- text: Walk each corridor and take a photo in every one, then come back to me.
  program: |
    P(V(1, do Navigate("west corridor") then 2),
    V(2, do Photo() then 3)
    ::V(3, do Navigate("north corridor") then 4)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("east corridor") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, end)
    ::nil)
  tags: [every, rooms, photo, come_back]
- text: Ask the design lab folks one by one whether the new chairs are comfy, and tell the ones who say no that replacements are coming.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are the new chairs comfy?", ["yes", "no"]) -> "chairs/Jun" then 3)
    ::V(3, if Is("chairs/Jun", "no") then 4 else 5)
    ::V(4, do Say("Replacements are coming") then 5)
    ::V(5, do Ask("Maya", "Are the new chairs comfy?", ["yes", "no"]) -> "chairs/Maya" then 6)
    ::V(6, if Is("chairs/Maya", "no") then 7 else 8)
    ::V(7, do Say("Replacements are coming") then 8)
    ::V(8, do Ask("Leo", "Are the new chairs comfy?", ["yes", "no"]) -> "chairs/Leo" then 9)
    ::V(9, if Is("chairs/Leo", "no") then 10 else 11)
    ::V(10, do Say("Replacements are coming") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, for_each_no, message]
- text: How many of the offices along the south row have somebody in at the moment?
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do LookFor("person") -> "in/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do LookFor("person") -> "in/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do LookFor("person") -> "in/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do LookFor("person") -> "in/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do LookFor("person") -> "in/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do LookFor("person") -> "in/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do LookFor("person") -> "in/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do LookFor("person") -> "in/office 8" then 17)
    ::V(17, do Navigate("home") then 18)
    ::V(18, do Say("{count in = yes} of the {count in} offices on the south row have somebody in") then 19)
    ::V(19, end)
    ::nil)
  tags: [every, rooms, lookfor, person, count, come_back, report]
- text: 'Quick one: is somebody in store cupboard 2? I heard a noise.'
  program: |
    P(V(1, do Navigate("store cupboard 2") then 2),
    V(2, do LookFor("person") -> "person/store cupboard 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/store cupboard 2", "yes") then 5 else 7)
    ::V(5, do Say("Somebody is in store cupboard 2") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in store cupboard 2") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, context, several_sentences]
- text: Go to meeting room 3, take a picture of the whiteboard, then come back and tell me you're done.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookAt("whiteboard 3") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Done: I took a picture of the whiteboard in meeting room 3") then 6)
    ::V(6, end)
    ::nil)
  tags: [report, photo, come_back]
- text: Priya asked me to check whether anyone's in meeting room 1. Could you go and look, and if it's empty, tell Priya it's free?
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookFor("person") -> "person/meeting room 1" then 3)
    ::V(3, if Is("person/meeting room 1", "no") then 4 else 6)
    ::V(4, do Navigate("Priya's office") then 5)
    ::V(5, do Say("Meeting room 1 is free") then 6)
    ::V(6, end)
    ::nil)
  tags: [report, anyone_in, lookfor, if_not, people, message, context, several_sentences, polite]
- text: Could you ask Sofia, Daniel and Wei how they'd rate the new coffee machine, good or bad, and give me the tally?
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "How would you rate the new coffee machine, good or bad?", ["good", "bad"]) -> "rating/Sofia" then 3)
    ::V(3, do Navigate("Daniel's office") then 4)
    ::V(4, do Ask("Daniel", "How would you rate the new coffee machine, good or bad?", ["good", "bad"]) -> "rating/Daniel" then 5)
    ::V(5, do Navigate("Wei's office") then 6)
    ::V(6, do Ask("Wei", "How would you rate the new coffee machine, good or bad?", ["good", "bad"]) -> "rating/Wei" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count rating = good} good and {count rating = bad} bad") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, choices, list, come_back, polite]
- text: Have a peek in the design lab and see if anybody's about, would you?
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("person") -> "person/design lab" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anybody in the design lab: {person/design lab}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, british, polite]
  note: 'A question put to the robot (''see if ...''): it comes back and answers it.'
- text: Go to the kitchen. Wait there for a minute. Then check if anyone's in there and come back and tell me.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do Wait(60) then 3)
    ::V(3, do LookFor("person") -> "person/kitchen" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Anyone in the kitchen: {person/kitchen}") then 6)
    ::V(6, end)
    ::nil)
  tags: [report, anyone_in, lookfor, wait, come_back, several_sentences]
- text: Look in the print room for the shredder and tell me if it's there; if it isn't, tell me to call facilities.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("shredder") -> "shredder/print room" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("The shredder in the print room: {shredder/print room}") then 5)
    ::V(5, if Is("shredder/print room", "no") then 6 else 7)
    ::V(6, do Say("Please call facilities") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, lookfor, if_not, come_back]
- text: 'I want numbers: ask Lena, Hannah and Ben if they''ll do the charity bake sale, and tell me how many are in.'
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Will you do the charity bake sale?", ["yes", "no"]) -> "bake/Lena" then 3)
    ::V(3, do Navigate("Hannah's office") then 4)
    ::V(4, do Ask("Hannah", "Will you do the charity bake sale?", ["yes", "no"]) -> "bake/Hannah" then 5)
    ::V(5, do Navigate("Ben's office") then 6)
    ::V(6, do Ask("Ben", "Will you do the charity bake sale?", ["yes", "no"]) -> "bake/Ben" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count bake = yes} of {count bake} will do the bake sale") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back]
- text: Bring Marco his post.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing Marco his post
  tags: [refused, carrying, terse]
- text: Deliver these flowers to Hannah and ask her if she likes them.
  refuses: I have no arm, so I can't carry or pick up things
  what: delivering the flowers (and so asking if she likes them)
  tags: [refused, carrying]
- text: Pop into the server room and ask whoever's in there whether the wifi is fixed.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room
  tags: [refused, locked, whoever]
- text: Take a photo of the plant in meeting room 2, and one of the server rack in the server room.
  refuses: the server room is locked, and I can't open doors
  what: the photo of the server rack
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookAt("plant 2") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [refused, locked, photo, list]
- text: Carry the projector from meeting room 1 to meeting room 3, then check meeting room 3 for a first-aid kit.
  refuses: I have no arm, so I can't carry or pick up things
  what: carrying the projector
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 3" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, lookfor]
- text: Ask Ben if he wants a tea or a coffee, and then make it for him.
  refuses: I have no arm, so I can't carry or pick up things
  what: making Ben's drink
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Do you want a tea or a coffee?", ["tea", "coffee"]) -> "drink/Ben" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, no_arm, people, choices]
- text: Can you carry my laptop to the boardroom and then ask Daniel if he's joining the meeting?
  refuses: I have no arm, so I can't carry or pick up things
  what: carrying the laptop
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Are you joining the meeting?", ["yes", "no"]) -> "joining/Daniel" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no]
- text: Pick up the shredded paper in the print room and bin it.
  refuses: I have no arm, so I can't carry or pick up things
  what: picking up and binning the paper
  tags: [refused, carrying]
- text: Go into store cupboard 3, count the boxes of printer paper, then tell Daniel how many there are.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: going into store cupboard 3 (and so telling Daniel the count)
  tags: [refused, locked]
- text: Hi, could you fetch a glass of water for Sofia? She's not feeling great. And ask Wei if he's got any paracetamol.
  refuses: I have no arm, so I can't carry or pick up things
  what: fetching a glass of water
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Have you got any paracetamol?", ["yes", "no"]) -> "paracetamol/Wei" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, context, chatty, several_sentences, polite]
- text: Hey buddy, go see if Sofia wants to grab a coffee with us at 3, and lemme know.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want to grab a coffee with us at 3?", ["yes", "no"]) -> "coffee/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Sofia wants to grab a coffee at 3: {coffee/Sofia}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, american, chatty, come_back, report]
  note: '''grab a coffee with us'' is an invitation, not carrying.'
- text: Go and look for the coffee machine in the kitchen. When you see it, take a picture so I can check whether it's on.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("coffee machine") -> "coffee machine/kitchen" then 3)
    ::V(3, if Is("coffee machine/kitchen", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, when_found, lookfor, photo, several_sentences]
- text: Find Marco. Start in his office; if he's not there, check the kitchen. When you find him, tell him his taxi is here.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do LookFor("person") -> "person/office 4" then 3)
    ::V(3, if Is("person/office 4", "yes") then 4 else 6)
    ::V(4, do Say("Your taxi is here") then 5)
    ::V(5, end)
    ::V(6, do Navigate("kitchen") then 7)
    ::V(7, do LookFor("person") -> "person/kitchen" then 8)
    ::V(8, if Is("person/kitchen", "yes") then 9 else 5)
    ::V(9, do Say("Your taxi is here") then 5)
    ::nil)
  tags: [mixed, when_found, people, lookfor, if_not, message, several_sentences]
- text: Find out if Omar's in. If he's not, tell Aisha that Omar's off today.
  program: |
    P(V(1, do Navigate("Omar's office") then 2),
    V(2, do LookFor("person") -> "person/office 9" then 3)
    ::V(3, if Is("person/office 9", "no") then 4 else 6)
    ::V(4, do Navigate("Aisha's office") then 5)
    ::V(5, do Say("Omar is off today") then 6)
    ::V(6, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, if_not, people, message, away, several_sentences]
- text: Take a picture of the toolbox in the robotics lab, then go to the workbench.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookAt("toolbox") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("workbench") then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, photo, navigate]
- text: 'Two things. One: ask Jun if he''s back from holiday next week. Two: look in the boardroom for a first-aid kit. Come back and tell me about both, ta.'
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you back from holiday next week?", ["yes", "no"]) -> "back/Jun" then 3)
    ::V(3, do Navigate("boardroom") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 4" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Jun is back next week: {back/Jun}. First-aid kit in the boardroom: {kit/meeting room 4}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, people, yes_no, lookfor, come_back, report, several_sentences, british, polite]
- text: Go to whiteboard 1 and whiteboard 2 and photograph them both, then come back.
  program: |
    P(V(1, do Navigate("whiteboard 1") then 2),
    V(2, do LookAt("whiteboard 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("whiteboard 2") then 5)
    ::V(5, do LookAt("whiteboard 2") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, end)
    ::nil)
  tags: [mixed, photo, list, come_back]
- text: whoever's sitting in office 6, ask them if that plant in there is a real one
  program: |
    P(V(1, do Navigate("office 6") then 2),
    V(2, do Ask("", "Is the plant in here real?", ["yes", "no"]) -> "plant real/office 6" then 3)
    ::V(3, end)
    ::nil)
  tags: [mixed, whoever, yes_no, terse]
- text: Tell him the meeting's cancelled.
  asks: Who should I tell?
  about: who 'him' is
  tags: [ambiguous, pronoun, message]
- text: Check the lab for the toolbox.
  asks: 'Which lab: the design lab or the robotics lab?'
  about: which lab (there are two)
  tags: [ambiguous, rooms]
- text: Ask Chris if he's in tomorrow.
  asks: I don't know anyone called Chris here. Who did you mean?
  about: who Chris is (nobody of that name works here)
  tags: [ambiguous, unknown_person, people]
- text: Nip out to the corridor and check nobody's nicked the fire extinguisher again.
  asks: 'Which corridor: the west, the east or the north one?'
  about: which corridor (there are three)
  tags: [ambiguous, rooms, british]
- text: Could you ask Priya whether it's tea or coffee for her, and if it's coffee then
  asks: What should I do if Priya says coffee?
  about: what to do if she says coffee (the sentence stops)
  tags: [ambiguous, choices, cut_off, polite]
- text: Can you ask the new starter what they'd like for lunch?
  asks: Who is the new starter? I don't know who that is.
  about: who the new starter is
  tags: [ambiguous, unknown_person]
