# The MPI tests' compare-methods: a short evolution and the Fuzzy-RL of §3.3, on the held-out suite.
format: gnplab-methods
version: 1
tests_from: ../../../scenarios/suites/held_out.yaml
methods:
  - {key: GNP, label: "short GNP evolution", scenario: ../../../python/tests/data/short_evolution.yaml}
  - {key: 2b, label: "Fuzzy-RL (2b)", scenario: ../../../scenarios/sec3_3_fuzzy_rl.yaml}
