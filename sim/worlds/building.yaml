# One floor of an office building, 40 m x 25 m, for errands: visit rooms, ask people questions,
# look for things, come back to the teacher.  Three corridors and the lobby join every room:
#
#   y=25 +---------------------+-----------+-----------------+---------------------------+
#        | design lab          | meeting   | meeting room 4  | robotics lab              |
#        | Jun  Maya  (Leo)    | room 3    | (the boardroom) | toolbox  workbench        |
#        | design table        | table     | boardroom table | robot arm                 |
#        | printer 2   kit 5   | kit 3     | whiteboard 4    | charging dock (marker)    |
#        |                     | whiteboard| plant 4         |                           |
#   y=19 +-----------------  --+----  -----+----  -----------+-  ------------------------+
#        | north corridor                                      closed doors (===):       |
#        |     x extinguisher 3                                server room, cupboard 3   |
# y=16.5 +-  ----+-  ----+-  ----+-  ----+               +-  ----+-  ----+-==---+--==----+
#        |ofc 9  |ofc 10 |ofc 11 |ofc 12 |  lobby        |ofc 13 |ofc 14 |server|store   |
#        |(Omar) |Lena   |Ben    |Hannah |  (open to the |(none) |(none) |room  |cupbd 3 |
#        |       |       |       |       |  corridors)   |       |       |LOCKED|LOCKED  |
# y=12.5 +-------+-------+-------+-------+               +-------+-------+------++-------+
#        |ofc 1  |ofc 2  |ofc 3  |ofc 4  |  sofa         |ofc 5  |ofc 6  |ofc 7  |ofc 8  |
#        |Priya  |(Tom)  |Aisha  |Marco  |               |Wei    |Sofia  |Daniel |(Grace)|
#        |       |       |       |       |               |       |plant 3|       |       |
#  y=8.5 +-  ----+-  ----+-  ----+-  ----+               +-  ----+-  ----+-  ----+-  ----+
#        | west corridor                                   east corridor                 |
#        |             x extinguisher 1                                 x ext. 2         |
#    y=6 +------   -+--------  -+----  --+               +-  -----+  ------+   ----------+
#        |meeting   |kitchen    | store  | ^ home, start | store  | print  |meeting      |
#        |room 1    |kit 1      |cupbd 1 | (19.2, 4.9) N |cupbd 2 | room   |room 2       |
#        |kit 2     |table      |        | [reception]   |        |printer |table        |
#        |table     |coffee m.  |step    | plant 1 kit 4 |spare   |shredder|plant 2      |
#        |whiteboard|fridge ctr |ladder  |  front door   |chairs  |        |whiteboard 2 |
#    y=0 +----------+-----------+--------+---------------+--------+--------+-------------+
#     x= 0       4       8       12      16              24      28      32      36      40
#
#   ofc N = office N; (Name) = away today; (none) = nobody works there; kit = first-aid kit;
#   x = fire extinguisher; a gap in a wall is a doorway; === a closed door (no gap behind it).
#
# Layout:
#  * The lobby (x 16-24) runs from the front door to the north corridor: the west and east
#    corridors (y 6-8.5) and the north corridor (y 16.5-19) all open into it, with no wall between.
#    Corridors are 2.5 m between wall centre lines (2.4 m clear); nothing stands in them but a fire
#    extinguisher against a wall in each (2.18 m clear beside it) and the two closed doors (2.34 m).
#  * Doorways: 1.0 m (offices, store cupboards, print room), 1.2 m (meeting rooms, kitchen, labs).
#    No body stands within 0.7 m of a doorway or within 0.6 m of the line through its middle.
#  * Every body stands at least 0.45 m from every wall face (bar the extinguishers and doors), so
#    the robot can stop 0.35 m in front of it; every present person at least 0.8 m from walls and desks.
#  * The server room and store cupboard 3 are locked: their walls are whole, and a closed door body
#    stands against the north corridor's wall where their doors would be (like office.yaml's storeroom).
#  * Offices: a desk against the back wall, the person (if any) standing between door and desk.
#  * Things of a kind are numbered; each one's alias says where it is ("the first-aid kit in the
#    kitchen").  First-aid kits: kitchen, meeting rooms 1 and 3, lobby, design lab (none in meeting
#    rooms 2 and 4).  Printers: print room, design lab.  A whiteboard in each meeting room.
#  * The teacher (home) and the robot's start: the lobby, (19.2, 4.9), just north-west of the
#    reception desk, facing north into the building.
name: building
description: One floor of an office building - offices, meeting rooms, labs and a kitchen off three corridors and the lobby.
floor: {min: [0, 0], max: [40, 25]}

