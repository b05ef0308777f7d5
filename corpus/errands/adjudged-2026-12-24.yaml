# Word pairs adjudged by a person who had not seen the builder (benchmarks/adjudication.py); 2026-12-24.
- errand: go to the design lab / ask each of them whether they want fruit, crisps or chocolate / for anyone who says crisps, tell them the vending machine's been restocked / thats all ta
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Ask each person in the design lab whether they can make the 3 o'clock meeting, and for everyone who says yes, tell them it's in the boardroom.
  gold: It's in the boardroom
  program: The 3 o'clock meeting is in the boardroom
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: It's in the boardroom
  program: The 3 o'clock is in the boardroom
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Someone said the coffee machine got taken away for repair. Is it still in the kitchen?
  gold: The coffee machine is still in the kitchen
  program: There is a coffee machine in the kitchen
  same: true
  why: both report it is in the kitchen
- errand: Can you ask Priya, Wei and Hannah if they're coming to Grace's leaving drinks on Friday and let me know who isn't
  gold: 'Not coming: {which drinks = no}'
  program: 'Are not coming to Grace''s leaving drinks on Friday: {which friday = no}'
  same: true
  why: same list of who isn't coming
- errand: Hey! So we're ordering bagels for everybody tomorrow morning. Could you swing by Priya's office and see if she wants one? Thanks so much!
  gold: Do you want a bagel tomorrow morning?
  program: Do you want a bagel?
  same: false
  why: drops 'tomorrow morning'
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Could you ask Priya if she can make the 3 o'clock meeting? Come back and let me know what she says.
  gold: Priya said {meeting/Priya} to the 3 o'clock meeting
  program: 'Priya can make the 3 o''clock meeting: {meeting/Priya}'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Check the lobby for the first-aid kit, then the kitchen, and tell me if either is missing.
  gold: 'Missing from: {which kit = no}'
  program: No first-aid kit in {which kit = no}
  same: true
  why: same meaning, wording differs
- errand: ask Sam if he's coming to lunch / sorry, I meant Ben / and tell me what he says / that's all
  gold: 'Ben: {lunch/Ben}'
  program: Ben said {lunch/Ben} to “Are you coming to lunch?”
  same: true
  why: same answer reported
- errand: Ask Lena, Hannah and Ben if they've sorted their parking permits yet, and let me know who hasn't.
  gold: Have you sorted your parking permit yet?
  program: Have you sorted your parking permits yet?
  same: true
  why: same meaning, wording differs
- errand: Go to Ben. Ask him if he's done the holiday rota, and whether he wants me to print it. Tell me both answers when you're back.
  gold: Do you want the holiday rota printed?
  program: Do you want me to print the holiday rota?
  same: false
  why: '''me'' makes the robot the printer'
- errand: ask Marco if he wants a coffee / no wait, not Marco, ask Wei instead / and if he does, tell him the machine's fixed / that's everything
  gold: The coffee machine is fixed
  program: The machine's fixed
  same: true
  why: '''machine'' clear after coffee question'
- errand: How many of the design lab lot are up for the team photo at 4? Go and ask them.
  gold: '{count photo = yes} of {count photo} are up for the team photo'
  program: '{count photo = yes} of {count photo} are up for the team photo at 4'
  same: true
  why: same count, adds time
- errand: Ask Priya, Wei, Hannah and Jun if they've put in their holiday requests for August, and tell me how many said yes.
  gold: Have you put in your holiday request for August?
  program: Have you put in your holiday requests for August?
  same: true
  why: same meaning, wording differs
- errand: Ask Tom if he's sent the invoice to the Dutch client. Let me know what he says.
  gold: 'Tom: {invoice/Tom}'
  program: 'Tom has sent the invoice to the Dutch client: {client/Tom}'
  same: true
  why: same answer reported
- errand: The new starter, Felix, arrives on Monday. Can you ask Hannah if she'd be willing to be his buddy for the first week?
  gold: Would you be willing to be Felix's buddy for his first week?
  program: Would you be willing to be your buddy for the first week?
  same: false
  why: 'garbled: ''be your buddy'', Felix lost'
- errand: ask Lena, Ben and Hannah if they want fruit, crisps or chocolate / sorry, not Ben, he's in a meeting, just Lena and Hannah / then come and tell me how many want fruit / that's it
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Let Daniel know his 11 o'clock visitor is sitting in reception.
  gold: Your 11 o'clock visitor is waiting in reception
  program: Your 11 o'clock visitor is sitting in reception
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Can you find out if Jun's finished with the design lab printer? He's been on it all morning lol. If he has, tell Maya she can use it now.
  gold: Maya, you can use the printer now
  program: You can use it now
  same: false
  why: '''it'' unresolvable for Maya; printer not named'
- errand: Go and ask Aisha if the 3 o'clock is still on. Come back and tell me what she said, and if she said no, tell me to cancel the room.
  gold: Aisha said {meeting/Aisha}
  program: Aisha said {answer/Aisha} to “Is the 3 o'clock still on?”
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Can you check with Lena if she's still good for the 4pm call with the client? Let me know either way, thanks!
  gold: 'Lena is still good for the 4pm call: {call/Lena}'
  program: 'Lena is still good for the 4pm call with the client: {client/Lena}'
  same: true
  why: same meaning, wording differs
- errand: Check the kitchen and meeting room 1 for first-aid kits. If the kitchen one is missing, tell Priya.
  gold: The first-aid kit in the kitchen is missing
  program: There is no first-aid kit in the kitchen
  same: true
  why: same meaning, wording differs
- errand: 'I need a quick answer from Aisha: can she do the tour for the school visit on Friday morning? Let me know what she says.'
  gold: 'Aisha: {tour/Aisha}'
  program: Aisha said {friday/Aisha} to “Can you do the tour for the school visit on Friday morning?”
  same: true
  why: same meaning, wording differs
- errand: Ask each person in the design lab whether they can make the 3 o'clock meeting, and for everyone who says yes, tell them it's in the boardroom.
  gold: It's in the boardroom
  program: The 3 o'clock meeting is in the boardroom
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Go and ask Jun whether the new monitors have turned up, then report back.
  gold: Have the new monitors turned up? Jun says {monitors/Jun}
  program: Jun said {turned/Jun} to “Have the new monitors turned up?”
  same: true
  why: same meaning, wording differs
- errand: It's Grace's birthday on Monday. Ask Wei, Sofia and Daniel whether they've signed her card yet.
  gold: Have you signed Grace's birthday card yet?
  program: Have you signed your card yet?
  same: false
  why: '''your card'' misstates whose card'
- errand: Ask Tom, no sorry, ask Ben if he's got a minute this afternoon, and come back and tell me.
  gold: 'Ben: {minute/Ben}'
  program: 'Ben has got a minute this afternoon: {answer/Ben}'
  same: true
  why: same meaning, wording differs
- errand: Secret Santa time! Ask Sofia, Lena and Ben whether they want the limit at £10 or £20, then let me know how the votes split.
  gold: '{count limit = £10} for £10 and {count limit = £20} for £20'
  program: '{count limit = £10} £10 and {count limit = £20} £20'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha, Marco and Hannah whether they want fruit, crisps or chocolate, then tell me how many want fruit.
  gold: '{count snack = fruit} of {count snack} want fruit'
  program: '{count fruit = fruit} of {count fruit} want fruit'
  same: true
  why: same meaning, wording differs
- errand: Ask Hannah if she's coming to the fire drill briefing. If yes, tell her it's in meeting room 1; otherwise tell her the slides will be emailed round.
  gold: The briefing is in meeting room 1
  program: The fire drill briefing is in meeting room 1
  same: true
  why: same meaning, wording differs
