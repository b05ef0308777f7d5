name: hallway snap saved and nothing after
tags: [act_instruction, act_save, act_finish]
world: office
turns:
  - "go to the hallway"
  - "face north"
  - "take a photo"
  - "save this as hallway snap"
  - "thats all for today, thanks"
replies:
  - {turn: 4, match: 'Saved ''hallway snap'''}
program: null
tasks: [hallway snap]
