# Errands (tuned part): coming back and reporting, counting, 'is anyone in ...'.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Is anyone in office 13?
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/office 13", "yes") then 5 else 7)
    ::V(5, do Say("Someone is in office 13") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in office 13") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, terse]
  note: 'A question to the robot: it goes, looks, comes back and answers.'
- text: Go see if there's anybody in the kitchen and come tell me.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("person") -> "person/kitchen" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anybody in the kitchen: {person/kitchen}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back]
- text: Ask Priya, Aisha, Marco and Hannah whether they want fruit, crisps or chocolate, then tell me how many want fruit.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Aisha" then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Marco" then 7)
    ::V(7, do Navigate("Hannah's office") then 8)
    ::V(8, do Ask("Hannah", "Would you like fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Hannah" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count snack = fruit} of {count snack} want fruit") then 11)
    ::V(11, end)
    ::nil)
  tags: [report, count, people, choices, list, come_back]
- text: Can you count how many people in the design lab want lunch?
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want lunch?", ["yes", "no"]) -> "lunch/Jun" then 3)
    ::V(3, do Ask("Maya", "Do you want lunch?", ["yes", "no"]) -> "lunch/Maya" then 4)
    ::V(4, do Ask("Leo", "Do you want lunch?", ["yes", "no"]) -> "lunch/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count lunch = yes} of the {count lunch} in the design lab want lunch") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, count, everyone_in, design_lab, yes_no, come_back]
