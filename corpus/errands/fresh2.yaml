# Errands (tuned part, a second fresh batch): every kind at once - named people (some away today),
# choices, if so / if not / otherwise, messages, every / each / all, everyone in a room, reports and
# counting, 'is anyone in', looking for things, lists in the person's order, what the robot must ask
# first, and what it refuses.  Written by an author who had not read the builder; its 30 held-out
# siblings are benchmarks/heldout_errands/fresh2.yaml (drawn at random, 3 of every 10 written).
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: hannah - is the quarterly report going out today? ask her and tell me
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Is the quarterly report going out today?", ["yes", "no"]) -> "report/Hannah" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Hannah: {report/Hannah}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, terse, teacher_answers]
- text: Ask Grace whether she can still do the first-aid refresher course next Tuesday.
  program: |
    P(V(1, do Navigate("Grace's office") then 2),
    V(2, do Ask("Grace", "Can you still do the first-aid refresher course next Tuesday?", ["yes", "no"]) -> "course/Grace" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, away]
  note: 'Grace is away today: the Ask keeps ''not here''.'
- text: Ask Ben whether he'd rather do his workstation assessment on Tuesday morning or Thursday afternoon.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Would you rather do your workstation assessment on Tuesday morning or Thursday afternoon?", ["Tuesday morning", "Thursday afternoon"]) -> "assessment/Ben" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, teacher_answers]
- text: Ask Jess in accounts whether my expenses have gone through yet.
  asks: I don't know a Jess in this building. Who is Jess, or who did you mean?
  about: who Jess is (nobody of that name works here)
  tags: [people, ambiguous, unknown_person]
- text: Go round every office and ask whoever's in if they've done their fire safety e-learning. Come back and tell me how many haven't.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Have you done your fire safety e-learning?", ["yes", "no"]) -> "elearning/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("{count elearning = no} haven't done their fire safety e-learning") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, count, come_back, report, several_sentences, teacher_answers]
  note: Every office, nearest first. 'Fire safety' is not the fire-drill topic, so the teacher answers for each person in; offices 2, 8, 9, 13 and 14 answer 'not here'.
- text: anybody in meeting room 3 right now?
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("person") -> "person/meeting room 3" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/meeting room 3", "yes") then 5 else 7)
    ::V(5, do Say("Someone is in meeting room 3") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in meeting room 3") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, terse]
  note: 'A question to the robot: it goes, looks, comes back and answers.'
- text: Could you take the spare keys down to reception for me? And ask Marco whether he's locking up tonight.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the spare keys to reception
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you locking up tonight?", ["yes", "no"]) -> "lockup/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, polite, several_sentences, teacher_answers]
  note: The question to Marco stands on its own; the keys are left out.
- text: ask Lena — no, Hannah — whether the visitor from Siemens is still coming at 2
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Is the visitor from Siemens still coming at 2?", ["yes", "no"]) -> "visitor/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, self_correction, teacher_answers]
- text: Would you mind finding out from Marco whether he wants a sandwich, a wrap or a salad from the deli? Let me know, I'm putting the order in at 12.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Would you like a sandwich, a wrap or a salad from the deli?", ["a sandwich", "a wrap", "a salad"]) -> "deli/Marco" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Marco would like {deli/Marco}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, polite, context, several_sentences, teacher_answers]
- text: lena - tea, coffee or hot chocolate? back to me with the answer
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Would you like tea, coffee or hot chocolate?", ["tea", "coffee", "hot chocolate"]) -> "drink/Lena" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Lena would like {drink/Lena}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, terse]
  note: Lena's tea topic answers coffee.
- text: Ask everyone in the design lab if they're OK with the cleaners coming in early on Friday.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you OK with the cleaners coming in early on Friday?", ["yes", "no"]) -> "cleaners/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you OK with the cleaners coming in early on Friday?", ["yes", "no"]) -> "cleaners/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you OK with the cleaners coming in early on Friday?", ["yes", "no"]) -> "cleaners/Leo" then 5)
    ::V(5, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, teacher_answers]
  note: Everyone whose room the design lab is, in the world file's order; Leo is away, so his Ask keeps 'not here'.
