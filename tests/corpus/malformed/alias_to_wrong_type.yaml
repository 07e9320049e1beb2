version: 1
x: &a [1, 2]
run: *a
