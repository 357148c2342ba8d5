"""Reads a .vtu written by meniscus-io's test `write_sample` with meshio and checks it.

Usage: python3 read_vtu.py FILE.vtu   (prints OK and exits 0 when all checks pass)
"""
import sys

import meshio
import numpy as np

m = meshio.read(sys.argv[1])
assert m.points.shape == (3, 3), m.points.shape
assert np.allclose(m.points[:, 0], [0.0, 0.5, 1.0])
assert np.allclose(m.points[:, 2], [-1.0, -2.0, -3.0])
assert len(m.cells) == 1 and m.cells[0].type == "vertex", m.cells
assert m.cells[0].data.reshape(-1).tolist() == [0, 1, 2]
pd = m.point_data
assert pd["id"].reshape(-1).tolist() == [1, 2, 3], pd["id"]
assert pd["type"].reshape(-1).tolist() == [1, 2, 2]
assert pd["v"].shape == (3, 3)
assert np.allclose(pd["v"][1], [0.2, 1.2, 2.2])
assert np.allclose(pd["c_rho"].reshape(-1), [1000.0, 1.2, 999.9])
print("OK", sorted(pd.keys()))
