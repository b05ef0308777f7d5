# Errands (held out, never tuned on): 30 siblings of corpus/errands/fresh5.yaml, by its author. Format: corpus/errands/README.md.

- text: hey can u check w/ Wei if he got the delivery this morning? lmk
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Did you get the delivery this morning?", ["yes", "no"]) -> "delivery/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei says {delivery/Wei}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, report, text_speak, terse]

- text: Go and ask Steve whether he's finished the slides for Friday.
  asks: Who is Steve? I don't know anyone called Steve who works here.
  about: who Steve is (nobody of that name in the building)
  tags: [ambiguous, unknown_person, people, yes_no]

- text: Can you check which of the east offices have somebody in right now? That's 5, 6, 7 and 8. Report back.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do LookFor("person") -> "person/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do LookFor("person") -> "person/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do LookFor("person") -> "person/office 7" then 7)
    ::V(7, do Navigate("office 8") then 8)
    ::V(8, do LookFor("person") -> "person/office 8" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("There is someone in {which person = yes}.") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, subset, look, person, report, multi_sentence]

- text: Take a picture of the whiteboard in the boardroom please. Someone left notes on it after the board meeting and I'd like to keep them.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookAt("whiteboard 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, background, multi_sentence, polite]

- text: Good morning! We've got the quarterly review in the boardroom this afternoon and I'm trying to get numbers together. Could you go and ask Marco and Daniel whether they're coming to the 3 o'clock, and then come back and let me know what each of them said? Thank you so much.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you coming to the 3 o'clock?", ["yes", "no"]) -> "coming/Marco" then 3)
    ::V(3, do Navigate("Daniel's office") then 4)
    ::V(4, do Ask("Daniel", "Are you coming to the 3 o'clock?", ["yes", "no"]) -> "coming/Daniel" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each coming}.") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, list_order, yes_no, come_back, report, each, wordy, polite, background, multi_sentence, thanks]

- text: Ask Tom if he's posted the parcel to the Berlin office. If he's not in, tell Aisha instead that it still needs posting.
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do Ask("Tom", "Have you posted the parcel to the Berlin office?", ["yes", "no"]) -> "posted/Tom" then 3)
    ::V(3, if Is("posted/Tom", "not here") then 4 else 6)
    ::V(4, do Navigate("Aisha's office") then 5)
    ::V(5, do Say("The parcel to the Berlin office still needs posting.") then 6)
    ::V(6, end)
    ::nil)
  note: Tom is away today, so the branch is taken
  tags: [people, yes_no, away, if_not_here, message, multi_sentence]

- text: Go to meeting room 2 and tell whoever's in there that they need to wrap up, the room's booked from 11.
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do Say("Please wrap up: this room is booked from 11.") then 3)
    ::V(3, end)
    ::nil)
  tags: [message, whoever, place]

