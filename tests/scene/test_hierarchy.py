"""Areas by spectral clustering on graphs with known cluster counts."""

import numpy as np

from tidyscene.scene.hierarchy import build_areas, eigengap_count, normalised_laplacian
from tidyscene.scene.model import Box, Room, SceneGraph, SceneObject


def block_adj(sizes, bridges=()):
    n = sum(sizes)
    a = np.zeros((n, n))
    start = 0
    for s in sizes:
        a[start:start + s, start:start + s] = 1
        start += s
    for i, j in bridges:
        a[i, j] = a[j, i] = 1
    np.fill_diagonal(a, 0)
    return a


def test_laplacian_zero_eigenvalue_per_component():
    vals = np.linalg.eigvalsh(normalised_laplacian(block_adj([3, 4, 2])))
    assert np.sum(np.abs(vals) < 1e-9) == 3


def test_eigengap_counts():
    assert eigengap_count(block_adj([4, 4, 4])) == 3
    assert eigengap_count(block_adj([6])) == 1
    # two cliques joined by one bridge: still two clusters by the eigengap
    assert eigengap_count(block_adj([5, 5], bridges=[(0, 5)])) == 2
    assert eigengap_count(np.zeros((1, 1))) == 1
    # two isolated objects: flat eigengap, but never merge disconnected groups
    assert eigengap_count(np.zeros((2, 2))) == 2


def cluster_scene(groups, spacing=10.0, room_id="kitchen_0"):
    objs = []
    for gi, n in enumerate(groups):
        for k in range(n):
            objs.append(SceneObject(
                id=f"o{gi}_{k}", category="box", type="receptacle", room=room_id,
                box=Box(center=(gi * spacing + 0.7 * k, (k % 2) * 0.5, 0.5),
                        extent=(0.4, 0.4, 1.0))))
    return SceneGraph(rooms=[Room(id=room_id, category="kitchen")], objects=objs)


def test_build_areas_three_groups():
    g = build_areas(cluster_scene([3, 4, 2]))
    assert [a.id for a in g.areas] == ["kitchen_0/area_0", "kitchen_0/area_1",
                                       "kitchen_0/area_2"]
    got = sorted(sorted(a.members) for a in g.areas)
    want = sorted(sorted(f"o{gi}_{k}" for k in range(n)) for gi, n in enumerate([3, 4, 2]))
    assert got == want


def test_build_areas_one_group_and_deterministic():
    g = cluster_scene([5])
    a1, a2 = build_areas(g), build_areas(g)
    assert len(a1.areas) == 1 and a1.areas == a2.areas
    assert a1.areas[0].members == [o.id for o in g.objects]


def test_build_areas_per_room_and_skips_roomless():
    g = cluster_scene([2, 2])
    extra = SceneObject(id="lone", category="door", type="other",
                        box=Box(center=(50, 50, 1), extent=(1, 0.1, 2)))
    g = g.model_copy(update={"objects": [*g.objects, extra]})
    areas = build_areas(g).areas
    assert all(a.room == "kitchen_0" for a in areas) and len(areas) == 2
    assert all("lone" not in a.members for a in areas)


def _sequential_kmeans(emb, k, seed):
    """k-means as it ran before the starts were seeded together: each start's seeds drawn
    by _plusplus, then its Lloyd iterations, start after start."""
    from tidyscene.scene import hierarchy as h

    x = emb / np.linalg.norm(emb, axis=1, keepdims=True)
    rng = np.random.default_rng(seed)
    best, best_inertia = None, np.inf
    for _ in range(h.N_INIT):
        lab, inertia = h._lloyd(x, h._plusplus(x, k, rng))
        if inertia < best_inertia - 1e-12:
            best, best_inertia = lab, inertia
    return best


