version: 1
field: {width_cm: .nan}
