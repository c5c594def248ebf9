#!/usr/bin/env python3
"""Summarise runs of config/scenarios/fig7_34*.yaml (iq_run output directories).

Usage: scripts/fig7_34_summary.py RUN_DIR [RUN_DIR ...]

For each run: whether nav_r1, nav_r2, nav_r3 all ended done (the auctioneer's summary in
report.json), whether nav_r2's phases came in the order Easy Auction <= IMS Auction <= IMS task
assigned <= find-entity done <= re-announced <= done, the phase times (seconds since the
auctioneer started), the IMS task's winner and the round's bidders, nav_r2's members and where r2
ended (ground truth). Last line: N of M runs all done and in order. Exit 2 on bad usage.
"""
import json
import os
import sys


def summarise(d):
    r = json.load(open(os.path.join(d, 'report.json')))
    a = r.get('auction', {})
    tasks = {t['id']: t for t in a.get('tasks', [])}
    ok = all(tasks.get(k, {}).get('outcome') == 'done' for k in ('nav_r1', 'nav_r2', 'nav_r3'))

    def when(phase, task):
        for p in a.get('phases', []):
            if p['phase'] == phase and p['task'] == task:
                return p['t']
        return None

    ims = tasks.get('nav_r2/ims1', {})
    bidders = [e.get('bidders') for e in ims.get('history', []) if e['event'] == 'assigned']
    seq = [when('easy-auction', 'nav_r2'), when('ims-auction', 'nav_r2'), when('assigned', 'nav_r2/ims1'),
           when('ims-done', 'nav_r2/ims1'), when('re-announced', 'nav_r2'), when('done', 'nav_r2')]
    order = all(x is not None for x in seq) and all(seq[i] <= seq[i + 1] for i in range(len(seq) - 1))
    end = r.get('robots', {}).get('r2', {}).get('end')
    f = lambda x: '-' if x is None else '%.1f' % x
    print('| %s | %s | %s | %s | %s | %s (%s) | %s | %s | %s | %s / %s | %s | %s |' % (
        os.path.basename(d.rstrip('/')), 'yes' if ok else 'NO', 'yes' if order else 'NO', f(seq[0]), f(seq[1]),
        f(seq[2]), ims.get('winner', '-'), ','.join(sorted(bidders[0])) if bidders and bidders[0] else '-',
        f(seq[3]), f(seq[4]), f(when('done', 'nav_r1')), f(when('done', 'nav_r3')), f(seq[5]),
        '(%.2f, %.2f)' % tuple(end) if end else '-'))
    return ok and order


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ('-h', '--help'):
        print(__doc__)
        return 0 if len(sys.argv) >= 2 else 2
    print('| run | all done | in order | easy auction | IMS auction | IMS task assigned (winner) | bidders '
          '| find-entity done | re-announced | r1 / r3 done | nav_r2 done | r2 end (m) |')
    print('|' + ' --- |' * 12)
    good = 0
    for d in sys.argv[1:]:
        try:
            good += summarise(d)
        except (OSError, ValueError, KeyError) as e:
            print('| %s | no report: %s |' % (d, e))
    print('\n%d of %d runs: all three tasks done, phases in order' % (good, len(sys.argv) - 1))
    return 0


if __name__ == '__main__':
    sys.exit(main())