- errand: Ask Lena, Ben and Hannah if they're coming to Friday's drinks; anyone who is, tell them it's at the Red Lion now.
  gold: Friday's drinks are at the Red Lion now
  program: It's at the Red Lion now
  same: true
  why: '''it'' clear after drinks question'
- errand: Marco's office pls. Ask him does he want the window or the aisle seat for the Milan flight. Report back.
  gold: Marco wants the {seat/Marco} seat
  program: Marco would like the {window/Marco} seat for the Milan flight
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Secret Santa time! Ask Sofia, Lena and Ben whether they want the limit at £10 or £20, then let me know how the votes split.
  gold: Do you want the Secret Santa limit at £10 or £20?
  program: Do you want the limit at £ 10 or £ 20?
  same: true
  why: same meaning, wording differs
- errand: Go to Priya's office. / Ask her if she can make the 3 o'clock. / Then come back and tell me what she said. / That's all.
  gold: Can you make the 3 o'clock meeting?
  program: Can you make the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Ask Aisha — actually no, ask Marco — whether he wants the Monday or the Friday off for the bank holiday swap, and let me know.
  gold: Marco would like the {dayoff/Marco} off
  program: Marco would like the {monday/Marco} off for the bank holiday swap
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: So yeah, the fridge is being cleared out at 4 today and anything left in it gets binned. Can you let Hannah know? And Ben.
  gold: The fridge is being cleared out at 4 today, and anything left in it gets binned
  program: Yeah, the fridge is being cleared out at 4 today and anything left in it gets binned
  same: true
  why: same meaning, wording differs
- errand: ask priya if she's coming to the offsite next month - yes, no or maybe - and tell me
  gold: 'Priya: {offsite/Priya}'
  program: 'Priya is coming to the offsite next month: {yes/Priya}'
  same: true
  why: same meaning, wording differs
- errand: Ask each person in the design lab whether they can make the 3 o'clock meeting, and for everyone who says yes, tell them it's in the boardroom.
  gold: It's in the boardroom
  program: The 3 o'clock meeting is in the boardroom
  same: true
  why: same meaning, wording differs
- errand: go to Jun / ask him if he'd like fruit, crisps or chocolate / if he says chocolate, tell him there's some in the kitchen / and then come back / done
  gold: There's some chocolate in the kitchen
  program: There's some in the kitchen
  same: true
  why: '''some'' clear after chocolate answer'
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Right, I need you to go to the design lab / ask everyone there if they want lunch / oh and come back and tell me how many said yes / done, thanks
  gold: '{count lunch = yes} said yes'
  program: '{count lunch = yes} of {count lunch} said yes'
  same: true
  why: same count, adds total
- errand: Ask Sofia whether she'd prefer to present in person or over Teams on Thursday. Report back please.
  gold: Sofia would prefer to present {present/Sofia}
  program: Sofia would prefer to present {in/Sofia} on Thursday
  same: true
  why: same meaning, wording differs
- errand: go round all the offices and see who's in. report back
  gold: Someone is in {which in = yes}; Nobody in {which in = no}
  program: Someone is in {which person = yes}; nobody in {which person = no}
  same: true
  why: same in/empty lists
- errand: Could you ask everyone in the design studio whether they'd like a standing desk or a normal one? For anyone who says standing, tell them to fill in the form on the intranet.
  gold: a standing desk
  program: standing desk
  same: true
  why: same meaning, wording differs
- errand: I need to know if Marco can cover reception at lunchtime. Could you ask him and let me know?
  gold: 'Marco can cover reception at lunchtime: {cover/Marco}'
  program: 'Marco can cover reception at lunchtime: {lunchtime/Marco}'
  same: true
  why: same meaning, wording differs
- errand: tell wei his parcels arrived
  gold: Your parcels have arrived
  program: Your parcels arrived
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: Can you still make the meeting?
  program: Can you still make it?
  same: true
  why: '''it'' clear after move message'
- errand: Would you mind checking with Priya whether she still needs the boardroom at 2? If she doesn't, tell her I'll give it to the interview panel.
  gold: Then the boardroom at 2 will go to the interview panel
  program: I'll give it to the interview panel
  same: false
  why: '''I'' makes the robot the giver'
- errand: 'Three things, in this order: take a photo of the whiteboard in meeting room 2, ask Daniel if he wants what''s on it kept, and then tell me what he said.'
  gold: 'Daniel wants the whiteboard kept: {keep/Daniel}'
  program: 'Daniel wants what''s on the whiteboard in meeting room 2 kept: {kept/Daniel}'
  same: true
  why: same meaning, wording differs
- errand: Go round offices 10, 11 and 12 and ask whoever's there if they'll bake something for the charity sale. How many said yes?
  gold: '{count bake = yes} said yes'
  program: '{count sale = yes} of {count sale} said yes'
  same: true
  why: same meaning, wording differs
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: The 3 o'clock meeting has moved to the boardroom
  program: The 3 o'clock has moved to the boardroom
  same: true
  why: same meaning, wording differs
- errand: find out from Wei if he's still waiting on that delivery from the stationery people
  gold: Are you still waiting on the delivery from the stationery people?
  program: Are you still waiting on that delivery from the stationery people?
  same: true
  why: same meaning, wording differs
- errand: Ask everyone in the design lab if they heard the fire drill. Come back and tell me who didn't.
  gold: '{which drill = no} did not hear it'
  program: 'Did not hear the fire drill: {which drill = no}'
  same: true
  why: same meaning, wording differs
- errand: 'Christmas party poll: ask Marco, Aisha, Priya and Wei if they want the Italian place or the Thai place, and tell me which one''s winning.'
  gold: '{count venue = Italian} for the Italian place and {count venue = Thai} for the Thai place'
  program: '{count italian = Italian} for the Italian place and {count italian = Thai} for the Thai place'
  same: true
  why: same meaning, wording differs
- errand: Ask the people in offices 10, 11 and 12 if they want a snack, fruit, crisps or chocolate, and tell me how many of each.
  gold: 'Would you like a snack: fruit, crisps or chocolate?'
  program: Do you want a snack, fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Ask Wei if he's done with meeting room 2. If he is, tell him the cleaners are coming at 5; otherwise tell him to let reception know when he's finished.
  gold: Please let reception know when you're finished
  program: Please let reception know when you've finished
  same: true
  why: same meaning, wording differs
- errand: Team day planning! Ask Jun and Maya whether they'd rather go bowling, karting or paintballing, then come back with the votes.
  gold: '{count activity = bowling} bowling, {count activity = karting} karting and {count activity = paintballing} paintballing'
  program: '{count bowling = bowling} bowling and {count bowling = karting} karting and {count bowling = paintballing} paintballing'
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Wei, Hannah and Jun if they've put in their holiday requests for August, and tell me how many said yes.
  gold: Have you put in your holiday request for August?
  program: Have you put in your holiday requests for August?
  same: true
  why: same meaning, wording differs
- errand: hannah - is the quarterly report going out today? ask her and tell me
  gold: 'Hannah: {report/Hannah}'
  program: Hannah said {report/Hannah} to “Is the quarterly report going out today?”
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: go to the design lab / ask each of them whether they want fruit, crisps or chocolate / for anyone who says crisps, tell them the vending machine's been restocked / thats all ta
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: lena - tea, coffee or hot chocolate? back to me with the answer
  gold: Would you like tea, coffee or hot chocolate?
  program: Tea, coffee or hot chocolate?
  same: true
  why: same meaning, wording differs
- errand: I've got a delivery for someone in the design lab but I don't know who. Ask everyone there if they're expecting a parcel and come back and tell me who is.
  gold: 'Expecting a parcel: {which parcel = yes}'
  program: 'Are expecting a parcel: {which parcel = yes}'
  same: true
  why: same meaning, wording differs
- errand: Ask Maya if she wants the morning or afternoon slot with the photographer; if she picks the morning, tell her to be in the lobby for 9.
  gold: Do you want the morning or the afternoon slot with the photographer?
  program: Do you want the morning or afternoon slot with the photographer?
  same: true
  why: same meaning, wording differs
