# SPDX-License-Identifier: BSD-3-Clause
"""Rebuilds the wild corpus (the input of wild_corpus.py) from mirrors of three public repositories.

    git clone --bare https://github.com/alecjacobson/common-3d-test-models
    git clone --bare https://github.com/libigl/libigl-tutorial-data
    git clone --bare https://github.com/mikedh/trimesh
    /usr/bin/python3 Testing/Benchmarks/make_corpus.py --out ../corpus \\
        common-3d-test-models.git libigl-tutorial-data.git trimesh.git [--check]

Each argument is a git directory (bare or not); which repository it is is told by the commit recorded below
(`git cat-file -e COMMIT`), so the order does not matter. Every file is taken at that commit, with
`git show COMMIT:PATH`, and its blob id is compared with the one recorded here: the corpus is the same
bytes for everyone, or the script stops. The models are never committed into this repository.

Writes OUT/NAME.EXT for the 30 models and OUT/MANIFEST.tsv (tab separated, a header line) with the
columns name, file, kind (broken / valid), meshable (no: a 2D sheet, an open face scan or a random soup,
which enclose no volume), triangles, problems, source (owner/repo@commit:path), origin (what the
repository's README names as the model's origin) and licence (what the repository states).

The defects in `problems` were measured once and are recorded here (so the MANIFEST does not depend on
the checker): vertices merged at identical coordinates, then boundary edges (one face), non-manifold
edges (three or more faces), components (faces joined across edges), degenerate faces (a repeated
vertex), zero-area faces, duplicate faces, misoriented edges, and self-intersections (pairs of triangles
with no shared vertex where an edge of one crosses the other; coplanar overlaps not counted). --check
measures them again and reports any difference.

Four further rows of the previous corpus, "alpha wrap" closed versions of four broken models, were made
by odtmesh's own surface repair, not taken from a public repository: they are not rebuilt here (make
them with `odtmesh --surface-repair` when that lands, and add them to the MANIFEST by hand).
"""
import argparse
import os
import subprocess
import sys

import numpy as np

REPOS = {
    "alecjacobson/common-3d-test-models": "8a4f8642acaf43f9cd7b67858a1502e1055ef202",
    "libigl/libigl-tutorial-data": "c1f9ede366d02e3531ecbaec5e3769312f31cccd",
    "mikedh/trimesh": "a513c0e2cfa6dfbd3121a6dfd8ceb002b9ef55d8",
}
C3D, IGL, TRI = REPOS

# What each repository says of the licence (checked in its README and LICENSE at the commit above).
NO_LICENCE_C3D = "none stated (repo has no LICENSE)"
NO_LICENCE_IGL = "none stated (repo has no LICENSE)"
MIT_TRIMESH = "MIT (trimesh LICENSE.md; no separate licence for models/)"

