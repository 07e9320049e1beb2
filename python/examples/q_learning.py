#!/usr/bin/env python3
"""Tabular Q-learning written in Python, learning ball pursuit on gnplab's Env.

The agent sees only the angle from the ball (binned) and picks one of the thesis's heading changes
(the scenario's steering actions); the reward is the task's (thesis Pseudo code 7). After training,
the greedy policy keeps the ball far nearer the heading than random actions do.

    PYTHONPATH=build/python python3 python/examples/q_learning.py --episodes 200
"""
import argparse

import numpy as np

import gnplab

BALL_ANGLE = gnplab.OBSERVATION_NAMES.index("ball_angle_deg")


def state_of(obs, bins):
    """The bin of the angle from the ball, (-180, 180] in `bins` equal parts."""
    return min(int((obs[BALL_ANGLE] + 180.0) / 360.0 * bins), bins - 1)


def mean_abs_angle(env, policy, episodes, seed):
    """Mean |angle from ball| over the second half of each episode."""
    angles = []
    for e in range(episodes):
        obs, _ = env.reset(seed=seed + e)
        for t in range(env.max_episode_steps):
            obs, _, terminated, truncated, _ = env.step(policy(obs))
            if t >= env.max_episode_steps // 2:
                angles.append(abs(float(obs[BALL_ANGLE])))
            if terminated or truncated:
                break
    return float(np.mean(angles))


def main():
    parser = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    parser.add_argument("--scenario", default="scenarios/sec3_3_fuzzy_rl.yaml")
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--steps", type=int, default=400, help="steps per episode")
    parser.add_argument("--bins", type=int, default=24)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    env = gnplab.Env(args.scenario, max_episode_steps=args.steps)
    n = env.action_space.n
    q = np.zeros((args.bins, n))
    rng = np.random.default_rng(args.seed)  # the agent's own generator; the env has its own
    alpha, gamma, epsilon = 0.2, 0.9, 0.1

    random_policy_env = gnplab.Env(args.scenario, max_episode_steps=args.steps)
    random_policy_env.action_space.seed(args.seed)
    before = mean_abs_angle(random_policy_env, lambda obs: random_policy_env.action_space.sample(), 5, 1000)

    for episode in range(args.episodes):
        obs, _ = env.reset(seed=args.seed + episode)
        s = state_of(obs, args.bins)
        total = 0.0
        for _ in range(args.steps):
            a = int(rng.integers(n)) if rng.random() < epsilon else int(np.argmax(q[s]))
            obs, reward, terminated, truncated, _ = env.step(a)
            s2 = state_of(obs, args.bins)
            target = reward if terminated else reward + gamma * np.max(q[s2])
            q[s, a] += alpha * (target - q[s, a])
            s, total = s2, total + reward
            if terminated or truncated:
                break
        if (episode + 1) % max(1, args.episodes // 5) == 0:
            print(f"episode {episode + 1}/{args.episodes}: return {total:.0f}")

    after = mean_abs_angle(env, lambda obs: int(np.argmax(q[state_of(obs, args.bins)])), 5, 1000)
    print(f"mean |angle from ball| on 5 held-out starts: random actions {before:.1f} deg, learned greedy policy {after:.1f} deg")


if __name__ == "__main__":
    main()
