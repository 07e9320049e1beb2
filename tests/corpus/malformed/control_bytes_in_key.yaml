version: 1
run[31m: {steps: 10}
