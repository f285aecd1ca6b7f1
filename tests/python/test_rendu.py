"""The Python module `rendu` (app/python/rendu_module.cpp): arrays in and out, the command line's frame, exact ids,
calibrated cameras, one-line errors as exceptions, several Python threads at once, and its documentation."""
import ast
import concurrent.futures
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import rendu

RENDU = os.environ.get("RENDU_BINARY", "rendu")
STUB = pathlib.Path(__file__).resolve().parents[2] / "app" / "python" / "rendu.pyi"


def quad(z=0.0, size=1.0):
    """A square facing +z (counter-clockwise seen from +z), centred on the z axis."""
    h = size / 2
    positions = np.array([[-h, -h, z], [h, -h, z], [h, h, z], [-h, h, z]], np.float32)
    return rendu.Mesh(positions, np.array([[0, 1, 2], [0, 2, 3]], np.int32), uvs=np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32))


def test_built_in_frame_is_the_command_lines():
    out = rendu.render(rendu.built_in(), width=64, height=48)
    assert out["color"].shape == (48, 64, 3) and out["color"].dtype == np.uint8
    ppm = subprocess.run([RENDU, "-q", "--frames", "1", "--size", "64x48", "--ppm", "binary", "--out", "-"],
                         check=True, capture_output=True).stdout
    header = b"P6\n64 48\n255\n"
    assert ppm.startswith(header)
    assert np.array_equal(np.frombuffer(ppm[len(header):], np.uint8).reshape(48, 64, 3), out["color"])


@pytest.mark.parametrize("msaa", [1, 4])
def test_ids_are_exactly_the_meshes_and_the_background(msaa):
    scene = rendu.Scene([quad(0.0, 1.0), quad(0.5, 0.4)])
    out = rendu.render(scene, width=96, height=72, orbit=(0, 0, 3), msaa=msaa, aovs=["mesh_id", "triangle_id", "depth"])
    assert out["mesh_id"].shape == (72, 96) and out["mesh_id"].dtype == np.uint32
    assert set(np.unique(out["mesh_id"])) == {0, 1, rendu.NO_ID}
    assert set(np.unique(out["triangle_id"])) == {0, 1, rendu.NO_ID}
    background = out["mesh_id"] == rendu.NO_ID
    assert np.all(np.isinf(out["depth"][background])) and np.all(np.isfinite(out["depth"][~background]))
    # The small square is in front, at distance 2.5 from the eye at z = 3; the large one at 3.
    assert np.allclose(out["depth"][out["mesh_id"] == 1], 2.5, rtol=1e-4)
    assert np.allclose(out["depth"][out["mesh_id"] == 0], 3.0, rtol=1e-4)


def test_intrinsics_and_pose_put_a_known_point_at_its_pixel():
    # The camera at z = 3 looking down -z: in OpenCV's axes (y down, looking along +z) that is a turn of pi about x.
    pose = np.array([[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 3], [0, 0, 0, 1]], np.float64)
    fx, fy, cx, cy = 80.0, 80.0, 31.5, 23.5
    tiny = rendu.Scene([quad(0.0, 0.05)])
    out = rendu.render(tiny, width=64, height=48, intrinsics=(fx, fy, cx, cy), pose=pose, aovs=["mesh_id", "position"])
    ys, xs = np.nonzero(out["mesh_id"] == 0)
    # The square's centre is the origin, 3 in front of the camera: u = fx x / z + cx = cx, v = cy.
    assert abs(xs.mean() - cx) < 0.5 and abs(ys.mean() - cy) < 0.5
    assert np.allclose(out["position"][ys, xs, 2], 0.0, atol=1e-6)


def test_arrays_come_back_without_a_copy():
    out = rendu.render(rendu.built_in(), width=32, height=24, aovs=["depth"])
    for name in ("color", "depth"):
        assert not out[name].flags["OWNDATA"], name  # numpy holds rendu's own vector through a capsule
        assert out[name].flags["C_CONTIGUOUS"], name


