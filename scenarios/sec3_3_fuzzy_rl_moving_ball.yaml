# Figures 3.14/3.15 (thesis §3.3.3): the trained table of scenarios/sec3_3_fuzzy_rl.yaml pursues a ball
# that starts faster than the robot and slows by friction. The table is frozen (learn: false);
# the policy stays epsilon-greedy as in the thesis's tests (policy: greedy to switch exploration off).
version: 1
name: sec3_3_fuzzy_rl_moving_ball
world:
  backend: kinematic
start:   # robot at the centre facing Wall 1 at 0.6 cm/step, the ball rolling past on its left
  robot: {x: 110, y: 90, heading_deg: 90, speed: 0.6}
  ball: {x: 40, y: 150, vx: 2.4, vy: -0.6}   # faster than the robot's 0.6 cm/step
controller:
  type: fuzzy_rl
  mode: fuzzy_rl
  state: &angle_sets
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
  learn: false
  q_table: trained/sec3_3_fuzzy_rl_q_table.yaml
task:
  reward: ball_pursuit
run:
  steps: 1500
  seed: 1
metrics:
  window_steps: 50        # Figures 3.11 and 3.13
  late_from_step: 301     # after the first turn
