version: 1
world: {backend: box2d, box2d: {cm_per_unit: 1000}}
