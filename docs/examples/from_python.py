# from_python.py: README's "From your own program" in Python (PYTHONPATH=build/python).
import numpy as np
import lookout

points = np.random.default_rng(1).uniform(-1, 1, (100000, 3)).astype(np.float32)
colors = ((points + 1) * 127.5).astype(np.uint8)  # x, y, z as red, green, blue
camera = lookout.Camera(eye=(0, 0.5, -3), target=(0, 0, 0)).strafe(0.5).forward(2.5)
r = lookout.Renderer(width=640, height=360)
img = r.render(points, colors, camera=camera)  # (360, 640, 4) uint8
kept, view = lookout.cull(points, camera)  # on the GPU: indices, view-space positions
assert (kept == lookout.cpu.cull(points, camera)[0]).all()  # the CPU reference agrees
print(img.shape, img.dtype, len(kept), "of", len(points), "points in front of the camera")