- text: Facilities want to know how the plants are getting on. Take a photo of each plant in the building for them.
  program: |
    P(V(1, do Navigate("plant 1") then 2),
    V(2, do LookAt("plant 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("plant 3") then 5)
    ::V(5, do LookAt("plant 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("plant 2") then 8)
    ::V(8, do LookAt("plant 2") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("plant 4") then 11)
    ::V(11, do LookAt("plant 4") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, end)
    ::nil)
  tags: [every, photo, things, background, multi_sentence]

- text: Go to the library and see if Jun left his notebook in there.
  asks: Where is the library? There's no library on this floor.
  about: which room 'the library' is (the building has none)
  tags: [ambiguous, unknown_place, look]

- text: Check all the store cupboards for the step ladder and tell me where it is.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("ladder") -> "ladder/store cupboard 2" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("The step ladder is in {which ladder = yes}.") then 7)
    ::V(7, end)
    ::nil)
  note: 'store cupboard 3 is locked: every() leaves it out, and the robot says so'
  tags: [every, look, report, which, locked_left_out]

- text: Swing by Lena's and find out if she's joining us for lunch, then head back here and fill me in.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you joining us for lunch?", ["yes", "no"]) -> "lunch/Lena" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Lena says {lunch/Lena}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, american]

- text: Go and take a photo of the printer.
  asks: 'Which printer: the one in the print room or the one in the design lab?'
  about: which of the two printers
  tags: [ambiguous, which_one, photo]

- text: Wait ten minutes, then go and ask Ben if he's free for a quick chat. Let me know what he says.
  program: |
    P(V(1, do Wait(600) then 2),
    V(2, do Navigate("Ben's office") then 3)
    ::V(3, do Ask("Ben", "Are you free for a quick chat?", ["yes", "no"]) -> "chat/Ben" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Ben says {chat/Ben}.") then 6)
    ::V(6, end)
    ::nil)
  tags: [wait, people, yes_no, report, multi_sentence]

- text: Go through every office and ask whoever's there whether they've had the fire drill email. Tell me how many said no.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Have you had the fire drill email?", ["yes", "no"]) -> "email/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("{count email = no} said no.") then 31)
    ::V(31, end)
    ::nil)
  note: 'every office, nearest first; Ben has no fire drill answer (scripted: yes)'
  tags: [every, whoever, yes_no, count, report]

- text: Go to meeting room 3, sorry, I mean meeting room 4, and give me a shout if the first aid kit's in there.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("first-aid kit") -> "first-aid kit/meeting room 4" then 3)
    ::V(3, if Is("first-aid kit/meeting room 4", "yes") then 4 else 6)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("The first-aid kit is in meeting room 4.") then 6)
    ::V(6, end)
    ::nil)
  tags: [self_correction, look, if_so, report]

- text: Check both labs and tell me which of them have people in at the moment.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("person") -> "person/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("person") -> "person/robotics lab" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("There are people in {which person = yes}.") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, look, person, report, which]

- text: Tell her the taxi's waiting outside.
  asks: Who should I tell? I don't know who 'her' is.
  about: which person 'her' is
  tags: [ambiguous, pronoun, message]

- text: For the safety audit, could you photograph every fire extinguisher on the floor?
  program: |
    P(V(1, do Navigate("fire extinguisher 1") then 2),
    V(2, do LookAt("fire extinguisher 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("fire extinguisher 2") then 5)
    ::V(5, do LookAt("fire extinguisher 2") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("fire extinguisher 3") then 8)
    ::V(8, do LookAt("fire extinguisher 3") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, end)
    ::nil)
  tags: [every, photo, things, polite, background]

- text: Look for a first-aid kit in the meeting rooms, nearest first, and stop as soon as you find one. Then come and tell me which room it was in.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("first-aid kit") -> "first-aid kit/meeting room 4" then 3)
    ::V(3, if Is("first-aid kit/meeting room 4", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("There's a first-aid kit in meeting room 4.") then 6)
    ::V(6, end)
    ::V(7, do Navigate("meeting room 3") then 8)
    ::V(8, do LookFor("first-aid kit") -> "first-aid kit/meeting room 3" then 9)
    ::V(9, if Is("first-aid kit/meeting room 3", "yes") then 10 else 12)
    ::V(10, do Navigate("home") then 11)
    ::V(11, do Say("There's a first-aid kit in meeting room 3.") then 6)
    ::V(12, do Navigate("meeting room 1") then 13)
    ::V(13, do LookFor("first-aid kit") -> "first-aid kit/meeting room 1" then 14)
    ::V(14, if Is("first-aid kit/meeting room 1", "yes") then 15 else 17)
    ::V(15, do Navigate("home") then 16)
    ::V(16, do Say("There's a first-aid kit in meeting room 1.") then 6)
    ::V(17, do Navigate("meeting room 2") then 18)
    ::V(18, do LookFor("first-aid kit") -> "first-aid kit/meeting room 2" then 19)
    ::V(19, if Is("first-aid kit/meeting room 2", "yes") then 20 else 22)
    ::V(20, do Navigate("home") then 21)
    ::V(21, do Say("There's a first-aid kit in meeting room 2.") then 6)
    ::V(22, do Navigate("home") then 23)
    ::V(23, do Say("I didn't find a first-aid kit in any of the meeting rooms.") then 6)
    ::nil)
  note: each next room only when the one before had none; the report says which
  tags: [every, look, until_found, when_found, report, multi_sentence]

- text: Can you ask the new intern if she's found the kitchen ok?
  asks: Who is the new intern? I don't know their name or where they sit.
  about: who 'the new intern' is
  tags: [ambiguous, unknown_person, people, yes_no]

- text: photo of the boardroom table. go.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookAt("boardroom table") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, terse]

