# Errands (tuned part, a fresh batch): every kind at once - named people, every / each, reports and
# counting, mixtures, what the robot must ask first, and what it refuses.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Check with Hannah whether she's still OK to do the fire warden training on Thursday.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Are you still OK to do the fire warden training on Thursday?", ["yes", "no"]) -> "training/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, teacher_answers, british]
  note: '''fire warden training'' is not Hannah''s fire-drill topic: the teacher is asked during the run.'
- text: find out from Wei if he's still waiting on that delivery from the stationery people
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you still waiting on the delivery from the stationery people?", ["yes", "no"]) -> "delivery/Wei" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse]
- text: Could you see if Sofia wants to come along to book club tonight?
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want to come along to book club tonight?", ["yes", "no"]) -> "club/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, polite, teacher_answers]
- text: Aisha - lunch today, yes or no? ta
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Do you want lunch today?", ["yes", "no"]) -> "lunch/Aisha" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse, british]
  note: 'No ''tell me'': she is asked, and nothing is reported.'
- text: Ask Ben, no wait, ask Lena whether she's booked the taxi for the client at 5.
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you booked the taxi for the client at 5?", ["yes", "no"]) -> "taxi/Lena" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, self_correction, teacher_answers]
- text: Could you ask Tom whether he's back in the office on Monday?
  program: |
    P(V(1, do Navigate("Tom's office") then 2),
    V(2, do Ask("Tom", "Are you back in the office on Monday?", ["yes", "no"]) -> "back/Tom" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, away, polite]
  note: 'Tom is away today: the Ask keeps ''not here''.'
- text: can u chek with marco if hes comming to the three oclock
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, typo, terse]
- text: Hey! So we're ordering bagels for everybody tomorrow morning. Could you swing by Priya's office and see if she wants one? Thanks so much!
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you want a bagel tomorrow morning?", ["yes", "no"]) -> "bagel/Priya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, chatty, american, polite, several_sentences, teacher_answers]
- text: 'I need a quick answer from Aisha: can she do the tour for the school visit on Friday morning? Let me know what she says.'
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Can you do the tour for the school visit on Friday morning?", ["yes", "no"]) -> "tour/Aisha" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Aisha: {tour/Aisha}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, context, several_sentences, teacher_answers]
- text: Go and ask Jun whether the new monitors have turned up, then report back.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Have the new monitors turned up?", ["yes", "no"]) -> "monitors/Jun" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Have the new monitors turned up? Jun says {monitors/Jun}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, design_lab, come_back, report, teacher_answers]
- text: Could you go see if Wei wants to grab a coffee after the 3 o'clock? Let me know, thanks!
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Do you want to grab a coffee after the 3 o'clock meeting?", ["yes", "no"]) -> "coffee/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei: {coffee/Wei}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, american, come_back, report, polite, several_sentences]
  note: The question also names the 3 o'clock meeting, so Wei's answer comes from that topic (yes), the first of his topics in it.
- text: erm, would you be able to go and ask Hannah whether she's got the minutes from this morning's meeting? cheers
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Have you got the minutes from this morning's meeting?", ["yes", "no"]) -> "minutes/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, filler, polite, british]
- text: Our visitor's train is running late, so she won't be here till 11. Could you ask Ben if he can meet her at the front door then?
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Can you meet the visitor at the front door at 11?", ["yes", "no"]) -> "visitor/Ben" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, several_sentences, polite, teacher_answers]
  note: '''then'' is 11 o''clock, from the first sentence, which is otherwise context.'
