# Errands (held out, a second fresh batch): every kind at once. Scored, never tuned on; drawn at
# random (3 of every 10 written) from the same batch as corpus/errands/fresh2.yaml.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Could you pop round to Aisha's and ask if she'd like to join the lunchtime yoga class on Wednesdays? No rush.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Would you like to join the lunchtime yoga class on Wednesdays?", ["yes", "no"]) -> "yoga/Aisha" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, polite, british, several_sentences, teacher_answers]
  note: '''lunchtime'' is not Aisha''s ''lunch'' topic (whole words): the teacher is asked during the run.'
- text: So, um, the wifi on the east side keeps dropping out. Can you ask Sofia whether hers has been OK today?
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Has your wifi been OK today?", ["yes", "no"]) -> "wifi/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, filler, several_sentences, teacher_answers]
  note: The first sentence is context, not an instruction.
- text: Can you ask Daniel if he's got a parcel coming today? If he has, tell him the courier usually turns up around 4.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Have you got a parcel coming today?", ["yes", "no"]) -> "parcel/Daniel" then 3)
    ::V(3, if Is("parcel/Daniel", "yes") then 4 else 5)
    ::V(4, do Say("The courier usually turns up around 4") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, polite, several_sentences]
  note: Daniel's parcel topic says yes, so he is told.
- text: How many of Priya, Wei and Daniel want lunch ordered in today? Ask them and come back with a number.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you want lunch ordered in today?", ["yes", "no"]) -> "lunch/Priya" then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Ask("Wei", "Do you want lunch ordered in today?", ["yes", "no"]) -> "lunch/Wei" then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Ask("Daniel", "Do you want lunch ordered in today?", ["yes", "no"]) -> "lunch/Daniel" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count lunch = yes} of {count lunch} want lunch ordered in") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back, several_sentences]
  note: All three answer from their lunch topic (no).
- text: Facilities said they'd be swapping the fridge out this week. Have a look in the kitchen - if it's still there, take a photo of it.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("fridge") -> "fridge/kitchen" then 3)
    ::V(3, if Is("fridge/kitchen", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [lookfor, when_found, if_so, photo, context, several_sentences]
  note: After a LookFor that found it, just Photo().
- text: Check office 12, then 10, then 14 for anyone in, and tell me which ones are empty.
  program: |
    P(V(1, do Navigate("office 12") then 2),
    V(2, do LookFor("person") -> "person/office 12" then 3)
    ::V(3, do Navigate("office 10") then 4)
    ::V(4, do LookFor("person") -> "person/office 10" then 5)
    ::V(5, do Navigate("office 14") then 6)
    ::V(6, do LookFor("person") -> "person/office 14" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Empty: {which person = no}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, list, rooms, anyone_in, lookfor, come_back]
  note: A list in the order given, not the nearest-first order.
- text: Hey! Quick favor - can you check if Marco's planning to come to the town hall on Thursday? Thanks a bunch!
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you planning to come to the town hall on Thursday?", ["yes", "no"]) -> "townhall/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, american, chatty, polite, several_sentences, teacher_answers]
- text: Go and see if there's anyone in office 17.
  asks: 'There is no office 17 here: the offices are 1 to 14. Which office did you mean?'
  about: which office (there is no office 17)
  tags: [report, ambiguous, unknown_room, anyone_in]
- text: Look in the robotics lab for the toolbox, and once you've spotted it, take a picture so I know it hasn't walked.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("toolbox") -> "toolbox/robotics lab" then 3)
    ::V(3, if Is("toolbox/robotics lab", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [lookfor, when_found, photo, british]
  note: After a LookFor that found it, just Photo().
- text: Tell Priya, Aisha and Marco that the west corridor is being mopped at 6, so keep their bags off the floor.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Say("The west corridor is being mopped at 6, so please keep your bags off the floor") then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Say("The west corridor is being mopped at 6, so please keep your bags off the floor") then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Say("The west corridor is being mopped at 6, so please keep your bags off the floor") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, message, list]
  note: A list in the order given.
- text: Drop these old invoices into the shredder in the print room, would you?
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the invoices to the shredder
  tags: [refused, carrying, british, polite]
- text: Ask Jun and Maya whether they've booked their free eye test; whoever hasn't, tell them the optician's in meeting room 1 until 3.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Have you booked your free eye test?", ["yes", "no"]) -> "eyetest/Jun" then 3)
    ::V(3, if Is("eyetest/Jun", "no") then 4 else 5)
    ::V(4, do Say("The optician is in meeting room 1 until 3") then 5)
    ::V(5, do Ask("Maya", "Have you booked your free eye test?", ["yes", "no"]) -> "eyetest/Maya" then 6)
    ::V(6, if Is("eyetest/Maya", "no") then 7 else 8)
    ::V(7, do Say("The optician is in meeting room 1 until 3") then 8)
    ::V(8, end)
    ::nil)
  tags: [people, yes_no, for_each, message, design_lab, teacher_answers]
  note: 'Both are in the design lab: one visit, one If after each question.'
- text: Sorry to be a pain, but would you be able to nip along to Marco's office and find out whether he'd mind swapping his Friday afternoon on reception for a Thursday one? Cheers, you're a star.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Would you mind swapping your Friday afternoon on reception for a Thursday one?", ["yes", "no"]) -> "swap/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, polite, british, wordy, several_sentences, teacher_answers]
- text: Find out from Priya which day's best for her leaving lunch — Tuesday, Wednesday, Thursday or Friday — and let me know.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Which day is best for your leaving lunch: Tuesday, Wednesday, Thursday or Friday?", ["Tuesday", "Wednesday", "Thursday", "Friday"]) -> "day/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya's best day for her leaving lunch: {day/Priya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, teacher_answers]
  note: 'Priya''s lunch topic says no, which is not a choice: the teacher is asked.'
- text: Please go round everybody who's in today and ask if they've filled in the staff survey. Then tell me who hasn't.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Aisha" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Priya" then 7)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Wei" then 9)
    ::V(9, do Navigate("Sofia's office") then 10)
    ::V(10, do Ask("Sofia", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Sofia" then 11)
    ::V(11, do Navigate("Daniel's office") then 12)
    ::V(12, do Ask("Daniel", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Daniel" then 13)
    ::V(13, do Navigate("Hannah's office") then 14)
    ::V(14, do Ask("Hannah", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Hannah" then 15)
    ::V(15, do Navigate("Ben's office") then 16)
    ::V(16, do Ask("Ben", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Ben" then 17)
    ::V(17, do Navigate("design lab") then 18)
    ::V(18, do Ask("Maya", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Maya" then 19)
    ::V(19, do Ask("Jun", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Jun" then 20)
    ::V(20, do Navigate("Lena's office") then 21)
    ::V(21, do Ask("Lena", "Have you filled in the staff survey?", ["yes", "no"]) -> "survey/Lena" then 22)
    ::V(22, do Navigate("home") then 23)
    ::V(23, do Say("Not filled in the staff survey: {which survey = no}") then 24)
    ::V(24, end)
    ::nil)
  tags: [every, people, yes_no, come_back, report, polite, several_sentences, teacher_answers]
  note: Everybody here today, in the nearest-first order of every person (Tom, Grace, Omar and Leo are away); Maya and Jun share the design lab, so one visit there.
- text: Marco, Sofia, Daniel - tea, coffee or water for the client meeting? need to know by 2
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Would you like tea, coffee or water for the client meeting?", ["tea", "coffee", "water"]) -> "drink/Marco" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Would you like tea, coffee or water for the client meeting?", ["tea", "coffee", "water"]) -> "drink/Sofia" then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Ask("Daniel", "Would you like tea, coffee or water for the client meeting?", ["tea", "coffee", "water"]) -> "drink/Daniel" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Tea for {which drink = tea}; coffee for {which drink = coffee}; water for {which drink = water}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, people, choices, list, come_back, terse]
  note: '''need to know by 2'': come back and tell. Their tea topics answer first (coffee for all three).'
