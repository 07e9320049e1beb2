version: 2
task:
  environments:
    - {name: "../escape"}
