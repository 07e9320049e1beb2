version: 1
start: {ball: {x: 50, y: 50, vx: 50}}
