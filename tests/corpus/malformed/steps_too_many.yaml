version: 1
run: {steps: 1000000000000}
