"""scripts/bench-python memory's work (see there): Scene from an (N, 3) array and its first render,
each in a fresh process, the modules interleaved round by round."""

import os
import subprocess
import sys

ROUNDS = 3

CHILD = r'''
import resource, sys, time
sys.path.insert(0, sys.argv[1])
import numpy as np
import lookout
n, dtype = int(sys.argv[2]), sys.argv[3]
r = lookout.Renderer(width=640, height=360)
r.render(np.zeros((1, 3), np.float32))  # the device and pipelines, made before measuring
points = np.random.default_rng(7).standard_normal((n, 3), dtype=dtype)  # no temporary
points *= 10
before = int(open("/proc/self/statm").read().split()[1]) * resource.getpagesize() // 1024
t = time.perf_counter()
scene = lookout.Scene(points)
img = r.render(scene, eye=(0, 0, -40), target=(0, 0, 0))
dt = time.perf_counter() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(before, peak, dt, int(img[..., 0].sum()))
'''


def run(module, n, dtype):
    p = subprocess.run(["/usr/bin/python3", "-c", CHILD, module, str(n), dtype],
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("bench-python memory: %s failed: %s" % (module, p.stderr.strip()))
    before, peak, dt, checksum = p.stdout.split()
    return int(before) / 1024, int(peak) / 1024, float(dt), int(checksum)


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000000
    modules = [os.path.abspath("build/python")] + [os.path.abspath(m) for m in sys.argv[2:]]
    print("bench-python memory: lookout.Scene(points) + the first render (640x360) of %d "
          "points: the peak RSS above the resident size with the array made; a fresh process each, %d "
          "rounds interleaved; %d cores, load %.1f" % (n, ROUNDS, os.cpu_count(),
                                                       os.getloadavg()[0]))
    for dtype in ("float32", "float64"):
        for k in range(ROUNDS):
            first = None
            for m in modules:
                before, peak, dt, checksum = run(m, n, dtype)
                label = "this build" if m == modules[0] else m
                if first is None:
                    first = (peak - before, dt, checksum)
                    ratio = ""
                else:
                    ratio = ": %.2fx this build's memory, %.2fx its time%s" % (
                        (peak - before) / first[0], dt / first[1],
                        "" if checksum == first[2] else " (a different image!)")
                print("%s round %d  %-40s +%5.0f MiB peak (%5.0f MiB in all), %6.3f s%s" %
                      (dtype, k + 1, label, peak - before, peak, dt, ratio))


if __name__ == "__main__":
    main()
