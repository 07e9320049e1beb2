# scenarios/sec3_3_fuzzy_rl.yaml (Algorithm 2b, §3.3.3) on the kinematic model with Box2D's
# drive limits. On the plain kinematic model a 25°/step action turns the robot at once; close
# to the ball it then orbits it, and in some seeds learning takes thousands of steps instead of
# the thesis's 500 (Figures 3.11/3.13). With the limits it learns within 1000 steps in 9 seeds of
# 10 (docs/results.md, §3.3). Everything else is the same (a test keeps it so).
version: 1
name: sec3_3_fuzzy_rl_drive_limits
world:
  backend: kinematic
  # Box2D's default drive limits on the kinematic model: a 25° turn builds up over 7 steps
  kinematic: {turn_acceleration_limit_deg: 3.46, speed_acceleration_limit: 0.1667}
start:   # robot at the centre facing Wall 1 at 0.6 cm/step, ball at rest on its left
  robot: {x: 110, y: 90, heading_deg: 90, speed: 0.6}
  ball: {x: 25, y: 90}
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
task:
  reward: ball_pursuit
run:
  steps: 5000
  seed: 1
metrics:
  window_steps: 50        # Figures 3.11 and 3.13
  late_from_step: 1001    # "after learning"
