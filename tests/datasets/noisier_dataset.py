#!/usr/bin/env python3
"""Copies a gnss-ins-sim dataset folder (../shared/data/dev_*) with every white
error FACTOR times the one its README states, for a filter tuned to the
original: the question is whether it diverges, not how well it does.

Added per row, on top of the file's own noise (σ_added = σ·√(FACTOR² − 1), so
the total is FACTOR·σ): IMU 1.16e-3 rad/s and 8.3e-3 m/s² per sample (ARW
0.4 °/√h and VRW 0.05 m/s/√h at 100 Hz), magnetometer 0.15 µT per axis, GPS
positions by each row's own sigma_h_m / sigma_v_m, GPS velocities 0.05 m/s.
The σ columns of gps.csv are left as they were: the receiver keeps claiming
its old accuracy, as a receiver in worse conditions does.

usage: noisier_dataset.py SRC DST FACTOR SEED
"""
import math
import os
import random
import shutil
import sys

A, E2 = 6378137.0, 6.69437999014e-3  # WGS-84


def rows(path):
    with open(path) as f:
        lines = f.read().splitlines()
    head = [i for i, l in enumerate(lines) if l and not l.startswith('#')][0]
    return lines[:head + 1], lines[head].split(','), lines[head + 1:]


def rewrite(src, dst, change):
    kept, names, body = rows(src)
    col = {n: i for i, n in enumerate(names)}
    with open(dst, 'w') as out:
        out.write('\n'.join(kept) + '\n')
        for line in body:
            f = line.split(',')
            change(f, col)
            out.write(','.join(f) + '\n')


def main():
    src, dst, factor, seed = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
    rng = random.Random(seed)
    k = math.sqrt(factor * factor - 1.0)
    os.makedirs(dst, exist_ok=True)

    def add(f, i, sigma, digits):
        f[i] = f'{float(f[i]) + rng.gauss(0.0, k * sigma):.{digits}f}'

    def imu(f, c):
        for n in ('gx', 'gy', 'gz'):
            add(f, c[n], 1.16e-3, 7)
        for n in ('ax', 'ay', 'az'):
            add(f, c[n], 8.3e-3, 5)

    def mag(f, c):
        for n in ('mx', 'my', 'mz'):
            add(f, c[n], 0.15, 4)

    def gps(f, c):
        lat = math.radians(float(f[c['lat_deg']]))
        s = 1.0 - E2 * math.sin(lat) ** 2
        r_m, r_n = A * (1 - E2) / s ** 1.5, A / math.sqrt(s)
        sh, sv = float(f[c['sigma_h_m']]), float(f[c['sigma_v_m']])
        f[c['lat_deg']] = f'{float(f[c["lat_deg"]]) + math.degrees(rng.gauss(0, k * sh) / r_m):.9f}'
        f[c['lon_deg']] = f'{float(f[c["lon_deg"]]) + math.degrees(rng.gauss(0, k * sh) / (r_n * math.cos(lat))):.9f}'
        add(f, c['h_m'], sv, 4)
        for n in ('vn', 've', 'vd'):
            if f[c[n]]:
                add(f, c[n], 0.05, 4)

    rewrite(os.path.join(src, 'imu.csv'), os.path.join(dst, 'imu.csv'), imu)
    rewrite(os.path.join(src, 'mag.csv'), os.path.join(dst, 'mag.csv'), mag)
    rewrite(os.path.join(src, 'gps.csv'), os.path.join(dst, 'gps.csv'), gps)
    shutil.copyfile(os.path.join(src, 'truth.csv'), os.path.join(dst, 'truth.csv'))


if __name__ == '__main__':
    main()
