about: >-
  Ask Daniel, then go to store cupboard 3, which is locked: the run fails at vertex 3, and what was kept
  before (Daniel's yes) is still in the report.
program: errand_store_cupboard_3_locked.ig
tags: [errand, navigate, ask, keep, locked, action_failed, hole, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 6
run:
  world: building
  status: action_failed
  vertex: 3
  said: ["Daniel, is the parcel yours?"]
  kept: {"parcel/Daniel": "yes"}
  asked: ["Daniel: Is the parcel yours? → yes"]
  max_time: 1500
