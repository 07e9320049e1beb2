# Open loop: fixed unequal wheel speeds drive a circle of radius
# R = (L/2)(v_r + v_l)/(v_r − v_l) = 3.4 · 2.0 / 0.4 = 17 cm. Useful to calibrate a backend.
version: 1
name: constant_circle
world:
  backend: kinematic
  kinematic:
    motion: arc         # exact arcs; the thesis's "euler" gives the circumscribed polygon
start:
  robot: {x: 110, y: 60, heading_deg: 0, speed: 1.0}
  ball: {x: 200, y: 160}
controller:
  type: constant
  left_wheel: 0.8
  right_wheel: 1.2
run:
  steps: 400
