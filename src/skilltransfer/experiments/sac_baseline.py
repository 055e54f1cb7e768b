"""The paper's baseline: SAC (stable-baselines3) trained on "open the drawer", then run as is on
"open the door" (direct policy transfer). Same observation and action spaces, paper's reward."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from skilltransfer.experiments.figures import pyplot, save
from skilltransfer.sim.gym_envs import OpenArticulatedEnv, open_door_env, open_drawer_env

ENVS = {"drawer": open_drawer_env, "door": open_door_env}


def make_env(name: str, episode_steps: int) -> OpenArticulatedEnv:
    if name not in ENVS:
        raise ValueError(f"env: expected one of {', '.join(ENVS)}, not {name!r}")
    return ENVS[name](max_steps=episode_steps)


def train_sac(
    steps: int, out: Path, episode_steps: int = 250, seed: int = 0, progress: bool = True
) -> dict[str, Any]:
    """Train SAC on the drawer; writes model.zip, curve.json and curve.png to ``out``."""
    from stable_baselines3 import SAC
    from stable_baselines3.common.monitor import Monitor

    out.mkdir(parents=True, exist_ok=True)
    env = Monitor(make_env("drawer", episode_steps))
    model = SAC(
        "MlpPolicy",
        env,
        learning_starts=min(1000, max(steps // 10, 10)),
        buffer_size=min(max(steps, 1000), 200_000),
        batch_size=256,
        seed=seed,
        device="cpu",
        verbose=0,
    )
    model.learn(total_timesteps=steps, progress_bar=progress)
    model.save(out / "model.zip")
    rewards = [float(r) for r in env.get_episode_rewards()]
    lengths = [int(n) for n in env.get_episode_lengths()]
    curve = {
        "steps": steps,
        "episode_steps": episode_steps,
        "seed": seed,
        "episode_rewards": rewards,
        "episode_lengths": lengths,
    }
    (out / "curve.json").write_text(json.dumps(curve, indent=2))
    _plot_curve(rewards, out / "curve.png")
    env.close()
    return curve


def _plot_curve(rewards: list[float], path: Path) -> None:
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot(rewards, lw=0.8, label="episode reward")
    if len(rewards) >= 10:
        k = max(len(rewards) // 20, 5)
        ax.plot(
            np.arange(k - 1, len(rewards)),
            np.convolve(rewards, np.ones(k) / k, "valid"),
            label=f"mean of {k}",
        )
    ax.set_xlabel("episode")
    ax.set_ylabel("reward")
    ax.set_title("SAC on open the drawer")
    ax.legend()
    save(fig, path)


def evaluate(
    model_path: Path, env_name: str, episodes: int, episode_steps: int = 250, seed: int = 1000
) -> dict[str, Any]:
    """Successes of a saved SAC policy (deterministic actions) on ``env_name``."""
    from stable_baselines3 import SAC

    if not model_path.is_file():
        raise FileNotFoundError(f"{model_path}: no saved SAC model")
    model = SAC.load(model_path, device="cpu")
    env = make_env(env_name, episode_steps)
    successes, fractions = 0, []
    for k in range(episodes):
        obs, info = env.reset(seed=seed + k)
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        successes += bool(info["success"])
        fractions.append(float(info["opened_fraction"]))
    env.close()
    return {
        "env": env_name,
        "episodes": episodes,
        "successes": successes,
        "mean_opened_fraction": round(float(np.mean(fractions)), 3),
        "seeds": [seed, seed + episodes - 1],
    }