- text: Go to each of the offices along the west corridor and ask whoever's in if they want to play in the Friday five-a-side; anyone who says yes, tell them kick-off is at half six.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Do you want to play in the Friday five-a-side?", ["yes", "no"]) -> "football/office 4" then 3)
    ::V(3, if Is("football/office 4", "yes") then 4 else 5)
    ::V(4, do Say("Kick-off is at half six") then 5)
    ::V(5, do Navigate("office 3") then 6)
    ::V(6, do Ask("", "Do you want to play in the Friday five-a-side?", ["yes", "no"]) -> "football/office 3" then 7)
    ::V(7, if Is("football/office 3", "yes") then 8 else 9)
    ::V(8, do Say("Kick-off is at half six") then 9)
    ::V(9, do Navigate("office 2") then 10)
    ::V(10, do Ask("", "Do you want to play in the Friday five-a-side?", ["yes", "no"]) -> "football/office 2" then 11)
    ::V(11, if Is("football/office 2", "yes") then 12 else 13)
    ::V(12, do Say("Kick-off is at half six") then 13)
    ::V(13, do Navigate("office 1") then 14)
    ::V(14, do Ask("", "Do you want to play in the Friday five-a-side?", ["yes", "no"]) -> "football/office 1" then 15)
    ::V(15, if Is("football/office 1", "yes") then 16 else 17)
    ::V(16, do Say("Kick-off is at half six") then 17)
    ::V(17, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, for_each, message, british, teacher_answers]
  note: The offices off the west corridor are 1 to 4, nearest first (4, 3, 2, 1); Tom is away, so office 2 answers 'not here'. One If after each question.
- text: She's left her headlights on in the car park - could you go and tell her?
  asks: Who should I tell? I don't know who 'she' is.
  about: which person 'she' is
  tags: [people, ambiguous, pronoun, message, context]
- text: Can you see if the server room's still really warm? It was roasting in there yesterday.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room
  tags: [refused, locked, context, several_sentences]
