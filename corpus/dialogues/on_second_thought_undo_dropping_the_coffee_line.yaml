name: on second thought undo dropping the coffee line
tags: [act_undo, act_delete, wordy, say]
world: office
turns:
  - "go to the coffee machine"
  - "say coffee is ready"
  - "go to the office"
  - "you can drop the part where you say coffee is ready"
  - "Hmm, on second thought, I'd like to keep that after all, so undo that please."
  - "OK, that's the whole task."
replies:
  - {turn: 4, match: 'Deleted step 2 \(say "coffee is ready"\)'}
  - {turn: 5, match: 'Undone: deleted step 2 .* is back'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Say("coffee is ready") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
