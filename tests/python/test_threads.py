"""One renderer per thread: renders at once (the GIL released) give each thread's own image."""

import threading

import numpy as np

import lookout
from test_render import sphere_points


def test_a_renderer_per_thread_gives_the_images_of_one_thread():
    points = sphere_points()
    cameras = [lookout.Camera.article().yaw(0.1 * k) for k in range(4)]
    alone = lookout.Renderer(width=96, height=64)
    expected = [alone.render(points, camera=c) for c in cameras]
    results, errors = {}, []

    def work(k):
        try:
            r = lookout.Renderer(width=96, height=64)
            results[k] = [r.render(points, camera=c) for c in cameras]
            assert r.validation_messages == 0
        except Exception as e:  # reported by the main thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for k in range(2):
        for got, want in zip(results[k], expected):
            np.testing.assert_array_equal(got, want)
    assert alone.validation_messages == 0
