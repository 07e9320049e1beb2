# The chase baseline: a proportional controller pursuing a rolling ball (the quick physics demo).
# Every key below is optional except `version`; docs/scenarios.md lists all keys and defaults.
version: 1
name: chase_baseline
description: >
  Chase baseline: the robot starts at the centre facing Wall 1 and turns towards a ball
  that rolls across the pitch, slowing by friction.
world:
  backend: kinematic        # or box2d (also: gnplab run ... --backend box2d)
field:
  width_cm: 220
  height_cm: 180
start:
  robot: {x: 110, y: 90, heading_deg: 90, speed: 0}
  ball: {x: 40, y: 140, vx: 1.2, vy: -0.6}
controller:
  type: chase
  gain: 0.5             # degrees of turn per degree of angle from ball
  max_turn_deg: 25
  speed: 1.0            # cm/step
run:
  steps: 600
  seed: 1
metrics:
  window_steps: 50
