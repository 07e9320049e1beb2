# Figure 3.6 (thesis §3.2): Algorithm 1, fuzzy ball pursuit with speed control.
# Two fuzzy systems with the same inputs (angle from ball: 7 sets, distance from ball: 4 sets);
# Tables 3.1 (steering) and 3.2 (speed) are transcribed verbatim below. The membership
# breakpoints and the numeric singletons are ours (the thesis's plots are lost): see docs/model.md §7.2.
version: 1
name: fig3_6_fuzzy_pursuit
description: >
  The robot starts at the centre facing Wall 1; the ball rolls past on its left. The steering
  system turns sharply when the ball is near and far off the heading; the speed system slows
  the robot when the angle is large or the ball is near, and races when the ball is far ahead.
world:
  backend: kinematic
start:
  robot: {x: 110, y: 90, heading_deg: 90, speed: 0}
  ball: {x: 60, y: 150, vx: 1.6, vy: -0.4}
controller:
  type: fuzzy
  steering:
    and: min
    inputs: &pursuit_inputs
      - name: ball_angle_deg          # negative = ball on the left
        range: [-180, 180]
        terms:
          - {name: NL, shape: left_shoulder, points: [-90, -45]}
          - {name: NM, shape: triangle, points: [-90, -45, -15]}
          - {name: NS, shape: triangle, points: [-45, -15, 0]}
          - {name: ZE, shape: triangle, points: [-15, 0, 15]}
          - {name: PS, shape: triangle, points: [0, 15, 45]}
          - {name: PM, shape: triangle, points: [15, 45, 90]}
          - {name: PL, shape: right_shoulder, points: [45, 90]}
      - name: ball_distance_cm
        range: [0, 300]
        terms:
          - {name: NEAR, shape: left_shoulder, points: [10, 25]}
          - {name: MED, shape: triangle, points: [10, 25, 50]}
          - {name: FAR, shape: triangle, points: [25, 50, 100]}
          - {name: VERY_FAR, shape: right_shoulder, points: [50, 100]}
    output:
      name: turn_deg                  # heading change per step; positive = left
      terms:
        Very Sharp Left: 25
        Sharp Left: 15
        Mild Left: 8
        Very Mild Left: 3
        Zero: 0
        Very Mild Right: -3
        Mild Right: -8
        Sharp Right: -15
        Very Sharp Right: -25
    table:  # Table 3.1; columns NEAR, MED, FAR, VERY_FAR
      NL: [Very Sharp Left, Very Sharp Left, Sharp Left, Sharp Left]
      NM: [Sharp Left, Sharp Left, Mild Left, Mild Left]
      NS: [Mild Left, Mild Left, Very Mild Left, Very Mild Left]
      ZE: [Zero, Zero, Zero, Zero]
      PS: [Mild Right, Mild Right, Very Mild Right, Very Mild Right]
      PM: [Sharp Right, Sharp Right, Mild Right, Mild Right]
      PL: [Very Sharp Right, Very Sharp Right, Sharp Right, Sharp Right]
  speed:
    and: min
    inputs: *pursuit_inputs
    output:
      name: speed                     # cm/step
      terms:
        Very Slow: 0.3
        Slow: 0.6
        Medium: 1.0
        Fast: 1.5
        Very Fast: 2.0
        Wicked Fast: 3.0
    table:  # Table 3.2; columns NEAR, MED, FAR, VERY_FAR
      NL: [Very Slow, Very Slow, Slow, Slow]
      NM: [Very Slow, Slow, Medium, Medium]
      NS: [Very Slow, Medium, Fast, Very Fast]
      ZE: [Slow, Medium, Fast, Wicked Fast]
      PS: [Very Slow, Medium, Fast, Very Fast]
      PM: [Very Slow, Slow, Medium, Medium]
      PL: [Very Slow, Very Slow, Slow, Slow]
run:
  steps: 600
  seed: 1
metrics:
  window_steps: 50
