# "say that again" repeats what was said, across a step that said nothing.
name: say good evening face north say that again
tags: [reading, repeat, say, pronoun, polite]
world: office
turns:
  - "say good evening"
  - "face north"
  - "now say that again, please"
  - "done"
replies:
  - {turn: 3, match: 'Added step 3: say "good evening"'}
  - {turn: 3, match: '^(?![\s\S]*say "(that|it) again)'}
program: |
  P(V(1, do Say("good evening") then 2),
  V(2, do Face(1.5708) then 3)
  ::V(3, do Say("good evening") then 4)
  ::V(4, end)
  ::nil)
