version: 1
run: {steps: 9223372036854775807}