- errand: hey, can you ask Wei and Sofia if they wanna order pizza for lunch / and come back and tell me how many said yes / actually ask Daniel as well / that's everything
  gold: '{count pizza = yes} of {count pizza} said yes'
  program: '{count lunch = yes} of {count lunch} said yes'
  same: true
  why: same meaning, wording differs
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: The 3 o'clock meeting has moved to the boardroom
  program: The 3 o'clock has moved to the boardroom
  same: true
  why: same meaning, wording differs
- errand: Pop in to Lena and ask if she's seen a blue umbrella knocking about. If not, could you ask Ben as well?
  gold: Have you seen a blue umbrella?
  program: Have you seen a blue umbrella knocking about?
  same: true
  why: same meaning, wording differs
- errand: ask sofia if she wants to join the 5-a-side team and if she says yes tell her the first game is monday at 6
  gold: The first game is Monday at 6
  program: The first game is monday at 6
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: can u chek with marco if hes comming to the three oclock
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: ask Lena, Ben and Hannah if they want fruit, crisps or chocolate / sorry, not Ben, he's in a meeting, just Lena and Hannah / then come and tell me how many want fruit / that's it
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: ask ben if hes coming to the 3 oclock. if he is tell him its in the boardroom now, otherwise tell him i'll send him the notes
  gold: The 3 o'clock meeting is in the boardroom now
  program: The 3 o'clock is in the boardroom now
  same: true
  why: same meaning, wording differs
- errand: Go round all the meeting rooms and ask anyone in there if they've actually booked it. The booking system's been playing up.
  gold: Have you booked this room?
  program: Have you actually booked this room?
  same: true
  why: same meaning, wording differs
- errand: bring me a coffee please / ok fair enough. just ask Sofia if she wants one then / and come back and tell me / that's all
  gold: 'Sofia wants a coffee: {coffee/Sofia}'
  program: Sofia said {coffee/Sofia} to “Do you want a coffee?”
  same: true
  why: same meaning, wording differs
- errand: can u ask sofai if she cn cover the front desk tmrw morning
  gold: Can you cover the front desk tomorrow morning?
  program: Do you cn cover the front desk tomorrow morning?
  same: false
  why: garbled 'Do you cn'
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Can you check with Aisha whether she got the email about the new holiday policy? If she didn't, come and tell me and I'll resend it.
  gold: Aisha didn't get the email about the new holiday policy
  program: Aisha did not get the email about the new holiday policy
  same: true
  why: same meaning, wording differs
- errand: Could you find out from Lena whether she's in tomorrow, and then tell me?
  gold: 'Lena is in tomorrow: {tomorrow/Lena}'
  program: 'Lena is in tomorrow: {answer/Lena}'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Can you go to the design lab and take a photo of the printer, then ask Maya if it's the one that keeps jamming?
  gold: Is this the printer that keeps jamming?
  program: Is it the one that keeps jamming?
  same: false
  why: '''it'' vague; printer not named'
- errand: Go along the south row of offices and ask whoever's there if they want to order lunch in. Then come back and give me the number.
  gold: '{count lunch = yes} want to order lunch in'
  program: '{count lunch = yes} of {count lunch} want to order lunch in'
  same: true
  why: same meaning, wording differs
- errand: The 3 o'clock's been moved to the boardroom. / Could you tell Priya and Marco? / Oh, and Daniel too. / That's everything.
  gold: The 3 o'clock meeting has moved to the boardroom
  program: The 3 o'clock has been moved to the boardroom
  same: true
  why: same meaning, wording differs
- errand: Have a look in meeting room 2; if anyone's in there, tell them the room is booked from 2 o'clock.
  gold: This room is booked from 2 o'clock
  program: The room is booked from 2 o'clock
  same: true
  why: same meaning, wording differs
- errand: ask ben if hes got a spare monitor cable n then see if the kitchen's got a first aid kit. tell me both when ur back
  gold: 'Ben has a spare monitor cable: {cable/Ben}. A first-aid kit in the kitchen: {kit/kitchen}'
  program: 'Ben has got a spare monitor cable: {cable/Ben}. First-aid kit in the kitchen: {kit/kitchen}'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Wei, Hannah and Jun if they've put in their holiday requests for August, and tell me how many said yes.
  gold: Have you put in your holiday request for August?
  program: Have you put in your holiday requests for August?
  same: true
  why: same meaning, wording differs
- errand: Would you ask Wei whether he'd like tea, coffee or just water? Then come back and tell me which.
  gold: Wei would like {drink/Wei}
  program: Wei would like {tea/Wei}
  same: true
  why: same meaning, wording differs
- errand: The 3 o'clock's been moved to the boardroom. / Could you tell Priya and Marco? / Oh, and Daniel too. / That's everything.
  gold: The 3 o'clock meeting has moved to the boardroom
  program: The 3 o'clock has been moved to the boardroom
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Before the 3 o'clock starts, find out whether Daniel wants tea or coffee and tell me, so I can put the kettle on.
  gold: Would you like tea or coffee before the 3 o'clock meeting?
  program: Do you want tea or coffee?
  same: true
  why: time is when to ask, question same
- errand: ask Priya if she wants her usual and if not ask her what she wants instead, tea or coffee
  gold: What would you like instead, tea or coffee?
  program: What she wants instead, tea or coffee?
  same: false
  why: garbled, third person to Priya
- errand: 'First Ben, then Lena: ask each of them whether they want fruit, crisps or chocolate for this afternoon, and come back and tell me what each said.'
  gold: '{each snack}'
  program: '{each fruit}'
  same: true
  why: same meaning, wording differs
- errand: ask ben if hes coming to the 3 oclock. if he is tell him its in the boardroom now, otherwise tell him i'll send him the notes
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: every office on the east side, is anyone in? let me know
  gold: Someone is in {which in = yes}; nobody in {which in = no}
  program: Someone is in {which person = yes}; nobody in {which person = no}
  same: true
  why: same meaning, wording differs
- errand: can u ask daniel if hes still ok to do the fire drill walkthrough tmrw
  gold: Are you still OK to do the fire drill walkthrough tomorrow?
  program: Are you still ok to do the fire drill walkthrough tomorrow?
  same: true
  why: same meaning, wording differs
- errand: Go round meeting rooms 3 and 4 and take a photo of each whiteboard, then go and ask Hannah if she wants them wiped.
  gold: Do you want the whiteboards wiped?
  program: Do you want you wiped?
  same: false
  why: garbled 'want you wiped'
- errand: Someone's borrowed the spare chairs for a meeting and not put them back. Could you check each meeting room for them and tell me which one they're in?
  gold: 'Spare chairs in: {which chairs = yes}'
  program: A chairs in {which chairs = yes}
  same: true
  why: ungrammatical but clear
- errand: Ask Sofia if she heard the fire drill this morning. If not, tell her it's happening again at 2.
  gold: The fire drill is happening again at 2 o'clock
  program: The fire drill is happening again at 2
  same: true
  why: same meaning, wording differs
- errand: Ask Lena if she's done with the laminator. If she has, tell her Ben's waiting to use it.
  gold: Ben is waiting to use the laminator
  program: Ben's waiting to use it
  same: true
  why: '''it'' clear after laminator question'
- errand: Ask the people in offices 10, 11 and 12 if they want a snack, fruit, crisps or chocolate, and tell me how many of each.
  gold: 'Would you like a snack: fruit, crisps or chocolate?'
  program: Do you want a snack, fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Wei. Lunch, yes or no? Come back and tell me.
  gold: 'Wei: {lunch/Wei}'
  program: Wei said {lunch/Wei} to “Lunch?”
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: I need a printer up on the north side. Check the robotics lab first, then the design lab, and tell me where there is one.
  gold: There is a printer in the robotics lab
  program: The printer is in the robotics lab
  same: true
  why: same meaning, wording differs
- errand: Check whether Priya wants tea or coffee. Then Aisha. Then Marco. Oh, skip Aisha, she's on leave. And tell me at the end.
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: cna you go to offce 13 and see if the new guy is there yet, lmk
  gold: 'Someone in office 13: {person/office 13}'
  program: 'Anyone in office 13: {person/office 13}'
  same: true
  why: same meaning, wording differs
