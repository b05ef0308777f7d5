# Word pairs adjudged by a person who had not seen the builder (benchmarks/adjudication.py); 2026-12-24.
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: ask Priya if she wants tea or coffee / then come back and tell me / and ask Marco too / oh and Ben as well / that's all thanks
  gold: Priya would like {drink/Priya}, Marco {drink/Marco} and Ben {drink/Ben}
  program: Priya would like {tea/Priya}; Marco would like {tea/Marco}; Ben would like {tea/Ben}
  same: true
  why: same meaning, wording differs
- errand: Ask Hannah if she's got the keys to the robotics lab; if yes, come back and tell me; if no, ask Lena.
  gold: Hannah has the keys to the robotics lab
  program: Hannah has got the keys to the robotics lab
  same: true
  why: same meaning, wording differs
- errand: What's Ben's answer on the 5k this Sunday, is he doing it? Ask him and tell me.
  gold: Are you doing the 5k this Sunday?
  program: What's Ben's answer on the 5k this Sunday, are you doing it?
  same: false
  why: garbled, third person to Ben
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Ask Wei if he'd like a croissant. If he would, tell him to grab one from reception before 10.
  gold: Grab one from reception before 10
  program: Please grab one from reception before 10
  same: true
  why: same meaning, wording differs
- errand: 'Ask Marco which day suits him for the review: Monday, Tuesday or Wednesday? Tell me what he picks.'
  gold: Marco picks {review/Marco}
  program: Marco would like {monday/Marco}
  same: true
  why: same meaning, wording differs
- errand: Ask Leo whether he's finished the mock-ups for the website. If he says no, tell him the client wants them by Friday.
  gold: The client wants the mock-ups by Friday
  program: The client wants them by Friday
  same: true
  why: '''them'' clear after mock-ups question'
- errand: Tell Priya, Aisha and Marco that the west corridor is being mopped at 6, so keep their bags off the floor.
  gold: The west corridor is being mopped at 6, so please keep your bags off the floor
  program: The west corridor is being mopped at 6, so keep your bags off the floor
  same: true
  why: same meaning, wording differs
- errand: Could you go to the design lab and tell Maya the printer in there is out of toner? She was asking earlier.
  gold: The printer in the design lab is out of toner
  program: The printer in there is out of toner
  same: false
  why: '''in there'' leaves place unclear'
- errand: We've got auditors in on Wednesday, so everyone needs a clear desk. Could you let Hannah know?
  gold: We've got auditors in on Wednesday, so please clear your desk
  program: We've got auditors in on Wednesday, so everyone needs a clear desk
  same: true
  why: same message
- errand: What's Ben's answer on the 5k this Sunday, is he doing it? Ask him and tell me.
  gold: 'Ben is doing the 5k: {5k/Ben}'
  program: Ben said {doing/Ben} to “What's Ben's answer on the 5k this Sunday, are you doing it?”
  same: false
  why: garbled quoted question
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: I'm doing the tea round in a bit / can you ask Priya, Aisha and Wei whether they want tea or coffee / then come back and tell me how many teas and how many coffees / that's all
  gold: '{count drink = tea} tea and {count drink = coffee} coffee'
  program: '{count tea = yes} teas and {count tea = coffee} coffee'
  same: false
  why: counts 'yes' instead of tea
- errand: Ask Aisha if she fancies a brew. If she does, tell her the kettle's just boiled.
  gold: The kettle has just boiled
  program: The kettle's just boiled
  same: true
  why: same meaning, wording differs
- errand: Ask Lena if the heating's too high for her. It's on 23 right now, which feels like a lot.
  gold: Is the heating too high for you?
  program: The heating's too high for you?
  same: true
  why: statement-question, same ask
- errand: Find out from Priya which day's best for her leaving lunch — Tuesday, Wednesday, Thursday or Friday — and let me know.
  gold: 'Priya''s best day for her leaving lunch: {day/Priya}'
  program: Priya would like {tuesday/Priya}
  same: true
  why: same meaning, wording differs
- errand: 'I want numbers: ask Lena, Hannah and Ben if they''ll do the charity bake sale, and tell me how many are in.'
  gold: '{count bake = yes} of {count bake} will do the bake sale'
  program: '{count sale = yes} of {count sale} are in'
  same: true
  why: '''are in'' is what errand asks'
- errand: can you ask ben if he got the email about the car park, if not tell him its closed on friday
  gold: The car park is closed on Friday
  program: The car park has closed on friday
  same: false
  why: '''has closed'' misstates timing'
