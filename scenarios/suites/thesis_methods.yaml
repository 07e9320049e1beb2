# Every algorithm of the thesis, measured side by side by gnplab compare-methods (thesis Table 6.1's
# table, with numbers): each method's own scenario trains (or evolves) it, and the held-out
# suite measures it. Keys name the chart's columns, labels the table's rows.
format: gnplab-methods
version: 1
tests_from: held_out.yaml
methods:
  - {key: Alg1, label: "fuzzy logic (Algorithm 1)", scenario: ../fig3_6_fuzzy_pursuit.yaml}
  - {key: 2a, label: "RL with fuzzified input (2a)", scenario: ../sec3_3_rl_fuzzified_input.yaml}
  - {key: 2b, label: "Fuzzy-RL (2b)", scenario: ../sec3_3_fuzzy_rl.yaml}
  - {key: ch4, label: "multi-behaviour Fuzzy-RL (chapter 4)", scenario: ../ch4_fuzzy_rl_walls_band.yaml}
  - {key: GNP, label: "GNP", scenario: ../sec3_4_gnp.yaml}
  - {key: GNP-RL, label: "GNP-RL (§3.4)", scenario: ../sec3_4_gnp_rl.yaml}
  - {key: fGNP-RL, label: "fuzzy GNP-RL", scenario: ../sec3_4_fuzzy_gnp_rl.yaml}
  - {key: ch5, label: "GNP with trained Fuzzy-RL nodes, hill climbing (chapter 5)", scenario: ../ch5_gnp_fuzzy_rl.yaml}
  - {key: ch5-noHC, label: "the same without hill climbing", scenario: ../ch5_gnp_fuzzy_rl_no_hill_climbing.yaml}
