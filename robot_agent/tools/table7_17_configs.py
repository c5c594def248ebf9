#!/usr/bin/env python3
"""table7_17_configs.py: writes the ten random configurations of Table 7.17 (Zhang 2012, Sec. 7.5.2).

Four followers (r1..r4: fiducial camera + laser, no localisation, each assigned goto-global) and
eight leaders (r5..r12: GPS + fiducial camera + laser) placed uniformly at random, without overlaps,
inside a walled arena, with uniformly random headings. Seeded: the same ten configurations every
time (configuration n uses seed BASE_SEED + n).

Writes, relative to the repository root (--root):
  config/worlds/table7_17_<n>.yaml       world for sim_ode (n = 1..10), with a comment listing the
                                         sightings by geometry alone (range/FOV, no occlusion)
  config/scenarios/table7_17_<n>.yaml    scenario for iq_run (lcm_port 7820 + n)
  config/worlds/table7_17_tags.yaml      tag map for 12 robots (config/tags/default.yaml has 10)
  config/worlds/table7_17_markers.yaml   body/tag table for 12 robots (config/robots/markers.yaml has 10)
  config/worlds/table7_17_{follower,leader}.yaml
                                         config/robots/{follower,leader}.yaml with only the tag map,
                                         the markers file and agent.search_time_s replaced (not in
                                         config/scenarios: every YAML there is checked as a scenario)

Only the Python standard library is used. Exit status 2 with a message naming the file on errors.
"""
import argparse
import math
import os
import random
import re
import sys

BASE_SEED = 7170
N_FOLLOWERS = 4
N_LEADERS = 8
HALF_X, HALF_Y = 4.0, 3.0          # walls at x = +-4, y = +-3 (8 m x 6 m arena)
MARGIN = 0.6                       # robot centre to wall
MIN_SEP = 1.0                      # robot centre to robot centre (body 0.44 x 0.38 m)
GOAL_AHEAD = 1.5                   # a follower's goal: this far along its start heading (clamped)
FIDUCIAL_RANGE = 4.0               # as in config/robots/*.yaml hardware.camera (used for the comment)
FIDUCIAL_FOV_DEG = 60.0

FOLLOWER_COLOR = "[0.85, 0.2, 0.2]"
LEADER_COLOR = "[0.2, 0.3, 0.85]"


def fail(msg):
    sys.stderr.write("table7_17_configs.py: " + msg + "\n")
    sys.exit(2)


def place(rng):
    robots = []
    tries = 0
    while len(robots) < N_FOLLOWERS + N_LEADERS:
        tries += 1
        if tries > 100000:
            fail("cannot place %d robots %.1f m apart in the arena" % (N_FOLLOWERS + N_LEADERS, MIN_SEP))
        x = rng.uniform(-HALF_X + MARGIN, HALF_X - MARGIN)
        y = rng.uniform(-HALF_Y + MARGIN, HALF_Y - MARGIN)
        if any(math.hypot(x - a, y - b) < MIN_SEP for a, b, _ in robots):
            continue
        yaw = rng.uniform(-180.0, 180.0)
        robots.append((round(x, 2), round(y, 2), round(yaw, 1)))
    return robots


def sightings(robots, ids):
    """(observer, seen) pairs by geometry only: centre within range and within half the FOV."""
    out = []
    for i, (x, y, yaw) in enumerate(robots):
        for j, (a, b, _) in enumerate(robots):
            if i == j:
                continue
            d = math.hypot(a - x, b - y)
            bearing = math.degrees(math.atan2(b - y, a - x)) - yaw
            bearing = (bearing + 180.0) % 360.0 - 180.0
            if d <= FIDUCIAL_RANGE and abs(bearing) <= FIDUCIAL_FOV_DEG / 2:
                out.append((ids[i], ids[j], d, bearing))
    return out


