version: 1
run:
	steps: 10