# name, repo, path, blob id, kind, meshable, triangles, problems, origin (as the repository's README says), licence
MODELS = [
    # --- broken: scans with open bases and holes
    ("stanford-bunny", C3D, "data/stanford-bunny.obj", "980d8f4642b6ea9c238d130a595246ac2260ee56", "broken", "yes",
     69451, "open (223 boundary edges)", "Stanford 3D Scanning Repository", NO_LICENCE_C3D),
    ("bunny-trimesh", TRI, "models/bunny.ply", "ab8423ad3c99dcb238c1e1207b5503f544e18f50", "broken", "yes",
     16301, "open (123 boundary edges); 150 non-manifold edges; 87 duplicate faces",
     "not stated (the Stanford bunny, by its shape)",
     MIT_TRIMESH),
    ("beetle-alt", C3D, "data/beetle-alt.obj", "2603f1cf7637844ab78d849994add5ebbcf3f9eb", "broken", "yes",
     38656, "open (1136 boundary edges)", "Ivan Sutherland (common alt .obj)", NO_LICENCE_C3D),
    ("camelhead", IGL, "camelhead.off", "9bfd194b1bc4dd4b10e394f41b05e91643a64779", "broken", "yes",
     22704, "open (56 boundary edges); self-intersecting (3 crossing triangle pairs)", "Sorkine and Cohen-Or 2004",
     NO_LICENCE_IGL),
    ("lion", IGL, "lion.off", "6aa7cd79a038749b98f9f2602e4829037295bcc7", "broken", "yes",
     16674, "open (36 boundary edges)", "? (README)", NO_LICENCE_IGL),
    ("face", IGL, "face.obj", "b07bc4c5241330e8bc15cef5d50c166e4346240c", "broken", "no",
     51712, "open (96 boundary edges): a face scan, encloses no volume", "not listed in README", NO_LICENCE_IGL),
    # --- broken: hand-made or CAD models with cracks, several shells, self-intersections
    ("beetle", C3D, "data/beetle.obj", "6ed2169f73a00e1739783e8ec785ec83642d8cf9", "broken", "yes",
     2053, "open (296 boundary edges); 47 non-manifold edges; 2 components; self-intersecting (31 crossing "
     "triangle pairs)", "Ivan Sutherland", NO_LICENCE_C3D),
    ("cow", C3D, "data/cow.obj", "524087bee724ba5cd0f005aeb0d718c10dd6adf4", "broken", "yes",
     5804, "closed but self-intersecting (71 crossing triangle pairs)", "Viewpoint Animation Engineering / Sun "
     "Microsystems", NO_LICENCE_C3D),
    ("beast", C3D, "data/beast.obj", "8c2981e24216f3c5b3f89981061c8a54a2f5fa7d", "broken", "yes",
     64618, "2 non-manifold edges; self-intersecting (928 crossing triangle pairs); 2 duplicate faces", "Autodesk",
     NO_LICENCE_C3D),
    ("ogre", C3D, "data/ogre.obj", "9a998628e8bed8b55120c204298f4a9be49a3fb7", "broken", "yes",
     124008, "open (200 boundary edges); 44 components; self-intersecting (8701 crossing triangle pairs); "
     "4 zero-area faces", "Kiaran Ritchie", NO_LICENCE_C3D),
    ("teapot", C3D, "data/teapot.obj", "c839837bfc09f5d5bac4aa757fcbd9f16ddd7ec1", "broken", "yes",
     6320, "open (160 boundary edges); 4 components; self-intersecting (151 crossing triangle pairs)",
     "Martin Newell", NO_LICENCE_C3D),
    ("suzanne", C3D, "data/suzanne.obj", "5f3e0ae0bd08db59f723a1e263b82f6820c8cb50", "broken", "yes",
     968, "open (42 boundary edges); 1 non-manifold edge; 3 components; self-intersecting (86 crossing triangle "
     "pairs); 1 duplicate face", "Blender", NO_LICENCE_C3D),
    ("truck", IGL, "truck.obj", "c2542e6e6840e1f1c9e15647cc348d276e91e179", "broken", "yes",
     4770, "open (1388 boundary edges); 54 non-manifold edges; 59 components; self-intersecting (411 crossing "
     "triangle pairs); 64 misoriented edges", "SHREC 2009", NO_LICENCE_IGL),
    ("cycloidal", TRI, "models/cycloidal.ply", "3bb3777e867693de87ac5ce4f93634d5ab5e78b1", "broken", "yes",
     43368, "242 non-manifold edges; 112 components; self-intersecting (29550 crossing triangle pairs)",
     "not stated (a trimesh test model, CAD)", MIT_TRIMESH),
    ("counter", TRI, "models/counter.unitsmm.STL", "509894256c95e9a5a8bba51a9340fd796157ea56", "broken", "yes",
     83750, "6 components; self-intersecting (2272 crossing triangle pairs)", "not stated (a trimesh test model, CAD)",
     MIT_TRIMESH),
    ("box", TRI, "models/box.STL", "c203c158c4c3f272657ac02bb6e1f3849458ed39", "broken", "yes",
     8954, "10 components; self-intersecting (666 crossing triangle pairs)", "not stated (a trimesh test model, CAD)",
     MIT_TRIMESH),
    ("chair", TRI, "models/chair_model.obj", "eee96ea26762ddd96af9e76931202d139f7ec110", "broken", "yes",
     12756, "9518 non-manifold edges; 3 components; self-intersecting (2356 crossing triangle pairs); 6382 "
     "duplicate faces", "not stated (a trimesh test model)", MIT_TRIMESH),
    ("rabbit", TRI, "models/rabbit.obj", "5c91d1df12975cda6e091824b071171fc8e79af8", "broken", "yes",
     1252, "9 components; self-intersecting (191 crossing triangle pairs)", "not stated (a trimesh test model)",
     MIT_TRIMESH),
    ("featuretype", TRI, "models/featuretype.STL", "c8848936b8bff025a1c2780d583fe063304499ba", "broken", "yes",
     3476, "open (576 boundary edges): a CAD export with cracks", "not stated (a trimesh test model, CAD)",
     MIT_TRIMESH),
    ("octagonal-pocket", TRI, "models/octagonal_pocket.stl", "37a16cc8fee4ee70fff0c477b3c7750565276e5e", "broken",
     "yes", 3262, "open (54 boundary edges); 5 components", "not stated (a trimesh test model, CAD)", MIT_TRIMESH),
    ("capsule", TRI, "models/capsule.obj", "03de2686fd28c1595f3566756c8c4492b149da79", "broken", "yes",
     10200, "200 degenerate faces (collapsed at the poles)", "not stated (a trimesh test model)", MIT_TRIMESH),
    ("wallhole", TRI, "models/wallhole.obj", "43e583569273142cd4b74cc93829606fd109863b", "broken", "yes",
     66, "1 non-manifold edge; 11 zero-area faces; 1 duplicate face", "not stated (a trimesh test model)", MIT_TRIMESH),
    # --- broken: no volume at all
    ("bump-domain", IGL, "bump-domain.obj", "e696d4d47e13c890229c4a6c17bf41befd337ae8", "broken", "no",
     8058, "open (284 boundary edges): a flat 2D sheet (z = 0)", "? (README)", NO_LICENCE_IGL),
    ("soup", TRI, "models/soup.stl", "a9bc70f799c90ce227d50badbdfd631fde04a0ac", "broken", "no",
     100, "a random triangle soup: 100 components, open (300 boundary edges), self-intersecting (1248 crossing "
     "triangle pairs)", "not stated (a trimesh test model)", MIT_TRIMESH),
    # --- valid: closed, manifold, consistently oriented, one component, no self-intersection found
    ("spot", C3D, "data/spot.obj", "87ecce512bdd6f068d5c636268da700643e1761c", "valid", "yes",
     5856, "none", "Keenan Crane", NO_LICENCE_C3D),
    ("fandisk", C3D, "data/fandisk.obj", "787cd6c51a1166efad1f3e00510da71c163037ed", "valid", "yes",
     12946, "none", "CAD part, Pratt & Whitney / Hugues Hoppe", NO_LICENCE_C3D),
    ("rocker-arm", C3D, "data/rocker-arm.obj", "ca4cbc44856776d2beb89843ab403a3b79f21b96", "valid", "yes",
     20088, "none", "INRIA", NO_LICENCE_C3D),
    ("homer", C3D, "data/homer.obj", "d8f8b613fcf9a261cd146889a78523e5d67eafb0", "valid", "yes",
     12000, "none", "unclear (README)", NO_LICENCE_C3D),
    ("fertility", IGL, "fertility.off", "c942abf0895a8704c95302a3290b6b5ff67f360c", "valid", "yes",
     9000, "none (genus 4)", "AIM@SHAPE", NO_LICENCE_IGL),
    ("armadillo", IGL, "armadillo.obj", "b7df6d6c21f2d8002037f48d4156d57d1dcf0148", "valid", "yes",
     86482, "none", "Stanford 3D Scanning Repository", NO_LICENCE_IGL),
    # Not rebuilt (see the module docstring): the four "alpha wrap" closed versions that odtmesh's surface repair
    # made of broken models in the previous corpus.
]

