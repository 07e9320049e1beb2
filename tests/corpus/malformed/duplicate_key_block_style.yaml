version: 1
run:
  steps: 10
  seed: 1
  steps: 20
