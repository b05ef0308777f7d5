about: >-
  First-aid kits in the lobby (kit 4, by reception), the design lab (kit 5) and the robotics lab (none).
program: errand_kit_lobby_and_design_lab.ig
tags: [errand, navigate, lookfor, kit, keep, each, hole, say, run]
traces:
  - input: ["yes", "yes", "no"]
    ends: terminated
    vertex: 9
    actions:
      - Navigate("lobby")
      - LookFor("first-aid kit")
      - Navigate("design lab")
      - LookFor("first-aid kit")
      - Navigate("robotics lab")
      - LookFor("first-aid kit")
      - Navigate("home")
      - 'Say("lobby: yes, design lab: yes and robotics lab: no")'
run:
  world: building
  status: terminated
  vertex: 9
  said: ["lobby: yes, design lab: yes and robotics lab: no"]
  kept: {"kit/lobby": "yes", "kit/design lab": "yes", "kit/robotics lab": "no"}
  max_time: 1500