def robot_block(rid, k, pose, leader):
    x, y, yaw = pose
    t = 4 * k
    lines = [
        "  - id: %s" % rid,
        "    pose: {x: %.2f, y: %.2f, yaw_deg: %.1f}" % (x, y, yaw),
        "    size: [0.44, 0.38, 0.35]",
        "    mass: 12",
        "    color: %s" % (LEADER_COLOR if leader else FOLLOWER_COLOR),
        "    tags: {front: %d, back: %d, left: %d, right: %d}" % (t, t + 1, t + 2, t + 3),
        "    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}",
        "    sensors:",
        "      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,",
        "               fiducial_range: 4.0, fiducial_fov_deg: 60}",
        "      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}",
    ]
    if leader:
        lines.append("      gps: {noise: 0.1, rate: 5}")
    lines.append("      bumper: {rate: 10}")
    return "\n".join(lines)


def write(path, text):
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
    except OSError as e:
        fail("%s: cannot write (%s)" % (path, e.strerror))


def derived_robot_config(src, search_time_s):
    try:
        with open(src) as f:
            text = f.read()
    except OSError as e:
        fail("%s: cannot read (%s)" % (src, e.strerror))
    subs = [
        (r"^tag_map: \.\./tags/default\.yaml$", "tag_map: table7_17_tags.yaml"),
        (r"^markers: markers\.yaml$", "markers: table7_17_markers.yaml"),
        (r"search_time_s: [0-9.]+", "search_time_s: %g" % search_time_s),
    ]
    for pat, rep in subs:
        text, n = re.subn(pat, rep, text, count=1, flags=re.M)
        if n != 1:
            fail("%s: expected a line matching '%s' (the derived config would be wrong)" % (src, pat))
    head = ("# GENERATED by robot_agent/tools/table7_17_configs.py from %s (do not edit): the same\n"
            "# robot kind with a tag map and markers file for 12 robots and agent.search_time_s = %g\n"
            "# (the search keeps collecting executable coalitions this long after the first one).\n"
            % (os.path.relpath(src, os.path.dirname(os.path.dirname(os.path.dirname(src)))), search_time_s))
    return head + text


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."),
                    help="repository root (default: two levels above this script)")
    ap.add_argument("--count", type=int, default=10, help="number of configurations (default 10)")
    ap.add_argument("--timeout", type=float, default=9.0,
                    help="scenario timeout_s (default 9: the first search, not the drive to the goal)")
    ap.add_argument("--search-time", type=float, default=2.0,
                    help="agent.search_time_s of the derived robot configs (default 2.0)")
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    if not os.path.isdir(os.path.join(root, "config", "robots")):
        fail("%s: not the repository root (no config/robots)" % root)
    if not (1 <= a.count <= 20):
        fail("--count must be in [1, 20] (lcm ports 7821-7840)")
    n_robots = N_FOLLOWERS + N_LEADERS
    ids = ["r%d" % (i + 1) for i in range(n_robots)]

    # Tag map and markers for 12 robots (ids 4k..4k+3 as in config/tags/default.yaml).
    tags = ["# GENERATED by robot_agent/tools/table7_17_configs.py: config/tags/default.yaml for 12 robots.",
            "family: tag36h11", "size: 0.2", "tags:"]
    bodies = ["# GENERATED by robot_agent/tools/table7_17_configs.py: config/robots/markers.yaml for 12 robots.",
              "bodies:"]
    for k, rid in enumerate(ids):
        tags.append("  # robot %s: front, back, left, right" % rid)
        for t in range(4):
            tags.append("  - {id: %d, entity: %s}" % (4 * k + t, rid))
        bodies.append("  - {entity: %s, size: [0.44, 0.38], tags: {front: %d, back: %d, left: %d, right: %d}}"
                      % (rid, 4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3))
    write(os.path.join(root, "config/worlds/table7_17_tags.yaml"), "\n".join(tags) + "\n")
    write(os.path.join(root, "config/worlds/table7_17_markers.yaml"), "\n".join(bodies) + "\n")
    for kind in ("follower", "leader"):
        src = os.path.join(root, "config/robots/%s.yaml" % kind)
        write(os.path.join(root, "config/worlds/table7_17_%s.yaml" % kind),
              derived_robot_config(src, a.search_time))

    for n in range(1, a.count + 1):
        seed = BASE_SEED + n
        rng = random.Random(seed)
        poses = place(rng)
        seen = sightings(poses, ids)
        w = ["# GENERATED by robot_agent/tools/table7_17_configs.py (seed %d): Table 7.17 configuration %d." % (seed, n),
             "# Followers r1..r%d (no localisation), leaders r%d..r%d (GPS), uniform positions at least %.1f m"
             % (N_FOLLOWERS, N_FOLLOWERS + 1, n_robots, MIN_SEP),
             "# apart, uniform headings. Sightings by geometry alone (centre within %.0f m and %.0f deg FOV;"
             % (FIDUCIAL_RANGE, FIDUCIAL_FOV_DEG),
             "# occlusion and tag visibility not checked), observer -> seen (distance m, bearing deg):"]
        for o, s, d, b in seen:
            w.append("#   %s -> %s (%.2f, %+.0f)" % (o, s, d, b))
        w += ["name: table7_17_%d" % n,
              "tag_map: table7_17_tags.yaml",
              "seed: %d" % seed,
              "physics: {step: 0.005, gravity: 9.81}",
              "floor: {size: [%g, %g]}" % (2 * HALF_X + 2, 2 * HALF_Y + 2),
              "walls:",
              "  - {name: wall_s, from: [%g, %g], to: [%g, %g]}" % (-HALF_X, -HALF_Y, HALF_X, -HALF_Y),
              "  - {name: wall_n, from: [%g, %g], to: [%g, %g]}" % (-HALF_X, HALF_Y, HALF_X, HALF_Y),
              "  - {name: wall_w, from: [%g, %g], to: [%g, %g]}" % (-HALF_X, -HALF_Y, -HALF_X, HALF_Y),
              "  - {name: wall_e, from: [%g, %g], to: [%g, %g]}" % (HALF_X, -HALF_Y, HALF_X, HALF_Y),
              "robots:"]
        for k, rid in enumerate(ids):
            w.append(robot_block(rid, k, poses[k], k >= N_FOLLOWERS))
        write(os.path.join(root, "config/worlds/table7_17_%d.yaml" % n), "\n".join(w) + "\n")

        s = ["# GENERATED by robot_agent/tools/table7_17_configs.py: Table 7.17 configuration %d (Zhang 2012," % n,
             "# Sec. 7.5.2). Followers r1..r4 are assigned goto-global to a goal %.1f m ahead; leaders r5..r12."
             % GOAL_AHEAD,
             "name: table7_17_%d" % n,
             "world: ../worlds/table7_17_%d.yaml" % n,
             "lcm_port: %d" % (7820 + n),
             "timeout_s: %g" % a.timeout,
             "robots:"]
        for k, rid in enumerate(ids):
            if k < N_FOLLOWERS:
                x, y, yaw = poses[k]
                gx = min(max(x + GOAL_AHEAD * math.cos(math.radians(yaw)), -HALF_X + MARGIN), HALF_X - MARGIN)
                gy = min(max(y + GOAL_AHEAD * math.sin(math.radians(yaw)), -HALF_Y + MARGIN), HALF_Y - MARGIN)
                s.append("  - id: %s" % rid)
                s.append("    config: ../worlds/table7_17_follower.yaml")
                s.append("    task: {id: t_%s, ms_class: goto-global, goal: [%.2f, %.2f]}" % (rid, gx, gy))
            else:
                s.append("  - {id: %s, config: ../worlds/table7_17_leader.yaml}" % rid)
        write(os.path.join(root, "config/scenarios/table7_17_%d.yaml" % n), "\n".join(s) + "\n")
    print("wrote %d configurations under %s/config/{worlds,scenarios}" % (a.count, root))
    return 0


if __name__ == "__main__":
    sys.exit(main())
