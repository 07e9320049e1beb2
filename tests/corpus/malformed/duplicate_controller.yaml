version: 1
controller: {type: chase}
run: {steps: 10}
controller:
  type: bogus