- text: Ask Sofia whether she's coming to Wei's leaving drinks. Actually, make that Daniel, Sofia's already told me.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Are you coming to Wei's leaving drinks?", ["yes", "no"]) -> "drinks/Daniel" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, self_correction, context, several_sentences, teacher_answers]
- text: Ask Maya whether she'd rather have the window desk or the one by the door when the design team moves round.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Would you rather have the window desk or the one by the door when the design team moves round?", ["the window desk", "the one by the door"]) -> "desk/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab, teacher_answers]
- text: Please find out from Sofia whether she wants her parking permit for the front car park or the back one.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Do you want your parking permit for the front car park or the back one?", ["the front car park", "the back one"]) -> "permit/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, polite, teacher_answers]
- text: Before the 3 o'clock starts, find out whether Daniel wants tea or coffee and tell me, so I can put the kettle on.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Would you like tea or coffee before the 3 o'clock meeting?", ["tea", "coffee"]) -> "drink/Daniel" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Daniel would like {drink/Daniel}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, context, british]
- text: Which day suits Hannah for her appraisal, Monday, Wednesday or Friday? Go and ask her, then let me know.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Which day suits you for your appraisal: Monday, Wednesday or Friday?", ["Monday", "Wednesday", "Friday"]) -> "day/Hannah" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Hannah would like her appraisal on {day/Hannah}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, several_sentences, teacher_answers]
- text: Ask Wei if he's done with meeting room 2. If he is, tell him the cleaners are coming at 5; otherwise tell him to let reception know when he's finished.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you done with meeting room 2?", ["yes", "no"]) -> "done/Wei" then 3)
    ::V(3, if Is("done/Wei", "yes") then 4 else 6)
    ::V(4, do Say("The cleaners are coming at 5") then 5)
    ::V(5, end)
    ::V(6, do Say("Please let reception know when you're finished") then 5)
    ::nil)
  tags: [people, yes_no, if_so, otherwise, message, several_sentences]
  note: '''meeting room 2'' has the word ''meeting'' in it, so Wei''s meeting answer (yes) is what he says.'
- text: Pop in to Lena and ask if she's seen a blue umbrella knocking about. If not, could you ask Ben as well?
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/Lena" then 3)
    ::V(3, if Is("umbrella/Lena", "no") then 4 else 6)
    ::V(4, do Navigate("Ben's office") then 5)
    ::V(5, do Ask("Ben", "Have you seen a blue umbrella?", ["yes", "no"]) -> "umbrella/Ben" then 6)
    ::V(6, end)
    ::nil)
  tags: [people, yes_no, if_not, british, polite, several_sentences, teacher_answers]
- text: ask marco if hes going to the fire drill debrief, if so tell him its moved to the kitchen
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you going to the fire drill debrief?", ["yes", "no"]) -> "debrief/Marco" then 3)
    ::V(3, if Is("debrief/Marco", "yes") then 4 else 5)
    ::V(4, do Say("The fire drill debrief has moved to the kitchen") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, message, terse, typo]
- text: Would you mind checking with Priya whether she still needs the boardroom at 2? If she doesn't, tell her I'll give it to the interview panel.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you still need the boardroom at 2?", ["yes", "no"]) -> "boardroom/Priya" then 3)
    ::V(3, if Is("boardroom/Priya", "no") then 4 else 5)
    ::V(4, do Say("Then the boardroom at 2 will go to the interview panel") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, message, polite, several_sentences, teacher_answers]
- text: It's Grace's birthday on Monday. Ask Wei, Sofia and Daniel whether they've signed her card yet.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Have you signed Grace's birthday card yet?", ["yes", "no"]) -> "card/Wei" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Have you signed Grace's birthday card yet?", ["yes", "no"]) -> "card/Sofia" then 5)
    ::V(5, do Navigate("Daniel's office") then 6)
    ::V(6, do Ask("Daniel", "Have you signed Grace's birthday card yet?", ["yes", "no"]) -> "card/Daniel" then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, list, context, several_sentences, teacher_answers]
- text: Can you check with Lena and Hannah whether they're driving to the offsite tomorrow, and come back and tell me who is?
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you driving to the offsite tomorrow?", ["yes", "no"]) -> "driving/Lena" then 3)
    ::V(3, do Navigate("Hannah's office") then 4)
    ::V(4, do Ask("Hannah", "Are you driving to the offsite tomorrow?", ["yes", "no"]) -> "driving/Hannah" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Driving to the offsite: {which driving = yes}") then 7)
    ::V(7, end)
    ::nil)
  tags: [report, people, yes_no, list, come_back, polite, teacher_answers]
- text: Ask Priya, Wei, Hannah and Jun if they've put in their holiday requests for August, and tell me how many said yes.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Have you put in your holiday request for August?", ["yes", "no"]) -> "holiday/Priya" then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Ask("Wei", "Have you put in your holiday request for August?", ["yes", "no"]) -> "holiday/Wei" then 5)
    ::V(5, do Navigate("Hannah's office") then 6)
    ::V(6, do Ask("Hannah", "Have you put in your holiday request for August?", ["yes", "no"]) -> "holiday/Hannah" then 7)
    ::V(7, do Navigate("design lab") then 8)
    ::V(8, do Ask("Jun", "Have you put in your holiday request for August?", ["yes", "no"]) -> "holiday/Jun" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("{count holiday = yes} of {count holiday} said yes") then 11)
    ::V(11, end)
    ::nil)
  tags: [report, count, people, yes_no, list, come_back, teacher_answers]
  note: A list in the order given (Priya, Wei, Hannah, then Jun in the design lab).
- text: Ask Priya, Aisha and Wei what they'd prefer for the team social - bowling, karaoke or an escape room. Tell me how the votes fall when you're back.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "What would you prefer for the team social: bowling, karaoke or an escape room?", ["bowling", "karaoke", "an escape room"]) -> "social/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "What would you prefer for the team social: bowling, karaoke or an escape room?", ["bowling", "karaoke", "an escape room"]) -> "social/Aisha" then 5)
    ::V(5, do Navigate("Wei's office") then 6)
    ::V(6, do Ask("Wei", "What would you prefer for the team social: bowling, karaoke or an escape room?", ["bowling", "karaoke", "an escape room"]) -> "social/Wei" then 7)
    ::V(7, do Navigate("home") then 8)
    ::V(8, do Say("{count social = bowling} for bowling, {count social = karaoke} for karaoke and {count social = an escape room} for an escape room") then 9)
    ::V(9, end)
    ::nil)
  tags: [report, count, people, choices, list, come_back, several_sentences, teacher_answers]
- text: How many of the design lab lot are up for the team photo at 4? Go and ask them.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Are you up for the team photo at 4?", ["yes", "no"]) -> "photo/Jun" then 3)
    ::V(3, do Ask("Maya", "Are you up for the team photo at 4?", ["yes", "no"]) -> "photo/Maya" then 4)
    ::V(4, do Ask("Leo", "Are you up for the team photo at 4?", ["yes", "no"]) -> "photo/Leo" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("{count photo = yes} of {count photo} are up for the team photo") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, everyone_in, design_lab, yes_no, count, come_back, report, british, several_sentences, teacher_answers]
  note: 'A question to the robot about everyone in the design lab: it asks each, comes back and answers. Leo is away, so his answer is ''not here'' and he is counted among the three.'
- text: There might be an IT contractor working from office 13 today - can you ask whoever's in there if they need a visitor badge?
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do Ask("", "Do you need a visitor badge?", ["yes", "no"]) -> "badge/office 13" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, whoever, context]
  note: 'Nobody works in office 13: the Ask keeps ''not here''.'
- text: Summer party RSVPs are due tomorrow. Could you go round everyone in the building and find out if they're coming? Then tell me who can't make it.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Marco" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Aisha" then 5)
    ::V(5, do Navigate("Priya's office") then 6)
    ::V(6, do Ask("Priya", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Priya" then 7)
    ::V(7, do Navigate("Wei's office") then 8)
    ::V(8, do Ask("Wei", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Wei" then 9)
    ::V(9, do Navigate("Sofia's office") then 10)
    ::V(10, do Ask("Sofia", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Sofia" then 11)
    ::V(11, do Navigate("Daniel's office") then 12)
    ::V(12, do Ask("Daniel", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Daniel" then 13)
    ::V(13, do Navigate("Hannah's office") then 14)
    ::V(14, do Ask("Hannah", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Hannah" then 15)
    ::V(15, do Navigate("Ben's office") then 16)
    ::V(16, do Ask("Ben", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Ben" then 17)
    ::V(17, do Navigate("design lab") then 18)
    ::V(18, do Ask("Maya", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Maya" then 19)
    ::V(19, do Ask("Jun", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Jun" then 20)
    ::V(20, do Navigate("Lena's office") then 21)
    ::V(21, do Ask("Lena", "Are you coming to the summer party?", ["yes", "no"]) -> "party/Lena" then 22)
    ::V(22, do Navigate("home") then 23)
    ::V(23, do Say("Can't make the summer party: {which party = no}") then 24)
    ::V(24, end)
    ::nil)
  tags: [every, people, yes_no, come_back, report, context, polite, several_sentences, teacher_answers]
  note: Everybody here today, in the nearest-first order of every person, which leaves out Tom, Grace, Omar and Leo (away); Maya and Jun share the design lab, so one visit there.
- text: Someone's borrowed the spare chairs for a meeting and not put them back. Could you check each meeting room for them and tell me which one they're in?
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookFor("chairs") -> "chairs/meeting room 4" then 3)
    ::V(3, do Navigate("meeting room 3") then 4)
    ::V(4, do LookFor("chairs") -> "chairs/meeting room 3" then 5)
    ::V(5, do Navigate("meeting room 1") then 6)
    ::V(6, do LookFor("chairs") -> "chairs/meeting room 1" then 7)
    ::V(7, do Navigate("meeting room 2") then 8)
    ::V(8, do LookFor("chairs") -> "chairs/meeting room 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, do Say("Spare chairs in: {which chairs = yes}") then 11)
    ::V(11, end)
    ::nil)
  tags: [every, rooms, lookfor, come_back, report, context, polite, several_sentences]
  note: The chairs are in store cupboard 2, so the run reports 'none'; only the meeting rooms were asked for.
- text: Go round all the meeting rooms and get a photo of the table in each one, I want to see which need wiping.
  program: |
    P(V(1, do Navigate("meeting room 4") then 2),
    V(2, do LookAt("boardroom table") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting room 3") then 5)
    ::V(5, do LookAt("meeting table 3") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("meeting room 1") then 8)
    ::V(8, do LookAt("meeting table 1") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("meeting room 2") then 11)
    ::V(11, do LookAt("meeting table 2") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, end)
    ::nil)
  tags: [every, rooms, photo, context]
  note: 'Each meeting room''s own table: the boardroom table in meeting room 4, meeting table N in meeting room N.'
- text: Please check all the offices along the north corridor for anyone in, then come and tell me how many are occupied.
  program: |
    P(V(1, do Navigate("office 13") then 2),
    V(2, do LookFor("person") -> "person/office 13" then 3)
    ::V(3, do Navigate("office 14") then 4)
    ::V(4, do LookFor("person") -> "person/office 14" then 5)
    ::V(5, do Navigate("office 12") then 6)
    ::V(6, do LookFor("person") -> "person/office 12" then 7)
    ::V(7, do Navigate("office 11") then 8)
    ::V(8, do LookFor("person") -> "person/office 11" then 9)
    ::V(9, do Navigate("office 10") then 10)
    ::V(10, do LookFor("person") -> "person/office 10" then 11)
    ::V(11, do Navigate("office 9") then 12)
    ::V(12, do LookFor("person") -> "person/office 9" then 13)
    ::V(13, do Navigate("home") then 14)
    ::V(14, do Say("{count person = yes} of the {count person} offices are occupied") then 15)
    ::V(15, end)
    ::nil)
  tags: [every, rooms, lookfor, person, count, come_back, report, polite]
  note: The offices off the north corridor are 9 to 14, in the nearest-first order of every office (13, 14, 12, 11, 10, 9).
- text: each store cupboard - is the stepladder in there? photo if it is
  program: |
    P(V(1, do Navigate("store cupboard 1") then 2),
    V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
    ::V(3, if Is("ladder/store cupboard 1", "yes") then 4 else 5)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("store cupboard 2") then 6)
    ::V(6, do LookFor("ladder") -> "ladder/store cupboard 2" then 7)
    ::V(7, if Is("ladder/store cupboard 2", "yes") then 8 else 9)
    ::V(8, do Photo() then 9)
    ::V(9, end)
    ::nil)
  tags: [every, rooms, lookfor, if_so, photo, locked, terse]
  note: Store cupboard 3 is locked and left out (said when the task is built); after a LookFor that found it, just Photo().
- text: The tables should all have been cleared after the conference. Take a photo of every table in the building so I can check.
  program: |
    P(V(1, do Navigate("kitchen table") then 2),
    V(2, do LookAt("kitchen table") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, do Navigate("meeting table 1") then 5)
    ::V(5, do LookAt("meeting table 1") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, do Navigate("boardroom table") then 8)
    ::V(8, do LookAt("boardroom table") then 9)
    ::V(9, do Photo() then 10)
    ::V(10, do Navigate("meeting table 3") then 11)
    ::V(11, do LookAt("meeting table 3") then 12)
    ::V(12, do Photo() then 13)
    ::V(13, do Navigate("design table") then 14)
    ::V(14, do LookAt("design table") then 15)
    ::V(15, do Photo() then 16)
    ::V(16, do Navigate("meeting table 2") then 17)
    ::V(17, do LookAt("meeting table 2") then 18)
    ::V(18, do Photo() then 19)
    ::V(19, end)
    ::nil)
  tags: [every, things, photo, context, several_sentences]
  note: 'Every thing of the kind ''table'', nearest first: the kitchen table, meeting tables 1, the boardroom table, meeting table 3, the design table, meeting table 2.'
- text: is anyone in either of the labs?
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do LookFor("person") -> "person/design lab" then 3)
    ::V(3, do Navigate("robotics lab") then 4)
    ::V(4, do LookFor("person") -> "person/robotics lab" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Someone in {which person = yes}; nobody in {which person = no}") then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, lookfor, person, anyone_in, come_back, report, terse]
  note: 'A question to the robot: it looks in both labs, comes back and answers.'
- text: Walk each of the corridoors and take a photo in each one. I want to see if anyone's left boxes lying about.
  program: |
    P(V(1, do Navigate("west corridor") then 2),
    V(2, do Photo() then 3)
    ::V(3, do Navigate("north corridor") then 4)
    ::V(4, do Photo() then 5)
    ::V(5, do Navigate("east corridor") then 6)
    ::V(6, do Photo() then 7)
    ::V(7, end)
    ::nil)
  tags: [every, rooms, photo, context, british, several_sentences, typo]
- text: Go along the south row of offices and ask whoever's there if they want to order lunch in. Then come back and give me the number.
  program: |
    P(V(1, do Navigate("office 4") then 2),
    V(2, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 4" then 3)
    ::V(3, do Navigate("office 3") then 4)
    ::V(4, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 3" then 5)
    ::V(5, do Navigate("office 2") then 6)
    ::V(6, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 2" then 7)
    ::V(7, do Navigate("office 1") then 8)
    ::V(8, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 1" then 9)
    ::V(9, do Navigate("office 5") then 10)
    ::V(10, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 5" then 11)
    ::V(11, do Navigate("office 6") then 12)
    ::V(12, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 6" then 13)
    ::V(13, do Navigate("office 7") then 14)
    ::V(14, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 7" then 15)
    ::V(15, do Navigate("office 8") then 16)
    ::V(16, do Ask("", "Do you want to order lunch in?", ["yes", "no"]) -> "lunch/office 8" then 17)
    ::V(17, do Navigate("home") then 18)
    ::V(18, do Say("{count lunch = yes} want to order lunch in") then 19)
    ::V(19, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, count, come_back, report, several_sentences]
  note: 'South row: offices 1 to 8, nearest first (4, 3, 2, 1, 5, 6, 7, 8); Tom and Grace are away, so their offices answer ''not here''.'
- text: Go to each office off the east corridor, ask whoever's there whether they heard the fire drill announcement, and anyone who says no, tell them it's at 2 pm.
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Did you hear the fire drill announcement?", ["yes", "no"]) -> "drill/office 5" then 3)
    ::V(3, if Is("drill/office 5", "no") then 4 else 5)
    ::V(4, do Say("The fire drill is at 2 pm") then 5)
    ::V(5, do Navigate("office 6") then 6)
    ::V(6, do Ask("", "Did you hear the fire drill announcement?", ["yes", "no"]) -> "drill/office 6" then 7)
    ::V(7, if Is("drill/office 6", "no") then 8 else 9)
    ::V(8, do Say("The fire drill is at 2 pm") then 9)
    ::V(9, do Navigate("office 7") then 10)
    ::V(10, do Ask("", "Did you hear the fire drill announcement?", ["yes", "no"]) -> "drill/office 7" then 11)
    ::V(11, if Is("drill/office 7", "no") then 12 else 13)
    ::V(12, do Say("The fire drill is at 2 pm") then 13)
    ::V(13, do Navigate("office 8") then 14)
    ::V(14, do Ask("", "Did you hear the fire drill announcement?", ["yes", "no"]) -> "drill/office 8" then 15)
    ::V(15, if Is("drill/office 8", "no") then 16 else 17)
    ::V(16, do Say("The fire drill is at 2 pm") then 17)
    ::V(17, end)
    ::nil)
  tags: [every, rooms, whoever, yes_no, for_each, message]
  note: The offices off the east corridor are 5 to 8, in the nearest-first order; one If after each question.
- text: Um, is there a first-aid kit in the boardroom, do you know?
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookFor("first-aid kit") -> "kit/meeting room 4" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("kit/meeting room 4", "yes") then 5 else 7)
    ::V(5, do Say("There is a first-aid kit in the boardroom") then 6)
    ::V(6, end)
    ::V(7, do Say("There is no first-aid kit in the boardroom") then 6)
    ::nil)
  tags: [report, lookfor, come_back, filler]
- text: Someone said the coffee machine got taken away for repair. Is it still in the kitchen?
  program: |
    P(V(1, do Navigate("kitchen") then 2),
    V(2, do LookFor("coffee machine") -> "machine/kitchen" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, if Is("machine/kitchen", "yes") then 5 else 7)
    ::V(5, do Say("The coffee machine is still in the kitchen") then 6)
    ::V(6, end)
    ::V(7, do Say("The coffee machine is not in the kitchen") then 6)
    ::nil)
  tags: [report, lookfor, come_back, context, several_sentences]
- text: office 14, anyone?
  program: |
    P(V(1, do Navigate("office 14") then 2),
    V(2, do LookFor("person") -> "person/office 14" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in office 14: {person/office 14}") then 5)
    ::V(5, end)
    ::nil)
  tags: [report, anyone_in, lookfor, come_back, terse]
- text: First have a look whether anyone's in the print room, then ask Wei if his printing came out OK, and come back and tell me both.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("person") -> "person/print room" then 3)
    ::V(3, do Navigate("Wei's office") then 4)
    ::V(4, do Ask("Wei", "Did your printing come out OK?", ["yes", "no"]) -> "printing/Wei" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Anyone in the print room: {person/print room}. Wei's printing came out OK: {printing/Wei}") then 7)
    ::V(7, end)
    ::nil)
  tags: [mixed, anyone_in, lookfor, people, yes_no, come_back, report, several_sentences, teacher_answers]
- text: The shredder's gone walkabout - it's usually in the print room but it might be in store cupboard 2. Once you've found it, come back and tell me where it is.
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("shredder") -> "shredder/print room" then 3)
    ::V(3, if Is("shredder/print room", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("The shredder is in the print room") then 6)
    ::V(6, end)
    ::V(7, do Navigate("store cupboard 2") then 8)
    ::V(8, do LookFor("shredder") -> "shredder/store cupboard 2" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("shredder/store cupboard 2", "yes") then 11 else 12)
    ::V(11, do Say("The shredder is in store cupboard 2") then 6)
    ::V(12, do Say("I could not find the shredder in the print room or store cupboard 2") then 6)
    ::nil)
  tags: [mixed, when_found, lookfor, list, come_back, report, context, british, several_sentences]
  note: The order given; store cupboard 2 only if the print room has not got it.
- text: Take a photo of the plant in meeting room 2 - sorry, I mean the one in the boardroom.
  program: |
    P(V(1, do Navigate("boardroom") then 2),
    V(2, do LookAt("plant 4") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [mixed, photo, self_correction]
- text: Could you get me a photo of the whiteboard in meeting room 3? I forgot to write down what we agreed.
  program: |
    P(V(1, do Navigate("meeting room 3") then 2),
    V(2, do LookAt("whiteboard 3") then 3)
    ::V(3, do Photo() then 4)
    ::V(4, end)
    ::nil)
  tags: [mixed, photo, context, polite, several_sentences]
- text: Ask him if he can cover my shift on Saturday.
  asks: Who should I ask? I don't know who 'him' is.
  about: which person 'him' is
  tags: [people, ambiguous, pronoun]
- text: Could you check with Rachel whether she's in on Friday?
  asks: I don't know a Rachel in this building. Who is Rachel, or who did you mean?
  about: who Rachel is (nobody of that name works here)
  tags: [people, ambiguous, unknown_person, polite]
- text: Ask Dan if he's got the remote for the projector.
  asks: I don't know a Dan here. Do you mean Daniel in office 7?
  about: who Dan is (perhaps Daniel, whose name is not given as Dan)
  tags: [people, ambiguous, unknown_person]
  note: '''Dan'' is not one of Daniel''s names in the world file: a careful robot checks before going.'
