# Errand dialogues (tuned part): 24 more, by an author who had not read the builder or the chat.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- name: aisha lunch, bit by bit
  turns:
  - hiya, could you go to Aisha's office for me
  - ask her if she's coming to lunch today
  - then pop back and let me know what she said
  - cheers, that's all
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Are you coming to lunch today?", ["yes", "no"]) -> "lunch/Aisha" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Aisha said {lunch/Aisha}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, people, yes_no, come_back, report, pronoun, british, polite]
- name: client meeting moved, does thursday work
  turns:
  - Could you go over to Daniel's office
  - tell him the 4 o'clock with the client has been pushed to Thursday
  - and ask him if Thursday at 10 works for him
  - if it doesn't, come back and tell me
  - that's all, ta
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Say("Your 4 o'clock with the client has been moved to Thursday") then 3)
    ::V(3, do Ask("Daniel", "Does Thursday at 10 work for you?", ["yes", "no"]) -> "thursday/Daniel" then 4)
    ::V(4, if Is("thursday/Daniel", "no") then 5 else 7)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Thursday at 10 doesn't work for Daniel") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, people, message, yes_no, if_not, come_back, report, british, polite, teacher_answers]
- name: kit in meeting room 3, and the boardroom
  turns:
  - Pop into meeting room 3 and check there's a first-aid kit in there, would you?
  - come back and tell me
  - oh, and the boardroom while you're at it
  - cheers
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 3" then 3)
    ::V(3, do Navigate("boardroom") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 4" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("A first-aid kit in meeting room 3: {kit/meeting room 3}; in the boardroom: {kit/meeting room 4}") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, lookfor, add, come_back, report, british, polite]
- name: pizza votes, daniel added after
  turns:
  - hey, can you ask Wei and Sofia if they wanna order pizza for lunch
  - and come back and tell me how many said yes
  - actually ask Daniel as well
  - that's everything
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Do you want to order pizza for lunch?", ["yes", "no"]) -> "pizza/Wei" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Do you want to order pizza for lunch?", ["yes", "no"]) -> "pizza/Sofia" then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Ask("Daniel", "Do you want to order pizza for lunch?", ["yes", "no"]) -> "pizza/Daniel" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count pizza = yes} of {count pizza} said yes") then 9)
    ::V(9, end)
    ::nil)
  tags: [dialogue, people, yes_no, count, add, come_back, report, american, typo]
- name: projector remote, ben only if lena says no
  turns:
  - Could you ask Lena whether she's borrowed the projector remote?
  - if she says no, ask Ben instead
  - come back and tell me what they said
  - that's all, thanks
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you borrowed the projector remote?", ["yes", "no"]) -> "remote/Lena" then 3)
    ::V(3, if Is("remote/Lena", "no") then 4 else 9)
    ::V(4, do Navigate("Ben's office") then 5)
    ::V(5, do Ask("Ben", "Have you borrowed the projector remote?", ["yes", "no"]) -> "remote/Ben" then 6)
    ::V(6, do Navigate("home") then 7)
    ::V(7, do Say("Lena said no; Ben said {remote/Ben}") then 8)
    ::V(8, end)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("Lena said {remote/Lena}") then 8)
    ::nil)
  tags: [dialogue, people, yes_no, if_not, come_back, report, polite, teacher_answers]
- name: marco's 3 o'clock, slides if he can't
  turns:
  - go and ask Marco if he can make the 3 o'clock
  - come back and tell me
  - wait, if he can't, tell him the slides are on the shared drive
  - that's all
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Marco" then 3)
    ::V(3, if Is("meeting/Marco", "no") then 4 else 5)
    ::V(4, do Say("The slides are on the shared drive") then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Marco said {meeting/Marco}") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, people, yes_no, if_not, message, come_back, report]
- name: delivery, daniel only if wei says no
  turns:
  - go to Wei and ask if he's expecting a delivery
  - and then ask Daniel the same
  - actually, only ask Daniel if Wei says no
  - that's all
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/Wei" then 3)
    ::V(3, if Is("delivery/Wei", "no") then 4 else 6)
    ::V(4, do Navigate("Daniel's office") then 5)
    ::V(5, do Ask("Daniel", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/Daniel" then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, people, yes_no, if_not, edit, terse]
- name: bike shed keys, sofia not aisha
  turns:
  - Ask Aisha if she's got the keys to the bike shed
  - sorry, not Aisha, I meant Sofia
  - come back and tell me what she says
  - ta
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Have you got the keys to the bike shed?", ["yes", "no"]) -> "keys/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Sofia has the keys to the bike shed: {keys/Sofia}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, self_correction, people, yes_no, come_back, report, british, teacher_answers]
- name: anyone in meeting room 3, not 2
  turns:
  - have a look in meeting room 2 and see if anyone's in there
  - actually make it meeting room 3
  - and let me know
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("person") -> "person/meeting room 3" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in meeting room 3: {person/meeting room 3}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, self_correction, anyone_in, lookfor, come_back, report, terse]
- name: first-aid kit, the kitchen not the lobby
  turns:
  - go and see if there's a first-aid kit in the lobby
  - no hang on, make it the kitchen
  - if there isn't one, tell Priya
  - that's all
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, if Is("kit/kitchen", "no") then 4 else 6)
    ::V(4, do Navigate("Priya's office") then 5)
    ::V(5, do Say("There is no first-aid kit in the kitchen") then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, self_correction, lookfor, if_not, people, message]