COLUMNS = ["name", "file", "kind", "meshable", "triangles", "problems", "source", "origin", "licence"]


def git(gitdir, *args):
    return subprocess.run(["git", "--git-dir=" + gitdir] + list(args), capture_output=True, check=False)


def find_mirrors(gitdirs):
    """repo -> git dir holding its recorded commit."""
    found = {}
    for repo, commit in REPOS.items():
        for d in gitdirs:
            if git(d, "cat-file", "-e", commit + "^{commit}").returncode == 0:
                found[repo] = d
                break
    return found


# ----------------------------------------------------------------------------------------------------------------
# --check: the defects measured again (wild_corpus.surface_report, and self-intersections here)

def _segment_crosses_triangle(p0, p1, a, b, c):
    """Row by row: the open segment p0 p1 crosses the interior of triangle a b c (Moller-Trumbore)."""
    d, e1, e2 = p1 - p0, b - a, c - a
    h = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, h)
    scale = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1) * np.linalg.norm(d, axis=1)
    ok = np.abs(det) > 1e-12 * scale + 1e-300  # not parallel
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p0 - a
    u = inv * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = inv * np.einsum("ij,ij->i", d, q)
    t = inv * np.einsum("ij,ij->i", e2, q)
    tol = 1e-9  # strictly inside: touching at an edge or a vertex is not a crossing
    return ok & (u > tol) & (v > tol) & (u + v < 1 - tol) & (t > tol) & (t < 1 - tol)


