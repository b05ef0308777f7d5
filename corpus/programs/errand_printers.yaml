about: >-
  Printers: the world file has one in the print room and one in the design lab, none in the robotics lab.
program: errand_printers.ig
tags: [errand, navigate, lookfor, printer, every, keep, which, hole, say, run]
traces:
  - input: ["yes", "no", "yes"]
    ends: terminated
    vertex: 9
    actions:
      - Navigate("design lab")
      - LookFor("printer")
      - Navigate("robotics lab")
      - LookFor("printer")
      - Navigate("print room")
      - LookFor("printer")
      - Navigate("home")
      - Say("Printers in design lab and print room; none in robotics lab")
run:
  world: building
  status: terminated
  vertex: 9
  said: ["Printers in design lab and print room; none in robotics lab"]
  kept: {"printer/design lab": "yes", "printer/robotics lab": "no", "printer/print room": "yes"}
  max_time: 1500
