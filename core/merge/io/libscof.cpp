#include "core/merge/io/libscof.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/ovm.h"
#include "core/merge/inputs/mesh_split.h"
#include "core/merge/problem/node_paths.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

namespace hexable {

namespace {

// libSCOF's edge_valance is the hex edge valence minus the regular one (4 inside, 2 on the
// boundary), i.e. -4 S(e) (eq. 2.1): -1 is valence 3 (1 on the boundary), index +1/4.
constexpr int kValanceMin = -1, kValanceMaxInterior = 1, kValanceMaxBoundary = 2;

std::array<int, 3> sorted_face(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}


struct Writer {
  const MergeProblem& p;
  io::Ovm ovm;
  std::vector<int> hf;  // my half-face -> OVM half-face handle

  // Cells as OpenVolumeMesh's tetrahedral kernel builds them from vertices (v0 v1 v2 v3):
  // half-faces (v0 v1 v2), (v0 v2 v3), (v0 v3 v1), (v1 v3 v2), the inward ones of a positively
  // oriented tetrahedron, so that a reader ordering the vertices from the first half-face gets
  // ours back (docs/formats.md, "libSCOF").
  explicit Writer(const MergeProblem& problem) : p(problem) {
    const TetMesh& m = p.mesh;
    ovm.vertices = m.points;
    ovm.edges = m.edges;
    hf.assign(m.num_half_faces(), -1);
    constexpr int kOvmCellFace[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
    std::map<std::array<int, 3>, int> face_of;  // sorted vertices -> OVM face
    for (int t = 0; t < m.num_tets(); ++t) {
      std::vector<int> cell;
      for (const auto& lf : kOvmCellFace) {
        const std::array<int, 3> v = {m.tets[t][lf[0]], m.tets[t][lf[1]], m.tets[t][lf[2]]};
        const auto [it, fresh] = face_of.try_emplace(sorted_face(v), ovm.faces.size());
        if (fresh) {
          std::vector<int> hes;
          for (int k = 0; k < 3; ++k) {
            const int a = v[k], b = v[(k + 1) % 3], e = find_edge(m, a, b);
            hes.push_back(2 * e + (m.edges[e][0] == a ? 0 : 1));
          }
          ovm.faces.add(hes, 0);
        }
        const int x = 2 * it->second + (fresh ? 0 : 1);
        cell.push_back(x);
        // My half-face of this face in t is the outward one, the OVM half-face x the inward:
        // both belong to t.
        for (int k = 0; k < 4; ++k)
          if (sorted_face(m.half_face_vertices(half_face(t, k))) == sorted_face(v)) hf[half_face(t, k)] = x;
      }
      ovm.polyhedra.add(cell, 0);
    }
  }
  // libSCOF's reader takes the cell of a path's last half-face as its end: each step lists the
  // half-face of the tetrahedron entered (docs/formats.md, "libSCOF").
  void path(std::vector<std::string>& out, const std::vector<int>& pth) const {
    out.push_back(std::to_string(pth.size()));
    for (int h : pth) out.push_back(std::to_string(hf[p.mesh.opposite[h]]));
  }
};

}  // namespace

std::string write_libscof(const MergeProblem& p) {
  Writer w(p);
  const TetMesh& m = p.mesh;
  io::OvmProperty val{"EProp", "int", "edge_valance", {}, 0, {}};
  for (int e = 0; e < m.num_edges(); ++e) {
    const int q = -p.index4[e];
    if (q < kValanceMin || q > (m.edge_boundary[e] ? kValanceMaxBoundary : kValanceMaxInterior))
      throw Error(edge_name(e) + ": index " + std::to_string(p.index4[e]) + "/4 cannot be written as a libSCOF edge_valance");
    val.tokens.push_back(std::to_string(q));
  }
  io::OvmProperty cv{"MProp", "vector_vh", "corner_vertices", {}, 0, {}}, cp{"MProp", "vector_vector_hfh", "corner_dual_paths", {}, 0, {}};
  io::OvmProperty tv{"MProp", "vector_vh", "tangent_continuity_vertices", {}, 0, {}},
      tp{"MProp", "vector_vector_hfh", "tangent_continuity_dual_paths", {}, 0, {}};
  io::OvmProperty sv{"MProp", "vector_vh", "sector_vertices", {}, 0, {}}, sa{"MProp", "vector_double", "sector_angles", {}, 0, {}};
  io::OvmProperty st{"MProp", "vector_int", "hexable_star_constraints", {}, 0, {}};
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

// The values of one property block, each parsed whole (`1.9junk` is no integer) and located
// by its own line.
struct Tokens {
  const io::OvmProperty* prop;
  std::string file, name;
  std::size_t at = 0;
  std::string where() const {
    const int line = prop && at > 0 && at <= prop->token_lines.size() ? prop->token_lines[at - 1]
                     : prop                                           ? prop->line
                                                                      : 0;
    return file + ":" + (line > 0 ? std::to_string(line) : std::string("?")) + ": " + name;
  }
  const std::string& token() {
    if (!prop || at >= prop->tokens.size()) {
      ++at;
      throw Error(where() + ": too few values");
    }
    return prop->tokens[at++];
  }
  long next() {
    const std::string& t = token();
    long x = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    if (ec != std::errc() || end != t.data() + t.size()) throw Error(where() + ": '" + t + "' is not an integer");
    return x;
  }
  double next_double() {
    const std::string& t = token();
    double x = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(x))
      throw Error(where() + ": '" + t + "' is not a number");
    return x;
  }
};

// A dual path as OVM half-face handles, turned into my half-faces. An OVM half-face belongs to
// the polyhedron that lists it. libSCOF's own reader ends a corner's paths at the cell of their
// last half-face, so a step lists the half-face of the tetrahedron entered (`entering` true);
// the Readme does not say so, and the other reading (the half-face of the tetrahedron left,
// OVM's walk: cell, its half-face, the cell of the opposite half-face) is accepted too.
struct PathReading {
  std::vector<int> path;
  int start = -1, end = -1;
  std::string error;  // empty when the reading is consistent
};

struct PathReader {
  const io::Ovm& ovm;
  const TetMesh& m;
  std::vector<int> hf_cell;  // OVM half-face -> its polyhedron, -1 on the boundary

