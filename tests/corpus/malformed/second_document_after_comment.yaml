version: 1
run: {steps: 10}
# the next line starts another document
--- {bogus: 1}
