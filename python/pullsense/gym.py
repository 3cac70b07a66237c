"""The Gymnasium environment ``pullsense/TactileExplore-v0`` and its two reference agents.

One step is one probe primitive (insert, swing, rotate, a rotation-freedom probe, a trace under
the end-joint torque with a stop rule, a free move); the observation is the sensors (joint angles,
speeds, the end-joint torque, tactile contacts in a fixed-size array) and the lids; the reward is
the touchable length, in metres, that the step's sensed contacts newly came within
``max(eps, 1 mm)`` of, scored against the oracle. An episode ends when the agent sends ``done``
(``terminated``) or after ``max_primitives`` primitives (``truncated``).

>>> import gymnasium, pullsense
>>> env = gymnasium.make("pullsense/TactileExplore-v0", family="pits", seeds=(600000, 600100))
>>> obs, info = env.reset(seed=1)
>>> obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Actions are ``{"kind": int, "stop": int, "x": 4 floats}`` (metres and radians; see
``docs/gym.md`` for what ``x`` means per kind). A trace may also carry ``"stop_fn"``: a callable
``sensors dict -> bool`` called at every sample that ends the trace on True (or a
:class:`PlannerAgent`'s driver), which is how a planner with its own stop rule drives the
environment.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import _pullsense

KINDS: Tuple[str, ...] = tuple(_pullsense.EnvCore.kinds())
"""Action kinds by code: ``done``, ``insert``, ``swing``, ``rotate-by``, ``rotation-freedom``,
``trace``, ``move-free``, ``move-through``, ``cruise``."""

STOPS: Tuple[str, ...] = ("distance", "tip-lost", "side-contact")
"""A trace's stop rules by code."""

ENDS: Tuple[str, ...] = ("none", "contact", "limit", "blocked", "timeout", "stopped")
"""``obs["last_end"]`` by code: how the last primitive ended (``none`` before the first and after
a rotation-freedom probe)."""

FACES: Tuple[str, ...] = ("left", "right", "tip")
"""``obs["contacts"][:, 1]`` by code."""

_HEAD = 18
_X_LOW = np.array([-1.0, -1.0, -math.pi, -1.0])
_X_HIGH = np.array([1.0, 1.0, math.pi, 1.0])


def _box(*shape: int) -> spaces.Box:
    return spaces.Box(-np.inf, np.inf, shape=shape, dtype=np.float64)