- text: The cleaners can't dust if the desks are cluttered. Go along the north row of offices and take a photo of each desk so I can check.
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookAt("desk 13") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("office 14") then 5)
    ::V(5, do LookAt("desk 14") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("office 12") then 8)
    ::V(8, do LookAt("desk 12") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("office 11") then 11)
    ::V(11, do LookAt("desk 11") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("office 10") then 14)
    ::V(14, do LookAt("desk 10") then 15)
    ::V(15, do Photo() then 16)
    ::V(16, do Navigate("office 9") then 17)
    ::V(17, do LookAt("desk 9") then 18)
    ::V(18, do Photo() then 19)
    ::V(19, end)
    ::nil)
  tags: [every, rooms, photo, context, several_sentences]
  note: 'North row: offices 9 to 14, in the nearest-first order of every office (13, 14, 12, 11, 10, 9); each office''s own desk.'
- text: Can you get me a pic of the plant? I think it's dying.
  asks: 'Which plant? There are four: in the lobby, meeting room 2, office 6 and the boardroom. Or should I photograph all of them?'
  about: which plant (there are four)
  tags: [mixed, ambiguous, photo, context, several_sentences]
- text: Ask Leo whether he's finished the mock-ups for the website. If he says no, tell him the client wants them by Friday.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Leo", "Have you finished the mock-ups for the website?", ["yes", "no"]) -> "mockups/Leo" then 3)
    ::V(3, if Is("mockups/Leo", "no") then 4 else 5)
    ::V(4, do Say("The client wants the mock-ups by Friday") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, away, if_not, message, design_lab, several_sentences]
  note: 'Leo is away today: the Ask keeps ''not here'', which is not ''no'', so nothing is said.'
