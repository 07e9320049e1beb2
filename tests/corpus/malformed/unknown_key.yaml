version: 1
run: {stesp: 10}
