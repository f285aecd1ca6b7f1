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


def test_look_at_sees_what_the_same_orbit_sees():
    scene = rendu.Scene([quad(0.0, 1.0)])
    looked = rendu.render(scene, width=48, height=36, look_at=[(0, 0, 3), (0, 0, 0)], aovs=["depth"])
    orbited = rendu.render(scene, width=48, height=36, orbit=(0, 0, 3), aovs=["depth"])
    assert np.array_equal(looked["color"], orbited["color"])
    assert np.allclose(looked["depth"][18, 24], 3.0, rtol=1e-5)
    upside_down = rendu.render(scene, width=48, height=36, look_at=[(0, 0, 3), (0, 0, 0), (0, -1, 0)])
    assert np.array_equal(upside_down["color"], looked["color"][::-1, ::-1])
    with pytest.raises(rendu.Error, match="^look_at: eye and target must differ$"):
        rendu.render(scene, look_at=[(1, 2, 3), (1, 2, 3)])
    with pytest.raises(rendu.Error, match="^look_at: give one of orbit, look_at and pose$"):
        rendu.render(scene, look_at=[(0, 0, 3), (0, 0, 0)], orbit=(0, 0, 3))
    with pytest.raises(ValueError, match=r"^look_at: expected \(eye, target\) or \(eye, target, up\), each 3 numbers, got shape \(3,\) int64$"):
        rendu.render(scene, look_at=(0, 0, 3))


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


# Arrays of the wrong shape or type: ValueError naming the argument, what it expects and what it got.
@pytest.mark.parametrize("call, message", [
    (lambda: rendu.Mesh(np.zeros((3, 2), np.float32), [[0, 1, 2]]), "positions: expected an (N, 3) array of numbers, got shape (3, 2) float32"),
    (lambda: rendu.Mesh(np.array([["a"] * 3] * 3), [[0, 1, 2]]), "positions: expected an (N, 3) array of numbers, got shape (3, 3) <U1"),
    (lambda: rendu.Mesh(np.zeros((3, 3), np.float32), [[0.0, 1.0, 2.0]]), "triangles: expected an (M, 3) integer array, got shape (1, 3) float64"),
    (lambda: rendu.Mesh(np.zeros((3, 3), np.float32), [[0, 1, -2]]), "triangles: index -2 of triangle 0 is not a vertex index"),
    (lambda: rendu.Mesh(np.zeros((3, 3), np.float32), np.array([[0, 1, 2**63 + 5]], np.uint64)),
     "triangles: index 9223372036854775813 of triangle 0 is not a vertex index"),
    (lambda: rendu.Scene([rendu.Mesh(np.zeros((3, 3), np.float32), [[0, 1, 3]])]), "mesh 0: triangle 0 has index 3, past the last of 3 vertices"),
    (lambda: rendu.Scene([rendu.Mesh(np.full((3, 3), np.nan, np.float32), [[0, 1, 2]])]), "mesh 0: value 0 is not a finite number"),
    (lambda: rendu.render(rendu.built_in(), intrinsics=(80, 80, 32)), "intrinsics: expected 4 numbers (fx, fy, cx, cy) in pixels, got shape (3,) int64"),
    (lambda: rendu.render(rendu.built_in(), intrinsics=[[80, 80], [32, 24]]), "intrinsics: expected 4 numbers (fx, fy, cx, cy) in pixels, got shape (2, 2) int64"),
    (lambda: rendu.render(rendu.built_in(), pose=np.eye(3)), "pose: expected a 4x4 camera-to-world matrix, got shape (3, 3) float64"),
])
def test_bad_arrays_raise_one_line_messages(call, message):
    with pytest.raises(ValueError) as raised:
        call()
    assert str(raised.value) == message


def test_a_number_that_is_not_one_is_a_type_error():
    with pytest.raises(TypeError, match="^near: expected a number, got str$"):
        rendu.render(rendu.built_in(), near="x")


