#!/usr/bin/env python3
"""Do plans hold whatever the seed? For each study and seed, plan (1 camera; 3 cameras, joint
and greedy) as `throwcam plan` does, with its validation rounds (20 fresh throws each, up to 3
searches), then watch fresh throws no round saw through the image pipeline and ask: was every
frame the pipeline lost predicted lost or at risk by the model, and where no frame was lost, is
the measured error what the model predicted? Each plan's worst case mounted within the study's
planner.pose_tolerance is recorded beside it.

    PYTHONPATH=build/release/python /usr/bin/python3 python/analysis/plan_seeds.py \
        studies/plant/cell.yaml studies/paper/scene.yaml --seeds 1-10 --out results/plan-seeds

A frame is predicted lost when the model has no error for it (out of view, hidden) or gives it
a lost probability of at least 0.5; at risk when that probability is at least --risk. Writes
plans.csv (one row per plan) and frames.csv (every lost frame), and prints the summary.
"""
import argparse
import copy
import csv
import math
import os
import statistics
import sys

import numpy as np
import throwcam

CONFIGS = [(1, "joint"), (3, "joint"), (3, "greedy")]


def seed_list(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def fresh_views(base, seed, cameras, first, throws):
    d = copy.deepcopy(base)
    d["seed"] = seed
    d["cameras"] = [{k: c[k] for k in ("name", "position_m", "yaw_deg", "pitch_deg")}
                    for c in cameras]
    d["launch"]["throws"] = first + throws
    d.get("prediction", {}).pop("cameras", None)
    return throwcam.load_study(d)


def run_plan(base, seed, k, strategy, args):
    d = copy.deepcopy(base)
    d["seed"] = seed
    plan = throwcam.plan(throwcam.load_study(d), cameras=k, strategy=strategy,
                         validate_throws=args.round_throws, rounds=args.rounds,
                         threads=args.threads)
    # After the objective's throws and every round's validation throws.
    first = d["planner"]["objective_throws"] + args.rounds * args.round_throws
    study = fresh_views(base, seed, plan["cameras"], first, args.throws)
    image = throwcam.observe(study, sensor="image", first_throw=first, throws=args.throws,
                             threads=args.threads)
    model = throwcam.observe(study, sensor="analytic", first_throw=first, throws=args.throws,
                             threads=args.threads)
    lost = np.isnan(image["error_mm"])
    p = model["predicted_lost_probability"]
    predicted_lost = np.isnan(model["predicted_error_mm"]) | (p >= 0.5)
    at_risk = ~predicted_lost & (p >= args.risk)
    unpredicted = lost & ~predicted_lost & ~at_risk
    both = ~lost & ~np.isnan(model["predicted_error_mm"])
    ratio = float(np.mean(image["error_mm"][both]) / np.mean(model["predicted_error_mm"][both]))
    # How far sampling alone moves that ratio: a bootstrap over the fresh throws.
    throws = image["throw"]
    ids = np.unique(throws)
    measured = np.array([np.sum(image["error_mm"][both & (throws == t)]) for t in ids])
    predicted = np.array([np.sum(model["predicted_error_mm"][both & (throws == t)]) for t in ids])
    rng = np.random.default_rng(seed)
    draws = rng.integers(0, ids.size, size=(400, ids.size))
    boot = measured[draws].sum(axis=1) / predicted[draws].sum(axis=1)
    ratio_lo, ratio_hi = (float(q) for q in np.percentile(boot, [2.5, 97.5]))
    row = {
        "study": base["name"], "seed": seed, "cameras": k, "strategy": strategy,
        "planned_mm": plan["total_error_mm"],
        "measured_total_mm": image["total_error_mm"],
        "predicted_total_mm": model["predicted_total_error_mm"],
        "frames": int(lost.size), "lost": int(lost.sum()),
        "predicted_lost": int((lost & predicted_lost).sum()),
        "at_risk": int((lost & at_risk).sum()), "unpredicted": int(unpredicted.sum()),
        "expected_lost": float(np.sum(np.where(np.isnan(model["predicted_error_mm"]), 1.0, p))),
        "error_ratio": ratio, "ratio_lo95": ratio_lo, "ratio_hi95": ratio_hi,
        "rounds": len(plan["rounds"]), "validated": int(plan["validated"]),
        "mounted_nominal_mm": plan["mounting_tolerance"]["nominal_total_error_mm"],
        "mounted_worst_mm": plan["mounting_tolerance"]["worst_total_error_mm"],
        "mounted_worst_lost": plan["mounting_tolerance"]["worst_lost_frames"],
        "poses": " ".join("(%.3f %.3f %.3f)" % tuple(c["position_m"]) for c in plan["cameras"]),
    }
    frames = [{"study": base["name"], "seed": seed, "cameras": k, "strategy": strategy,
               "throw": int(image["throw"][i]), "frame": int(image["frame"][i]),
               "lost_probability": float(p[i]),
               "class": "lost" if predicted_lost[i] else "at_risk" if at_risk[i] else "unpredicted"}
              for i in np.flatnonzero(lost)]
    return row, frames


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("studies", nargs="+")
    ap.add_argument("--seeds", default="1-10", type=seed_list)
    ap.add_argument("--throws", type=int, default=20, help="fresh throws per plan")
    ap.add_argument("--risk", type=float, default=0.02,
                    help="lost probability from which a frame counts as at risk")
    ap.add_argument("--rounds", type=int, default=3, help="searches at most (throwcam plan's)")
    ap.add_argument("--round-throws", type=int, default=20,
                    help="fresh throws each round validates on")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    rows, frames = [], []
    for path in args.studies:
        base = throwcam.load_study(path).to_dict()
        for k, strategy in CONFIGS:
            for seed in args.seeds:
                row, lost = run_plan(base, seed, k, strategy, args)
                rows.append(row)
                frames += lost
                print("%s seed %d, %d %s: planned %.2f mm in %d round(s)%s, measured %.2f mm, "
                      "lost %d (unpredicted %d), error ratio %.2f (95%%: %.2f-%.2f), mounted "
                      "worst %.2f mm" % (
                          row["study"], seed, k, strategy, row["planned_mm"], row["rounds"],
                          "" if row["validated"] else " (not validated)",
                          row["measured_total_mm"], row["lost"], row["unpredicted"],
                          row["error_ratio"], row["ratio_lo95"], row["ratio_hi95"],
                          row["mounted_worst_mm"]), flush=True)
    os.makedirs(args.out, exist_ok=True)
    for name, table in (("plans.csv", rows), ("frames.csv", frames)):
        with open(os.path.join(args.out, name + ".tmp"), "w", newline="") as f:
            fields = list(table[0].keys()) if table else ["study"]
            w = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
            w.writeheader()
            w.writerows(table)
        os.replace(os.path.join(args.out, name + ".tmp"), os.path.join(args.out, name))
    print("\nstudy, plan: lost frames (unpredicted), error ratio where none lost: median (range)")
    bad = 0
    for path in args.studies:
        name = throwcam.load_study(path).to_dict()["name"]
        for k, strategy in CONFIGS:
            sel = [r for r in rows if r["study"] == name and r["cameras"] == k
                   and r["strategy"] == strategy]
            ratios = [r["error_ratio"] for r in sel if r["lost"] == 0]
            unpred = sum(r["unpredicted"] for r in sel)
            bad += unpred + sum(1 for x in ratios if not 0.8 <= x <= 1.25)
            text = ("%.2f (%.2f-%.2f)" % (statistics.median(ratios), min(ratios), max(ratios))
                    if ratios else "-")
            worst = [r["mounted_worst_mm"] / r["mounted_nominal_mm"] for r in sel]
            rounds = [r["rounds"] for r in sel]
            print("%s, %d %s: %d (%d), %s over %d seeds; rounds %d-%d, %d not validated; "
                  "mounted worst / nominal %.2f (%.2f-%.2f)" % (
                      name, k, strategy, sum(r["lost"] for r in sel), unpred, text, len(sel),
                      min(rounds), max(rounds), sum(1 for r in sel if not r["validated"]),
                      statistics.median(worst), min(worst), max(worst)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
