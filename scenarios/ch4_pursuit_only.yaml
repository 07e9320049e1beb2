# The chapter 4 comparison: the chapter 3 Fuzzy-RL (Algorithm 2b, pursuit only: the angle from
# the ball as its one input, the reward of Pseudo code 7) learning on exactly the episodes of
# ch4_fuzzy_rl_walls_band.yaml and measured on the same eight held-out tests. What chapter 4's
# extra inputs and reward buy shows as the difference between the two.
version: 2
name: ch4_pursuit_only
world:
  backend: kinematic
controller:
  type: fuzzy_rl
  mode: fuzzy_rl
  state:   # chapter 3: the angle from the ball alone, as sec3_3_fuzzy_rl.yaml
    name: ball_angle_deg
    range: [-180, 180]
    terms:
      - {name: NL, shape: left_shoulder, points: [-90, -45]}
      - {name: NM, shape: triangle, points: [-90, -45, -15]}
      - {name: NS, shape: triangle, points: [-45, -15, 0]}
      - {name: ZE, shape: triangle, points: [-15, 0, 15]}
      - {name: PS, shape: triangle, points: [0, 15, 45]}
      - {name: PM, shape: triangle, points: [15, 45, 90]}
      - {name: PL, shape: right_shoulder, points: [45, 90]}
  actions_deg: [0, 1, -1, 5, -5, 25, -25]
  speed: 0.6
  algorithm: sarsa_lambda
  alpha: 0.1
  gamma: 0.7
  lambda: 0.5
  policy: epsilon_greedy
  epsilon: 0.1
task:
  reward: ball_pursuit
  # 2000 learning episodes from random starts (robot anywhere, any heading; the ball goes into
  # the band at the first step).
  random_environments: {count: 2000, seed: 11, steps: 500}
  ball_placement: {rule: wall_band, band_cm: 20, applies_to: training}
  # Performance 1 (the ball near the wall the robot heads for) and performance 2 (the ball moved
  # to the centre), one per wall: Figures 4.9-4.16, drawn one image each and on a contact sheet.
  test_environments:
    - {name: wall1_ball_at_wall, robot: {x: 110, y: 150, heading_deg: 90, speed: 0.6}, ball: {x: 150, y: 172}, steps: 500}
    - {name: wall2_ball_at_wall, robot: {x: 190, y: 90, heading_deg: 0, speed: 0.6}, ball: {x: 212, y: 130}, steps: 500}
    - {name: wall3_ball_at_wall, robot: {x: 110, y: 30, heading_deg: 270, speed: 0.6}, ball: {x: 70, y: 8}, steps: 500}
    - {name: wall4_ball_at_wall, robot: {x: 30, y: 90, heading_deg: 180, speed: 0.6}, ball: {x: 8, y: 50}, steps: 500}
    - {name: wall1_ball_at_centre, robot: {x: 110, y: 150, heading_deg: 90, speed: 0.6}, ball: {x: 110, y: 90}, steps: 500}
    - {name: wall2_ball_at_centre, robot: {x: 190, y: 90, heading_deg: 0, speed: 0.6}, ball: {x: 110, y: 90}, steps: 500}
    - {name: wall3_ball_at_centre, robot: {x: 110, y: 30, heading_deg: 270, speed: 0.6}, ball: {x: 110, y: 90}, steps: 500}
    - {name: wall4_ball_at_centre, robot: {x: 30, y: 90, heading_deg: 180, speed: 0.6}, ball: {x: 110, y: 90}, steps: 500}
run:
  seed: 1
metrics:
  window_steps: 500        # Figures 4.6 and 4.8
  wall_close_cm: 15
output:
  test_trace_images: true
