#!/usr/bin/env python3
"""Does planning for the catch pay? For each study and seed, plan k cameras twice — on the
paper's trajectory objective and on the catch-point objective (planner.objective: catch) — and
validate both through the image pipeline and the online estimator on the same fresh throws:
the catch point's error after planner.decision_frame frames, measured against predicted.

    PYTHONPATH=build/release/python /usr/bin/python3 python/analysis/catch_plans.py \
        studies/paper/scene.yaml studies/plant/cell.yaml --seeds 1-5 --out docs/catch-plans

Writes plans.csv (one row per plan) and prints, per study, the median and range over the seeds
of the trajectory plan's catch error over the catch plan's, and of measured/predicted.
"""
import argparse
import copy
import csv
import os
import statistics

import throwcam
from plan_seeds import seed_list


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("studies", nargs="+")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--cameras", type=int, default=3)
    ap.add_argument("--throws", type=int, default=100, help="fresh throws per validation")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for path in args.studies:
        base = throwcam.load_study(path).to_dict()
        for seed in seed_list(args.seeds):
            for objective in ("trajectory", "catch"):
                d = copy.deepcopy(base)
                d["seed"] = seed
                d.setdefault("planner", {})["objective"] = objective
                plan = throwcam.plan(throwcam.load_study(d), cameras=args.cameras,
                                     validate_throws=args.throws, threads=args.threads)
                v = plan["validation"]
                rows.append({
                    "study": base["name"], "seed": seed, "objective": objective,
                    "cameras": args.cameras, "decision_frame": v["decision_frame"],
                    "objective_mm": round(plan["total_error_mm"], 5),
                    "validated": plan["validated"], "throws": v["throws"],
                    "measured_catch_mm": round(v["measured_catch_error_mm"], 5),
                    "predicted_catch_mm": round(v["predicted_catch_error_mm"], 5),
                    "catch_ratio": round(v["measured_catch_error_mm"] /
                                         v["predicted_catch_error_mm"], 3),
                    "measured_trajectory_mm": round(v["measured_error_mm"], 4),
                    "lost_frames": v["measured_lost_frames"],
                    "lost_decision_frames": v["measured_lost_decision_frames"],
                    "poses": " ".join("(%.3f %.3f %.3f)" % tuple(c["position_m"])
                                      for c in plan["cameras"]),
                })
                print(rows[-1], flush=True)
    with open(os.path.join(args.out, "plans.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    for study in dict.fromkeys(r["study"] for r in rows):
        by = {(r["seed"], r["objective"]): r for r in rows if r["study"] == study}
        seeds = sorted({s for s, _ in by})
        gain = [by[s, "trajectory"]["measured_catch_mm"] / by[s, "catch"]["measured_catch_mm"]
                for s in seeds]
        ratio = [by[s, "catch"]["catch_ratio"] for s in seeds]
        valid = sum(by[s, "catch"]["validated"] for s in seeds)
        print(f"{study}: trajectory plan's catch error / catch plan's over seeds "
              f"{seeds[0]}-{seeds[-1]}: median {statistics.median(gain):.2f} "
              f"({min(gain):.2f}-{max(gain):.2f}); catch plan measured/predicted median "
              f"{statistics.median(ratio):.2f} ({min(ratio):.2f}-{max(ratio):.2f}); "
              f"{valid}/{len(seeds)} catch plans validate")


if __name__ == "__main__":
    main()
