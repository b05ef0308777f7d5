# The paper's get-coffee world, laid out so that corpus/programs/getcoffee.ig runs verbatim to `end`
# (vertex 8) having said "Can I get a coffee please?".  A 10 m x 7 m café:
#
#   y=7 +-------------------------------------------+
#       |                                           |
#   y=4 | > start   [2][1]  ------ 5 m ------>  *   |     * where V3 ends, about (7.8, 4)
#       | (1, 4)    blue red                    |   |       V4 turns right: facing south
#       |                                       v   |
#   y=2 |                                   barista |     landmark[3], (7.75, 2.0)
#       |                              [  counter ] |
#   y=0 +-------------------------------------------+
#      x=0                                        x=10
#
# How each vertex plays out:
#  V1 `Move(5, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[1]")`: from (1, 4) heading east, the centre
#     comes within 0.1 m of landmark[1]'s nearest point (x = 2.8) at x = 2.7: the robot stops there,
#     about 1.7 m on.
#  V2 `Move(0, 0, -12.5, 0.2, 0.2) until Stop(0.1, "landmark[2]")`: turning in place leaves the
#     centre where it is; landmark[2] is a floor marker covering x 2.2 .. 2.8 right before
#     landmark[1], so the centre is already over it (distance 0, and still within 0.1 m for an
#     overshoot of up to 0.2 m past x = 2.7): the condition holds at once.
#  V3 `Move(5, 0, 0, ...)`: 5 m east to about (7.7 .. 7.9, 4); 2 m to the east wall.
#  V4 `Move(0, 0, -1.57, ...)`: a right turn to face south.
#  V5 `Visible("landmark[3]")`: the barista (a green cylinder 0.5 m across, 1.7 m tall) stands 2 m
#     straight ahead, in front of the counter: in view, so V6 says "Can I get a coffee please?".
# Every wall is at least 1 m from the robot's path (centre line).
name: coffee
description: The paper's get-coffee run - two floor markers on the way, then the barista after a right turn.
floor: {min: [0, 0], max: [10, 7]}

walls:
  - {name: south, start: [0, 0], end: [10, 0], thickness: 0.1, height: 2.0}
  - {name: east, start: [10, 0], end: [10, 7], thickness: 0.1, height: 2.0}
  - {name: north, start: [10, 7], end: [0, 7], thickness: 0.1, height: 2.0}
  - {name: west, start: [0, 7], end: [0, 0], thickness: 0.1, height: 2.0}

landmarks:
  - kind: marker
    name: landmark[1]
    aliases: [the red marker, red marker, the first marker, first marker]
    shape: cylinder
    size: [0.4, 0.4]
    colour: red
    pose: {x: 3.0, y: 4.0}
  - kind: marker
    name: landmark[2]
    aliases: [the blue marker, blue marker, the second marker, second marker]
    shape: box
    size: [0.6, 0.6]
    colour: blue
    pose: {x: 2.5, y: 4.0}
  - kind: body
    name: landmark[3]
    aliases: [barista, the barista]
    shape: cylinder
    size: [0.5, 0.5, 1.7]
    colour: green
    pose: {x: 7.75, y: 2.0}
  - kind: body
    name: counter
    aliases: [the counter, coffee counter, the coffee counter]
    shape: box
    size: [2.4, 0.6, 0.9]
    colour: brown
    pose: {x: 7.75, y: 0.6}
  - kind: body
    name: coffee machine
    aliases: [the coffee machine]
    shape: box
    size: [0.4, 0.4, 0.6]
    colour: black
    pose: {x: 9.4, y: 0.5}
  - {kind: place, name: café, category: café, aliases: [cafe, the café, the cafe], colour: beige, min: [0, 0], max: [10, 7]}

start: {x: 1.0, y: 4.0, heading: 0.0}
