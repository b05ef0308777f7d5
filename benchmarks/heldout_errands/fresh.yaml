# Held-out errands (a second, fresh split): every kind at once, none a near-copy of the tuned ones.
# Scored, never tuned on (see corpus/errands/README.md). Gold programs are for the building world.
- text: ask Priya whether she can jump on a call with the Leeds office at half ten
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Can you jump on a call with the Leeds office at half past ten?", ["yes", "no"]) -> "call/Priya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse, british, teacher_answers]
- text: Check with Marco whether he's taking the company car tomorrow; if he isn't, tell him Aisha would like to borrow it.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you taking the company car tomorrow?", ["yes", "no"]) -> "car/Marco" then 3)
    ::V(3, if Is("car/Marco", "no") then 4 else 5)
    ::V(4, do Say("Aisha would like to borrow the company car tomorrow") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, teacher_answers]
- text: Omar should have the signed contract - can you check with him and report back?
  program: |
    P(V(1, do Navigate("Omar's office") then 2),
    V(2, do Ask("Omar", "Have you got the signed contract?", ["yes", "no"]) -> "contract/Omar" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Omar: {contract/Omar}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, away, come_back, report, polite, several_sentences]
  note: 'Omar is away today: the Ask keeps ''not here'', and that is what is reported.'
- text: 'Ask Jun: does he want the Tuesday slot or the Thursday slot for his demo?'
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want the Tuesday slot or the Thursday slot for your demo?", ["Tuesday", "Thursday"]) -> "slot/Jun" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab, teacher_answers]
- text: See if Maya fancies a snack - fruit, crisps or chocolate? She's in the design studio.
  program: |
    P(V(1, do Navigate("design studio") then 2),
    V(2, do Ask("Maya", "Do you fancy a snack: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab, context, british, several_sentences, teacher_answers]
  note: 'Maya has no snack answer in the world file: the teacher is asked during the run.'
- text: Go and tell Daniel the courier's here with his package, then ask him whether reception should sign for it.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Say("The courier is here with your package") then 3)
    ::V(3, do Ask("Daniel", "Should reception sign for it?", ["yes", "no"]) -> "sign/Daniel" then 4)
    ::V(4, end)
    ::nil)
  tags: [people, message, yes_no, teacher_answers]
- text: so, uh, could you like go ask Ben if he wants in on the lottery syndicate this week? thanks!!
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Do you want in on the lottery syndicate this week?", ["yes", "no"]) -> "lottery/Ben" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, filler, american, chatty, polite, teacher_answers]
- text: pls ask hanah if shes got the keys for the bike shed
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Have you got the keys for the bike shed?", ["yes", "no"]) -> "keys/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, typo, terse, teacher_answers]
- text: We've got auditors in on Wednesday, so everyone needs a clear desk. Could you let Hannah know?
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Say("We've got auditors in on Wednesday, so please clear your desk") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, context, polite, several_sentences]
- text: Ask Aisha whether she's ordered the new chairs. If she has, ask if she wants them in meeting room 1 or meeting room 3. Either way, come back and tell me.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Have you ordered the new chairs?", ["yes", "no"]) -> "chairs/Aisha" then 3)
    ::V(3, if Is("chairs/Aisha", "yes") then 4 else 8)
    ::V(4, do Ask("Aisha", "Do you want them in meeting room 1 or meeting room 3?", ["meeting room 1", "meeting room 3"]) -> "room/Aisha" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Aisha has ordered the new chairs and wants them in {room/Aisha}") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Aisha has not ordered the new chairs") then 7)
    ::nil)
  tags: [people, yes_no, if_so, choices, come_back, report, several_sentences, teacher_answers]
  note: 'The room exists only when she said yes, so each branch comes back and reports on its own. Her ''meeting'' answer is not a room: the teacher is asked.'
- text: Ask Ben if he wants to swap his Friday shift, and if he does, go and tell Lena he's up for it.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Do you want to swap your Friday shift?", ["yes", "no"]) -> "swap/Ben" then 3)
    ::V(3, if Is("swap/Ben", "yes") then 4 else 6)
    ::V(4, do Navigate("Lena's office") then 5)
    ::V(5, do Say("Ben is up for swapping his Friday shift") then 6)
    ::V(6, end)
    ::nil)
  tags: [people, yes_no, if_so, message, teacher_answers]
