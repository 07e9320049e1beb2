format: gnplab-gnp-individual
version: 1
fitness: -351.46970149092124
sub_nodes: 1
nodes:  # connections: per sub-node, the target node of each branch
  - {id: 0, kind: start, functions: [start], connections: [[3]]}
  - {id: 1, kind: judgment, functions: [near_wall], connections: [[12, 12, 12, 12, 12]]}
  - {id: 2, kind: judgment, functions: [near_wall], connections: [[12, 12, 12, 12, 12]]}
  - {id: 3, kind: processing, functions: [avoid_wall1], connections: [[11]]}
  - {id: 4, kind: processing, functions: [avoid_wall1], connections: [[6]]}
  - {id: 5, kind: processing, functions: [avoid_wall2], connections: [[12]]}
  - {id: 6, kind: processing, functions: [avoid_wall2], connections: [[3]]}
  - {id: 7, kind: processing, functions: [avoid_wall3], connections: [[10]]}
  - {id: 8, kind: processing, functions: [avoid_wall3], connections: [[12]]}
  - {id: 9, kind: processing, functions: [avoid_wall4], connections: [[12]]}
  - {id: 10, kind: processing, functions: [avoid_wall4], connections: [[9]]}
  - {id: 11, kind: processing, functions: [speed_control], connections: [[7]]}
  - {id: 12, kind: processing, functions: [speed_control], connections: [[4]]}
