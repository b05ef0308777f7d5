name: cannot save yet
tags: [named_task, hole_distance, move]
world: office
turns:
  - "move forward"
  - "call this task scoot"
  - "one meter"
  - "call this task scoot"
  - "done"
replies:
  - {turn: 2, match: 'I can''t save it yet: How far should I move forward, or until what\?'}
  - {turn: 4, match: 'Saved ''scoot'' \(1 step, .*\) and started a new task\.'}
  - {turn: 5, match: 'There is nothing to finish yet\.'}
# saving closes the task and starts a new one, which is empty
program: null
tasks: ['scoot']
