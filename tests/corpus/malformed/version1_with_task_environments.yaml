version: 1
task:
  environments:
    - {name: a}
