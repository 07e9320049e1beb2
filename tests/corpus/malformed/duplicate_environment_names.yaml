version: 2
task:
  environments:
    - {name: a}
    - {name: a}
