# Errands by a sixth author who had not read the builder; 30 held-out siblings in benchmarks/heldout_errands/fresh5.yaml.

- text: Would you mind popping along to Hannah's office and letting her know the fire drill has been moved to Thursday? Cheers.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Say("The fire drill has been moved to Thursday.") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, british, polite, thanks]

- text: How many people in the design lab want to order lunch today? Ask them and come back with a number.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want to order lunch today?", ["yes", "no"]) -> "lunch/Jun" then 3)
    ::V(3, do Ask("Maya", "Do you want to order lunch today?", ["yes", "no"]) -> "lunch/Maya" then 4)
    ::V(4, do Ask("Leo", "Do you want to order lunch today?", ["yes", "no"]) -> "lunch/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count lunch = yes} of them want to order lunch.") then 7)
    ::V(7, end)
    ::nil)
  note: 'everyone in the design lab: Jun, Maya and Leo in the world file''s order, one Navigate for all three'
  tags: [every, people, count, come_back, report, design_lab]

- text: Please take this envelope over to Daniel in office 7.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the envelope to Daniel
  tags: [refused, carrying, people]

- text: ask Ben, no wait, Hannah, whether she wants tea or coffee and tell me
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Hannah" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Hannah would like {drink/Hannah}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choice, self_correction, report, terse]

- text: Marco - in for the 3 o'clock y/n?
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you in for the 3 o'clock?", ["yes", "no"]) -> "3 o'clock/Marco" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Marco: {3 o'clock/Marco}.") then 5)
    ::V(5, end)
    ::nil)
  note: 'a question put to the robot: it goes, asks, comes back and answers'
  tags: [people, yes_no, report, terse, text_speak]

- text: Go round all the meeting rooms and see which ones have got a first aid kit. Let me know which ones don't.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("first-aid kit") -> "first-aid kit/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("first-aid kit") -> "first-aid kit/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("first-aid kit") -> "first-aid kit/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("first-aid kit") -> "first-aid kit/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("There is no first-aid kit in {which first-aid kit = no}.") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, look, report, which]

- text: Ask Sofia if she's coming to the fire drill briefing. If she isn't, tell her it's compulsory for everyone on her corridor.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Are you coming to the fire drill briefing?", ["yes", "no"]) -> "briefing/Sofia" then 3)
    ::V(3, if Is("briefing/Sofia", "no") then 4 else 5)
    ::V(4, do Say("The fire drill briefing is compulsory for everyone on your corridor.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, multi_sentence]

- text: Go into the server room and check the lights on the rack are all green.
  refuses: the server room is locked, and I can't open doors
  what: checking the server rack's lights in the server room
  tags: [refused, locked, server_room]

- text: Ask Lena, then Ben, then Hannah whether they want a coffee. Tell me who said yes.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Lena" then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Ask("Ben", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Ben" then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Ask("Hannah", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Hannah" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{which coffee = yes} said yes.") then 9)
    ::V(9, end)
    ::nil)
  tags: [people, list_order, yes_no, report, which]

- text: could you ask him whether the package turned up yet
  asks: Who should I ask? I don't know who 'him' is.
  about: which person 'him' is
  tags: [ambiguous, pronoun, people, yes_no]

- text: Have a look in the kitchen for the first aid kit and if you spot it, snap a photo so I know where it lives.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("first-aid kit") -> "first-aid kit/kitchen" then 3)
    ::V(3, if Is("first-aid kit/kitchen", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, end)
    ::nil)
  tags: [look, when_found, photo, if_so]

- text: ask every1 in the design lab what snack they want - fruit, crisps or chocolate - and tell me
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "What snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
    ::V(3, do Ask("Maya", "What snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Maya" then 4)
    ::V(4, do Ask("Leo", "What snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{each snack}.") then 7)
    ::V(7, end)
    ::nil)
  note: 'Maya has no snack answer in the world: the teacher is asked (scripted: crisps)'
  tags: [every, people, choice, report, each, text_speak, design_lab]

- text: Make me a cup of tea would you, love? Milk, no sugar.
  refuses: I have no arm, so I can't make tea or carry a cup
  what: making a cup of tea
  tags: [refused, making_tea, british, multi_sentence]

