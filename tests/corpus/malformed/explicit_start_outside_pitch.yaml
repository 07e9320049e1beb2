version: 1
field: {width_cm: 50, height_cm: 40}
start:
  robot: {x: 110, y: 20}
  ball: {x: 10, y: 10}