def self_intersections(verts, tris, max_entries=4_000_000, chunk=500_000):
    """Pairs of triangles sharing no vertex where an edge of one crosses the other (candidates: a uniform grid)."""
    p = verts[tris]
    lo, hi = p.min(axis=1), p.max(axis=1)
    h = max(float(np.median((hi - lo).max(axis=1))) * 2.0, 1e-12)
    origin = lo.min(axis=0)
    while True:
        clo = np.floor((lo - origin) / h).astype(np.int64)
        chi = np.floor((hi - origin) / h).astype(np.int64)
        n = np.prod(chi - clo + 1, axis=1)
        if n.sum() <= max_entries:
            break
        h *= 1.5
    tri = np.repeat(np.arange(len(tris)), n)
    k = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
    span = (chi - clo + 1)[tri]
    ix = clo[tri, 0] + k % span[:, 0]
    iy = clo[tri, 1] + (k // span[:, 0]) % span[:, 1]
    iz = clo[tri, 2] + k // (span[:, 0] * span[:, 1])
    key = (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791)
    order = np.lexsort((tri, key))
    key, tri = key[order], tri[order]
    starts = np.concatenate([[0], np.flatnonzero(np.diff(key)) + 1])
    sizes = np.diff(np.concatenate([starts, [len(key)]]))
    pairs = []
    for s in np.unique(sizes[sizes > 1]):
        members = tri[starts[sizes == s][:, None] + np.arange(s)[None, :]]
        iu, ju = np.triu_indices(s, 1)
        pairs.append(np.stack([members[:, iu].ravel(), members[:, ju].ravel()], axis=1))
    if not pairs:
        return 0
    pr = np.unique(np.sort(np.concatenate(pairs), axis=1), axis=0)
    i, j = pr[:, 0], pr[:, 1]
    keep = np.all((lo[i] <= hi[j]) & (lo[j] <= hi[i]), axis=1)
    i, j = i[keep], j[keep]
    share = (tris[i][:, :, None] == tris[j][:, None, :]).any(axis=(1, 2))
    i, j = i[~share], j[~share]
    count = 0
    for s in range(0, len(i), chunk):
        a, b = tris[i[s:s + chunk]], tris[j[s:s + chunk]]
        pa = [verts[a[:, m]] for m in range(3)]
        pb = [verts[b[:, m]] for m in range(3)]
        hit = np.zeros(len(a), dtype=bool)
        for x, y in ((0, 1), (1, 2), (2, 0)):
            hit |= _segment_crosses_triangle(pa[x], pa[y], pb[0], pb[1], pb[2])
            hit |= _segment_crosses_triangle(pb[x], pb[y], pa[0], pa[1], pa[2])
        count += int(hit.sum())
    return count


def check(path):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from wild_corpus import read_surface, surface_report
    verts, tris = read_surface(path)
    r = surface_report(verts, tris)
    uniq, inverse = np.unique(verts, axis=0, return_inverse=True)
    t = inverse.reshape(-1)[tris]
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]
    r["self_intersections"] = self_intersections(uniq, t)
    return r


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("gitdirs", nargs="+", help="git directories of the three mirrors (any order)")
    p.add_argument("--out", required=True, help="the corpus folder (MANIFEST.tsv and the models go here)")
    p.add_argument("--check", action="store_true", help="measure each model's defects again and print them")
    args = p.parse_args()
    mirrors = find_mirrors(args.gitdirs)
    missing = [r for r in REPOS if r not in mirrors]
    if missing:
        for r in missing:
            print("make_corpus.py: no mirror holds %s@%s" % (r, REPOS[r]), file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for name, repo, path, blob, kind, meshable, triangles, problems, origin, licence in MODELS:
        commit, gitdir = REPOS[repo], mirrors[repo]
        got = git(gitdir, "rev-parse", "%s:%s" % (commit, path)).stdout.decode().strip()
        if got != blob:
            print("make_corpus.py: %s@%s:%s is blob %s, expected %s" % (repo, commit, path, got or "(none)", blob),
                  file=sys.stderr)
            return 3
        data = git(gitdir, "cat-file", "blob", blob)
        if data.returncode != 0 or not data.stdout:
            print("make_corpus.py: blob %s of %s is not in %s (a partial mirror?)" % (blob, path, gitdir),
                  file=sys.stderr)
            return 3
        fname = name + os.path.splitext(path)[1].lower()
        with open(os.path.join(args.out, fname), "wb") as f:
            f.write(data.stdout)
        rows.append({"name": name, "file": fname, "kind": kind, "meshable": meshable, "triangles": triangles,
                     "problems": problems, "source": "%s@%s:%s" % (repo, commit, path), "origin": origin,
                     "licence": licence})
        if args.check:
            r = check(os.path.join(args.out, fname))
            flag = "" if r["triangles"] == triangles else "  <-- triangles differ from %d" % triangles
            print("%-18s %s%s" % (name, " ".join("%s=%s" % (k, r[k]) for k in (
                "triangles", "boundary_edges", "nonmanifold_edges", "components", "degenerate", "zero_area",
                "duplicate", "misoriented_edges", "self_intersections")), flag))
    with open(os.path.join(args.out, "MANIFEST.tsv"), "w") as f:
        f.write("\t".join(COLUMNS) + "\n")
        for r in rows:
            f.write("\t".join(str(r[c]).replace("\t", " ") for c in COLUMNS) + "\n")
    print("%d models and MANIFEST.tsv written to %s" % (len(rows), args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
