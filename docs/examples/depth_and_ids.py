"""Renders a model's colour, depth and ids with the rendu module and saves them as one .npz.

    python3 depth_and_ids.py MODEL OUT.npz [--msaa 4]
"""
import argparse

import numpy as np
import rendu

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("model")
parser.add_argument("out")
parser.add_argument("--msaa", type=int, default=1)
args = parser.parse_args()

scene = rendu.load(args.model, fit=True)  # framed at the origin, radius 1: the default orbit sees it whole
frame = rendu.render(scene, width=320, height=240, orbit=(30, 20, 3), msaa=args.msaa, aovs=["depth", "mesh_id", "triangle_id"])
np.savez_compressed(args.out, color=frame["color"], depth=frame["depth"], mesh_id=frame["mesh_id"], triangle_id=frame["triangle_id"])
shown = frame["mesh_id"] != rendu.NO_ID
print(f"{scene.name}: {shown.sum()} pixels show {len(np.unique(frame['mesh_id'][shown]))} of {scene.mesh_count} meshes, "
      f"depth {frame['depth'][shown].min():.3f} to {frame['depth'][shown].max():.3f}")
