"""Bad arrays and values: each a lookout.Error whose message names the argument and the value."""

import numpy as np
import pytest

import lookout

GOOD = np.zeros((4, 3), np.float32) + np.array([-2, 1.4, 2], np.float32)


@pytest.mark.parametrize("points, message", [
    (np.zeros((4, 2), np.float32), r"points: expected an \(N, 3\) array, got shape \(4, 2\)"),
    (np.zeros(12, np.float32), r"points: expected an \(N, 3\) array, got shape \(12,\)"),
    (np.zeros((4, 3), np.int64), "points: expected float32 or float64, got int64"),
    (np.zeros((0, 3), np.float32), r"points: no points \(an empty array\)"),
    (np.array([[0, 0, 0], [1, np.nan, 2]], np.float32),
     r"points: point 1 is not finite \(1, nan, 2\)"),
    (np.zeros((4, 6), np.float32)[:, ::2], "points: expected a C-contiguous array"),
    ([[0, 0, 0]], "points: expected an \\(N, 3\\) numpy array or a lookout.Scene"),
])
def test_bad_points_are_a_clear_error(renderer, points, message):
    with pytest.raises(lookout.Error, match=message):
        renderer.render(points)
    with pytest.raises(lookout.Error, match=message):
        lookout.cpu.cull(points, lookout.Camera.article())


def test_bad_colors_are_a_clear_error(renderer):
    with pytest.raises(lookout.Error, match="colors: expected uint8"):
        renderer.render(GOOD, np.zeros((4, 3), np.float32))
    with pytest.raises(lookout.Error, match=r"colors: expected one row per point \(4\), got 3"):
        renderer.render(GOOD, np.zeros((3, 3), np.uint8))


def test_a_camera_the_math_refuses_is_a_clear_error(renderer):
    with pytest.raises(lookout.Error, match="eye"):
        lookout.Camera((1, 2, 3), (1, 2, 3))
    with pytest.raises(lookout.Error, match=r"pointSize: expected 1..64 pixels"):
        renderer.render(GOOD, point_size=100)
    with pytest.raises(lookout.Error, match="eye, target: give both"):
        renderer.render(GOOD, eye=(0, 0, 0))


def test_a_missing_file_is_the_clis_message():
    with pytest.raises(lookout.Error, match="no such file: nowhere.ply"):
        lookout.read("nowhere.ply")
