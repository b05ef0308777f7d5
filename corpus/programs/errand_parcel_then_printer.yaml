about: >-
  Ask Wei about the parcel (yes), look round the print room for the printer (printer 1: yes), come back
  and report both.
program: errand_parcel_then_printer.ig
tags: [errand, several_parts, navigate, ask, lookfor, printer, keep, is, hole, say, run]
traces:
  - input: ["yes", "yes"]
    ends: terminated
    vertex: 10
    actions:
      - Navigate("Wei's office")
      - Ask("Wei", "Is the parcel at reception yours?", ["yes", "no"])
      - Navigate("print room")
      - LookFor("printer")
      - Navigate("home")
      - Say("The parcel is Wei's")
      - 'Say("A printer in the print room: yes")'
  - input: ["no", "no"]
    ends: terminated
    vertex: 10
    actions:
      - Navigate("Wei's office")
      - Ask("Wei", "Is the parcel at reception yours?", ["yes", "no"])
      - Navigate("print room")
      - LookFor("printer")
      - Navigate("home")
      - Say("The parcel is not Wei's")
      - 'Say("A printer in the print room: no")'
run:
  world: building
  status: terminated
  vertex: 10
  said:
    - "Wei, is the parcel at reception yours?"
    - "The parcel is Wei's"
    - "A printer in the print room: yes"
  kept: {"parcel/Wei": "yes", "printer": "yes"}
  asked: ["Wei: Is the parcel at reception yours? → yes"]
  max_time: 1500