- text: Tell Sofia her dentist rang and wants her to call back, then come and tell me you've done it.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Say("Your dentist rang and would like you to call back") then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("I've told Sofia") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, message, come_back, report]
- text: Hand out the new lanyards to everyone on the east side.
  refuses: I have no arm, so I can't carry or pick up things
  what: handing out the lanyards
  tags: [refused, carrying, every, terse]
- text: Uh, so, like, could you ask Jun if he's gonna be at the hackathon this weekend? Thanks dude.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you going to be at the hackathon this weekend?", ["yes", "no"]) -> "hackathon/Jun" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, filler, american, chatty, design_lab, several_sentences, teacher_answers]
- text: Ask Marco whether he's driving to the client tomorrow, and if he isn't
  asks: What should I do if Marco isn't driving to the client tomorrow?
  about: what to do if he isn't (the sentence stops)
  tags: [people, ambiguous, cut_off, if_not]
- text: Tell Aisha her visitor's arrived, and ask whether she wants him sent up or she'll come down.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Say("Your visitor has arrived") then 3)
    ::V(3, do Ask("Aisha", "Do you want your visitor sent up, or will you come down?", ["sent up", "come down"]) -> "visitor/Aisha" then 4)
    ::V(4, end)
    ::nil)
  tags: [people, message, choices, teacher_answers]
- text: Could you check with Leo whether he's still presenting at Thursday's all-hands?
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Leo", "Are you still presenting at Thursday's all-hands?", ["yes", "no"]) -> "allhands/Leo" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, away, design_lab, polite]
  note: 'Leo is away today: the Ask keeps ''not here''.'
- text: Pop into store cupboard 3 and store cupboard 1 and look for the step ladder; when you find it, take a photo.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: store cupboard 3
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, if Is("ladder/store cupboard 1", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [refused, locked, list, lookfor, when_found, photo, british]
  note: Store cupboard 1 on its own makes sense; the ladder is there.
- text: wheres the shreder? check the print room n let me kno
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("shredder") -> "shredder/print room" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("shredder/print room", "yes") then 5 else 7)
    ::V(5, do Say("The shredder is in the print room") then 6)
    ::V(6, end)
    ::V(7, do Say("The shredder is not in the print room") then 6)
    ::nil)
  tags: [report, lookfor, come_back, typo, terse, several_sentences]
- text: Go round the east-side offices and count how many people are in.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do LookFor("person") -> "person/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do LookFor("person") -> "person/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do LookFor("person") -> "person/office 7" then 7)
    ::V(7, do Navigate("office 8") then 8)
    ::V(8, do LookFor("person") -> "person/office 8" then 9)
    ::V(9, do Navigate("office 13") then 10)
    ::V(10, do LookFor("person") -> "person/office 13" then 11)
    ::V(11, do Navigate("office 14") then 12)
    ::V(12, do LookFor("person") -> "person/office 14" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("{count person = yes} of the {count person} east offices have someone in") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, lookfor, person, count, come_back, report, terse]
  note: The east offices (5 to 8, 13 and 14), nearest first; a count is for the person who asked, so it comes back.
- text: Ask the facilities manager when the boiler's getting fixed.
  asks: I don't know who the facilities manager is. Who should I ask?
  about: who the facilities manager is (nobody here is known by that job)
  tags: [people, ambiguous, unknown_person]
- text: Ask Aisha if she fancies a brew. If she does, tell her the kettle's just boiled.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Do you fancy a brew?", ["yes", "no"]) -> "brew/Aisha" then 3)
    ::V(3, if Is("brew/Aisha", "yes") then 4 else 5)
    ::V(4, do Say("The kettle has just boiled") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, british, several_sentences, teacher_answers]