walls:
  # -- the outside -----------------------------------------------------------------
  - {name: outer_south, start: [0, 0], end: [40, 0], thickness: 0.1, height: 2.5}
  - {name: outer_east, start: [40, 0], end: [40, 25], thickness: 0.1, height: 2.5}
  - {name: outer_north, start: [40, 25], end: [0, 25], thickness: 0.1, height: 2.5}
  - {name: outer_west, start: [0, 25], end: [0, 0], thickness: 0.1, height: 2.5}

  # -- east-west walls, south to north (each starts at its west end: a doorway's `at` is its x,
  #    less 24 for the walls east of the lobby) --------------------------------------
  # the west and east corridors' south walls: the south rooms' doors
  - {name: west_corridor_south, start: [0, 6], end: [16, 6], thickness: 0.1, height: 2.5}
  - {name: east_corridor_south, start: [24, 6], end: [40, 6], thickness: 0.1, height: 2.5}
  # the west and east corridors' north walls: the doors of offices 1-4 and 5-8
  - {name: west_corridor_north, start: [0, 8.5], end: [16, 8.5], thickness: 0.1, height: 2.5}
  - {name: east_corridor_north, start: [24, 8.5], end: [40, 8.5], thickness: 0.1, height: 2.5}
  # back to back: the south row of offices and the north row
  - {name: west_offices_middle, start: [0, 12.5], end: [16, 12.5], thickness: 0.1, height: 2.5}
  - {name: east_offices_middle, start: [24, 12.5], end: [40, 12.5], thickness: 0.1, height: 2.5}
  # the north corridor's south walls: the doors of offices 9-12, 13 and 14 (the server room and
  # store cupboard 3 have closed doors standing against this wall, and no gap)
  - {name: north_corridor_south_west, start: [0, 16.5], end: [16, 16.5], thickness: 0.1, height: 2.5}
  - {name: north_corridor_south_east, start: [24, 16.5], end: [40, 16.5], thickness: 0.1, height: 2.5}
  # the north corridor's north wall: the doors of the labs and meeting rooms 3 and 4
  - {name: north_corridor_north, start: [0, 19], end: [40, 19], thickness: 0.1, height: 2.5}

  # -- north-south walls, west to east ----------------------------------------------
  # the south rooms
  - {name: meeting_room_1_east, start: [5.5, 0], end: [5.5, 6], thickness: 0.1, height: 2.5}
  - {name: kitchen_east, start: [11.5, 0], end: [11.5, 6], thickness: 0.1, height: 2.5}
  - {name: lobby_west_south, start: [16, 0], end: [16, 6], thickness: 0.1, height: 2.5}
  - {name: lobby_east_south, start: [24, 0], end: [24, 6], thickness: 0.1, height: 2.5}
  - {name: store_cupboard_2_east, start: [28.5, 0], end: [28.5, 6], thickness: 0.1, height: 2.5}
  - {name: print_room_east, start: [33, 0], end: [33, 6], thickness: 0.1, height: 2.5}
  # the offices, both rows at once (the corridors meet the lobby between y 6 and 8.5: no wall)
  - {name: offices_x4, start: [4, 8.5], end: [4, 16.5], thickness: 0.1, height: 2.5}
  - {name: offices_x8, start: [8, 8.5], end: [8, 16.5], thickness: 0.1, height: 2.5}
  - {name: offices_x12, start: [12, 8.5], end: [12, 16.5], thickness: 0.1, height: 2.5}
  - {name: lobby_west_north, start: [16, 8.5], end: [16, 16.5], thickness: 0.1, height: 2.5}
  - {name: lobby_east_north, start: [24, 8.5], end: [24, 16.5], thickness: 0.1, height: 2.5}
  - {name: offices_x28, start: [28, 8.5], end: [28, 16.5], thickness: 0.1, height: 2.5}
  - {name: offices_x32, start: [32, 8.5], end: [32, 16.5], thickness: 0.1, height: 2.5}
  - {name: offices_x36, start: [36, 8.5], end: [36, 12.5], thickness: 0.1, height: 2.5}
  - {name: server_room_east, start: [35.5, 12.5], end: [35.5, 16.5], thickness: 0.1, height: 2.5}
  # the north rooms
  - {name: design_lab_east, start: [11, 19], end: [11, 25], thickness: 0.1, height: 2.5}
  - {name: meeting_room_3_east, start: [17, 19], end: [17, 25], thickness: 0.1, height: 2.5}
  - {name: meeting_room_4_east, start: [26, 19], end: [26, 25], thickness: 0.1, height: 2.5}