class TactileExploreEnv(gym.Env):
    """Explore one concave world per episode with a probe on a planar arm, one primitive per step.

    Worlds are drawn from ``family`` with seeds in ``[seeds[0], seeds[1])`` (or from ``worlds``,
    a list of :class:`pullsense.World` or world files); ``reset(options={"world_seed": s})``
    picks one. ``backend`` is ``"ideal"`` (exact geometry) or ``"physics"`` (the rapier rig with
    static and kinetic friction); ``config`` overrides the configuration like
    :func:`pullsense.run`; ``noise_seed`` seeds the sensor noise (0, as in a batch).

    The observation is one float64 vector (``dict_obs=False``, the default: what a policy
    network takes, and the cheapest to make) or a dict of named parts (``dict_obs=True``;
    :meth:`unflatten` turns the vector into the same dict). The vector's layout: joint angles
    (3), joint speeds (3), end-joint torque, joint position (2), joint velocity (2), probe
    direction (2), time, ``last_end`` (a code of :data:`ENDS`), ``travelled``, the rotation
    freedom (ccw, cw), then ``max_contacts`` rows of ``(s_m, face code, normal force, offset)``,
    their mask, ``max_lids`` rows of ``(ax, ay, bx, by)`` and their mask.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        family: str = "mixed",
        seeds: Tuple[int, int] = (0, 1_000_000),
        backend: str = "ideal",
        config: Any = None,
        max_primitives: int = 1000,
        max_contacts: int = 8,
        max_lids: int = 4,
        worlds: Optional[Sequence[Union[str, "_pullsense.World"]]] = None,
        noise_seed: int = 0,
        dict_obs: bool = False,
    ) -> None:
        lo, hi = int(seeds[0]), int(seeds[1])
        if not 0 <= lo < hi:
            raise _pullsense.PullsenseError(
                f"TactileExplore: seeds ({lo}, {hi}) must be 0 <= first < second [rule: seed-range]"
            )
        if max_primitives < 1:
            raise _pullsense.PullsenseError(
                f"TactileExplore: max_primitives = {max_primitives} must be at least 1 [rule: budget]"
            )
        self.family, self.seeds, self.backend, self.config = family, (lo, hi), backend, config
        self.max_primitives, self.noise_seed = int(max_primitives), int(noise_seed)
        self._k, self._l = int(max_contacts), int(max_lids)
        self._worlds = [
            w if isinstance(w, _pullsense.World) else _pullsense.World.load(str(w)) for w in worlds
        ] if worlds is not None else None
        if self._worlds is not None and not self._worlds:
            raise _pullsense.PullsenseError("TactileExplore: worlds is empty [rule: worlds]")
        # Validate the family and the configuration now, not at the first reset.
        _pullsense.World.generate(lo, family) if self._worlds is None else None
        K, L = self._k, self._l
        self.dict_obs = bool(dict_obs)
        self.obs_size = _HEAD + 5 * K + 5 * L
        self.observation_space = spaces.Dict(
            {
                "joint_angles": _box(3),
                "joint_speeds": _box(3),
                "end_torque": _box(1),
                "joint_pos": _box(2),
                "joint_vel": _box(2),
                "probe_dir": _box(2),
                "time": _box(1),
                "last_end": spaces.Discrete(len(ENDS)),
                "travelled": _box(1),
                "freedom": spaces.MultiBinary(2),
                "contacts": _box(K, 4),
                "contact_mask": spaces.MultiBinary(K),
                "lids": _box(L, 4),
                "lid_mask": spaces.MultiBinary(L),
            }
        ) if self.dict_obs else _box(self.obs_size)
        self.action_space = spaces.Dict(
            {
                "kind": spaces.Discrete(len(KINDS)),
                "stop": spaces.Discrete(len(STOPS)),
                "x": spaces.Box(_X_LOW, _X_HIGH, dtype=np.float64),
            }
        )
        self.core: Optional[_pullsense.EnvCore] = None
        self._obs: Any = None
        self._world, self._touchable = "", 0.0

    def _unpack(self, raw: bytes) -> Any:
        a = np.frombuffer(raw, dtype=np.float64)
        return self.unflatten(a) if self.dict_obs else a

    def unflatten(self, a: np.ndarray) -> Dict[str, Any]:
        """A flat observation as the dict of its named parts (what ``dict_obs=True`` gives)."""
        K, L = self._k, self._l
        c0 = _HEAD
        m0 = c0 + 4 * K
        l0 = m0 + K
        n0 = l0 + 4 * L
        return {
            "joint_angles": a[0:3],
            "joint_speeds": a[3:6],
            "end_torque": a[6:7],
            "joint_pos": a[7:9],
            "joint_vel": a[9:11],
            "probe_dir": a[11:13],
            "time": a[13:14],
            "last_end": np.int64(a[14]),
            "travelled": a[15:16],
            "freedom": a[16:18].astype(np.int8),
            "contacts": a[c0:m0].reshape(K, 4),
            "contact_mask": a[m0:l0].astype(np.int8),
            "lids": a[l0:n0].reshape(L, 4),
            "lid_mask": a[n0 : n0 + L].astype(np.int8),
        }

    def _info(self, reply: Optional["_pullsense.Reply"]) -> Dict[str, Any]:
        core = self.core
        assert core is not None
        return {
            "world": core.world,
            "reply": reply,
            "primitives": core.primitives,
            "sim_time_s": core.sim_time_s,
            "covered_m": core.covered_m,
            "touchable_m": core.touchable_m,
            "coverage": core.coverage,
        }

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
    ) -> Tuple[Dict[str, Any], Dict[str, Any]]:
        """Draw a world (``options["world_seed"]`` or ``options["world_index"]`` picks one) and
        start an episode on it; the info has ``world``, ``setup`` (lids, eps, arm) and the
        episode's running metrics."""
        super().reset(seed=seed)
        options = options or {}
        if self._worlds is not None:
            i = options.get("world_index")
            i = int(self.np_random.integers(len(self._worlds))) if i is None else int(i)
            world = self._worlds[i]
        else:
            s = options.get("world_seed")
            lo, hi = self.seeds
            s = int(self.np_random.integers(lo, hi)) if s is None else int(s)
            world = _pullsense.World.generate(s, self.family)
        self.core = _pullsense.EnvCore(
            world, self.backend, self.config, self.noise_seed, self._k, self._l
        )
        self._obs = self._unpack(self.core.observe())
        self._world, self._touchable = self.core.world, self.core.touchable_m
        info = self._info(None)
        info["setup"] = self.core.setup()
        return self._obs, info

    def step(
        self, action: Dict[str, Any]
    ) -> Tuple[Dict[str, Any], float, bool, bool, Dict[str, Any]]:
        """Fly one primitive; the reward is the touchable length (metres) newly covered."""
        if self.core is None:
            raise _pullsense.PullsenseError("TactileExplore: step before reset [rule: reset-first]")
        kind = action["kind"]
        if kind == 0:
            assert self._obs is not None
            return self._obs, 0.0, True, False, self._info(None)
        x = action["x"]
        if type(x) is not list:
            x = x.tolist() if hasattr(x, "tolist") else [float(v) for v in x]
        raw, reward, reply, n, t, covered, coverage = self.core.step(
            kind, action.get("stop", 0), x, action.get("stop_fn")
        )
        self._obs = self._unpack(raw)
        info = {
            "world": self._world,
            "reply": reply,
            "primitives": n,
            "sim_time_s": t,
            "covered_m": covered,
            "touchable_m": self._touchable,
            "coverage": coverage,
        }
        return self._obs, reward, False, n >= self.max_primitives, info