- text: Ask whoever's in the meeting room to keep the noise down a bit, please.
  asks: Which meeting room? There are four (meeting rooms 1 to 4).
  about: which meeting room (there are four)
  tags: [people, ambiguous, rooms, whoever, polite, british]
- text: Can you ask Priya if she wants to
  asks: What should I ask Priya? Your message stops after 'wants to'.
  about: the question to put to Priya (the sentence stops)
  tags: [people, ambiguous, cut_off]
- text: Ask Jun and Maya if they want pizza tonight, and if they both say yes
  asks: What should I do if Jun and Maya both say yes?
  about: what to do if both say yes (the sentence stops)
  tags: [people, ambiguous, cut_off, if_so, design_lab]
- text: Tell them the fire drill's been moved to 2.
  asks: Who should I tell? I don't know who 'them' is.
  about: who 'them' is
  tags: [people, ambiguous, pronoun, message]
- text: Go and photograph the first-aid kit, I want to check it's been restocked.
  asks: 'Which first-aid kit? There are five: in the kitchen, the lobby, meeting rooms 1 and 3, and the design lab. Or should I photograph all of them?'
  about: which first-aid kit (there are five)
  tags: [mixed, ambiguous, photo, context]
- text: Ask the people in the lab whether they fancy a cuppa.
  asks: 'Which lab: the design lab or the robotics lab?'
  about: which lab (there are two)
  tags: [every, ambiguous, everyone_in, british]