doorways:
  # -- off the west corridor ---------------------------------------------------------
  - {name: meeting room 1 door, wall: west_corridor_south, at: 4.3, width: 1.2,
     aliases: [the meeting room 1 door]}
  - {name: kitchen door, wall: west_corridor_south, at: 10.5, width: 1.2, aliases: [the kitchen door]}
  - {name: store cupboard 1 door, wall: west_corridor_south, at: 14.5, width: 1.0,
     aliases: [the store cupboard 1 door]}
  - {name: office 1 door, wall: west_corridor_north, at: 1.5, width: 1.0, aliases: [the office 1 door]}
  - {name: office 2 door, wall: west_corridor_north, at: 5.5, width: 1.0, aliases: [the office 2 door]}
  - {name: office 3 door, wall: west_corridor_north, at: 9.5, width: 1.0, aliases: [the office 3 door]}
  - {name: office 4 door, wall: west_corridor_north, at: 13.5, width: 1.0, aliases: [the office 4 door]}
  # -- off the east corridor ---------------------------------------------------------
  - {name: store cupboard 2 door, wall: east_corridor_south, at: 1.5, width: 1.0,
     aliases: [the store cupboard 2 door]}
  - {name: print room door, wall: east_corridor_south, at: 5.5, width: 1.0, aliases: [the print room door]}
  - {name: meeting room 2 door, wall: east_corridor_south, at: 10.2, width: 1.2,
     aliases: [the meeting room 2 door]}
  - {name: office 5 door, wall: east_corridor_north, at: 1.5, width: 1.0, aliases: [the office 5 door]}
  - {name: office 6 door, wall: east_corridor_north, at: 5.5, width: 1.0, aliases: [the office 6 door]}
  - {name: office 7 door, wall: east_corridor_north, at: 9.5, width: 1.0, aliases: [the office 7 door]}
  - {name: office 8 door, wall: east_corridor_north, at: 13.5, width: 1.0, aliases: [the office 8 door]}
  # -- off the north corridor --------------------------------------------------------
  - {name: office 9 door, wall: north_corridor_south_west, at: 1.5, width: 1.0, aliases: [the office 9 door]}
  - {name: office 10 door, wall: north_corridor_south_west, at: 5.5, width: 1.0, aliases: [the office 10 door]}
  - {name: office 11 door, wall: north_corridor_south_west, at: 9.5, width: 1.0, aliases: [the office 11 door]}
  - {name: office 12 door, wall: north_corridor_south_west, at: 13.5, width: 1.0, aliases: [the office 12 door]}
  - {name: office 13 door, wall: north_corridor_south_east, at: 1.5, width: 1.0, aliases: [the office 13 door]}
  - {name: office 14 door, wall: north_corridor_south_east, at: 5.5, width: 1.0, aliases: [the office 14 door]}
  - {name: design lab door, wall: north_corridor_north, at: 9.5, width: 1.2, aliases: [the design lab door]}
  - {name: meeting room 3 door, wall: north_corridor_north, at: 14.0, width: 1.2,
     aliases: [the meeting room 3 door]}
  - {name: meeting room 4 door, wall: north_corridor_north, at: 20.0, width: 1.2,
     aliases: [the meeting room 4 door, boardroom door, the boardroom door]}
  - {name: robotics lab door, wall: north_corridor_north, at: 27.5, width: 1.2, aliases: [the robotics lab door]}