- errand: ask Ben whether the 3 o'clock is still on. if he doesn't know, ask Hannah
  gold: Is the 3 o'clock meeting still on?
  program: Is the 3 o'clock still on?
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: Can you make the 3 o'clock meeting?
  program: Can you make the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Wei, Hannah and Jun if they've put in their holiday requests for August, and tell me how many said yes.
  gold: Have you put in your holiday request for August?
  program: Have you put in your holiday requests for August?
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Right, so first pop into the kitchen and check there's a first-aid kit. Then go and ask Marco whether he can make the 3 o'clock. After that come back and tell me both.
  gold: 'First-aid kit in the kitchen: {kit/kitchen}. Marco can make the 3 o''clock: {meeting/Marco}'
  program: 'First-aid kit in the kitchen: {kit/kitchen}. Marco can make the 3 o''clock: {answer/Marco}'
  same: true
  why: same meaning, wording differs
- errand: Could you go over to Daniel's office / tell him the 4 o'clock with the client has been pushed to Thursday / and ask him if Thursday at 10 works for him / if it doesn't, come back and tell me /
    that's all, ta
  gold: Thursday at 10 doesn't work for Daniel
  program: Daniel no
  same: false
  why: garbled 'Daniel no'
- errand: I need a printer up on the north side. Check the robotics lab first, then the design lab, and tell me where there is one.
  gold: There is a printer in the design lab
  program: The printer is in the design lab
  same: true
  why: same meaning, wording differs
- errand: Ask Sofia whether she wants tea or coffee, and Daniel too, then swing by the kitchen and check there's a first aid kit, then come back and tell me the drinks.
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: The fire drill is at 2 today, fyi. Can you ask Hannah and Jun whether they've got their fire warden vests? If either of them hasn't, tell them there are spares at reception.
  gold: Have you got your fire warden vest?
  program: Have you got your fire warden vests?
  same: true
  why: same meaning, wording differs
- errand: Look for Ben. He's usually in office 11 but he might be in the kitchen. When you find him, ask him if he's coming to the 3 o'clock.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Lena, Hannah and Ben if they've sorted their parking permits yet, and let me know who hasn't.
  gold: Have you sorted your parking permit yet?
  program: Have you sorted your parking permits yet?
  same: true
  why: same meaning, wording differs
- errand: I'm putting a sushi order in. Ask Hannah and Jun what they'd like - salmon, tuna or veggie - and tell me their answers when you're back.
  gold: 'What would you like from the sushi order: salmon, tuna or veggie?'
  program: 'What would you like: salmon, tuna or veggie?'
  same: false
  why: loses that it's for the sushi order
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Check whether the kitchen's empty; if it is, ask Ben if he wants to use it for his team huddle.
  gold: Do you want to use the kitchen for your team huddle?
  program: Do you want to use it for your team huddle?
  same: false
  why: '''it'' unresolvable; kitchen not named'
- errand: Aisha - lunch today, yes or no? ta
  gold: Do you want lunch today?
  program: Lunch today?
  same: true
  why: mirrors errand wording
- errand: Could you photograph the plant in office 6, and then ask Sofia if it needs watering?
  gold: Does the plant need watering?
  program: Does it need watering?
  same: false
  why: '''it'' unresolvable; plant not named'
- errand: Could you go over to Daniel's office / tell him the 4 o'clock with the client has been pushed to Thursday / and ask him if Thursday at 10 works for him / if it doesn't, come back and tell me /
    that's all, ta
  gold: Your 4 o'clock with the client has been moved to Thursday
  program: The 4 o'clock with the client has been pushed to Thursday
  same: true
  why: same meaning, wording differs
- errand: Go to each office off the east corridor, ask whoever's there whether they heard the fire drill announcement, and anyone who says no, tell them it's at 2 pm.
  gold: The fire drill is at 2 pm
  program: The fire drill announcement is at 2 pm
  same: false
  why: says the announcement, not the drill, is at 2
- errand: Hi robot! Hope you're charged up. It's Priya's birthday today, so could you go and ask her whether she'd like chocolate cake or carrot cake? Come back and let me know. Don't tell her it's for
    her birthday!
  gold: Priya would like {cake/Priya}
  program: Priya would like {chocolate/Priya}
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Would you mind finding out from Marco whether he wants a sandwich, a wrap or a salad from the deli? Let me know, I'm putting the order in at 12.
  gold: Marco would like {deli/Marco}
  program: Marco would like a {sandwich/Marco} from the deli
  same: true
  why: same meaning, wording differs
- errand: Summer party RSVPs are due tomorrow. Could you go round everyone in the building and find out if they're coming? Then tell me who can't make it.
  gold: 'Can''t make the summer party: {which party = no}'
  program: 'Are not coming: {which party = no}'
  same: true
  why: same meaning, wording differs
- errand: look in every office for anyone in / skip 13 and 14, no one works there / and at the end come back and tell me which ones are empty / that's all
  gold: 'Empty: {which in = no}'
  program: 'Empty: {which person = no}'
  same: true
  why: same meaning, wording differs
- errand: ask Wei and Sofia if they're coming to the 3 o'clock then come back and tell me who's coming
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Daniel wether he wants to present first or second at the 3 oclock.
  gold: Do you want to present first or second at the 3 o'clock meeting?
  program: Do you want to present first or second at the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Look in each store cupboard until you find the step ladder; when you find it, come back and tell me which cupboard it's in.
  gold: 'I could not find the step ladder. I left out store cupboard 3: it is locked, and I can''t open doors'
  program: 'I could not find the step ladder in store cupboard 1 or store cupboard 2. I left out store cupboard 3: it is locked, and I can''t open doors'
  same: true
  why: same, lists cupboards searched
- errand: Ask Lena if she can show a visitor round at 2. If she can't, ask Hannah. Whoever says yes, tell them to meet the visitor at reception.
  gold: Please meet the visitor at reception at 2
  program: Please meet the visitor at reception
  same: true
  why: time known from question
- errand: Ask everybody in the building whether they'd like a flu jab next week, and tell me how many said yes.
  gold: '{count flu = yes} of {count flu} said yes'
  program: '{count next = yes} of {count next} said yes'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Can you find out if Jun's finished with the design lab printer? He's been on it all morning lol. If he has, tell Maya she can use it now.
  gold: Have you finished with the printer?
  program: Have you finished with the design lab printer?
  same: true
  why: same meaning, wording differs
- errand: Secret Santa time! Ask Sofia, Lena and Ben whether they want the limit at £10 or £20, then let me know how the votes split.
  gold: Do you want the Secret Santa limit at £10 or £20?
  program: Do you want the limit at £ 10 or £ 20?
  same: true
  why: same meaning, wording differs
- errand: How many of Marco, Aisha and Priya fancy pizza for the team lunch on Friday? Let me know.
  gold: '{count pizza = yes} of {count pizza} fancy pizza for the team lunch'
  program: '{count friday = yes} of {count friday} fancy pizza for the team lunch on Friday'
  same: true
  why: same meaning, wording differs
- errand: It's Grace's birthday on Monday. Ask Wei, Sofia and Daniel whether they've signed her card yet.
  gold: Have you signed Grace's birthday card yet?
  program: Have you signed your card yet?
  same: false
  why: '''your card'' misstates whose card'
- errand: It's Grace's birthday on Monday. Ask Wei, Sofia and Daniel whether they've signed her card yet.
  gold: Have you signed Grace's birthday card yet?
  program: Have you signed your card yet?
  same: false
  why: '''your card'' misstates whose card'
- errand: Go to each office off the east corridor, ask whoever's there whether they heard the fire drill announcement, and anyone who says no, tell them it's at 2 pm.
  gold: The fire drill is at 2 pm
  program: The fire drill announcement is at 2 pm
  same: false
  why: says the announcement, not the drill, is at 2
