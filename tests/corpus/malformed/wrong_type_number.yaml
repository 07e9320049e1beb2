version: 1
run: {steps: many}
