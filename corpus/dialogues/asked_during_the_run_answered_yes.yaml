name: asked during the run answered yes
tags: [run, run_asked, asked, if, navigate, photo]
world: office
turns:
  - "if the lab is empty take a picture of it"
  - "nothing"
  - "then go to the lab"
  - "done"
  - "go"
  - "yes, it is"
program: |
  P(V(1, if Asked("is the lab empty?") then 2 else 3),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  photos: 1
