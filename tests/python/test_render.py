"""lookout.Renderer.render: arrays in, the image the CLI writes for the same scene out."""

import os

import numpy as np
import pytest

import lookout
from conftest import EXAMPLES, SOURCE_DIR, read_png, run_cli

ARTICLE = ["--eye", "-1,0,1", "--target", "-2,0,2", "--pitch", "45"]


def sphere_points(n=400):
    """n points on a sphere of radius 2 around the article's verified point, coordinates
    rounded to 1/64 so the PLY text below reads back as the same floats."""
    k = np.arange(n) + 0.5
    phi = np.arccos(1 - 2 * k / n)
    theta = np.pi * (1 + 5 ** 0.5) * k
    p = np.stack([np.cos(theta) * np.sin(phi), np.cos(phi), np.sin(theta) * np.sin(phi)], 1)
    p = 2 * p + np.array([-2, 2 ** 0.5, 2])
    return (np.round(p * 64) / 64).astype(np.float32)


def write_ply(path, points, colors):
    """An ASCII PLY, byte by byte from the format's spec, in the article's world."""
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment axes: left-handed, y up\n")
        f.write("element vertex %d\n" % len(points))
        f.write("property float x\nproperty float y\nproperty float z\n")
        f.write("property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
        for p, c in zip(points, colors):
            f.write("%r %r %r %d %d %d\n" % (float(p[0]), float(p[1]), float(p[2]), *c))


def test_render_of_arrays_equals_the_clis_png(renderer, tmp_path):
    points = sphere_points()
    colors = (np.arange(len(points) * 3).reshape(-1, 3) * 37 % 256).astype(np.uint8)
    write_ply(tmp_path / "s.ply", points, colors)
    run_cli("render", "--scene", str(tmp_path / "s.ply"), *ARTICLE, "--size", "160x90",
            "--out", str(tmp_path / "cli.png"))
    img = renderer.render(points, colors)  # the article's camera by default
    assert img.shape == (90, 160, 4) and img.dtype == np.uint8
    cli = read_png(tmp_path / "cli.png")
    assert (img != cli).any(axis=2).sum() == 0
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 10  # points were drawn, not just a clear


def test_render_of_a_read_file_equals_the_clis_png(renderer, tmp_path):
    path = os.path.join(EXAMPLES, "cloud.ply")
    run_cli("render", "--scene", path, "--eye", "0,1,-6", "--target", "-2,1.4,2",
            "--size", "160x90", "--point-size", "3", "--out", str(tmp_path / "cli.png"))
    scene = lookout.read(path)
    img = renderer.render(scene, eye=(0, 1, -6), target=(-2, 1.4, 2), point_size=3)
    np.testing.assert_array_equal(img, read_png(tmp_path / "cli.png"))


def test_float64_points_draw_as_their_float32_values(renderer):
    points = sphere_points()
    a = renderer.render(points)
    b = renderer.render(points.astype(np.float64))
    np.testing.assert_array_equal(a, b)


def test_depth_and_index_images_name_the_point_each_pixel_shows(renderer):
    points = sphere_points()
    camera = lookout.Camera.article()
    img, depth, index = renderer.render(points, camera=camera, depth=True, index=True)
    assert depth.shape == (90, 160) and depth.dtype == np.float32
    assert index.shape == (90, 160) and index.dtype == np.uint32
    drawn = index != 0xFFFFFFFF
    assert drawn.sum() > 50
    assert np.isnan(depth[~drawn]).all()
    # Each drawn pixel's depth is its point's view z, as the CPU reference computes it.
    kept, view = lookout.cpu.cull(points, camera)
    z = np.full(len(points), np.nan, np.float32)
    z[kept] = view[:, 2]
    np.testing.assert_allclose(depth[drawn], z[index[drawn]], rtol=1e-5)


def test_a_scene_is_drawn_again_from_another_camera(renderer):
    scene = lookout.Scene(sphere_points())
    a = renderer.render(scene, camera=lookout.Camera.article())
    b = renderer.render(scene, camera=lookout.Camera.article().yaw(0.3))
    c = renderer.render(scene, camera=lookout.Camera.article())
    assert (a != b).any()
    np.testing.assert_array_equal(a, c)


def test_the_view_matrix_round_trips_in_each_convention():
    camera = lookout.Camera((1, 2, 3), (-2, 0, 5)).roll(0.2)
    for convention in ("article", "opengl", "opencv"):
        again = lookout.Camera.from_view_matrix(camera.view_matrix(convention), convention)
        np.testing.assert_allclose(again.view_matrix(), camera.view_matrix(), atol=1e-12)
    # The article's worked example: Tr's last column (0, 1, -1) after the pitch.
    np.testing.assert_allclose(lookout.Camera.article().view_matrix()[:3, 3], (0, 1, -1),
                               atol=1e-12)
    gl = lookout.Camera.article().view_matrix("opengl")
    np.testing.assert_allclose(gl[2], -lookout.Camera.article().view_matrix()[2], atol=1e-12)


def test_write_png_writes_the_pixels_rendered(renderer, tmp_path):
    img = renderer.render(sphere_points(), background=(1, 1, 1))
    lookout.write_png(str(tmp_path / "a.png"), img)
    np.testing.assert_array_equal(read_png(tmp_path / "a.png"), img)
    assert (img[0, 0] == (255, 255, 255, 255)).all()  # the background as given, sRGB


def test_a_mesh_file_is_drawn_as_the_cli_draws_it(renderer, tmp_path):
    # OBJ is right-handed, y up: the CLI's --eye 0,1,-4 (the file's coordinates) is the world's
    # (0, 1, 4), where the API's cameras are.
    path = os.path.join(SOURCE_DIR, "tests", "data", "tetra.obj")
    run_cli("render", "--scene", path, "--eye", "0,1,-4", "--target", "0,0,0",
            "--size", "160x90", "--out", str(tmp_path / "cli.png"))
    scene = lookout.read(path)
    assert (len(scene), scene.object_count, scene.format) == (0, 1, "OBJ")
    img = renderer.render(scene, eye=(0, 1, 4), target=(0, 0, 0))
    np.testing.assert_array_equal(img, read_png(tmp_path / "cli.png"))
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 20  # the lit faces, not a clear


def test_read_maps_the_files_axes_as_up_and_handedness_say(tmp_path):
    path = os.path.join(EXAMPLES, "cloud.ply")  # states the article's world: left-handed, y up
    world = lookout.read(path).positions
    # Left-handed z up: world x = file x, y = file z, z = right x up = x cross z = -file y.
    zup = lookout.read(path, up="z", handedness="left").positions
    np.testing.assert_array_equal(zup, world[:, [0, 2, 1]] * np.float32([1, 1, -1]))
    with pytest.raises(lookout.Error, match="--up: expected x, y, z, -x, -y or -z, got 'w'"):
        lookout.read(path, up="w")
