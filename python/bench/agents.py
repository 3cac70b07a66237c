"""The reference agents beside the planners, on one seed range: the pulling planner and the raster
example through the bench (their records, scored by the oracle), and the pulling planner driven
step by step and the random agent through ``TactileExplore-v0`` (their returns).

    python python/bench/agents.py --seeds 600000:600020 --backend ideal [--out DIR]

Needs the raster example built (``cargo build --release --example raster``). Prints one markdown
table with what made it; with ``--out``, keeps the records and the episodes there.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import warnings

import pullsense
from pullsense.gym import PlannerAgent, RandomAgent, TactileExploreEnv, episode

ROOT = pathlib.Path(__file__).resolve().parents[2]


def records(path):
    with open(path) as f:
        return [r for r in (json.loads(line) for line in f) if "world" in r]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seeds", default="600000:600020", help="FIRST:END (END excluded)")
    p.add_argument("--family", default="mixed")
    p.add_argument("--backend", choices=["ideal", "physics"], default="ideal")
    p.add_argument("--max-primitives", type=int, default=1000, help="the random agent's budget")
    p.add_argument("--out", help="keep the records and episodes in this directory")
    a = p.parse_args()
    warnings.simplefilter("ignore")
    lo, hi = (int(v) for v in a.seeds.split(":"))
    n = hi - lo
    out = a.out or tempfile.mkdtemp()
    os.makedirs(out, exist_ok=True)
    exe = ROOT / "target" / "release" / "examples" / "raster"
    rec_path = os.path.join(out, f"raster-pulling-{a.backend}.jsonl")
    subprocess.run([str(exe), "--worlds", f"random:{n}:{a.family}@{lo}", "--backend", a.backend,
                    "--out", rec_path], check=True, stdout=subprocess.DEVNULL)
    by = {}
    for r in records(rec_path):
        by.setdefault(r["strategy"], []).append(r)
    rows = []
    for name in ("pulling", "raster"):
        rs = by[name]
        rows.append((f"`{name}` strategy", "bench (`batch`)",
                     f"{sum(pullsense.succeeded(r) for r in rs)}/{len(rs)}",
                     f"{statistics.mean(r['coverage'] for r in rs):.3f}", "–", "–",
                     f"{statistics.median(r['primitives'] for r in rs):.0f}"))
    for label, make, budget in (
        ("pulling planner, stepped", lambda: PlannerAgent("pulling"), 1_000_000),
        ("random agent", lambda: RandomAgent(0), a.max_primitives),
    ):
        env = TactileExploreEnv(family=a.family, seeds=(lo, hi), backend=a.backend,
                                max_primitives=budget)
        agent = make()
        eps = [episode(env, agent, options={"world_seed": s}) for s in range(lo, hi)]
        with open(os.path.join(out, f"{label.split()[0]}-{label.split()[-1]}-{a.backend}.jsonl"), "w") as f:
            for e in eps:
                f.write(json.dumps(e) + "\n")
        scored = [e["score_coverage"] for e in eps if "score_coverage" in e]
        rows.append((label, f"`TactileExplore-v0` ({'done' if budget > a.max_primitives else f'budget {budget}'})",
                     "–", f"{statistics.mean(scored):.3f}" if scored else "–",
                     f"{statistics.mean(e['coverage'] for e in eps):.3f}",
                     f"{1000 * statistics.mean(e['return_m'] for e in eps):.1f}",
                     f"{statistics.median(e['primitives'] for e in eps):.0f}"))
    version, commit = pullsense.version()
    print(f"`python python/bench/agents.py --seeds {lo}:{hi} --family {a.family} --backend {a.backend}"
          f" --max-primitives {a.max_primitives}`: pullsense {version} ({commit[:12]}), {n} worlds "
          f"`{a.family}` seeds {lo}–{hi - 1} ({'evaluation' if lo >= 1_000_000 else 'development'}), "
          f"{a.backend} backend, one run per world and method.\n")
    print("| method | through | success | coverage (scored output) | sensed coverage | return (mm, mean) | primitives (median) |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
