version: 2
task:
  environments:
    - {name: a, robot: {x: 50, x: 60}}
