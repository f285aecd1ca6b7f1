"""Renders 100 views around a model on a process pool and writes them as one .npz: colour, depth and mesh ids of each.

    python3 views_pool.py MODEL OUT.npz [--views 100] [--processes N]

Each process loads the model once (the pool's initializer) and renders its share of the views on one thread, so the
processes keep every core busy.
"""
import argparse
import multiprocessing

import numpy as np
import rendu

scene = None


def load(model):
    global scene
    scene = rendu.load(model, fit=True)


def view(i, count):
    azimuth, elevation = 360.0 * i / count, 30.0 * np.sin(2 * np.pi * i / count)
    out = rendu.render(scene, width=160, height=120, orbit=(azimuth, elevation, 3), threads=1, aovs=["depth", "mesh_id"])
    return out["color"], out["depth"], out["mesh_id"]


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("out")
    parser.add_argument("--views", type=int, default=100)
    parser.add_argument("--processes", type=int, default=None)
    args = parser.parse_args()
    with multiprocessing.Pool(args.processes, initializer=load, initargs=(args.model,)) as pool:
        views = pool.starmap(view, [(i, args.views) for i in range(args.views)])
    colors, depths, ids = (np.stack(v) for v in zip(*views))
    np.savez_compressed(args.out, color=colors, depth=depths, mesh_id=ids)
    print(f"{args.views} views of {args.model}: color {colors.shape}, depth {depths.shape}, mesh_id {ids.shape}")
