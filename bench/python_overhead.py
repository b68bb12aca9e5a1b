"""The cost of stepping vmsim from Python (docs/python.md), per control tick, in CPU time of
the process (all threads: the loop and log.csv's writer), so that other work on the machine
counts less than in wall time:
  - the C++ tick: vmsim.run, the whole loop in C++, log.csv written;
  - from Python: step() of the built-in command, state() (or the live view) + step(zeta),
    and state() (or the live view) + a numpy dls law + step(zeta), from the first tick to
    result().
Each is the difference between a run of 10 D and one of D seconds over the difference of
their ticks, so the set-up (model compile, files) drops out; the median of --repeat.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [CONFIG] [--repeat N]
"""

import argparse
import statistics
import time

import numpy as np

import vmsim


def dls(s, lam=0.02, k=4.0):
    J = s.jacobian
    x = s.target_velocity + k * s.error
    return J.T @ np.linalg.solve(J @ J.T + lam * lam * np.eye(J.shape[0]), x)


def run(config, sets):
    """(CPU seconds, ticks) of vmsim.run."""
    start = time.process_time()
    r = vmsim.run(config, set=sets)
    return time.process_time() - start, len(r.log)


def stepped(config, sets, body):
    """(CPU seconds from the first tick to result(), ticks) of a Simulation stepped by body."""
    sim = vmsim.Simulation(config, set=sets)
    live = sim.live
    ticks = 0
    start = time.process_time()
    while not sim.done:
        body(sim, live)
        ticks += 1
    sim.result()  # waits for log.csv's writer thread and writes the files, as a run does
    return time.process_time() - start, ticks


def state_alone(config, sets, calls=10000):
    """CPU seconds of one state() call (the copies of its arrays), repeated at tick 0."""
    sim = vmsim.Simulation(config, set=sets)
    start = time.process_time()
    for _ in range(calls):
        sim.state()
    t = (time.process_time() - start) / calls
    sim.result()
    return t


def per_tick(measure, config, short, long, *body):
    (t1, n1), (t2, n2) = measure(config, short, *body), measure(config, long, *body)
    return (t2 - t1) / (n2 - n1), n1, n2


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("config", nargs="?", default="configs/default.yaml")
    ap.add_argument("--duration", type=float, default=5)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    short = {"sim.duration": a.duration, "controller.speed_limit": 100}
    long = dict(short, **{"sim.duration": 10 * a.duration})
    bodies = {
        "step() (built-in command)": lambda sim, live: sim.step(),
        "state() + step(zeta)": lambda sim, live: sim.step(sim.state().builtin_zeta),
        "live + step(zeta)": lambda sim, live: sim.step(live.builtin_zeta),
        "state() + numpy dls + step(zeta)": lambda sim, live: sim.step(dls(sim.state())),
        "live + numpy dls + step(zeta)": lambda sim, live: sim.step(dls(live)),
    }
    times = {}
    for _ in range(a.repeat):
        t, n1, n2 = per_tick(run, a.config, short, long)
        times.setdefault("C++ tick (vmsim.run)", []).append(t)
        for name, body in bodies.items():
            times.setdefault(name, []).append(per_tick(stepped, a.config, short, long, body)[0])
        times.setdefault("state() alone (one tick, 10000 calls)", []).append(state_alone(a.config, short))
    median = {name: statistics.median(ts) for name, ts in times.items()}
    base = median["C++ tick (vmsim.run)"]
    print(f"{a.config}: runs of {n1} and {n2} ticks, CPU time per tick, median of {a.repeat}")
    for name, t in median.items():
        print(f"  {name:38s} {t * 1e6:7.1f} us  ({t / base:4.2f} x the C++ tick, +{(t - base) * 1e6:5.1f} us)")


if __name__ == "__main__":
    main()
