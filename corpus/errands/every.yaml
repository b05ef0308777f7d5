# Errands (tuned part): every / each / all rooms or things of a kind, everyone in a room.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Check every meeting room for a first-aid kit and tell me which ones don't have one.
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
  tags: [every, rooms, lookfor, come_back, report]
- text: go round all the offices and see who's in. report back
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
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do LookFor("person") -> "in/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do LookFor("person") -> "in/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do LookFor("person") -> "in/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do LookFor("person") -> "in/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do LookFor("person") -> "in/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do LookFor("person") -> "in/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("Someone is in {which in = yes}") then 31)
    ::V(31, do Say("Nobody in {which in = no}") then 32)
    ::V(32, end)
    ::nil)
  tags: [every, rooms, lookfor, person, come_back, report, terse, several_sentences]
- text: Could you look in each store cupboard for the step ladder and tell me where it is?
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("ladder") -> "ladder/store cupboard 2" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("The step ladder is in {which ladder = yes}") then 7)
    ::V(7, do Say("I left out store cupboard 3: it is locked, and I can't open doors") then 8)
    ::V(8, end)
    ::nil)
  tags: [every, rooms, lookfor, locked, come_back, report, polite]
  note: 'Store cupboard 3 is locked: every store cupboard the robot can get into, and it says so.'
