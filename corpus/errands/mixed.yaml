# Errands (tuned part): several sentences, lists, 'when you find it', context, mixtures.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Right, so first pop into the kitchen and check there's a first-aid kit. Then go and ask Marco whether he can make the 3 o'clock. After that come back and tell me both.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Marco" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("First-aid kit in the kitchen: {kit/kitchen}. Marco can make the 3 o'clock: {meeting/Marco}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, several_sentences, lookfor, people, yes_no, come_back, report, chatty, filler]
- text: Look in each store cupboard until you find the step ladder; when you find it, come back and tell me which cupboard it's in.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, if Is("ladder/store cupboard 1", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("The step ladder is in store cupboard 1") then 6)
    ::V(6, end)
    ::V(7, do Navigate("store cupboard 2") then 8)
    ::V(8, do LookFor("ladder") -> "ladder/store cupboard 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("ladder/store cupboard 2", "yes") then 11 else 12)
    ::V(11, do Say("The step ladder is in store cupboard 2") then 6)
    ::V(12, do Say("I could not find the step ladder. I left out store cupboard 3: it is locked, and I can't open doors") then 6)
    ::nil)
  tags: [mixed, when_found, every, lookfor, locked, come_back, report]
  note: '''until you find it'' stops at the first cupboard that has it.'
- text: Look for a first-aid kit in meeting room 2; if there isn't one, try meeting room 1. When you find one, take a picture of it.
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 2" then 3)
    ::V(3, if Is("kit/meeting room 2", "yes") then 4 else 6)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::V(6, do Navigate("meeting room 1") then 7)
    ::V(7, do LookFor("first-aid kit") -> "kit/meeting room 1" then 8)
    ::V(8, if Is("kit/meeting room 1", "yes") then 9 else 5)
    ::V(9, do Photo() then 5)
    ::nil)
  tags: [mixed, when_found, lookfor, if_not, photo, several_sentences]
  note: LookFor stops turning as soon as the kit is in view, so the photo straight after it is of the kit.
- text: Go to meeting room 1, then meeting room 2, then meeting room 3, and in each one check for a whiteboard.
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookFor("whiteboard") -> "whiteboard/meeting room 1" then 3)
    ::V(3, do Navigate("meeting room 2") then 4)
    ::V(4, do LookFor("whiteboard") -> "whiteboard/meeting room 2" then 5)
    ::V(5, do Navigate("meeting room 3") then 6)
    ::V(6, do LookFor("whiteboard") -> "whiteboard/meeting room 3" then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, list, lookfor]
- text: Hi robot! Hope you're charged up. It's Priya's birthday today, so could you go and ask her whether she'd like chocolate cake or carrot cake? Come back and let me know. Don't tell her it's for her birthday!
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like chocolate cake or carrot cake?", ["chocolate cake", "carrot cake"]) -> "cake/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya would like {cake/Priya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, people, choices, context, chatty, come_back, report, several_sentences, polite]
- text: First ask Daniel if the parcel is his. If it isn't, ask Wei. Then come back and tell me whose it is.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Is the parcel yours?", ["yes", "no"]) -> "parcel/Daniel" then 3)
    ::V(3, if Is("parcel/Daniel", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("The parcel is Daniel's") then 6)
    ::V(6, end)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Is the parcel yours?", ["yes", "no"]) -> "parcel/Wei" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("parcel/Wei", "yes") then 11 else 12)
    ::V(11, do Say("The parcel is Wei's") then 6)
    ::V(12, do Say("The parcel is neither Daniel's nor Wei's") then 6)
    ::nil)
  tags: [mixed, people, yes_no, if_not, come_back, report, several_sentences]
- text: Can you go to the design lab and take a photo of the printer, then ask Maya if it's the one that keeps jamming?
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookAt("printer 2") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Ask("Maya", "Is this the printer that keeps jamming?", ["yes", "no"]) -> "jamming/Maya" then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, photo, people, design_lab, yes_no]
- text: Morning! Could you check the kitchen for the first-aid kit, then the lobby, then meeting room 1, and tell me which ones have one? Oh and on your way back ask Marco if he wants a coffee.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, do Navigate("lobby") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/lobby" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/meeting room 1" then 7)
    ::V(7, do Navigate("Marco's office") then 8)
    ::V(8, do Ask("Marco", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Marco" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("A first-aid kit in {which kit = yes}") then 11)
    ::V(11, end)
    ::nil)
  tags: [mixed, list, lookfor, people, yes_no, come_back, report, chatty, several_sentences, polite]
  note: 'Unsure: Marco''s answer is not asked to be reported; only the kits are.'
- text: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Say("The 3 o'clock meeting has moved to the boardroom") then 3)
    ::V(3, do Ask("Priya", "Can you still make the meeting?", ["yes", "no"]) -> "meeting/Priya" then 4)
    ::V(4, do Navigate("Marco's office") then 5)
    ::V(5, do Say("The 3 o'clock meeting has moved to the boardroom") then 6)
    ::V(6, do Ask("Marco", "Can you still make the meeting?", ["yes", "no"]) -> "meeting/Marco" then 7)
    ::V(7, do Navigate("Daniel's office") then 8)
    ::V(8, do Say("The 3 o'clock meeting has moved to the boardroom") then 9)
    ::V(9, do Ask("Daniel", "Can you still make the meeting?", ["yes", "no"]) -> "meeting/Daniel" then 10)
    ::V(10, do Navigate("home") then 11)
    ::V(11, do Say("Can't make it: {which meeting = no}") then 12)
    ::V(12, end)
    ::nil)
  tags: [mixed, people, message, yes_no, list, come_back, report, context, several_sentences, polite]
- text: ask lena if shes free at 3, if not ask ben, whoever is free tell them to come to reception at 3
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you free at 3?", ["yes", "no"]) -> "free/Lena" then 3)
    ::V(3, if Is("free/Lena", "yes") then 4 else 6)
    ::V(4, do Say("Please come to reception at 3") then 5)
    ::V(5, end)
    ::V(6, do Navigate("Ben's office") then 7)
    ::V(7, do Ask("Ben", "Are you free at 3?", ["yes", "no"]) -> "free/Ben" then 8)
    ::V(8, if Is("free/Ben", "yes") then 9 else 5)
    ::V(9, do Say("Please come to reception at 3") then 5)
    ::nil)
  tags: [mixed, people, yes_no, if_not, typo, terse]
- text: Go to office 13. Is anyone there? If yes, ask them if they're the new starter. Then come back.
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, if Is("person/office 13", "yes") then 4 else 5)
    ::V(4, do Ask("", "Are you the new starter?", ["yes", "no"]) -> "starter/office 13" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, whoever, if_so, come_back, several_sentences]
- text: Go round meeting rooms 3 and 4 and take a photo of each whiteboard, then go and ask Hannah if she wants them wiped.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookAt("whiteboard 3") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 4") then 5)
    ::V(5, do LookAt("whiteboard 4") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("Hannah's office") then 8)
    ::V(8, do Ask("Hannah", "Do you want the whiteboards wiped?", ["yes", "no"]) -> "wipe/Hannah" then 9)
    ::V(9, end)
    ::nil)
  tags: [mixed, photo, list, people, yes_no]
- text: Look for Ben. He's usually in office 11 but he might be in the kitchen. When you find him, ask him if he's coming to the 3 o'clock.
  program: |
    P(V(1, do Navigate("office 11") then 2),
    V(2, do LookFor("person") -> "person/office 11" then 3)
    ::V(3, if Is("person/office 11", "yes") then 4 else 6)
    ::V(4, do Ask("Ben", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Ben" then 5)
    ::V(5, end)
    ::V(6, do Navigate("kitchen") then 7)
    ::V(7, do LookFor("person") -> "person/kitchen" then 8)
    ::V(8, if Is("person/kitchen", "yes") then 9 else 5)
    ::V(9, do Ask("Ben", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Ben" then 5)
    ::nil)
  tags: [mixed, when_found, people, lookfor, yes_no, context, several_sentences]
- text: The heating is on 19 degrees at the moment. Could you ask Aisha and Marco if they're warm enough? Tell me what they say.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Are you warm enough?", ["yes", "no"]) -> "warm/Aisha" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Are you warm enough?", ["yes", "no"]) -> "warm/Marco" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each warm}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, people, yes_no, context, come_back, report, several_sentences, teacher_answers, polite]
- text: I've got a delivery for someone in the design lab but I don't know who. Ask everyone there if they're expecting a parcel and come back and tell me who is.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you expecting a parcel?", ["yes", "no"]) -> "parcel/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you expecting a parcel?", ["yes", "no"]) -> "parcel/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you expecting a parcel?", ["yes", "no"]) -> "parcel/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Expecting a parcel: {which parcel = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, everyone_in, design_lab, yes_no, come_back, report, context, several_sentences]
- text: Check every office for anyone in, but skip 13 and 14, nobody works there.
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
    ::V(17, do Navigate("office 12") then 18)
    ::V(18, do LookFor("person") -> "in/office 12" then 19)
    ::V(19, do Navigate("office 11") then 20)
    ::V(20, do LookFor("person") -> "in/office 11" then 21)
    ::V(21, do Navigate("office 10") then 22)
    ::V(22, do LookFor("person") -> "in/office 10" then 23)
    ::V(23, do Navigate("office 9") then 24)
    ::V(24, do LookFor("person") -> "in/office 9" then 25)
    ::V(25, end)
    ::nil)
  tags: [mixed, every, rooms, lookfor, person, context]
- text: Go to the kitchen and look for a frist aid kit. If there is one, take a photo; if not, go and tell Marco.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, if Is("kit/kitchen", "yes") then 4 else 6)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::V(6, do Navigate("Marco's office") then 7)
    ::V(7, do Say("There is no first-aid kit in the kitchen") then 5)
    ::nil)
  tags: [mixed, lookfor, if_so, if_not, photo, people, message, several_sentences, typo]
- text: Ask Sofia whether she wants tea or coffee, and Daniel too, then swing by the kitchen and check there's a first aid kit, then come back and tell me the drinks.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Sofia" then 3)
    ::V(3, do Navigate("Daniel's office") then 4)
    ::V(4, do Ask("Daniel", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Daniel" then 5)
    ::V(5, do Navigate("kitchen") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/kitchen" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{each drink}") then 9)
    ::V(9, end)
    ::nil)
  tags: [mixed, people, choices, lookfor, come_back, report]
- text: 'Meeting room 4, then 3, then 1: take a photo of each whiteboard. Actually, do 1 first.'
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookAt("whiteboard 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 4") then 5)
    ::V(5, do LookAt("whiteboard 4") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("meeting room 3") then 8)
    ::V(8, do LookAt("whiteboard 3") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, end)
    ::nil)
  tags: [mixed, list, photo, self_correction, several_sentences]
- text: Visit office 5 then office 6 then office 7 and ask each person if they're coming to the 3 o'clock, then tell me how many are.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do Ask("", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do Ask("", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/office 7" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count meeting = yes} of {count meeting} are coming") then 9)
    ::V(9, end)
    ::nil)
  tags: [mixed, list, whoever, yes_no, count, come_back, report]
- text: Could you photograph the plant in office 6, and then ask Sofia if it needs watering?
  program: |
    P(V(1, do Navigate("office 6") then 2),
    V(2, do LookAt("plant 3") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Ask("Sofia", "Does the plant need watering?", ["yes", "no"]) -> "water/Sofia" then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, photo, people, yes_no, polite]
  note: Sofia works in office 6, so the robot is already in her room.
- text: 'First the design lab: ask Jun and Maya if they want lunch. Then the robotics lab, is anyone in? Then back to me with everything.'
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want lunch?", ["yes", "no"]) -> "lunch/Jun" then 3)
    ::V(3, do Ask("Maya", "Do you want lunch?", ["yes", "no"]) -> "lunch/Maya" then 4)
    ::V(4, do Navigate("robotics lab") then 5)
    ::V(5, do LookFor("person") -> "person/robotics lab" then 6)
    ::V(6, do Navigate("home") then 7)
    ::V(7, do Say("{each lunch}") then 8)
    ::V(8, do Say("Anyone in the robotics lab: {person/robotics lab}") then 9)
    ::V(9, end)
    ::nil)
  tags: [mixed, people, design_lab, yes_no, anyone_in, come_back, report, several_sentences]
- text: Can you go and see if the boardroom's free, and if it is, take a photo of the whiteboard so I can see what's on it?
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, if Is("person/meeting room 4", "no") then 4 else 6)
    ::V(4, do LookAt("whiteboard 4") then 5)
    ::V(5, do Photo() then 6)
    ::V(6, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, if_so, photo]
- text: Check whether Priya wants tea or coffee. Then Aisha. Then Marco. Oh, skip Aisha, she's on leave. And tell me at the end.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Marco" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each drink}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, people, choices, self_correction, come_back, report, several_sentences, filler]
- text: Please go to the robotics lab, take a photo of the robot arm, then go to the charging dock.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookAt("robot arm") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("charging dock") then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, photo, navigate, polite]
- text: Ask Lena if she can show a visitor round at 2. If she can't, ask Hannah. Whoever says yes, tell them to meet the visitor at reception.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Can you show a visitor round at 2?", ["yes", "no"]) -> "visitor/Lena" then 3)
    ::V(3, if Is("visitor/Lena", "yes") then 4 else 6)
    ::V(4, do Say("Please meet the visitor at reception at 2") then 5)
    ::V(5, end)
    ::V(6, do Navigate("Hannah's office") then 7)
    ::V(7, do Ask("Hannah", "Can you show a visitor round at 2?", ["yes", "no"]) -> "visitor/Hannah" then 8)
    ::V(8, if Is("visitor/Hannah", "yes") then 9 else 5)
    ::V(9, do Say("Please meet the visitor at reception at 2") then 5)
    ::nil)
  tags: [mixed, people, yes_no, if_not, message, several_sentences]
- text: go to office 12 then office 11 then office 10 and ask whoever is there if they've got a spare phone charger
  program: |
    P(V(1, do Navigate("office 12") then 2),
    V(2, do Ask("", "Have you got a spare phone charger?", ["yes", "no"]) -> "charger/office 12" then 3)
    ::V(3, do Navigate("office 11") then 4)
    ::V(4, do Ask("", "Have you got a spare phone charger?", ["yes", "no"]) -> "charger/office 11" then 5)
    ::V(5, do Navigate("office 10") then 6)
    ::V(6, do Ask("", "Have you got a spare phone charger?", ["yes", "no"]) -> "charger/office 10" then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, list, whoever, yes_no, terse]
- text: Check the kitchen and meeting room 1 for first-aid kits. If the kitchen one is missing, tell Priya.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, do Navigate("meeting room 1") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 1" then 5)
    ::V(5, if Is("kit/kitchen", "no") then 6 else 8)
    ::V(6, do Navigate("Priya's office") then 7)
    ::V(7, do Say("The first-aid kit in the kitchen is missing") then 8)
    ::V(8, end)
    ::nil)
  tags: [mixed, lookfor, if_not, people, message, several_sentences]
- text: Is anyone in office 14? If there is, ask them whether they're the new intern, and come back and tell me either way.
  program: |
    P(V(1, do Navigate("office 14") then 2),
    V(2, do LookFor("person") -> "person/office 14" then 3)
    ::V(3, if Is("person/office 14", "yes") then 4 else 8)
    ::V(4, do Ask("", "Are you the new intern?", ["yes", "no"]) -> "intern/office 14" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Someone is in office 14. The new intern: {intern/office 14}") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Nobody is in office 14") then 7)
    ::nil)
  tags: [mixed, anyone_in, lookfor, whoever, if_so, come_back, report, several_sentences]
- text: Ask everybody in the building whether they'd like a flu jab next week, and tell me how many said yes.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Aisha" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Priya" then 7)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Wei" then 9)
    ::V(9, do Navigate("Sofia's office") then 10)
    ::V(10, do Ask("Sofia", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Sofia" then 11)
    ::V(11, do Navigate("Daniel's office") then 12)
    ::V(12, do Ask("Daniel", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Daniel" then 13)
    ::V(13, do Navigate("Hannah's office") then 14)
    ::V(14, do Ask("Hannah", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Hannah" then 15)
    ::V(15, do Navigate("Ben's office") then 16)
    ::V(16, do Ask("Ben", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Ben" then 17)
    ::V(17, do Navigate("design lab") then 18)
    ::V(18, do Ask("Maya", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Maya" then 19)
    ::V(19, do Ask("Jun", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Jun" then 20)
    ::V(20, do Navigate("Lena's office") then 21)
    ::V(21, do Ask("Lena", "Would you like a flu jab next week?", ["yes", "no"]) -> "flu/Lena" then 22)
    ::V(22, do Navigate("home") then 23)
    ::V(23, do Say("{count flu = yes} of {count flu} said yes") then 24)
    ::V(24, end)
    ::nil)
  tags: [mixed, every, people, yes_no, count, come_back, report]
  note: 'Unsure: everybody here today, in the nearest-first order of every person (sim.errands.every(world, ''person'')), which leaves out Tom, Grace, Omar and Leo, who are away; Maya and Jun share the design lab, so one visit there.'
- text: Check the store cupboard for the ladder, then ask Marco if he needs it.
  asks: Which store cupboard? I can get into store cupboards 1 and 2 (3 is locked). Or should I check both?
  about: which store cupboard
  tags: [mixed, ambiguous, rooms]
- text: Take a photo of the printer for me, would you?
  asks: 'Which printer: the one in the print room or the one in the design lab?'
  about: which printer (there are two)
  tags: [mixed, ambiguous, photo, polite]
