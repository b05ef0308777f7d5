# Word pairs adjudged by a person who had not seen the builder (benchmarks/adjudication.py); 2026-12-24, third round.
- errand: Go round Marco, Aisha, Tom and Priya in that order and count how many want a sandwich from the lunch run.
  gold: '{count lunch = yes} want a sandwich.'
  program: '{count run = yes} of {count run} want a sandwich from the lunch run'
  same: true
  why: same count, extra context
- errand: erm, would you be able to go and ask Hannah whether she's got the minutes from this morning's meeting? cheers
  gold: Have you got the minutes from this morning's meeting?
  program: Have you got the minutes from this morning is meeting?
  same: false
  why: 'garbled: ''this morning is meeting'''
- errand: 'Ask Priya two things: does she want tea or coffee, and is she coming to the 3 o''clock. Report back.'
  gold: Would you like tea or coffee?
  program: Do you want tea or coffee?
  same: true
  why: same question, wording
- errand: go into the server room and check the lights on the rack are all green / fair enough. can you ask Daniel if he's been in there today then / and let me know / done
  gold: 'Daniel has been in the server room today: {server/Daniel}'
  program: Daniel said {room/Daniel} to “Have you been in the server room today?”
  same: true
  why: same answer reported
- errand: Would you mind checking with Priya whether she still needs the boardroom at 2? If she doesn't, tell her I'll give it to the interview panel.
  gold: Then the boardroom at 2 will go to the interview panel
  program: 'A message for you: “I''ll give the boardroom to the interview panel.”'
  same: true
  why: quoted message; slot clear from context
- errand: Is the step ladder still in store cupboard 1?
  gold: 'Step ladder in store cupboard 1: {ladder/store cupboard 1}.'
  program: There is a ladder in store cupboard 1; There is no ladder in store cupboard 1 {ladder/store cupboard 1}
  same: true
  why: same presence check
- errand: ask the design lab lot if they want to join the fire drill walkthrough, and tell the ones who say yes to meet at reception at 2
  gold: Please meet at reception at 2.
  program: Please meet at reception at 2
  same: true
  why: identical
- errand: Find out how many of Priya, Aisha, Marco and Wei would like a cuppa, and come and tell me the number.
  gold: '{count cuppa = yes} would like a cuppa.'
  program: '{count cuppa = yes} of {count cuppa} would like a cuppa'
  same: true
  why: same count, adds total
- errand: Um, hi, so I was wondering if you could, like, go find out from Lena whether she's actually coming to the three o'clock or not, and get back to me? She never answers her messages. Thanks a bunch!
  gold: Lena says {three o'clock/Lena}.
  program: 'Lena is actually coming to the 3 o''clock: {actually/Lena}'
  same: true
  why: same answer reported
- errand: 'Three things, in this order: take a photo of the whiteboard in meeting room 2, ask Daniel if he wants what''s on it kept, and then tell me what he said.'
  gold: Do you want what's on the whiteboard in meeting room 2 kept?
  program: Do you want what is on the whiteboard in meeting room 2 kept?
  same: true
  why: same question, wording
- errand: ask the design lab lot if they want to join the fire drill walkthrough, and tell the ones who say yes to meet at reception at 2
  gold: Please meet at reception at 2.
  program: Please meet at reception at 2
  same: true
  why: identical
- errand: How many of the meeting rooms actually have a whiteboard? Go and look.
  gold: '{count whiteboard = yes} of the meeting rooms have a whiteboard.'
  program: '{count whiteboard = yes} of the {count whiteboard} meeting rooms have a whiteboard'
  same: true
  why: same count, adds total
- errand: 'Ask Priya two things: does she want tea or coffee, and is she coming to the 3 o''clock. Report back.'
  gold: Priya would like {drink/Priya}, and to the 3 o'clock she said {3 o'clock/Priya}.
  program: 'Priya would like {tea/Priya}. Priya is coming to the 3 o''clock: {answer/Priya}'
  same: true
  why: both answers reported
- errand: Is Daniel at his desk? Have a look and let me know.
  gold: 'Someone in Daniel''s office: {person/office 7}'
  program: Someone is in Daniel's office; Nobody is in Daniel's office {person/office 7}
  same: true
  why: same report, yes/no form
- errand: take these printouts to Lena please / ah ok. then just tell her theyre ready in the print room / and come back / thats all
  gold: Your printouts are ready in the print room
  program: The printouts are ready in the print room
  same: true
  why: same message
- errand: Um, hi, so I was wondering if you could, like, go find out from Lena whether she's actually coming to the three o'clock or not, and get back to me? She never answers her messages. Thanks a bunch!
  gold: Are you coming to the three o'clock?
  program: Are you actually coming to the 3 o'clock?
  same: true
  why: same question
- errand: ask the design lab lot if they want to join the fire drill walkthrough, and tell the ones who say yes to meet at reception at 2
  gold: Please meet at reception at 2.
  program: Please meet at reception at 2
  same: true
  why: identical
- errand: Would you mind popping along to Hannah's office and letting her know the fire drill has been moved to Thursday? Cheers.
  gold: The fire drill has been moved to Thursday.
  program: The fire drill has been moved to Thursday
  same: true
  why: identical
- errand: Is Daniel at his desk? I don't want to walk all the way over there for nothing.
  gold: 'Someone in Daniel''s office: {person/office 7}.'
  program: Someone is in Daniel's office; Nobody is in Daniel's office {person/office 7}
  same: true
  why: same report, yes/no form
