# Word pairs adjudged by a person who had not seen the builder (benchmarks/adjudication.py); 2026-12-24, second round.
- errand: Check with Marco whether he's taking the company car tomorrow; if he isn't, tell him Aisha would like to borrow it.
  gold: Aisha would like to borrow the company car tomorrow
  program: Aisha would like to borrow the company car
  same: true
  why: time clear from preceding question
- errand: Knock on each office along the west corridor and ask whoever answers if they'd sign up for a first-aid course. Tell me how many would.
  gold: '{count course = yes} would sign up.'
  program: '{count course = yes} of {count course} would sign up for a first-aid course'
  same: true
  why: count plus total
- errand: Someone's lost a blue umbrella. Go round every office and ask if it's theirs, then come back and tell me which office said yes.
  gold: The blue umbrella belongs to someone in {which umbrella = yes}
  program: 'The blue umbrella is theirs: {which theirs = yes}'
  same: true
  why: same offices reported
- errand: Good morning! We've got the quarterly review in the boardroom this afternoon and I'm trying to get numbers together. Could you go and ask Marco and Daniel whether they're coming to the 3 o'clock,
    and then come back and let me know what each of them said? Thank you so much.
  gold: '{each coming}.'
  program: '{each answer}'
  same: true
  why: each answer listed
- errand: Check all the store cupboards for the step ladder and tell me where it is.
  gold: The step ladder is in {which ladder = yes}.
  program: 'A ladder in {which ladder = yes}; I left out store cupboard 3: it is locked, and I can''t open doors'
  same: false
  why: adds fixed locked-cupboard claim
- errand: Check with Aisha whether she got her parcel. If not, tell her it's at the front desk. Either way, come back and tell me what she said.
  gold: Aisha says {parcel/Aisha}.
  program: 'Aisha got her parcel: {parcel/Aisha}'
  same: true
  why: reports her answer
- errand: Check with Aisha whether she got her parcel. If not, tell her it's at the front desk. Either way, come back and tell me what she said.
  gold: Your parcel is at the front desk.
  program: The parcel is at the front desk
  same: true
  why: same message
- errand: Ask Aisha whether she's ordered the new chairs. If she has, ask if she wants them in meeting room 1 or meeting room 3. Either way, come back and tell me.
  gold: Aisha has ordered the new chairs and wants them in {room/Aisha}
  program: Aisha has ordered the new chairs; Aisha would like the new chairs in {meeting/Aisha}
  same: true
  why: same report
- errand: Take a photo of the shredder in the print room and then go and ask Daniel if that's the one he said was broken.
  gold: Is the shredder in the print room the one you said was broken?
  program: Is that the one you said was broken?
  same: false
  why: loses which shredder
- errand: Go to meeting room 2 and tell whoever's in there that they need to wrap up, the room's booked from 11.
  gold: 'Please wrap up: this room is booked from 11.'
  program: You need to wrap up, the room's booked from 11
  same: true
  why: same message
- errand: Go and tell Daniel the courier's here with his package, then ask him whether reception should sign for it.
  gold: Should reception sign for it?
  program: Should reception sign for the package?
  same: true
  why: same question
- errand: Ask Aisha whether she's ordered the new chairs. If she has, ask if she wants them in meeting room 1 or meeting room 3. Either way, come back and tell me.
  gold: Do you want them in meeting room 1 or meeting room 3?
  program: Do you want the new chairs in meeting room 1 or meeting room 3?
  same: true
  why: same question
