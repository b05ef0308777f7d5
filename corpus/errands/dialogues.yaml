# Errand dialogues (tuned part): an errand taught over several turns.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- name: priya meeting in three turns
  turns:
  - Go to Priya's office.
  - Ask her if she can make the 3 o'clock.
  - Then come back and tell me what she said.
  - That's all.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya said {meeting/Priya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, people, yes_no, come_back, report, pronoun]
- name: design lab lunch count
  turns:
  - Right, I need you to go to the design lab
  - ask everyone there if they want lunch
  - oh and come back and tell me how many said yes
  - done, thanks
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want lunch?", ["yes", "no"]) -> "lunch/Jun" then 3)
    ::V(3, do Ask("Maya", "Do you want lunch?", ["yes", "no"]) -> "lunch/Maya" then 4)
    ::V(4, do Ask("Leo", "Do you want lunch?", ["yes", "no"]) -> "lunch/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count lunch = yes} said yes") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, everyone_in, design_lab, count, come_back, report, polite]
- name: who is her
  turns:
  - ask her if she wants tea or coffee
  - Hannah
  - and then come back and tell me
  - that's it
  asks:
  - turn: 1
    about: who 'her' is
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Hannah" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Hannah would like {drink/Hannah}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, ambiguous, answer, choices, come_back, report]
- name: which meeting room, all of them
  turns:
  - check the meeting room for a first-aid kit
  - all of them actually
  - then come back and tell me which ones don't have one
  - that's everything
  asks:
  - turn: 1
    about: which meeting room (there are four)
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("first-aid kit") -> "kit/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("No first-aid kit in {which kit = no}") then 11)
    ::V(11, end)
    ::nil)
  tags: [dialogue, ambiguous, answer, every, lookfor, come_back, report]
- name: marco no wei
  turns:
  - ask Marco if he wants a coffee
  - no wait, not Marco, ask Wei instead
  - and if he does, tell him the machine's fixed
  - that's everything
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Wei" then 3)
    ::V(3, if Is("coffee/Wei", "yes") then 4 else 5)
    ::V(4, do Say("The coffee machine is fixed") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, self_correction, people, yes_no, if_so]
- name: no coffee, ask sofia instead
  turns:
  - bring me a coffee please
  - ok fair enough. just ask Sofia if she wants one then
  - and come back and tell me
  - that's all
  refuses:
  - turn: 1
    what: bringing a coffee (no arm)
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Sofia wants a coffee: {coffee/Sofia}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, refused, carrying, people, yes_no, come_back, report, polite]
- name: cupboard three is locked
  turns:
  - check store cupboard 3 for the ladder
  - try store cupboards 1 and 2 then
  - and tell me which one it's in
  - done
  refuses:
  - turn: 1
    what: store cupboard 3 (locked)
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("ladder") -> "ladder/store cupboard 2" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("The step ladder is in {which ladder = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, refused, locked, list, lookfor, come_back, report]
- name: every office but 13 and 14
  turns:
  - look in every office for anyone in
  - skip 13 and 14, no one works there
  - and at the end come back and tell me which ones are empty
  - that's all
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
    ::V(25, do Navigate("home") then 26)
    ::V(26, do Say("Empty: {which in = no}") then 27)
    ::V(27, end)
    ::nil)
  tags: [dialogue, every, rooms, lookfor, person, edit, come_back, report]
- name: whose parcel
  turns:
  - Go and ask Daniel if the parcel at reception is his
  - if it isn't, ask Wei the same thing
  - then come back and tell me whose it is
  - that's it
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Is the parcel at reception yours?", ["yes", "no"]) -> "parcel/Daniel" then 3)
    ::V(3, if Is("parcel/Daniel", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("The parcel is Daniel's") then 6)
    ::V(6, end)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Is the parcel at reception yours?", ["yes", "no"]) -> "parcel/Wei" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("parcel/Wei", "yes") then 11 else 12)
    ::V(11, do Say("The parcel is Wei's") then 6)
    ::V(12, do Say("The parcel is neither Daniel's nor Wei's") then 6)
    ::nil)
  tags: [dialogue, people, yes_no, if_not, come_back, report]
