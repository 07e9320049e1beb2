# A short evolution for the package test: plain GNP (thesis §3.4) chasing the ball, 4
# generations of 20 individuals, the individual chosen on 2 held-out random starts.
version: 2
name: short_evolution
controller:
  type: gnp
  time: {model: budget, judgment_cost: 1, processing_cost: 3, budget: 8}
  judgments:
    - {name: ball_angle, input: ball_angle_deg, thresholds: [-10, 10], nodes: 2}
    - {name: ball_distance, input: ball_distance_cm, thresholds: [20, 50], nodes: 2}
  processing:
    - {name: turn_left, turn_deg: 10, nodes: 2}
    - {name: turn_right, turn_deg: -10, nodes: 2}
    - {name: high_speed, speed: 2.0, nodes: 2}
task:
  reward: gnp_ball_pursuit
  termination:
    - {rule: ball_reached}
  environments:
    - {name: start, robot: {x: 110, y: 90, heading_deg: 90, speed: 1}, ball: {x: 60, y: 150}, steps: 150}
  random_test_environments: {count: 2, seed: 7, steps: 200}
evolution:
  generations: 4
  elites: 2
  mutants: 12
  crossovers: 6
  tournament: 3
  fitness: {name: ball_pursuit_speed}
  choose: {top: 3, by: pursuit_score}
  threads: 1
run:
  seed: 3
