# Fresh teaching speech written for issue 10's coverage work (a helper that never saw the code); mixed categories.
cases:
  - text: "okay so um, first head over to the lab, and then uh if you can see the hard hats take a picture, otherwise say the hard hats are missing. after that come back to the hallway please"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("hard hats") then 3 else 6)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::V(6, do Say("the hard hats are missing") then 4)
      ::nil)
  - text: "right, so what i want you to do is drive forward until you hit the wall, then turn around, and uh, while you can't see the red cone keep turning left, and then take a photo. that's it"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, if Visible("red cone") then 4 else 6)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, 0.2618, 0.5, 0.5) then 3)
      ::nil)
  - text: "hey robot, um, could you go to the kitchen, and if the barista is around, say good morning, and if not just take a picture. either way, head back to the office afterwards. thanks"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 6)
      ::V(3, do Say("good morning") then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::V(6, do Photo() then 4)
      ::nil)
  - text: "Right then, I'd like you to make your way to the storeroom, and then have a look around for the spade, then take a photo and send it to me, and after that come back to the hallway. Cheers."
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::nil)
  - text: "uh go forward two meters, no sorry three meters, then turn right, and keep going forward until you're like a foot away from the crate, then say here it is"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.3048, "crate") then 4)
      ::V(4, do Say("here it is") then 5)
      ::V(5, end)
      ::nil)
  - text: "go through the lab door, and if the coffee machine is on say it's on, otherwise say it's off. after that return to the hallway"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab door") then 2),
      V(2, if Asked("is the coffee machine on?") then 3 else 6)
      ::V(3, do Say("it's on") then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::V(6, do Say("it's off") then 4)
      ::nil)
  - text: "so basically you're gonna do a 360, and then uh, if you spot the blue cone, head to the blue cone, otherwise go to the office. Then take a picture."
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 6)
      ::V(3, do Navigate("blue cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, do Navigate("office") then 4)
      ::nil)
  - text: "okay um, turn left, drive forward until you reach the door, and if the door is open go through the door, otherwise say the door is shut"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "door") then 3)
      ::V(3, if Asked("is the door open?") then 4 else 6)
      ::V(4, do Navigate("door") then 5)
      ::V(5, end)
      ::V(6, do Say("the door is shut") then 5)
      ::nil)
  - text: "alright so, go forward one metre, then turn left, and, um, do that four times, and then if you see the charging dock say found it"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
      ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
      ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 7)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
      ::V(8, do Move(0, 0, 1.5708, 0.5, 0.5) then 9)
      ::V(9, if Visible("charging dock") then 10 else 11)
      ::V(10, do Say("found it") then 11)
      ::V(11, end)
      ::nil)
  - text: "drive forward until something's in the way, then if you can see the box say crate found, otherwise turn around and start over"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, if Visible("crate") then 3 else 5)
      ::V(3, do Say("crate found") then 4)
      ::V(4, end)
      ::V(5, do Move(0, 0, 3.1416, 0.5, 0.5) then 6)
      ::V(6, goto 1)
      ::nil)
  - text: "um so could you uh back up three feet, then hang a left, then drive till you can't go any further, and if you see the hard hats snap a photo"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 4)
      ::V(4, if Visible("hard hats") then 5 else 6)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: "go to landmark two, then while you can't see landmark three keep turning right, then drive to landmark three and take two pictures"
    category: teaching
    status: complete
    program: |
      P(V(1, do Navigate("landmark[2]") then 2),
      V(2, if Visible("landmark[3]") then 3 else 7)
      ::V(3, do Navigate("landmark[3]") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::V(7, do Move(0, 0, -0.2618, 0.5, 0.5) then 2)
      ::nil)
  - text: "Could you please, er, turn to face north, drive forward five metres, and then if the lab door is open, go through the lab door, otherwise say we can't get in. Then come back to the hallway. Thank you ever so much."
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Move(5, 0, 0, 0.5, 0.5) then 3)
      ::V(3, if Asked("is the lab door open?") then 4 else 7)
      ::V(4, do Navigate("lab door") then 5)
      ::V(5, do Navigate("hallway") then 6)
      ::V(6, end)
      ::V(7, do Say("we can't get in") then 5)
      ::nil)
  - text: "ok listen. go to the storeroom, look around for the box, then keep driving forward until you're within half a metre of the box, and then say got it"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "crate") then 4)
      ::V(4, do Say("got it") then 5)
      ::V(5, end)
      ::nil)
  - text: "hmm let's see, go east four feet, then go north four feet, and if you can see the shovel take a photo, and then either way turn around"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(1.2192, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Face(1.5708) then 4)
      ::V(4, do Move(1.2192, 0, 0, 0.5, 0.5) then 5)
      ::V(5, if Visible("shovel") then 6 else 7)
      ::V(6, do Photo() then 7)
      ::V(7, do Move(0, 0, 3.1416, 0.5, 0.5) then 8)
      ::V(8, end)
      ::nil)
  - text: "alright, er, you're gonna start by turning left ninety degrees, then while the red cone is in view drive forward, and after that take a picture facing south"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, if Visible("red cone") then 3 else 4)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, do Face(-1.5708) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: "head down to the hallway, and unless there's a bottle of water ahead, turn around and go back to the lab. then say ready"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, if Visible("water bottle") then 3 else 5)
      ::V(3, do Say("ready") then 4)
      ::V(4, end)
      ::V(5, do Move(0, 0, 3.1416, 0.5, 0.5) then 6)
      ::V(6, do Navigate("lab") then 3)
      ::nil)
  - text: "start by going to the office door, then keep reversing until i say stop, then uh turn right and if the coffee is ready say coffee time"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office door") then 2),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) until Told("stop") then 3)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::V(4, if Asked("is the coffee ready?") then 5 else 6)
      ::V(5, do Say("coffee time") then 6)
      ::V(6, end)
      ::nil)
  - text: "ok so frist go to the kitchen, then tunr left and if you see the coffee machine take a pictrue, after that head to the lab"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, if Visible("coffee machine") then 4 else 5)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("lab") then 6)
      ::V(6, end)
      ::nil)
  - text: "first, rotate thirty degrees to the right, then if the blue cone is there just stop, otherwise spin around once and take a picture. after that come back to the lab."
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.5236, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 4)
      ::V(3, end)
      ::V(4, do Move(0, 0, 6.2832, 0.5, 0.5) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Navigate("lab") then 7)
      ::V(7, end)
      ::nil)
  - text: "so what you do is you drive forward slowly until you see the door, and then uh, if the door isn't locked go through the door, otherwise say locked"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.2, 0.2) until Visible("door") then 2),
      V(2, if Asked("is the door locked?") then 3 else 5)
      ::V(3, do Say("locked") then 4)
      ::V(4, end)
      ::V(5, do Navigate("door") then 4)
      ::nil)
  - text: "er right, go to the lab, then go to the kitchen, and if the barista isn't there go back to step one, otherwise say coffee please"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Navigate("kitchen") then 3)
      ::V(3, if Visible("barista") then 4 else 6)
      ::V(4, do Say("coffee please") then 5)
      ::V(5, end)
      ::V(6, goto 1)
      ::nil)
  - text: "go to the office and knock on the office door"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t knock'
  - text: "could you push the box over to the lab"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t push'
  - text: "please make me a cup of tea"
    category: coverage
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t make'
  - text: "drive to the kitchen, wash the mugs, and come back"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t wash'
  - text: "wave to the barista"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t wave'
  - text: "lift the shovel and put it in the storeroom"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t lift'
  - text: "find the fire extinguisher"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know an? fire extinguisher here'
  - text: "head to the lab and take a picture of the whiteboard"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know an? whiteboard here'
  - text: "go to the storeroom through the back entrance"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know what .through the back entrance. means'
  - text: "take a picture of the crate from the left side"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know what .from the left side. means'
  - text: "head to the kitchen in a zigzag"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know what .in a zigzag. means'
  - text: "wow, the lab is super tidy today"
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: "nah, not now, maybe later"
    category: coverage
    status: not_understood
    program: null
  - text: "the blue cone next to the charging dock"
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: "how far is the storeroom from here?"
    category: coverage
    world: office
    status: not_understood
    program: null
  - text: "trun rigth and drvie foward 3 feet"
    category: coverage
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "go to the kitchn and tkae a picture"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I don't know a kitchn here\. Did you mean the kitchen\?
  - text: "back it up a yard"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: "hook a right then hang a left"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "move twenty degrees left"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.3491, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: "drive straight ahead as far as you can"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: "keep going until you're blocked, then reverse two feet"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, do Move(-0.6096, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "drive forward and when you get to the red cone take a picture"
    category: idiom
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "spin around once, quickly"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.7, 3) then 2),
      V(2, end)
      ::nil)
  - text: "snap three photos"
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: "say cheese twice"
    category: count
    status: complete
    program: |
      P(V(1, do Say("cheese") then 2),
      V(2, do Say("cheese") then 3)
      ::V(3, end)
      ::nil)
  - text: "head to the lab, the kitchen and the office and take a photo in each one"
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("kitchen") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("office") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: "turn left, go forward two feet, and do that three times"
    category: count
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::V(4, do Move(0.6096, 0, 0, 0.5, 0.5) then 5)
      ::V(5, do Move(0, 0, 1.5708, 0.5, 0.5) then 6)
      ::V(6, do Move(0.6096, 0, 0, 0.5, 0.5) then 7)
      ::V(7, end)
      ::nil)
  - text: "take a picture, then turn right, then do that two more times"
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Move(0, 0, -1.5708, 0.5, 0.5) then 7)
      ::V(7, end)
      ::nil)
  - text: "go to the storeroom and the hallway and say ready at every one"
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Say("ready") then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, do Say("ready") then 5)
      ::V(5, end)
      ::nil)
  - text: "drive forward one metre and then do that once more"
    category: count
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "as long as the coffee machine is nowhere to be seen, keep turning right"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("coffee machine") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: "while the crate is in view keep driving forward"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: "as long as you can see the red cone, keep rotating left"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: "keep driving as long as nothing's in your way"
    category: loop_body
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: "as long as the barista's in view, keep backing up"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: "while you don't see landmark four, keep turning"
    category: loop_body
    status: complete
    program: |
      P(V(1, if Visible("landmark[4]") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: "so long as you can't spot the blue cone keep on turning to the left"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: "say hi if you can see the barista"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Say("hi") then 3)
      ::V(3, end)
      ::nil)
  - text: "if you can see the spade, snap a photo, otherwise turn around"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::nil)
  - text: "if the kitchen door is closed, say the kitchen is shut"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the kitchen door closed?") then 2 else 3),
      V(2, do Say("the kitchen is shut") then 3)
      ::V(3, end)
      ::nil)
  - text: "if there's a crate ahead, back up a metre"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "if the printer is out of paper, say we need paper"
    category: sensing
    status: complete
    program: |
      P(V(1, if Asked("is the printer out of paper?") then 2 else 3),
      V(2, do Say("we need paper") then 3)
      ::V(3, end)
      ::nil)
  - text: "if you spot the blue cone head to the blue cone, if not go to the lab"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 4),
      V(2, do Navigate("blue cone") then 3)
      ::V(3, end)
      ::V(4, do Navigate("lab") then 3)
      ::nil)
  - text: "if there is a red cone anywhere in sight, say cone ahead"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, do Say("cone ahead") then 3)
      ::V(3, end)
      ::nil)
  - text: "go to the kitchen, no wait, the office, and take a picture"
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "drive forward three feet, sorry, four feet, then turn left"
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "turn right, or actually left, and then head to the storeroom"
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Navigate("storeroom") then 3)
      ::V(3, end)
      ::nil)
  - text: "say good morning, I mean good evening, and then go to the hallway"
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Say("good evening") then 2),
      V(2, do Navigate("hallway") then 3)
      ::V(3, end)
      ::nil)
  - text: "take two pictures, make that three, and then come back to the lab"
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, end)
      ::nil)
  - text: "head to the storeroom, er, scratch that, the kitchen, and find the barista"
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 3)
      ::V(3, end)
      ::nil)
  - text: "rotate thirty degrees left, no, forty five, and then snap a photo"
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.7854, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "take a photo of the coffee machine"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("coffee machine") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "snap a picture of the box for me"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "go to the storeroom and take a picture of the hard hats"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do LookAt("hard hats") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: "send me an image of the spade"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("shovel") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "take a photo of the red cone, then take a photo of the blue cone"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do LookAt("blue cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: "turn around and take an image of the water bottle"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, do LookAt("water bottle") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: "please take one picture of the door and send it to me"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "i need you to find the charging dock"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("charging dock") then 2),
      V(2, end)
      ::nil)
  - text: "look around for the spade"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
  - text: "search for the barista"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, end)
      ::nil)
  - text: "head over to the lab first, then search for a bottle of water"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("water bottle") then 3)
      ::V(3, end)
      ::nil)
  - text: "find the blue cone, then head to the blue cone"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, do Navigate("blue cone") then 3)
      ::V(3, end)
      ::nil)
  - text: "turn right until you spot the crate"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: "please look around for the hard hats, then take a picture"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("hard hats") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
