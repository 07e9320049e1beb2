version: 2
task:
  environments:
    - {name: long, steps: 500}
    - {name: short, steps: 50}
metrics: {late_from_step: 100}
