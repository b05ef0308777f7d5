# Word pairs adjudged by a person who had not seen the builder (benchmarks/adjudication.py); 2026-12-24, third round.
- errand: can you check the meeting room's free for my 2 o'clock / sorry, meeting room 2 / then come back and tell me / cheers
  gold: Someone is in meeting room 2; Meeting room 2 is free {person/meeting room 2}
  program: 'Anyone in meeting room 2: {person/meeting room 2}'
  same: true
  why: same report, other form
- errand: take this parcel to Wei / ok then just go and tell him there's a parcel for him at reception / and ask him if he wants it brought up later / that's all
  gold: Do you want it brought up later?
  program: Do you want the parcel brought up later?
  same: true
  why: pronoun resolved, same question
