version: 1
field: {robot_size_cm: 3}
