# One sentence names the kitchen and then the coffee maker: "it" is the coffee maker, the thing
# named last, so the kitchen is gone to once only.
name: kitchen then the coffee maker photo and go to it
tags: [it_is_the_named_thing, aimed_photo, navigate, pronoun, alias, wordy]
world: office
turns:
  - "go to the kitchen, take a photo of the coffee maker and then go to it"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1-4'}
  - {turn: 1, match: 'go to the coffee machine'}
  - {turn: 1, match: '^(?![\s\S]*go to the kitchen[\s\S]*go to the kitchen)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do LookAt("coffee machine") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("coffee machine") then 5)
  ::V(5, end)
  ::nil)
