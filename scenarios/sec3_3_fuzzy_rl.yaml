# Thesis §3.3.3 (and §3.3.1): Algorithm 2b, Fuzzy-RL, learning ball pursuit.
# Every angle set with a non-zero degree proposes an action: the main (largest-degree) set
# by ε-greedy, the others greedily; the turn is the centre of mass of the proposals. Only
# the main state-action pair learns (SARSA(λ), ε = 0.1, λ = 0.5, α = 0.1, γ = 0.7).
version: 1
name: sec3_3_fuzzy_rl
world:
  backend: kinematic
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
