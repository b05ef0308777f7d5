name: a very long instruction
tags: [bad_input, say]
world: office
turns:
  - >-
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward go forward go forward go forward go forward go forward go forward go forward go forward
      go forward
  - "say I am still here"
  - "done"
replies:
  - {turn: 1, match: 'too long for me to follow as one turn\. Tell me a step or a few steps at a time\.'}
program: |
  P(V(1, do Say("I am still here") then 2),
  V(2, end)
  ::nil)