- name: whose taxi
  turns:
  - go and tell him his taxi is here
  - oh sorry, Marco
  - and then come straight back
  asks:
  - turn: 1
    about: who 'him' is
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Say("Your taxi is here") then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, end)
    ::nil)
  tags: [dialogue, ambiguous, answer, pronoun, people, message, come_back]
- name: chloe has left, ask hannah
  turns:
  - Could you ask Chloe if she wants to join the book club?
  - oh, she left last month. ask Hannah then
  - tell me what she says
  - done, thanks
  asks:
  - turn: 1
    about: who Chloe is (nobody of that name here)
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Do you want to join the book club?", ["yes", "no"]) -> "club/Hannah" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Hannah wants to join the book club: {club/Hannah}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, unknown_person, answer, people, yes_no, come_back, report, polite, teacher_answers]
- name: summer party, who is everyone
  turns:
  - pop round and ask everyone if they're coming to the summer party
  - just the design lab lot
  - and tell me how many are coming
  - that's it
  asks:
  - turn: 1
    about: who 'everyone' is
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count party = yes} of {count party} are coming to the summer party") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, ambiguous, answer, everyone_in, design_lab, yes_no, count, come_back, report, british, teacher_answers]
- name: printouts for lena, tell her instead
  turns:
  - take these printouts to Lena please
  - ah ok. then just tell her theyre ready in the print room
  - and come back
  - thats all
  refuses:
  - turn: 1
    what: taking the printouts to Lena (no arm)
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Say("Your printouts are ready in the print room") then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, end)
    ::nil)
  tags: [dialogue, refused, carrying, people, message, come_back, polite, typo]
- name: server room lights, ask daniel
  turns:
  - go into the server room and check the lights on the rack are all green
  - fair enough. can you ask Daniel if he's been in there today then
  - and let me know
  - done
  refuses:
  - turn: 1
    what: the server room (locked)
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Have you been in the server room today?", ["yes", "no"]) -> "server/Daniel" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Daniel has been in the server room today: {server/Daniel}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, refused, locked, people, yes_no, come_back, report, teacher_answers]
- name: no servers, the robot arm and the toolbox
  turns:
  - take a photo of the servers for me
  - alright. take one of the robot arm in the robotics lab instead
  - and the toolbox too
  - then come back
  refuses:
  - turn: 1
    what: the server room (locked)
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookAt("robot arm") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do LookAt("toolbox") then 5)
    ::V(5, do Photo() then 6)
    ::V(6, do Navigate("home") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, refused, locked, photo, add, come_back]
- name: fire safety training, offices 10 to 12
  turns:
  - swing by offices 10, 11 and 12
  - ask whoever's in if they've done their fire safety training yet
  - then come back and tell me who hasn't
  program: |
    P(V(1, do Navigate("office 10") then 2),
    V(2, do Ask("", "Have you done your fire safety training yet?", ["yes", "no"]) -> "training/office 10" then 3)
    ::V(3, do Navigate("office 11") then 4)
    ::V(4, do Ask("", "Have you done your fire safety training yet?", ["yes", "no"]) -> "training/office 11" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do Ask("", "Have you done your fire safety training yet?", ["yes", "no"]) -> "training/office 12" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Not done yet: {which training = no}") then 9)
    ::V(9, end)
    ::nil)
  tags: [dialogue, list, rooms, whoever, yes_no, come_back, report, terse, american, teacher_answers]
- name: workshop lunch, veggie or chicken
  turns:
  - Right, I'm ordering lunch for the workshop
  - ask Marco, Lena and Hannah if they want the veggie or the chicken option
  - come back and give me the numbers
  - and Ben too, sorry
  - that's all
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want the veggie or the chicken option?", ["veggie", "chicken"]) -> "option/Marco" then 3)
    ::V(3, do Navigate("Lena's office") then 4)
    ::V(4, do Ask("Lena", "Do you want the veggie or the chicken option?", ["veggie", "chicken"]) -> "option/Lena" then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Ask("Hannah", "Do you want the veggie or the chicken option?", ["veggie", "chicken"]) -> "option/Hannah" then 7)
    ::V(7, do Navigate("Ben's office") then 8)
    ::V(8, do Ask("Ben", "Do you want the veggie or the chicken option?", ["veggie", "chicken"]) -> "option/Ben" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count option = veggie} veggie and {count option = chicken} chicken") then 11)
    ::V(11, end)
    ::nil)
  tags: [dialogue, context, people, choices, list, count, add, come_back, report, filler, teacher_answers]
