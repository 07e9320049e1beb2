# The thesis's future work (chapter 6): other algorithms as processing nodes, through the
# controller registry like any other controller. ch5_gnp_fuzzy_rl.yaml with Algorithm 1's fuzzy
# pursuit controller (Tables 3.1 and 3.2, as in fig3_6_fuzzy_pursuit.yaml) in the place of the
# trained Fuzzy-RL pursuit node: two such nodes, steering only (the speed stays the speed
# node's). future_other_nodes_ch4.yaml adds chapter 4's trained multi-behaviour Fuzzy-RL, and
# future_other_nodes_gnp.yaml runs a saved GNP individual as one node.
version: 2
name: future_other_nodes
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
    - {name: avoid_wall1, avoid_wall: 1, execution_steps: 5, nodes: 2}
    - {name: avoid_wall2, avoid_wall: 2, execution_steps: 5, nodes: 2}
    - {name: avoid_wall3, avoid_wall: 3, execution_steps: 5, nodes: 2}
    - {name: avoid_wall4, avoid_wall: 4, execution_steps: 5, nodes: 2}
    - {name: speed_control, speed_table: true, execution_steps: 1, nodes: 2}
    - name: fuzzy_pursuit            # Algorithm 1's fuzzy controller (Tables 3.1, 3.2), steering only
      execution_steps: 1
      nodes: 2
      steering_only: true
      controller:
        type: fuzzy
        steering:
          and: min
          inputs: &pursuit_inputs
            - name: ball_angle_deg          # negative = ball on the left
              range: [-180, 180]
              terms:
                - {name: NL, shape: left_shoulder, points: [-90, -45]}
                - {name: NM, shape: triangle, points: [-90, -45, -15]}
                - {name: NS, shape: triangle, points: [-45, -15, 0]}
                - {name: ZE, shape: triangle, points: [-15, 0, 15]}
                - {name: PS, shape: triangle, points: [0, 15, 45]}
                - {name: PM, shape: triangle, points: [15, 45, 90]}
                - {name: PL, shape: right_shoulder, points: [45, 90]}
            - name: ball_distance_cm
              range: [0, 300]
              terms:
                - {name: NEAR, shape: left_shoulder, points: [10, 25]}
                - {name: MED, shape: triangle, points: [10, 25, 50]}
                - {name: FAR, shape: triangle, points: [25, 50, 100]}
                - {name: VERY_FAR, shape: right_shoulder, points: [50, 100]}
          output:
            name: turn_deg                  # heading change per step; positive = left
            terms:
              Very Sharp Left: 25
              Sharp Left: 15
              Mild Left: 8
              Very Mild Left: 3
              Zero: 0
              Very Mild Right: -3
              Mild Right: -8
              Sharp Right: -15
              Very Sharp Right: -25
          table:  # Table 3.1; columns NEAR, MED, FAR, VERY_FAR
            NL: [Very Sharp Left, Very Sharp Left, Sharp Left, Sharp Left]
            NM: [Sharp Left, Sharp Left, Mild Left, Mild Left]
            NS: [Mild Left, Mild Left, Very Mild Left, Very Mild Left]
            ZE: [Zero, Zero, Zero, Zero]
            PS: [Mild Right, Mild Right, Very Mild Right, Very Mild Right]
            PM: [Sharp Right, Sharp Right, Mild Right, Mild Right]
            PL: [Very Sharp Right, Very Sharp Right, Sharp Right, Sharp Right]
        speed:
          and: min
          inputs: *pursuit_inputs
          output:
            name: speed                     # cm/step
            terms:
              Very Slow: 0.3
              Slow: 0.6
              Medium: 1.0
              Fast: 1.5
              Very Fast: 2.0
              Wicked Fast: 3.0
          table:  # Table 3.2; columns NEAR, MED, FAR, VERY_FAR
            NL: [Very Slow, Very Slow, Slow, Slow]
            NM: [Very Slow, Slow, Medium, Medium]
            NS: [Very Slow, Medium, Fast, Very Fast]
            ZE: [Slow, Medium, Fast, Wicked Fast]
            PS: [Very Slow, Medium, Fast, Very Fast]
            PM: [Very Slow, Slow, Medium, Medium]
            PL: [Very Slow, Very Slow, Slow, Slow]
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
