# The seed program taught step by step: the turn until landmark two holds at once (the marker is under the robot).
name: get coffee as in the paper
tags: [run, do_until, stop_cond, move, turn, if, visible, say, noise, numbers]
world: coffee
turns:
  - "uh drive forward until you are within point one meters of landmark one"
  - "turn right until you're within point one meters of landmark two"
  - "then go forward five meters"
  - "turn right"
  - "if you see landmark three say \"Can I get a coffee please\", otherwise do nothing"
  - "that's all"
  - "go"
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[1]") then 2),
  V(2, do Move(0, 0, -0.2618, 0.5, 0.5) until Stop(0.1, "landmark[2]") then 3)
  ::V(3, do Move(5, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, if Visible("landmark[3]") then 6 else 7)
  ::V(6, do Say("Can I get a coffee please") then 7)
  ::V(7, end)
  ::nil)
run:
  world: coffee
  status: terminated
  vertex: 7
  said: ["Can I get a coffee please"]
  photos: 0
