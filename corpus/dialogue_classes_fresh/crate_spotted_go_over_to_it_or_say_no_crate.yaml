# "it" is the crate named in the same sentence, not the office the robot went to.
name: crate spotted go over to it or say no crate
tags: [it_is_the_named_thing, if, visible, navigate, say, pronoun]
world: office
turns:
  - "head over to the office"
  - "if you can see the crate go over to it, otherwise say no crate here"
  - "done"
replies:
  - {turn: 2, match: 'go to the crate'}
  - {turn: 2, match: '^(?![\s\S]*go to the office)'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, if Visible("crate") then 3 else 4)
  ::V(3, do Navigate("crate") then 5)
  ::V(4, do Say("no crate here") then 5)
  ::V(5, end)
  ::nil)
