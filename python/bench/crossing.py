"""What crossing into Python costs: a Gym step against the same primitive called from Rust, and
``pullsense.batch`` against the command line's ``batch`` on the same worlds.

    python python/bench/crossing.py [--worlds random:10:mixed@600000] [--physics-worlds random:3:mixed@600000]

The primitives are the pulling planner's own on each world (recorded once through the
environment; a trace replays to the distance it went), flown three ways from the start of an
episode: on the bare backend probe from Rust, through the Rust episode (the reward's bookkeeping
added), and through ``env.step`` (unwrapped, and as ``gymnasium.make`` wraps it).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import warnings

import gymnasium
import numpy as np

import pullsense
from pullsense import _pullsense
from pullsense.gym import PlannerAgent

ROOT = pathlib.Path(__file__).resolve().parents[2]


def record(env, world_seed):
    """The pulling planner's actions on one world, traces cut to the distance they went."""
    agent = PlannerAgent()
    obs, info = env.reset(options={"world_seed": world_seed})
    agent.reset(env, obs, info)
    actions = []
    while True:
        a = agent.act(obs, info)
        if a["kind"] == 0:
            return actions
        obs, _, _, trunc, info = env.step(a)
        x = [float(v) for v in a["x"]]
        if a["kind"] == 5:
            x[2] = info["reply"].to_dict()["travelled"]
        actions.append((int(a["kind"]), 0, x))
        if trunc:
            return actions


def gym_time(env, world_seed, actions, repeat):
    best = float("inf")
    for _ in range(repeat):
        env.reset(options={"world_seed": world_seed})
        acts = [{"kind": k, "stop": s, "x": np.array(x)} for k, s, x in actions]
        t = time.perf_counter()
        for a in acts:
            env.step(a)
        best = min(best, time.perf_counter() - t)
    return best


def crossing(spec, backend, repeat):
    worlds = pullsense.worlds([spec])
    family = worlds[0].name.split("-")[1]
    seeds = [int(w.name.rsplit("-", 1)[1]) for w in worlds]
    make = gymnasium.make("pullsense/TactileExplore-v0", family=family, backend=backend,
                          seeds=(min(seeds), max(seeds) + 1), max_primitives=100_000)
    raw = make.unwrapped
    tot = dict(n=0, bare=0.0, episode=0.0, unwrapped=0.0, made=0.0)
    for w, s in zip(worlds, seeds):
        actions = record(raw, s)
        bare, ep = float("inf"), float("inf")
        for _ in range(repeat):
            b, e = _pullsense.time_actions(w, actions, backend)
            bare, ep = min(bare, b), min(ep, e)
        tot["n"] += len(actions)
        tot["bare"] += bare
        tot["episode"] += ep
        tot["unwrapped"] += gym_time(raw, s, actions, repeat)
        tot["made"] += gym_time(make, s, actions, repeat)
    n = tot["n"]
    print(f"{backend}: {spec}, {n} primitives (the pulling planner's), best of {repeat}")
    for k in ("bare", "episode", "unwrapped", "made"):
        label = {"bare": "Rust, bare probe", "episode": "Rust, episode (with reward)",
                 "unwrapped": "Python env.step (unwrapped)", "made": "Python gymnasium.make env"}[k]
        print(f"  {label:<30} {1e6 * tot[k] / n:9.1f} us/primitive   {tot[k] / tot['bare']:5.2f}x bare")


def throughput(spec, backend, threads):
    exe = ROOT / "target" / "release" / "pullsense"
    with tempfile.TemporaryDirectory() as d:
        t = time.perf_counter()
        subprocess.run([str(exe), "batch", "--worlds", spec, "--backend", backend, "-j", str(threads),
                        "-q", "-o", os.path.join(d, "r.jsonl")], check=True,
                       stdout=subprocess.DEVNULL)
        cli = time.perf_counter() - t
    t = time.perf_counter()
    ws = pullsense.worlds([spec])
    recs = pullsense.batch(ws, backend=backend, threads=threads)
    py = time.perf_counter() - t
    print(f"batch {spec} on {backend}, {threads} threads: CLI {cli:.2f} s, pullsense.batch {py:.2f} s "
          f"({len(recs)} runs): Python/CLI = {py / cli:.3f}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--worlds", default="random:10:mixed@600000")
    p.add_argument("--physics-worlds", default="random:3:mixed@600000")
    p.add_argument("--batch-worlds", default="random:200:mixed@600000")
    p.add_argument("--physics-batch-worlds", default="random:8:mixed@600000")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    warnings.simplefilter("ignore")
    print(f"pullsense {pullsense.version()[0]} ({pullsense.version()[1]}), {os.cpu_count()} cores")
    crossing(a.worlds, "ideal", a.repeat)
    crossing(a.physics_worlds, "physics", a.repeat)
    throughput(a.batch_worlds, "ideal", a.threads)
    throughput(a.physics_batch_worlds, "physics", a.threads)


if __name__ == "__main__":
    sys.exit(main())
