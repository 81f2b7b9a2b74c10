#!/usr/bin/env python3
"""`seafuse evaluate` on datasets seafuse did not make (../shared/data: an
independent INS simulator's boat surveys, a real walk), asserting the navigation
aims. Each case prints the figures it judged.

usage: independent_datasets_test.py SEAFUSE REPO DATA_DIR CASE
"""
import json
import math
import os
import subprocess
import sys
import tempfile

SEAFUSE, REPO, DATA, CASE = sys.argv[1:5]
BOAT = os.path.join(REPO, 'config/datasets/gnss_ins_sim_boat.yaml')
WALK = os.path.join(REPO, 'config/datasets/rtklib_walk.yaml')
# How each dataset is read (its README): the boat's IMU rows open their
# interval and its receiver's velocity σ is 0.05 m/s; the walk's u-blox states
# 0.05-0.09 m/s.
BOAT_ARGS = ['--gps-velocity-sigma', '0.05', '--imu-stamp', 'start']
WALK_ARGS = ['--gps-velocity-sigma', '0.07']
failures = []


def evaluate(vessel, folder, *extra):
    cmd = [SEAFUSE, 'evaluate', vessel, '--dataset', folder, '--json', '--log-level', 'warn', *extra]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f'{" ".join(cmd)} exited {run.returncode}:\n{run.stderr}')
    rows = {r['filter']: r for r in json.loads(run.stdout)}
    for name, r in rows.items():
        if not r['aligned']:
            sys.exit(f'{name} never aligned on {folder}')
    return rows


def check(what, value, ok, bound):
    print(f'  {what}: {value:.4g} (aim {bound})' + ('' if ok else '   <-- NOT MET'))
    if not ok:
        failures.append(what)


def aiding(row, kind):
    for a in row['health']['aiding']:
        if a['type'] == kind:
            return a
    return {'accepted': 0, 'rejected': 0}


def rejected_share(row, kind):
    a = aiding(row, kind)
    return a['rejected'] / max(1, a['accepted'] + a['rejected'])


def data_rows(folder, name):
    with open(os.path.join(folder, name)) as f:
        lines = [l for l in f.read().splitlines() if l and not l.startswith('#')]
    head = lines[0].split(',')
    return [dict(zip(head, l.split(','))) for l in lines[1:]]


def dev_survey_mems():
    ekf = evaluate(BOAT, os.path.join(DATA, 'dev_survey_mems'), *BOAT_ARGS)['ekf']
    check('EKF horizontal RMS / raw GPS', ekf['horizontal_rms_m'] / ekf['raw_gps_horizontal_rms_m'],
          ekf['horizontal_rms_m'] <= 0.4 * ekf['raw_gps_horizontal_rms_m'], '<= 0.4')
    check('heading RMS, magnetometer the only source [deg]', ekf['heading_rms_deg'], ekf['heading_rms_deg'] <= 1.0, '<= 1')
    check('NEES inside its 95 % band', ekf['nees_in_band_fraction'], ekf['nees_in_band_fraction'] >= 0.85, '>= 0.85')
    # mag.csv has 100 Hz rows; the filter fuses 5 Hz of them from its alignment on.
    mag = aiding(ekf, 'magnetometer')
    check('magnetometer updates fused', mag['accepted'], mag['accepted'] >= 5 * (900 - 10), '>= 5 Hz x 890 s')
    check('heading updates (there is no compass)', aiding(ekf, 'heading')['accepted'],
          aiding(ekf, 'heading')['accepted'] == 0, '0')


def rtk_aims(ekf, reference_m, reference_name):
    check(f'EKF horizontal RMS / {reference_name}', ekf['horizontal_rms_m'] / reference_m,
          ekf['horizontal_rms_m'] <= 2 * reference_m, '<= 2')
    check('share of fixes rejected', rejected_share(ekf, 'gps_position'), rejected_share(ekf, 'gps_position') < 0.01,
          '< 0.01')
    check('restarts from GPS', ekf['health']['resets'], ekf['health']['resets'] == 0, '0')


def dev_survey_rtk():
    ekf = evaluate(BOAT, os.path.join(DATA, 'dev_survey_rtk'), *BOAT_ARGS)['ekf']
    rtk_aims(ekf, ekf['raw_gps_horizontal_rms_m'], 'raw GPS')


def walk_0827():
    folder = os.path.join(DATA, 'walk_0827')
    ekf = evaluate(WALK, folder, *WALK_ARGS)['ekf']
    # The truth is the receiver's own RTK fixed solution, so the raw fixes score
    # 0 against it: their accuracy is what the receiver states, σ_h per axis,
    # over the fixed epochs (√(2·mean σ_h²) horizontally).
    fixed = [float(r['sigma_h_m']) for r in data_rows(folder, 'gps.csv') if r['carr_soln'] == '2']
    stated = math.sqrt(2 * sum(s * s for s in fixed) / len(fixed))
    rtk_aims(ekf, stated, "the fixes' stated horizontal RMS")


def dev_outage_90s():
    ekf = evaluate(BOAT, os.path.join(DATA, 'dev_outage_90s'), *BOAT_ARGS)['ekf']
    # 90 s without fixes at 20 Hz of truth, less the second before the gap counts.
    check('states scored in the outage', ekf['outage_states'], ekf['outage_states'] >= 20 * 88, '>= 1760')
    check('largest horizontal error in the outage [m]', ekf['max_outage_drift_m'], ekf['max_outage_drift_m'] <= 25, '<= 25')
    # A consistent filter's error lies inside its stated 95 % circle 95 % of the
    # time. The share was 1.0 while the stated σ ran 30-60 % above the error; the
    # vessel constraints shrink the σ to the error (0.991: 2.7 m at most, never
    # more than 1.04 times the circle), which is what a 95 % circle is for.
    check('share of outage states inside the stated 95 % circle', ekf['outage_inside_95_fraction'],
          ekf['outage_inside_95_fraction'] >= 0.95, '>= 0.95')


