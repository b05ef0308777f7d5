# Errand dialogues, held-out part: scored, never tuned on.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- name: aisha lunch or bring something
  turns:
  - go to Aisha's office
  - ask her if she wants to come to lunch
  - if she doesn't, ask her if we should bring her something back
  - then come back
  - that's all
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Do you want to come to lunch?", ["yes", "no"]) -> "lunch/Aisha" then 3)
    ::V(3, if Is("lunch/Aisha", "no") then 4 else 5)
    ::V(4, do Ask("Aisha", "Should we bring you something back?", ["yes", "no"]) -> "bring/Aisha" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, people, yes_no, if_not, come_back]
- name: which lab, both
  turns:
  - check the lab for a printer
  - both of them
  - and tell me which ones have one
  - done
  asks:
  - turn: 1
    about: which lab (there are two)
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("printer") -> "printer/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("printer") -> "printer/robotics lab" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("A printer in {which printer = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [dialogue, ambiguous, answer, every, lookfor, come_back, report]
- name: parcel for wei, told not carried
  turns:
  - take this parcel to Wei
  - ok then just go and tell him there's a parcel for him at reception
  - and ask him if he wants it brought up later
  - that's all
  refuses:
  - turn: 1
    what: taking the parcel to Wei (no arm)
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Say("There's a parcel for you at reception") then 3)
    ::V(3, do Ask("Wei", "Do you want it brought up later?", ["yes", "no"]) -> "later/Wei" then 4)
    ::V(4, end)
    ::nil)
  tags: [dialogue, refused, carrying, message, people, yes_no]
- name: spare chairs in every store cupboard
  turns:
  - every store cupboard, look for the spare chairs
  - and then come back and tell me where they are
  - that's it
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("chairs") -> "chairs/store cupboard 1" then 3)
    ::V(3, do Navigate("store cupboard 2") then 4)
    ::V(4, do LookFor("chairs") -> "chairs/store cupboard 2" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("The spare chairs are in {which chairs = yes}") then 7)
    ::V(7, do Say("I left out store cupboard 3: it is locked, and I can't open doors") then 8)
    ::V(8, end)
    ::nil)
  tags: [dialogue, every, lookfor, locked, come_back, report]
- name: maya and not jun but leo
  turns:
  - ask Maya whether she'd like tea or coffee
  - and Jun
  - actually no, not Jun, Leo
  - then tell me what they said
  - that's everything
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Maya" then 3)
    ::V(3, do Ask("Leo", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Leo" then 4)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("{each drink}") then 6)
    ::V(6, end)
    ::nil)
  tags: [dialogue, self_correction, design_lab, choices, away, come_back, report]
- name: boardroom occupied, how long
  turns:
  - is anyone in the boardroom?
  - if there is, ask them whether they'll be ten minutes or longer
  - and come back and tell me either way
  - done
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("person") -> "person/meeting room 4" then 3)
    ::V(3, if Is("person/meeting room 4", "yes") then 4 else 8)
    ::V(4, do Ask("", "Will you be ten minutes or longer?", ["ten minutes", "longer"]) -> "how long/meeting room 4" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Someone is in the boardroom: {how long/meeting room 4}") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Nobody is in the boardroom") then 7)
    ::nil)
  tags: [dialogue, anyone_in, lookfor, whoever, choices, if_so, come_back, report]
