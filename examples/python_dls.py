"""A control law of your own, in numpy, stepping vmsim from Python.

Run from the repository root after scripts/build.sh:

    PYTHONPATH=build/python /usr/bin/python3 examples/python_dls.py

It re-implements vmsim's built-in damped least-squares law,
zeta = J^T (J J^T + lambda^2 I)^-1 (v_d + K e), steps the default experiment with it and
compares the log with the built-in run's: the two agree to rounding.
"""

import numpy as np

import vmsim

CONFIG = "configs/default.yaml"
SETS = {"sim.duration": 5, "controller.speed_limit": 100}  # no speed limit acts
LAMBDA, K = 0.02, 4.0  # controller.damping and controller.gain of the config


def dls(state):
    J = state.jacobian  # task rows x DOFs
    x = state.target_velocity + K * state.error
    return J.T @ np.linalg.solve(J @ J.T + LAMBDA**2 * np.eye(J.shape[0]), x)


def main():
    sim = vmsim.Simulation(CONFIG, set=SETS)
    while not sim.done:
        sim.step(dls(sim.state()))
    mine = sim.result()
    builtin = vmsim.run(CONFIG, set=SETS)
    gap = np.max(np.abs(mine.log["pos_err"] - builtin.log["pos_err"]))
    print(f"vmsim {vmsim.__version__}: {len(mine.log)} ticks, status {mine.status}")
    print(f"rms position error: {mine.summary['rms_position_error_m']:.6g} m (built-in "
          f"{builtin.summary['rms_position_error_m']:.6g} m), largest pos_err gap {gap:.2g} m")


if __name__ == "__main__":
    main()
