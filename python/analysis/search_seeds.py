#!/usr/bin/env python3
"""Does the one-camera search hold whatever the seed? For each study and seed, the paper's
staged grid (500, 250, 100 mm), a dense 100 mm grid and `plan --cameras 1` (the default
budgets) on the analytic objective: does the plan reach at most each grid's error, with no more
evaluations than the paper's grid and at most 1.5 % of the dense grid's?

    PYTHONPATH=build/release/python /usr/bin/python3 python/analysis/search_seeds.py \
        studies/paper/scene.yaml:1-20 studies/second/scene.yaml:1-10 --out docs/search-seeds

Each argument is STUDY[:SEEDS]. Writes seeds.csv (one row per study and seed) and prints the
summary per study: wins over each grid, and the plan's error, median and range. With
--algorithms, also the plan of every pairing of NLopt's global and local algorithms over the
seeds (algorithms.csv).
"""
import argparse
import copy
import csv
import os
import statistics

import throwcam
from plan_seeds import seed_list


def best(grid):
    return float(grid["total_error_mm"][grid["best_total"]]), int(grid["evaluations"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("studies", nargs="+", help="STUDY[:SEEDS], e.g. studies/paper/scene.yaml:1-20")
    ap.add_argument("--out", default="docs/search-seeds")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--algorithms", action="store_true",
                    help="also every global + local pairing of NLopt, over the same seeds")
    args = ap.parse_args()
    rows = []
    for spec in args.studies:
        path, _, seeds = spec.partition(":")
        base = throwcam.load_study(path).to_dict()
        for seed in seed_list(seeds or "1-10"):
            d = copy.deepcopy(base)
            d["seed"] = seed
            study = throwcam.load_study(d)
            paper_mm, paper_evals = best(throwcam.grid(study, threads=args.threads))
            dense_mm, dense_evals = best(throwcam.grid(study, spacing_mm=100, threads=args.threads))
            plan = throwcam.plan(study, cameras=1, validate_throws=0, threads=args.threads)
            row = {"study": base["name"], "seed": seed,
                   "paper_grid_mm": paper_mm, "paper_grid_evaluations": paper_evals,
                   "dense_100mm_mm": dense_mm, "dense_100mm_evaluations": dense_evals,
                   "plan_mm": plan["total_error_mm"], "plan_evaluations": plan["evaluations"],
                   "position_m": " ".join("%.3f" % v for v in plan["cameras"][0]["position_m"])}
            row["beats_paper_grid"] = int(row["plan_mm"] <= paper_mm and
                                          row["plan_evaluations"] <= paper_evals)
            row["beats_dense_grid"] = int(row["plan_mm"] <= dense_mm and
                                          row["plan_evaluations"] <= 0.015 * dense_evals)
            rows.append(row)
            print("%s seed %d: paper grid %.3f mm (%d), dense %.3f mm (%d), plan %.3f mm (%d)" % (
                base["name"], seed, paper_mm, paper_evals, dense_mm, dense_evals,
                row["plan_mm"], row["plan_evaluations"]), flush=True)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "seeds.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    for name in dict.fromkeys(r["study"] for r in rows):
        sel = [r for r in rows if r["study"] == name]
        plans = sorted(r["plan_mm"] for r in sel)
        print("%s: %d seeds; beats the paper's grid on %d, the dense 100 mm grid on %d; plan "
              "%.3f mm median (%.3f-%.3f), %d-%d evaluations" % (
                  name, len(sel), sum(r["beats_paper_grid"] for r in sel),
                  sum(r["beats_dense_grid"] for r in sel), statistics.median(plans), plans[0],
                  plans[-1], min(r["plan_evaluations"] for r in sel),
                  max(r["plan_evaluations"] for r in sel)))
    if args.algorithms:
        algorithms(args)


PAIRINGS = [("ISRES", "SBPLX"), ("DIRECT_L", "SBPLX"), ("CRS2", "SBPLX"), ("MLSL", "SBPLX"),
            ("ISRES", "BOBYQA"), ("ISRES", "COBYLA")]


def algorithms(args):
    rows = []
    for spec in args.studies:
        path, _, seeds = spec.partition(":")
        base = throwcam.load_study(path).to_dict()
        for g, l in PAIRINGS:
            values, evals = [], []
            for seed in seed_list(seeds or "1-10"):
                d = copy.deepcopy(base)
                d["seed"] = seed
                p = throwcam.plan(throwcam.load_study(d), cameras=1, global_search=g,
                                  local_search=l, validate_throws=0, threads=args.threads)
                values.append(p["total_error_mm"])
                evals.append(p["evaluations"])
                rows.append({"study": base["name"], "global": g, "local": l, "seed": seed,
                             "plan_mm": p["total_error_mm"], "evaluations": p["evaluations"]})
            values.sort()
            print("%s, %s + %s: %.3f mm median (%.3f-%.3f), %d-%d evaluations" % (
                base["name"], g, l, statistics.median(values), values[0], values[-1],
                min(evals), max(evals)), flush=True)
    with open(os.path.join(args.out, "algorithms.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