- errand: Can you check with Priya whether she needs the projector for her meeting, yes or no, and then report back?
  gold: 'Priya needs the projector: {projector/Priya}'
  program: 'Priya needs the projector for her meeting: {meeting/Priya}'
  same: true
  why: same meaning, wording differs
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: Can you still make the meeting?
  program: Can you still make it?
  same: true
  why: same meaning, wording differs
- errand: go to the design lab / ask each of them whether they want fruit, crisps or chocolate / for anyone who says crisps, tell them the vending machine's been restocked / thats all ta
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Go to Wei, ask him if he's coming to lunch. If not, ask him if he wants us to bring something back for him. Then come back and tell me both answers.
  gold: 'Wei is not coming to lunch. Bring something back: {bring/Wei}'
  program: 'Wei is coming to lunch: {lunch/Wei}. Wei wants us to bring something back for him: {bring/Wei}'
  same: true
  why: same two answers
- errand: The fire drill is at 2 today, fyi. Can you ask Hannah and Jun whether they've got their fire warden vests? If either of them hasn't, tell them there are spares at reception.
  gold: Have you got your fire warden vest?
  program: Have you got your fire warden vests?
  same: true
  why: same meaning, wording differs
- errand: Check whether Priya wants tea or coffee. Then Aisha. Then Marco. Oh, skip Aisha, she's on leave. And tell me at the end.
  gold: '{each drink}'
  program: '{each tea}'
  same: true
  why: same meaning, wording differs
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: 'Can''t make it: {which meeting = no}'
  program: 'Can''t make it: {which answer = no}'
  same: true
  why: same meaning, wording differs
- errand: 'First the design lab: ask Jun and Maya if they want lunch. Then the robotics lab, is anyone in? Then back to me with everything.'
  gold: '{each lunch}; Anyone in the robotics lab: {person/robotics lab}'
  program: '{each lunch}. Anyone in the robotics lab: {person/robotics lab}'
  same: true
  why: same meaning, wording differs
- errand: Go round every office and ask whoever's in if they've done their fire safety e-learning. Come back and tell me how many haven't.
  gold: '{count elearning = no} haven''t done their fire safety e-learning'
  program: '{count e-learning = yes} of {count e-learning} haven''t'
  same: false
  why: counts yes but reports haven't
- errand: Ask the people in offices 10, 11 and 12 if they want a snack, fruit, crisps or chocolate, and tell me how many of each.
  gold: 'Would you like a snack: fruit, crisps or chocolate?'
  program: Do you want a snack, fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Please go to each office and ask whoever's there if they heard the fire drill; come back and tell me how many said no.
  gold: '{count drill = no} said no'
  program: '{count drill = no} of {count drill} said no'
  same: true
  why: same meaning, wording differs
- errand: ask Priya tea or coffee, come back and tell me, then go to Marco and ask him the same and come back again and tell me
  gold: Marco would like {drink/Marco}
  program: '{each tea}'
  same: true
  why: includes Marco's answer
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: '{count heating = up} want it up and {count heating = down} want it down'
  program: '{count up = up} up and {count up = down} down'
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha, Marco and Hannah whether they want fruit, crisps or chocolate, then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Ask Sofia whether she wants tea or coffee, and Daniel too, then swing by the kitchen and check there's a first aid kit, then come back and tell me the drinks.
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: 'Coming: {which meeting = yes}'
  program: 'Yes: {which answer = yes}'
  same: true
  why: same list of who said yes
- errand: ask priya if she's coming to the offsite next month - yes, no or maybe - and tell me
  gold: Are you coming to the offsite next month?
  program: 'Are you coming to the offsite next month: yes, no or maybe?'
  same: true
  why: same meaning, wording differs
- errand: Pop in to Lena and ask if she's seen a blue umbrella knocking about. If not, could you ask Ben as well?
  gold: Have you seen a blue umbrella?
  program: Have you seen a blue umbrella knocking about?
  same: true
  why: same meaning, wording differs
- errand: Ask Omar whether he wants to join the 3 o'clock meeting. Let me know what he says.
  gold: 'Omar: {meeting/Omar}'
  program: 'Omar wants to join the 3 o''clock meeting: {meeting/Omar}'
  same: true
  why: same meaning, wording differs
- errand: Ask Lena, Ben and Hannah if they're coming to Friday's drinks; anyone who is, tell them it's at the Red Lion now.
  gold: Friday's drinks are at the Red Lion now
  program: It's at the Red Lion now
  same: true
  why: same meaning, wording differs
- errand: Pop into meeting room 3 and check there's a first-aid kit in there, would you? / come back and tell me / oh, and the boardroom while you're at it / cheers
  gold: 'A first-aid kit in meeting room 3: {kit/meeting room 3}; in the boardroom: {kit/meeting room 4}'
  program: 'A first-aid kit in meeting room 3: {kit/meeting room 3}; A first-aid kit in meeting room 4: {kit/meeting room 4}'
  same: true
  why: meeting room 4 is the boardroom per hole
- errand: Ask everybody in the design studio whether they'd like tea or coffee and tell me the totals.
  gold: '{count drink = tea} tea and {count drink = coffee} coffee'
  program: '{count tea = tea} tea and {count tea = coffee} coffee'
  same: true
  why: same meaning, wording differs
- errand: Ask the people in offices 10, 11 and 12 if they want a snack, fruit, crisps or chocolate, and tell me how many of each.
  gold: '{count snack = fruit} fruit, {count snack = crisps} crisps and {count snack = chocolate} chocolate'
  program: '{count fruit = fruit} fruit and {count fruit = crisps} crisps and {count fruit = chocolate} chocolate'
  same: true
  why: same meaning, wording differs
- errand: So Aisha's organising the summer party. Could you ask her whether it's Friday the 12th or Saturday the 13th, and then tell Lena whichever she says? Lena's doing the invitations.
  gold: The summer party is on {date/Aisha}
  program: Aisha says {friday/Aisha}
  same: false
  why: omits summer party; Lena lacks context
- errand: take these printouts to Lena please / ah ok. then just tell her theyre ready in the print room / and come back / thats all
  gold: Your printouts are ready in the print room
  program: They're ready in the print room
  same: false
  why: '''they'' unresolvable for Lena'
- errand: Could you go see if Wei wants to grab a coffee after the 3 o'clock? Let me know, thanks!
  gold: Do you want to grab a coffee after the 3 o'clock meeting?
  program: Do you want to grab a coffee after the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Secret Santa time! Ask Sofia, Lena and Ben whether they want the limit at £10 or £20, then let me know how the votes split.
  gold: Do you want the Secret Santa limit at £10 or £20?
  program: Do you want the limit at £ 10 or £ 20?
  same: true
  why: same meaning, wording differs
- errand: is the toolbox still in the robot lab? if it is take a pic of it, if not come back and tell me
  gold: The toolbox is not in the robotics lab
  program: The toolbox is not in the robot lab
  same: true
  why: same meaning, wording differs
- errand: ask Ben whether the 3 o'clock is still on. if he doesn't know, ask Hannah
  gold: Is the 3 o'clock meeting still on?
  program: Is the 3 o'clock still on?
  same: true
  why: same meaning, wording differs
- errand: Ask Lena, Hannah and Ben if they've sorted their parking permits yet, and let me know who hasn't.
  gold: Have you sorted your parking permit yet?
  program: Have you sorted your parking permits yet?
  same: true
  why: same meaning, wording differs
- errand: Before the 3 o'clock starts, find out whether Daniel wants tea or coffee and tell me, so I can put the kettle on.
  gold: Daniel would like {drink/Daniel}
  program: Daniel would like {tea/Daniel}
  same: true
  why: same meaning, wording differs
- errand: go to the design lab and look for the printer / when you find it, take a photo / then ask Maya if it's still jamming / that's all
  gold: Is the printer still jamming?
  program: Is it still jamming?
  same: false
  why: '''it'' vague; printer not named'