- text: Ask Sofia and Aisha, one after the other, if they can stay late on Thursday for the stocktake, then tell me what each of them said.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Can you stay late on Thursday for the stocktake?", ["yes", "no"]) -> "late/Sofia" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Can you stay late on Thursday for the stocktake?", ["yes", "no"]) -> "late/Aisha" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each late}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, yes_no, list, come_back, teacher_answers]
- text: Ask Wei, Lena and Marco whether they want a coffee from the new machine, and tell me how many want one.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Do you want a coffee from the new machine?", ["yes", "no"]) -> "coffee/Wei" then 3)
    ::V(3, do Navigate("Lena's office") then 4)
    ::V(4, do Ask("Lena", "Do you want a coffee from the new machine?", ["yes", "no"]) -> "coffee/Lena" then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Do you want a coffee from the new machine?", ["yes", "no"]) -> "coffee/Marco" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count coffee = yes} of {count coffee} want one") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back]
- text: Go to the design lab and ask each person there if they're done with the big printer. Let me know who isn't.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you done with the big printer?", ["yes", "no"]) -> "printer/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you done with the big printer?", ["yes", "no"]) -> "printer/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you done with the big printer?", ["yes", "no"]) -> "printer/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Not done with the printer: {which printer = no}") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, come_back, report, teacher_answers]
  note: 'Leo is away: his answer is ''not here'', so he is not among those who said no.'
- text: Do the rounds of the north-row offices and ask whoever's in if they'd rather have the Christmas do on a Friday or a Saturday; come back with the numbers.
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do Ask("", "Would you rather have the Christmas do on a Friday or a Saturday?", ["Friday", "Saturday"]) -> "day/office 13" then 3)
    ::V(3, do Navigate("office 14") then 4)
    ::V(4, do Ask("", "Would you rather have the Christmas do on a Friday or a Saturday?", ["Friday", "Saturday"]) -> "day/office 14" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do Ask("", "Would you rather have the Christmas do on a Friday or a Saturday?", ["Friday", "Saturday"]) -> "day/office 12" then 7)
    ::V(7, do Navigate("office 11") then 8)
    ::V(8, do Ask("", "Would you rather have the Christmas do on a Friday or a Saturday?", ["Friday", "Saturday"]) -> "day/office 11" then 9)
    ::V(9, do Navigate("office 10") then 10)
    ::V(10, do Ask("", "Would you rather have the Christmas do on a Friday or a Saturday?", ["Friday", "Saturday"]) -> "day/office 10" then 11)
    ::V(11, do Navigate("office 9") then 12)
    ::V(12, do Ask("", "Would you rather have the Christmas do on a Friday or a Saturday?", ["Friday", "Saturday"]) -> "day/office 9" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("{count day = Friday} for Friday and {count day = Saturday} for Saturday") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, whoever, choices, count, come_back, report, british, teacher_answers]
  note: 'North row: offices 9 to 14, nearest first (13, 14, 12, 11, 10, 9); 13 and 14 are empty and Omar is away, so those keep ''not here''.'
- text: Which of the west-side offices have nobody in? Go and look.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do LookFor("person") -> "person/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do LookFor("person") -> "person/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do LookFor("person") -> "person/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do LookFor("person") -> "person/office 1" then 9)
    ::V(9, do Navigate("office 12") then 10)
    ::V(10, do LookFor("person") -> "person/office 12" then 11)
    ::V(11, do Navigate("office 11") then 12)
    ::V(12, do LookFor("person") -> "person/office 11" then 13)
    ::V(13, do Navigate("office 10") then 14)
    ::V(14, do LookFor("person") -> "person/office 10" then 15)
    ::V(15, do Navigate("office 9") then 16)
    ::V(16, do LookFor("person") -> "person/office 9" then 17)
    ::V(17, do Navigate("home") then 18)
    ::V(18, do Say("Empty: {which person = no}") then 19)
    ::V(19, end)
    ::nil)
  tags: [every, rooms, lookfor, person, anyone_in, come_back, report, several_sentences]
  note: 'West side: offices 1 to 4 and 9 to 12, in the nearest-first order of every office (4, 3, 2, 1, 12, 11, 10, 9).'