def test_several_python_threads_draw_what_one_does():
    scene = rendu.built_in()
    def one(azimuth):
        out = rendu.render(scene, width=80, height=60, orbit=(azimuth, 20, 3), aovs=["mesh_id", "depth"], threads=1)
        return out["color"], out["mesh_id"], out["depth"]
    azimuths = [0, 45, 90, 135, 180, 225, 270, 315]
    alone = [one(a) for a in azimuths]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        together = list(pool.map(one, azimuths))
    for a, b in zip(alone, together):
        for x, y in zip(a, b):
            assert np.array_equal(x, y)
    assert not np.array_equal(alone[0][0], alone[1][0])  # the views differ, so the comparison means something


@pytest.mark.parametrize("call, message", [
    (lambda: rendu.Mesh(np.zeros((3, 2), np.float32), [[0, 1, 2]]), "positions: expected an (N, 3) float array, got shape (3, 2) float32"),
    (lambda: rendu.Mesh(np.zeros((3, 3), np.int64), [[0, 1, 2]]), "positions: expected an (N, 3) float array, got shape (3, 3) int64"),
    (lambda: rendu.Mesh(np.zeros((3, 3), np.float32), [[0.0, 1.0, 2.0]]), "triangles: expected an (M, 3) integer array, got shape (1, 3) float64"),
    (lambda: rendu.Mesh(np.zeros((3, 3), np.float32), [[0, 1, -2]]), "triangles: index -2 at 0 is not a vertex index"),
    (lambda: rendu.Scene([rendu.Mesh(np.zeros((3, 3), np.float32), [[0, 1, 3]])]), "mesh 0: triangle 0 has index 3, past the last of 3 vertices"),
    (lambda: rendu.Scene([rendu.Mesh(np.full((3, 3), np.nan, np.float32), [[0, 1, 2]])]), "mesh 0: value 0 is not a finite number"),
    (lambda: rendu.load("/nonexistent/model.glb"), "/nonexistent/model.glb: no such file"),
    (lambda: rendu.render(rendu.built_in(), aovs=["colour"]), "unknown buffer 'colour'; the buffers are depth, normal, position, uv, mesh_id, triangle_id"),
    (lambda: rendu.render(rendu.built_in(), intrinsics=(0, 80, 32, 24)), "intrinsics: the focal lengths fx and fy must be positive"),
    (lambda: rendu.render(rendu.built_in(), intrinsics=(80, 80, 32)), "intrinsics: expected 4 numbers (fx, fy, cx, cy) in pixels"),
    (lambda: rendu.render(rendu.built_in(), pose=np.diag([2.0, 1, 1, 1])), "pose: not a rigid camera-to-world transform: axis 0 has length 2"),
    (lambda: rendu.render(rendu.built_in(), pose=np.eye(3)), "pose: expected a 4x4 camera-to-world matrix, got shape (3, 3)"),
    (lambda: rendu.render(rendu.built_in(), msaa=3), "msaa 3: must be 1, 2, 4, 8 or 16"),
    (lambda: rendu.render(rendu.built_in(), shading="toon"), "shading 'toon': expected unlit, flat, gouraud, phong or blinn"),
])
def test_bad_arguments_raise_one_line_messages(call, message):
    with pytest.raises(ValueError) as raised:
        call()
    assert str(raised.value).startswith(message), str(raised.value)
    assert "\n" not in str(raised.value)


def test_errors_of_the_library_are_rendu_errors():
    with pytest.raises(rendu.Error):
        rendu.load("/nonexistent/model.glb")
    assert issubclass(rendu.Error, ValueError)


def test_help_documents_every_argument_and_the_stub_matches():
    doc = rendu.render.__doc__
    returns, arguments = doc.split("Arguments (keywords):")
    for name in ("width", "height", "intrinsics", "pose", "orbit", "near", "far", "shading", "msaa", "threads", "aovs"):
        assert re.search(rf"^  .*\b{name}\b", arguments, re.MULTILINE), name
    for buffer in ("color", "depth", "normal", "position", "uv", "mesh_id", "triangle_id", "stats"):
        assert re.search(rf"^  {buffer} ", returns, re.MULTILINE), buffer
    stub = ast.parse(STUB.read_text())
    names = {node.name for node in stub.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    assert names == {"Error", "Mesh", "Scene", "load", "built_in", "render"}
    for name in names:
        assert hasattr(rendu, name), name
