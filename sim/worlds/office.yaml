# The default world: a hallway and three rooms on a 16 m x 10 m floor.
#
#   y=10 +--------------------+-------------------------------------+
#        |  kitchen           |  lab                                |
#        |  barista  coffee   |  hard hats   shovel     blue cone   |
#        |          machine   |                                     |
#  y=6.5 +--------[kitchen]---+---[lab]------+======door=====-------+
#        |   hallway   red cone              |                      |
#        |  > start                          | storeroom (locked:   |
#        |  (1.5, 5.25) facing east          |  no way in)          |
#    y=4 +-------------------[office]--------+----------------------+
#        |  office        crate                                     |
#        |                            water bottle   charging dock  |
#    y=0 +----------------------------------------------------------+
#       x=0                 x=5.5  x=6  x=8  x=10.5                x=16
#
# Doorways (1 m wide): kitchen door (4.0, 6.5), lab door (8.0, 6.5), office door (6.0, 4.0).
#
# What the tests rely on:
#  * Driving east from the start, the hallway is clear for ~9 m until the wall `hallway_end`
#    (x = 10.5, face at 10.45), so `do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5)` stops in front
#    of a wall.  Nothing stands within 0.6 m of the line y = 5.25 on the way.
#  * Navigate("kitchen") must go through the kitchen door: the kitchen is closed on all other sides,
#    and its door (x = 4) is east of the straight line from the start to the kitchen's centre.
#  * Visible: from the start, the RED CONE stands in plain view in the hallway (3.5 m ahead, 14 deg
#    to the left), while the CRATE, in the office 5 m away and 29 deg to the right (inside the
#    camera's field of view and range), is hidden by the wall `office_north`.
#  * The storeroom is walled off: there is no path to it (a PlanError), and its door is closed.
name: office
description: A hallway with a kitchen, a lab and an office off it; a locked storeroom at the end.
floor: {min: [0, 0], max: [16, 10]}

walls:
  - {name: outer_south, start: [0, 0], end: [16, 0], thickness: 0.1, height: 2.0}
  - {name: outer_east, start: [16, 0], end: [16, 10], thickness: 0.1, height: 2.0}
  - {name: outer_north, start: [16, 10], end: [0, 10], thickness: 0.1, height: 2.0}
  - {name: outer_west, start: [0, 10], end: [0, 0], thickness: 0.1, height: 2.0}
  # between the hallway (and the storeroom) and the office, along y = 4
  - {name: office_north, start: [0, 4], end: [16, 4], thickness: 0.1, height: 2.0}
  # between the hallway and the kitchen and lab, along y = 6.5
  - {name: hallway_north, start: [0, 6.5], end: [10.5, 6.5], thickness: 0.1, height: 2.0}
  # between the storeroom and the lab (the storeroom's closed door is on the lab side of it)
  - {name: storeroom_north, start: [10.5, 6.5], end: [16, 6.5], thickness: 0.1, height: 2.0}
  # the end of the hallway: the wall ahead of the start
  - {name: hallway_end, start: [10.5, 4], end: [10.5, 6.5], thickness: 0.1, height: 2.0}
  - {name: kitchen_east, start: [5.5, 6.5], end: [5.5, 10], thickness: 0.1, height: 2.0}

doorways:
  - name: kitchen door
    wall: hallway_north
    at: 4.0
    width: 1.0
    aliases: [the kitchen door, kitchen doorway, the kitchen doorway]
  - name: lab door
    wall: hallway_north
    at: 8.0
    width: 1.0
    aliases: [the lab door, lab doorway, the lab doorway]
  - name: office door
    wall: office_north
    at: 6.0
    width: 1.0
    aliases: [the office door, office doorway, the office doorway]

landmarks:
  # -- kitchen ---------------------------------------------------------------------
  - kind: body
    name: barista
    aliases: [the barista, the person in the kitchen]
    shape: cylinder
    size: [0.5, 0.5, 1.7]
    colour: green
    pose: {x: 1.5, y: 8.5}
  - kind: body
    name: coffee machine
    aliases: [the coffee machine, coffee maker, the coffee maker]
    shape: box
    size: [0.5, 0.4, 0.6]
    colour: black
    pose: {x: 5.0, y: 9.6}

  # -- hallway ---------------------------------------------------------------------
  # In plain view from the start.
  - kind: body
    name: red cone
    aliases: [the red cone, red traffic cone, the red traffic cone]
    shape: cylinder
    size: [0.35, 0.35, 0.7]
    colour: red
    pose: {x: 5.0, y: 6.1}

  # -- office ----------------------------------------------------------------------
  # Hidden from the start by the wall office_north.
  - kind: body
    name: crate
    aliases: [the crate, wooden crate, the wooden crate, box, the box]
    shape: box
    size: [0.6, 0.6, 0.5]
    colour: brown
    pose: {x: 6.0, y: 2.8}
  - kind: body
    name: water bottle
    aliases: [the water bottle, bottle, the bottle, bottle of water, a bottle of water, the bottle of water]
    shape: cylinder
    size: [0.08, 0.08, 0.25]
    colour: cyan
    pose: {x: 11.0, y: 1.5}
  - kind: marker
    name: charging dock
    aliases: [the charging dock, dock, the dock, charger, the charger]
    shape: box
    size: [0.5, 0.5]
    colour: orange
    pose: {x: 14.5, y: 1.0}

  # -- lab -------------------------------------------------------------------------
  - kind: body
    name: hard hats
    aliases: [the hard hats, hard hat, the hard hat, helmets, the helmets]
    shape: box
    size: [0.6, 0.4, 0.3]
    colour: yellow
    pose: {x: 7.0, y: 9.3}
  - kind: body
    name: shovel
    aliases: [the shovel, spade, the spade]
    shape: box
    size: [0.25, 0.06, 1.2]
    colour: grey
    pose: {x: 9.5, y: 9.9}
  - kind: body
    name: blue cone
    aliases: [the blue cone, blue traffic cone, the blue traffic cone]
    shape: cylinder
    size: [0.35, 0.35, 0.7]
    colour: blue
    pose: {x: 13.5, y: 8.5}
  # The storeroom's closed door, standing against storeroom_north on the lab side.
  - kind: body
    name: door
    aliases: [the door, storeroom door, the storeroom door, closed door, the closed door]
    shape: box
    size: [1.0, 0.06, 2.0]
    colour: brown
    pose: {x: 13.25, y: 6.58}

  # -- places ----------------------------------------------------------------------
  - {kind: place, name: kitchen, category: kitchen, aliases: [the kitchen], colour: beige, min: [0, 6.5], max: [5.5, 10]}
  - {kind: place, name: lab, category: lab, aliases: [the lab, laboratory, the laboratory], colour: cyan,
     min: [5.5, 6.5], max: [16, 10]}
  - {kind: place, name: office, category: office, aliases: [the office], colour: green, min: [0, 0], max: [16, 4]}
  - {kind: place, name: hallway, category: corridor, aliases: [the hallway, corridor, the corridor, hall, the hall], colour: grey,
     min: [0, 4], max: [10.5, 6.5]}
  - {kind: place, name: storeroom, category: store cupboard, aliases: [the storeroom, store room, the store room], colour: brown,
     min: [10.5, 4], max: [16, 6.5], unreachable: "the storeroom is locked, and I can't open doors"}

start: {x: 1.5, y: 5.25, heading: 0.0}