- text: Go to each store cupboard and take a photo inside.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do Photo() then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [every, rooms, photo, locked]
  note: Store cupboard 3 is locked and left out (said when the task is built).
- text: Do any of the east-side offices have a plant? Have a look in each and let me know which.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do LookFor("plant") -> "plant/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do LookFor("plant") -> "plant/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do LookFor("plant") -> "plant/office 7" then 7)
    ::V(7, do Navigate("office 8") then 8)
    ::V(8, do LookFor("plant") -> "plant/office 8" then 9)
    ::V(9, do Navigate("office 13") then 10)
    ::V(10, do LookFor("plant") -> "plant/office 13" then 11)
    ::V(11, do Navigate("office 14") then 12)
    ::V(12, do LookFor("plant") -> "plant/office 14" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("A plant in {which plant = yes}") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, lookfor, come_back, report, several_sentences]
  note: 'East side: offices 5 to 8, 13 and 14, nearest first (5, 6, 7, 8, 13, 14).'
- text: 'Quick one: is there a whiteboard in the kitchen, or do we need to use a meeting room?'
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("whiteboard") -> "whiteboard/kitchen" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("whiteboard/kitchen", "yes") then 5 else 7)
    ::V(5, do Say("There is a whiteboard in the kitchen") then 6)
    ::V(6, end)
    ::V(7, do Say("There is no whiteboard in the kitchen") then 6)
    ::nil)
  tags: [report, lookfor, come_back, context]
- text: anyone in the boardroom atm?
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in the boardroom: {person/meeting room 4}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, terse]
- text: Check meeting room 1 for the first-aid kit. Hang on, not 1, I meant meeting room 3.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 3" then 3)
    ::V(3, end)
    ::nil)
  tags: [mixed, lookfor, self_correction, several_sentences]
- text: Go and see whether anyone's in the kitchen; if there is, ask them if they left the milk out.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("person") -> "person/kitchen" then 3)
    ::V(3, if Is("person/kitchen", "yes") then 4 else 5)
    ::V(4, do Ask("", "Did you leave the milk out?", ["yes", "no"]) -> "milk/kitchen" then 5)
    ::V(5, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, whoever, if_so]
- text: Ask her whether she wants the vegetarian option.
  asks: Who should I ask? I don't know who 'her' is.
  about: which person 'her' is
  tags: [people, ambiguous, pronoun]
- text: Could you find out from Kevin in facilities if the van's booked for Friday?
  asks: I don't know a Kevin in this building. Who is Kevin, or who did you mean?
  about: who Kevin is (nobody of that name works here)
  tags: [people, ambiguous, unknown_person, polite, british]
- text: Could you snap what's written on the meeting room whiteboard for me?
  asks: Which meeting room? There are four (meeting rooms 1 to 4), each with a whiteboard. Or should I photograph every one?
  about: which meeting room (there are four)
  tags: [mixed, ambiguous, photo, rooms]
- text: Go and ask Sofia and Wei if they want to come to the
  asks: Come to what? Your message stops after 'come to the'.
  about: what Sofia and Wei are asked to come to (the sentence stops)
  tags: [people, ambiguous, cut_off]
- text: Check with the team if they're OK with moving the stand-up to Friday.
  asks: Who is the team? Tell me the people, or the room they are in, and I'll ask them.
  about: who 'the team' is
  tags: [people, ambiguous, every]
- text: Could you drop the spare laptop charger off at Sofia's office?
  refuses: I have no arm, so I can't carry or pick up things
  what: dropping the charger off at Sofia's office
  tags: [refused, carrying, polite]
- text: Look inside store cupboard 3 for the Christmas decorations.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: going into store cupboard 3
  tags: [refused, locked]
- text: Ask Maya whether she needs more printer paper, and if she does, take a ream up to her from store cupboard 1.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking a ream of paper to Maya
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Do you need more printer paper?", ["yes", "no"]) -> "paper/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, if_so, design_lab, teacher_answers]
  note: The question makes sense on its own; the carrying is left out.