- name: whiteboards without meeting room 2
  turns:
  - take a photo of the whiteboard in every meeting room
  - actually leave out meeting room 2
  - then come back
  - that's it
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookAt("whiteboard 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 3") then 5)
    ::V(5, do LookAt("whiteboard 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("meeting room 1") then 8)
    ::V(8, do LookAt("whiteboard 1") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("home") then 11)
    ::V(11, end)
    ::nil)
  tags: [dialogue, every, photo, edit, come_back]
- name: jun snack and chocolate
  turns:
  - go to Jun
  - ask him if he'd like fruit, crisps or chocolate
  - if he says chocolate, tell him there's some in the kitchen
  - and then come back
  - done
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
    ::V(3, if Is("snack/Jun", "chocolate") then 4 else 5)
    ::V(4, do Say("There's some chocolate in the kitchen") then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, people, choices, if_so, design_lab, come_back]
- name: ben free, then what
  turns:
  - ask Ben if he's free at 4, and if he is
  - tell him Priya wants a word
  - that's all
  asks:
  - turn: 1
    about: what to do if Ben is free
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Are you free at 4?", ["yes", "no"]) -> "free/Ben" then 3)
    ::V(3, if Is("free/Ben", "yes") then 4 else 5)
    ::V(4, do Say("Priya wants a word") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, ambiguous, answer, people, yes_no, if_so]
- name: sam meant ben
  turns:
  - ask Sam if he's coming to lunch
  - sorry, I meant Ben
  - and tell me what he says
  - that's all
  asks:
  - turn: 1
    about: who Sam is (nobody of that name here)
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Ben" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Ben: {lunch/Ben}") then 5)
    ::V(5, end)
    ::nil)
  tags: [dialogue, unknown_person, answer, people, yes_no, come_back, report]
- name: office 13 and 14
  turns:
  - is anyone in office 13?
  - and office 14 while you're at it
  - that's all
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, do Navigate("office 14") then 4)
    ::V(4, do LookFor("person") -> "person/office 14" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Office 13: {person/office 13}; office 14: {person/office 14}") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, anyone_in, lookfor, add, come_back, report]
- name: boardroom news
  turns:
  - The 3 o'clock's been moved to the boardroom.
  - Could you tell Priya and Marco?
  - Oh, and Daniel too.
  - That's everything.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Say("The 3 o'clock meeting has moved to the boardroom") then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Say("The 3 o'clock meeting has moved to the boardroom") then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Say("The 3 o'clock meeting has moved to the boardroom") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, context, message, people, list, add, filler, polite]
- name: ladder until found, with a photo
  turns:
  - look for the step ladder in store cupboard 1
  - if it's not there try store cupboard 2
  - when you find it take a photo
  - then come back
  - that's all
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, if Is("ladder/store cupboard 1", "yes") then 4 else 7)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, end)
    ::V(7, do Navigate("store cupboard 2") then 8)
    ::V(8, do LookFor("ladder") -> "ladder/store cupboard 2" then 9)
    ::V(9, if Is("ladder/store cupboard 2", "yes") then 10 else 5)
    ::V(10, do Photo() then 5)
    ::nil)
  tags: [dialogue, when_found, lookfor, if_not, photo, come_back]
- name: design lab meeting for everyone who says yes
  turns:
  - ask everyone in the design lab if they can make the 3 o'clock
  - for everyone who says yes, tell them it's in the boardroom
  - then come back and tell me who's coming
  - done
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Jun" then 3)
    ::V(3, if Is("meeting/Jun", "yes") then 4 else 5)
    ::V(4, do Say("It's in the boardroom") then 5)
    ::V(5, do Ask("Maya", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Maya" then 6)
    ::V(6, if Is("meeting/Maya", "yes") then 7 else 8)
    ::V(7, do Say("It's in the boardroom") then 8)
    ::V(8, do Ask("Leo", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Leo" then 9)
    ::V(9, if Is("meeting/Leo", "yes") then 10 else 11)
    ::V(10, do Say("It's in the boardroom") then 11)
    ::V(11, do Navigate("home") then 12)
    ::V(12, do Say("Coming: {which meeting = yes}") then 13)
    ::V(13, end)
    ::nil)
  tags: [dialogue, everyone_in, design_lab, for_each_yes, come_back, report]
- name: snacks without ben
  turns:
  - ask Lena, Ben and Hannah if they want fruit, crisps or chocolate
  - sorry, not Ben, he's in a meeting, just Lena and Hannah
  - then come and tell me how many want fruit
  - that's it
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Lena" then 3)
    ::V(3, do Navigate("Hannah's office") then 4)
    ::V(4, do Ask("Hannah", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Hannah" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count snack = fruit} want fruit") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, self_correction, people, choices, count, come_back, report]
