"""The cost of a law written in Python, per 200 Hz tick: the same run with the
paper's law in C++, the paper's law called through Python, and the numpy
spring law of tests/test_vfsim.py; medians of N runs, interleaved, with the
ratios to the C++ run measured in the same process.
Usage: PYTHONPATH=BUILD/python /usr/bin/python3 python/bench_law.py [N]"""
import os
import statistics
import sys
import tempfile

# This folder holds the package's sources, not the built package: look in PYTHONPATH.
sys.path[0] = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tests")
import vfsim  # noqa: E402
from test_vfsim import SPRING, PassThrough, SpringLaw  # noqa: E402


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(SPRING)
    s = vfsim.load(f.name)
    laws = {"C++ (paper law)": lambda: None, "Python calling the paper law": lambda: PassThrough(s),
            "Python numpy spring law": lambda: SpringLaw(s)}
    cost = {name: [] for name in laws}
    for _ in range(n):
        for name, make in laws.items():
            cost[name].append(vfsim.run(s, law=make()).cost_per_tick_us)
    base = statistics.median(cost["C++ (paper law)"])
    print(f"cost per tick (whole loop: physics at 1538 Hz, servo, sensor, hand, law), median of {n}:")
    for name, c in cost.items():
        m = statistics.median(c)
        print(f"  {name:32s} {m:7.1f} us/tick  {m / base:5.2f}x  (+{m - base:5.1f} us for the law's Python)")


if __name__ == "__main__":
    main()
