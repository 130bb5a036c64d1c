"""Meshes one model of a HexMe checkout with gmsh, following the model's own recipe.

A HexMe checkout (github.com/cgg-bern/hex-me-if-you-can) has `meta/NAME.yaml` per mesh: the gmsh
options (`gmsh.option.setNumber`), for box-embedded variants the size at the model's points
(`gmsh.model.mesh.setSize: [{ipts: H}]`), and `info: meta/MODELo_NAME.yaml`, whose `original`
names the CAD file (`.geo`, `.step`) under `original/`, relative to the checkout. Variant `b`
(name `sNNb_...`) embeds the model in a box twice its bounding box. Every CAD entity gets a
physical group with its own tag, so that the VTK file carries the feature points, curves and
surfaces as cells 1/3/5 beside the tetrahedra, with `CellEntityIds` the CAD tag
(data/hexme/README.md, docs/formats.md). Prints one JSON report: gmsh's version, the element
counts, the options applied.

Usage: hexme_mesh.py --checkout DIR --name NAME -o OUT.vtk [--threads N]
Needs Debian's python3-gmsh (`scripts/install-deps.sh --hexme`).
"""
import argparse
import json
import os
import sys
import time


def load_yaml(path):
    import yaml
    with open(path) as f:
        return yaml.safe_load(f)


def load_cad(gmsh, cad):
    if cad.endswith(".geo"):
        gmsh.merge(cad)
    else:
        gmsh.model.occ.importShapes(cad)
    gmsh.model.occ.synchronize()


def embed_in_box(gmsh, meta):
    """Variant b (HexMe's recipe): a box of twice the model's bounding box minus the model, the
    box's corners sized by half the model's shortest side, the model's own points by `ipts`."""
    volumes = gmsh.model.getEntities(3)
    inner = gmsh.model.getEntities(0)
    x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
    d = (x1 - x0, y1 - y0, z1 - z0)
    box = gmsh.model.occ.addBox(x0 - d[0] / 2, y0 - d[1] / 2, z0 - d[2] / 2, 2 * d[0], 2 * d[1], 2 * d[2])
    gmsh.model.occ.cut([(3, box)], volumes, removeTool=False)
    gmsh.model.occ.synchronize()
    outer = [p for p in gmsh.model.getEntities(0) if p not in inner]
    gmsh.model.mesh.setSize(outer, min(d) / 2)
    for entry in meta.get("gmsh.model.mesh.setSize") or []:
        if "ipts" in entry:
            gmsh.model.mesh.setSize(inner, float(entry["ipts"]))


def apply_options(gmsh, meta, threads):
    applied = {}
    for entry in meta.get("gmsh.option.setNumber") or []:
        for key, value in entry.items():
            if key == "General.NumThreads" and threads is not None:
                value = threads
            gmsh.option.setNumber(key, value)
            applied[key] = value
    return applied


def mesh(checkout, name, out, threads):
    import gmsh
    meta = load_yaml(os.path.join(checkout, "meta", name + ".yaml"))
    info = load_yaml(os.path.join(checkout, meta["info"]))
    cad = os.path.join(checkout, info["original"])
    t0 = time.monotonic()
    gmsh.initialize([], False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        version = gmsh.option.getString("General.Version")
        load_cad(gmsh, cad)
        if name[3] == "b":
            embed_in_box(gmsh, meta)
        for dim in (0, 1, 2, 3):
            for _, tag in gmsh.model.getEntities(dim):
                gmsh.model.addPhysicalGroup(dim, [tag], tag)
        options = apply_options(gmsh, meta, threads)
        gmsh.model.mesh.generate(3)
        counts = {}
        for dim, key in ((0, "points"), (1, "curve_segments"), (2, "triangles"), (3, "tetrahedra")):
            _, tags, _ = gmsh.model.mesh.getElements(dim, -1)
            counts[key] = int(sum(len(t) for t in tags))
        if counts["tetrahedra"] == 0:
            raise RuntimeError("gmsh made no tetrahedra")
        gmsh.option.setNumber("Mesh.Binary", 0)
        gmsh.write(out)
    finally:
        gmsh.finalize()
    return {"name": name, "cad": info["original"], "license": info.get("license"), "gmsh": version,
            "options": options, **counts, "seconds": round(time.monotonic() - t0, 2)}


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--checkout", required=True)
    ap.add_argument("--name", required=True)
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args(argv)
    out = os.path.abspath(a.out)
    os.chdir(a.checkout)  # the yaml's paths, and those inside .geo files, are relative to it
    try:
        report = mesh(".", a.name, out, a.threads)
    except Exception as e:  # gmsh raises plain Exceptions; the job's record keeps the message
        sys.exit("hexme_mesh: %s: %s" % (a.name, e))
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
