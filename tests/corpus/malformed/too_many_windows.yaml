version: 1
run: {steps: 1000000}
metrics: {window_steps: 1}
