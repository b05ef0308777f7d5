# Word pairs adjudged by a person who had not seen the builder (benchmarks/adjudication.py); 2026-12-24, second round.
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: Are you expecting a delivery?
  program: Anyone's expecting a delivery?
  same: true
  why: same question, casual wording
- errand: Can you find out if Jun's finished with the design lab printer? He's been on it all morning lol. If he has, tell Maya she can use it now.
  gold: Maya, you can use the printer now
  program: You can use the design lab printer now
  same: true
  why: same message to Maya
- errand: Go to Ben. Ask him if he's done the holiday rota, and whether he wants me to print it. Tell me both answers when you're back.
  gold: 'Holiday rota done: {rota/Ben}. Wants it printed: {print/Ben}'
  program: 'Ben has done the holiday rota: {rota/Ben}. Ben wants us to print it: {print/Ben}'
  same: true
  why: both answers; 'us' fine
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: Ask Lena, then Ben, then Hannah whether they want a coffee. Tell me who said yes.
  gold: '{which coffee = yes} said yes.'
  program: 'Want a coffee: {which coffee = yes}'
  same: true
  why: same list of yes
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: Ask Lena if she's done with the laminator. If she has, tell her Ben's waiting to use it.
  gold: Ben is waiting to use the laminator
  program: Ben's waiting to use the laminator
  same: true
  why: contraction only
- errand: ask Ben, no wait, Hannah, whether she wants tea or coffee and tell me
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same question
- errand: Let Aisha know her 3 o'clock with the client has moved to the boardroom and ask if that's ok. Come back and tell me.
  gold: Your 3 o'clock with the client has moved to the boardroom.
  program: Your 3 o'clock with the client has moved to the boardroom
  same: true
  why: identical