# Bad values: rendu.Error with the very message the command line prints for the same mistake (less its "rendu: "
# and "(see rendu --help)").
@pytest.mark.parametrize("call, args", [
    (lambda: rendu.load("/nonexistent/model.glb"), ["/nonexistent/model.glb"]),
    (lambda: rendu.render(rendu.built_in(), aovs=["colour"]), ["--aov", "colour"]),
    (lambda: rendu.render(rendu.built_in(), intrinsics=(0, 80, 32, 24)), ["--intrinsics", "0,80,32,24"]),
    (lambda: rendu.render(rendu.built_in(), pose=np.diag([2.0, 1, 1, 1])), ["--pose", "2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"]),
    (lambda: rendu.render(rendu.built_in(), msaa=3), ["--msaa", "3"]),
    (lambda: rendu.render(rendu.built_in(), shading="toon"), ["--shading", "toon"]),
    (lambda: rendu.render(rendu.built_in(), orbit=(0, 0, float("inf"))), ["--camera", "0,0,inf"]),
    (lambda: rendu.render(rendu.built_in(), near=1e-30), ["--near", "1e-30"]),
    (lambda: rendu.render(rendu.built_in(), threads=100000), ["--threads", "100000"]),
    (lambda: rendu.render(rendu.built_in(), width=-4, height=10), ["--size", "-4x10"]),
    (lambda: rendu.render(rendu.built_in(), near=5, far=2), ["--near", "5", "--far", "2"]),
])
def test_bad_values_raise_the_command_lines_message(call, args):
    with pytest.raises(rendu.Error) as raised:
        call()
    cli = subprocess.run([RENDU, "--frames", "1", "--out", "unwritten.png", *args], capture_output=True, text=True)
    assert cli.returncode in (1, 2)
    want = cli.stderr.strip()
    want = want.removeprefix("rendu: ").removesuffix(" (see rendu --help)")
    assert str(raised.value) == want


def test_odd_but_valid_arrays_are_taken():
    positions = np.asfortranarray(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], ">f8"))  # big-endian, column-major
    mesh = rendu.Mesh(positions[:, :], [[0, 1, 2]], uvs=np.zeros((3, 2), np.float16))
    assert (mesh.vertex_count, mesh.triangle_count) == (3, 1)
    assert rendu.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], []).triangle_count == 0  # integers, and no triangle
    empty = rendu.render(rendu.Scene([]), width=8, height=8, aovs=["mesh_id"])
    assert np.all(empty["mesh_id"] == rendu.NO_ID)


def test_errors_of_the_library_are_rendu_errors():
    with pytest.raises(rendu.Error):
        rendu.load("/nonexistent/model.glb")
    assert issubclass(rendu.Error, ValueError)


def test_help_documents_every_argument_and_the_stub_matches():
    doc = rendu.render.__doc__
    returns, arguments = doc.split("Arguments (keywords):")
    for name in ("width", "height", "intrinsics", "pose", "orbit", "look_at", "near", "far", "shading", "msaa", "threads", "aovs"):
        assert re.search(rf"^  .*\b{name}\b", arguments, re.MULTILINE), name
    for buffer in ("color", "depth", "normal", "position", "uv", "mesh_id", "triangle_id", "stats"):
        assert re.search(rf"^  {buffer} ", returns, re.MULTILINE), buffer
    stub = ast.parse(STUB.read_text())
    names = {node.name for node in stub.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    assert names == {"Error", "Mesh", "Scene", "load", "built_in", "render"}
    for name in names:
        assert hasattr(rendu, name), name


@pytest.mark.parametrize("msaa", [1, 4])
def test_a_frame_after_a_bigger_one_holds_only_its_own_ids(msaa):
    rendu.render(rendu.built_in(), width=256, height=192, msaa=msaa, aovs=["mesh_id"])
    tiny = rendu.Scene([quad(0.0, 0.1)])
    out = rendu.render(tiny, width=256, height=192, orbit=(0, 0, 3), msaa=msaa, aovs=["mesh_id", "triangle_id", "normal"])
    assert set(np.unique(out["mesh_id"])) == {0, rendu.NO_ID}
    assert set(np.unique(out["triangle_id"])) <= {0, 1, rendu.NO_ID}
    assert 20 < np.count_nonzero(out["mesh_id"] == 0) < 400


def test_loader_warnings_are_the_scenes():
    assert rendu.built_in().warnings == []


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_a_small_frame_after_a_large_one_gives_the_memory_back():
    """Each thread keeps its frame and samples for the next frame, but not at a size 4 times what that frame needs."""
    scene = rendu.built_in()
    rendu.render(scene, width=64, height=64, threads=1)
    small = resident_bytes()
    rendu.render(scene, width=3000, height=3000, msaa=4, aovs=["depth", "mesh_id"], threads=1)
    large = resident_bytes()
    rendu.render(scene, width=64, height=64, msaa=4, aovs=["depth", "mesh_id"], threads=1)
    after = resident_bytes()
    # 3000 x 3000 at 4 samples holds 5 framebuffers of 8 bytes a pixel (360 MB) and the buffers.
    assert large - small > 300e6
    assert after - small < 0.1 * (large - small), (small, large, after)
