# Errands (tuned part): asking named people yes/no and choice questions, if so / if not, messages.
# Format: corpus/errands/README.md. Gold programs are for the building world.
- text: Could you ask Priya if she can make the 3 o'clock meeting? Come back and let me know what she says.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya said {meeting/Priya} to the 3 o'clock meeting") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, polite, several_sentences]
- text: ask marco if he wants a coffee
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Do you want a coffee?", ["yes", "no"]) -> "coffee/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, terse]
- text: Um, could you possibly pop over to Aisha and ask whether she's coming to lunch today? Thanks!
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Are you coming to lunch today?", ["yes", "no"]) -> "lunch/Aisha" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, chatty, filler, polite, several_sentences]
- text: Ask Tom, no sorry, ask Ben if he's got a minute this afternoon, and come back and tell me.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Have you got a minute this afternoon?", ["yes", "no"]) -> "minute/Ben" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Ben: {minute/Ben}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, self_correction, come_back, report, teacher_answers]
  note: 'Ben has no answer about this in the world file: the teacher is asked during the run.'
- text: Go and see Hannah. Ask her tea or coffee.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Hannah" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, several_sentences, terse]
- text: Would you ask Wei whether he'd like tea, coffee or just water? Then come back and tell me which.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Would you like tea, coffee or just water?", ["tea", "coffee", "water"]) -> "drink/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei would like {drink/Wei}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, polite, several_sentences]
- text: Ask Sofia if she heard the fire drill this morning. If not, tell her it's happening again at 2.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Did you hear the fire drill this morning?", ["yes", "no"]) -> "drill/Sofia" then 3)
    ::V(3, if Is("drill/Sofia", "no") then 4 else 5)
    ::V(4, do Say("The fire drill is happening again at 2 o'clock") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, several_sentences]
- text: Pop along to Daniel's office and ask him if the parcel at reception is his. If so, tell him he can collect it from the front desk.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Is the parcel at reception yours?", ["yes", "no"]) -> "parcel/Daniel" then 3)
    ::V(3, if Is("parcel/Daniel", "yes") then 4 else 5)
    ::V(4, do Say("You can collect it from the front desk") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, several_sentences, british]
- text: ask lena if she wants lunch, if yes ask her whether she wants the veggie or the chicken option
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Do you want lunch?", ["yes", "no"]) -> "lunch/Lena" then 3)
    ::V(3, if Is("lunch/Lena", "yes") then 4 else 5)
    ::V(4, do Ask("Lena", "Do you want the veggie or the chicken option?", ["veggie", "chicken"]) -> "option/Lena" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, choices, terse]
- text: Can you check with Priya whether she needs the projector for her meeting, yes or no, and then report back?
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you need the projector for your meeting?", ["yes", "no"]) -> "projector/Priya" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Priya needs the projector: {projector/Priya}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report]
- text: 'Ask Jun which snack he''d like: fruit, crisps or chocolate.'
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Jun", "Which snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, design_lab]
- text: Ask Maya if she's expecting a delivery, and if she is, tell her it's waiting at reception.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Are you expecting a delivery?", ["yes", "no"]) -> "delivery/Maya" then 3)
    ::V(3, if Is("delivery/Maya", "yes") then 4 else 5)
    ::V(4, do Say("Your delivery is waiting at reception") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, design_lab]
