about: The paper's smallest complete program.
program: hello.ig
tags: [seed, do, end]
traces:
  - input: []
    ends: terminated
    vertex: 2
    actions: ['Say("Hello world!")']
