version: 1
run: {steps: 100}
metrics: {late_from_step: 1000}
