about: >-
  Plants in offices 6, 13 and 14, going round the locked server room and store cupboard 3: the world file
  puts plant 3 in office 6 and none in 13 or 14.
program: errand_plants_avoiding_locked.ig
tags: [errand, navigate, lookfor, locked, keep, which, hole, say, run]
traces:
  - input: ["yes", "no", "no"]
    ends: terminated
    vertex: 10
run:
  world: building
  status: terminated
  vertex: 10
  said:
    - "A plant in office 6; none in office 13 and office 14"
    - "I did not go into the server room or store cupboard 3: they are locked"
  kept: {"plant/office 6": "yes", "plant/office 13": "no", "plant/office 14": "no"}
  max_time: 1500
