# The held-out suite every method is measured on (gnplab sweep --tests-from, the transfer and
# method tables): the ball near each of the four walls with the robot heading for that wall
# (the chapter 4 and 5 wall tests), and 16 seeded random start states. 500 steps each: enough
# to reach a ball across the pitch at the thesis's slowest pursuit speed. Run on its own it
# measures the chase baseline on the suite.
version: 2
name: held_out_suite
controller: {type: chase, gain: 0.5, max_turn_deg: 25, speed: 1.0}
task:
  test_environments:
    - {name: near_wall1, robot: {x: 60, y: 120, heading_deg: 45}, ball: {x: 160, y: 172}, steps: 500}
    - {name: near_wall2, robot: {x: 150, y: 40, heading_deg: 0}, ball: {x: 212, y: 130}, steps: 500}
    - {name: near_wall3, robot: {x: 160, y: 60, heading_deg: 225}, ball: {x: 50, y: 8}, steps: 500}
    - {name: near_wall4, robot: {x: 70, y: 140, heading_deg: 180}, ball: {x: 8, y: 40}, steps: 500}
  random_test_environments: {count: 16, seed: 2014, steps: 500}
run:
  seed: 1
  steps: 500
