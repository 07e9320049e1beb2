version: 1
run: 10
