#!/usr/bin/python3
"""Writes the gmsh and VTU test files of data/gmsh/ (run with Debian's /usr/bin/python3: needs
python3-gmsh 4.8.4 and python3-meshio; box_field.vtu also needs build/hexable).

gmsh 4.8.4 meshes the unit box (OpenCASCADE) with mesh size 0.7 at its corners, every point,
curve and surface in its own physical group of tag 100 * dim + entity tag, the volume in group 1,
and writes box41.msh (-format msh41), box22.msh (msh22) and box.vtk (its legacy VTK, whose
CellEntityIds gmsh writes as the physical tags). meshio writes box.vtk as box_ascii.vtu and box_base64.vtu
(inline base64, uncompressed), and `hexable smooth box.vtk -o box_field.vtk`'s field as
box_field.vtu (base64)."""
import subprocess

import gmsh
import meshio

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("box")
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
for dim in (0, 1, 2):
    for _, tag in gmsh.model.getEntities(dim):
        gmsh.model.addPhysicalGroup(dim, [tag], 100 * dim + tag)
gmsh.model.addPhysicalGroup(3, [1], 1)
gmsh.model.mesh.setSize(gmsh.model.getEntities(0), 0.7)
gmsh.model.mesh.generate(3)
gmsh.option.setNumber("Mesh.Binary", 0)
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
gmsh.write("box41.msh")
gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
gmsh.write("box22.msh")
gmsh.write("box.vtk")
gmsh.finalize()

m = meshio.read("box.vtk")
meshio.write("box_ascii.vtu", m, binary=False)
meshio.write("box_base64.vtu", m, binary=True, compression=None)
subprocess.run(["../../build/hexable", "smooth", "box.vtk", "-o", "/tmp/box_field.vtk", "--quiet"], check=True)
meshio.write("box_field.vtu", meshio.read("/tmp/box_field.vtk"), binary=True, compression=None)
