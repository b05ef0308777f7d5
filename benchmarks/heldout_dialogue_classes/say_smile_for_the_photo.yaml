name: say smile for the photo
tags: [repair_keeps_commands, say, photo_word]
world: office
turns:
  - "go to the kitchen"
  - "say \"smile for the photo\""
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: say "smile for the photo"'}
  - {turn: 2, match: '^(?![\s\S]*take a photo)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("smile for the photo") then 3)
  ::V(3, end)
  ::nil)
