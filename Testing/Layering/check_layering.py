#!/usr/bin/env python3
"""Layering check of Filters/ (Documentation/Architecture.md): every #include of a project header must follow an
arrow of the table below, the pure layers include no VTK, no source file is longer than MAX_FILE_LINES and no
function of the math core longer than MAX_FUNCTION_LINES. Prints the include graph between layers; exits 1 with
file:line for every violation.

Usage: check_layering.py SOURCE_DIR [--report]   (--report prints the graph and sizes, never fails)
"""
import os
import re
import sys

# Which layers each layer may include (besides itself). One line per layer; arrows point down only.
ALLOWED = {
    "Core": set(),
    "Volume": {"Core"},
    "Conformal": {"Core", "Common"},
    "Topology": {"Core", "Volume", "Conformal", "Common"},
    "Meshing": {"Core", "Volume", "Conformal", "Topology", "Common"},
}
# Layers whose every file is pure C++ (Eigen and the standard library; TetGen for Volume): no VTK at all.
PURE_LAYERS = {"Core", "Volume"}
# Folders outside Filters/ whose headers Filters/ may see (Common converts vtkPolyData <-> core types).
OTHER_FOLDERS = {"Common": "Common", "IO": "IO", "Sources": "Sources"}
MAX_FILE_LINES = 900
MAX_FUNCTION_LINES = 150

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_ENDINGS = (".h", ".cxx", ".txx")


def header_layers(source_dir):
    """Map of project header file name -> its layer (the folder it lives in)."""
    layers = {}
    filters = os.path.join(source_dir, "Filters")
    for layer in sorted(os.listdir(filters)):
        folder = os.path.join(filters, layer)
        if os.path.isdir(folder):
            for name in os.listdir(folder):
                if name.endswith(".h"):
                    layers[name] = layer
    for folder, layer in OTHER_FOLDERS.items():
        path = os.path.join(source_dir, folder)
        if os.path.isdir(path):
            for name in os.listdir(path):
                if name.endswith(".h"):
                    layers.setdefault(name, layer)
    return layers


def is_vtk_filter_file(name):
    """The thin VTK classes (vtkXxx.h/.cxx) over the math core."""
    return name.startswith("vtk")


def function_lengths(lines):
    """(first line, length, signature) of every function body that opens with '{' in column 0 and closes with
    '}' in column 0 (the project's style); namespaces, classes and initializer lists are not functions."""
    result = []
    i = 0
    while i < len(lines):
        if lines[i].rstrip() == "{" and i > 0:
            # The signature: the lines above back to a blank line, a comment, a preprocessor line or a closing brace.
            j = i - 1
            while j > 0 and lines[j - 1].strip() and not lines[j - 1].lstrip().startswith(("//", "#", "}")) \
                    and not lines[j - 1].rstrip().endswith((";", "{")):
                j -= 1
            signature = " ".join(l.strip() for l in lines[j:i])
            kind = signature.split("(")[0]
            if "(" not in signature or re.match(r"^(namespace|struct|class|enum|union)\b", kind.strip()) \
                    or signature.rstrip().endswith("="):
                i += 1  # a namespace, class or initializer: its contents may hold functions
                continue
            k = i + 1
            while k < len(lines) and not re.match(r"^\}", lines[k]):
                k += 1
            result.append((j + 1, k - i + 1, signature[:100]))
            i = k
        i += 1
    return result


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    source_dir = os.path.abspath(sys.argv[1])
    report_only = "--report" in sys.argv[2:]
    layers = header_layers(source_dir)
    filters = os.path.join(source_dir, "Filters")
    violations = []
    graph = {}
    sizes = []
    functions = []
    for layer in sorted(os.listdir(filters)):
        folder = os.path.join(filters, layer)
        if not os.path.isdir(folder):
            continue
        if layer not in ALLOWED:
            violations.append(f"Filters/{layer}/: a folder the layering table does not know; add a line to "
                              f"ALLOWED in {os.path.relpath(__file__, source_dir)}")
            continue
        for name in sorted(os.listdir(folder)):
            if not name.endswith(SOURCE_ENDINGS):
                continue
            relative = f"Filters/{layer}/{name}"
            with open(os.path.join(folder, name), encoding="utf-8") as f:
                lines = f.read().split("\n")
            sizes.append((len(lines), relative))
            pure = layer in PURE_LAYERS or not is_vtk_filter_file(name)
            for number, line in enumerate(lines, 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                header = os.path.basename(match.group(2))
                if header.startswith("vtk") and header not in layers and pure:
                    violations.append(f"{relative}:{number}: includes VTK header <{header}> in the pure C++ core"
                                      f" (VTK types belong in the vtk* filter classes)")
                    continue
                target = layers.get(header)
                if target is None or target == layer:
                    continue
                graph[(layer, target)] = graph.get((layer, target), 0) + 1
                if target not in ALLOWED[layer]:
                    violations.append(f"{relative}:{number}: {layer} includes \"{header}\" of {target}, "
                                      f"an arrow the layering table does not allow")
                elif target == "Common" and pure:
                    violations.append(f"{relative}:{number}: the math core includes \"{header}\" (VTK "
                                      f"conversions); only the vtk* filter classes may")
            if pure:
                for first, length, signature in function_lengths(lines):
                    functions.append((length, f"{relative}:{first}", signature))
    print("Include graph between layers (number of #include lines):")
    for (source, target), count in sorted(graph.items()):
        print(f"  {source:9s} -> {target:9s} {count:3d}")
    print(f"Largest source files (limit {MAX_FILE_LINES} lines):")
    for length, relative in sorted(sizes, reverse=True)[:8]:
        print(f"  {length:5d}  {relative}")
    print(f"Longest functions of the math core (limit {MAX_FUNCTION_LINES} lines):")
    for length, where, signature in sorted(functions, reverse=True)[:8]:
        print(f"  {length:5d}  {where}  {signature}")
    for length, relative in sizes:
        if length > MAX_FILE_LINES:
            violations.append(f"{relative}: {length} lines, over the limit of {MAX_FILE_LINES}: split it along "
                              f"its responsibilities")
    for length, where, signature in functions:
        if length > MAX_FUNCTION_LINES:
            violations.append(f"{where}: function of {length} lines, over the limit of {MAX_FUNCTION_LINES}: "
                              f"{signature}")
    if violations:
        print(f"{len(violations)} layering violation(s):")
        for v in violations:
            print("  " + v)
    else:
        print("no layering violations")
    return 0 if report_only or not violations else 1


if __name__ == "__main__":
    sys.exit(main())