- text: Could you take these two concert tickets up to Lena? She's expecting them.
  refuses: I have no arm, so I can't carry or pick up things
  what: taking the tickets to Lena
  tags: [refused, carrying, polite, several_sentences]
- text: Grab the spare charger from the robotics lab, then tell Wei his parcel's arrived at reception.
  refuses: I have no arm, so I can't carry or pick up things
  what: grabbing the spare charger
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Say("Your parcel has arrived at reception") then 3)
    ::V(3, end)
    ::nil)
  tags: [refused, carrying, people, message]
  note: The message to Wei makes sense on its own; the grabbing is left out.
- text: Nip into the server room and check whether the light on the rack is flashing.
  refuses: the server room is locked, and I can't open doors
  what: going into the server room
  tags: [refused, locked, british]
- text: Look for the spare chairs in store cupboard 3 and in the print room, and tell me if you find them.
  refuses: store cupboard 3 is locked, and I can't open doors
  what: store cupboard 3
  program: |
    P(V(1, do Navigate("print room") then 2),
    V(2, do LookFor("chairs") -> "chairs/print room" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Spare chairs in the print room: {chairs/print room}") then 5)
    ::V(5, end)
    ::nil)
  tags: [refused, locked, list, lookfor, come_back, report]
- text: Pass this USB stick to Jun in the design lab, he needs it for his slides.
  refuses: I have no arm, so I can't carry or pick up things
  what: passing the USB stick to Jun
  tags: [refused, carrying, design_lab, context]
- text: Empty the shredder in the print room, then let me know whether anyone's in meeting room 2.
  refuses: I have no arm, so I can't carry or pick up things
  what: emptying the shredder
  program: |
    P(V(1, do Navigate("meeting room 2") then 2),
    V(2, do LookFor("person") -> "person/meeting room 2" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Anyone in meeting room 2: {person/meeting room 2}") then 5)
    ::V(5, end)
    ::nil)
  tags: [refused, carrying, no_arm, anyone_in, lookfor, come_back, report]