- text: anyone in office 14 atm?
  program: |
    P(V(1, do Navigate("office 14") then 2),
    V(2, do LookFor("person") -> "person/office 14" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in office 14: {person/office 14}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [look, person, report, terse, text_speak, is_anyone]

- text: Ask Aisha if she'd rather meet in meeting room 1 or meeting room 3. If she says 3, go and check there's a whiteboard in there and let me know.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Would you rather meet in meeting room 1 or meeting room 3?", ["meeting room 1", "meeting room 3"]) -> "room/Aisha" then 3)
    ::V(3, if Is("room/Aisha", "meeting room 3") then 4 else 8)
    ::V(4, do Navigate("meeting room 3") then 5)
    ::V(5, do LookFor("whiteboard") -> "whiteboard/meeting room 3" then 6)
    ::V(6, do Navigate("home") then 7)
    ::V(7, do Say("Whiteboard in meeting room 3: {whiteboard/meeting room 3}.") then 8)
    ::V(8, end)
    ::nil)
  note: 'the world has no answer for Aisha on this: the teacher is asked'
  tags: [people, choice, if_they_say, look, report, multi_sentence]

- text: Daniel's parcel came in at reception. Tell him it's arrived and bring it up to him, would you?
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing Daniel's parcel up to him
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Say("Your parcel has arrived at reception.") then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, message, background, multi_sentence]

- text: cn u go to the kitchn and take a pic of the cofee machine, think its leaking again
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookAt("coffee machine") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [photo, typos, text_speak, background]

- text: Ask everybody on the east side, so Wei, Sofia and Daniel, whether they're doing the fire drill, and thank anyone who says yes.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you doing the fire drill?", ["yes", "no"]) -> "drill/Wei" then 3)
    ::V(3, if Is("drill/Wei", "yes") then 4 else 5)
    ::V(4, do Say("Thank you!") then 5)
    ::V(5, do Navigate("Sofia's office") then 6)
    ::V(6, do Ask("Sofia", "Are you doing the fire drill?", ["yes", "no"]) -> "drill/Sofia" then 7)
    ::V(7, if Is("drill/Sofia", "yes") then 8 else 9)
    ::V(8, do Say("Thank you!") then 9)
    ::V(9, do Navigate("Daniel's office") then 10)
    ::V(10, do Ask("Daniel", "Are you doing the fire drill?", ["yes", "no"]) -> "drill/Daniel" then 11)
    ::V(11, if Is("drill/Daniel", "yes") then 12 else 13)
    ::V(12, do Say("Thank you!") then 13)
    ::V(13, end)
    ::nil)
  tags: [people, list_order, yes_no, for_each_yes, if_so]

- text: Hey buddy, so basically I need you to, like, go check the print room and see if anyone's in there, 'cause I've got a huge job to print. Just come back and tell me.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("person") -> "person/print room" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in the print room: {person/print room}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [look, person, is_anyone, report, american, fillers, background]

- text: Look in store cupboard 3 for the extension leads, and then go and tell Wei the 2pm is cancelled.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: looking in store cupboard 3 for the extension leads
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Say("The 2pm is cancelled.") then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, locked, message, people]

- text: Find out how many of Priya, Aisha, Marco and Wei would like a cuppa, and come and tell me the number.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like a cuppa?", ["yes", "no"]) -> "cuppa/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Would you like a cuppa?", ["yes", "no"]) -> "cuppa/Aisha" then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Would you like a cuppa?", ["yes", "no"]) -> "cuppa/Marco" then 7)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Would you like a cuppa?", ["yes", "no"]) -> "cuppa/Wei" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count cuppa = yes} would like a cuppa.") then 11)
    ::V(11, end)
    ::nil)
  tags: [people, list_order, count, yes_no, come_back, report, british]

- text: Check whether the projector in meeting room 2 is switched on.
  asks: I don't know of a projector in meeting room 2. What should I look for there?
  about: the projector (the world has none)
  tags: [ambiguous, unknown_thing, look]

- text: Take photos of the whiteboards in meeting rooms 1, 2 and 3, in that order.
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookAt("whiteboard 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 2") then 5)
    ::V(5, do LookAt("whiteboard 2") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("meeting room 3") then 8)
    ::V(8, do LookAt("whiteboard 3") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, end)
    ::nil)
  tags: [photo, list_order, things]

- text: Ask Jun whether he wants the design review on Tuesday or Wednesday, then tell Maya what he said.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want the design review on Tuesday or Wednesday?", ["Tuesday", "Wednesday"]) -> "review/Jun" then 3)
    ::V(3, do Say("Maya, Jun wants the design review on {review/Jun}.") then 4)
    ::V(4, end)
    ::nil)
  note: 'Maya is in the design lab too: no second Navigate'
  tags: [people, choice, message, relay, design_lab]

- text: marco - ur car is blocking the loading bay. go tell him pls
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Say("Your car is blocking the loading bay.") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message, text_speak, terse]

- text: Fetch me the toolbox from the robotics lab.
  refuses: I have no arm, so I can't carry or pick up things
  what: fetching the toolbox from the robotics lab
  tags: [refused, fetching, carrying]