- errand: Would you mind checking with Priya whether she still needs the boardroom at 2? If she doesn't, tell her I'll give it to the interview panel.
  gold: Then the boardroom at 2 will go to the interview panel
  program: We'll give the boardroom to the interview panel
  same: true
  why: '''at 2'' clear from context; ''we'' ok'
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: Are you expecting a delivery?
  program: Anyone's expecting a delivery?
  same: true
  why: same question, casual wording
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: I'm running a bit late this morning. Could you tell Wei and Sofia that stand-up is pushed to 10:15? And ask each of them if that's a problem, then come back and let me know.
  gold: Stand-up is pushed to 10:15.
  program: Stand-up is pushed to 10:15
  same: true
  why: identical
- errand: I'm running a bit late this morning. Could you tell Wei and Sofia that stand-up is pushed to 10:15? And ask each of them if that's a problem, then come back and let me know.
  gold: Is it a problem? {each problem}.
  program: '{each problem}'
  same: true
  why: each answer listed
- errand: Tell Hannah, Ben and Lena that the north corridor's being mopped at 4, so keep their doors shut.
  gold: The north corridor is being mopped at 4, so please keep your door shut.
  program: The north corridor's being mopped at 4, so keep your doors shut
  same: true
  why: same message, plural 'doors'
- errand: Ask Sofia if she's coming to the fire drill briefing. If she isn't, tell her it's compulsory for everyone on her corridor.
  gold: The fire drill briefing is compulsory for everyone on your corridor.
  program: The fire drill briefing is compulsory for everyone on your corridor
  same: true
  why: identical
- errand: Let Aisha know her 3 o'clock with the client has moved to the boardroom and ask if that's ok. Come back and tell me.
  gold: Aisha says {ok/Aisha}.
  program: Aisha said {answer/Aisha} to “Is that ok?”
  same: true
  why: reports Aisha's answer
- errand: Check if there's anybody in the robotics lab, and if there is, ask them whether the charging dock's free.
  gold: Is the charging dock free?
  program: Does the charging dock' free?
  same: false
  why: garbled question
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: I'm running a bit late this morning. Could you tell Wei and Sofia that stand-up is pushed to 10:15? And ask each of them if that's a problem, then come back and let me know.
  gold: Stand-up is pushed to 10:15.
  program: Stand-up is pushed to 10:15
  same: true
  why: identical
- errand: marco - ur car is blocking the loading bay. go tell him pls
  gold: Your car is blocking the loading bay.
  program: 'Marco: your car is blocking the loading bay'
  same: true
  why: same message, name prefix
- errand: Right, the caterers want final numbers by noon. Could you ask Hannah whether she's vegetarian, vegan or neither? If she says vegan, also ask her if she's allergic to nuts. Then pop back and tell
    me what she said.
  gold: Hannah says {diet/Hannah}.
  program: Hannah is {vegetarian/Hannah}
  same: true
  why: reports her diet
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: Ask Sofia if she's having lunch with us today. If yes, tell her we're meeting in the kitchen at 12:30; otherwise just come back.
  gold: We're meeting in the kitchen at 12:30.
  program: We're meeting in the kitchen at 12:30
  same: true
  why: identical
- errand: Right, the caterers want final numbers by noon. Could you ask Hannah whether she's vegetarian, vegan or neither? If she says vegan, also ask her if she's allergic to nuts. Then pop back and tell
    me what she said.
  gold: 'Hannah is {diet/Hannah}; allergic to nuts: {nuts/Hannah}.'
  program: 'Hannah is allergic to nuts: {nuts/Hannah}'
  same: false
  why: omits her diet
- errand: Find out from Daniel whether he'd prefer pizza, sushi or curry for Friday, and report back.
  gold: Daniel would prefer {food/Daniel}.
  program: Daniel would prefer {pizza/Daniel} for Friday
  same: true
  why: same choice reported
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: 'Seen the umbrella: {which umbrella = yes}'
  program: '{each umbrella}'
  same: true
  why: all answers incl. who saw it
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: Ask Jun whether he wants the design review on Tuesday or Wednesday, then tell Maya what he said.
  gold: Maya, Jun wants the design review on {review/Jun}.
  program: Jun says {tuesday/Jun}
  same: false
  why: loses design review context
- errand: Pop into office 5 and ask whoever's there if they've seen a blue mug with a duck on it. Let me know.
  gold: In office 5 they said {mug/office 5}.
  program: 'they''ve seen a blue mug with a duck on it: {duck/office 5}'
  same: true
  why: office 5 answer about mug
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: '{which delivery = yes} said yes.'
  program: 'Anyone''s expecting a delivery: {which delivery = yes}'
  same: true
  why: same list of yes
- errand: Tell Hannah, Ben and Lena that the north corridor's being mopped at 4, so keep their doors shut.
  gold: The north corridor is being mopped at 4, so please keep your door shut.
  program: The north corridor's being mopped at 4, so keep your doors shut
  same: true
  why: same message, plural 'doors'
- errand: How many people in the design lab want to order lunch today? Ask them and come back with a number.
  gold: '{count lunch = yes} of them want to order lunch.'
  program: '{count lunch = yes} of {count lunch} want to order lunch today'
  same: true
  why: count plus total
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: Are you expecting a delivery?
  program: Anyone's expecting a delivery?
  same: true
  why: same question, casual wording
- errand: ask Ben, no wait, Hannah, whether she wants tea or coffee and tell me
  gold: Hannah would like {drink/Hannah}.
  program: Hannah would like {tea/Hannah}
  same: true
  why: same choice reported
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: Are you expecting a delivery?
  program: Anyone's expecting a delivery?
  same: true
  why: same question, casual wording
- errand: Can you go to the design lab and take a photo of the printer, then ask Maya if it's the one that keeps jamming?
  gold: Is this the printer that keeps jamming?
  program: Is the printer the one that keeps jamming?
  same: true
  why: same question about printer
- errand: Head to the kitchen and announce there's birthday cake at reception. Then come straight back.
  gold: There's birthday cake at reception!
  program: There's birthday cake at reception
  same: true
  why: same announcement
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: Are you expecting a delivery?
  program: Anyone's expecting a delivery?
  same: true
  why: same question, casual wording
- errand: Go to Ben. Ask him if he's done the holiday rota, and whether he wants me to print it. Tell me both answers when you're back.
  gold: Do you want the holiday rota printed?
  program: Do you want us to print the holiday rota?
  same: true
  why: same question, 'us' ok
- errand: So Aisha's organising the summer party. Could you ask her whether it's Friday the 12th or Saturday the 13th, and then tell Lena whichever she says? Lena's doing the invitations.
  gold: Is the summer party on Friday the 12th or Saturday the 13th?
  program: Is the summer party Friday the 12th or Saturday the 13th?
  same: true
  why: same question
- errand: Hey buddy, so basically I need you to, like, go check the print room and see if anyone's in there, 'cause I've got a huge job to print. Just come back and tell me.
  gold: 'Anyone in the print room: {person/print room}.'
  program: Someone is in {which person = yes}; nobody in {which person = no}
  same: false
  why: one list always empty, garbled
- errand: Knock on all the offices along the north corridor and ask if anyone's expecting a delivery. Tell me which offices said yes.
  gold: Are you expecting a delivery?
  program: Anyone's expecting a delivery?
  same: true
  why: same question, casual wording
- errand: Tell Hannah, Ben and Lena that the north corridor's being mopped at 4, so keep their doors shut.
  gold: The north corridor is being mopped at 4, so please keep your door shut.
  program: The north corridor's being mopped at 4, so keep your doors shut
  same: true
  why: same message, plural 'doors'
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen the umbrella?
  same: false
  why: drops umbrella description
- errand: If the boardroom's empty, go and tell Priya she can have it now. Otherwise just come back.
  gold: The boardroom is free, so you can have it now
  program: You can have the boardroom now
  same: true
  why: same permission
