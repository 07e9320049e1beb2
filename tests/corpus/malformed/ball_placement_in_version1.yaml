version: 1
task:
  ball_placement: {rule: when_reached}
