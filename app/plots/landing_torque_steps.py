#!/usr/bin/env python3
"""Where a walk's joint-torque steps come from: per touchdown, the landing sole's state when the
plan registers the contact, when it first touches and when its (true) normal force jumps most,
and the largest per-tick change of any joint torque in the 300 ticks after the registration.

    /usr/bin/python3 app/plots/landing_torque_steps.py RUN_DIR [RUN_DIR ...]

RUN_DIR is an `mcid run --out` directory with its full-rate log.h5 (docs/bullet_sim.md,
"What realistic sensing does to the shipped scenarios", quotes its output).
"""
import sys

import h5py
import numpy as np

WINDOW = 300  # ticks after a registration


def torques(log):
    names = sorted(k for k in log.keys() if k.startswith('tau_') and not k.startswith('tau_friction_'))
    return [n[4:] for n in names], np.array([log[n][:] for n in names])


def report(run_dir):
    log = h5py.File(run_dir + '/log.h5', 'r')
    joints, tau = torques(log)
    step = np.abs(np.diff(tau, axis=1))            # per-tick change, joint x tick
    largest = np.concatenate([[0.0], step.max(axis=0)])
    near = np.zeros(tau.shape[1], bool)            # within 2 ticks of a registration or release
    rows = []
    for sole in ('left_sole', 'right_sole'):
        enabled = log[sole + '_enabled'][:]
        for i in np.nonzero(np.diff(enabled))[0] + 1:
            near[max(0, i - 2):i + 3] = True
        fz = log['true_' + sole + '_fz'][:]
        for i in np.nonzero(np.diff(enabled) > 0)[0] + 1:
            if i + WINDOW >= len(fz):
                continue
            touch = int(np.argmax(fz[i:i + WINDOW] > 20.0))
            jump = int(np.argmax(np.diff(fz[i:i + WINDOW]))) + 1
            k = i + int(np.argmax(largest[i:i + WINDOW]))
            rows.append(dict(tick=i, sole=sole, z=1000 * log['true_' + sole + '_z'][i],
                             pitch=np.degrees(log['true_' + sole + '_pitch'][i]), touch=touch,
                             jump=jump, jump_n=np.diff(fz[i:i + WINDOW]).max(),
                             step=largest[k], at=k - i, joint=joints[int(np.argmax(step[:, k - 1]))]))
    print(run_dir)
    print('  registration | sole height, pitch | first touch | largest force jump | largest torque step')
    for r in sorted(rows, key=lambda r: r['tick']):
        print('  %6d %-10s | %5.1f mm %6.1f° | +%3d ticks | +%3d ticks %5.0f N | %5.1f N·m at +%3d (%s)' % (
            r['tick'], r['sole'], r['z'], r['pitch'], r['touch'], r['jump'], r['jump_n'], r['step'],
            r['at'], r['joint']))
    at_jump = sum(abs(r['at'] - r['jump']) <= 1 for r in rows)
    background = largest[1:][~near[1:]]
    print('  within 2 ticks of the 22 registrations and releases: largest step %.1f N·m' % largest[near].max())
    print('  elsewhere: p99 of the per-tick largest step %.1f N·m' % np.percentile(background, 99))
    print('  after the registrations: steps %.1f-%.1f N·m (median %.1f), at the force jump (±1 tick) in %d of %d' % (
        min(r['step'] for r in rows), max(r['step'] for r in rows), np.median([r['step'] for r in rows]),
        at_jump, len(rows)))


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for d in sys.argv[1:]:
        report(d)