- errand: ask priya if shes in the office on wed n let me know
  gold: Are you in the office on Wednesday?
  program: Are you in the office on wed?
  same: true
  why: '''wed'' abbreviation only'
- errand: 'Quick one: is somebody in store cupboard 2? I heard a noise.'
  gold: Somebody is in store cupboard 2
  program: Someone is in store cupboard 2
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab whether they're coming to the christmas party, tell me how many said yes
  gold: '{count party = yes} said yes'
  program: '{count party = yes} of {count party} said yes'
  same: true
  why: same count, adds total
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: The blue umbrella belongs to someone in {which umbrella = yes}
  program: 'It''s theirs: {which theirs = yes}'
  same: true
  why: same offices that said yes
- errand: Take a photo of the shredder in the print room and then go and ask Daniel if that's the one he said was broken.
  gold: Is the shredder in the print room the one you said was broken?
  program: Was that's the one he said broken?
  same: false
  why: garbled question
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Ask Aisha whether she's ordered the new chairs. If she has, ask if she wants them in meeting room 1 or meeting room 3. Either way, come back and tell me.
  gold: Aisha has not ordered the new chairs
  program: 'Aisha has ordered the new chairs: {chairs/Aisha}'
  same: true
  why: same answer reported
- errand: Priya - pizza, sushi or sandwiches for the team lunch? go ask her pls
  gold: Would you like pizza, sushi or sandwiches for the team lunch?
  program: Pizza, sushi or sandwiches for the team lunch?
  same: true
  why: same meaning, wording differs
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Tell Priya, Aisha and Marco that the west corridor is being mopped at 6, so keep their bags off the floor.
  gold: The west corridor is being mopped at 6, so please keep your bags off the floor
  program: The west corridor is being mopped at 6, so keep your bags off the floor
  same: true
  why: same meaning, wording differs
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: I'm doing the tea round in a bit / can you ask Priya, Aisha and Wei whether they want tea or coffee / then come back and tell me how many teas and how many coffees / that's all
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: How many of Priya, Wei and Daniel want lunch ordered in today? Ask them and come back with a number.
  gold: '{count lunch = yes} of {count lunch} want lunch ordered in'
  program: '{count ordered = yes} of {count ordered} want lunch ordered in today'
  same: true
  why: same meaning, wording differs
- errand: please ask aisha if she would like to be fire warden for this floor, if she says yes tell her thanks and that the training is on monday
  gold: Thanks! The training is on Monday
  program: Thanks and that the training is on monday
  same: false
  why: garbled 'and that'
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Go to the design lab and ask each person there if they're done with the big printer. Let me know who isn't.
  gold: 'Not done with the printer: {which printer = no}'
  program: 'Are not done with the big printer: {which printer = no}'
  same: true
  why: same meaning, wording differs
- errand: Go and tell Daniel the courier's here with his package, then ask him whether reception should sign for it.
  gold: The courier is here with your package
  program: The courier's here with your package
  same: true
  why: same meaning, wording differs
- errand: ask Priya if she wants tea or coffee / then come back and tell me / and ask Marco too / oh and Ben as well / that's all thanks
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: I'm doing the tea round in a bit / can you ask Priya, Aisha and Wei whether they want tea or coffee / then come back and tell me how many teas and how many coffees / that's all
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: ask everyone in the design lab whether they're coming to the christmas party, tell me how many said yes
  gold: Are you coming to the Christmas party?
  program: Are you coming to the christmas party?
  same: true
  why: same meaning, wording differs
- errand: Go and ask Wei which slot he'd rather have, 10 o'clock or 2 o'clock, and then come back and tell me.
  gold: Wei would rather have the {slot/Wei} slot
  program: Wei would like {slot/Wei}
  same: true
  why: same meaning, wording differs
- errand: can u go round all the offices on the west side and check if anyone's in / leave out office 2, Tom's on holiday / then come back and tell me which ones are empty / that's it
  gold: 'Empty: {which in = no}'
  program: 'Empty: {which person = no}'
  same: true
  why: same meaning, wording differs
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Find out if Omar's in. If he's not, tell Aisha that Omar's off today.
  gold: Omar is off today
  program: Omar's off today
  same: true
  why: same meaning, wording differs
- errand: Check the kitchen, the lobby and the design lab for a first-aid kit / and come back and tell me how many you found / oh and which ones were missing one / that's it
  gold: 'I found {count kit = yes} first-aid kits; Missing from: {which kit = no}'
  program: '{count kit = yes} of the {count kit} labs have a first-aid kit'
  same: false
  why: omits which missing; calls rooms labs
- errand: every store cupboard, look for the spare chairs / and then come back and tell me where they are / that's it
  gold: 'The spare chairs are in {which chairs = yes}; I left out store cupboard 3: it is locked, and I can''t open doors'
  program: A chairs in {which chairs = yes}
  same: false
  why: omits skipped locked cupboard
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: ask everyone in the design lab whether they're coming to the christmas party, tell me how many said yes
  gold: Are you coming to the Christmas party?
  program: Are you coming to the christmas party?
  same: true
  why: same meaning, wording differs
- errand: So, um, the wifi on the east side keeps dropping out. Can you ask Sofia whether hers has been OK today?
  gold: Has your wifi been OK today?
  program: Has hers been OK today?
  same: false
  why: garbled 'hers', wifi not named
- errand: go to every meeting room and ask whoever is in there if they booked it, then tell me how many did
  gold: '{count booked = yes} of the {count booked} meeting rooms were booked by whoever is in'
  program: '{count booked = yes} of {count booked} booked it'
  same: true
  why: same meaning, wording differs
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: Check with Marco whether he's taking the company car tomorrow; if he isn't, tell him Aisha would like to borrow it.
  gold: Aisha would like to borrow the company car tomorrow
  program: Aisha would like to borrow it
  same: true
  why: '''it'' clear after car question'
