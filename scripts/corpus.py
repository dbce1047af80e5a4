#!/usr/bin/python3
"""The quad-meshing corpus (issue 12, requirement 6).

Runs `cmesh quad --target-quads N --json` on every closed surface of genus >= 1 in the shared data folder and on
generated surfaces (vtkGenusSurfaceSource through `cmesh generate`, clean and with four kinds of damage), checks
each result and prints one line per run with its time; optionally writes the Markdown table of every run.

A run passes when cmesh exits 0 (its validation gate passed), the JSON says closed_manifold, a zero Gauss-Bonnet
residual and no folded quads (checked again here, so a gate regression cannot pass unnoticed), and the quad
count is within 10% of the target. Exit status: 0 when every run passes, 1 otherwise, 77 when only the shared
part was asked for and the shared folder is absent (ctest SKIP_RETURN_CODE), 2 on bad arguments.

Needs Debian's /usr/bin/python3 (VTK's Python module and numpy) for the damaged surfaces.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

TARGETS = (1000, 4000, 16000)
# Generated genera and the `cmesh generate` resolution of each. vtkGenusSurfaceSource accepts genus 1..8, but its
# loops grow with the product in its polynomial (genus 5: 161k vertices at resolution 30, genus 8: 36M vertices and
# 13.5 GB), so genus >= 5 is left out of the default corpus; --genera adds them at resolution 30.
RESOLUTION = {1: 40, 2: 30, 3: 30, 4: 20}
DAMAGES = ("clean", "aniso", "sliver", "jitter", "density")
SEED = 20240612
RUN_TIMEOUT_S = 90
GENERATED = set()


# ---------------------------------------------------------------------------------------------------------------
# Surfaces as numpy arrays

def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    points = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    cells = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return points, cells.astype(np.int64)


def write_vtp(path, points, triangles):
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    polys = vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    polys.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(triangles.ravel(), dtype=np.int64), deep=True))
    poly = vtkPolyData()
    poly.SetPoints(vtk_points)
    poly.SetPolys(polys)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(poly)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise RuntimeError(f"cannot write {path}")


def mean_edge_length(points, triangles):
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    return float(np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean())


def vertex_normals(points, triangles):
    # Area-weighted face normals summed at the vertices: the surface is outward oriented, so these point out.
    a, b, c = (points[triangles[:, k]] for k in range(3))
    face = np.cross(b - a, c - a)
    normals = np.zeros_like(points)
    for k in range(3):
        np.add.at(normals, triangles[:, k], face)
    return normals / np.linalg.norm(normals, axis=1, keepdims=True)


# ---------------------------------------------------------------------------------------------------------------
# Damage. Every kind keeps the surface closed, manifold and oriented, with the same genus (checked by cmesh info).

def damage_aniso(points, triangles, rng):
    """Stretch 3x along x: the conformal structure changes and the triangles become elongated."""
    return points * np.array([3.0, 1.0, 1.0]), triangles


def damage_sliver(points, triangles, rng, fraction=0.05, at=0.01):
    """Split `fraction` of the edges at 1% of their length from one end.

    Both triangles at a split edge (u, v) become two, one of them with an angle of about 0.5 degree; the split
    edges share no triangle, so each triangle is split at most once and the surface stays conforming."""
    faces = [list(t) for t in triangles]
    by_edge = {}
    for f, (a, b, c) in enumerate(faces):
        for u, v in ((a, b), (b, c), (c, a)):
            by_edge[(u, v)] = f  # oriented: the face that runs u -> v
    candidates = [e for e in by_edge if e[0] < e[1]]
    order = rng.permutation(len(candidates))
    used, new_points, split = set(), [], 0
    wanted = int(fraction * len(candidates))
    for i in order:
        if split == wanted:
            break
        u, v = candidates[i]
        f1, f2 = by_edge[(u, v)], by_edge[(v, u)]
        if f1 in used or f2 in used:
            continue
        used.update((f1, f2))
        w = len(points) + len(new_points)
        new_points.append(points[u] + at * (points[v] - points[u]))
        for f, (p, q) in ((f1, (u, v)), (f2, (v, u))):
            a, b, c = faces[f]
            r = ({a, b, c} - {p, q}).pop()  # the corner opposite the edge; p -> q -> r is the face's order
            faces[f] = [p, w, r]
            faces.append([w, q, r])
        split += 1
    return np.vstack([points, np.array(new_points)]), np.array(faces, dtype=np.int64)


def damage_jitter(points, triangles, rng, amplitude=0.01):
    """Move every vertex along its normal by a uniform random amount in [-1%, +1%] of the bounding-box diagonal.

    Along the normal, not in a random direction: a tangential move of that size (larger than an edge on these
    meshes) would turn triangles over, i.e. make the surface self-intersect, which is bad input, not damage.
    1% of the diagonal stays below the tube radius of every generated surface, so opposite sides cannot meet."""
    diagonal = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    offsets = rng.uniform(-1.0, 1.0, size=len(points)) * amplitude * diagonal
    return points + vertex_normals(points, triangles) * offsets[:, None], triangles


def damage_density(points, triangles, rng, ratio=10.0):
    """Make the vertex density `ratio` times higher on the half x < centre than on the other half.

    Edges there longer than mean / sqrt(ratio) are split at their midpoints, round after round; a triangle with
    one, two or three split edges is cut into two, three or four (the red-green pattern), so the mesh stays
    conforming and the surface keeps its shape (the new points lie on the old triangles)."""
    centre = 0.5 * (points[:, 0].min() + points[:, 0].max())
    limit = mean_edge_length(points, triangles) / np.sqrt(ratio)
    points = [p for p in points]
    faces = [tuple(t) for t in triangles]
    for _ in range(8):
        midpoint = {}
        for a, b, c in faces:
            for u, v in ((a, b), (b, c), (c, a)):
                key = (min(u, v), max(u, v))
                if key in midpoint:
                    continue
                m = 0.5 * (points[u] + points[v])
                if m[0] < centre and np.linalg.norm(points[u] - points[v]) > limit:
                    midpoint[key] = len(points)
                    points.append(m)
        if not midpoint:
            break
        faces = [t for face in faces for t in split_face(face, midpoint, points)]
    return np.array(points), np.array(faces, dtype=np.int64)


def split_face(face, midpoint, points):
    """The red-green triangulation of `face` given the midpoints of its split edges (orientation kept)."""
    a, b, c = face
    mids = [midpoint.get((min(u, v), max(u, v))) for u, v in ((a, b), (b, c), (c, a))]
    count = sum(m is not None for m in mids)
    if count == 0:
        return [face]
    if count == 3:
        mab, mbc, mca = mids
        return [(a, mab, mca), (mab, b, mbc), (mca, mbc, c), (mab, mbc, mca)]
    # Rotate so that the pattern starts at edge (a, b): split for one, (a, b) and (b, c) split for two.
    for _ in range(3):
        if (count == 1 and mids[0] is not None) or (count == 2 and mids[2] is None):
            break
        a, b, c = b, c, a
        mids = mids[1:] + mids[:1]
    mab, mbc = mids[0], mids[1]
    if count == 1:
        return [(a, mab, c), (mab, b, c)]
    # The quadrilateral a, mab, mbc, c is cut along its shorter diagonal.
    if np.linalg.norm(points[a] - points[mbc]) <= np.linalg.norm(points[mab] - points[c]):
        return [(mab, b, mbc), (a, mab, mbc), (a, mbc, c)]
    return [(mab, b, mbc), (a, mab, c), (mab, mbc, c)]


DAMAGE_FUNCTIONS = {"aniso": damage_aniso, "sliver": damage_sliver, "jitter": damage_jitter,
                    "density": damage_density}


# ---------------------------------------------------------------------------------------------------------------
# The corpus

class Mesh:
    def __init__(self, name, path, make=None):
        self.name, self.path, self.make = name, path, make  # make(): writes `path` (generated meshes)
        self.genus = self.vertices = None
        self.problem = None  # why the input is not a valid closed surface of genus >= 1, if it is not


def generated_meshes(cmesh, work, genera):
    meshes = []
    for g in genera:
        clean = os.path.join(work, f"gen_g{g}.vtp")
        for k, damage in enumerate(DAMAGES):
            name = f"gen_g{g}" if damage == "clean" else f"gen_g{g}_{damage}"
            path = os.path.join(work, name + ".vtp")
            seed = SEED + 100 * g + k  # deterministic, different for each surface and damage

            def make(g=g, damage=damage, path=path, clean=clean, seed=seed):
                if clean not in GENERATED:  # once per process, so a stale file is never used
                    GENERATED.add(clean)
                    result = run_cmesh([cmesh, "generate", "--genus", str(g), "--resolution",
                                        str(RESOLUTION.get(g, 30)), "-o", clean])
                    if result.returncode != 0:
                        raise RuntimeError(f"cmesh generate failed: {result.stderr.strip()}")
                if damage != "clean":
                    points, triangles = read_vtp(clean)
                    points, triangles = DAMAGE_FUNCTIONS[damage](points, triangles, np.random.default_rng(seed))
                    write_vtp(path, points, triangles)
            meshes.append(Mesh(name, path, make))
    return meshes


def shared_meshes(folder):
    """The closed genus >= 1 files of the shared data: g<genus>_* with genus >= 1 (g0_*, b_*, bad_* are not)."""
    names = sorted(f for f in os.listdir(folder) if re.match(r"g([1-9]\d*)_", f) and not f.endswith(".md"))
    return [Mesh(f, os.path.join(folder, f)) for f in names]


def run_cmesh(arguments, timeout=None):
    """subprocess.run of cmesh, retried while its libraries are being rebuilt under it (a loader error, not a
    result: another build may be writing build/lib while the corpus runs)."""
    for _ in range(20):
        start = time.monotonic()
        result = subprocess.run(arguments, capture_output=True, text=True, timeout=timeout)
        result.seconds = time.monotonic() - start  # of the attempt that counts
        if "error while loading shared libraries" not in result.stderr:
            return result
        time.sleep(30)
    return result


def inspect(cmesh, mesh):
    """Genus and vertex count from `cmesh info`; records why the input is not a valid corpus surface."""
    result = run_cmesh([cmesh, "info", mesh.path, "--json"])
    try:
        info = json.loads(result.stdout)
    except json.JSONDecodeError:
        mesh.problem = "cmesh info failed: " + result.stderr.strip()[:200]
        return
    mesh.genus, mesh.vertices = info.get("genus"), info.get("vertices")
    if info.get("errors") or not info.get("closed") or not info.get("manifold") or (mesh.genus or 0) < 1:
        mesh.problem = "invalid input: " + "; ".join(p.get("message", p.get("kind", "?"))
                                                    for p in info.get("problems", []))[:200]


def run_quad(cmesh, mesh, target, timeout):
    """One run: a dict with ok, reason, quads, singular, seconds."""
    run = {"ok": False, "reason": "", "quads": None, "singular": None, "seconds": 0.0}
    if mesh.problem:
        run["reason"] = mesh.problem
        return run
    start = time.monotonic()
    try:
        result = run_cmesh([cmesh, "quad", mesh.path, "--target-quads", str(target), "--json"], timeout)
    except subprocess.TimeoutExpired:
        run["seconds"] = time.monotonic() - start
        run["reason"] = f"timeout: no result within {timeout} s"
        return run
    run["seconds"] = result.seconds
    if result.returncode != 0:
        run["reason"] = f"exit {result.returncode}: " + short_reason(result.stderr)
        return run
    report = json.loads(result.stdout)
    run["quads"] = report.get("quads")
    run["singular"] = len(report.get("singular_vertices", []))
    run["reason"] = check_report(report, target)
    run["ok"] = not run["reason"]
    return run


def check_report(report, target):
    """The reasons a passed-gate report still fails the corpus ('' when it does not)."""
    reasons = []
    if report.get("closed_manifold") is not True:
        reasons.append("not a closed manifold")
    if report.get("gauss_bonnet_residual") != 0:
        reasons.append(f"Gauss-Bonnet residual {report.get('gauss_bonnet_residual')}")
    if report.get("folded_quads") != 0:
        reasons.append(f"{report.get('folded_quads')} folded quads")
    quads = report.get("quads") or 0
    if abs(quads - target) > 0.1 * target:
        reasons.append(f"{quads} quads, {100.0 * (quads - target) / target:+.0f}% off the target")
    return "; ".join(reasons)


def short_reason(stderr):
    """cmesh's last error line without the command and file prefix."""
    lines = [line for line in stderr.strip().splitlines() if line.strip()]
    text = lines[-1] if lines else "no message"
    text = re.sub(r"^cmesh quad: '[^']*': ", "", text)
    return text.replace("|", "/")


