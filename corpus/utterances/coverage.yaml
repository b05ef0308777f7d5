# no silent drops: verbs the robot cannot do, unknown places, missing values, and things that are not instructions
cases:
  - text: head to the kitchen and grab me a sandwich
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't grab
  - text: follow the barista
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't follow
  - text: could you open the lab door please
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't open
  - text: go to the storeroom and pick up the shovel
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't pick
  - text: bring me a coffee
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't bring
  - text: go to the kitchen and check if the coffee machine is on
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't check
  - text: please clean the kitchen
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't clean
  - text: push the crate into the hallway
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't push
  - text: dance for me
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't dance
  - text: carry the water bottle to the lab
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't carry
  - text: go to the office and knock on the door
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't knock
  - text: um fetch the hard hats
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't fetch
  - text: brew some coffee
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't brew
  - text: sing happy birthday
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't sing
  - text: go into the lab and water the plants
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't water
  - text: climb the stairs
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't climb
  - text: throw the red cone
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't throw
  - text: close the office door behind you
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't close
  - text: go to the lab, take a photo, and email it to me
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't email
  - text: go to the kitchen and ask the barista for a latte
    category: coverage
    world: office
    status: complete
    note: asking for something is saying it, as the paper's robot asks for a coffee (the convention of issue 4)
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("Can I get a latte please?") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the cafeteria
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)don't know.*cafeteria
  - text: head to the parking lot and take a picture
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)don't know.*parking lot
  - text: drive to the conference room and say hello
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)don't know.*conference room
  - text: go forward
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: okay now turn
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - (?i)which way
  - text: go to the lab and say
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)what should I say
  - text: go to the hallway and wait
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)how long
  - text: go to the cafeteria and dance
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't dance
      - (?i)don't know.*cafeteria
  - text: go forward and then grab the box
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't grab
      - (?i)how far
  - text: the red cone over there
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: how far is the lab from here?
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: nah, maybe later
    category: coverage
    status: not_understood
    program: null
  - text: wow the storeroom is such a mess
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: what's your name
    category: coverage
    status: not_understood
    program: null
  - text: the coffee machine
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: thanks a lot
    category: coverage
    status: not_understood
    program: null
  - text: is the barista in today?
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: it's freezing in the lab
    category: coverage
    world: office
    status: not_understood
    program: null
