#include "core/merge/libscof.h"
#include "core/merge/mesh_split.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/ovm.h"
#include "core/merge/node_paths.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

namespace hexable {

namespace {

std::array<int, 3> sorted_face(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

Dir outgoing(const TetMesh& m, int centre, int far) {
  const int e = find_edge(m, centre, far);
  if (e < 0) throw Error(vert_name(centre) + "-" + vert_name(far) + " is not an edge");
  return m.edges[e][0] == centre ? kEdgeAxis : make_dir(dir_axis(kEdgeAxis), -1);
}

struct Writer {
  const MergeProblem& p;
  io::Ovm ovm;
  std::vector<int> hf;  // my half-face -> OVM half-face handle

  explicit Writer(const MergeProblem& problem) : p(problem) {
    const TetMesh& m = p.mesh;
    ovm.vertices = m.points;
    ovm.edges = m.edges;
    hf.assign(m.num_half_faces(), -1);
    for (int h = 0; h < m.num_half_faces(); ++h) {
      const int o = m.opposite[h];
      if (o >= 0 && o < h) continue;
      const auto v = m.half_face_vertices(h);
      std::vector<int> hes;
      for (int k = 0; k < 3; ++k) {
        const int a = v[k], b = v[(k + 1) % 3], e = find_edge(m, a, b);
        hes.push_back(2 * e + (m.edges[e][0] == a ? 0 : 1));
      }
      const int f = ovm.faces.size();
      ovm.faces.add(hes, 0);
      hf[h] = 2 * f;
      if (o >= 0) hf[o] = 2 * f + 1;
    }
    for (int t = 0; t < m.num_tets(); ++t) {
      const std::vector<int> r = {hf[4 * t], hf[4 * t + 1], hf[4 * t + 2], hf[4 * t + 3]};
      ovm.polyhedra.add(r, 0);
    }
  }
  void path(std::vector<std::string>& out, const std::vector<int>& pth) const {
    out.push_back(std::to_string(pth.size()));
    for (int h : pth) out.push_back(std::to_string(hf[h]));
  }
};

}  // namespace

NodeConstraint sector_constraint(const TetMesh& m, int centre, int x0, int x1, int quarters) {
  NodeConstraint c;
  c.kind = NodeKind::sector;
  c.centre = centre;
  c.far = {x0, x1};
  c.sector_quarters = quarters;
  const SectorWalk w = sector_walk(m, centre, x0, x1);
  c.common_tet = w.t1;
  const Dir d0 = outgoing(m, centre, x0), d1 = outgoing(m, centre, x1);
  c.elements = {{w.t0, w.path, d0, Oct::rot(2, -quarters).apply(Dir::PosX)}, {w.t0, w.path, kNormalAxis, Dir::PosZ},
                {w.t1, {}, d1, Dir::PosX}, {w.t1, {}, kNormalAxis, Dir::PosZ}};
  return c;
}

std::string write_libscof(const MergeProblem& p) {
  Writer w(p);
  const TetMesh& m = p.mesh;
  io::OvmProperty val{"EProp", "int", "edge_valance", {}, 0};
  for (int e = 0; e < m.num_edges(); ++e) {
    const int q = p.index4[e];
    if (q < -1 || q > (m.edge_boundary[e] ? 2 : 1))
      throw Error(edge_name(e) + ": index " + std::to_string(q) + "/4 cannot be written as a libSCOF edge_valance");
    val.tokens.push_back(std::to_string(q));
  }
  io::OvmProperty cv{"MProp", "vector_vh", "corner_vertices", {}, 0}, cp{"MProp", "vector_vector_hfh", "corner_dual_paths", {}, 0};
  io::OvmProperty tv{"MProp", "vector_vh", "tangent_continuity_vertices", {}, 0},
      tp{"MProp", "vector_vector_hfh", "tangent_continuity_dual_paths", {}, 0};
  io::OvmProperty sv{"MProp", "vector_vh", "sector_vertices", {}, 0}, sa{"MProp", "vector_double", "sector_angles", {}, 0};
  io::OvmProperty st{"MProp", "vector_int", "hexable_star_constraints", {}, 0};
  int corners = 0, tangents = 0, sectors = 0, stars = 0;
  for (const NodeConstraint& c : p.nodes) {
    switch (c.kind) {
      case NodeKind::corner:
        ++corners;
        cv.tokens.push_back(std::to_string(c.centre));
        for (int x : c.far) cv.tokens.push_back(std::to_string(x));
        for (const AxisElement& el : c.elements) w.path(cp.tokens, el.path);
        break;
      case NodeKind::tangent: {
        ++tangents;
        tv.tokens.insert(tv.tokens.end(), {std::to_string(c.centre), std::to_string(c.far[0]), std::to_string(c.far[1])});
        std::vector<int> pth = c.elements[0].path;
        const std::vector<int> back = reverse_path(m, c.elements[1].path);
        pth.insert(pth.end(), back.begin(), back.end());
        w.path(tp.tokens, pth);
        break;
      }
      case NodeKind::sector:
        ++sectors;
        sv.tokens.insert(sv.tokens.end(), {std::to_string(c.centre), std::to_string(c.far[0]), std::to_string(c.far[1])});
        sa.tokens.push_back(std::to_string(90 * c.sector_quarters));
        break;
      default:
        ++stars;
        st.tokens.insert(st.tokens.end(), {std::to_string(static_cast<int>(c.kind)), std::to_string(c.centre),
                                           std::to_string(c.common_tet), std::to_string(c.elements.size())});
        for (const AxisElement& el : c.elements) {
          st.tokens.insert(st.tokens.end(), {std::to_string(el.tet), std::to_string(static_cast<int>(el.axis)),
                                             std::to_string(static_cast<int>(el.target))});
          w.path(st.tokens, el.path);
        }
    }
  }
  cv.tokens.insert(cv.tokens.begin(), std::to_string(4 * corners));
  cp.tokens.insert(cp.tokens.begin(), std::to_string(3 * corners));
  tv.tokens.insert(tv.tokens.begin(), std::to_string(3 * tangents));
  tp.tokens.insert(tp.tokens.begin(), std::to_string(tangents));
  sv.tokens.insert(sv.tokens.begin(), std::to_string(3 * sectors));
  sa.tokens.insert(sa.tokens.begin(), std::to_string(sectors));
  st.tokens.insert(st.tokens.begin(), std::to_string(stars));
  w.ovm.properties = {val, cv, cp, tv, tp, sv, sa, st};
  return io::write_ovm(w.ovm);
}

namespace {

struct Tokens {
  const io::OvmProperty* prop;
  std::string where;
  std::size_t at = 0;
  long next() {
    if (!prop || at >= prop->tokens.size()) throw Error(where + ": too few values");
    try {
      return std::stol(prop->tokens[at++]);
    } catch (const std::exception&) {
      throw Error(where + ": '" + prop->tokens[at - 1] + "' is not an integer");
    }
  }
  double next_double() {
    if (!prop || at >= prop->tokens.size()) throw Error(where + ": too few values");
    try {
      return std::stod(prop->tokens[at++]);
    } catch (const std::exception&) {
      throw Error(where + ": '" + prop->tokens[at - 1] + "' is not a number");
    }
  }
};

}  // namespace

MergeProblem read_libscof_text(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  const io::Ovm ovm = io::read_ovm(in, file);
  TetMeshFile tf = tet_mesh_from_ovm(ovm, file);
  MergeProblem p;
  p.mesh = std::move(tf.mesh);
  const TetMesh& m = p.mesh;
  // OVM half-face handle -> my half-face, by the vertex set within its polyhedron.
  std::map<std::pair<int, std::array<int, 3>>, int> mine;
  for (int h = 0; h < m.num_half_faces(); ++h) mine[{h / 4, sorted_face(m.half_face_vertices(h))}] = h;
  std::vector<int> hf_cell(2 * ovm.faces.size(), -1);
  for (int c = 0; c < ovm.polyhedra.size(); ++c)
    for (int x : ovm.polyhedra[c]) hf_cell[x] = c;
  auto my_half_face = [&](long x, const std::string& where) {
    if (x < 0 || x >= static_cast<long>(hf_cell.size()) || hf_cell[x] < 0)
      throw Error(where + ": half-face " + std::to_string(x) + " is not a half-face of a polyhedron");
    const auto v = ovm.halfface_vertices(static_cast<int>(x));
    const auto it = v.size() == 3 ? mine.find({hf_cell[x], sorted_face({v[0], v[1], v[2]})}) : mine.end();
    if (it == mine.end()) throw Error(where + ": half-face " + std::to_string(x) + " is not a triangle of its tetrahedron");
    return it->second;
  };
  auto read_path = [&](Tokens& t, int& start) {
    const long n = t.next();
    if (n < 0 || n > m.num_half_faces()) throw Error(t.where + ": bad path length " + std::to_string(n));
    std::vector<int> path;
    for (long k = 0; k < n; ++k) path.push_back(my_half_face(t.next(), t.where));
    start = path.empty() ? -1 : path[0] / 4;
    return path;
  };
  auto vertex = [&](Tokens& t) {
    const long v = t.next();
    if (v < 0 || v >= m.num_vertices()) throw Error(t.where + ": vertex " + std::to_string(v) + " out of range");
    return static_cast<int>(v);
  };
  const io::OvmProperty* val = ovm.find_property("EProp", "edge_valance");
  if (!val) throw Error(file + ": no EProp int \"edge_valance\"");
  Tokens tv{val, file + ":" + std::to_string(val->line) + ": edge_valance"};
  p.index4.assign(m.num_edges(), 0);
  for (int e = 0; e < static_cast<int>(ovm.edges.size()); ++e) {
    const long q = tv.next();
    const int me = find_edge(m, ovm.edges[e][0], ovm.edges[e][1]);
    if (me < 0) continue;
    if (q < -1 || q > (m.edge_boundary[me] ? 2 : 1))
      throw Error(tv.where + ": edge " + std::to_string(e) + " has value " + std::to_string(q));
    p.index4[me] = static_cast<int>(q);
  }
  auto prop = [&](const char* name) {
    const io::OvmProperty* x = ovm.find_property("MProp", name);
    return Tokens{x, file + ":" + (x ? std::to_string(x->line) : std::string("?")) + ": " + name};
  };
  Tokens cv = prop("corner_vertices"), cp = prop("corner_dual_paths");
  if (cv.prop) {
    const long n = cv.next() / 4;
    if (cp.next() != 3 * n) throw Error(cp.where + ": expected three paths per corner");
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      c.kind = NodeKind::corner;
      c.centre = vertex(cv);
      std::vector<int> starts(3);
      std::vector<std::vector<int>> paths(3);
      for (int k = 0; k < 3; ++k) c.far.push_back(vertex(cv));
      for (int k = 0; k < 3; ++k) paths[k] = read_path(cp, starts[k]);
      for (int k = 0; k < 3; ++k)
        if (!paths[k].empty()) c.common_tet = path_end(m, starts[k], paths[k]);
      if (c.common_tet < 0) throw Error(cp.where + ": corner " + std::to_string(i) + " has only empty paths");
      const Dir targets[3] = {Dir::PosX, Dir::PosY, Dir::PosZ};
      for (int k = 0; k < 3; ++k)
        c.elements.push_back({starts[k] < 0 ? c.common_tet : starts[k], paths[k], outgoing(m, c.centre, c.far[k]), targets[k]});
      p.nodes.push_back(std::move(c));
    }
  }
  Tokens tcv = prop("tangent_continuity_vertices"), tcp = prop("tangent_continuity_dual_paths");
  if (tcv.prop) {
    const long n = tcv.next() / 3;
    if (tcp.next() != n) throw Error(tcp.where + ": expected one path per entry");
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      c.kind = NodeKind::tangent;
      c.centre = vertex(tcv);
      c.far = {vertex(tcv), vertex(tcv)};
      int start = -1;
      std::vector<int> path = read_path(tcp, start);
      if (start < 0) throw Error(tcp.where + ": entry " + std::to_string(i) + " has an empty path");
      c.common_tet = path_end(m, start, path);
      c.elements = {{start, path, outgoing(m, c.centre, c.far[0]), Dir::PosX},
                    {c.common_tet, {}, outgoing(m, c.centre, c.far[1]), Dir::NegX}};
      p.nodes.push_back(std::move(c));
    }
  }
  Tokens sv = prop("sector_vertices"), sa = prop("sector_angles");
  if (sv.prop) {
    const long n = sv.next() / 3;
    if (sa.next() != n) throw Error(sa.where + ": expected one angle per sector");
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      c.kind = NodeKind::sector;
      c.centre = vertex(sv);
      c.far = {vertex(sv), vertex(sv)};
      const double angle = sa.next_double();
      if (!(angle > 0 && angle <= 3600)) throw Error(sa.where + ": angle " + std::to_string(angle) + " out of range");
      const int k = static_cast<int>(angle / 90 + 0.5);
      if (k < 1 || std::abs(angle - 90 * k) > 1e-6) throw Error(sa.where + ": angle " + std::to_string(angle) + " is not k * 90");
      p.nodes.push_back(sector_constraint(m, c.centre, c.far[0], c.far[1], k));
    }
  }
  Tokens st = prop("hexable_star_constraints");
  if (st.prop) {
    const long n = st.next();
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      const long kind = st.next();
      if (kind < 0 || kind > static_cast<long>(NodeKind::star)) throw Error(st.where + ": bad kind");
      c.kind = static_cast<NodeKind>(kind);
      c.centre = vertex(st);
      c.common_tet = static_cast<int>(st.next());
      const long ne = st.next();
      if (ne < 1 || ne > 16) throw Error(st.where + ": bad element count");
      for (long k = 0; k < ne; ++k) {
        AxisElement el;
        el.tet = static_cast<int>(st.next());
        const long a = st.next(), b = st.next();
        if (a < 0 || a > 5 || b < 0 || b > 5) throw Error(st.where + ": bad axis");
        el.axis = static_cast<Dir>(a);
        el.target = static_cast<Dir>(b);
        int start = -1;
        el.path = read_path(st, start);
        c.elements.push_back(std::move(el));
      }
      p.nodes.push_back(std::move(c));
    }
  }
  // Inputs that need the mesh splits of 5.1 are aligned and validated after the splits
  // (split_problem, core/merge/mesh_split.h).
  if (first_split_conflict(m, p.index4) < 0) {
    assign_alignment(p);
    validate(p);
  } else {
    validate_paths(p);
  }
  return p;
}

MergeProblem read_libscof(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path + ": cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return read_libscof_text(ss.str(), path);
}

}  // namespace hexable
