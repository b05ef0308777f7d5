name: inventory asked about after saving
tags: [act_instruction, act_save, act_query_task, act_finish]
world: office
turns:
  - "go to the storeroom"
  - "take a pic"
  - "save as inventory"
  - "what's inventory again?"
  - "ok, go to the lab"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''inventory'''}
  - {turn: 4, match: '(?is)''inventory'' is:.*1\. go to the storeroom'}
  - {turn: 5, match: 'Added step 1'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
tasks: [inventory]