- errand: Ask Aisha whether she's ordered the new chairs. If she has, ask if she wants them in meeting room 1 or meeting room 3. Either way, come back and tell me.
  gold: Aisha has ordered the new chairs and wants them in {room/Aisha}
  program: Aisha has ordered the new chairs; Aisha would like them in {meeting/Aisha}
  same: true
  why: same meaning, wording differs
- errand: Tea round! Ask Wei, Sofia and Daniel tea or coffee and tell me how many of each.
  gold: '{count drink = tea} tea and {count drink = coffee} coffee'
  program: '{count tea = tea} tea and {count tea = coffee} coffee'
  same: true
  why: same meaning, wording differs
- errand: Ask Wei, Lena and Marco whether they want a coffee from the new machine, and tell me how many want one.
  gold: '{count coffee = yes} of {count coffee} want one'
  program: '{count machine = yes} of {count machine} want one'
  same: true
  why: same meaning, wording differs
- errand: I'm doing the tea round in a bit / can you ask Priya, Aisha and Wei whether they want tea or coffee / then come back and tell me how many teas and how many coffees / that's all
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: ask Priya whether she can jump on a call with the Leeds office at half ten
  gold: Can you jump on a call with the Leeds office at half past ten?
  program: Can you jump on a call with the Leeds office at half ten?
  same: true
  why: same meaning, wording differs
- errand: ask Priya if she wants tea or coffee / then come back and tell me / and ask Marco too / oh and Ben as well / that's all thanks
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: ask priya if shes in the office on wed n let me know
  gold: 'Priya is in the office on Wednesday: {wednesday/Priya}'
  program: 'Priya is in the office on wed: {wed/Priya}'
  same: true
  why: '''wed'' abbreviation only'
- errand: ask everyone in the design lab whether they're coming to the christmas party, tell me how many said yes
  gold: Are you coming to the Christmas party?
  program: Are you coming to the christmas party?
  same: true
  why: same meaning, wording differs
- errand: ask Priya if she wants tea or coffee / then come back and tell me / and ask Marco too / oh and Ben as well / that's all thanks
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same meaning, wording differs
- errand: Find out from Priya which day's best for her leaving lunch — Tuesday, Wednesday, Thursday or Friday — and let me know.
  gold: 'Which day is best for your leaving lunch: Tuesday, Wednesday, Thursday or Friday?'
  program: 'Which day''s best for your leaving lunch: Tuesday, Wednesday, Thursday or Friday?'
  same: true
  why: same meaning, wording differs
- errand: Go ask Hannah whether she's done the holiday rota yet and report back.
  gold: 'Hannah has done the holiday rota: {rota/Hannah}'
  program: 'Hannah has done the holiday rota yet: {yet/Hannah}'
  same: true
  why: ungrammatical but clear
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: Is the blue umbrella yours?
  program: Is it yours?
  same: false
  why: '''it'' unresolvable; umbrella not named'
- errand: go to Aisha's office / ask her if she wants to come to lunch / if she doesn't, ask her if we should bring her something back / then come back / that's all
  gold: Should we bring you something back?
  program: Should we bring your something back?
  same: false
  why: garbled 'your something'
- errand: Ask Aisha whether she's ordered the new chairs. If she has, ask if she wants them in meeting room 1 or meeting room 3. Either way, come back and tell me.
  gold: Do you want them in meeting room 1 or meeting room 3?
  program: Do you want you in meeting room 1 or meeting room 3?
  same: false
  why: garbled 'want you'
- errand: Tell Priya, Aisha and Marco that the west corridor is being mopped at 6, so keep their bags off the floor.
  gold: The west corridor is being mopped at 6, so please keep your bags off the floor
  program: The west corridor is being mopped at 6, so keep your bags off the floor
  same: true
  why: same meaning, wording differs
