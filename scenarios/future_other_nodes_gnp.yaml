# The thesis's future work (chapter 6): a GNP individual as a processing node. ch5_gnp_fuzzy_rl.yaml
# with its eight wall-avoidance nodes replaced by two nodes that each run a whole saved GNP
# graph: the wall-avoidance individual evolved alone by future_wall_avoidance_graph.yaml
# (trained/future_wall_avoidance_gnp.yaml; the embedded graph's node list is repeated here, as an
# individual file stores only function names and connections). In charge for 5 steps, as the
# thesis's avoidance nodes; it sets speed and turn.
version: 2
name: future_other_nodes_gnp
world:
  backend: kinematic
controller:
  type: gnp
  # A judgment-only cycle that hits max_judgments passes the step straight on at the robot's
  # speed: repeating the last command instead lets a cycle spin the robot in place for ever
  # (ours; with repeat_command evolution found such spinners, safe from walls and useless).
  time: {model: execution_time, max_judgments: 8, judgment_cycle: straight_on}
  judgments:
    - {name: ball_angle, input: ball_angle_deg, thresholds: [-45, -10, 10, 45], nodes: 2}
    - {name: near_wall, near_wall_cm: 20, nodes: 2}
  processing:
    - name: wall_avoidance_gnp       # a GNP individual as one node: the graph evolved alone
      execution_steps: 5
      nodes: 2
      controller:
        type: gnp
        time: {model: execution_time, max_judgments: 8, judgment_cycle: straight_on}
        judgments:
          - {name: near_wall, near_wall_cm: 20, nodes: 2}
        processing:
          - {name: avoid_wall1, avoid_wall: 1, execution_steps: 5, nodes: 2}
          - {name: avoid_wall2, avoid_wall: 2, execution_steps: 5, nodes: 2}
          - {name: avoid_wall3, avoid_wall: 3, execution_steps: 5, nodes: 2}
          - {name: avoid_wall4, avoid_wall: 4, execution_steps: 5, nodes: 2}
          - {name: speed_control, speed_table: true, execution_steps: 1, nodes: 2}
        individual: trained/future_wall_avoidance_gnp.yaml
    - {name: speed_control, speed_table: true, execution_steps: 1, nodes: 2}
    - name: fuzzy_rl_pursuit
      execution_steps: 1
      nodes: 2
      steering_only: true
      controller:
        type: fuzzy_rl
        mode: fuzzy_rl
        state:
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
        q_table: trained/sec3_3_fuzzy_rl_q_table.yaml
        learn: false
        policy: greedy
        test_policy: epsilon_greedy
        test_epsilon: 0.1
task:
  environments:   # Appendix B: robot (x, y, speed, heading) → ball at rest near each wall
    - {name: wall1, robot: {x: 110, y: 130, speed: 1.5, heading_deg: 180}, ball: {x: 110, y: 175}, steps: 200}
    - {name: wall2, robot: {x: 170, y: 90, speed: 1.5, heading_deg: 270}, ball: {x: 215, y: 90}, steps: 200}
    - {name: wall3, robot: {x: 110, y: 50, speed: 1.5, heading_deg: 180}, ball: {x: 110, y: 5}, steps: 200}
    - {name: wall4, robot: {x: 50, y: 90, speed: 1.5, heading_deg: 90}, ball: {x: 5, y: 90}, steps: 200}
  # Held out: the ball near each wall at other places, the robot heading elsewhere, and random starts.
  test_environments:
    - {name: near_wall1, robot: {x: 60, y: 120, speed: 1.5, heading_deg: 45}, ball: {x: 160, y: 172}, steps: 300}
    - {name: near_wall2, robot: {x: 150, y: 40, speed: 1.5, heading_deg: 0}, ball: {x: 212, y: 130}, steps: 300}
    - {name: near_wall3, robot: {x: 160, y: 60, speed: 1.5, heading_deg: 225}, ball: {x: 50, y: 8}, steps: 300}
    - {name: near_wall4, robot: {x: 70, y: 140, speed: 1.5, heading_deg: 180}, ball: {x: 8, y: 40}, steps: 300}
  random_test_environments: {count: 6, seed: 7, steps: 300, robot_speed: 1.5}   # moving, as in training
evolution:
  generations: 200
  elites: 3
  mutants: 77
  crossovers: 120
  tournament: 5
  mutation_probability: 0.1
  crossover_probability: 0.5
  reevaluate_elites: false   # a greedy trained node makes the elites deterministic
  hill_climbing: {every: 5, elites: 3}
  fitness: {name: walls_pursuit_speed}
  choose: {top: 5, by: walls_pursuit_score}
metrics:
  wall_close_cm: 15
  in_charge_near_wall_cm: 20   # the node log: near a wall as the near_wall judgment sees it
output:
  test_trace_images: true
  fitness_plot: top3       # Figures 5.12, 5.13
run:
  seed: 1
