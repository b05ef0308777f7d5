# Errands (held out, never tuned on): 30 siblings of corpus/errands/fresh4.yaml, by its author.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Tea round! Ask Wei, Sofia and Daniel tea or coffee and tell me how many of each.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Wei" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Sofia" then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Ask("Daniel", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Daniel" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count drink = tea} tea and {count drink = coffee} coffee") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, choices, list, come_back, several_sentences]
- text: Ask Ben, sorry no, Hannah, whether she's using meeting room 3 this afternoon.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Are you using meeting room 3 this afternoon?", ["yes", "no"]) -> "room/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, self_correction]
- text: is anyone in office 14 atm?
  program: |
    P(V(1, do Navigate("office 14") then 2),
    V(2, do LookFor("person") -> "person/office 14" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/office 14", "yes") then 5 else 7)
    ::V(5, do Say("Someone is in office 14") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in office 14") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, terse, text_speak]
  note: 'A question to the robot: it goes, looks, comes back and answers.'
- text: Go ask Hannah whether she's done the holiday rota yet and report back.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Have you done the holiday rota yet?", ["yes", "no"]) -> "rota/Hannah" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Hannah has done the holiday rota: {rota/Hannah}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report]
- text: ask everyone in the design lab whether they're coming to the christmas party, tell me how many said yes
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you coming to the Christmas party?", ["yes", "no"]) -> "party/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you coming to the Christmas party?", ["yes", "no"]) -> "party/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you coming to the Christmas party?", ["yes", "no"]) -> "party/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count party = yes} said yes") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, count, every, everyone_in, design_lab, yes_no, come_back, terse]
  note: 'Leo is away today: his Ask keeps ''not here'', which is not counted as yes.'
- text: can you ask ben if he got the email about the car park, if not tell him its closed on friday
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Did you get the email about the car park?", ["yes", "no"]) -> "email/Ben" then 3)
    ::V(3, if Is("email/Ben", "no") then 4 else 5)
    ::V(4, do Say("The car park is closed on Friday") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, typo, teacher_answers]
- text: Go and ask Wei which slot he'd rather have, 10 o'clock or 2 o'clock, and then come back and tell me.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Which slot would you rather have, 10 o'clock or 2 o'clock?", ["10 o'clock", "2 o'clock"]) -> "slot/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei would rather have the {slot/Wei} slot") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, teacher_answers]
- text: Please check both labs for anyone still working and let me know.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("person") -> "person/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("person") -> "person/robotics lab" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Someone in {which person = yes}; nobody in {which person = no}") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, lookfor, person, anyone_in, come_back, report, polite]
  note: Both labs are every lab, nearest first (the design lab, then the robotics lab).
- text: Could you go to the design lab and tell Maya the printer in there is out of toner? She was asking earlier.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Say("The printer in the design lab is out of toner") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, design_lab, polite, context, several_sentences]
- text: Priya - pizza, sushi or sandwiches for the team lunch? go ask her pls
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like pizza, sushi or sandwiches for the team lunch?", ["pizza", "sushi", "sandwiches"]) -> "food/Priya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, text_speak, terse, teacher_answers, several_sentences]
  note: 'Priya''s ''lunch'' answer is no, which is not a choice: the teacher is asked.'
- text: Is there somebody in meeting room 3 right now? I thought I'd booked it.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("person") -> "person/meeting room 3" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/meeting room 3", "yes") then 5 else 7)
    ::V(5, do Say("Someone is in meeting room 3") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in meeting room 3") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, context, several_sentences]
- text: Ask whoever's in the robotics lab if they've finished with the robot arm.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do Ask("", "Have you finished with the robot arm?", ["yes", "no"]) -> "arm/robotics lab" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, whoever]
  note: 'Nobody works in the robotics lab: the Ask keeps ''not here''.'
- text: Omar. Has he still got the projector remote? Go ask.
  program: |
    P(V(1, do Navigate("Omar's office") then 2),
    V(2, do Ask("Omar", "Have you still got the projector remote?", ["yes", "no"]) -> "remote/Omar" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse, away, several_sentences]
  note: 'Omar is away today: the Ask keeps ''not here''.'
- text: ask priya if shes in the office on wed n let me know
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Are you in the office on Wednesday?", ["yes", "no"]) -> "wednesday/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya is in the office on Wednesday: {wednesday/Priya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, text_speak, typo, terse, teacher_answers]
- text: Could you ask Priya, Aisha and Marco if they've done their fire safety training? I need to know how many haven't.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Have you done your fire safety training?", ["yes", "no"]) -> "training/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Have you done your fire safety training?", ["yes", "no"]) -> "training/Aisha" then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Have you done your fire safety training?", ["yes", "no"]) -> "training/Marco" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count training = no} of {count training} have not done their fire safety training") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back, polite, teacher_answers, several_sentences]
- text: Go to the robotics lab and take a photo of the workbench so I can see if it's been tidied.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookAt("workbench") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, context]
- text: I'd like to know if Ben's happy to swap desks with Lena for a couple of weeks. Could you ask him and come back with his answer?
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Are you happy to swap desks with Lena for a couple of weeks?", ["yes", "no"]) -> "swap/Ben" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Ben is happy to swap desks with Lena: {swap/Ben}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, context, polite, teacher_answers, several_sentences]
- text: Ask Jun whether he wants a coffee, and if he wants one, let him know the coffee machine in the kitchen is working again.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Jun" then 3)
    ::V(3, if Is("coffee/Jun", "yes") then 4 else 5)
    ::V(4, do Say("The coffee machine in the kitchen is working again") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, design_lab]
