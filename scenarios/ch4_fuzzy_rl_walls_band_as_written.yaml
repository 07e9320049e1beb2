# scenarios/ch4_fuzzy_rl_walls_band.yaml with Pseudo code 9 as its text reads: the pursuit
# reward only far from the nearest wall *and* heading away from it, the wall branch everywhere
# else (docs/model.md section 9.2). Its close-to-wall count falls during training as Figure 4.8
# shows; its pursuit is lost (docs/results.md, chapter 4). Everything else is the band run's
# (a test keeps it so).
version: 2
name: ch4_fuzzy_rl_walls_band_as_written
world:
  backend: kinematic
controller:
  type: fuzzy_rl
  mode: fuzzy_rl
  states:
    - name: wall_distance_cm
      range: [0, 110]
      terms:
        - {name: NEAR, shape: left_shoulder, points: [15, 25]}
        - {name: MEDIUM, shape: triangle, points: [15, 25, 50]}
        - {name: FAR, shape: right_shoulder, points: [25, 50]}
    - name: wall_angle_deg            # |angle| >= 90: heading away from the wall
      range: [-180, 180]
      terms:
        - {name: PL, shape: right_shoulder, points: [75, 105]}
        - {name: PM, shape: trapezoid, points: [0, 30, 75, 105]}
        - {name: SMALL, shape: triangle, points: [-30, 0, 30]}
        - {name: NM, shape: trapezoid, points: [-105, -75, -30, 0]}
        - {name: NL, shape: left_shoulder, points: [-105, -75]}
    - name: ball_angle_deg
      range: [-180, 180]
      terms:
        - {name: PL, shape: right_shoulder, points: [45, 90]}
        - {name: PM, shape: triangle, points: [15, 45, 90]}
        - {name: PS, shape: triangle, points: [0, 15, 45]}
        - {name: ZE, shape: triangle, points: [-15, 0, 15]}
        - {name: NS, shape: triangle, points: [-45, -15, 0]}
        - {name: NM, shape: triangle, points: [-90, -45, -15]}
        - {name: NL, shape: left_shoulder, points: [-90, -45]}
  actions_deg: [0, 1, -1, 5, -5, 25, -25]
  speed: 0.6
  algorithm: sarsa_lambda
  alpha: 0.1
  gamma: 0.7
  lambda: 0.5
  policy: epsilon_greedy
  epsilon: 0.1
task:
  reward: wall_avoidance_pursuit_as_written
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
