"""The Gymnasium environment: it passes Gymnasium's own checker, is deterministic under a seed,
rewards only newly sensed touchable contour, and drives the pulling planner one primitive per step
to the same run the bench makes; both reference agents run through it."""

from __future__ import annotations

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import pullsense
from pullsense.gym import KINDS, PlannerAgent, RandomAgent, TactileExploreEnv, episode

SEEDS = (600000, 600050)


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        # check_env's advice on unbounded observations and a Box not in [-1, 1].
        warnings.simplefilter("ignore", UserWarning)
        yield


@pytest.mark.parametrize("dict_obs", [False, True])
def test_the_environment_passes_gymnasiums_checker(dict_obs):
    env = gymnasium.make("pullsense/TactileExplore-v0", family="mixed", seeds=SEEDS, dict_obs=dict_obs)
    check_env(env.unwrapped)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    assert set(info["setup"]) == {"lids", "eps", "arm"}


def test_reset_with_a_seed_gives_the_same_episode():
    def roll(seed):
        env = TactileExploreEnv(family="mixed", seeds=SEEDS, max_primitives=40)
        obs, info = env.reset(seed=seed)
        agent = RandomAgent(seed=7)
        out = [info["world"], obs.tolist()]
        done = False
        while not done:
            obs, r, term, trunc, info = env.step(agent.act(obs, info))
            out.append((r, obs.tolist()))
            done = term or trunc
        return out

    a, b = roll(11), roll(11)
    assert a == b
    assert roll(12)[0] != a[0] or roll(12) != a


def test_the_reward_is_newly_sensed_touchable_length():
    env = TactileExploreEnv(family="pits", seeds=SEEDS)
    obs, info = env.reset(options={"world_seed": 600001})
    (ax, ay), (bx, by) = info["setup"]["lids"][0]
    probe = info["setup"]["arm"]["probe_m"]
    above = [(ax + bx) / 2, max(ay, by) + probe + 0.02, -np.pi / 2, 0.01]
    obs, r, *_ = env.step({"kind": KINDS.index("move-free"), "stop": 0, "x": above})
    assert r == 0.0, "a free move above the lid senses nothing"
    down = {"kind": KINDS.index("insert"), "stop": 0, "x": [0.0, 0.0, 1.0, 0.0]}
    obs, r, _, _, info = env.step(down)
    assert info["reply"].end == "contact" and r > 0.0
    assert info["covered_m"] == pytest.approx(r)
    obs, r, _, _, info = env.step(down)
    assert r == 0.0, "touching the same point again senses nothing new"
    obs, r, term, trunc, info = env.step({"kind": 0, "stop": 0, "x": [0.0] * 4})
    assert term and not trunc and r == 0.0


def test_the_budget_truncates():
    env = TactileExploreEnv(family="mixed", seeds=SEEDS, max_primitives=5)
    r = episode(env, RandomAgent(0), options={"world_seed": 600002})
    assert r["ended"] == "budget" and r["primitives"] == 5


def test_the_pulling_planner_stepped_is_the_benchs_run():
    env = TactileExploreEnv(family="mixed", seeds=SEEDS, max_primitives=100_000)
    for s in (600003, 600004):
        agent = PlannerAgent("pulling")
        r = episode(env, agent, options={"world_seed": s})
        rec = pullsense.run(pullsense.World.generate(s, "mixed"), backend="ideal")
        assert r["ended"] == "done" and agent.driver.complete
        assert r["primitives"] == rec["primitives"]
        assert r["score_coverage"] == pytest.approx(rec["coverage"], abs=1e-6)
        assert r["coverage"] > 0.95, "what it traced, its contacts sensed"


def test_a_python_planner_drives_the_environment_too():
    class OnePoke:
        name = "one-poke-gym"

        def explore(self, probe, setup):
            (ax, ay), (bx, by) = setup["lids"][0]
            probe.move_free(0.01, ((ax + bx) / 2, max(ay, by) + setup["arm"]["probe_m"] + 0.02), -np.pi / 2)
            t = probe.insert(1.0)
            return {"w1": [[t["sensors"]["tip_point"]]] if t["sensors"]["tip_point"] else []}

    env = TactileExploreEnv(family="pits", seeds=SEEDS)
    r = episode(env, PlannerAgent(OnePoke()), options={"world_seed": 600001})
    assert r["ended"] == "done" and r["primitives"] == 2 and r["return_m"] > 0


def test_bad_actions_and_arguments_raise_one_line_errors():
    env = TactileExploreEnv(family="mixed", seeds=SEEDS)
    env.reset(seed=0)
    with pytest.raises(pullsense.PullsenseError, match=r"kind 12 .*\[rule: kind\]"):
        env.step({"kind": 12, "stop": 0, "x": [0.0] * 4})
    with pytest.raises(pullsense.PullsenseError, match=r"x\[1\] = NaN .*\[rule: finite\]"):
        env.step({"kind": 1, "stop": 0, "x": [0.0, float("nan"), 0.0, 0.0]})
    with pytest.raises(pullsense.PullsenseError, match=r"\[rule: seed-range\]"):
        TactileExploreEnv(seeds=(5, 5))
    with pytest.raises(pullsense.PullsenseError, match="unknown family"):
        TactileExploreEnv(family="bowls")


def test_the_command_line_prints_the_returns(capsys):
    from pullsense.gym import _main

    assert _main(["--agent", "pulling", "--seeds", "600005:600007"]) == 0
    out = capsys.readouterr().out
    assert "ended by done 2, by budget 0" in out and "scored: coverage" in out
    assert _main(["--agent", "random", "--seeds", "600005:600006", "--max-primitives", "3"]) == 0
    assert "ended by done 0, by budget 1" in capsys.readouterr().out
    assert _main(["--seeds", "x"]) == 2
    assert "[rule: seed-range]" in capsys.readouterr().err
