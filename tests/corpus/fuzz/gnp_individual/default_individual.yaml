format: gnplab-gnp-individual
version: 1
fitness: 10870.554475410176
sub_nodes: 1
nodes:  # connections: per sub-node, the target node of each branch
  - {id: 0, kind: start, functions: [start], connections: [[10]]}
  - {id: 1, kind: judgment, functions: [ball_angle], connections: [[14, 2, 12, 16, 16]]}
  - {id: 2, kind: judgment, functions: [ball_angle], connections: [[16, 14, 14, 16, 16]]}
  - {id: 3, kind: judgment, functions: [near_wall], connections: [[2, 6, 15, 13, 12]]}
  - {id: 4, kind: judgment, functions: [near_wall], connections: [[12, 16, 1, 16, 13]]}
  - {id: 5, kind: processing, functions: [avoid_wall1], connections: [[6]]}
  - {id: 6, kind: processing, functions: [avoid_wall1], connections: [[16]]}
  - {id: 7, kind: processing, functions: [avoid_wall2], connections: [[16]]}
  - {id: 8, kind: processing, functions: [avoid_wall2], connections: [[4]]}
  - {id: 9, kind: processing, functions: [avoid_wall3], connections: [[16]]}
  - {id: 10, kind: processing, functions: [avoid_wall3], connections: [[16]]}
  - {id: 11, kind: processing, functions: [avoid_wall4], connections: [[16]]}
  - {id: 12, kind: processing, functions: [avoid_wall4], connections: [[2]]}
  - {id: 13, kind: processing, functions: [speed_control], connections: [[10]]}
  - {id: 14, kind: processing, functions: [speed_control], connections: [[16]]}
  - {id: 15, kind: processing, functions: [fuzzy_rl_pursuit], connections: [[8]]}
  - {id: 16, kind: processing, functions: [fuzzy_rl_pursuit], connections: [[3]]}