- text: Let Daniel know his 11 o'clock visitor is sitting in reception.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Say("Your 11 o'clock visitor is waiting in reception") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message]
- text: can u ask sofai if she cn cover the front desk tmrw morning
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Can you cover the front desk tomorrow morning?", ["yes", "no"]) -> "desk/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, typo, terse, teacher_answers]
  note: '''sofai'' is a slip for Sofia, the only name near it.'
- text: Ask Priya if she's booked a room for the interviews yet. If not, tell her meeting room 1 is free all afternoon.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Have you booked a room for the interviews yet?", ["yes", "no"]) -> "room/Priya" then 3)
    ::V(3, if Is("room/Priya", "no") then 4 else 5)
    ::V(4, do Say("Meeting room 1 is free all afternoon") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, several_sentences, teacher_answers]
- text: ask ben if hes coming to the 3 oclock. if he is tell him its in the boardroom now, otherwise tell him i'll send him the notes
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Ben" then 3)
    ::V(3, if Is("meeting/Ben", "yes") then 4 else 6)
    ::V(4, do Say("The 3 o'clock meeting is in the boardroom now") then 5)
    ::V(5, end)
    ::V(6, do Say("You'll be sent the notes from the 3 o'clock meeting") then 5)
    ::nil)
  tags: [people, yes_no, if_so, otherwise, message, terse, typo, several_sentences]
  note: 'Ben''s 3 o''clock topic says no: he hears about the notes.'
- text: Check each meeting room for a plant, and wherever there is one, take a picture so I can see if it needs water.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("plant") -> "plant/meeting room 4" then 3)
    ::V(3, if Is("plant/meeting room 4", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("meeting room 3") then 6)
    ::V(6, do LookFor("plant") -> "plant/meeting room 3" then 7)
    ::V(7, if Is("plant/meeting room 3", "yes") then 8 else 9)
    ::V(8, do Photo() then 9)
    ::V(9, do Navigate("meeting room 1") then 10)
    ::V(10, do LookFor("plant") -> "plant/meeting room 1" then 11)
    ::V(11, if Is("plant/meeting room 1", "yes") then 12 else 13)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("meeting room 2") then 14)
    ::V(14, do LookFor("plant") -> "plant/meeting room 2" then 15)
    ::V(15, if Is("plant/meeting room 2", "yes") then 16 else 17)
    ::V(16, do Photo() then 17)
    ::V(17, end)
    ::nil)
  tags: [every, rooms, lookfor, if_so, photo, context]
  note: Every meeting room, nearest first (4, 3, 1, 2); the boardroom and meeting room 2 have plants.
- text: Secret Santa time! Ask Sofia, Lena and Ben whether they want the limit at £10 or £20, then let me know how the votes split.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want the Secret Santa limit at £10 or £20?", ["£10", "£20"]) -> "limit/Sofia" then 3)
    ::V(3, do Navigate("Lena's office") then 4)
    ::V(4, do Ask("Lena", "Do you want the Secret Santa limit at £10 or £20?", ["£10", "£20"]) -> "limit/Lena" then 5)
    ::V(5, do Navigate("Ben's office") then 6)
    ::V(6, do Ask("Ben", "Do you want the Secret Santa limit at £10 or £20?", ["£10", "£20"]) -> "limit/Ben" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count limit = £10} for £10 and {count limit = £20} for £20") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, choices, list, come_back, british, several_sentences, teacher_answers]
- text: Can you shove the lobby sofa over by the window? Oh, and ask Aisha if she's joining us for drinks after work.
  refuses: I have no arm, so I can't carry or pick up things
  what: moving the sofa
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Are you joining us for drinks after work?", ["yes", "no"]) -> "drinks/Aisha" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, no_arm, people, yes_no, british, several_sentences, teacher_answers]
  note: The question to Aisha stands on its own; moving the sofa is left out.
- text: The new starter, Felix, arrives on Monday. Can you ask Hannah if she'd be willing to be his buddy for the first week?
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you be willing to be Felix's buddy for his first week?", ["yes", "no"]) -> "buddy/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, polite, several_sentences, teacher_answers]
  note: 'Felix is not a person of the world: he is only context for the question.'
- text: Ask Tom if he's sent the invoice to the Dutch client. Let me know what he says.
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do Ask("Tom", "Have you sent the invoice to the Dutch client?", ["yes", "no"]) -> "invoice/Tom" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Tom: {invoice/Tom}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, away, come_back, report, several_sentences]
  note: 'Tom is away today: the Ask keeps ''not here'', and that is what is reported.'
- text: Ask Maya if she wants the morning or afternoon slot with the photographer; if she picks the morning, tell her to be in the lobby for 9.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Do you want the morning or the afternoon slot with the photographer?", ["morning", "afternoon"]) -> "slot/Maya" then 3)
    ::V(3, if Is("slot/Maya", "morning") then 4 else 5)
    ::V(4, do Say("Please be in the lobby for 9") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, if_so, message, design_lab, teacher_answers]
- text: 'Every meeting room: is anyone in there? If there is, ask them if they''ll be finished by 4.'
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, if Is("person/meeting room 4", "yes") then 4 else 5)
    ::V(4, do Ask("", "Will you be finished by 4?", ["yes", "no"]) -> "finish/meeting room 4" then 5)
    ::V(5, do Navigate("meeting room 3") then 6)
    ::V(6, do LookFor("person") -> "person/meeting room 3" then 7)
    ::V(7, if Is("person/meeting room 3", "yes") then 8 else 9)
    ::V(8, do Ask("", "Will you be finished by 4?", ["yes", "no"]) -> "finish/meeting room 3" then 9)
    ::V(9, do Navigate("meeting room 1") then 10)
    ::V(10, do LookFor("person") -> "person/meeting room 1" then 11)
    ::V(11, if Is("person/meeting room 1", "yes") then 12 else 13)
    ::V(12, do Ask("", "Will you be finished by 4?", ["yes", "no"]) -> "finish/meeting room 1" then 13)
    ::V(13, do Navigate("meeting room 2") then 14)
    ::V(14, do LookFor("person") -> "person/meeting room 2" then 15)
    ::V(15, if Is("person/meeting room 2", "yes") then 16 else 17)
    ::V(16, do Ask("", "Will you be finished by 4?", ["yes", "no"]) -> "finish/meeting room 2" then 17)
    ::V(17, end)
    ::nil)
  tags: [every, rooms, anyone_in, lookfor, whoever, if_so, yes_no, terse, several_sentences]
  note: Nearest first; whoever is found in a room is asked there. Nobody is in the meeting rooms today.
- text: go to the robotcs lab and chek the robot arm is still ther. tell me
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("robot arm") -> "arm/robotics lab" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("The robot arm in the robotics lab: {arm/robotics lab}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, lookfor, come_back, typo, terse, several_sentences]
- text: Ask whoever's in the office next to Ben's whether they borrowed my stapler.
  asks: 'Which office: office 10 (Lena''s) or office 12 (Hannah''s)? Both are next to Ben''s.'
  about: which office is meant (offices 10 and 12 are both next to Ben's)
  tags: [people, ambiguous, rooms, whoever]
- text: Ask Lena, Hannah and Ben if they've sorted their parking permits yet, and let me know who hasn't.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you sorted your parking permit yet?", ["yes", "no"]) -> "permit/Lena" then 3)
    ::V(3, do Navigate("Hannah's office") then 4)
    ::V(4, do Ask("Hannah", "Have you sorted your parking permit yet?", ["yes", "no"]) -> "permit/Hannah" then 5)
    ::V(5, do Navigate("Ben's office") then 6)
    ::V(6, do Ask("Ben", "Have you sorted your parking permit yet?", ["yes", "no"]) -> "permit/Ben" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("No parking permit yet: {which permit = no}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, people, yes_no, list, come_back, teacher_answers]
- text: 'daniel: ok to move ur 1-to-1 to thurs? y/n'
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Is it OK to move your one-to-one to Thursday?", ["yes", "no"]) -> "move/Daniel" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse, typo, teacher_answers]
  note: 'Nothing is to be reported: no ''tell me''.'
- text: Have a look whether anyone's in the robotics lab - if nobody is, take a photo of the workbench so I can see if it's been tidied.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("person") -> "person/robotics lab" then 3)
    ::V(3, if Is("person/robotics lab", "no") then 4 else 6)
    ::V(4, do LookAt("workbench") then 5)
    ::V(5, do Photo() then 6)
    ::V(6, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, if_not, photo]
  note: Nothing is to be reported; the photo is of the workbench, from where the robot stands.
- text: Take photos of the tables in meeting room 2 and then the kitchen, please.
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookAt("meeting table 2") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("kitchen") then 5)
    ::V(5, do LookAt("kitchen table") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, list, photo, polite]
  note: A list in the order given; each room's own table.
- text: Could you ask Wei whether he
  asks: What should I ask Wei? Your message stops after 'whether he'.
  about: the question to put to Wei (the sentence stops)
  tags: [people, ambiguous, cut_off, polite]
- text: Does anybody fancy a coffee run at 3? Go round everyone who's in and tell me how many say yes.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Aisha" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Priya" then 7)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Wei" then 9)
    ::V(9, do Navigate("Sofia's office") then 10)
    ::V(10, do Ask("Sofia", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Sofia" then 11)
    ::V(11, do Navigate("Daniel's office") then 12)
    ::V(12, do Ask("Daniel", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Daniel" then 13)
    ::V(13, do Navigate("Hannah's office") then 14)
    ::V(14, do Ask("Hannah", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Hannah" then 15)
    ::V(15, do Navigate("Ben's office") then 16)
    ::V(16, do Ask("Ben", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Ben" then 17)
    ::V(17, do Navigate("design lab") then 18)
    ::V(18, do Ask("Maya", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Maya" then 19)
    ::V(19, do Ask("Jun", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Jun" then 20)
    ::V(20, do Navigate("Lena's office") then 21)
    ::V(21, do Ask("Lena", "Do you fancy a coffee run at 3?", ["yes", "no"]) -> "coffee/Lena" then 22)
    ::V(22, do Navigate("home") then 23)
    ::V(23, do Say("{count coffee = yes} of {count coffee} fancy a coffee run") then 24)
    ::V(24, end)
    ::nil)
  tags: [every, people, yes_no, count, come_back, report, british, several_sentences]
  note: Everybody here today, nearest first; each answers from their coffee topic.
- text: Find out if Lena's lost her badge again and, if she has, fetch the spare one from reception for her.
  refuses: I have no arm, so I can't carry or pick up things
  what: fetching the spare badge
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you lost your badge again?", ["yes", "no"]) -> "badge/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, if_so, teacher_answers]
  note: The question stands on its own; the fetching is left out.
- text: ask everyone in there whether they want the blinds down
  asks: Where should I ask? I don't know which room 'there' is.
  about: which room 'there' is
  tags: [every, ambiguous, pronoun, everyone_in, terse]
- text: Can you check with Aisha whether she got the email about the new holiday policy? If she didn't, come and tell me and I'll resend it.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Did you get the email about the new holiday policy?", ["yes", "no"]) -> "email/Aisha" then 3)
    ::V(3, if Is("email/Aisha", "no") then 4 else 6)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Aisha didn't get the email about the new holiday policy") then 6)
    ::V(6, end)
    ::nil)
  tags: [people, yes_no, if_not, come_back, report, polite, several_sentences, teacher_answers]
  note: Only a 'no' is to be reported, so only then does the robot come back.
- text: Someone's been raiding the biscuit stash in the store cupboards :) can you check each one for anybody lurking?
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("person") -> "person/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("person") -> "person/store cupboard 2" then 5)
    ::V(5, end)
    ::nil)
  tags: [every, rooms, lookfor, person, locked, chatty, context]
  note: Store cupboard 3 is locked and left out (said when the task is built); no report was asked for.
- text: Tell Priya's manager the report's going to be late.
  asks: Who is Priya's manager? I don't know who manages whom here.
  about: who Priya's manager is
  tags: [people, ambiguous, unknown_person, message]
- text: ask ben if hes got a spare monitor cable n then see if the kitchen's got a first aid kit. tell me both when ur back
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Have you got a spare monitor cable?", ["yes", "no"]) -> "cable/Ben" then 3)
    ::V(3, do Navigate("kitchen") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/kitchen" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Ben has a spare monitor cable: {cable/Ben}. A first-aid kit in the kitchen: {kit/kitchen}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, people, yes_no, lookfor, come_back, report, typo, terse, several_sentences, teacher_answers]
- text: I've left my laptop charger in store cupboard 3 - can you check it's still there?
  refuses: store cupboard 3 is locked, and I can't open doors
  what: going into store cupboard 3
  tags: [refused, locked, context]
- text: Ask Hannah whether she'd like her new chair in black or grey. If it's grey, tell her that'll take an extra week.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you like your new chair in black or grey?", ["black", "grey"]) -> "chair/Hannah" then 3)
    ::V(3, if Is("chair/Hannah", "grey") then 4 else 5)
    ::V(4, do Say("A grey chair will take an extra week") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, if_so, message, british, several_sentences, teacher_answers]
- text: Whoever's in meeting room 1 - ask them if they've finished with the projector.
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do Ask("", "Have you finished with the projector?", ["yes", "no"]) -> "projector/meeting room 1" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, whoever, terse]
  note: 'Nobody is in meeting room 1 today: the Ask keeps ''not here''.'
- text: I'm putting a sushi order in. Ask Hannah and Jun what they'd like - salmon, tuna or veggie - and tell me their answers when you're back.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "What would you like from the sushi order: salmon, tuna or veggie?", ["salmon", "tuna", "veggie"]) -> "sushi/Hannah" then 3)
    ::V(3, do Navigate("design lab") then 4)
    ::V(4, do Ask("Jun", "What would you like from the sushi order: salmon, tuna or veggie?", ["salmon", "tuna", "veggie"]) -> "sushi/Jun" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each sushi}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, choices, list, come_back, context, several_sentences, teacher_answers]
- text: Go to every office east of the lobby and ask whoever's there if they'd like a new mouse mat. I need a count.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Would you like a new mouse mat?", ["yes", "no"]) -> "mousemat/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do Ask("", "Would you like a new mouse mat?", ["yes", "no"]) -> "mousemat/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do Ask("", "Would you like a new mouse mat?", ["yes", "no"]) -> "mousemat/office 7" then 7)
    ::V(7, do Navigate("office 8") then 8)
    ::V(8, do Ask("", "Would you like a new mouse mat?", ["yes", "no"]) -> "mousemat/office 8" then 9)
    ::V(9, do Navigate("office 13") then 10)
    ::V(10, do Ask("", "Would you like a new mouse mat?", ["yes", "no"]) -> "mousemat/office 13" then 11)
    ::V(11, do Navigate("office 14") then 12)
    ::V(12, do Ask("", "Would you like a new mouse mat?", ["yes", "no"]) -> "mousemat/office 14" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("{count mousemat = yes} would like a new mouse mat") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, count, come_back, report, several_sentences, teacher_answers]
  note: The east offices (5 to 8, 13 and 14) in the nearest-first order of every office; Grace is away and 13 and 14 are empty, so they answer 'not here'.
- text: The step ladder's wandered off again. Try store cupboard 2 first, then meeting room 2, and when you find it take a photo.
  program: |
    P(V(1, do Navigate("store cupboard 2") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 2" then 3)
    ::V(3, if Is("ladder/store cupboard 2", "yes") then 4 else 6)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::V(6, do Navigate("meeting room 2") then 7)
    ::V(7, do LookFor("ladder") -> "ladder/meeting room 2" then 8)
    ::V(8, if Is("ladder/meeting room 2", "yes") then 9 else 5)
    ::V(9, do Photo() then 5)
    ::nil)
  tags: [mixed, when_found, lookfor, list, photo, context, british, several_sentences]
  note: The order given; meeting room 2 only if store cupboard 2 has not got it. The ladder is in store cupboard 1, so neither finds it.
- text: Go into the server room and reboot the router, then ask Daniel if the internet's back.
  refuses: 'the server room is locked, and I can''t open doors (nor reboot anything: I have no arm)'
  what: rebooting the router (and so asking Daniel whether the internet is back)
  tags: [refused, locked, no_arm, people]
  note: 'The question only makes sense after the reboot: no program.'
- text: Check the kitchen on the third floor for milk.
  asks: This building has one floor, with one kitchen. Do you mean that kitchen?
  about: which kitchen (there is no third floor)
  tags: [lookfor, ambiguous, unknown_room, terse]
- text: How many of Marco, Aisha and Priya fancy pizza for the team lunch on Friday? Let me know.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you fancy pizza for the team lunch on Friday?", ["yes", "no"]) -> "pizza/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Do you fancy pizza for the team lunch on Friday?", ["yes", "no"]) -> "pizza/Aisha" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Do you fancy pizza for the team lunch on Friday?", ["yes", "no"]) -> "pizza/Priya" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count pizza = yes} of {count pizza} fancy pizza for the team lunch") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back, british, several_sentences]
  note: 'The question names lunch, so each answers from their lunch topic: Marco and Aisha yes, Priya no.'
- text: Check whether the kitchen's empty; if it is, ask Ben if he wants to use it for his team huddle.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("person") -> "person/kitchen" then 3)
    ::V(3, if Is("person/kitchen", "no") then 4 else 6)
    ::V(4, do Navigate("Ben's office") then 5)
    ::V(5, do Ask("Ben", "Do you want to use the kitchen for your team huddle?", ["yes", "no"]) -> "huddle/Ben" then 6)
    ::V(6, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, if_not, people, yes_no, teacher_answers]
- text: Ask Sofia whether she'd prefer to present in person or over Teams on Thursday. Report back please.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Would you prefer to present in person or over Teams on Thursday?", ["in person", "over Teams"]) -> "present/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Sofia would prefer to present {present/Sofia}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, polite, several_sentences, teacher_answers]
- text: Look in the kitchen, meeting room 3 and the boardroom for a whiteboard and tell me which ones have one.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("whiteboard") -> "whiteboard/kitchen" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("whiteboard") -> "whiteboard/meeting room 3" then 5)
    ::V(5, do Navigate("boardroom") then 6)
    ::V(6, do LookFor("whiteboard") -> "whiteboard/meeting room 4" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("A whiteboard in {which whiteboard = yes}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, list, rooms, lookfor, come_back]
  note: A list in the order given; the boardroom is meeting room 4.
- text: Take a picture of the printer in the print room - no wait, the one in the design lab.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookAt("printer 2") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [mixed, photo, self_correction]
  note: The design lab's printer is printer 2.
- text: Ask Wei if he's happy to chair the 3 o'clock. Either way, come back and tell me.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you happy to chair the 3 o'clock meeting?", ["yes", "no"]) -> "chair/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei is happy to chair the 3 o'clock: {chair/Wei}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, several_sentences]
  note: Wei's 3 o'clock topic says yes.
- text: Could you ask everyone in the design studio whether they'd like a standing desk or a normal one? For anyone who says standing, tell them to fill in the form on the intranet.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Would you like a standing desk or a normal one?", ["a standing desk", "a normal one"]) -> "desk/Jun" then 3)
    ::V(3, if Is("desk/Jun", "a standing desk") then 4 else 5)
    ::V(4, do Say("Please fill in the form on the intranet") then 5)
    ::V(5, do Ask("Maya", "Would you like a standing desk or a normal one?", ["a standing desk", "a normal one"]) -> "desk/Maya" then 6)
    ::V(6, if Is("desk/Maya", "a standing desk") then 7 else 8)
    ::V(7, do Say("Please fill in the form on the intranet") then 8)
    ::V(8, do Ask("Leo", "Would you like a standing desk or a normal one?", ["a standing desk", "a normal one"]) -> "desk/Leo" then 9)
    ::V(9, if Is("desk/Leo", "a standing desk") then 10 else 11)
    ::V(10, do Say("Please fill in the form on the intranet") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, everyone_in, design_lab, choices, for_each, message, polite, several_sentences, teacher_answers]
  note: 'The design studio is the design lab: Jun, Maya and Leo (away: ''not here''), one If after each question.'
- text: anyone in the canteen?
  asks: There's no canteen here. Do you mean the kitchen?
  about: which room 'the canteen' is (perhaps the kitchen)
  tags: [report, ambiguous, unknown_room, anyone_in, terse]
- text: Could you water the plant in office 6? And while you're there, ask Sofia if she's OK for the 3 o'clock.
  refuses: I have no arm, so I can't carry or pick up things
  what: watering the plant
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Are you OK for the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, no_arm, people, yes_no, polite, several_sentences]
  note: Office 6 is Sofia's office; her 3 o'clock topic says no. The watering is left out.
- text: Omar's meant to be back from leave today - can you see if he's at his desk and tell me?
  program: |
    P(V(1, do Navigate("Omar's office") then 2),
    V(2, do LookFor("person") -> "person/office 9" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Someone at Omar's desk: {person/office 9}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, people, away, come_back, context]
  note: Omar is away in the world file, so the look finds nobody.
- text: Ask Priya and Aisha if they want to sit at table 1 or table 2 at the awards dinner, and tell me what they pick.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you want to sit at table 1 or table 2 at the awards dinner?", ["table 1", "table 2"]) -> "seat/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Do you want to sit at table 1 or table 2 at the awards dinner?", ["table 1", "table 2"]) -> "seat/Aisha" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each seat}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, choices, list, come_back, teacher_answers]
- text: Go round both labs and ask whoever's there if they've seen my red notebook.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("", "Have you seen a red notebook?", ["yes", "no"]) -> "notebook/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do Ask("", "Have you seen a red notebook?", ["yes", "no"]) -> "notebook/robotics lab" then 5)
    ::V(5, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, teacher_answers]
  note: Every lab, nearest first; whoever is nearest in the design lab answers; nobody is in the robotics lab, so it answers 'not here'.
- text: 'Start with Daniel, then Sofia, then Wei: does anyone want a lift to the station at 6? Let me know who does.'
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Do you want a lift to the station at 6?", ["yes", "no"]) -> "lift/Daniel" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Do you want a lift to the station at 6?", ["yes", "no"]) -> "lift/Sofia" then 5)
    ::V(5, do Navigate("Wei's office") then 6)
    ::V(6, do Ask("Wei", "Do you want a lift to the station at 6?", ["yes", "no"]) -> "lift/Wei" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Wants a lift to the station: {which lift = yes}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, people, yes_no, list, come_back, several_sentences, teacher_answers]
  note: A list in the order given.
- text: Ask the person in the corner office if they want the spare heater.
  asks: Which office is the corner office? Offices 1 and 9 are at the west end of the building and office 8 at the east end.
  about: which office 'the corner office' is
  tags: [people, ambiguous, rooms, whoever]
- text: Pop into each meeting room and announce that the fire alarm test is at 11 - just say it out loud in each one.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do Say("The fire alarm test is at 11") then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do Say("The fire alarm test is at 11") then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do Say("The fire alarm test is at 11") then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do Say("The fire alarm test is at 11") then 9)
    ::V(9, end)
    ::nil)
  tags: [every, rooms, message, british]
  note: Every meeting room, nearest first; said whether or not anyone is in.
- text: Ask Aisha — actually no, ask Marco — whether he wants the Monday or the Friday off for the bank holiday swap, and let me know.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want the Monday or the Friday off for the bank holiday swap?", ["Monday", "Friday"]) -> "dayoff/Marco" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Marco would like the {dayoff/Marco} off") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, self_correction, come_back, report, teacher_answers]
- text: Ask Lena, Ben and Hannah if they're coming to Friday's drinks; anyone who is, tell them it's at the Red Lion now.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you coming to Friday's drinks?", ["yes", "no"]) -> "drinks/Lena" then 3)
    ::V(3, if Is("drinks/Lena", "yes") then 4 else 5)
    ::V(4, do Say("Friday's drinks are at the Red Lion now") then 5)
    ::V(5, do Navigate("Ben's office") then 6)
    ::V(6, do Ask("Ben", "Are you coming to Friday's drinks?", ["yes", "no"]) -> "drinks/Ben" then 7)
    ::V(7, if Is("drinks/Ben", "yes") then 8 else 9)
    ::V(8, do Say("Friday's drinks are at the Red Lion now") then 9)
    ::V(9, do Navigate("Hannah's office") then 10)
    ::V(10, do Ask("Hannah", "Are you coming to Friday's drinks?", ["yes", "no"]) -> "drinks/Hannah" then 11)
    ::V(11, if Is("drinks/Hannah", "yes") then 12 else 13)
    ::V(12, do Say("Friday's drinks are at the Red Lion now") then 13)
    ::V(13, end)
    ::nil)
  tags: [people, yes_no, list, for_each, message, british, teacher_answers]
  note: A list in the order given; one If after each question.
- text: Priya and Aisha both wanted the boardroom on Thursday. Can you ask her if she still needs it?
  asks: Which of them should I ask, Priya or Aisha?
  about: who 'her' is (Priya or Aisha)
  tags: [people, ambiguous, pronoun, context, several_sentences]
- text: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Do you want the heating turned up or down?", ["up", "down"]) -> "heating/office 8" then 17)
    ::V(17, do Navigate("home") then 18)
    ::V(18, do Say("{count heating = up} want it up and {count heating = down} want it down") then 19)
    ::V(19, end)
    ::nil)
  tags: [every, rooms, whoever, choices, count, come_back, report, context, british, several_sentences, teacher_answers]
  note: 'South row: offices 1 to 8, nearest first (4, 3, 2, 1, 5, 6, 7, 8); Tom and Grace are away, so offices 2 and 8 answer ''not here''.'
- text: Can you pick my prescription up from reception and leave it on my desk?
  refuses: I have no arm, so I can't carry or pick up things
  what: picking up the prescription and leaving it on the desk
  tags: [refused, carrying, polite]
- text: I need a printer up on the north side. Check the robotics lab first, then the design lab, and tell me where there is one.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("printer") -> "printer/robotics lab" then 3)
    ::V(3, if Is("printer/robotics lab", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("There is a printer in the robotics lab") then 6)
    ::V(6, end)
    ::V(7, do Navigate("design lab") then 8)
    ::V(8, do LookFor("printer") -> "printer/design lab" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("printer/design lab", "yes") then 11 else 12)
    ::V(11, do Say("There is a printer in the design lab") then 6)
    ::V(12, do Say("I could not find a printer in the robotics lab or the design lab") then 6)
    ::nil)
  tags: [mixed, when_found, lookfor, list, come_back, report, context, several_sentences]
  note: The order given; the design lab only if the robotics lab has none.
- text: Ask Sofia if she wants tea or coffee and then ask the other one the same.
  asks: Who is 'the other one'? I can ask Sofia, but who should I ask after her?
  about: who 'the other one' is
  tags: [people, ambiguous, pronoun, choices]
- text: Go and tell Daniel.
  asks: What should I tell Daniel?
  about: the message for Daniel (none is given)
  tags: [people, ambiguous, message, terse]
