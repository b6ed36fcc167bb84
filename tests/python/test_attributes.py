"""Intensity and class from memory, drawn as the CLI's --color intensity|class draws the same
points read from a PLY; and a Scene that reads the caller's arrays where they are."""

import gc
import sys

import numpy as np
import pytest

import lookout
from conftest import read_png, run_cli
from test_render import ARTICLE, sphere_points


def write_ply(path, points, intensity, classification):
    """An ASCII PLY with intensity and classification, byte by byte from the format's spec."""
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment axes: left-handed, y up\n")
        f.write("element vertex %d\n" % len(points))
        f.write("property float x\nproperty float y\nproperty float z\n")
        f.write("property float intensity\nproperty uchar classification\nend_header\n")
        for p, i, c in zip(points, intensity, classification):
            f.write("%r %r %r %r %d\n" % (float(p[0]), float(p[1]), float(p[2]), float(i), c))


def attributes(n):
    intensity = (np.arange(n) * 7 % 1000).astype(np.float32)  # integers: exact in the text
    classification = (np.arange(n) % 21).astype(np.uint8)  # 19 and 20 are the reserved white
    return intensity, classification


@pytest.mark.parametrize("mode", ["intensity", "class"])
def test_intensity_and_class_from_memory_equal_the_clis_png(renderer, tmp_path, mode):
    points = sphere_points()
    intensity, classification = attributes(len(points))
    write_ply(tmp_path / "a.ply", points, intensity, classification)
    run_cli("render", "--scene", str(tmp_path / "a.ply"), *ARTICLE, "--size", "160x90",
            "--color", mode, "--out", str(tmp_path / "cli.png"))
    if mode == "class":
        img = renderer.render(points, classification=classification, color_by="class")
    else:
        img = renderer.render(points, intensity=intensity, color_by="intensity")
    cli = read_png(tmp_path / "cli.png")
    plain = renderer.render(points)
    np.testing.assert_array_equal(img, cli)
    assert (img != plain).any()  # not the depth ramp
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 10


def test_the_scene_keeps_the_callers_arrays_alive_without_a_copy(renderer):
    points = sphere_points()
    intensity, _ = attributes(len(points))
    before = sys.getrefcount(points)
    scene = lookout.Scene(points, intensity=intensity, color_by="intensity")
    assert sys.getrefcount(points) == before + 1  # held, not copied
    np.testing.assert_array_equal(scene.positions, points)
    np.testing.assert_array_equal(scene.intensity, intensity)
    expect = renderer.render(points, intensity=intensity, color_by="intensity")
    del points, intensity
    gc.collect()
    np.testing.assert_array_equal(renderer.render(scene), expect)
    del scene
    gc.collect()


def test_a_renderer_does_not_keep_the_last_arrays_alive(renderer):
    points = sphere_points()
    before = sys.getrefcount(points)
    renderer.render(points)
    assert sys.getrefcount(points) == before


def test_a_missing_attribute_for_color_by_is_an_error(renderer):
    points = sphere_points(10)
    with pytest.raises(lookout.Error, match="colorBy Intensity: the points have no intensity"):
        renderer.render(points, color_by="intensity")
    with pytest.raises(lookout.Error, match="color_by: expected auto, colors"):
        renderer.render(points, color_by="height")
    with pytest.raises(lookout.Error, match=r"intensity: expected an \(N,\) array"):
        renderer.render(points, intensity=np.zeros(9, np.float32))
    with pytest.raises(lookout.Error, match="classification: expected uint8"):
        renderer.render(points, classification=np.zeros(10, np.int32))
