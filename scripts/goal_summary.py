#!/usr/bin/env python3
"""Summarises repeated iq_run runs of goto scenarios: per task, in how many runs it ended done with
the robot's ground-truth end position within --within metres of where its task sent it
(report.json's end_distance_m), and the time to coalition and the time to the goal.

    scripts/goal_summary.py --within 0.4 RUN_DIR [RUN_DIR ...]

Each RUN_DIR is an iq_run --out folder (it holds report.json). Prints a markdown table."""
import argparse
import json
import os
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="iq_run output folders")
    ap.add_argument("--within", type=float, default=0.4, help="success radius around the goal, m")
    a = ap.parse_args()
    per = {}  # (scenario, task) -> list of (ok, end distance, time to coalition, time)
    for run in a.runs:
        path = os.path.join(run, "report.json")
        try:
            with open(path) as f:
                r = json.load(f)
        except (OSError, ValueError) as e:
            print(f"{path}: cannot read ({e})", file=sys.stderr)
            continue
        scenario = os.path.basename(os.path.dirname(os.path.abspath(run)))
        for t in r.get("tasks", []):
            d = t.get("end_distance_m")
            ok = t.get("outcome") == "done" and d is not None and d <= a.within
            coal = t.get("coalitions") or [{}]
            per.setdefault((scenario, t.get("task_id", "?")), []).append(
                (ok, d, coal[0].get("time_to_coalition_s"), t.get("time_s"), t.get("relaxations", 0)))
    print(f"| scenario | task | within {a.within} m | end distance (m), median [min, max] | time to coalition (s) | time to goal (s), median | relaxations |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for (scenario, task), rows in sorted(per.items()):
        ok = sum(1 for r in rows if r[0])
        d = [r[1] for r in rows if r[1] is not None]
        c = [r[2] for r in rows if r[2] is not None and r[2] >= 0]
        t = [r[3] for r in rows if r[3] is not None]
        rel = sum(r[4] or 0 for r in rows)
        dtxt = f"{statistics.median(d):.2f} [{min(d):.2f}, {max(d):.2f}]" if d else "-"
        ctxt = f"{statistics.median(c):.2f}" if c else "-"
        ttxt = f"{statistics.median(t):.1f}" if t else "-"
        print(f"| {scenario} | {task} | {ok} of {len(rows)} | {dtxt} | {ctxt} | {ttxt} | {rel} |")


if __name__ == "__main__":
    main()
