#!/usr/bin/env python3
"""How the avoidance reflex's turn goes, read from runs' trajectories (README "What tips the
robot, and what wedges it").

For every run folder under STUDY/runs/CONDITION/ (a `study learn` or `study track`), reads
learn_trajectory.csv or track_trajectory.csv and prints per condition:
- tips: pitch or roll past 60 deg (counted again only after the robot is back within 30 deg),
  how many came with the reflex on in the 0.5 s before, how many pitched the nose down
  (pitch > 0: hexafly's pitch is about the body's y axis, +x forward, +z up), the phases
  where they happened and each leg's contact share 0.1-0.4 s before a pitching tip;
- turns: each reflex episode's duration and yaw rate, and the heading turned before a turn
  gave up and tried the other side (an escape), with rescues from summary.json.

    python3 scripts/reflex_tips.py STUDY [STUDY ...] [--kind learn|track]
"""
import argparse
import collections
import csv
import json
import os
import statistics as st

LEGS = ["L1", "R1", "L2", "R2", "L3", "R3"]


def wrap(d):
    return (d + 180.0) % 360.0 - 180.0


def read_run(path):
    """Tips and reflex episodes of one trajectory."""
    tips, turns, escapes = [], [], []
    rows = list(csv.DictReader(open(path)))
    upright, side0, start, turned, episode, prev_h = True, 0, 0.0, 0.0, 0.0, None
    for i, r in enumerate(rows):
        t, h, side = float(r["t"]), float(r["heading_deg"]), int(r["reflex"])
        pitch, roll = float(r["pitch_deg"]), float(r["roll_deg"])
        if upright and max(abs(pitch), abs(roll)) > 60:
            upright = False
            before = rows[max(0, i - 10):i + 1]
            window = rows[max(0, i - 8):max(1, i - 2)]
            tips.append(dict(phases=(float(r["phi2"]) % 360, float(r["phi3"]) % 360),
                             reflex=any(int(x["reflex"]) for x in before), pitching=abs(pitch) >= abs(roll),
                             nose_down=pitch > 0,
                             contact={leg: sum(int(x[leg + ".contact"]) for x in window) / len(window)
                                      for leg in LEGS}))
        elif max(abs(pitch), abs(roll)) < 30:
            upright = True
        if prev_h is not None and side != 0:
            turned += wrap(h - prev_h)
        if side != side0:  # one side's turn ends: a new episode, an escape, or walking on
            episode += abs(turned)
            if side0 in (1, -1) and side in (1, -1):
                escapes.append(abs(turned))
            if side0 == 0:
                start, episode = t, 0.0
            elif side == 0 and t > start:
                turns.append((t - start, episode / (t - start)))
            turned = 0.0
        prev_h, side0 = h, side
    return tips, turns, escapes


def med(v, nd=0):
    return round(st.median(v), nd) if v else None


def report(study, kind):
    runs = os.path.join(study, "runs")
    for cond in sorted(os.listdir(runs)):
        tips, turns, escapes, rescues, per_run = [], [], [], [], []
        for seed in sorted(os.listdir(os.path.join(runs, cond))):
            d = os.path.join(runs, cond, seed)
            run_kind = kind or ("track" if os.path.exists(os.path.join(d, "track_trajectory.csv")) else "learn")
            path = os.path.join(d, run_kind + "_trajectory.csv")
            if not os.path.exists(path):
                continue
            t, u, e = read_run(path)
            tips += t
            turns += u
            escapes += e
            per_run.append(len(t))
            summary = os.path.join(d, "summary.json")
            if os.path.exists(summary):
                rescues.append(json.load(open(summary)).get("rescues", 0))
        print(f"{study} {cond}: {len(per_run)} runs, {sum(1 for n in per_run if n)} with a tip, {len(tips)} tips"
              f" (max {max(per_run, default=0)} in a run)")
        if tips:
            pitching = [x for x in tips if x["pitching"]]
            print(f"  reflex on at {sum(x['reflex'] for x in tips)}; pitching {len(pitching)}, nose down"
                  f" {sum(x['nose_down'] for x in pitching)}; phases median"
                  f" ({med([x['phases'][0] for x in tips])}, {med([x['phases'][1] for x in tips])})")
            if pitching:
                share = {leg: round(st.mean(x["contact"][leg] for x in pitching), 2) for leg in LEGS}
                print(f"  contact share 0.1-0.4 s before a pitching tip: {share}")
        print(f"  turns {len(turns)}: duration median {med([x[0] for x in turns], 1)} s, yaw rate median"
              f" {med([x[1] for x in turns], 1)} deg/s; escapes {len(escapes)} after a median"
              f" {med(escapes)} deg turned; rescues per run {rescues}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("studies", nargs="+")
    ap.add_argument("--kind", choices=["learn", "track"], default=None,
                    help="which trajectory to read (default: a run's track, or its learn if it has none; "
                         "a track run's learn is its prelearning)")
    a = ap.parse_args()
    for study in a.studies:
        report(study, a.kind)


if __name__ == "__main__":
    main()
