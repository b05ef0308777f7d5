about: >-
  Six people asked in turn (offices 4, 3, 1, 12, 5, 6): Marco crisps, Aisha chocolate, Priya fruit,
  Hannah fruit, Wei fruit, Sofia chocolate; the report counts them with {count G = v} and {count G},
  names them with {which G = v} and lists them with {each G}, in the order they were kept.
program: errand_snacks_six_offices.ig
tags: [errand, navigate, ask, choices, keep, several, count, which, each, hole, say, run]
traces:
  - input: ["crisps", "chocolate", "fruit", "fruit", "fruit", "chocolate"]
    ends: terminated
    vertex: 18
  - input: ["crisps", "chocolate", "fruit"]
    ends: waiting
    vertex: 8
run:
  world: building
  status: terminated
  vertex: 18
  said:
    - "Marco, which snack would you like?"
    - "Aisha, which snack would you like?"
    - "Priya, which snack would you like?"
    - "Hannah, which snack would you like?"
    - "Wei, which snack would you like?"
    - "Sofia, which snack would you like?"
    - "3 of the 6 want fruit"
    - "Fruit for Priya, Hannah and Wei"
    - "2 want chocolate and 1 want crisps"
    - "Marco: crisps, Aisha: chocolate, Priya: fruit, Hannah: fruit, Wei: fruit and Sofia: chocolate"
  kept:
    "snack/Marco": "crisps"
    "snack/Aisha": "chocolate"
    "snack/Priya": "fruit"
    "snack/Hannah": "fruit"
    "snack/Wei": "fruit"
    "snack/Sofia": "chocolate"
  asked:
    - "Marco: Which snack would you like? → crisps"
    - "Aisha: Which snack would you like? → chocolate"
    - "Priya: Which snack would you like? → fruit"
    - "Hannah: Which snack would you like? → fruit"
    - "Wei: Which snack would you like? → fruit"
    - "Sofia: Which snack would you like? → chocolate"
  max_time: 1500