  PathReader(const io::Ovm& o, const TetMesh& mesh) : ovm(o), m(mesh), hf_cell(2 * o.faces.size(), -1) {
    for (int c = 0; c < ovm.polyhedra.size(); ++c)
      for (int x : ovm.polyhedra[c]) hf_cell[x] = c;
  }
  int cell(long x) const { return x >= 0 && x < static_cast<long>(hf_cell.size()) ? hf_cell[x] : -1; }
  // My half-face of OVM face x/2 in tetrahedron t, or -1.
  int mine(long x, int t) const {
    const auto v = ovm.halfface_vertices(static_cast<int>(x));
    if (v.size() != 3) return -1;
    const auto f = sorted_face({v[0], v[1], v[2]});
    for (int k = 0; k < 4; ++k)
      if (sorted_face(m.half_face_vertices(half_face(t, k))) == f) return half_face(t, k);
    return -1;
  }
  PathReading read(const std::vector<long>& xs, int start, bool entering) const {
    PathReading r;
    for (long x : xs)
      if (x < 0 || x >= static_cast<long>(hf_cell.size())) {
        r.error = "half-face " + std::to_string(x) + " out of range";
        return r;
      }
    if (start < 0 && !xs.empty()) start = entering ? cell(xs[0] ^ 1) : cell(xs[0]);
    r.start = r.end = start;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const long here = entering ? xs[k] ^ 1 : xs[k], there = here ^ 1;
      const std::string step = "step " + std::to_string(k + 1) + ": half-face " + std::to_string(xs[k]);
      if (r.end < 0 || cell(here) != r.end) {
        r.error = step + (entering ? " does not lead out of " : " is not a half-face of ") +
                  (r.end < 0 ? std::string("a tetrahedron") : tet_name(r.end));
        return r;
      }
      if (cell(there) < 0) {
        r.error = step + " is on the boundary";
        return r;
      }
      r.path.push_back(mine(here, r.end));
      r.end = cell(there);
    }
    return r;
  }
  std::vector<long> handles(Tokens& t) const {
    const long n = t.next();
    if (n < 0 || n > m.num_half_faces()) throw Error(t.where() + ": bad path length " + std::to_string(n));
    std::vector<long> xs(n);
    for (long& x : xs) x = t.next();
    return xs;
  }
};

// The first consistent choice of readings (entering before leaving, path by path) whose paths
// start at a tetrahedron of their edge and end in one common tetrahedron; `ends` gives the
// edge each path must end at (tangent continuity), -1 for a common tetrahedron.
std::vector<PathReading> choose(const PathReader& pr, const std::vector<std::vector<long>>& paths,
                                const std::vector<std::array<int, 2>>& start_edge, std::array<int, 2> end_edge,
                                const std::string& where) {
  const std::size_t n = paths.size();
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    std::vector<PathReading> r(n);
    bool ok = true;
    int common = -1;
    for (std::size_t k = 0; ok && k < n; ++k) {
      if (paths[k].empty()) continue;
      r[k] = pr.read(paths[k], -1, !((mask >> k) & 1));
      ok = r[k].error.empty() && tet_has(pr.m, r[k].start, start_edge[k][0]) &&
           tet_has(pr.m, r[k].start, start_edge[k][1]) && (common < 0 || r[k].end == common);
      if (ok) common = r[k].end;
    }
    if (ok && common >= 0 && end_edge[0] >= 0)
      ok = tet_has(pr.m, common, end_edge[0]) && tet_has(pr.m, common, end_edge[1]);
    if (ok && common >= 0) {
      for (std::size_t k = 0; k < n; ++k)
        if (paths[k].empty()) r[k].start = r[k].end = common;
      return r;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (paths[k].empty()) continue;
    const PathReading r = pr.read(paths[k], -1, true);
    const std::string path = where + ", path " + std::to_string(k + 1);
    if (!r.error.empty()) throw Error(path + ": " + r.error);
    if (!tet_has(pr.m, r.start, start_edge[k][0]) || !tet_has(pr.m, r.start, start_edge[k][1]))
      throw Error(path + ": its first tetrahedron " + tet_name(r.start) + " is not at " + vert_name(start_edge[k][0]) +
                  "-" + vert_name(start_edge[k][1]));
  }
  throw Error(where + ": " + (end_edge[0] >= 0 ? "the path does not end at " + vert_name(end_edge[0]) + "-" + vert_name(end_edge[1])
                                               : std::string("its paths do not end in one tetrahedron")));
}

}  // namespace