- text: Check meeting room 1, then 2, then 3 for a first-aid kit and tell me which have one.
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 1" then 3)
    ::V(3, do Navigate("meeting room 2") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/meeting room 2" then 5)
    ::V(5, do Navigate("meeting room 3") then 6)
    ::V(6, do LookFor("first-aid kit") -> "kit/meeting room 3" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("A first-aid kit in {which kit = yes}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, list, rooms, lookfor, come_back]
  note: A list in the order given, not the nearest-first order.
- text: Is the boardroom free? Have a look and tell me.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/meeting room 4", "no") then 5 else 7)
    ::V(5, do Say("The boardroom is free") then 6)
    ::V(6, end)
    ::V(7, do Say("Someone is in the boardroom") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, several_sentences]
- text: ask Wei and Sofia if they're coming to the 3 o'clock then come back and tell me who's coming
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Wei" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Sofia" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Coming to the 3 o'clock: {which meeting = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, yes_no, come_back, terse]
- text: Look in office 14 for anyone, and office 13 too, then let me know.
  program: |
    P(V(1, do Navigate("office 14") then 2),
    V(2, do LookFor("person") -> "person/office 14" then 3)
    ::V(3, do Navigate("office 13") then 4)
    ::V(4, do LookFor("person") -> "person/office 13" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each person}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, anyone_in, lookfor, list, come_back]
- text: Check if the first-aid kit is in the kitchen and tell me yes or no.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("A first-aid kit in the kitchen: {kit/kitchen}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, lookfor, come_back]
- text: how many of Lena, Ben and Hannah heard the fire drill? go and ask them and report back
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Lena" then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Ask("Ben", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Ben" then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Ask("Hannah", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Hannah" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count drill = yes} of {count drill} heard the fire drill") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, yes_no, come_back, terse, several_sentences]
- text: 'Find out who wants tea and who wants coffee: Priya, Marco, Daniel. Tell me when you''re back.'
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
    ::V(3, do Navigate("Marco's office") then 4)
    ::V(4, do Ask("Marco", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Marco" then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Ask("Daniel", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Daniel" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Tea for {which drink = tea}; coffee for {which drink = coffee}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, people, choices, list, come_back, several_sentences]
- text: go to office 9 and tell me if anyones there
  program: |
    P(V(1, do Navigate("office 9") then 2),
    V(2, do LookFor("person") -> "person/office 9" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in office 9: {person/office 9}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, typo, terse]
- text: Is there a printer in the robotics lab?
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("printer") -> "printer/robotics lab" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("printer/robotics lab", "yes") then 5 else 7)
    ::V(5, do Say("There is a printer in the robotics lab") then 6)
    ::V(6, end)
    ::V(7, do Say("There is no printer in the robotics lab") then 6)
    ::nil)
  tags: [report, lookfor, come_back, terse]
- text: Go to the print room and see if anyone's using the printer. Report back.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("person") -> "person/print room" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in the print room: {person/print room}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, several_sentences]
- text: Could you ask Jun what snack he wants and tell me when you're back? He sits in the design lab, by the window.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "What snack would you like?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Jun would like {snack/Jun}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, people, choices, design_lab, context, come_back, polite, several_sentences]
  note: 'No choices are named: the world''s snacks (fruit, crisps, chocolate) are the choices, as in the other snack errands.'
- text: Please ask Marco and Aisha if they'd like to come to lunch, then come back and tell me what they both said.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Would you like to come to lunch?", ["yes", "no"]) -> "lunch/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Would you like to come to lunch?", ["yes", "no"]) -> "lunch/Aisha" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each lunch}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, yes_no, come_back, polite]
- text: Ask Sofia if she's coming to lunch and come back and tell me. If she is, remind me to book a table for two.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Sofia: {lunch/Sofia}") then 5)
    ::V(5, if Is("lunch/Sofia", "yes") then 6 else 7)
    ::V(6, do Say("Remember to book a table for two") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, yes_no, if_so, come_back, several_sentences]
- text: How many of the meeting rooms have a plant in them? Go and count.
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
  tags: [report, count, every, rooms, lookfor, come_back, several_sentences]
- text: Check the lobby for the first-aid kit, then the kitchen, and tell me if either is missing.
  program: |
    P(V(1, do Navigate("lobby") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/lobby" then 3)
    ::V(3, do Navigate("kitchen") then 4)
    ::V(4, do LookFor("first-aid kit") -> "kit/kitchen" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Missing from: {which kit = no}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, lookfor, list, come_back]
- text: Ask Hannah, Ben and Lena whether they'd prefer pizza or sushi on Friday. Come back and tell me the votes.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you prefer pizza or sushi on Friday?", ["pizza", "sushi"]) -> "food/Hannah" then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Ask("Ben", "Would you prefer pizza or sushi on Friday?", ["pizza", "sushi"]) -> "food/Ben" then 5)
    ::V(5, do Navigate("Lena's office") then 6)
    ::V(6, do Ask("Lena", "Would you prefer pizza or sushi on Friday?", ["pizza", "sushi"]) -> "food/Lena" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count food = pizza} for pizza and {count food = sushi} for sushi") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, choices, list, come_back, teacher_answers, several_sentences]
- text: Is Daniel at his desk? Have a look and let me know.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do LookFor("person") -> "person/office 7" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Someone in Daniel's office: {person/office 7}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, people, come_back, several_sentences]
- text: Go and ask Aisha if the 3 o'clock is still on. Come back and tell me what she said, and if she said no, tell me to cancel the room.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Is the 3 o'clock meeting still on?", ["yes", "no"]) -> "meeting/Aisha" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Aisha said {meeting/Aisha}") then 5)
    ::V(5, if Is("meeting/Aisha", "no") then 6 else 7)
    ::V(6, do Say("Please cancel the room") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, yes_no, if_not, come_back, several_sentences]
- text: ask Priya tea or coffee, come back and tell me, then go to Marco and ask him the same and come back again and tell me
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya would like {drink/Priya}") then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Marco" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Marco would like {drink/Marco}") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, people, choices, come_back, terse]
- text: Tell me whether anyone's in the robotics lab.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("person") -> "person/robotics lab" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in the robotics lab: {person/robotics lab}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back]
- text: Could you have a look in meeting room 3 and meeting room 4 and tell me which one's empty?
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookFor("person") -> "person/meeting room 3" then 3)
    ::V(3, do Navigate("meeting room 4") then 4)
    ::V(4, do LookFor("person") -> "person/meeting room 4" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Empty: {which person = no}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, anyone_in, lookfor, list, come_back, polite]
- text: Ask the people in offices 10, 11 and 12 if they want a snack, fruit, crisps or chocolate, and tell me how many of each.
  program: |
    P(V(1, do Navigate("office 10") then 2),
    V(2, do Ask("", "Would you like a snack: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 10" then 3)
    ::V(3, do Navigate("office 11") then 4)
    ::V(4, do Ask("", "Would you like a snack: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 11" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do Ask("", "Would you like a snack: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/office 12" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count snack = fruit} fruit, {count snack = crisps} crisps and {count snack = chocolate} chocolate") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, whoever, choices, list, come_back]
- text: Is there anyone in office 2? Tom's supposed to be off this week.
  program: |
    P(V(1, do Navigate("office 2") then 2),
    V(2, do LookFor("person") -> "person/office 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("person/office 2", "yes") then 5 else 7)
    ::V(5, do Say("Someone is in office 2") then 6)
    ::V(6, end)
    ::V(7, do Say("Nobody is in office 2") then 6)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, context, several_sentences]
- text: Go and check whether Grace is in. Tell me.
  program: |
    P(V(1, do Navigate("Grace's office") then 2),
    V(2, do LookFor("person") -> "person/office 8" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in Grace's office: {person/office 8}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, people, come_back, terse, several_sentences]
- text: Ask Wei if he wants a coffee and tell me. Thanks
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei wants a coffee: {coffee/Wei}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, people, yes_no, come_back, polite, several_sentences]
- text: please go find out if there's a first aid kit in meeting room 2 and come back and tell me, if there isn't tell me to order one
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("A first-aid kit in meeting room 2: {kit/meeting room 2}") then 5)
    ::V(5, if Is("kit/meeting room 2", "no") then 6 else 7)
    ::V(6, do Say("Please order a first-aid kit for meeting room 2") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, lookfor, if_not, come_back, polite]
- text: How many want fruit?
  asks: Who should I ask? Everyone in a room, or particular people?
  about: who to ask
  tags: [report, count, ambiguous]
