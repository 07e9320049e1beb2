version: 1
controller:
  type: fuzzy
  steering:
    inputs:
      - name: ball_angle_deg
        range: [-180, 180]
        terms:
          - {name: ZE, shape: gaussian, points: [0, 0.001]}
    output:
      name: turn_deg
      terms:
        - {name: Z, value: 0}
    rules:
      - {if: {ball_angle_deg: ZE}, then: Z}