MergeProblem read_libscof_text(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  const io::Ovm ovm = io::read_ovm(in, file);
  TetMeshFile tf = tet_mesh_from_ovm(ovm, file);
  MergeProblem p;
  p.mesh = std::move(tf.mesh);
  const TetMesh& m = p.mesh;
  const PathReader pr(ovm, m);
  auto vertex = [&](Tokens& t) {
    const long v = t.next();
    if (v < 0 || v >= m.num_vertices()) throw Error(t.where() + ": vertex " + std::to_string(v) + " out of range");
    return static_cast<int>(v);
  };
  const io::OvmProperty* val = ovm.find_property("EProp", "edge_valance");
  if (!val) throw Error(file + ": no EProp int \"edge_valance\"");
  Tokens tv{val, file, "edge_valance"};
  p.index4.assign(m.num_edges(), 0);
  for (int e = 0; e < static_cast<int>(ovm.edges.size()); ++e) {
    const long q = tv.next();
    const int me = find_edge(m, ovm.edges[e][0], ovm.edges[e][1]);
    if (me < 0) continue;
    const bool boundary = m.edge_boundary[me];
    if (q < kValanceMin || q > (boundary ? kValanceMaxBoundary : kValanceMaxInterior))
      throw Error(tv.where() + ": edge " + std::to_string(e) + " (" + (boundary ? "boundary" : "interior") +
                  ") has value " + std::to_string(q) + ", not a valence difference in -1.." +
                  std::to_string(boundary ? kValanceMaxBoundary : kValanceMaxInterior));
    p.index4[me] = -static_cast<int>(q);
  }
  auto prop = [&](const char* name) { return Tokens{ovm.find_property("MProp", name), file, name}; };
  Tokens cv = prop("corner_vertices"), cp = prop("corner_dual_paths");
  if (cv.prop) {
    const long n = cv.next() / 4;
    if (cp.next() != 3 * n) throw Error(cp.where() + ": expected three paths per corner");
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      c.kind = NodeKind::corner;
      c.centre = vertex(cv);
      for (int k = 0; k < 3; ++k) c.far.push_back(vertex(cv));
      std::vector<std::vector<long>> paths(3);
      for (auto& x : paths) x = pr.handles(cp);
      const std::string where = cp.where() + ": corner " + std::to_string(i) + " at " + vert_name(c.centre);
      if (paths[0].empty() && paths[1].empty() && paths[2].empty()) throw Error(where + ": only empty paths");
      const auto r = choose(pr, paths, {{c.centre, c.far[0]}, {c.centre, c.far[1]}, {c.centre, c.far[2]}}, {-1, -1}, where);
      c.common_tet = r[0].end;
      const Dir targets[3] = {Dir::PosX, Dir::PosY, Dir::PosZ};
      for (int k = 0; k < 3; ++k) c.elements.push_back({r[k].start, r[k].path, outgoing(m, c.centre, c.far[k]), targets[k]});
      p.nodes.push_back(std::move(c));
    }
  }
  Tokens tcv = prop("tangent_continuity_vertices"), tcp = prop("tangent_continuity_dual_paths");
  if (tcv.prop) {
    const long n = tcv.next() / 3;
    if (tcp.next() != n) throw Error(tcp.where() + ": expected one path per entry");
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      c.kind = NodeKind::tangent;
      c.centre = vertex(tcv);
      c.far = {vertex(tcv), vertex(tcv)};
      const std::vector<long> xs = pr.handles(tcp);
      const std::string where = tcp.where() + ": entry " + std::to_string(i) + " at " + vert_name(c.centre);
      if (xs.empty()) throw Error(where + ": empty path");
      const auto r = choose(pr, {xs}, {{c.centre, c.far[0]}}, {c.centre, c.far[1]}, where);
      c.common_tet = r[0].end;
      c.elements = {{r[0].start, r[0].path, outgoing(m, c.centre, c.far[0]), Dir::PosX},
                    {c.common_tet, {}, outgoing(m, c.centre, c.far[1]), Dir::NegX}};
      p.nodes.push_back(std::move(c));
    }
  }
  Tokens sv = prop("sector_vertices"), sa = prop("sector_angles");
  if (sv.prop) {
    const long n = sv.next() / 3;
    if (sa.next() != n) throw Error(sa.where() + ": expected one angle per sector");
    for (long i = 0; i < n; ++i) {
      const int centre = vertex(sv), x0 = vertex(sv), x1 = vertex(sv);
      const double angle = sa.next_double();
      if (!(angle > 0 && angle <= 3600)) throw Error(sa.where() + ": angle " + std::to_string(angle) + " out of range");
      const int k = static_cast<int>(angle / 90 + 0.5);
      if (k < 1 || std::abs(angle - 90 * k) > 1e-6) throw Error(sa.where() + ": angle " + std::to_string(angle) + " is not k * 90");
      try {
        p.nodes.push_back(sector_constraint(m, centre, x0, x1, k));
      } catch (const Error& e) {
        throw Error(sv.where() + ": sector " + std::to_string(i) + ": " + e.what());
      }
    }
  }
  Tokens st = prop("hexable_star_constraints");
  if (st.prop) {
    const long n = st.next();
    for (long i = 0; i < n; ++i) {
      NodeConstraint c;
      const long kind = st.next();
      if (kind < 0 || kind > static_cast<long>(NodeKind::star)) throw Error(st.where() + ": bad kind");
      c.kind = static_cast<NodeKind>(kind);
      c.centre = vertex(st);
      c.common_tet = static_cast<int>(st.next());
      const long ne = st.next();
      if (ne < 1 || ne > 16) throw Error(st.where() + ": bad element count");
      for (long k = 0; k < ne; ++k) {
        AxisElement el;
        el.tet = static_cast<int>(st.next());
        const long a = st.next(), b = st.next();
        if (a < 0 || a > 5 || b < 0 || b > 5) throw Error(st.where() + ": bad axis");
        el.axis = static_cast<Dir>(a);
        el.target = static_cast<Dir>(b);
        if (el.tet < 0 || el.tet >= m.num_tets()) throw Error(st.where() + ": " + tet_name(el.tet) + " out of range");
        const PathReading r = pr.read(pr.handles(st), el.tet, true);
        if (!r.error.empty())
          throw Error(st.where() + ": constraint " + std::to_string(i) + ", element " + std::to_string(k + 1) + ": " + r.error);
        el.path = r.path;
        c.elements.push_back(std::move(el));
      }
      p.nodes.push_back(std::move(c));
    }
  }
  // Inputs that need the mesh splits of 5.1 are aligned and validated after the splits
  // (split_problem, core/merge/inputs/mesh_split.h).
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