- errand: Visit meeting room 3, then the design lab, then the robotics lab, and see if there's anyone in each. Report back.
  gold: Someone in {which person = yes}; nobody in {which person = no}
  program: Someone is in {which person = yes}; nobody in {which person = no}
  same: true
  why: same meaning, wording differs
- errand: Visit office 5 then office 6 then office 7 and ask each person if they're coming to the 3 o'clock, then tell me how many are.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: go into the server room and check the lights on the rack are all green / fair enough. can you ask Daniel if he's been in there today then / and let me know / done
  gold: Have you been in the server room today?
  program: Have you been in there today?
  same: false
  why: '''there'' unresolvable; server room not named'
- errand: Hey! Awesome job yesterday btw. Could you swing by Sofia's office and ask her if she's gotten the updated floor plan? If she hasn't, tell her it'll be emailed over this afternoon.
  gold: The updated floor plan will be emailed over this afternoon
  program: It'll be emailed over this afternoon
  same: true
  why: '''it'' clear after floor plan question'
- errand: lena - tea, coffee or hot chocolate? back to me with the answer
  gold: Lena would like {drink/Lena}
  program: Lena would like {tea/Lena}
  same: true
  why: same meaning, wording differs
- errand: Can you count how many people in the design lab want lunch?
  gold: '{count lunch = yes} of the {count lunch} in the design lab want lunch'
  program: '{count lunch = yes} of {count lunch} want lunch'
  same: true
  why: same meaning, wording differs
- errand: Ask Lena, Ben and Hannah if they're coming to Friday's drinks; anyone who is, tell them it's at the Red Lion now.
  gold: Friday's drinks are at the Red Lion now
  program: It's at the Red Lion now
  same: true
  why: same meaning, wording differs
- errand: Could you ask everyone in the design studio whether they'd like a standing desk or a normal one? For anyone who says standing, tell them to fill in the form on the intranet.
  gold: a standing desk
  program: standing desk
  same: true
  why: same meaning, wording differs
- errand: Can you check with Lena and Hannah whether they're driving to the offsite tomorrow, and come back and tell me who is?
  gold: 'Driving to the offsite: {which driving = yes}'
  program: 'Are driving to the offsite tomorrow: {which offsite = yes}'
  same: true
  why: same meaning, wording differs
- errand: The 3 o'clock's been moved to the boardroom. / Could you tell Priya and Marco? / Oh, and Daniel too. / That's everything.
  gold: The 3 o'clock meeting has moved to the boardroom
  program: The 3 o'clock has been moved to the boardroom
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: Can you make the 3 o'clock meeting?
  program: Can you make the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Maya if she's expecting a delivery, and if she is, tell her it's waiting at reception.
  gold: Your delivery is waiting at reception
  program: The delivery is waiting at reception
  same: true
  why: '''the delivery'' clear after question'
- errand: Ask Aisha if she wants tea or coffee. If she wants tea, ask whether she takes milk.
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: Tell Ben his visitor's waiting in reception. Thanks!
  gold: Your visitor is waiting in reception
  program: Your visitor's waiting in reception
  same: true
  why: same meaning, wording differs
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: Can you still make the meeting?
  program: Can you still make it?
  same: true
  why: same meaning, wording differs
- errand: Our visitor's train is running late, so she won't be here till 11. Could you ask Ben if he can meet her at the front door then?
  gold: Can you meet the visitor at the front door at 11?
  program: Can you meet you at the front door?
  same: false
  why: garbled 'meet you', drops 11
- errand: Could you look in each store cupboard for the step ladder and tell me where it is?
  gold: 'The step ladder is in {which ladder = yes}; I left out store cupboard 3: it is locked, and I can''t open doors'
  program: 'A ladder in {which ladder = yes}; I left out store cupboard 3: it is locked, and I can''t open doors'
  same: true
  why: ungrammatical but clear
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: So the 3 o'clock has moved to the boardroom. Could you tell Priya, Marco and Daniel? And ask each of them if they can still make it, and let me know who can't.
  gold: The 3 o'clock meeting has moved to the boardroom
  program: The 3 o'clock has moved to the boardroom
  same: true
  why: same meaning, wording differs
- errand: Ask Wei if he's free at 4. If not, ask whether half 4 works instead. Let me know.
  gold: Wei said {free/Wei} to 4 o'clock
  program: 'Wei is free at 4: {answer/Wei}'
  same: true
  why: same meaning, wording differs
- errand: Wei. Lunch, yes or no? Come back and tell me.
  gold: Are you coming to lunch?
  program: Lunch?
  same: true
  why: mirrors errand wording
- errand: Visit office 5 then office 6 then office 7 and ask each person if they're coming to the 3 o'clock, then tell me how many are.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha and Marco if they're coming to the 3 o'clock.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: ask Lena, Ben and Hannah if they want fruit, crisps or chocolate / sorry, not Ben, he's in a meeting, just Lena and Hannah / then come and tell me how many want fruit / that's it
  gold: '{count snack = fruit} want fruit'
  program: '{count fruit = fruit} of {count fruit} want fruit'
  same: true
  why: same meaning, wording differs
- errand: Go to Ben. Ask him if he's done the holiday rota, and whether he wants me to print it. Tell me both answers when you're back.
  gold: 'Holiday rota done: {rota/Ben}. Wants it printed: {print/Ben}'
  program: 'Ben has done the holiday rota: {rota/Ben}. Ben wants me to print it: {print/Ben}'
  same: false
  why: '''me'' makes the robot the printer'
- errand: Look for Ben. He's usually in office 11 but he might be in the kitchen. When you find him, ask him if he's coming to the 3 o'clock.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Sofia if she's coming to lunch and come back and tell me. If she is, remind me to book a table for two.
  gold: 'Sofia: {lunch/Sofia}'
  program: 'Sofia is coming to lunch: {lunch/Sofia}'
  same: true
  why: same meaning, wording differs
- errand: I'm putting a sushi order in. Ask Hannah and Jun what they'd like - salmon, tuna or veggie - and tell me their answers when you're back.
  gold: 'What would you like from the sushi order: salmon, tuna or veggie?'
  program: 'What would you like: salmon, tuna or veggie?'
  same: false
  why: loses that it's for the sushi order
- errand: Go to Wei, ask him if he's coming to lunch. If not, ask him if he wants us to bring something back for him. Then come back and tell me both answers.
  gold: 'Wei: {lunch/Wei} to lunch'
  program: 'Wei is coming to lunch: {lunch/Wei}'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: '{count snack = fruit} want fruit'
  program: '{count fruit = fruit} of {count fruit} want fruit'
  same: true
  why: same meaning, wording differs
- errand: Go and ask Aisha if the 3 o'clock is still on. Come back and tell me what she said, and if she said no, tell me to cancel the room.
  gold: Is the 3 o'clock meeting still on?
  program: Is the 3 o'clock still on?
  same: true
  why: same meaning, wording differs
- errand: First have a look whether anyone's in the print room, then ask Wei if his printing came out OK, and come back and tell me both.
  gold: 'Anyone in the print room: {person/print room}. Wei''s printing came out OK: {printing/Wei}'
  program: 'Anyone in the print room: {person/print room}. Wei said {came/Wei} to “Did your printing come out OK?”'
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Ben. Ask him if he'd rather meet on Tuesday or Wednesday, then come back and tell me.
  gold: Ben would rather meet on {day/Ben}
  program: Ben would like meet on {tuesday/Ben}
  same: true
  why: ungrammatical but clear
- errand: Which day suits Hannah for her appraisal, Monday, Wednesday or Friday? Go and ask her, then let me know.
  gold: Hannah would like her appraisal on {day/Hannah}
  program: Hannah would like {monday/Hannah}
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha, Marco and Hannah whether they want fruit, crisps or chocolate, then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Which day suits Hannah for her appraisal, Monday, Wednesday or Friday? Go and ask her, then let me know.
  gold: 'Which day suits you for your appraisal: Monday, Wednesday or Friday?'
  program: Which day suits you for your appraisal, Monday, Wednesday or Friday?
  same: true
  why: same meaning, wording differs
