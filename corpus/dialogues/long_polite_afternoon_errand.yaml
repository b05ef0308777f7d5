name: long polite afternoon errand
tags: [act_long, act_readback]
world: office
turns:
  - "could you please go to the kitchen"
  - "and then would you take a picture for me"
  - "next, please go to the coffee machine"
  - "please wait there for 20 seconds"
  - "then say the coffee is ready"
  - "now please head over to the office"
  - "could you face east"
  - "please say good afternoon everyone"
  - "then move back 1 meter"
  - "and turn right 45 degrees"
  - "sorry, I meant 90 degrees"
  - "then please go to the hallway"
  - "please take a picture"
  - "then please go to the lab"
  - "say hello lab team"
  - "please replace step 9 with wait 2 seconds"
  - "then go to the storeroom"
  - "and drive until you hit the wall"
  - "please take a photo"
  - "could you read back what we have so far?"
  - "lovely, then go to the red cone"
  - "and turn left"
  - "then go to the blue cone"
  - "please move step 20 before step 18"
  - "thank you"
  - "then please go to the charging dock"
  - "and wait 5 seconds"
  - "that's everything, thank you so much"
replies:
  - {turn: 4, match: 'Added step 4: wait 20 s\.'}
  - {turn: 11, match: 'Changed step 10: turn 45° right → turn 90° right\.'}
  - {turn: 16, match: 'Replaced step 9: move back 1 m → wait 2 s\.'}
  - {turn: 20, match: '(?<!\d)9\. Wait 2 s\.'}
  - {turn: 20, match: '(?<!\d)10\. Turn 90° right\.'}
  - {turn: 20, match: '(?<!\d)16\. Move forward until something is within 0\.5 m\.'}
  - {turn: 24, match: 'Moved step 20 \(go to the blue cone\) before step 18\.'}
  - {turn: 25, match: '^(?![\s\S]*Added)'}
  - {turn: 26, match: 'Added step 21: go to the charging dock\.'}
  - {turn: 28, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("coffee machine") then 4)
  ::V(4, do Wait(20) then 5)
  ::V(5, do Say("the coffee is ready") then 6)
  ::V(6, do Navigate("office") then 7)
  ::V(7, do Face(0) then 8)
  ::V(8, do Say("good afternoon everyone") then 9)
  ::V(9, do Wait(2) then 10)
  ::V(10, do Move(0, 0, -1.5708, 0.5, 0.5) then 11)
  ::V(11, do Navigate("hallway") then 12)
  ::V(12, do Photo() then 13)
  ::V(13, do Navigate("lab") then 14)
  ::V(14, do Say("hello lab team") then 15)
  ::V(15, do Navigate("storeroom") then 16)
  ::V(16, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 17)
  ::V(17, do Photo() then 18)
  ::V(18, do Navigate("blue cone") then 19)
  ::V(19, do Navigate("red cone") then 20)
  ::V(20, do Move(0, 0, 1.5708, 0.5, 0.5) then 21)
  ::V(21, do Navigate("charging dock") then 22)
  ::V(22, do Wait(5) then 23)
  ::V(23, end)
  ::nil)
tasks: []
