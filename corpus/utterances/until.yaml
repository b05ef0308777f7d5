# Utterances for the English -> instruction graph translator (issue 4): category `until`.
# DoUntil: move forward (1 m steps) or turn (0.2618 rad steps) until a condition.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- forward until seen
  - text: move forward until you see the red cone
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: drive forward until you find the crate
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: go forward slowly until you see the water bottle
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.2, 0.2) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: go forward until you see the red traffic cone
    category: until
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  # -- forward until reached / near
  - text: keep going until you reach the kitchen
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen") then 2),
      V(2, end)
      ::nil)
  - text: keep driving until you get to the crate
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "crate") then 2),
      V(2, end)
      ::nil)
  - text: go straight until you are next to the barista
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "barista") then 2),
      V(2, end)
      ::nil)
  - text: keep going forward until you arrive at the lab
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "lab") then 2),
      V(2, end)
      ::nil)
  - text: move forward until you're within two feet of the door
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.6096, "door") then 2),
      V(2, end)
      ::nil)
  - text: go forward until you're three feet away from the box
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.9144, "box") then 2),
      V(2, end)
      ::nil)
  - text: drive forward until you are one meter shy of the coffee machine
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "coffee machine") then 2),
      V(2, end)
      ::nil)
  # -- forward until an obstacle
  - text: drive forward until you hit the wall
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
    note: 'the wall is an obstacle, not a landmark: reach/hit the wall is Obstacle(0.5)'
  - text: go forward until you can't move anymore
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive until there's something in front of you
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward until you bump into something
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  # -- until told
  - text: keep moving forward until I say stop
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  - text: go forward until I tell you to stop
    category: until
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  # -- turning until
  - text: turn left until you see the blue cone
    category: until
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, end)
      ::nil)
  - text: keep turning right until you spot the barista
    category: until
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, end)
      ::nil)
  - text: spin until you notice the shovel
    category: until
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
  - text: turn until you find the crate
    category: until
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: keep rotating to the left until I say stop
    category: until
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  - text: keep turning until you see landmark two
    category: until
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("landmark[2]") then 2),
      V(2, end)
      ::nil)
  - text: turn right until you see the spade
    category: until
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
