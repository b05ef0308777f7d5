# The paper's get-coffee task taught in the coffee world: up to landmark one, five meters on, a right turn, and the
# barista (landmark three) asked for a coffee when in view.
name: get coffee in centimeters
tags: [run, do_until, stop_cond, move, turn, if, visible, say, hole_else, numbers]
world: coffee
turns:
  - "drive forward until you're within ten centimeters of landmark one"
  - "then go forward five meters"
  - "turn right ninety degrees"
  - "if you see landmark three say \"Can I get a coffee please\""
  - "nothing"
  - "that's all"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 0\.1 m of the landmark\[1\]\.'}
  - {turn: 4, match: 'What should I do if I don''t see the landmark\[3\]\?'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[1]") then 2),
  V(2, do Move(5, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, if Visible("landmark[3]") then 5 else 6)
  ::V(5, do Say("Can I get a coffee please") then 6)
  ::V(6, end)
  ::nil)
run:
  world: coffee
  status: terminated
  vertex: 6
  said: ["Can I get a coffee please"]
  photos: 0
