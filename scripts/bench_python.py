"""scripts/bench-python's work (see there)."""

import math
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

import lookout

FRAMES = 60
ROUNDS = 2


def orbit(center, radius):
    """FRAMES eyes on a circle around center, a little above it, all looking at it."""
    eyes = []
    for k in range(FRAMES):
        a = 2 * math.pi * k / FRAMES
        eyes.append((center[0] + radius * math.sin(a), center[1] + 0.4 * radius,
                     center[2] - radius * math.cos(a)))
    return eyes


def run_cli(ply, path, size, work):
    out = os.path.join(work, "frames", "f.png")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    t = time.perf_counter()
    p = subprocess.run(["build/lookout", "render", "--scene", ply, "--path", path, "--size", size,
                        "--point-size", "1", "--out", out], capture_output=True, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        sys.exit("bench-python: the CLI failed: " + p.stderr)
    m = re.search(r"^frame\s+([\d.]+) ms each", p.stdout, re.M)
    return wall, float(m.group(1)) / 1000


def run_python(ply, eyes, target, width, height):
    t = time.perf_counter()
    scene = lookout.read(ply)
    r = lookout.Renderer(width=width, height=height)
    t0 = time.perf_counter()
    checksum = 0
    for eye in eyes:
        img = r.render(scene, eye=eye, target=target, point_size=1)
        checksum += int(img[::97, ::89, 0].sum())
    t1 = time.perf_counter()
    return t1 - t, (t1 - t0) / len(eyes), checksum


OPEN3D = r'''
import sys, time, numpy as np, open3d as o3d
ply, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
eyes = np.array(eval(sys.argv[4])); target = np.array(eval(sys.argv[5]))
t = time.perf_counter()
cloud = o3d.io.read_point_cloud(ply)
vis = o3d.visualization.Visualizer()
vis.create_window(width=w, height=h, visible=False)
vis.add_geometry(cloud)
vis.get_render_option().point_size = 1
ctl = vis.get_view_control()
t0 = time.perf_counter()
for e in eyes:
    front = (e - target) / np.linalg.norm(e - target)
    ctl.set_lookat(target); ctl.set_front(front); ctl.set_up([0, 1, 0])
    vis.poll_events(); vis.update_renderer()
    img = np.asarray(vis.capture_screen_float_buffer(do_render=True))
t1 = time.perf_counter()
print(t1 - t, (t1 - t0) / len(eyes))
'''


def run_open3d(ply, eyes, target, width, height):
    try:
        subprocess.run(["/usr/bin/python3", "-c", "import open3d"], check=True,
                       capture_output=True)
        subprocess.run(["xvfb-run", "--help"], capture_output=True)
    except (subprocess.CalledProcessError, FileNotFoundError):
        return None
    p = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 %dx%dx24" % (width, height),
                        "/usr/bin/python3", "-c", OPEN3D, ply, str(width), str(height),
                        repr([list(e) for e in eyes]), repr(list(target))],
                       capture_output=True, text=True)
    if p.returncode != 0:
        print("open3d  failed: " + p.stderr.strip().splitlines()[-1])
        return None
    wall, frame = map(float, p.stdout.split()[-2:])
    return wall, frame


def main():
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 1000000
    size = sys.argv[2] if len(sys.argv) > 2 else "1920x1080"
    width, height = map(int, size.split("x"))
    with tempfile.TemporaryDirectory(prefix="lookout-bench-python-") as work:
        ply = os.path.join(work, "cloud.ply")
        subprocess.run(["build/lookout", "gen-points", "--count", str(count), "--colors",
                        "--out", ply], check=True, capture_output=True)
        positions = lookout.read(ply).positions
        lo, hi = positions.min(axis=0), positions.max(axis=0)
        center = tuple(float(v) for v in (lo + hi) / 2)
        eyes = orbit(center, 1.2 * float(np.linalg.norm(hi - lo)))
        path = os.path.join(work, "orbit.path")
        with open(path, "w") as f:
            for e in eyes:
                f.write("lookat %r,%r,%r %r,%r,%r\n" % (*e, *center))
        print("bench-python: %d points, %s, %d frames an orbit, %d rounds (cli, python, open3d "
              "interleaved); %d cores, load %.1f" % (count, size, FRAMES, ROUNDS,
                                                     os.cpu_count(), os.getloadavg()[0]))
        for k in range(ROUNDS):
            cli_wall, cli_frame = run_cli(ply, path, size, work)
            py_wall, py_frame, _ = run_python(ply, eyes, center, width, height)
            print("round %d  cli     %6.2f frames/s (%.1f ms a frame), whole run %.2f s" %
                  (k + 1, 1 / cli_frame, 1000 * cli_frame, cli_wall))
            print("         python  %6.2f frames/s (%.1f ms a frame), whole run %.2f s: "
                  "%.2fx the cli's frames/s, %.2fx its whole run" %
                  (1 / py_frame, 1000 * py_frame, py_wall, cli_frame / py_frame,
                   cli_wall / py_wall))
            o3d = run_open3d(ply, eyes, center, width, height)
            if o3d is None:
                print("         open3d  not installed (python3-open3d, xvfb), skipped")
            else:
                print("         open3d  %6.2f frames/s (%.1f ms a frame), whole run %.2f s: "
                      "the cli's frames/s is %.2fx its, python's %.2fx" %
                      (1 / o3d[1], 1000 * o3d[1], o3d[0], o3d[1] / cli_frame, o3d[1] / py_frame))


if __name__ == "__main__":
    main()