- errand: So yeah, the fridge is being cleared out at 4 today and anything left in it gets binned. Can you let Hannah know? And Ben.
  gold: The fridge is being cleared out at 4 today, and anything left in it gets binned
  program: Yeah, the fridge is being cleared out at 4 today and anything left in it gets binned
  same: true
  why: same meaning, wording differs
- errand: For every office, knock and ask if they want fruit, crisps or chocolate. Then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: It's in the boardroom
  program: The 3 o'clock is in the boardroom
  same: true
  why: same meaning, wording differs
- errand: Go and check whether Grace is in. Tell me.
  gold: 'Anyone in Grace''s office: {person/office 8}'
  program: 'Someone in Grace''s office: {person/office 8}'
  same: true
  why: same meaning, wording differs
- errand: Go round all the meeting rooms and ask anyone in there if they've actually booked it. The booking system's been playing up.
  gold: Have you booked this room?
  program: Have you actually booked this room?
  same: true
  why: same meaning, wording differs
- errand: Visit office 5 then office 6 then office 7 and ask each person if they're coming to the 3 o'clock, then tell me how many are.
  gold: '{count meeting = yes} of {count meeting} are coming'
  program: '{count answer = yes} of {count answer} are coming to the 3 o''clock'
  same: true
  why: same meaning, wording differs
- errand: Check whether Priya wants tea or coffee. Then Aisha. Then Marco. Oh, skip Aisha, she's on leave. And tell me at the end.
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: It's in the boardroom
  program: The 3 o'clock is in the boardroom
  same: true
  why: same meaning, wording differs
- errand: The heating is on 19 degrees at the moment. Could you ask Aisha and Marco if they're warm enough? Tell me what they say.
  gold: '{each warm}'
  program: '{each enough}'
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab if they can make the 3 o'clock / for everyone who says yes, tell them it's in the boardroom / then come back and tell me who's coming / done
  gold: Can you make the 3 o'clock meeting?
  program: Can you make the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Lena if she can show a visitor round at 2. If she can't, ask Hannah. Whoever says yes, tell them to meet the visitor at reception.
  gold: Please meet the visitor at reception at 2
  program: Please meet the visitor at reception
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: 'Seen the umbrella: {which umbrella = yes}'
  program: '{each seen}'
  same: true
  why: lists answers incl. who has seen it
- errand: Would you mind finding out from Marco whether he wants a sandwich, a wrap or a salad from the deli? Let me know, I'm putting the order in at 12.
  gold: Would you like a sandwich, a wrap or a salad from the deli?
  program: Do you want a sandwich, a wrap or a salad from the deli?
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Wei, Hannah and Jun if they've put in their holiday requests for August, and tell me how many said yes.
  gold: '{count holiday = yes} of {count holiday} said yes'
  program: '{count august = yes} of {count august} said yes'
  same: true
  why: same meaning, wording differs
- errand: Find out from Marco and Sofia whether they've sent in their expense claims, then come and tell me.
  gold: '{each expenses}'
  program: '{each claims}'
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha and Marco if they're coming to the 3 o'clock.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Hiya, could you check all the corridors for anyone hanging about and let me know?
  gold: Someone in {which person = yes}
  program: Someone is in {which person = yes}; nobody in {which person = no}
  same: true
  why: same, adds empty ones
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: go into the server room and check the lights on the rack are all green / fair enough. can you ask Daniel if he's been in there today then / and let me know / done
  gold: 'Daniel has been in the server room today: {server/Daniel}'
  program: Daniel said {answer/Daniel} to “Have you been in there today?”
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Go round both labs and ask whoever's there if they've seen my red notebook.
  gold: Have you seen a red notebook?
  program: Have you seen my red notebook?
  same: false
  why: '''my'' misattributes the notebook'
- errand: Could you go see if Wei wants to grab a coffee after the 3 o'clock? Let me know, thanks!
  gold: 'Wei: {coffee/Wei}'
  program: 'Wei wants to grab a coffee after the 3 o''clock: {coffee/Wei}'
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Ask Sofia whether she wants tea or coffee, and Daniel too, then swing by the kitchen and check there's a first aid kit, then come back and tell me the drinks.
  gold: '{each drink}'
  program: '{each tea}'
  same: true
  why: same meaning, wording differs
- errand: ask her if she wants tea or coffee / Hannah / and then come back and tell me / that's it
  gold: Hannah would like {drink/Hannah}
  program: Hannah would like {tea/Hannah}
  same: true
  why: same meaning, wording differs
- errand: Go round all the meeting rooms and ask anyone in there if they've actually booked it. The booking system's been playing up.
  gold: Have you booked this room?
  program: Have you actually booked this room?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha and Wei what they'd prefer for the team social - bowling, karaoke or an escape room. Tell me how the votes fall when you're back.
  gold: '{count social = bowling} for bowling, {count social = karaoke} for karaoke and {count social = an escape room} for an escape room'
  program: '{count bowling = bowling} bowling and {count bowling = karaoke} karaoke and {count bowling = escape room} escape room'
  same: true
  why: same meaning, wording differs
- errand: Ask Wei if he's happy to chair the 3 o'clock. Either way, come back and tell me.
  gold: Are you happy to chair the 3 o'clock meeting?
  program: Are you happy to chair the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: go to the robotcs lab and chek the robot arm is still ther. tell me
  gold: 'The robot arm in the robotics lab: {arm/robotics lab}'
  program: 'A robot arm in the robotics lab: {arm/robotics lab}'
  same: true
  why: same meaning, wording differs
- errand: Look in office 14 for anyone, and office 13 too, then let me know.
  gold: '{each person}'
  program: Someone is in {which person = yes}; nobody in {which person = no}
  same: true
  why: same who-is-in info
- errand: ask ben if hes coming to the 3 oclock. if he is tell him its in the boardroom now, otherwise tell him i'll send him the notes
  gold: You'll be sent the notes from the 3 o'clock meeting
  program: You'll be sent the notes
  same: true
  why: context clear after 3 o'clock question
- errand: Ask Hannah, Ben and Lena whether they'd prefer pizza or sushi on Friday. Come back and tell me the votes.
  gold: '{count food = pizza} for pizza and {count food = sushi} for sushi'
  program: '{count pizza = pizza} pizza and {count pizza = sushi} sushi'
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha, Marco and Hannah whether they want fruit, crisps or chocolate, then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Go to each office off the east corridor, ask whoever's there whether they heard the fire drill announcement, and anyone who says no, tell them it's at 2 pm.
  gold: The fire drill is at 2 pm
  program: The fire drill announcement is at 2 pm
  same: false
  why: says the announcement, not the drill, is at 2
- errand: 'Hannah''s got interviews this afternoon. Ask her which room she wants: meeting room 1, 2 or 3?'
  gold: 'Which room do you want for your interviews: meeting room 1, 2 or 3?'
  program: 'Which room do you want: meeting room 1, 2 or 3?'
  same: false
  why: drops 'for your interviews'
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: Would you like tea, coffee or nothing?
  program: Do you want tea, coffee or nothing?
  same: true
  why: same meaning, wording differs
- errand: So Aisha's organising the summer party. Could you ask her whether it's Friday the 12th or Saturday the 13th, and then tell Lena whichever she says? Lena's doing the invitations.
  gold: Is the summer party on Friday the 12th or Saturday the 13th?
  program: Is it Friday the 12th or Saturday the 13th?
  same: false
  why: '''it'' unresolvable; summer party not named'
- errand: ask her if she wants tea or coffee / Hannah / and then come back and tell me / that's it
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Visit office 5 then office 6 then office 7 and ask each person if they're coming to the 3 o'clock, then tell me how many are.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Wei if he's free at 4. If not, ask whether half 4 works instead. Let me know.
  gold: 'Wei is not free at 4. Half 4 instead: {instead/Wei}'
  program: Wei is not free at 4; Wei said {instead/Wei} to “Does half 4 work instead?”
  same: true
  why: same meaning, wording differs
