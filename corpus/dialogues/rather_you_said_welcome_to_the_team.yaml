name: rather you said welcome to the team
tags: [act_replace, say, wordy]
world: office
turns:
  - "go to the door"
  - "say hello"
  - "wait 5 seconds"
  - "go to the office"
  - "Actually, instead of saying hello at the door, I'd rather you said welcome to the team."
  - "Great, that's the whole task."
replies:
  - {turn: 5, match: '(Replaced|Changed) step 2: say "hello" → say "welcome to the team"'}
program: |
  P(V(1, do Navigate("door") then 2),
  V(2, do Say("welcome to the team") then 3)
  ::V(3, do Wait(5) then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
