#!/usr/bin/env python3
"""Seed corpora for the libFuzzer targets (scripts/fuzz.sh): made at fuzz time from ../shared/data (not stored in
the repository: those meshes have their own licences), the repository's own small test files, and truncated and
mutated copies of them.

usage: fuzz_seeds.py SHARED_DATA_DIR REPO_DIR OUT_DIR
writes OUT_DIR/<format>/ for off m obj ply stl vtk vtp vtu, OUT_DIR/validate/ and OUT_DIR/arguments/.
"""
import os
import random
import struct
import sys

MAX_SEED = 64 * 1024  # larger files contribute their first bytes only (the fuzzers run with -max_len 65536)


def read_obj(path):
    points, faces = [], []
    with open(path, "r", errors="replace") as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v" and len(w) >= 4:
                points.append(tuple(float(x) for x in w[1:4]))
            elif w[0] == "f":
                faces.append([int(c.split("/")[0]) - 1 for c in w[1:]])
    return points, faces


def triangles(faces):
    for f in faces:
        for k in range(1, len(f) - 1):
            yield (f[0], f[k], f[k + 1])


def ply_ascii(points, faces):
    s = "ply\nformat ascii 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\n" \
        "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n" % (
            len(points), len(faces))
    s += "".join("%g %g %g\n" % p for p in points)
    s += "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    return s.encode()


def ply_binary(points, faces, big):
    e = ">" if big else "<"
    s = ("ply\nformat binary_%s_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nelement face %d\nproperty list uchar int vertex_indices\n"
         "end_header\n" % ("big" if big else "little", len(points), len(faces))).encode()
    s += b"".join(struct.pack(e + "fffB", p[0], p[1], p[2], 7) for p in points)
    s += b"".join(struct.pack(e + "B" + "i" * len(f), len(f), *f) for f in faces)
    return s


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def stl_ascii(points, faces):
    s = "solid seed\n"
    for t in triangles(faces):
        a, b, c = (points[i] for i in t)
        s += "facet normal %g %g %g\n outer loop\n" % normal(a, b, c)
        s += "".join("  vertex %g %g %g\n" % p for p in (a, b, c))
        s += " endloop\nendfacet\n"
    return (s + "endsolid seed\n").encode()


def stl_binary(points, faces):
    tris = list(triangles(faces))
    s = b"seed".ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        a, b, c = (points[i] for i in t)
        s += struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0)
    return s


