"""lookout.cull against lookout.cpu.cull, and against the article's numbers."""

import os

import numpy as np

import lookout
from conftest import EXAMPLES


def cloud(n=3000, seed=7):
    rng = np.random.default_rng(seed)
    return rng.uniform(-8, 8, size=(n, 3)).astype(np.float32)


def test_the_articles_verified_point_lands_straight_ahead():
    kept, view = lookout.cpu.cull(np.array([[-2, 2 ** 0.5, 2]]), lookout.Camera.article())
    assert list(kept) == [0]
    np.testing.assert_allclose(view[0], (0, 0, 2), atol=1e-6)


def test_gpu_cull_keeps_what_the_cpu_reference_keeps(renderer):
    points = cloud()
    camera = lookout.Camera((0.5, 0.25, -1), (3, 1, 4))
    for mode in ("behind", "frustum"):
        gi, gv, gs = renderer.cull(points, camera, mode=mode, tolerance=0.5, stats=True)
        ci, cv, cs = lookout.cpu.cull(points, camera, mode=mode, tolerance=0.5, stats=True)
        assert 0 < len(gi) < len(points)
        np.testing.assert_array_equal(gi, ci)  # the decisions are bit-identical
        # The GPU may fuse Tr p's multiply-adds: a few ulps of the largest term (as gpu_test).
        np.testing.assert_allclose(gv, cv, rtol=0, atol=1e-5 * 64)
        assert gs == cs and gs["points_in"] == len(points) and gs["kept"] == len(gi)
    assert cs["outside_sides"] > 0  # the frustum's sides culled something


def test_module_cull_is_the_gpu_cull(renderer):
    points, camera = cloud(500), lookout.Camera.article()
    a = lookout.cull(points, camera)
    b = renderer.cull(points, camera)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])


def test_a_files_non_finite_points_are_culled_and_counted():
    scene = lookout.read(os.path.join(EXAMPLES, "pts.txt"))
    assert len(scene) == 8 and scene.positions.shape == (8, 3)
    kept, _, stats = lookout.cull(scene, lookout.Camera.article(), stats=True)
    _, _, cpu = lookout.cpu.cull(scene, lookout.Camera.article(), stats=True)
    # The file's own comment: three kept, three behind, two not finite.
    assert (stats["kept"], stats["behind"], stats["non_finite"]) == (3, 3, 2)
    assert stats == cpu
