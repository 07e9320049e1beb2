#!/usr/bin/env python3
"""Random actions on a scenario's task: the Gymnasium loop, nothing learned.

    PYTHONPATH=build/python python3 python/examples/random_actions.py scenarios/sec3_3_fuzzy_rl.yaml --episodes 3
"""
import argparse

import numpy as np

import gnplab


def main():
    parser = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    parser.add_argument("scenario", nargs="?", default="scenarios/ch5_gnp_fuzzy_rl.yaml")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--backend", choices=["kinematic", "box2d"])
    args = parser.parse_args()

    env = gnplab.Env(args.scenario, backend=args.backend)
    env.action_space.seed(args.seed)
    print(f"{env}: observations {env.observation_space.shape}, actions {env.action_space}, reward {env.scenario.reward}")
    for episode in range(args.episodes):
        obs, info = env.reset(seed=args.seed + episode)
        total, angles, done = 0.0, [], False
        while not done:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            total += reward
            angles.append(abs(obs[gnplab.OBSERVATION_NAMES.index("ball_angle_deg")]))
            done = terminated or truncated
        end = "terminated" if terminated else "truncated"
        print(f"episode {episode + 1}: {info['episode_steps']} steps ({end}), return {total:.1f}, "
              f"mean |angle from ball| {np.mean(angles):.1f} deg")
    env.close()


if __name__ == "__main__":
    main()
