format: gnplab-q-table
version: 1
algorithm: sarsa_lambda
state_variable: ball_angle_deg
states: ["NL", "NM", "NS", "ZE", "PS", "PM", "PL"]
actions_deg: [0, 1, -1, 5, -5, 25, -25]
q: &rows
  - [0, 0, 0, 0, 0, 0, 0]
  - *rows