- name: each lab, anyone seen the hdmi cable
  turns:
  - go to each lab and see if there's anyone in
  - if there is, ask them if they've seen the spare HDMI cable
  - then come back and tell me if anyone's seen it
  - done
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("person") -> "person/design lab" then 3)
    ::V(3, if Is("person/design lab", "yes") then 4 else 5)
    ::V(4, do Ask("", "Have you seen the spare HDMI cable?", ["yes", "no"]) -> "cable/design lab" then 5)
    ::V(5, do Navigate("robotics lab") then 6)
    ::V(6, do LookFor("person") -> "person/robotics lab" then 7)
    ::V(7, if Is("person/robotics lab", "yes") then 8 else 9)
    ::V(8, do Ask("", "Have you seen the spare HDMI cable?", ["yes", "no"]) -> "cable/robotics lab" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("Seen the spare HDMI cable: {which cable = yes}") then 11)
    ::V(11, end)
    ::nil)
  tags: [dialogue, every, rooms, lookfor, anyone_in, whoever, if_so, come_back, report, teacher_answers]
- name: plants, just the meeting rooms
  turns:
  - take a picture of every plant so I can check they're ok
  - actually just the ones in meeting rooms
  - and come back when you're done
  program: |
    P(V(1, do Navigate("plant 2") then 2),
    V(2, do LookAt("plant 2") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("plant 4") then 5)
    ::V(5, do LookAt("plant 4") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, end)
    ::nil)
  tags: [dialogue, every, things, photo, edit, come_back, context]
- name: design lab snacks, crisps restocked
  turns:
  - go to the design lab
  - ask each of them whether they want fruit, crisps or chocolate
  - for anyone who says crisps, tell them the vending machine's been restocked
  - thats all ta
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
    ::V(3, if Is("snack/Jun", "crisps") then 4 else 5)
    ::V(4, do Say("The vending machine has been restocked") then 5)
    ::V(5, do Ask("Maya", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Maya" then 6)
    ::V(6, if Is("snack/Maya", "crisps") then 7 else 8)
    ::V(7, do Say("The vending machine has been restocked") then 8)
    ::V(8, do Ask("Leo", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Leo" then 9)
    ::V(9, if Is("snack/Leo", "crisps") then 10 else 11)
    ::V(10, do Say("The vending machine has been restocked") then 11)
    ::V(11, end)
    ::nil)
  tags: [dialogue, everyone_in, design_lab, choices, for_each, pronoun, british, typo, teacher_answers]
- name: looking for hannah, kitchen then boardroom
  turns:
  - I've lost track of Hannah. look for her in the kitchen first
  - if she's not there, try the boardroom
  - when you find her, tell her her 3 o'clock has arrived at reception
  - that's everything
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("person") -> "person/kitchen" then 3)
    ::V(3, if Is("person/kitchen", "yes") then 4 else 6)
    ::V(4, do Say("Your 3 o'clock has arrived at reception") then 5)
    ::V(5, end)
    ::V(6, do Navigate("boardroom") then 7)
    ::V(7, do LookFor("person") -> "person/meeting room 4" then 8)
    ::V(8, if Is("person/meeting room 4", "yes") then 9 else 5)
    ::V(9, do Say("Your 3 o'clock has arrived at reception") then 5)
    ::nil)
  tags: [dialogue, when_found, people, lookfor, if_not, message, context]
- name: design lab printer, photo when found
  turns:
  - go to the design lab and look for the printer
  - when you find it, take a photo
  - then ask Maya if it's still jamming
  - that's all
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("printer") -> "printer/design lab" then 3)
    ::V(3, if Is("printer/design lab", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, do Ask("Maya", "Is the printer still jamming?", ["yes", "no"]) -> "jamming/Maya" then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, when_found, lookfor, photo, people, design_lab, yes_no, teacher_answers]
- name: first empty meeting room, 1 then 2 then 3
  turns:
  - find me an empty meeting room
  - try 1 first, then 2, then 3
  - when you find one, come back and tell me which
  - that's it
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookFor("person") -> "person/meeting room 1" then 3)
    ::V(3, if Is("person/meeting room 1", "no") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Meeting room 1 is empty") then 6)
    ::V(6, end)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("person") -> "person/meeting room 2" then 9)
    ::V(9, if Is("person/meeting room 2", "no") then 10 else 12)
    ::V(10, do Navigate("home") then 11)
    ::V(11, do Say("Meeting room 2 is empty") then 6)
    ::V(12, do Navigate("meeting room 3") then 13)
    ::V(13, do LookFor("person") -> "person/meeting room 3" then 14)
    ::V(14, do Navigate("home") then 15)
    ::V(15, if Is("person/meeting room 3", "no") then 16 else 17)
    ::V(16, do Say("Meeting room 3 is empty") then 6)
    ::V(17, do Say("None of meeting rooms 1, 2 and 3 is empty") then 6)
    ::nil)
  tags: [dialogue, when_found, list, lookfor, anyone_in, edit, come_back, report, terse]
