version: 1
world: {backend: mujoco}
