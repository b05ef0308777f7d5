# held-out coverage - verbs the robot cannot do, unknown places, things that are not instructions, and polite requests that are
cases:
  - text: could you go to the kitchen and grab me a coffee
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t grab'
  - text: follow the barista to the lab please
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t follow'
  - text: go to the storeroom and open the door
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t open'
  - text: pick up the water bottle and bring it to the office
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t pick'
      - '(?i)I can''t bring'
  - text: head to the kitchen and check whether the kettle has boiled
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t check'
  - text: push the crate over by the wall, would you
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t push'
  - text: knock on the office door and say hello
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t knock'
  - text: go to the cafeteria and take a picture
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)cafeteria'
  - text: wow it's really bright in here today
    category: coverage
    status: not_understood
    program: null
  - text: no thanks, not right now
    category: coverage
    status: not_understood
    program: null
  - text: the blue one by the window
    category: coverage
    status: not_understood
    program: null
  - text: is the lab far from here?
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: can you head to the lab please?
    category: coverage
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, end)
      ::nil)