def reason_group(reason):
    """A short class of a failure reason, for the summary."""
    if reason.startswith("timeout"):
        return "timeout"
    match = re.search(r"the first: (.*?)(?: \(|:|$)", reason)
    if match:
        return "gate: " + re.sub(r"\d+(\.\d+)?", "N", match.group(1))
    return re.sub(r"\d+(\.\d+)?", "N", reason.split(":")[0] if "exit" not in reason else reason)[:100]


# ---------------------------------------------------------------------------------------------------------------
# Output

def print_run(mesh, target, run):
    status = "ok  " if run["ok"] else "FAIL"
    print(f"{status} {mesh.name:28s} {target:6d} quads={run['quads'] if run['quads'] is not None else '-':>6} "
          f"singular={run['singular'] if run['singular'] is not None else '-':>3} time={run['seconds']:7.2f} s"
          + ("" if run["ok"] else f"  {run['reason']}"), flush=True)


def markdown_table(meshes, targets, runs):
    header = ["mesh", "genus", "vertices"]
    for t in targets:
        header += [f"{t}: result", "quads", "singular", "time (s)"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for mesh in meshes:
        row = [f"`{mesh.name}`", str(mesh.genus if mesh.genus is not None else "?"),
               str(mesh.vertices if mesh.vertices is not None else "?")]
        for t in targets:
            run = runs.get((mesh.name, t))
            if run is None:
                row += ["not run", "", "", ""]
                continue
            row += ["ok" if run["ok"] else f"fail ({run['reason']})",
                    "" if run["quads"] is None else str(run["quads"]),
                    "" if run["singular"] is None else str(run["singular"]), f"{run['seconds']:.1f}"]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def summary(runs):
    passed = sum(r["ok"] for r in runs.values())
    groups = {}
    for (name, target), run in runs.items():
        if not run["ok"]:
            groups.setdefault(reason_group(run["reason"]), []).append(f"{name}@{target}")
    lines = [f"{passed} of {len(runs)} runs pass."]
    for group, which in sorted(groups.items(), key=lambda item: -len(item[1])):
        lines.append(f"- {len(which)} × {group}: {', '.join(which)}")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------------------------

def read_subset(path):
    """(mesh, target) pairs from a subset file: `mesh target` per line, '#' starts a comment."""
    pairs = []
    with open(path) as stream:
        for line in stream:
            words = line.split("#", 1)[0].split()
            if words:
                pairs.append((words[0], int(words[1])))
    return pairs


def is_other_part(name, only):
    return name.startswith("gen_") != (only == "generated")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cmesh", required=True, help="the cmesh executable")
    parser.add_argument("--shared", help="the shared data folder (its g<genus>_* files, genus >= 1)")
    parser.add_argument("--only", choices=("generated", "shared"), help="run one part of the corpus")
    parser.add_argument("--subset", help="file of `mesh target` lines: run only these (the CI subset)")
    parser.add_argument("--genera", default="1,2,3,4", help="generated genera (default 1,2,3,4)")
    parser.add_argument("--targets", default=",".join(map(str, TARGETS)), help="target quad counts")
    parser.add_argument("--work", default="corpus-work", help="folder for the generated surfaces")
    parser.add_argument("--table", help="write the Markdown table (and a summary) to this file")
    parser.add_argument("--timeout", type=float, default=RUN_TIMEOUT_S, help="seconds per cmesh quad run")
    args = parser.parse_args()

    shared_ok = bool(args.shared) and os.path.isdir(args.shared)
    if args.only == "shared" and not shared_ok:
        print(f"corpus: shared data folder {args.shared!r} absent: skipped")
        return 77
    os.makedirs(args.work, exist_ok=True)
    meshes = []
    if args.only != "shared":
        meshes += generated_meshes(args.cmesh, args.work, [int(g) for g in args.genera.split(",")])
    if args.only != "generated" and shared_ok:
        meshes += shared_meshes(args.shared)
    targets = [int(t) for t in args.targets.split(",")]
    pairs = [(m.name, t) for m in meshes for t in targets]
    if args.subset:
        # Lines of the part not asked for (--only) are skipped; a name of neither part is a typo.
        known = {m.name for m in meshes}
        subset = read_subset(args.subset)
        for name, _ in subset:
            if name not in known and not (args.only and is_other_part(name, args.only)):
                sys.exit(f"corpus: unknown mesh {name} in {args.subset}")
        pairs = [p for p in subset if p[0] in known]
        targets = sorted({t for _, t in pairs})
        meshes = [m for m in meshes if any(p[0] == m.name for p in pairs)]

    runs = {}
    for mesh in meshes:
        if mesh.make:
            mesh.make()
        inspect(args.cmesh, mesh)
        for target in targets:
            if (mesh.name, target) in pairs:
                runs[(mesh.name, target)] = run_quad(args.cmesh, mesh, target, args.timeout)
                print_run(mesh, target, runs[(mesh.name, target)])
    text = summary(runs)
    print(text, end="")
    if args.table:
        with open(args.table, "w") as stream:
            stream.write(markdown_table(meshes, targets, runs) + "\n" + text)
    return 0 if all(r["ok"] for r in runs.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
