version: 2
task:
  ball_placement: {rule: teleport}