- errand: Could you see whether there's anyone in each of the meeting rooms? I want to book one.
  gold: 'Empty: {which person = no}'
  program: Someone in {which person = yes}; nobody in {which person = no}
  same: true
  why: same empty rooms info
- errand: hiya, could you go to Aisha's office for me / ask her if she's coming to lunch today / then pop back and let me know what she said / cheers, that's all
  gold: Aisha said {lunch/Aisha}
  program: Aisha said {lunch/Aisha} to “Are you coming to lunch today?”
  same: true
  why: same meaning, wording differs
- errand: Daniel's visitor has arrived. Go and tell him she's waiting on the sofa in the lobby, then come straight back here.
  gold: Your visitor has arrived and is waiting on the sofa in the lobby
  program: Your visitor is waiting on the sofa in the lobby
  same: true
  why: same meaning, wording differs
- errand: The heating's on the blink again. Ask whoever's in each office on the south row whether they want it turned up or down, then tell me the tally.
  gold: Do you want the heating turned up or down?
  program: Do you want it turned up or down?
  same: false
  why: '''it'' unresolvable; heating not named'
- errand: Ask Aisha if she's got the keys to the bike shed / sorry, not Aisha, I meant Sofia / come back and tell me what she says / ta
  gold: 'Sofia has the keys to the bike shed: {keys/Sofia}'
  program: Sofia said {shed/Sofia} to “Have you got the keys to the bike shed?”
  same: true
  why: same meaning, wording differs
- errand: Go round both labs and ask whoever's there if they've seen my red notebook.
  gold: Have you seen a red notebook?
  program: Have you seen my red notebook?
  same: false
  why: '''my'' misattributes the notebook'
- errand: ask Priya tea or coffee, come back and tell me, then go to Marco and ask him the same and come back again and tell me
  gold: Priya would like {drink/Priya}
  program: Priya would like {tea/Priya}
  same: true
  why: same meaning, wording differs
- errand: Right, so first pop into the kitchen and check there's a first-aid kit. Then go and ask Marco whether he can make the 3 o'clock. After that come back and tell me both.
  gold: Can you make the 3 o'clock meeting?
  program: Can you make the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Ask Priya and Aisha if they want to sit at table 1 or table 2 at the awards dinner, and tell me what they pick.
  gold: '{each seat}'
  program: '{each table}'
  same: true
  why: same meaning, wording differs
- errand: hey quick one, can u ask Lena if she's still ok to do the fire warden training on thurs? thx
  gold: Are you still OK to do the fire warden training on Thursday?
  program: Are you still ok to do the fire warden training on Thursday?
  same: true
  why: same meaning, wording differs
- errand: Ask Lena, Hannah and Ben if they've sorted their parking permits yet, and let me know who hasn't.
  gold: 'No parking permit yet: {which permit = no}'
  program: 'Have not sorted their parking permits yet: {which yet = no}'
  same: true
  why: same meaning, wording differs
- errand: I need a printer up on the north side. Check the robotics lab first, then the design lab, and tell me where there is one.
  gold: I could not find a printer in the robotics lab or the design lab
  program: I could not find the printer in the robotics lab or the design lab
  same: true
  why: same meaning, wording differs
- errand: Ask Hannah whether she'd like her new chair in black or grey. If it's grey, tell her that'll take an extra week.
  gold: A grey chair will take an extra week
  program: That'll take an extra week
  same: true
  why: '''that'' clear after grey answer'
- errand: Go to Priya's office. / Ask her if she can make the 3 o'clock. / Then come back and tell me what she said. / That's all.
  gold: Priya said {meeting/Priya}
  program: Priya said {answer/Priya} to “Can you make the 3 o'clock?”
  same: true
  why: same meaning, wording differs
- errand: Go round all the meeting rooms and ask anyone in there if they've actually booked it. The booking system's been playing up.
  gold: Have you booked this room?
  program: Have you actually booked this room?
  same: true
  why: same meaning, wording differs
- errand: Go to each office off the east corridor, ask whoever's there whether they heard the fire drill announcement, and anyone who says no, tell them it's at 2 pm.
  gold: The fire drill is at 2 pm
  program: The fire drill announcement is at 2 pm
  same: false
  why: says the announcement, not the drill, is at 2
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Could you ask everyone in the design studio whether they'd like a standing desk or a normal one? For anyone who says standing, tell them to fill in the form on the intranet.
  gold: a standing desk
  program: standing desk
  same: true
  why: same meaning, wording differs
- errand: I've lost my umbrella (blue, with white spots). Could you go round the offices on the west side and ask whoever's in if they've seen it? Tell me if anyone has.
  gold: Have you seen a blue umbrella with white spots?
  program: Have you seen it?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Ask Priya, Aisha and Marco if they're coming to the 3 o'clock.
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Doing a tea run in 10 mins. Go round all the offices and ask who wants tea, coffee or nothing, then come back and tell me how many of each.
  gold: '{count drink = tea} tea, {count drink = coffee} coffee and {count drink = nothing} nothing'
  program: '{count tea = tea} tea and {count tea = coffee} coffee and {count tea = nothing} nothing'
  same: true
  why: same meaning, wording differs
- errand: Ask Priya, Aisha, Marco and Hannah whether they want fruit, crisps or chocolate, then tell me how many want fruit.
  gold: Would you like fruit, crisps or chocolate?
  program: Do you want fruit, crisps or chocolate?
  same: true
  why: same meaning, wording differs
- errand: Go to every office east of the lobby and ask whoever's there if they'd like a new mouse mat. I need a count.
  gold: '{count mousemat = yes} would like a new mouse mat'
  program: '{count mat = yes} of {count mat} would like a new mouse mat'
  same: true
  why: same meaning, wording differs
- errand: ask Wei and Sofia if they're coming to the 3 o'clock then come back and tell me who's coming
  gold: 'Coming to the 3 o''clock: {which meeting = yes}'
  program: 'Are coming to the 3 o''clock: {which answer = yes}'
  same: true
  why: same meaning, wording differs
- errand: ask Wei and Sofia if they're coming to the 3 o'clock then come back and tell me who's coming
  gold: Are you coming to the 3 o'clock meeting?
  program: Are you coming to the 3 o'clock?
  same: true
  why: same meaning, wording differs
- errand: Omar's meant to be back from leave today - can you see if he's at his desk and tell me?
  gold: 'Someone at Omar''s desk: {person/office 9}'
  program: 'Someone in Omar''s office: {person/office 9}'
  same: true
  why: same meaning, wording differs
- errand: Could you ask Wei, sorry, I mean Sofia, whether she's booked the boardroom for Friday's client visit? If she hasn't, tell her not to worry, Hannah will sort it.
  gold: Don't worry, Hannah will sort it
  program: Not to worry, Hannah will sort it
  same: true
  why: same meaning, wording differs
- errand: find out from Jun if he'd prefer tuesday or thursday for the design review
  gold: Would you prefer Tuesday or Thursday for the design review?
  program: Would you prefer tuesday or thursday for the design review?
  same: true
  why: same meaning, wording differs
- errand: Hi! Would you mind asking Marco whether he's finished with the step ladder? The heating's on 19 at the moment, by the way, so it's a bit chilly in the corridors.
  gold: Have you finished with the step ladder?
  program: Are you finished with the step ladder?
  same: true
  why: same meaning, wording differs
- errand: Someone said the coffee machine got taken away for repair. Is it still in the kitchen?
  gold: The coffee machine is not in the kitchen
  program: There is no coffee machine in the kitchen
  same: true
  why: same meaning, wording differs
- errand: I'm putting a sushi order in. Ask Hannah and Jun what they'd like - salmon, tuna or veggie - and tell me their answers when you're back.
  gold: '{each sushi}'
  program: '{each salmon}'
  same: true
  why: same meaning, wording differs
