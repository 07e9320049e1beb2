# Thesis §3.4 (and §2.3, §2.4): GNP-RL learns ball pursuit with speed control.
# Judgment nodes test the angle from and the distance to the ball; processing nodes turn left
# or right and set a high or a low speed (their values are lost: ours, below). Every node has
# two sub-nodes (its function and the next of its kind) and SARSA picks one at each visit,
# rewarded by Pseudo code 8. Time: judgment cost 1, processing cost 3, budget 8 per step.
# Evolution: population 100 = 5 elites + 63 mutants + 32 crossover children, tournament 6.
# The thesis trains from one fixed start; the individual is chosen by measurement on held-out
# random starts (2000 steps each), never by fitness alone (Table 3.5).
version: 2
name: sec3_4_gnp_rl
world:
  backend: kinematic
controller:
  type: gnp
  sub_nodes: 2
  time: {model: budget, judgment_cost: 1, processing_cost: 3, budget: 8}
  learning: {alpha: 0.1, gamma: 0.9, epsilon: 0.1}
  judgments:
    - {name: ball_angle, input: ball_angle_deg, thresholds: [-10, 10], nodes: 5}      # left / ahead / right
    - {name: ball_distance, input: ball_distance_cm, thresholds: [20, 50], nodes: 5}  # near / middle / far
  processing:
    - {name: turn_left, turn_deg: 10, nodes: 5}
    - {name: turn_right, turn_deg: -10, nodes: 5}
    - {name: high_speed, speed: 2.0, nodes: 5}
    - {name: low_speed, speed: 1.0, nodes: 5}
task:
  reward: gnp_ball_pursuit
  test_reward: true    # GNP-RL adapts its sub-node values online, in tests too (on a copy)
  termination:
    - {rule: ball_reached}
    - {rule: too_far_from_ball}
  environments:
    - {name: start, robot: {x: 110, y: 90, heading_deg: 90, speed: 1}, ball: {x: 60, y: 150}, steps: 200}
  # A test runs 2000 steps; each time the robot reaches the ball it is put at rest somewhere
  # new, so a test measures approach after approach (training episodes end at the ball).
  ball_placement: {rule: when_reached}
  random_test_environments: {count: 10, seed: 7, steps: 2000}
evolution:
  generations: 200
  elites: 5
  mutants: 63
  crossovers: 32
  tournament: 6
  mutation_probability: 0.1
  crossover_probability: 0.1
  fitness: {name: ball_pursuit_speed}
  choose: {top: 5, by: pursuit_score}
run:
  seed: 1