def walk_0827_degraded():
    folder = os.path.join(DATA, 'walk_0827_degraded')
    ekf = evaluate(WALK, folder, *WALK_ARGS)['ekf']
    check('EKF horizontal RMS / raw GPS', ekf['horizontal_rms_m'] / ekf['raw_gps_horizontal_rms_m'],
          ekf['horizontal_rms_m'] <= 0.7 * ekf['raw_gps_horizontal_rms_m'], '<= 0.7')
    out = evaluate(WALK, folder, *WALK_ARGS, '--outages', '5:10')
    for name, r in sorted(out.items()):
        print(f'  {name} with --outages 5:10: horizontal RMS inside them {r["outage_horizontal_rms_m"]:.2f} m, '
              f'largest {r["max_outage_drift_m"]:.2f} m, {r["outage_states"]} states, '
              f'{100 * r["outage_inside_95_fraction"]:.0f} % inside the 95 % circle')
    # Five 10 s outages over the 88 s of truth at 4 Hz: all but the first (the
    # walker is not yet moving fast enough to align) are scored.
    check('EKF states scored inside the outages', out['ekf']['outage_states'], out['ekf']['outage_states'] >= 4 * 40 - 8,
          '>= 152')


def three_times_the_noise():
    # The boat tuned for dev_survey_mems, on a copy with every white error 3 times larger.
    with tempfile.TemporaryDirectory() as tmp:
        noisy = os.path.join(tmp, 'dev_survey_mems_3x')
        subprocess.run([sys.executable, os.path.join(REPO, 'tests/datasets/noisier_dataset.py'),
                        os.path.join(DATA, 'dev_survey_mems'), noisy, '3', '20261221'], check=True)
        ekf = evaluate(BOAT, noisy, *BOAT_ARGS)['ekf']
    check('heading RMS [deg]', ekf['heading_rms_deg'], ekf['heading_rms_deg'] <= 3, '<= 3')
    check('EKF horizontal RMS / raw GPS', ekf['horizontal_rms_m'] / ekf['raw_gps_horizontal_rms_m'],
          ekf['horizontal_rms_m'] <= ekf['raw_gps_horizontal_rms_m'], '<= 1')
    scale = aiding(ekf, 'gps_position').get('noise_scale', 1)
    print(f'  the filter learnt the fixes to be {math.sqrt(scale):.2f} times noisier than they claim (they are 3)')


def smoothed():
    # The RTS smoother (seafuse evaluate --smooth) against the forward filter on
    # every dataset here, and in the middle of the independent 90 s outage
    # (its fixes stop at 404.8 s and resume at 495.0 s: the window is the
    # second either side of 450 s).
    runs = {
        'dev_survey_mems': (BOAT, BOAT_ARGS),
        'dev_survey_rtk': (BOAT, BOAT_ARGS),
        'dev_outage_90s': (BOAT, BOAT_ARGS),
        'walk_0827': (WALK, WALK_ARGS),
    }
    for name, (vessel, args) in runs.items():
        rows = evaluate(vessel, os.path.join(DATA, name), *args, '--filter', 'ekf', '--smooth')
        ekf, smooth = rows['ekf'], rows['ekf_smoothed']
        check(f'{name}: smoothed / forward horizontal RMS', smooth['horizontal_rms_m'] / ekf['horizontal_rms_m'],
              smooth['horizontal_rms_m'] < ekf['horizontal_rms_m'], '< 1')
        check(f'{name}: smoother epochs failing the forward/backward check', smooth['smoother']['disagreeing_epochs'],
              smooth['smoother']['disagreeing_epochs'] <= 0.01 * smooth['smoother']['epochs'], '<= 1 %')
        if vessel == BOAT:
            check(f'{name}: smoothed NEES inside its 95 % band', smooth['nees_in_band_fraction'],
                  smooth['nees_in_band_fraction'] >= 0.9, '>= 0.9')
    mid = evaluate(BOAT, os.path.join(DATA, 'dev_outage_90s'), *BOAT_ARGS, '--filter', 'ekf', '--smooth',
                   '--window', '449:451')
    check('dev_outage_90s: smoothed / forward horizontal RMS in the middle of the outage',
          mid['ekf_smoothed']['horizontal_rms_m'] / mid['ekf']['horizontal_rms_m'],
          mid['ekf_smoothed']['horizontal_rms_m'] <= 0.5 * mid['ekf']['horizontal_rms_m'], '<= 0.5')
    # Four 60 s outages of our own on each boat survey, at their middles.
    for name in ('dev_survey_mems', 'dev_survey_rtk'):
        out = evaluate(BOAT, os.path.join(DATA, name), *BOAT_ARGS, '--filter', 'ekf', '--smooth', '--outages', '4:60')
        ratio = out['ekf_smoothed']['mid_outage_horizontal_rms_m'] / out['ekf']['mid_outage_horizontal_rms_m']
        check(f'{name} --outages 4:60: smoothed / forward at the outages\' middles', ratio, ratio <= 0.5, '<= 0.5')
        check(f'{name} --outages 4:60: smoothed NEES inside its 95 % band', out['ekf_smoothed']['nees_in_band_fraction'],
              out['ekf_smoothed']['nees_in_band_fraction'] >= 0.9, '>= 0.9')


if not os.path.isdir(DATA):
    sys.exit(f'{DATA}: the independent datasets are missing (../shared/data next to the repository)')
print(f'{CASE}:')
globals()[CASE]()
if failures:
    sys.exit(f'{CASE}: aims not met: {", ".join(failures)}')
