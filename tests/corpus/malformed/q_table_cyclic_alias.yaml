version: 1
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
  actions_deg: [0, 1, -1, 5, -5, 25, -25]
  algorithm: sarsa_lambda
  q_table: cyclic_alias.qtable
