#include "core/mesh/hex_mesh_io.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "core/io/file_extension.h"
#include "core/io/vtk_xml.h"
#include "core/util/error.h"

namespace hexable {

namespace {

constexpr int kVtkTetra = 10, kVtkVoxel = 11, kVtkHexahedron = 12;

std::string at(const std::string& file, int line) { return file + ":" + std::to_string(line); }

}  // namespace

HexMeshInput read_hex_mesh(const std::string& path) {
  const std::string ext = io::file_extension(path);
  if (ext == ".mesh") return hex_mesh_from_medit(io::read_medit(path), path);
  if (ext == ".vtk") return hex_mesh_from_vtk(io::read_vtk_legacy(path), path);
  if (ext == ".ovm") return hex_mesh_from_ovm(io::read_ovm(path), path);
  if (ext == ".vtu") return hex_mesh_from_vtk(io::read_vtu(path), path);
  throw Error(path + ": unknown hex mesh format (expected .mesh, .vtk, .vtu or .ovm)");
}

std::string hex_mesh_file_text(const HexMesh& mesh, const std::string& path) {
  const std::string ext = io::file_extension(path);
  if (ext == ".mesh") return io::write_medit(hex_mesh_to_medit(mesh));
  if (ext == ".vtk") return io::write_vtk_legacy(hex_mesh_to_vtk(mesh));
  if (ext == ".ovm") return io::write_ovm(hex_mesh_to_ovm(mesh));
  throw Error(path + ": unknown hex mesh format (expected .mesh, .vtk or .ovm)");
}

HexMeshInput hex_mesh_from_vtk(const io::VtkLegacy& vtk, const std::string& file_name) {
  HexMeshInput in;
  in.mesh.points = vtk.points;
  int mislabelled = 0, first_mislabelled = -1, skipped = 0, first_skipped = -1;
  std::map<int, int> skipped_types;
  for (int c = 0; c < vtk.num_cells(); ++c) {
    const auto ids = vtk.cell(c);
    const int type = vtk.cell_types[c];
    const bool eight = ids.size() == 8;
    if ((type == kVtkHexahedron || type == kVtkVoxel) && !eight)
      throw Error(at(file_name, vtk.cell_lines[c]) + ": cell " + std::to_string(c) + " of VTK type " +
                  std::to_string(type) + " has " + std::to_string(ids.size()) + " vertices, not 8");
    if (type == kVtkTetra && eight) {
      if (mislabelled++ == 0) first_mislabelled = c;
    } else if (type != kVtkHexahedron && type != kVtkVoxel) {
      if (skipped++ == 0) first_skipped = c;
      ++skipped_types[type];
      continue;
    }
    std::array<int, 8> h{};
    std::copy(ids.begin(), ids.end(), h.begin());
    // A voxel lists its corners in x-fastest lexicographic order: swap 2<->3 and 6<->7.
    if (type == kVtkVoxel) std::swap(h[2], h[3]), std::swap(h[6], h[7]);
    in.mesh.hexes.push_back(h);
  }
  if (mislabelled > 0)
    in.warnings.push_back(at(file_name, vtk.cell_lines[first_mislabelled]) + ": cell " +
                          std::to_string(first_mislabelled) +
                          " has 8 vertices but VTK type 10 (tetrahedron); read as a hexahedron, as are all " +
                          std::to_string(mislabelled) + " such cells");
  if (skipped > 0) {
    std::string types;
    for (const auto& [t, n] : skipped_types) types += (types.empty() ? "" : ", ") + std::to_string(n) + " of type " + std::to_string(t);
    in.warnings.push_back(at(file_name, vtk.cell_lines[first_skipped]) + ": skipped " + std::to_string(skipped) +
                          " cells that are not hexahedra (" + types + "), the first is cell " +
                          std::to_string(first_skipped));
  }
  return in;
}

HexMeshInput hex_mesh_from_medit(const io::Medit& medit, const std::string& file_name) {
  HexMeshInput in;
  in.mesh.points = medit.vertices;
  const io::MeditElements* hexes = medit.find("Hexahedra");
  if (!hexes) throw Error(file_name + ": no Hexahedra section");
  for (int i = 0; i < hexes->size(); ++i) {
    std::array<int, 8> h{};
    const auto e = hexes->element(i);
    std::copy(e.begin(), e.end(), h.begin());
    in.mesh.hexes.push_back(h);
  }
  for (const auto& s : medit.sections)
    if (s.keyword != "Hexahedra" && s.keyword != "Quadrilaterals" && s.keyword != "Edges")
      in.warnings.push_back(file_name + ": skipped " + std::to_string(s.size()) + " " + s.keyword);
  return in;
}

HexMeshInput hex_mesh_from_ovm(const io::Ovm& ovm, const std::string& file_name) {
  HexMeshInput in;
  in.mesh.points = ovm.vertices;
  for (int c = 0; c < ovm.polyhedra.size(); ++c) {
    const auto hfs = ovm.polyhedra[c];
    const auto fail = [&](const std::string& why) {
      throw Error(at(file_name, ovm.polyhedra.lines[c]) + ": polyhedron " + std::to_string(c) + " " + why);
    };
    if (hfs.size() != 6) fail("has " + std::to_string(hfs.size()) + " faces, not the 6 of a hexahedron");
    std::vector<std::vector<int>> faces;
    for (const int hf : hfs) {
      faces.push_back(ovm.halfface_vertices(hf));
      if (faces.back().size() != 4) fail("has a face that is not a quad");
    }
    // The first face, pointing out, is the bottom 0-3-2-1; each bottom corner's fourth
    // neighbour (found in a side face) is the corner above it.
    std::array<int, 8> h{};
    const auto& bottom = faces[0];
    h[0] = bottom[0], h[3] = bottom[1], h[2] = bottom[2], h[1] = bottom[3];
    for (int i = 0; i < 4; ++i) {
      int above = -1;
      for (std::size_t f = 1; f < faces.size() && above < 0; ++f)
        for (int k = 0; k < 4; ++k)
          if (faces[f][k] == h[i]) {
            for (const int n : {faces[f][(k + 1) % 4], faces[f][(k + 3) % 4]})
              if (std::find(bottom.begin(), bottom.end(), n) == bottom.end()) above = n;
          }
      if (above < 0) fail("is not a hexahedron (a bottom corner has no edge upwards)");
      h[i + 4] = above;
    }
    // Every face of the reconstructed hexahedron must be one of the listed half-faces.
    for (const auto& lf : hex_local::kFaces) {
      bool found = false;
      for (const auto& f : faces)
        for (int s = 0; s < 4 && !found; ++s)
          found = f[s] == h[lf[0]] && f[(s + 1) % 4] == h[lf[1]] && f[(s + 2) % 4] == h[lf[2]] && f[(s + 3) % 4] == h[lf[3]];
      if (!found) fail("is not a hexahedron with outward half-faces");
    }
    in.mesh.hexes.push_back(h);
  }
  // Whether cells' half-faces point out or in is not stated by the format; read as pointing out,
  // a mesh with negative total corner volume was written the other way and is relabelled.
  double volume = 0;
  for (int h = 0; h < static_cast<int>(in.mesh.hexes.size()); ++h) volume += corner_volume(in.mesh, h);
  if (volume < 0)
    for (auto& h : in.mesh.hexes) h = {h[1], h[0], h[3], h[2], h[5], h[4], h[7], h[6]};
  return in;
}

io::VtkLegacy hex_mesh_to_vtk(const HexMesh& mesh) {
  io::VtkLegacy vtk;
  vtk.title = "hexable hex mesh";
  vtk.points = mesh.points;
  for (const auto& h : mesh.hexes) vtk.add_cell(kVtkHexahedron, h);
  return vtk;
}

io::Medit hex_mesh_to_medit(const HexMesh& mesh) {
  io::Medit m;
  m.vertices = mesh.points;
  m.vertex_refs.assign(mesh.points.size(), 0);
  io::MeditElements hexes{"Hexahedra", 8, {}, {}, {}};
  for (const auto& h : mesh.hexes) {
    hexes.ids.insert(hexes.ids.end(), h.begin(), h.end());
    hexes.refs.push_back(0);
  }
  m.sections.push_back(std::move(hexes));
  return m;
}

io::Ovm hex_mesh_to_ovm(const HexMesh& mesh) {
  const HexTopology t = build_topology(mesh);
  io::Ovm o;
  o.vertices = mesh.points;
  o.edges = t.edge_vertices;
  const auto halfedge = [&](int a, int b) {
    const auto lo = std::min(a, b), hi = std::max(a, b);
    for (int i = t.vertex_edge_offsets[lo]; i < t.vertex_edge_offsets[lo + 1]; ++i) {
      const int e = t.vertex_edges[i];
      if (t.edge_vertices[e][0] == lo && t.edge_vertices[e][1] == hi) return 2 * e + (a == lo ? 0 : 1);
    }
    throw Error("hex_mesh_to_ovm: missing edge");  // unreachable for a built topology
  };
  for (int q = 0; q < t.num_quads(); ++q) {
    const auto& v = t.quad_vertices[q];
    const int hes[4] = {halfedge(v[0], v[1]), halfedge(v[1], v[2]), halfedge(v[2], v[3]), halfedge(v[3], v[0])};
    o.faces.add(hes, 0);
  }
  for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h) {
    int hfs[6];
    for (int f = 0; f < 6; ++f) {
      const int q = t.hex_quads[h][f];
      hfs[f] = 2 * q + (t.quad_hexes[q][0] == h ? 0 : 1);
    }
    o.polyhedra.add(hfs, 0);
  }
  return o;
}

}  // namespace hexable
