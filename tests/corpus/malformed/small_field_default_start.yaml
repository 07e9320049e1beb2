version: 1
field: {width_cm: 50, height_cm: 40}
