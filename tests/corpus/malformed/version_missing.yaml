run: {steps: 10}
