# an environment list that contains itself through an alias
version: 2
task:
  environments: &e
    - {name: a, steps: 10}
    - *e
