# Errands (tuned part): what the robot cannot do (carrying: it has no arm; the locked rooms).
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Bring me a coffee from the kitchen, please.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing a coffee
  tags: [refused, carrying, polite]
- text: Could you pick up the parcel from reception and take it to Wei?
  refuses: I have no arm, so I can't carry or pick up things
  what: picking up the parcel and taking it to Wei
  tags: [refused, carrying, polite]
- text: Ask Priya if she wants a tea, and if she does, bring her one.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing Priya a tea
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you want a tea?", ["yes", "no"]) -> "tea/Priya" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no, if_so]
  note: The question makes sense on its own; the bringing is left out.
- text: Check the server room for a first-aid kit.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room
  tags: [refused, locked]
- text: Go into store cupboard 3 and see if the ladder's there.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: going into store cupboard 3
  tags: [refused, locked]
- text: Check store cupboards 1, 2 and 3 for the ladder and tell me where it is.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: store cupboard 3
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("ladder") -> "ladder/store cupboard 2" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("The step ladder is in {which ladder = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [refused, locked, list, lookfor, come_back, report]
- text: Take this letter to Hannah.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking a letter to Hannah
  tags: [refused, carrying, terse]
- text: Fetch the step ladder from store cupboard 1 and leave it in meeting room 2.
  refuses: I have no arm, so I can't carry or pick up things
  what: fetching the step ladder and leaving it in meeting room 2
  tags: [refused, carrying]
- text: Go to the server room and take a photo of the servers.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room
  tags: [refused, locked, photo]
- text: Grab me a sandwich from the kitchen and then ask Ben if he wants one too.
  refuses: I have no arm, so I can't carry or pick up things
  what: grabbing a sandwich
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Do you want a sandwich?", ["yes", "no"]) -> "sandwich/Ben" then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, yes_no]
- text: carry these chairs to the bordroom
  refuses: I have no arm, so I can't carry or pick up things
  what: carrying the chairs
  tags: [refused, carrying, terse, typo]
- text: Could you water the plants in the lobby and in meeting room 2?
  refuses: I have no arm, so I can't carry or pick up things
  what: watering the plants
  tags: [refused, carrying, no_arm, polite]
- text: Open the server room door for the IT guy, he's waiting outside it.
  refuses: I can't open doors, and the server room is locked
  what: opening the server room door
  tags: [refused, locked, no_arm, context]
- text: Ask everyone in the design lab if they want a coffee and bring them one each.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing the coffees
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Jun" then 3)
    ::V(3, do Ask("Maya", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Maya" then 4)
    ::V(4, do Ask("Leo", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Leo" then 5)
    ::V(5, end)
    ::nil)
  tags: [refused, carrying, everyone_in, design_lab, yes_no]
- text: Please drop this file off at Marco's office and ask him to sign it.
  refuses: I have no arm, so I can't carry or pick up things
  what: dropping the file off (and so asking him to sign it)
  tags: [refused, carrying, polite]
  note: 'Asking him to sign a file he has not been given makes no sense on its own: no program.'
- text: Look in the server room and store cupboard 3 for the spare monitor.
  refuses: the server room and store cupboard 3 are both locked, and I can't open doors
  what: going into the server room and store cupboard 3
  tags: [refused, locked]
- text: Check offices 13 and 14 and the server room for anyone in, then tell me.
  refuses: the server room is locked, and I can't open doors
  what: the server room
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, do Navigate("office 14") then 4)
    ::V(4, do LookFor("person") -> "person/office 14" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Someone in {which person = yes}; nobody in {which person = no}") then 7)
    ::V(7, end)
    ::nil)
  tags: [refused, locked, list, anyone_in, come_back, report]
- text: Hand Daniel his keys, they're on my desk.
  refuses: I have no arm, so I can't carry or pick up things
  what: handing Daniel his keys
  tags: [refused, carrying, context]
- text: Pick up the first-aid kit from the kitchen and put it in the boardroom, the boardroom hasn't got one.
  refuses: I have no arm, so I can't carry or pick up things
  what: moving the first-aid kit
  tags: [refused, carrying, context]
- text: Go to Sofia's office and give her this birthday card, and sing happy birthday to her!
  refuses: I have no arm, so I can't carry or pick up things
  what: giving Sofia the card
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Say("Happy birthday to you, happy birthday dear Sofia, happy birthday to you!") then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, message, chatty]
- text: Take the post round to everyone in the design lab.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the post round
  tags: [refused, carrying, everyone_in]
- text: Could you get the spare chairs out of store cupboard 2 and bring them to meeting room 1? Then ask Priya if she needs anything else.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing the chairs (and so asking Priya if she needs anything else)
  tags: [refused, carrying, several_sentences, polite]
  note: '''Anything else'' only makes sense after the chairs: nothing sensible is left.'
- text: Get the toolbox from the robotics lab and bring it here, ta.
  refuses: I have no arm, so I can't carry or pick up things
  what: bringing the toolbox
  tags: [refused, carrying, british, terse, polite]
- text: Look in store cupboard 3, then store cupboard 2, for the spare chairs. Tell me where they are.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: store cupboard 3
  program: |
    P(V(1, do Navigate("store cupboard 2") then 2),
    V(2, do LookFor("chairs") -> "chairs/store cupboard 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Spare chairs in store cupboard 2: {chairs/store cupboard 2}") then 5)
    ::V(5, end)
    ::nil)
  tags: [refused, locked, list, lookfor, come_back, report, several_sentences]
- text: Ask Marco if he's got the spare key to the server room, and if he has, go and check the servers are ok.
  refuses: the server room is locked, and I can't open doors (a key is no use to me)
  what: checking the servers (and so asking Marco for the key)
  tags: [refused, locked, people, if_so]
  note: 'The question only serves the check of the servers, which it cannot do: no program.'
- text: Take the printouts from the print room to Lena and ask her whether they're the right ones.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the printouts to Lena (and so asking about them)
  tags: [refused, carrying]