def vtk_legacy(points, faces, binary):
    n = sum(len(f) + 1 for f in faces)
    head = "# vtk DataFile Version 3.0\nseed\n%s\nDATASET POLYDATA\nPOINTS %d float\n" % (
        "BINARY" if binary else "ASCII", len(points))
    if binary:
        s = head.encode() + b"".join(struct.pack(">fff", *p) for p in points)
        s += ("\nPOLYGONS %d %d\n" % (len(faces), n)).encode()
        s += b"".join(struct.pack(">" + "i" * (len(f) + 1), len(f), *f) for f in faces)
        return s + b"\n"
    s = head + "".join("%g %g %g\n" % p for p in points)
    s += "POLYGONS %d %d\n" % (len(faces), n) + "".join(
        "%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    return s.encode()


def vtk_unstructured(points, faces):
    n = sum(len(f) + 1 for f in faces)
    s = "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS %d double\n" % len(points)
    s += "".join("%r %r %r\n" % p for p in points)
    s += "CELLS %d %d\n" % (len(faces), n) + "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    s += "CELL_TYPES %d\n" % len(faces) + "".join("%d\n" % (5 if len(f) == 3 else 7) for f in faces)
    return s.encode()


def xml_data(points, faces, kind):
    conn = " ".join(str(i) for f in faces for i in f)
    offs, o = [], 0
    for f in faces:
        o += len(f)
        offs.append(str(o))
    pts = " ".join("%g %g %g" % p for p in points)
    if kind == "vtp":
        cells = ('<Polys><DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>'
                 '<DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray></Polys>' % (conn, " ".join(offs)))
        piece = '<Piece NumberOfPoints="%d" NumberOfPolys="%d">' % (len(points), len(faces))
        grid = "PolyData"
    else:
        types = " ".join("5" if len(f) == 3 else "7" for f in faces)
        cells = ('<Cells><DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>'
                 '<DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray>'
                 '<DataArray type="UInt8" Name="types" format="ascii">%s</DataArray></Cells>' % (
                     conn, " ".join(offs), types))
        piece = '<Piece NumberOfPoints="%d" NumberOfCells="%d">' % (len(points), len(faces))
        grid = "UnstructuredGrid"
    s = ('<?xml version="1.0"?>\n<VTKFile type="%s" version="1.0" byte_order="LittleEndian" header_type="UInt64">'
         '<%s>%s<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">%s</DataArray></Points>'
         '%s</Piece></%s></VTKFile>\n' % (grid, grid, piece, pts, cells, grid))
    return s.encode()


def off_text(points, faces):
    s = "OFF\n%d %d 0\n" % (len(points), len(faces)) + "".join("%r %r %r\n" % p for p in points)
    return (s + "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)).encode()


def gu_text(points, faces):
    s = "".join("Vertex %d %r %r %r\n" % (i + 1, *p) for i, p in enumerate(points))
    return (s + "".join("Face %d %s\n" % (i + 1, " ".join(str(v + 1) for v in f))
                        for i, f in enumerate(faces))).encode()


def obj_text(points, faces):
    s = "".join("v %r %r %r\n" % p for p in points)
    return (s + "".join("f %s\n" % " ".join(str(v + 1) for v in f) for f in faces)).encode()


MUTATIONS = [(b"0.", b"nan "), (b"1", b"inf"), (b"2", b"1e308"), (b"3", b"1e400"), (b" 1 ", b" 0 "),
             (b" 2 ", b" -1 "), (b" 3", b" 99999999999"), (b"\n", b"\r\n"), (b"f ", b"f -"), (b"4", b"4000000000")]


def variants(name, data, rng):
    """The seed itself (or its first MAX_SEED bytes), truncations and a few textual mutations."""
    out = {name: data[:MAX_SEED]}
    for frac in (0.1, 0.5, 0.9):
        out["%s.cut%d" % (name, int(frac * 100))] = data[:max(1, int(len(data[:MAX_SEED]) * frac))]
    out[name + ".cutrandom"] = data[:rng.randrange(1, min(len(data), MAX_SEED) + 1)]
    for k, (old, new) in enumerate(MUTATIONS):
        head = data[:MAX_SEED]
        pos = head.find(old, rng.randrange(0, max(1, len(head) // 2)))
        if pos >= 0:
            out["%s.mut%d" % (name, k)] = head[:pos] + new + head[pos + len(old):]
    return out


def main():
    shared, repo, out = sys.argv[1], sys.argv[2], sys.argv[3]
    rng = random.Random(17)  # deterministic corpora
    seeds = {fmt: {} for fmt in ("off", "m", "obj", "ply", "stl", "vtk", "vtp", "vtu")}

    # Native files of the formats that ../shared/data has, and the repository's own small test files.
    folders = [shared, os.path.join(repo, "Testing/CLI/Data"), os.path.join(repo, "Testing/Cxx/IO/Data"),
               os.path.join(repo, "Testing/Cxx/Topology/Data")]
    for folder in folders:
        if not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            ext = name.rsplit(".", 1)[-1].lower()
            if ext in seeds:
                with open(os.path.join(folder, name), "rb") as f:
                    seeds[ext].update(variants(name, f.read(), rng))

    # Small shared meshes converted to every format (the converters write what the formats allow).
    for name in ("b_loop_annulus.obj", "g1_bob_small.obj", "bad_moebius_nonorientable.obj"):
        path = os.path.join(shared, name)
        if not os.path.exists(path):
            continue
        points, faces = read_obj(path)
        stem = name[:-4]
        converted = {
            "off": {stem + ".off": off_text(points, faces)},
            "m": {stem + ".m": gu_text(points, faces)},
            "obj": {stem + ".rel.obj": obj_text(points, faces)},
            "ply": {stem + ".ascii.ply": ply_ascii(points, faces), stem + ".le.ply": ply_binary(points, faces, False),
                    stem + ".be.ply": ply_binary(points, faces, True)},
            "stl": {stem + ".ascii.stl": stl_ascii(points, faces), stem + ".binary.stl": stl_binary(points, faces)},
            "vtk": {stem + ".ascii.vtk": vtk_legacy(points, faces, False),
                    stem + ".binary.vtk": vtk_legacy(points, faces, True),
                    stem + ".ug.vtk": vtk_unstructured(points, faces)},
            "vtp": {stem + ".vtp": xml_data(points, faces, "vtp")},
            "vtu": {stem + ".vtu": xml_data(points, faces, "vtu")},
        }
        for fmt, files in converted.items():
            for seed_name, data in files.items():
                seeds[fmt].update(variants(seed_name, data, rng))

    for fmt, files in seeds.items():
        folder = os.path.join(out, fmt)
        os.makedirs(folder, exist_ok=True)
        for name, data in files.items():
            with open(os.path.join(folder, name), "wb") as f:
                f.write(data)

    # cm::ValidateSurface decodes bytes; a few random and patterned inputs start it off.
    folder = os.path.join(out, "validate")
    os.makedirs(folder, exist_ok=True)
    for k in range(8):
        with open(os.path.join(folder, "random%d" % k), "wb") as f:
            f.write(bytes(rng.randrange(256) for _ in range(64 << k % 4)))
    # Argument lists: NUL-separated words as the fuzz target splits them.
    folder = os.path.join(out, "arguments")
    os.makedirs(folder, exist_ok=True)
    for k, words in enumerate([["in.obj", "--json", "-o", "out.vtp"], ["--target-quads", "3000", "x.obj"],
                               ["--size=0.5", "--png", "a.png", "--png-size", "640x480"],
                               ["--genus", "nan", "--resolution", "1e99"], ["-o"], ["--area-balance", "-0.5"]]):
        with open(os.path.join(folder, "args%d" % k), "wb") as f:
            f.write(b"\0".join(w.encode() for w in words))
    print("fuzz_seeds: " + ", ".join("%s %d" % (fmt, len(files)) for fmt, files in seeds.items()))


if __name__ == "__main__":
    main()
