#!/usr/bin/env python3
"""Compares a sonde log imported with `seafuse import-sonde` with the samples the
same sonde streamed live in the same survey, and both with the simulator's truth.

usage: import_sonde_check.py LIVE.gpkg IMPORTED.gpkg SONDE_TRUTH.csv
Prints the figures; exits non-zero when an aim is missed (see the test script).
"""
import bisect
import csv
import math
import sqlite3
import sys

EARTH_M_PER_DEG = 111_320.0  # for metre-scale differences only (lat ~46°: cos applied)


def samples(gpkg):
    db = sqlite3.connect(gpkg)
    fixed = ("time_utc", "t_ns", "sensor", "seq", "filter", "lat_deg", "lon_deg", "height_m",
             "sigma_north_m", "sigma_east_m", "sigma_down_m", "h95_m", "v95_m", "iho_s44_order", "flags",
             "flags_text", "fid", "geom")
    cols = [r[1] for r in db.execute("PRAGMA table_info(samples)")]
    params = [c for c in cols if c not in fixed]
    out = []
    query = f"SELECT t_ns, lat_deg, lon_deg, h95_m, flags, sigma_north_m, sigma_east_m, " \
            f"{', '.join(params)} FROM samples"
    for row in db.execute(query):
        values = tuple((p, v) for p, v in zip(params, row[7:]) if v is not None)
        out.append({"t": row[0] * 1e-9, "lat": row[1], "lon": row[2], "h95": row[3],
                    "flags": row[4], "sigma_h": math.hypot(row[5] or 0.0, row[6] or 0.0),
                    "values": values})
    return out


def truth_track(path):
    rows = list(csv.DictReader(open(path)))
    t = [float(r["t_s"]) for r in rows]
    return t, [(float(r["probe_lat_deg"]), float(r["probe_lon_deg"])) for r in rows]


def at(track, t_s):
    ts, pos = track
    k = bisect.bisect_left(ts, t_s)
    if k == 0 or k >= len(ts):
        return None
    w = (t_s - ts[k - 1]) / (ts[k] - ts[k - 1])
    return tuple(a + w * (b - a) for a, b in zip(pos[k - 1], pos[k]))


def metres(a, b):
    north = (a[0] - b[0]) * EARTH_M_PER_DEG
    east = (a[1] - b[1]) * EARTH_M_PER_DEG * math.cos(math.radians(a[0]))
    return math.hypot(north, east)


def figures(name, ss, track):
    errors, inside = [], 0
    for s in ss:
        if s["flags"] != 0:
            continue
        truth = at(track, s["t"])
        if truth is None:
            continue
        e = metres((s["lat"], s["lon"]), truth)
        errors.append(e)
        inside += e <= s["h95"]
    errors.sort()
    median = errors[len(errors) // 2]
    p95 = errors[int(0.95 * (len(errors) - 1))]
    print(f"{name}: {len(ss)} samples, {len(errors)} clean; error to truth median {median:.3f} m, "
          f"95th {p95:.3f} m; truth inside h95 in {100.0 * inside / len(errors):.1f} %")
    return median, inside / len(errors)


def main():
    live, imported, track = samples(sys.argv[1]), samples(sys.argv[2]), truth_track(sys.argv[3])
    failures = []
    if len(imported) != len(live):
        failures.append(f"{len(imported)} imported samples, {len(live)} live")
    live_median, live_inside = figures("live", live, track)
    imported_median, imported_inside = figures("imported", imported, track)
    # The same readings, each placed twice: from its receive time live, from the
    # sonde's clock imported. Their places differ by the boat's travel between the two
    # times, and by nothing else (the same states, the same lever arm).
    by_values = {}
    for s in live:
        by_values.setdefault(s["values"], []).append(s)
    worst_excess, worst_ratio, worst_h95, pairs = 0.0, 0.0, 0.0, 0
    for s in imported:
        matches = by_values.get(s["values"], [])
        if len(matches) != 1 or s["flags"] or matches[0]["flags"]:
            continue
        m = matches[0]
        dt = s["t"] - m["t"]
        a, b = at(track, s["t"]), at(track, m["t"])
        if a is None or b is None:
            continue
        travel = metres(a, b)  # the probe's true travel between the two times
        excess = metres((s["lat"], s["lon"]), (m["lat"], m["lon"])) - travel
        worst_excess = max(worst_excess, excess)
        worst_ratio = max(worst_ratio, excess / m["sigma_h"])
        worst_h95 = max(worst_h95, abs(s["h95"] - m["h95"]) / m["h95"])
        pairs += 1
    print(f"paired readings: {pairs}; place difference beyond the probe's travel between the two "
          f"times: max {worst_excess:.3f} m ({worst_ratio:.2f} of the stated horizontal 1-sigma); "
          f"h95 difference: max {100 * worst_h95:.1f} %")
    if pairs < len(live) // 2:
        failures.append(f"only {pairs} readings paired")
    # Beyond the travel, the two places differ only where the recorded states (10 Hz)
    # interpolate across a GPS update that the live path's 100 Hz states resolve: a
    # correction inside the filter's own uncertainty. Reaching its 1-sigma would mean
    # the import places samples worse than the filter knows them.
    if worst_ratio >= 1.0:
        failures.append(f"imported and live places differ by {worst_excess:.3f} m beyond the travel, "
                        f"{worst_ratio:.2f} sigma")
    # The same filter's error at nearly the same times: the same, to a few per cent.
    if imported_median > live_median * 1.05:
        failures.append(f"imported median error {imported_median:.3f} m > live {live_median:.3f} m")
    if imported_inside < live_inside - 0.02:
        failures.append("the imported samples' h95 holds the truth less often than the live ones'")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
