version: 1
run: {steps: 10, steps: -20}
