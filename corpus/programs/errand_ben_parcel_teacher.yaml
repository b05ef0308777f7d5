about: >-
  Ben (office 11) has no answer about parcels in the world file: the question goes to the teacher, who
  answers no (run.answers); the report says the teacher was asked, and the answer is kept and branched on.
program: errand_ben_parcel_teacher.ig
tags: [errand, navigate, ask, keep, teacher, is, hole, say, run]
traces:
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Ben's office")
      - Ask("Ben", "Is this parcel yours?", ["yes", "no"])
      - Navigate("home")
      - Say("Ben says it is not his")
      - 'Say("Ben: no")'
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Ben, is this parcel yours?"
    - "Ben says it is not his"
    - "Ben: no"
  answers: ["no"]
  kept: {"parcel/Ben": "no"}
  asked: ["Ben: Is this parcel yours? → no answer I know of: asked you"]
  max_time: 1500
