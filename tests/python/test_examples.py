"""The Python examples of docs/examples run, and what they write holds what they say."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "docs" / "examples"
MODEL = pathlib.Path(__file__).resolve().parents[2] / "assets" / "models" / "default_scene.glb"
SHARED = pathlib.Path(os.environ.get("RENDU_SHARED_DIR", "/nonexistent"))


def models():
    yield MODEL
    duck = SHARED / "models" / "gltf" / "Duck" / "Duck.glb"
    if duck.exists():
        yield duck


@pytest.mark.parametrize("model", list(models()), ids=lambda p: p.name)
def test_depth_and_ids(tmp_path, model):
    out = tmp_path / "frame.npz"
    printed = subprocess.run([sys.executable, EXAMPLES / "depth_and_ids.py", model, out, "--msaa", "4"], check=True,
                             capture_output=True, text=True).stdout
    frame = np.load(out)
    assert frame["color"].shape == (240, 320, 3) and frame["depth"].shape == (240, 320)
    shown = frame["mesh_id"] != 0xFFFFFFFF
    assert 0.05 < shown.mean() < 0.95
    assert np.all(np.isinf(frame["depth"][~shown]))
    assert "pixels show" in printed


def test_views_pool(tmp_path):
    out = tmp_path / "views.npz"
    subprocess.run([sys.executable, EXAMPLES / "views_pool.py", MODEL, out, "--views", "100", "--processes", "2"], check=True,
                   capture_output=True)
    views = np.load(out)
    assert views["color"].shape == (100, 120, 160, 3)
    assert views["depth"].shape == views["mesh_id"].shape == (100, 120, 160)
    # Every view differs from the next: the camera went round.
    assert all(not np.array_equal(views["color"][i], views["color"][i + 1]) for i in range(99))