landmarks:
  # == the south rooms ================================================================
  # -- meeting room 1 ----------------------------------------------------------------
  - {kind: body, name: meeting table 1, category: table, shape: box, size: [2.0, 1.0, 0.75], colour: brown,
     aliases: [the table in meeting room 1, the meeting room 1 table], pose: {x: 3.0, y: 3.0}}

  # -- kitchen -----------------------------------------------------------------------
  - {kind: body, name: fridge, category: fridge, shape: box, size: [0.7, 0.7, 1.8], colour: white,
     aliases: [the fridge, refrigerator, the refrigerator], pose: {x: 6.45, y: 0.95}}
  - {kind: body, name: kitchen counter, category: counter, shape: box, size: [3.0, 0.7, 0.9], colour: grey,
     aliases: [the kitchen counter, counter, the counter], pose: {x: 8.5, y: 0.9}}
  - {kind: body, name: coffee machine, category: coffee machine, shape: box, size: [0.5, 0.4, 0.6], colour: black,
     aliases: [the coffee machine, coffee maker, the coffee maker], pose: {x: 10.7, y: 2.6}}
  - {kind: body, name: kitchen table, category: table, shape: box, size: [1.6, 1.0, 0.75], colour: beige,
     aliases: [the kitchen table, the table in the kitchen], pose: {x: 8.5, y: 3.5}}

  # -- store cupboard 1 --------------------------------------------------------------
  - {kind: body, name: step ladder, category: ladder, shape: box, size: [0.6, 0.2, 1.5], colour: orange,
     aliases: [the step ladder, stepladder, the stepladder, ladder, the ladder], pose: {x: 14.5, y: 1.0}}

  # -- lobby (the south half) --------------------------------------------------------
  # The building's front door, closed, in the middle of the south wall, and its doormat.
  - {kind: body, name: front door, category: door, shape: box, size: [2.0, 0.06, 2.2], colour: [0.6, 0.8, 0.9],
     aliases: [the front door, main entrance, the main entrance, entrance, the entrance], pose: {x: 20.0, y: 0.08}}
  - {kind: marker, name: doormat, category: doormat, shape: box, size: [1.6, 0.8], colour: brown,
     aliases: [the doormat, mat, the mat], pose: {x: 20.0, y: 0.8}}
  - {kind: body, name: reception desk, category: reception desk, shape: box, size: [2.4, 0.8, 1.1], colour: brown,
     aliases: [the reception desk, front desk, the front desk], pose: {x: 21.0, y: 3.5}}

  # -- store cupboard 2 --------------------------------------------------------------
  - {kind: body, name: spare chairs, category: chairs, shape: box, size: [0.6, 0.6, 1.2], colour: blue,
     aliases: [the spare chairs, stack of chairs, the stack of chairs], pose: {x: 27.0, y: 1.5}}

  # -- print room --------------------------------------------------------------------
  - {kind: body, name: shredder, category: shredder, shape: box, size: [0.4, 0.3, 0.6], colour: black,
     aliases: [the shredder, paper shredder, the paper shredder], pose: {x: 32.2, y: 4.5}}

  # -- meeting room 2 (no first-aid kit) ---------------------------------------------
  - {kind: body, name: meeting table 2, category: table, shape: box, size: [2.4, 1.0, 0.75], colour: brown,
     aliases: [the table in meeting room 2, the meeting room 2 table], pose: {x: 36.5, y: 3.0}}

  # == the offices: a desk along the back wall of each ================================
  # south row (doors onto the west and east corridors): desks along the north wall
  - {kind: body, name: desk 1, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 1], pose: {x: 2.5, y: 11.65}}
  - {kind: body, name: desk 2, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 2], pose: {x: 6.5, y: 11.65}}
  - {kind: body, name: desk 3, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 3], pose: {x: 10.5, y: 11.65}}
  - {kind: body, name: desk 4, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 4], pose: {x: 14.5, y: 11.65}}
  - {kind: body, name: desk 5, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 5], pose: {x: 26.5, y: 11.65}}
  - {kind: body, name: desk 6, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 6], pose: {x: 30.5, y: 11.65}}
  - {kind: body, name: desk 7, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 7], pose: {x: 34.5, y: 11.65}}
  - {kind: body, name: desk 8, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 8], pose: {x: 38.5, y: 11.65}}
  # north row (doors onto the north corridor): desks along the south wall
  - {kind: body, name: desk 9, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 9], pose: {x: 2.5, y: 13.35}}
  - {kind: body, name: desk 10, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 10], pose: {x: 6.5, y: 13.35}}
  - {kind: body, name: desk 11, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 11], pose: {x: 10.5, y: 13.35}}
  - {kind: body, name: desk 12, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 12], pose: {x: 14.5, y: 13.35}}
  - {kind: body, name: desk 13, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 13], pose: {x: 26.5, y: 13.35}}
  - {kind: body, name: desk 14, category: desk, shape: box, size: [1.4, 0.7, 0.75], colour: brown,
     aliases: [the desk in office 14], pose: {x: 30.5, y: 13.35}}

  # -- the lobby (the north half): somewhere to wait ---------------------------------
  - {kind: body, name: sofa, category: sofa, shape: box, size: [0.9, 2.0, 0.8], colour: purple,
     aliases: [the sofa, couch, the couch], pose: {x: 17.0, y: 12.5}}

  # -- server room (locked) ----------------------------------------------------------
  - {kind: body, name: server rack, category: server rack, shape: box, size: [1.6, 0.6, 2.0], colour: black,
     aliases: [the server rack, servers, the servers], pose: {x: 33.75, y: 14.0}}
  # The locked rooms' closed doors, standing against north_corridor_south_east on the corridor side.
  - {kind: body, name: server room door, category: door, shape: box, size: [1.0, 0.06, 2.0], colour: grey,
     aliases: [the server room door], pose: {x: 33.75, y: 16.58}}
  - {kind: body, name: store cupboard 3 door, category: door, shape: box, size: [1.0, 0.06, 2.0], colour: brown,
     aliases: [the store cupboard 3 door], pose: {x: 37.75, y: 16.58}}

  # == the north rooms ================================================================
  # -- design lab --------------------------------------------------------------------
  - {kind: body, name: design table, category: table, shape: box, size: [3.0, 1.2, 0.75], colour: white,
     aliases: [the design table, the big table in the design lab], pose: {x: 4.0, y: 23.5}}

  # -- meeting room 3 ----------------------------------------------------------------
  - {kind: body, name: meeting table 3, category: table, shape: box, size: [2.0, 1.0, 0.75], colour: brown,
     aliases: [the table in meeting room 3, the meeting room 3 table], pose: {x: 14.0, y: 22.3}}

  # -- meeting room 4, the boardroom (no first-aid kit) ------------------------------
  - {kind: body, name: boardroom table, category: table, shape: box, size: [4.0, 1.4, 0.75], colour: brown,
     aliases: [the boardroom table, the table in the boardroom, the meeting room 4 table], pose: {x: 21.5, y: 22.3}}

  # -- robotics lab ------------------------------------------------------------------
  - {kind: body, name: toolbox, category: toolbox, shape: box, size: [0.5, 0.3, 0.3], colour: red,
     aliases: [the toolbox, tool box, the tool box], pose: {x: 29.5, y: 24.2}}
  - {kind: body, name: workbench, category: workbench, shape: box, size: [2.4, 0.8, 0.9], colour: grey,
     aliases: [the workbench, work bench, the work bench], pose: {x: 33.0, y: 24.0}}
  - {kind: body, name: robot arm, category: robot arm, shape: cylinder, size: [0.6, 0.6, 1.2], colour: orange,
     aliases: [the robot arm, robotic arm, the robotic arm], pose: {x: 36.5, y: 21.5}}
  - {kind: marker, name: charging dock, category: charging dock, shape: box, size: [0.5, 0.5], colour: yellow,
     aliases: [the charging dock, dock, the dock, charger, the charger], pose: {x: 38.8, y: 20.0}}

  # == things of a kind, in number order (each one's room is in its aliases) ==========
  # -- first-aid kits: the kitchen, meeting room 1, meeting room 3, the lobby, the design lab
  - {kind: body, name: first-aid kit 1, category: first-aid kit, shape: box, size: [0.4, 0.25, 0.3], colour: green,
     aliases: [the first-aid kit in the kitchen, the kitchen first-aid kit], pose: {x: 6.3, y: 3.5}}
  - {kind: body, name: first-aid kit 2, category: first-aid kit, shape: box, size: [0.4, 0.25, 0.3], colour: green,
     aliases: [the first-aid kit in meeting room 1, the meeting room 1 first-aid kit], pose: {x: 0.75, y: 2.0}}
  - {kind: body, name: first-aid kit 3, category: first-aid kit, shape: box, size: [0.4, 0.25, 0.3], colour: green,
     aliases: [the first-aid kit in meeting room 3, the meeting room 3 first-aid kit], pose: {x: 11.75, y: 20.0}}
  - {kind: body, name: first-aid kit 4, category: first-aid kit, shape: box, size: [0.4, 0.25, 0.3], colour: green,
     aliases: [the first-aid kit in the lobby, the lobby first-aid kit, the first-aid kit at reception],
     pose: {x: 23.25, y: 2.0}}
  - {kind: body, name: first-aid kit 5, category: first-aid kit, shape: box, size: [0.4, 0.25, 0.3], colour: green,
     aliases: [the first-aid kit in the design lab, the design lab first-aid kit], pose: {x: 10.2, y: 24.3}}

  # -- printers: the print room, the design lab
  - {kind: body, name: printer 1, category: printer, shape: box, size: [0.8, 0.6, 1.0], colour: grey,
     aliases: [the printer in the print room, the print room printer], pose: {x: 31.5, y: 1.0}}
  - {kind: body, name: printer 2, category: printer, shape: box, size: [0.8, 0.6, 1.0], colour: grey,
     aliases: [the printer in the design lab, the design lab printer], pose: {x: 1.0, y: 20.2}}

  # -- fire extinguishers: one in each corridor, against a wall (2.18 m clear beside each)
  - {kind: body, name: fire extinguisher 1, category: fire extinguisher, shape: cylinder, size: [0.2, 0.2, 0.6],
     colour: red, aliases: [the fire extinguisher in the west corridor, the west corridor fire extinguisher],
     pose: {x: 7.0, y: 6.17}}
  - {kind: body, name: fire extinguisher 2, category: fire extinguisher, shape: cylinder, size: [0.2, 0.2, 0.6],
     colour: red, aliases: [the fire extinguisher in the east corridor, the east corridor fire extinguisher],
     pose: {x: 31.5, y: 6.17}}
  - {kind: body, name: fire extinguisher 3, category: fire extinguisher, shape: cylinder, size: [0.2, 0.2, 0.6],
     colour: red, aliases: [the fire extinguisher in the north corridor, the north corridor fire extinguisher],
     pose: {x: 3.0, y: 18.83}}

  # -- plants: the lobby, meeting room 2, office 6, the boardroom
  - {kind: body, name: plant 1, category: plant, shape: cylinder, size: [0.5, 0.5, 1.2], colour: [0.15, 0.45, 0.15],
     aliases: [the plant in the lobby, the lobby plant], pose: {x: 16.9, y: 1.0}}
  - {kind: body, name: plant 2, category: plant, shape: cylinder, size: [0.5, 0.5, 1.2], colour: [0.15, 0.45, 0.15],
     aliases: [the plant in meeting room 2, the meeting room 2 plant], pose: {x: 39.2, y: 2.2}}
  - {kind: body, name: plant 3, category: plant, shape: cylinder, size: [0.5, 0.5, 1.2], colour: [0.15, 0.45, 0.15],
     aliases: [the plant in office 6, the office 6 plant], pose: {x: 31.2, y: 9.3}}
  - {kind: body, name: plant 4, category: plant, shape: cylinder, size: [0.5, 0.5, 1.2], colour: [0.15, 0.45, 0.15],
     aliases: [the plant in the boardroom, the boardroom plant], pose: {x: 18.0, y: 20.0}}

  # -- whiteboards, on stands: one in each meeting room
  - {kind: body, name: whiteboard 1, category: whiteboard, shape: box, size: [1.5, 0.1, 1.8], colour: white,
     aliases: [the whiteboard in meeting room 1, the meeting room 1 whiteboard], pose: {x: 2.75, y: 0.65}}
  - {kind: body, name: whiteboard 2, category: whiteboard, shape: box, size: [1.5, 0.1, 1.8], colour: white,
     aliases: [the whiteboard in meeting room 2, the meeting room 2 whiteboard], pose: {x: 36.5, y: 0.65}}
  - {kind: body, name: whiteboard 3, category: whiteboard, shape: box, size: [0.1, 1.5, 1.8], colour: white,
     aliases: [the whiteboard in meeting room 3, the meeting room 3 whiteboard], pose: {x: 16.4, y: 22.3}}
  # On the east wall, where the robot standing in the room sees it past the table (its camera is 0.45 m up).
  - {kind: body, name: whiteboard 4, category: whiteboard, shape: box, size: [0.1, 1.6, 1.8], colour: white,
     aliases: [the whiteboard in meeting room 4, the boardroom whiteboard], pose: {x: 25.45, y: 20.7}}

  # == places =========================================================================
  # south rooms
  - {kind: place, name: meeting room 1, category: meeting room, colour: blue, min: [0, 0], max: [5.5, 6]}
  - {kind: place, name: kitchen, category: kitchen, aliases: [the kitchen, the staff kitchen], colour: orange,
     min: [5.5, 0], max: [11.5, 6]}
  - {kind: place, name: store cupboard 1, category: store cupboard, colour: brown, min: [11.5, 0], max: [16, 6]}
  - {kind: place, name: lobby, category: lobby,
     aliases: [the lobby, reception, the reception, entrance hall, the entrance hall], colour: beige,
     min: [16, 0], max: [24, 16.5]}
  - {kind: place, name: store cupboard 2, category: store cupboard, colour: brown, min: [24, 0], max: [28.5, 6]}
  - {kind: place, name: print room, category: print room, aliases: [the print room, the printer room],
     colour: yellow, min: [28.5, 0], max: [33, 6]}
  - {kind: place, name: meeting room 2, category: meeting room, colour: blue, min: [33, 0], max: [40, 6]}
  # corridors
  - {kind: place, name: west corridor, category: corridor, aliases: [the west corridor], colour: grey,
     min: [0, 6], max: [16, 8.5]}
  - {kind: place, name: east corridor, category: corridor, aliases: [the east corridor], colour: grey,
     min: [24, 6], max: [40, 8.5]}
  - {kind: place, name: north corridor, category: corridor, aliases: [the north corridor], colour: grey,
     min: [0, 16.5], max: [40, 19]}
  # offices, south row then north row
  - {kind: place, name: office 1, category: office, colour: green, min: [0, 8.5], max: [4, 12.5]}
  - {kind: place, name: office 2, category: office, colour: green, min: [4, 8.5], max: [8, 12.5]}
  - {kind: place, name: office 3, category: office, colour: green, min: [8, 8.5], max: [12, 12.5]}
  - {kind: place, name: office 4, category: office, colour: green, min: [12, 8.5], max: [16, 12.5]}
  - {kind: place, name: office 5, category: office, colour: green, min: [24, 8.5], max: [28, 12.5]}
  - {kind: place, name: office 6, category: office, colour: green, min: [28, 8.5], max: [32, 12.5]}
  - {kind: place, name: office 7, category: office, colour: green, min: [32, 8.5], max: [36, 12.5]}
  - {kind: place, name: office 8, category: office, colour: green, min: [36, 8.5], max: [40, 12.5]}
  - {kind: place, name: office 9, category: office, colour: green, min: [0, 12.5], max: [4, 16.5]}
  - {kind: place, name: office 10, category: office, colour: green, min: [4, 12.5], max: [8, 16.5]}
  - {kind: place, name: office 11, category: office, colour: green, min: [8, 12.5], max: [12, 16.5]}
  - {kind: place, name: office 12, category: office, colour: green, min: [12, 12.5], max: [16, 16.5]}
  - {kind: place, name: office 13, category: office, colour: green, min: [24, 12.5], max: [28, 16.5]}
  - {kind: place, name: office 14, category: office, colour: green, min: [28, 12.5], max: [32, 16.5]}
  - {kind: place, name: server room, category: server room, aliases: [the server room], colour: black,
     unreachable: "the server room is locked, and I can't open doors", min: [32, 12.5], max: [35.5, 16.5]}
  - {kind: place, name: store cupboard 3, category: store cupboard, colour: brown,
     unreachable: "store cupboard 3 is locked, and I can't open doors", min: [35.5, 12.5], max: [40, 16.5]}
  # north rooms
  - {kind: place, name: design lab, category: lab, aliases: [the design lab, design studio, the design studio],
     colour: purple, min: [0, 19], max: [11, 25]}
  - {kind: place, name: meeting room 3, category: meeting room, colour: blue, min: [11, 19], max: [17, 25]}
  - {kind: place, name: meeting room 4, category: meeting room, aliases: [the boardroom, boardroom],
     colour: blue, min: [17, 19], max: [26, 25]}
  - {kind: place, name: robotics lab, category: lab, aliases: [the robotics lab, robot lab, the robot lab],
     colour: cyan, min: [26, 19], max: [40, 25]}

