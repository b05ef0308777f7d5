about: >-
  An errand of several parts: Hannah says yes (fire drill), meeting room 3 has a kit and meeting room 4
  (the boardroom) has none, so the report asks for one there.
program: errand_fire_drill_then_kits.ig
tags: [errand, several_parts, navigate, ask, lookfor, kit, keep, which, is, hole, say, run]
traces:
  - input: ["yes", "yes", "no"]
    ends: terminated
    vertex: 12
    actions:
      - Navigate("Hannah's office")
      - Ask("Hannah", "Did you hear the fire drill?", ["yes", "no"])
      - Navigate("meeting room 3")
      - LookFor("first-aid kit")
      - Navigate("meeting room 4")
      - LookFor("first-aid kit")
      - Navigate("home")
      - 'Say("Hannah heard the fire drill: yes")'
      - Say("Kits missing from meeting room 4")
      - Say("Please put a first-aid kit in the boardroom")
run:
  world: building
  status: terminated
  vertex: 12
  said:
    - "Hannah, did you hear the fire drill?"
    - "Hannah heard the fire drill: yes"
    - "Kits missing from meeting room 4"
    - "Please put a first-aid kit in the boardroom"
  kept: {"drill/Hannah": "yes", "kit/meeting room 3": "yes", "kit/meeting room 4": "no"}
  asked: ["Hannah: Did you hear the fire drill? → yes"]
  max_time: 1500
