# tests/test_chat.py: stopping a run and replacing the step goes on from there; the task itself changes.
name: stop turn right instead
tags: [run, run_stop, do_until, visible, photo]
world: office
turns:
  - "spin until you see the blue cone"
  - "then take a picture"
  - "that's all"
  - "@3 stop, turn right instead"
  - "go"
  - "show me the program"
replies:
  - {turn: 4, match: 'I''ll hear that 3 s into the run'}
  - {turn: 5, match: 'interrupted at step 1: the teacher said stop; then terminated at the end'}
  - {turn: 6, match: '^P\(V\(1, do Move\(0, 0, -1\.5708, 0\.5, 0\.5\) then 2\)'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 1
  near: {point: [1.5, 5.25], within: 0.1}