# Who works where.  Offices 13 and 14 are empty; Tom, Grace, Omar and Leo are away today.  Where
# a question has no answer here (Ben on parcels and fire drills, Maya on snacks) the teacher is asked.
# `tea or coffee` comes before `coffee` in each list, so "tea or coffee?" is not read as "coffee?".
people:
  - name: Priya
    aliases: [Priya Shah]
    room: office 1
    present: true
    spot: {x: 2.6, y: 10.45}
    answers:
      - {about: [tea or coffee, tea], says: tea}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "no"}
      - {about: [snack], says: fruit}
      - {about: [parcel, package, delivery], says: "yes"}
      - {about: [fire drill], says: "yes"}
  - name: Tom
    aliases: [Tom Becker]
    room: office 2
    present: false
    answers: []
  - name: Aisha
    aliases: [Aisha Okafor]
    room: office 3
    present: true
    spot: {x: 10.6, y: 10.45}
    answers:
      - {about: [tea or coffee, tea], says: tea}
      - {about: [3 o'clock, three o'clock, meeting], says: "no"}
      - {about: [coffee], says: "no"}
      - {about: [lunch], says: "yes"}
      - {about: [snack], says: chocolate}
      - {about: [parcel, package, delivery], says: "no"}
      - {about: [fire drill], says: "yes"}
  - name: Marco
    aliases: [Marco Rossi]
    room: office 4
    present: true
    spot: {x: 14.6, y: 10.45}
    answers:
      - {about: [tea or coffee, tea], says: coffee}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "yes"}
      - {about: [snack], says: crisps}
      - {about: [parcel, package, delivery], says: "no"}
      - {about: [fire drill], says: "no"}
  - name: Wei
    aliases: [Wei Zhang]
    room: office 5
    present: true
    spot: {x: 26.6, y: 10.45}
    answers:
      - {about: [tea or coffee, tea], says: tea}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "no"}
      - {about: [lunch], says: "no"}
      - {about: [snack], says: fruit}
      - {about: [parcel, package, delivery], says: "yes"}
      - {about: [fire drill], says: "yes"}
  - name: Sofia
    aliases: [Sofia Almeida]
    room: office 6
    present: true
    spot: {x: 30.6, y: 10.45}
    answers:
      - {about: [tea or coffee, tea], says: coffee}
      - {about: [3 o'clock, three o'clock, meeting], says: "no"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "yes"}
      - {about: [snack], says: chocolate}
      - {about: [parcel, package, delivery], says: "no"}
      - {about: [fire drill], says: "no"}
  - name: Daniel
    aliases: [Daniel Kim]
    room: office 7
    present: true
    spot: {x: 34.6, y: 10.45}
    answers:
      - {about: [tea or coffee, tea], says: coffee}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "no"}
      - {about: [snack], says: crisps}
      - {about: [parcel, package, delivery], says: "yes"}
      - {about: [fire drill], says: "yes"}
  - name: Grace
    aliases: [Grace Murphy]
    room: office 8
    present: false
    answers: []
  - name: Omar
    aliases: [Omar Haddad]
    room: office 9
    present: false
    answers: []
  - name: Lena
    aliases: [Lena Novak]
    room: office 10
    present: true
    spot: {x: 6.6, y: 14.55}
    answers:
      - {about: [tea or coffee, tea], says: coffee}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "yes"}
      - {about: [snack], says: chocolate}
      - {about: [parcel, package, delivery], says: "yes"}
      - {about: [fire drill], says: "no"}
  - name: Ben
    aliases: [Ben Carter]
    room: office 11
    present: true
    spot: {x: 10.6, y: 14.55}
    answers:
      - {about: [tea or coffee, tea], says: coffee}
      - {about: [3 o'clock, three o'clock, meeting], says: "no"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "no"}
      - {about: [snack], says: crisps}
  - name: Hannah
    aliases: [Hannah Lindqvist]
    room: office 12
    present: true
    spot: {x: 14.6, y: 14.55}
    answers:
      - {about: [tea or coffee, tea], says: tea}
      - {about: [3 o'clock, three o'clock, meeting], says: "no"}
      - {about: [coffee], says: "no"}
      - {about: [lunch], says: "yes"}
      - {about: [snack], says: fruit}
      - {about: [parcel, package, delivery], says: "no"}
      - {about: [fire drill], says: "yes"}
  - name: Jun
    aliases: [Jun Tanaka]
    room: design lab
    present: true
    spot: {x: 3.0, y: 21.5}
    answers:
      - {about: [tea or coffee, tea], says: tea}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "no"}
      - {about: [lunch], says: "yes"}
      - {about: [snack], says: fruit}
      - {about: [parcel, package, delivery], says: "no"}
      - {about: [fire drill], says: "yes"}
  - name: Maya
    aliases: [Maya Patel]
    room: design lab
    present: true
    spot: {x: 6.5, y: 21.8}
    answers:
      - {about: [tea or coffee, tea], says: coffee}
      - {about: [3 o'clock, three o'clock, meeting], says: "yes"}
      - {about: [coffee], says: "yes"}
      - {about: [lunch], says: "no"}
      - {about: [parcel, package, delivery], says: "yes"}
      - {about: [fire drill], says: "no"}
  - name: Leo
    aliases: [Leo Fischer]
    room: design lab
    present: false
    answers: []

# The teacher stands in the lobby beside the reception desk, facing north into the building;
# "come back" ends here, and the robot starts here.
home: {x: 19.2, y: 4.9, heading: 1.5708}
start: {x: 19.2, y: 4.9, heading: 1.5708}