- text: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Is the blue umbrella yours?", ["yes", "no"]) -> "umbrella/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("The blue umbrella belongs to someone in {which umbrella = yes}") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, come_back, report, context, teacher_answers, several_sentences]
  note: Every office, nearest first; whoever is in each (nobody in 13 and 14, and Tom, Grace and Omar are away).
- text: Ask Maya what she'd rather do for the away day, a boat trip or bowling, and report back to me.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "What would you rather do for the away day, a boat trip or bowling?", ["a boat trip", "bowling"]) -> "away day/Maya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Maya would rather do {away day/Maya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, design_lab, come_back, report, teacher_answers]
- text: Let Aisha know, and then Marco, that the kitchen's being deep cleaned tomorrow so they should take their mugs home tonight.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Say("The kitchen is being deep cleaned tomorrow, so please take your mugs home tonight") then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Say("The kitchen is being deep cleaned tomorrow, so please take your mugs home tonight") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, message, list, british]
- text: ask jun tea or coffee
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Jun" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab, terse]
- text: Hannah might be in meeting room 1 or the kitchen. Have a look for her and when you find her, tell her her taxi's here.
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookFor("person") -> "person/meeting room 1" then 3)
    ::V(3, if Is("person/meeting room 1", "yes") then 4 else 6)
    ::V(4, do Say("Your taxi is here") then 5)
    ::V(5, end)
    ::V(6, do Navigate("kitchen") then 7)
    ::V(7, do LookFor("person") -> "person/kitchen" then 8)
    ::V(8, if Is("person/kitchen", "yes") then 9 else 5)
    ::V(9, do Say("Your taxi is here") then 5)
    ::nil)
  tags: [when_found, people, lookfor, message, context, several_sentences]
  note: Looked for in the two places named, in that order; today she is in her office, so neither finds anyone.
- text: For each meeting room, check whether anyone's in there, and if it's empty, take a photo of the whiteboard.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, if Is("person/meeting room 4", "no") then 4 else 6)
    ::V(4, do LookAt("whiteboard 4") then 5)
    ::V(5, do Photo() then 6)
    ::V(6, do Navigate("meeting room 3") then 7)
    ::V(7, do LookFor("person") -> "person/meeting room 3" then 8)
    ::V(8, if Is("person/meeting room 3", "no") then 9 else 11)
    ::V(9, do LookAt("whiteboard 3") then 10)
    ::V(10, do Photo() then 11)
    ::V(11, do Navigate("meeting room 1") then 12)
    ::V(12, do LookFor("person") -> "person/meeting room 1" then 13)
    ::V(13, if Is("person/meeting room 1", "no") then 14 else 16)
    ::V(14, do LookAt("whiteboard 1") then 15)
    ::V(15, do Photo() then 16)
    ::V(16, do Navigate("meeting room 2") then 17)
    ::V(17, do LookFor("person") -> "person/meeting room 2" then 18)
    ::V(18, if Is("person/meeting room 2", "no") then 19 else 21)
    ::V(19, do LookAt("whiteboard 2") then 20)
    ::V(20, do Photo() then 21)
    ::V(21, end)
    ::nil)
  tags: [every, rooms, lookfor, person, if_not, photo]
- text: Tell Rachel her lift is here, please.
  asks: I don't know a Rachel in this building. Who is Rachel, or who did you mean?
  about: who Rachel is (nobody of that name works here)
  tags: [people, message, ambiguous, unknown_person, polite]
- text: ask aisha if she can cover reception between 12 and 1 tomorrow
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Can you cover reception between 12 and 1 tomorrow?", ["yes", "no"]) -> "reception/Aisha" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse, teacher_answers]
- text: How many of Lena, Ben, Hannah and Priya have got a car here today? I'm sorting out the car park. Go and ask, and tell me.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you got a car here today?", ["yes", "no"]) -> "car/Lena" then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Ask("Ben", "Have you got a car here today?", ["yes", "no"]) -> "car/Ben" then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Ask("Hannah", "Have you got a car here today?", ["yes", "no"]) -> "car/Hannah" then 7)
    ::V(7, do Navigate("Priya's office") then 8)
    ::V(8, do Ask("Priya", "Have you got a car here today?", ["yes", "no"]) -> "car/Priya" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count car = yes} of {count car} have got a car here today") then 11)
    ::V(11, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back, context, teacher_answers, several_sentences]
- text: Can you go to the design lab and take a picture of the big table? Then come back.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookAt("design table") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, end)
    ::nil)
  tags: [photo, come_back, several_sentences]
  note: '''Come back'' with no ''tell me'': Navigate home and no report.'
- text: Take a photo of the shredder in the print room and then go and ask Daniel if that's the one he said was broken.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookAt("shredder") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("Daniel's office") then 5)
    ::V(5, do Ask("Daniel", "Is the shredder in the print room the one you said was broken?", ["yes", "no"]) -> "shredder/Daniel" then 6)
    ::V(6, end)
    ::nil)
  tags: [mixed, photo, people, yes_no, teacher_answers]
- text: see if there's anyone in office 13, if it's empty try 14, and when you find someone ask them if they're from the temp agency
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, if Is("person/office 13", "yes") then 4 else 6)
    ::V(4, do Ask("", "Are you from the temp agency?", ["yes", "no"]) -> "agency/office 13" then 5)
    ::V(5, end)
    ::V(6, do Navigate("office 14") then 7)
    ::V(7, do LookFor("person") -> "person/office 14" then 8)
    ::V(8, if Is("person/office 14", "yes") then 9 else 5)
    ::V(9, do Ask("", "Are you from the temp agency?", ["yes", "no"]) -> "agency/office 14" then 5)
    ::nil)
  tags: [when_found, anyone_in, lookfor, whoever, if_not, yes_no, list]