def test_starts_seeded_together_give_the_sequential_seeds_and_labels():
    from tidyscene.scene import hierarchy as h

    rng = np.random.default_rng(3)
    together = 0
    for trial in range(200):
        n, dim = int(rng.integers(2, 70)), int(rng.integers(1, 16))
        k = int(rng.integers(2, n + 1))
        emb = rng.normal(size=(n, dim))
        if trial % 4 == 0:  # repeated points: some starts run out of distinct ones
            emb[: n // 2] = emb[0]
        x = emb / np.linalg.norm(emb, axis=1, keepdims=True)
        r1, r2 = np.random.default_rng(trial), np.random.default_rng(trial)
        seeds = h._plusplus_starts(x, k, r2, h.N_INIT)
        if seeds is not None:
            together += 1
            for s in range(h.N_INIT):
                assert np.array_equal(seeds[s], h._plusplus(x, k, r1))
            assert r1.random() == r2.random()  # the stream is left where the starts left it
        assert np.array_equal(h._kmeans(emb, k, trial), _sequential_kmeans(emb, k, trial))
    assert 100 < together < 200  # both paths were taken


def test_components_as_scipy_numbers_them():
    from scipy import sparse
    from scipy.sparse.csgraph import connected_components as scipy_components

    from tidyscene.scene.hierarchy import connected_components

    rng = np.random.default_rng(7)
    for trial in range(100):
        n = int(rng.integers(1, 40))
        a = (rng.random((n, n)) < rng.uniform(0.0, 0.15)).astype(float)
        a = np.triu(a, 1) + np.triu(a, 1).T
        want_n, want = scipy_components(sparse.csr_matrix(a), directed=False)
        got_n, got = connected_components(a)
        assert got_n == want_n and np.array_equal(got, want), trial


def test_rooms_of_a_house_need_no_scipy():
    """Clustering rooms up to DENSE_MAX objects imports nothing of SciPy (its import costs more
    than a whole house's clustering); a bigger room's adjacency is a SciPy sparse matrix."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from tidyscene.scene.hierarchy import DENSE_MAX, adjacency, build_areas\n"
        "from tidyscene.scene.model import Box, Room, SceneGraph, SceneObject\n"
        "def objs(n, step):\n"
        "    return [SceneObject(id=f'o{k}', category='box', type='receptacle', room='r',\n"
        "            box=Box(center=(step * k, 0, 0.5), extent=(0.4, 0.4, 1.0)))\n"
        "            for k in range(n)]\n"
        "g = SceneGraph(rooms=[Room(id='r', category='kitchen')], objects=objs(9, 1.5))\n"
        "print(len(build_areas(g).areas) >= 1)\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))\n"
        "print(type(adjacency(objs(DENSE_MAX + 1, 0.5))).__module__.split('.')[0])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split("\n")
    assert out[:3] == ["True", "[]", "scipy"]


def test_rooms_run_together_give_each_room_its_own_kmeans():
    """_kmeans_many (the rooms of a house padded to one shape, decisions certified against
    the batched arithmetic's rounding) gives every room exactly _kmeans's labels, also rooms
    with repeated points and exact ties, which it leaves to _kmeans."""
    from tidyscene.scene import hierarchy as h

    rng = np.random.default_rng(11)
    problems = []
    for trial in range(120):
        n, dim = int(rng.integers(3, 70)), int(rng.integers(1, 12))
        k = int(rng.integers(2, n))
        emb = rng.normal(size=(n, dim))
        if trial % 5 == 0:  # repeated points
            emb[: n // 2] = emb[0]
        if trial % 7 == 0:  # a grid: equidistant points, exact ties
            emb = np.stack([np.arange(n) % 3, np.arange(n) // 3 % 3], 1).astype(float) + 1
            k = min(k, 5)
        problems.append((emb, k))
    fell_back = []
    exact = h._kmeans

    def counted(emb, k, seed):
        fell_back.append(k)
        return exact(emb, k, seed)

    h._kmeans = counted
    try:
        got = h._kmeans_many(problems, seed=0)
    finally:
        h._kmeans = exact
    for (emb, k), lab in zip(problems, got, strict=True):
        assert np.array_equal(lab, exact(emb, k, 0))
    assert 0 < len(fell_back) < len(problems) // 2  # both paths were taken
