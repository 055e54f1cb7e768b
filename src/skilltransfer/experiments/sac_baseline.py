"""The paper's baseline: SAC (stable-baselines3) trained on "open the drawer", then run as is on
"open the door" (direct policy transfer). Same observation and action spaces, paper's reward."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from skilltransfer.experiments.figures import pyplot, save
from skilltransfer.sim.gym_envs import (
    OpenArticulatedEnv,
    expert_action,
    open_door_env,
    open_drawer_env,
)

ENVS = {"drawer": open_drawer_env, "door": open_door_env}


def make_env(name: str, episode_steps: int) -> OpenArticulatedEnv:
    if name not in ENVS:
        raise ValueError(f"env: expected one of {', '.join(ENVS)}, not {name!r}")
    return ENVS[name](max_steps=episode_steps)


def train_sac(
    steps: int,
    out: Path,
    episode_steps: int = 250,
    seed: int = 0,
    progress: bool = True,
    checkpoint_every: int = 0,
    demos: int = 0,
    eval_episodes: int = 3,
) -> dict[str, Any]:
    """Train SAC on the drawer; writes model.zip, curve.json and curve.png to ``out``.

    Every ``checkpoint_every`` steps (when positive) a checkpoint is saved to
    ``checkpoints/sac_<steps>_steps.zip`` and the policy is run deterministically for
    ``eval_episodes`` drawer episodes (SB3's EvalCallback); the best of these by mean reward is
    ``best_model.zip``, and ``curve.json`` lists every evaluation with its drawer successes.
    SAC is unstable here: a policy that opens the drawer can be lost again later in training.

    ``demos`` > 0 first fills the replay buffer with that many episodes of :func:`expert_action`
    (SAC from demonstrations: the paper's SAC has none; this is a stronger baseline)."""
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.monitor import Monitor

    torch.set_num_threads(1)  # small MLPs: one thread is as fast and leaves the other cores free
    out.mkdir(parents=True, exist_ok=True)
    env = Monitor(make_env("drawer", episode_steps), info_keywords=("ever_opened",))
    opened: list[bool] = []
    env.results_writer = _Rows(opened)
    model = SAC(
        "MlpPolicy",
        env,
        learning_starts=min(1000, max(steps // 10, 10)),
        buffer_size=200_000,  # fixed, so a shorter run is a prefix of a longer one
        batch_size=256,
        seed=seed,
        device="cpu",
        verbose=0,
    )
    from stable_baselines3.common.callbacks import CheckpointCallback, EvalCallback

    demo_opened = _add_demonstrations(model, demos, episode_steps, seed) if demos else []

    callbacks, evaluator = [], None
    if checkpoint_every > 0:
        callbacks.append(
            CheckpointCallback(checkpoint_every, str(out / "checkpoints"), name_prefix="sac")
        )
        evaluator = EvalCallback(
            Monitor(make_env("drawer", episode_steps)),
            n_eval_episodes=eval_episodes,
            eval_freq=checkpoint_every,
            best_model_save_path=str(out),
            log_path=str(out / "evaluations"),
            deterministic=True,
            verbose=0,
        )
        callbacks.append(evaluator)
    model.learn(total_timesteps=steps, progress_bar=progress, callback=callbacks)
    model.save(out / "model.zip")
    evaluations = []
    if evaluator is not None:
        for step, returns, successes in zip(
            evaluator.evaluations_timesteps,
            evaluator.evaluations_results,
            evaluator.evaluations_successes,
            strict=True,
        ):
            evaluations.append(
                {
                    "steps": int(step),
                    "mean_reward": round(float(np.mean(returns)), 2),
                    "drawer_opened": int(sum(successes)),
                    "episodes": len(successes),
                }
            )
        evaluator.eval_env.close()
    rewards = [float(r) for r in env.get_episode_rewards()]
    lengths = [int(n) for n in env.get_episode_lengths()]
    curve = {
        "steps": steps,
        "episode_steps": episode_steps,
        "seed": seed,
        "episode_rewards": rewards,
        "episode_lengths": lengths,
        "episode_opened": opened,
        "demos": demos,
        "demos_opened": sum(demo_opened),
        "evaluations": evaluations,
        "best_model": str(out / "best_model.zip") if evaluations else None,
    }
    (out / "curve.json").write_text(json.dumps(curve, indent=2))
    _plot_curve(rewards, out / "curve.png", opened)
    env.close()
    return curve


def _add_demonstrations(model, episodes: int, episode_steps: int, seed: int) -> list[bool]:
    """Run the expert (with Gaussian action noise, sigma 0.1) and store its transitions in the
    replay buffer; fixed-length episodes end as time-outs, not terminals."""
    env = make_env("drawer", episode_steps)
    rng = np.random.default_rng(seed)
    opened = []
    for k in range(episodes):
        obs, _ = env.reset(seed=10_000 + seed * 1000 + k)
        phase, info = 0, {}
        for _ in range(episode_steps):
            action, phase = expert_action(env, obs, phase)
            action = np.clip(action + rng.normal(0.0, 0.1, 4), -1.0, 1.0).astype(np.float32)
            nxt, reward, terminated, truncated, info = env.step(action)
            end = terminated or truncated
            model.replay_buffer.add(
                obs[None],
                nxt[None],
                action[None],
                np.array([reward]),
                np.array([end]),
                [{"TimeLimit.truncated": truncated and not terminated}],
            )
            obs = nxt
            if end:
                break
        opened.append(bool(info.get("ever_opened", False)))
    env.close()
    return opened


class _Rows:
    """Stands in for Monitor's CSV writer: keeps whether each episode opened the joint."""

    def __init__(self, opened: list[bool]):
        self.opened = opened

    def write_row(self, info: dict) -> None:
        self.opened.append(bool(info["ever_opened"]))

    def close(self) -> None:
        pass


def _plot_curve(rewards: list[float], path: Path, opened: list[bool] | None = None) -> None:
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(5.5, 3.2))
    ax.plot(rewards, lw=0.8, label="episode reward")
    k = max(len(rewards) // 20, 5)
    if len(rewards) >= k:
        ax.plot(
            np.arange(k - 1, len(rewards)),
            np.convolve(rewards, np.ones(k) / k, "valid"),
            label=f"mean of {k}",
        )
    ax.set_xlabel("episode")
    ax.set_ylabel("reward")
    ax.set_title("SAC on open the drawer")
    if opened and len(opened) >= k:
        right = ax.twinx()
        rate = np.convolve(np.asarray(opened, float), np.ones(k) / k, "valid")
        right.plot(np.arange(k - 1, len(opened)), rate, color="tab:green", lw=1, label="opened")
        right.set_ylim(0, 1.05)
        right.set_ylabel(f"opened >= 70%, mean of {k}", color="tab:green")
    ax.legend(loc="upper left")
    save(fig, path)


def evaluate(
    model_path: Path,
    env_name: str,
    episodes: int,
    episode_steps: int = 250,
    seed: int = 1000,
    progress: Callable | None = None,
) -> dict[str, Any]:
    """Successes of a saved SAC policy (deterministic actions) on ``env_name``, seeds
    ``seed .. seed + episodes - 1``; an episode succeeds when the joint is opened at least 70% at
    any step. ``progress(iterable, description)`` wraps the episode loop."""
    from stable_baselines3 import SAC

    if not model_path.is_file():
        raise FileNotFoundError(f"{model_path}: no saved SAC model")
    model = SAC.load(model_path, device="cpu")
    env = make_env(env_name, episode_steps)
    track = progress or (lambda it, description: it)
    rows = []
    for k in track(range(episodes), description=f"SAC on the {env_name}"):
        obs, info = env.reset(seed=seed + k)
        done, best = False, 0.0
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            best = max(best, float(info["opened_fraction"]))
            done = terminated or truncated
        rows.append(
            {
                "seed": seed + k,
                "success": bool(info["ever_opened"]),
                "opened_fraction": round(float(info["opened_fraction"]), 4),
                "max_opened_fraction": round(best, 4),
            }
        )
    env.close()
    return {
        "env": env_name,
        "episodes": episodes,
        "successes": sum(r["success"] for r in rows),
        "mean_opened_fraction": round(float(np.mean([r["opened_fraction"] for r in rows])), 3),
        "seeds": [seed, seed + episodes - 1],
        "per_episode": rows,
    }
