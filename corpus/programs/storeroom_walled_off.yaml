about: 'Navigate to a place with no way in fails before the robot moves.'
program: storeroom_walled_off.ig
tags: [navigate, run]
run:
  world: office
  status: action_failed
  vertex: 1
  near: {point: [1.5, 5.25], within: 0.05}
