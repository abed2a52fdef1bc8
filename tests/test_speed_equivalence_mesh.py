"""MeshSurface.boundary_edge_count by sorted integer keys (issue 15) against np.unique on rows.

vp checks a mesh is closed before it sums its pyramids; the count must be the
same as the row-unique count it replaced, on closed, open and non-manifold meshes.
"""

import numpy as np
import pytest

import rqs
from rqs.objects.surface import MeshSurface


def unique_rows_count(faces):
    edges = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2)
    edges.sort(axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return int((counts == 1).sum())


@pytest.mark.parametrize("algorithm", ["march", "track", "tricon"])
def test_reconstructions(algorithm):
    volume = rqs.Volume.from_function(rqs.torus(radius=0.6, tube=0.3), (20, 20, 20), "float")
    for low, high in ((-1.0, 0.0), (-1.0, 0.5)):  # closed; cut by the box's walls
        mesh = getattr(rqs, algorithm)(volume, low, high)
        assert mesh.boundary_edge_count() == unique_rows_count(mesh.faces)


def test_random_faces():
    rng = np.random.default_rng(8)
    for corners in (3, 4):
        for vertices in (4, 50, 3000):
            faces = rng.integers(0, vertices, (500, corners))
            mesh = MeshSurface(rng.random((vertices, 3)), faces)
            assert mesh.boundary_edge_count() == unique_rows_count(faces)
