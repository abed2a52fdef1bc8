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


def test_mesh_distance_is_the_same_whatever_the_first_candidate_count():
    # K_NEAREST only sets how many centroids are fetched first; the refinement makes the
    # distance exact, so 8 (the speed setting) and 16 (the former one) agree bit for bit.
    from rqs.metrics.meshdistance import MeshDistance

    volume = rqs.Volume.from_function(rqs.sphere(radius=0.8), (24, 24, 24), "float")
    mesh = rqs.march(volume, -1.0, 0.0)
    distance = MeshDistance(mesh.vertices, mesh.triangles())
    rng = np.random.default_rng(4)
    points = rng.normal(size=(20_000, 3))
    points *= (0.8 + rng.normal(scale=0.05, size=(len(points), 1))) / np.linalg.norm(
        points, axis=1, keepdims=True)
    results = []
    for k in (16, 8):
        distance.k = k
        results.append(distance.distance(points))
    assert np.array_equal(results[0], results[1])