- text: Is Daniel at his desk? I don't want to walk all the way over there for nothing.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do LookFor("person") -> "person/office 7" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Someone in Daniel's office: {person/office 7}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [look, person, report, background, multi_sentence]

- text: Ask Sofia if she's having lunch with us today. If yes, tell her we're meeting in the kitchen at 12:30; otherwise just come back.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Are you having lunch with us today?", ["yes", "no"]) -> "lunch/Sofia" then 3)
    ::V(3, if Is("lunch/Sofia", "yes") then 4 else 6)
    ::V(4, do Say("We're meeting in the kitchen at 12:30.") then 5)
    ::V(5, end)
    ::V(6, do Navigate("home") then 5)
    ::nil)
  tags: [people, yes_no, if_so, otherwise, message, come_back]

- text: Lena's presenting at 2 and forgot her USB stick. Give it to her, it's on my desk.
  refuses: I have no arm, so I can't carry or pick up things
  what: giving Lena the USB stick
  tags: [refused, carrying, handing_over, background, multi_sentence]

- text: Let Aisha know her 3 o'clock with the client has moved to the boardroom and ask if that's ok. Come back and tell me.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Say("Your 3 o'clock with the client has moved to the boardroom.") then 3)
    ::V(3, do Ask("Aisha", "Is that ok?", ["yes", "no"]) -> "ok/Aisha" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Aisha says {ok/Aisha}.") then 6)
    ::V(6, end)
    ::nil)
  tags: [people, message, yes_no, come_back, report]

- text: Could you nip up to the design lab and ask Maya if she fancies a coffee? Ta.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Do you fancy a coffee?", ["yes", "no"]) -> "coffee/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, british, polite, thanks]

- text: 'Ask Priya two things: does she want tea or coffee, and is she coming to the 3 o''clock. Report back.'
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
    ::V(3, do Ask("Priya", "Are you coming to the 3 o'clock?", ["yes", "no"]) -> "3 o'clock/Priya" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Priya would like {drink/Priya}, and to the 3 o'clock she said {3 o'clock/Priya}.") then 6)
    ::V(6, end)
    ::nil)
  tags: [people, choice, yes_no, report, two_questions]

