name: get coffee or say nobody
tags: [run, do_until, stop_cond, move, turn, if, visible, say, feet_degrees]
world: coffee
turns:
  - "go forward until you reach the red marker"
  - "go forward five meters"
  - "turn right 90 degrees"
  - "if you see the barista say \"Can I get a coffee please\", otherwise say where is everyone"
  - "that's all"
  - "go"
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "landmark[1]") then 2),
  V(2, do Move(5, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, if Visible("landmark[3]") then 5 else 6)
  ::V(5, do Say("Can I get a coffee please") then 7)
  ::V(6, do Say("where is everyone") then 7)
  ::V(7, end)
  ::nil)
run:
  world: coffee
  status: terminated
  vertex: 7
  said: ["Can I get a coffee please"]
  photos: 0
