version: 1
field: {width_cm: 20, height_cm: 20, robot_size_cm: 5, wheel_separation_cm: 4, ball_diameter_cm: 50}
