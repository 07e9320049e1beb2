version: 2
field: {width_cm: 60, height_cm: 60}
task:
  environments:
    - {name: a, robot: {x: 30, y: 30}}