- text: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do Ask("", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/office 13" then 3)
    ::V(3, do Navigate("office 14") then 4)
    ::V(4, do Ask("", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/office 14" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do Ask("", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/office 12" then 7)
    ::V(7, do Navigate("office 11") then 8)
    ::V(8, do Ask("", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/office 11" then 9)
    ::V(9, do Navigate("office 10") then 10)
    ::V(10, do Ask("", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/office 10" then 11)
    ::V(11, do Navigate("office 9") then 12)
    ::V(12, do Ask("", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/office 9" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("{which delivery = yes} said yes.") then 15)
    ::V(15, end)
    ::nil)
  note: offices 9-14 open onto the north corridor; every()'s order kept; Ben has no delivery answer
  tags: [every, subset, whoever, yes_no, report, which]

- text: Go and water the plant in Sofia's office, it's looking a bit sad.
  refuses: I have no arm, so I can't water plants or pick things up
  what: watering the plant in office 6
  tags: [refused, no_arm, background]

- text: Go check if the meeting room is free.
  asks: 'Which meeting room? There are four: meeting rooms 1, 2, 3 and 4 (the boardroom).'
  about: which meeting room
  tags: [ambiguous, which_one, look]

- text: I'm running a bit late this morning. Could you tell Wei and Sofia that stand-up is pushed to 10:15? And ask each of them if that's a problem, then come back and let me know.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Say("Stand-up is pushed to 10:15.") then 3)
    ::V(3, do Ask("Wei", "Is that a problem?", ["yes", "no"]) -> "problem/Wei" then 4)
    ::V(4, do Navigate("Sofia's office") then 5)
    ::V(5, do Say("Stand-up is pushed to 10:15.") then 6)
    ::V(6, do Ask("Sofia", "Is that a problem?", ["yes", "no"]) -> "problem/Sofia" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("Is it a problem? {each problem}.") then 9)
    ::V(9, end)
    ::nil)
  tags: [people, message, list_order, yes_no, report, each, background, multi_sentence]

- text: Go round Marco, Aisha, Tom and Priya in that order and count how many want a sandwich from the lunch run.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want a sandwich from the lunch run?", ["yes", "no"]) -> "lunch/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Do you want a sandwich from the lunch run?", ["yes", "no"]) -> "lunch/Aisha" then 5)
    ::V(5, do Navigate("Tom's office") then 6)
    ::V(6, do Ask("Tom", "Do you want a sandwich from the lunch run?", ["yes", "no"]) -> "lunch/Tom" then 7)
    ::V(7, do Navigate("Priya's office") then 8)
    ::V(8, do Ask("Priya", "Do you want a sandwich from the lunch run?", ["yes", "no"]) -> "lunch/Priya" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count lunch = yes} want a sandwich.") then 11)
    ::V(11, end)
    ::nil)
  note: '''count'' implies telling the teacher the number'
  tags: [people, list_order, count, yes_no, away, report]

- text: Take a pic of each meeting room so I can see how messy they are after the offsite.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookAt("meeting room 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 3") then 5)
    ::V(5, do LookAt("meeting room 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("meeting room 1") then 8)
    ::V(8, do LookAt("meeting room 1") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("meeting room 2") then 11)
    ::V(11, do LookAt("meeting room 2") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, end)
    ::nil)
  tags: [every, photo, rooms, background]

- text: Ask Ben if he's had lunch yet. If he hasn't, ask whether he'd like a sandwich or soup and let me know.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Have you had lunch yet?", ["yes", "no"]) -> "lunch/Ben" then 3)
    ::V(3, if Is("lunch/Ben", "no") then 4 else 7)
    ::V(4, do Ask("Ben", "Would you like a sandwich or soup?", ["sandwich", "soup"]) -> "order/Ben" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Ben would like {order/Ben}.") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, if_not, choice, nested, report]

- text: Get the first-aid kit from the kitchen and take it to Ben, he's cut his finger. Oh and tell Hannah the drill starts at 2.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the kitchen first-aid kit to Ben
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Say("The fire drill starts at 2.") then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, message, people, multi_sentence]

- text: Is the step ladder still in store cupboard 1?
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Step ladder in store cupboard 1: {ladder/store cupboard 1}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [look, report, question_to_robot]

- text: Um, hi, so I was wondering if you could, like, go find out from Lena whether she's actually coming to the three o'clock or not, and get back to me? She never answers her messages. Thanks a bunch!
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you coming to the three o'clock?", ["yes", "no"]) -> "three o'clock/Lena" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Lena says {three o'clock/Lena}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, report, american, fillers, wordy, background, thanks]

- text: ask the design lab lot if they want to join the fire drill walkthrough, and tell the ones who say yes to meet at reception at 2
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want to join the fire drill walkthrough?", ["yes", "no"]) -> "walkthrough/Jun" then 3)
    ::V(3, if Is("walkthrough/Jun", "yes") then 4 else 5)
    ::V(4, do Say("Please meet at reception at 2.") then 5)
    ::V(5, do Ask("Maya", "Do you want to join the fire drill walkthrough?", ["yes", "no"]) -> "walkthrough/Maya" then 6)
    ::V(6, if Is("walkthrough/Maya", "yes") then 7 else 8)
    ::V(7, do Say("Please meet at reception at 2.") then 8)
    ::V(8, do Ask("Leo", "Do you want to join the fire drill walkthrough?", ["yes", "no"]) -> "walkthrough/Leo" then 9)
    ::V(9, if Is("walkthrough/Leo", "yes") then 10 else 11)
    ::V(10, do Say("Please meet at reception at 2.") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, people, for_each_yes, if_so, message, design_lab, british]

- text: Check if there's anybody in the robotics lab, and if there is, ask them whether the charging dock's free.
  program: |
    P(V(1, do Navigate("robotics lab") then 2),
    V(2, do LookFor("person") -> "person/robotics lab" then 3)
    ::V(3, if Is("person/robotics lab", "yes") then 4 else 5)
    ::V(4, do Ask("", "Is the charging dock free?", ["yes", "no"]) -> "dock/robotics lab" then 5)
    ::V(5, end)
    ::nil)
  tags: [look, person, if_so, whoever, yes_no]

- text: Find out from Daniel whether he'd prefer pizza, sushi or curry for Friday, and report back.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Would you prefer pizza, sushi or curry for Friday?", ["pizza", "sushi", "curry"]) -> "food/Daniel" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Daniel would prefer {food/Daniel}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choice, report]

- text: Head to the kitchen and announce there's birthday cake at reception. Then come straight back.
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do Say("There's birthday cake at reception!") then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, end)
    ::nil)
  tags: [message, place, come_back, multi_sentence]

- text: Nip round to office 16 and see if anyone's there.
  asks: 'There''s no office 16 here: the offices go from 1 to 14. Which office did you mean?'
  about: which office (there is no office 16)
  tags: [ambiguous, unknown_place, look, british]

- text: Ask Wei whether he wants the client lunch set up in the boardroom or the kitchen. If he says the kitchen, take a photo of the kitchen table so he can see how big it is.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Do you want the client lunch set up in the boardroom or the kitchen?", ["boardroom", "kitchen"]) -> "lunch/Wei" then 3)
    ::V(3, if Is("lunch/Wei", "kitchen") then 4 else 7)
    ::V(4, do Navigate("kitchen") then 5)
    ::V(5, do LookAt("kitchen table") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, end)
    ::nil)
  tags: [people, choice, if_they_say, photo, multi_sentence]

- text: Go and wish Jun a happy birthday from all of us at reception, then come back.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Say("Happy birthday, Jun, from all of us at reception!") then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, end)
    ::nil)
  tags: [people, message, come_back, design_lab]

- text: How many of the meeting rooms actually have a whiteboard? Go and look.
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
    ::V(10, do Say("{count whiteboard = yes} of the meeting rooms have a whiteboard.") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, look, count, report, question_to_robot]

- text: Tell Ben the wifi's down for an hour, and then go into the server room and restart the big rack.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room and restarting the rack
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Say("The wifi is down for an hour.") then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, locked, server_room, message, people]

- text: Check the first-aid kit's still there.
  asks: 'Which first-aid kit? There are five: in the kitchen, meeting room 1, meeting room 3, the lobby and the design lab.'
  about: which first-aid kit
  tags: [ambiguous, which_one, look]

- text: Tell Hannah, Ben and Lena that the north corridor's being mopped at 4, so keep their doors shut.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Say("The north corridor is being mopped at 4, so please keep your door shut.") then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Say("The north corridor is being mopped at 4, so please keep your door shut.") then 5)
    ::V(5, do Navigate("Lena's office") then 6)
    ::V(6, do Say("The north corridor is being mopped at 4, so please keep your door shut.") then 7)
    ::V(7, end)
    ::nil)
  tags: [people, message, list_order]

- text: See if there's anyone in meeting room 1, and if there is, get a photo of the whiteboard before they wipe it.
  program: |
    P(V(1, do Navigate("meeting room 1") then 2),
    V(2, do LookFor("person") -> "person/meeting room 1" then 3)
    ::V(3, if Is("person/meeting room 1", "yes") then 4 else 6)
    ::V(4, do LookAt("whiteboard 1") then 5)
    ::V(5, do Photo() then 6)
    ::V(6, end)
    ::nil)
  tags: [look, person, if_so, photo]

- text: Go ask Ms Henderson from accounts if the invoices are done.
  asks: Who is Ms Henderson? I don't know anyone by that name, or where accounts sits.
  about: who Ms Henderson is
  tags: [ambiguous, unknown_person, people, yes_no]

- text: Go round all the printers and check nobody's left pages on them. Take a photo of each.
  program: |
    P(V(1, do Navigate("printer 1") then 2),
    V(2, do LookAt("printer 1") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("printer 2") then 5)
    ::V(5, do LookAt("printer 2") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, end)
    ::nil)
  tags: [every, photo, things, multi_sentence]

- text: Tell the guy in the corner office that the pizza's here.
  asks: Which corner office do you mean? Offices 1, 8 and 9 are all on corners, and I don't know who 'the guy' is.
  about: which office and which person
  tags: [ambiguous, which_one, message]

- text: Pop into office 5 and ask whoever's there if they've seen a blue mug with a duck on it. Let me know.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Have you seen a blue mug with a duck on it?", ["yes", "no"]) -> "mug/office 5" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("In office 5 they said {mug/office 5}.") then 5)
    ::V(5, end)
    ::nil)
  tags: [whoever, yes_no, report, british]

- text: Tell both of them the meeting's off.
  asks: Who should I tell? I don't know who 'both of them' are.
  about: which two people 'both of them' are
  tags: [ambiguous, pronoun, message]

- text: Right, the caterers want final numbers by noon. Could you ask Hannah whether she's vegetarian, vegan or neither? If she says vegan, also ask her if she's allergic to nuts. Then pop back and tell me what she said.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Are you vegetarian, vegan or neither?", ["vegetarian", "vegan", "neither"]) -> "diet/Hannah" then 3)
    ::V(3, if Is("diet/Hannah", "vegan") then 4 else 8)
    ::V(4, do Ask("Hannah", "Are you allergic to nuts?", ["yes", "no"]) -> "nuts/Hannah" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Hannah is {diet/Hannah}; allergic to nuts: {nuts/Hannah}.") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Hannah says {diet/Hannah}.") then 7)
    ::nil)
  tags: [people, choice, if_they_say, nested, yes_no, report, british, background, multi_sentence]
