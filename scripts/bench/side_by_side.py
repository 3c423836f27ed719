#!/usr/bin/env python3
"""Times whole commands side by side, interleaved (A, B, A, B, ...), so that the machine's
load drifts over both alike; prints min, median and max wall time of each, and the ratios.

Each round starts one command later than the one before (A B C, B C A, C A B, ...): the
command that runs right after a heavy one pays for it (after welleng's 3.8 s in Python the
next boresight run took 35-50 ms longer, whichever build it was), and a fixed order would
charge that to the same command every round.

    python3 scripts/bench/side_by_side.py RUNS 'command A' 'command B' [...]
"""
import shlex
import statistics
import subprocess
import sys
import time


def main():
    runs = int(sys.argv[1])
    commands = sys.argv[2:]
    times = {c: [] for c in commands}
    for c in commands:  # one warm-up each
        subprocess.run(shlex.split(c), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    for r in range(runs):
        shift = r % len(commands)
        for c in commands[shift:] + commands[:shift]:
            t0 = time.perf_counter()
            subprocess.run(shlex.split(c), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            times[c].append(time.perf_counter() - t0)
    base = statistics.median(times[commands[0]])
    for c in commands:
        t = times[c]
        med = statistics.median(t)
        print(f"{min(t)*1e3:8.1f} {med*1e3:8.1f} {max(t)*1e3:8.1f} ms  (min median max)  "
              f"x{med / base:5.2f} of the first  {c}")


if __name__ == "__main__":
    main()