class RandomAgent:
    """Uniform random primitives: a kind other than ``done`` and its parameters drawn uniformly
    from the action space (seeded), until the budget runs out."""

    def __init__(self, seed: int = 0) -> None:
        self.rng = np.random.default_rng(seed)

    def reset(self, env: gym.Env, obs: Dict[str, Any], info: Dict[str, Any]) -> None:
        """Nothing to remember between episodes."""

    def act(self, obs: Dict[str, Any], info: Dict[str, Any]) -> Dict[str, Any]:
        return {
            "kind": int(self.rng.integers(1, len(KINDS))),
            "stop": int(self.rng.integers(len(STOPS))),
            "x": self.rng.uniform(_X_LOW, _X_HIGH),
        }


class PlannerAgent:
    """A registered strategy (by default the pulling planner of Kaneko & Tsuji) driven one
    primitive per step: each action is the primitive the planner asks for, each step's reply is
    handed back to it, its traces stop by its own rule; ``done`` when the planner returns."""

    def __init__(self, strategy: Any = "pulling") -> None:
        self.strategy = strategy
        self.driver: Optional[_pullsense.Driver] = None
        self._core: Optional[_pullsense.EnvCore] = None

    def reset(self, env: gym.Env, obs: Dict[str, Any], info: Dict[str, Any]) -> None:
        core = env.unwrapped.core
        self._core = core
        self.driver = core.drive(self.strategy)

    def act(self, obs: Dict[str, Any], info: Dict[str, Any]) -> Dict[str, Any]:
        assert self.driver is not None, "reset the agent with the environment first"
        nxt = self.driver.act(info.get("reply"))
        if nxt is None:
            return {"kind": 0, "stop": 0, "x": np.zeros(4)}
        kind, stop, x = nxt
        return {"kind": kind, "stop": stop, "x": np.array(x), "stop_fn": self.driver}

    def metrics(self) -> Optional[Dict[str, Any]]:
        """The oracle's scores of what the planner returned (a run record's ``metrics``), once it
        has."""
        if self.driver is None or self._core is None:
            return None
        return self._core.score(self.driver)