- text: Ask Marco if he wants his coffee black or with milk. If he says with milk, tell him sorry, the fridge is out of milk.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want your coffee black or with milk?", ["black", "with milk"]) -> "coffee/Marco" then 3)
    ::V(3, if Is("coffee/Marco", "with milk") then 4 else 5)
    ::V(4, do Say("Sorry, the fridge is out of milk.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choice, if_they_say, message]

- text: We're restocking the first aid kits next week. Take a photo of each one so I can see what's in them.
  program: |
    P(V(1, do Navigate("first-aid kit 4") then 2),
    V(2, do LookAt("first-aid kit 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("first-aid kit 1") then 5)
    ::V(5, do LookAt("first-aid kit 1") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("first-aid kit 2") then 8)
    ::V(8, do LookAt("first-aid kit 2") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("first-aid kit 3") then 11)
    ::V(11, do LookAt("first-aid kit 3") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("first-aid kit 5") then 14)
    ::V(14, do LookAt("first-aid kit 5") then 15)
    ::V(15, do Photo() then 16)
    ::V(16, end)
    ::nil)
  tags: [every, photo, things, background, multi_sentence]

- text: Grab a photo of the vending machine for me, it's been eating coins again.
  asks: I don't know of a vending machine on this floor. Where is it?
  about: the vending machine (not in the building)
  tags: [ambiguous, unknown_thing, photo]

- text: Are any of the meeting rooms empty right now? Check them all and tell me which ones are free.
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
    ::V(10, do Say("Free right now: {which person = no}.") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, look, person, report, which, question_to_robot]

- text: Ask Daniel if he wants tea, actually no, make that coffee, and tell me what he says.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Do you want coffee?", ["yes", "no"]) -> "coffee/Daniel" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Daniel says {coffee/Daniel}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, self_correction, report]

- text: Check with Aisha whether she got her parcel. If not, tell her it's at the front desk. Either way, come back and tell me what she said.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Did you get your parcel?", ["yes", "no"]) -> "parcel/Aisha" then 3)
    ::V(3, if Is("parcel/Aisha", "no") then 4 else 5)
    ::V(4, do Say("Your parcel is at the front desk.") then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Aisha says {parcel/Aisha}.") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, if_not, message, come_back, report, multi_sentence]

- text: sofia - lunch? y/n
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want lunch?", ["yes", "no"]) -> "lunch/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Sofia: {lunch/Sofia}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, report, terse, text_speak]

- text: Knock on each office along the west corridor and ask whoever answers if they'd sign up for a first-aid course. Tell me how many would.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Would you sign up for a first-aid course?", ["yes", "no"]) -> "course/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Would you sign up for a first-aid course?", ["yes", "no"]) -> "course/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Would you sign up for a first-aid course?", ["yes", "no"]) -> "course/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Would you sign up for a first-aid course?", ["yes", "no"]) -> "course/office 1" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count course = yes} would sign up.") then 11)
    ::V(11, end)
    ::nil)
  note: offices 1-4 open onto the west corridor; every()'s order kept
  tags: [every, subset, whoever, yes_no, count, report]

- text: Someone thinks they left a laptop charger in meeting room 3. Go and take a photo of the table in there so I can see if it's still there.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookAt("meeting table 3") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, background, multi_sentence]
