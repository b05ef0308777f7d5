name: undo until there is nothing left to undo
tags: [act_undo, nothing_to_undo, say]
world: office
turns:
  - "say hello"
  - "undo"
  - "undo"
  - "say good morning"
  - "go to the kitchen"
  - "that's the task"
replies:
  - {turn: 2, match: 'Undone: took out step 1 \(say "hello"\)'}
  - {turn: 3, match: 'There is nothing to undo'}
program: |
  P(V(1, do Say("good morning") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, end)
  ::nil)
