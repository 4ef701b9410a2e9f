#!/usr/bin/env python3
"""The pose error of a SLAM trajectory against a simulated tour's truth, for bench_wall_texture.

Writes the error in the robot's frame by distance travelled (travel_m,along_m,across_m,
heading_rad), after fitting the map frame to the truth by one rigid transform: a floor plan from
the same map shares that transform, so it does not move an image on the plan.

  cicerone-cli simulate --world museum --ham --seed 1 --session tour.cicerone --trace trace.csv
  cicerone-cli export --session tour.cicerone --format csv --out live.csv      # the live map's poses
  cicerone-cli slam --session tour.cicerone --out offline.txt                  # the offline re-optimisation
  tests/tools/slam_error_trace.py live.csv trace.csv out.csv "what it is"
"""
import csv
import math
import sys


def read_trajectory(path):
    poses = []
    for line in open(path):
        fields = line.replace(',', ' ').split()
        try:
            poses.append(tuple(float(f) for f in fields[:4]))
        except ValueError:
            continue  # a header
    return poses


def main(trajectory_path, trace_path, out_path, note):
    truth = {}
    for row in csv.DictReader(open(trace_path)):
        truth[round(float(row['t']), 2)] = (float(row['robot_x']), float(row['robot_y']), float(row['robot_theta']))
    true_poses, estimated = [], []
    for t, x, y, theta in read_trajectory(trajectory_path):
        if round(t, 2) in truth:
            true_poses.append(truth[round(t, 2)])
            estimated.append((x, y, theta))
    n = len(true_poses)
    if n < 3:
        sys.exit('%s: fewer than 3 poses at the times of %s' % (trajectory_path, trace_path))
    ca = [sum(p[i] for p in true_poses) / n for i in (0, 1)]
    cb = [sum(p[i] for p in estimated) / n for i in (0, 1)]
    sxx = sum((b[0] - cb[0]) * (a[0] - ca[0]) + (b[1] - cb[1]) * (a[1] - ca[1]) for a, b in zip(true_poses, estimated))
    sxy = sum((b[0] - cb[0]) * (a[1] - ca[1]) - (b[1] - cb[1]) * (a[0] - ca[0]) for a, b in zip(true_poses, estimated))
    turn = math.atan2(sxy, sxx)
    c, s = math.cos(turn), math.sin(turn)
    heading_error = [math.remainder(b[2] + turn - a[2], 2 * math.pi) for a, b in zip(true_poses, estimated)]
    mean_heading = sum(heading_error) / n
    with open(out_path, 'w') as out:
        out.write('# Pose error of a SLAM trajectory in the robot frame, by distance travelled.\n')
        out.write('# %s\n' % note)
        out.write('# The map frame is first fitted to the truth by one rigid transform (tests/tools/slam_error_trace.py).\n')
        out.write('travel_m,along_m,across_m,heading_rad\n')
        travel, previous = 0.0, None
        for a, b, h in zip(true_poses, estimated, heading_error):
            if previous:
                travel += math.hypot(a[0] - previous[0], a[1] - previous[1])
            previous = a
            bx, by = b[0] - cb[0], b[1] - cb[1]
            ex, ey = c * bx - s * by + ca[0] - a[0], s * bx + c * by + ca[1] - a[1]
            ch, sh = math.cos(a[2]), math.sin(a[2])
            out.write('%.4f,%.5f,%.5f,%.6f\n' % (travel, ch * ex + sh * ey, -sh * ex + ch * ey, h - mean_heading))
    print('%d poses, %.1f m travelled' % (n, travel))


if __name__ == '__main__':
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
