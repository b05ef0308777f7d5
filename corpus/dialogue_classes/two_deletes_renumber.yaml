# After step 1 is deleted the old step 3 is step 2.
name: two deletes renumber
tags: [numbering_and_replies, act_delete, say, renumber]
world: office
turns:
  - "say one"
  - "say two"
  - "say three"
  - "delete step 1"
  - "delete step 2"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 1 \(say "one"\)'}
  - {turn: 5, match: 'Deleted step 2 \(say "three"\)'}
program: |
  P(V(1, do Say("two") then 2),
  V(2, end)
  ::nil)