def episode(env: gym.Env, agent: Any, options: Optional[Dict[str, Any]] = None,
            seed: Optional[int] = None) -> Dict[str, Any]:
    """Run one episode of ``agent`` (``reset(env, obs, info)`` and ``act(obs, info)``): its
    world, return (metres), sensed coverage, primitives, simulated time and how it ended."""
    obs, info = env.reset(seed=seed, options=options)
    agent.reset(env, obs, info)
    total, terminated, truncated = 0.0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(agent.act(obs, info))
        total += reward
    out = {
        "world": info["world"],
        "return_m": total,
        "coverage": info["coverage"],
        "touchable_m": info["touchable_m"],
        "primitives": info["primitives"],
        "sim_time_s": info["sim_time_s"],
        "ended": "done" if terminated else "budget",
    }
    m = agent.metrics() if hasattr(agent, "metrics") else None
    if m is not None:
        out["score_coverage"] = m["coverage"]
    return out


def _main(argv: Optional[List[str]] = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m pullsense.gym",
        description="Run a reference agent on TactileExplore-v0 over a seed range and print its returns.",
        epilog="example: python -m pullsense.gym --agent pulling --family mixed --seeds 600000:600020 --backend ideal",
    )
    p.add_argument("--agent", choices=["random", "pulling", "pushing", "naive"], default="pulling")
    p.add_argument("--family", default="mixed")
    p.add_argument("--seeds", default="600000:600020", help="world seeds FIRST:END (END excluded)")
    p.add_argument("--backend", choices=["ideal", "physics"], default="ideal")
    p.add_argument("--max-primitives", type=int, default=None,
                   help="the episode budget (default: 1000 for the random agent; none for a planner, "
                        "which keeps its own)")
    p.add_argument("--agent-seed", type=int, default=0, help="the random agent's seed")
    p.add_argument("--out", help="write one JSON line per episode here")
    a = p.parse_args(argv)
    try:
        lo, hi = (int(v) for v in a.seeds.split(":"))
    except ValueError:
        print(f"--seeds: `{a.seeds}` is not FIRST:END [rule: seed-range]", file=sys.stderr)
        return 2
    try:
        budget = a.max_primitives or (1000 if a.agent == "random" else 1_000_000_000)
        env = TactileExploreEnv(family=a.family, seeds=(lo, hi), backend=a.backend,
                                max_primitives=budget)
    except _pullsense.PullsenseError as e:
        print(e, file=sys.stderr)
        return 2
    agent: Any = RandomAgent(a.agent_seed) if a.agent == "random" else PlannerAgent(a.agent)
    rows = []
    import json

    sink = open(a.out, "w") if a.out else None
    for s in range(lo, hi):
        r = episode(env, agent, options={"world_seed": s})
        rows.append(r)
        if sink:
            sink.write(json.dumps(r) + "\n")
            sink.flush()
        if sys.stderr.isatty():
            print(f"\r{len(rows)}/{hi - lo}", end="", file=sys.stderr)
    if sink:
        sink.close()
    if sys.stderr.isatty():
        print(file=sys.stderr)
    rets = [r["return_m"] for r in rows]
    cov = [r["coverage"] for r in rows]
    prims = [r["primitives"] for r in rows]
    done = sum(r["ended"] == "done" for r in rows)
    print(f"agent {a.agent} on {a.family} seeds {lo}..{hi - 1} ({len(rows)} episodes, {a.backend}):")
    print(f"  return (m of touchable contour sensed): mean {statistics.mean(rets):.4f}, "
          f"median {statistics.median(rets):.4f}")
    print(f"  sensed coverage: mean {statistics.mean(cov):.3f}, median {statistics.median(cov):.3f}, "
          f"episodes >= 0.95: {sum(c >= 0.95 for c in cov)}/{len(cov)}")
    print(f"  primitives: median {statistics.median(prims):.0f}; ended by done {done}, by budget {len(rows) - done}")
    sc = [r["score_coverage"] for r in rows if "score_coverage" in r]
    if sc:
        print(f"  the planner's own output scored: coverage mean {statistics.mean(sc):.3f} "
              f"({len(sc)} finished)")
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