- text: could u ask grace if shes free for a quick chat at 4
  program: |
    P(V(1, do Navigate("Grace's office") then 2),
    V(2, do Ask("Grace", "Are you free for a quick chat at 4?", ["yes", "no"]) -> "chat/Grace" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, typo, terse, away, polite]
  note: 'Grace is away today: the Ask keeps ''not here''.'
- text: Ask Omar whether he wants to join the 3 o'clock meeting. Let me know what he says.
  program: |
    P(V(1, do Navigate("Omar's office") then 2),
    V(2, do Ask("Omar", "Do you want to join the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Omar" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Omar: {meeting/Omar}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, away, several_sentences]
- text: Ben. Ask him if he'd rather meet on Tuesday or Wednesday, then come back and tell me.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Would you rather meet on Tuesday or Wednesday?", ["Tuesday", "Wednesday"]) -> "day/Ben" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Ben would rather meet on {day/Ben}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, come_back, report, terse, several_sentences]
- text: Ask Aisha if she wants tea or coffee. If she wants tea, ask whether she takes milk.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Aisha" then 3)
    ::V(3, if Is("drink/Aisha", "tea") then 4 else 5)
    ::V(4, do Ask("Aisha", "Do you take milk?", ["yes", "no"]) -> "milk/Aisha" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, if_so, several_sentences]
- text: Hi! Would you mind asking Marco whether he's finished with the step ladder? The heating's on 19 at the moment, by the way, so it's a bit chilly in the corridors.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Have you finished with the step ladder?", ["yes", "no"]) -> "ladder/Marco" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, context, chatty, polite, british, several_sentences]
- text: Go to Wei, ask him if he's coming to lunch. If not, ask him if he wants us to bring something back for him. Then come back and tell me both answers.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Wei" then 3)
    ::V(3, if Is("lunch/Wei", "no") then 4 else 8)
    ::V(4, do Ask("Wei", "Do you want us to bring something back for you?", ["yes", "no"]) -> "bring/Wei" then 5)
    ::V(5, do Navigate("home") then 6)
    ::V(6, do Say("Wei is not coming to lunch. Bring something back: {bring/Wei}") then 7)
    ::V(7, end)
    ::V(8, do Navigate("home") then 9)
    ::V(9, do Say("Wei: {lunch/Wei} to lunch") then 7)
    ::nil)
  tags: [people, yes_no, if_not, come_back, report, several_sentences]
  note: The second answer exists only when he said no, so each branch comes back and reports on its own.
- text: Tell Hannah her 2 o'clock has been moved to half past three.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Say("Your 2 o'clock has been moved to half past three") then 3)
    ::V(3, end)
    ::nil)
  tags: [people, message]
- text: 'ask Daniel: tea or coffee? then ask Sofia the same'
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Daniel" then 3)
    ::V(3, do Navigate("Sofia's office") then 4)
    ::V(4, do Ask("Sofia", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Sofia" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, choices, terse, list, several_sentences]
- text: Could you find out from Lena whether she's in tomorrow, and then tell me?
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Are you in tomorrow?", ["yes", "no"]) -> "tomorrow/Lena" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Lena is in tomorrow: {tomorrow/Lena}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, polite, teacher_answers]
- text: Ask Priya, Aisha and Marco if they're coming to the 3 o'clock.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Priya" then 3)
    ::V(3, do Navigate("Aisha's office") then 4)
    ::V(4, do Ask("Aisha", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Aisha" then 5)
    ::V(5, do Navigate("Marco's office") then 6)
    ::V(6, do Ask("Marco", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Marco" then 7)
    ::V(7, end)
    ::nil)
  tags: [people, yes_no, list]
- text: ask Ben whether the 3 o'clock is still on. if he doesn't know, ask Hannah
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Is the 3 o'clock meeting still on?", ["yes", "no", "don't know"]) -> "on/Ben" then 3)
    ::V(3, if Is("on/Ben", "don't know") then 4 else 6)
    ::V(4, do Navigate("Hannah's office") then 5)
    ::V(5, do Ask("Hannah", "Is the 3 o'clock meeting still on?", ["yes", "no", "don't know"]) -> "on/Hannah" then 6)
    ::V(6, end)
    ::nil)
  tags: [people, choices, if_not, several_sentences]
  note: '''if he doesn''t know'' needs a third choice on Ben''s question.'
- text: Could you go and ask Sofia whether she'd like her coffee black or with milk?
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Would you like your coffee black or with milk?", ["black", "with milk"]) -> "milk/Sofia" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, polite]
- text: ask whoever is in office 5 if they ordered the pizza
  program: |
    P(V(1, do Navigate("office 5") then 2),
    V(2, do Ask("", "Did you order the pizza?", ["yes", "no"]) -> "pizza/office 5" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, whoever, terse]
- text: Ask Maya and Jun if they fancy the pub after work. They're both in the design lab.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Do you fancy the pub after work?", ["yes", "no"]) -> "pub/Maya" then 3)
    ::V(3, do Ask("Jun", "Do you fancy the pub after work?", ["yes", "no"]) -> "pub/Jun" then 4)
    ::V(4, end)
    ::nil)
  tags: [people, yes_no, design_lab, context, british, several_sentences]
- text: Find out whether Marco or Aisha has the spare key. Ask Marco first; if he hasn't got it, ask Aisha. Then come and tell me who has it.
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Have you got the spare key?", ["yes", "no"]) -> "key/Marco" then 3)
    ::V(3, if Is("key/Marco", "yes") then 4 else 7)
    ::V(4, do Navigate("home") then 5)
    ::V(5, do Say("Marco has the spare key") then 6)
    ::V(6, end)
    ::V(7, do Navigate("Aisha's office") then 8)
    ::V(8, do Ask("Aisha", "Have you got the spare key?", ["yes", "no"]) -> "key/Aisha" then 9)
    ::V(9, do Navigate("home") then 10)
    ::V(10, if Is("key/Aisha", "yes") then 11 else 12)
    ::V(11, do Say("Aisha has the spare key") then 6)
    ::V(12, do Say("Neither Marco nor Aisha has the spare key") then 6)
    ::nil)
  tags: [people, yes_no, if_not, come_back, report, several_sentences]
- text: Please ask Priya if she'd prefer the meeting in meeting room 1 or the boardroom.
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Would you prefer the meeting in meeting room 1 or the boardroom?", ["meeting room 1", "the boardroom"]) -> "room/Priya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, polite]
  note: 'Priya''s ''meeting'' topic says yes, which is not a choice: the teacher is asked.'
- text: Wei. Lunch, yes or no? Come back and tell me.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Wei" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Wei: {lunch/Wei}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, terse, come_back, report, several_sentences]
- text: Go ask Ben if he's free at 4. Oh, and if he is, tell him Priya wants a word.
  program: |
    P(V(1, do Navigate("Ben's office") then 2),
    V(2, do Ask("Ben", "Are you free at 4?", ["yes", "no"]) -> "free/Ben" then 3)
    ::V(3, if Is("free/Ben", "yes") then 4 else 5)
    ::V(4, do Say("Priya wants a word") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, several_sentences, teacher_answers, filler]
- text: 'Hannah: would she like a snack? And if she does, which one, fruit, crisps or chocolate?'
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Would you like a snack?", ["yes", "no"]) -> "snack/Hannah" then 3)
    ::V(3, if Is("snack/Hannah", "yes") then 4 else 5)
    ::V(4, do Ask("Hannah", "Which one: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack choice/Hannah" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so, choices, terse, several_sentences]
  note: Her snack answer (fruit) is not yes or no, so the teacher answers the first question.
- text: Could you please nip to Aisha's office and ask her whether the new printer works? If it doesn't, tell her someone from IT is on the way.
  program: |
    P(V(1, do Navigate("Aisha's office") then 2),
    V(2, do Ask("Aisha", "Does the new printer work?", ["yes", "no"]) -> "printer/Aisha" then 3)
    ::V(3, if Is("printer/Aisha", "no") then 4 else 5)
    ::V(4, do Say("Someone from IT is on the way") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, polite, british, several_sentences]
- text: Ask Daniel wether he wants to present first or second at the 3 oclock.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Do you want to present first or second at the 3 o'clock meeting?", ["first", "second"]) -> "slot/Daniel" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, choices, typo]
- text: Go to Sofia's office. Ask her if she's coming to lunch. Come back.
  program: |
    P(V(1, do Navigate("Sofia's office") then 2),
    V(2, do Ask("Sofia", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Sofia" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, end)
    ::nil)
  tags: [people, yes_no, come_back, several_sentences, terse]
  note: 'Come back with no ''tell me'': Navigate home and no report.'
- text: ask Priya if she wants her usual and if not ask her what she wants instead, tea or coffee
  program: |
    P(V(1, do Navigate("Priya's office") then 2),
    V(2, do Ask("Priya", "Do you want your usual?", ["yes", "no"]) -> "usual/Priya" then 3)
    ::V(3, if Is("usual/Priya", "no") then 4 else 5)
    ::V(4, do Ask("Priya", "What would you like instead, tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_not, choices]
- text: I need to know if Marco can cover reception at lunchtime. Could you ask him and let me know?
  program: |
    P(V(1, do Navigate("Marco's office") then 2),
    V(2, do Ask("Marco", "Can you cover reception at lunchtime?", ["yes", "no"]) -> "cover/Marco" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Marco can cover reception at lunchtime: {cover/Marco}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, come_back, report, context, several_sentences, polite]
  note: '''lunchtime'' is not Marco''s ''lunch'' topic (whole words): the teacher is asked.'
- text: Ask Jun if he wants tea. Actually no, ask Maya.
  program: |
    P(V(1, do Navigate("design lab") then 2),
    V(2, do Ask("Maya", "Do you want tea?", ["yes", "no"]) -> "tea/Maya" then 3)
    ::V(3, end)
    ::nil)
  tags: [people, yes_no, self_correction, design_lab, several_sentences]
- text: Ask Wei, then Daniel, whether they got the email about the fire drill.
  program: |
    P(V(1, do Navigate("Wei's office") then 2),
    V(2, do Ask("Wei", "Did you get the email about the fire drill?", ["yes", "no"]) -> "drill/Wei" then 3)
    ::V(3, do Navigate("Daniel's office") then 4)
    ::V(4, do Ask("Daniel", "Did you get the email about the fire drill?", ["yes", "no"]) -> "drill/Daniel" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, list]
- text: Check whether Daniel would like a biscuit and, if he wants one, tell him they're in the kitchen.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Would you like a biscuit?", ["yes", "no"]) -> "biscuit/Daniel" then 3)
    ::V(3, if Is("biscuit/Daniel", "yes") then 4 else 5)
    ::V(4, do Say("The biscuits are in the kitchen") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, if_so]
- text: Ask Hannah if she's coming to the fire drill briefing. If yes, tell her it's in meeting room 1; otherwise tell her the slides will be emailed round.
  program: |
    P(V(1, do Navigate("Hannah's office") then 2),
    V(2, do Ask("Hannah", "Are you coming to the fire drill briefing?", ["yes", "no"]) -> "briefing/Hannah" then 3)
    ::V(3, if Is("briefing/Hannah", "yes") then 4 else 6)
    ::V(4, do Say("The briefing is in meeting room 1") then 5)
    ::V(5, end)
    ::V(6, do Say("The slides will be emailed round") then 5)
    ::nil)
  tags: [people, yes_no, if_so, otherwise, message, several_sentences]
- text: Hey there! Can you swing by Daniel's office and see if he wants to join the team for lunch? Let me know.
  program: |
    P(V(1, do Navigate("Daniel's office") then 2),
    V(2, do Ask("Daniel", "Do you want to join the team for lunch?", ["yes", "no"]) -> "lunch/Daniel" then 3)
    ::V(3, do Navigate("home") then 4)
    ::V(4, do Say("Daniel wants to join the team for lunch: {lunch/Daniel}") then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, american, chatty, come_back, report, several_sentences]
- text: Ask her if she's free at 3.
  asks: Who should I ask? I don't know who 'her' is.
  about: which person 'her' is
  tags: [people, ambiguous, pronoun]
- text: Could you ask Sam whether he wants lunch?
  asks: I don't know a Sam in this building. Who is Sam, or who did you mean?
  about: who Sam is (nobody of that name works here)
  tags: [people, ambiguous, unknown_person, polite]
- text: Go and ask Priya about the meeting.
  asks: What should I ask Priya about the meeting?
  about: the question to put to Priya
  tags: [people, ambiguous, missing_question]
- text: Ask Ben if he's free this afternoon and if he is, um
  asks: What should I do if Ben is free?
  about: what to do if Ben says yes (the sentence stops)
  tags: [people, ambiguous, if_so, filler, cut_off]
- text: Lena's office please, ask her would she like a biscuit with her tea, yes or no, and then tell Ben the same question, I mean ask Ben the same
  program: |
    P(V(1, do Navigate("Lena's office") then 2),
    V(2, do Ask("Lena", "Would you like a biscuit with your tea?", ["yes", "no"]) -> "biscuit/Lena" then 3)
    ::V(3, do Navigate("Ben's office") then 4)
    ::V(4, do Ask("Ben", "Would you like a biscuit with your tea?", ["yes", "no"]) -> "biscuit/Ben" then 5)
    ::V(5, end)
    ::nil)
  tags: [people, yes_no, self_correction, chatty, list, filler, polite]
  note: 'Lena''s and Ben''s tea topics answer with tea/coffee, not yes/no: the teacher is asked.'
