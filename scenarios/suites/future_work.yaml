# The thesis's future work (chapter 6), measured beside chapter 5's method on the held-out suite
# (gnplab compare-methods): other algorithms as processing nodes, the number of nodes evolved
# (from 3 and from the thesis's 17, size as a second objective), evolved node attributes, and
# smooth wall avoidance. Every row evolves its own individuals with its scenario, on the seeds
# given, and is measured on the same held-out tests.
format: gnplab-methods
version: 1
tests_from: held_out.yaml
methods:
  - {key: ch5, label: "chapter 5: GNP with trained Fuzzy-RL nodes", scenario: ../ch5_gnp_fuzzy_rl.yaml}
  - {key: Alg1-node, label: "Algorithm 1's fuzzy controller as the pursuit node", scenario: ../future_other_nodes.yaml}
  - {key: ch4-node, label: "chapter 4's trained Fuzzy-RL as two more nodes", scenario: ../future_other_nodes_ch4.yaml}
  - {key: GNP-node, label: "a saved wall-avoidance GNP as one node", scenario: ../future_other_nodes_gnp.yaml}
  - {key: size-3, label: "node count evolved from 3, size as an objective", scenario: ../future_variable_size.yaml}
  - {key: size-17, label: "node count evolved from 17, size as an objective", scenario: ../future_variable_size_17.yaml}
  - {key: attributes, label: "evolved attributes and functions, climbed too", scenario: ../future_evolved_attributes.yaml}
  - {key: smooth, label: "smooth wall avoidance fitness", scenario: ../future_smooth.yaml}