- text: Take a photo of every whiteboard.
  program: |
    P(V(1, do Navigate("whiteboard 4") then 2),
    V(2, do LookAt("whiteboard 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("whiteboard 3") then 5)
    ::V(5, do LookAt("whiteboard 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("whiteboard 1") then 8)
    ::V(8, do LookAt("whiteboard 1") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("whiteboard 2") then 11)
    ::V(11, do LookAt("whiteboard 2") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, end)
    ::nil)
  tags: [every, things, photo, terse]
- text: Ask everyone in the design lab if they want to order pizza.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want to order pizza?", ["yes", "no"]) -> "pizza/Jun" then 3)
    ::V(3, do Ask("Maya", "Do you want to order pizza?", ["yes", "no"]) -> "pizza/Maya" then 4)
    ::V(4, do Ask("Leo", "Do you want to order pizza?", ["yes", "no"]) -> "pizza/Leo" then 5)
    ::V(5, end)
    ::nil)
  tags: [every, everyone_in, design_lab, people, yes_no]
- text: Please go to each office and ask whoever's there if they heard the fire drill; come back and tell me how many said no.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("{count drill = no} said no") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, count, come_back, report, polite]
  note: 'Ben has no fire-drill answer: the teacher is asked once during the run.'
- text: Visit every lab and look for a first-aid kit.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/robotics lab" then 5)
    ::V(5, end)
    ::nil)
  tags: [every, rooms, lookfor, terse]
- text: 'Every plant in the building: take a picture of each one so I can see if they need watering.'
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
  tags: [every, things, photo, context]
- text: Go down every corridor and check the fire extinguisher is there.
  program: |
    P(V(1, do Navigate("west corridor") then 2),
    V(2, do LookFor("fire extinguisher") -> "extinguisher/west corridor" then 3)
    ::V(3, do Navigate("north corridor") then 4)
    ::V(4, do LookFor("fire extinguisher") -> "extinguisher/north corridor" then 5)
    ::V(5, do Navigate("east corridor") then 6)
    ::V(6, do LookFor("fire extinguisher") -> "extinguisher/east corridor" then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, lookfor]
- text: Could you see whether there's anyone in each of the meeting rooms? I want to book one.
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
    ::V(10, do Say("Empty: {which person = no}") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, person, report, come_back, context, polite, several_sentences]
- text: Check all the store cupboards for the spare chairs.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("chairs") -> "chairs/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("chairs") -> "chairs/store cupboard 2" then 5)
    ::V(5, end)
    ::nil)
  tags: [every, rooms, lookfor, locked]
  note: Store cupboard 3 is locked and left out (the robot says so when it builds the task); nobody asked for a report.
- text: Ask everybody in the design studio whether they'd like tea or coffee and tell me the totals.
  program: |
    P(V(1, do Navigate("design studio") then 2),
    V(2, do Ask("Jun", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Jun" then 3)
    ::V(3, do Ask("Maya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Maya" then 4)
    ::V(4, do Ask("Leo", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count drink = tea} tea and {count drink = coffee} coffee") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, everyone_in, design_lab, choices, count, come_back, report]
- text: every office on the east side, is anyone in? let me know
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do LookFor("person") -> "in/office 5" then 3)
    ::V(3, do Navigate("office 6") then 4)
    ::V(4, do LookFor("person") -> "in/office 6" then 5)
    ::V(5, do Navigate("office 7") then 6)
    ::V(6, do LookFor("person") -> "in/office 7" then 7)
    ::V(7, do Navigate("office 8") then 8)
    ::V(8, do LookFor("person") -> "in/office 8" then 9)
    ::V(9, do Navigate("office 13") then 10)
    ::V(10, do LookFor("person") -> "in/office 13" then 11)
    ::V(11, do Navigate("office 14") then 12)
    ::V(12, do LookFor("person") -> "in/office 14" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("Someone is in {which in = yes}; nobody in {which in = no}") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, lookfor, person, come_back, report, terse, several_sentences]
  note: The east offices in the nearest-first order of every office (5, 6, 7, 8, 13, 14).
- text: Go to each meeting room and take a photo of the whiteboard.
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
    ::V(10, do Navigate("meeting room 2") then 11)
    ::V(11, do LookAt("whiteboard 2") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, end)
    ::nil)
  tags: [every, rooms, photo]
- text: Look round each of the labs for a printer and tell me which has one.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("printer") -> "printer/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("printer") -> "printer/robotics lab" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("A printer in {which printer = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, lookfor, come_back, report]
- text: Ask each person in the design lab whether they can make the 3 o'clock meeting, and for everyone who says yes, tell them it's in the boardroom.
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
    ::V(11, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, for_each_yes]
- text: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 8" then 17)
    ::V(17, do Navigate("office 13") then 18)
    ::V(18, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 13" then 19)
    ::V(19, do Navigate("office 14") then 20)
    ::V(20, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 14" then 21)
    ::V(21, do Navigate("office 12") then 22)
    ::V(22, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 12" then 23)
    ::V(23, do Navigate("office 11") then 24)
    ::V(24, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 11" then 25)
    ::V(25, do Navigate("office 10") then 26)
    ::V(26, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 10" then 27)
    ::V(27, do Navigate("office 9") then 28)
    ::V(28, do Ask("", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 9" then 29)
    ::V(29, do Navigate("home") then 30)
    ::V(30, do Say("{count snack = fruit} want fruit") then 31)
    ::V(31, end)
    ::nil)
  tags: [every, rooms, whoever, choices, count, come_back, report, several_sentences]
  note: 'Knocking is not an action: going in and asking whoever is there.'
- text: all meeting rooms - anyone there? then come tell me wich are empty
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
    ::V(10, do Say("Empty: {which person = no}") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, person, come_back, report, terse, typo, several_sentences]
- text: check every first aid kit in the building is still there, take a pic of each one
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
  tags: [every, things, photo, terse]
- text: Go to every office in the north row and ask if they're coming to lunch.
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 13" then 3)
    ::V(3, do Navigate("office 14") then 4)
    ::V(4, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 14" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 12" then 7)
    ::V(7, do Navigate("office 11") then 8)
    ::V(8, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 11" then 9)
    ::V(9, do Navigate("office 10") then 10)
    ::V(10, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 10" then 11)
    ::V(11, do Navigate("office 9") then 12)
    ::V(12, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 9" then 13)
    ::V(13, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no]
  note: 'North row: offices 9 to 14, in the nearest-first order of every office (13, 14, 12, 11, 10, 9).'
- text: Ask everyone in the design lab if they heard the fire drill. Come back and tell me who didn't.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Jun" then 3)
    ::V(3, do Ask("Maya", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Maya" then 4)
    ::V(4, do Ask("Leo", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{which drill = no} did not hear it") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, come_back, report, several_sentences]
- text: 'Every meeting room, please: is there a whiteboard in it?'
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("whiteboard") -> "whiteboard/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("whiteboard") -> "whiteboard/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("whiteboard") -> "whiteboard/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("whiteboard") -> "whiteboard/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("A whiteboard in {which whiteboard = yes}") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, report, come_back, polite]
- text: Check every store cupboard and the print room for the shredder.
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("shredder") -> "shredder/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("shredder") -> "shredder/store cupboard 2" then 5)
    ::V(5, do Navigate("print room") then 6)
    ::V(6, do LookFor("shredder") -> "shredder/print room" then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, lookfor, locked, list]
  note: Every store cupboard it can get into (3 is locked, said when the task is built), then the print room.
- text: Could you go round the offices and ask people whether they want to join the running club? Just the ones on the south row.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Do you want to join the running club?", ["yes", "no"]) -> "club/office 8" then 17)
    ::V(17, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, several_sentences, polite]
  note: 'South row: offices 1 to 8, nearest first (4, 3, 2, 1, 5, 6, 7, 8).'
- text: each lab, take a photo
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Photo() then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [every, rooms, photo, terse]
- text: Look in all of the meeting rooms for a plant and let me know how many have one.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("plant") -> "plant/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("plant") -> "plant/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("plant") -> "plant/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("plant") -> "plant/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count plant = yes} of the {count plant} meeting rooms have a plant") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, count, come_back, report]
- text: Go to each of the printers and take a picture of it, then come back.
  program: |
    P(V(1, do Navigate("printer 1") then 2),
    V(2, do LookAt("printer 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("printer 2") then 5)
    ::V(5, do LookAt("printer 2") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, end)
    ::nil)
  tags: [every, things, photo, come_back]
- text: Ask everyone in the design lab which snack they'd like, fruit crisps or chocolate, and for everyone who picks chocolate tell them it's in the kitchen.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Which snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
    ::V(3, if Is("snack/Jun", "chocolate") then 4 else 5)
    ::V(4, do Say("The chocolate is in the kitchen") then 5)
    ::V(5, do Ask("Maya", "Which snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Maya" then 6)
    ::V(6, if Is("snack/Maya", "chocolate") then 7 else 8)
    ::V(7, do Say("The chocolate is in the kitchen") then 8)
    ::V(8, do Ask("Leo", "Which snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Leo" then 9)
    ::V(9, if Is("snack/Leo", "chocolate") then 10 else 11)
    ::V(10, do Say("The chocolate is in the kitchen") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, everyone_in, design_lab, choices, for_each]
- text: Hiya, could you check all the corridors for anyone hanging about and let me know?
  program: |
    P(V(1, do Navigate("west corridor") then 2),
    V(2, do LookFor("person") -> "person/west corridor" then 3)
    ::V(3, do Navigate("north corridor") then 4)
    ::V(4, do LookFor("person") -> "person/north corridor" then 5)
    ::V(5, do Navigate("east corridor") then 6)
    ::V(6, do LookFor("person") -> "person/east corridor" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Someone in {which person = yes}") then 9)
    ::V(9, end)
    ::nil)
  tags: [every, rooms, lookfor, person, come_back, report, chatty, british, polite]
- text: Go to every fire extinguisher and take a photo of it.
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
  tags: [every, things, photo]
- text: Check the meeting room for a first-aid kit.
  asks: Which meeting room? There are four (meeting rooms 1 to 4). Or should I check every one?
  about: which meeting room (there are four)
  tags: [every, ambiguous, rooms]
- text: Ask everyone if they want lunch.
  asks: 'Who is everyone: everybody in the building, or the people in one room?'
  about: who 'everyone' is
  tags: [every, ambiguous, people]
