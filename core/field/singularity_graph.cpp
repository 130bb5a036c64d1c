#include "core/field/singularity_graph.h"

#include <omp.h>

#include <algorithm>

#include "core/field/star_charts.h"

namespace hexable {

namespace {

Dir opposite_dir(Dir d) { return make_dir(dir_axis(d), -dir_sign(d)); }

// The charts of the star of v (star_charts.h) until the tetrahedra asked for are reached: their
// transports are those of the whole walk.
void star_charts(const TetMesh& m, const OctField& f, int v, std::span<const int> targets, StarCharts& s) {
  const int root = vertex_tets(m, v)[0];
  std::size_t missing = 0;
  for (int t : targets) missing += t != root;
  walk_star(m, f, v, s, [&](int, int to, Oct, bool first) {
    if (first)
      for (int x : targets) missing -= x == s.tets[to];
    return missing > 0;
  });
}

// The axis of admissible edge e leaving vertex v, in the root chart of the star.
Dir outward_axis(const TetMesh& m, const StarCharts& s, const EdgeType& t, int e, int v) {
  const Dir a = s.to_chart(t.axis_tet).inverse().apply(t.axis);
  return m.edges[e][0] == v ? a : opposite_dir(a);
}

bool same_kind(const EdgeType& a, const EdgeType& b) {
  return a.kind == b.kind && a.boundary == b.boundary && a.index4 == b.index4 &&
         (a.kind != EdgeKind::compound || a.boundary || a.holonomy.cls() == b.holonomy.cls());
}

// Without tables: the Euler condition of eq. 2.2 alone.
bool euler_signature(int i, int k) {
  const int twice_j = 12 - 3 * i - k;
  return twice_j >= 0 && twice_j % 2 == 0;
}

}  // namespace

const char* node_class_name(NodeClass c) {
  switch (c) {
    case NodeClass::valid: return "valid";
    case NodeClass::zipper: return "zipper";
    case NodeClass::turning_point: return "turning_point";
    case NodeClass::compound: return "compound";
    case NodeClass::unmatched: return "unmatched";
  }
  return "?";
}

namespace {

// The kinds of the singular edges at a vertex, as the node classes read them.
struct KindCounts {
  int compound = 0, boundary = 0, plus = 0, minus = 0, other = 0;
};

// The kind of a singular edge as a slot 0-4 (compound, boundary, +1/4, -1/4, other), without
// branches: a random field's kinds are unpredictable.
int kind_slot(const EdgeType& t) {
  const int c = t.kind == EdgeKind::compound, b = !c & t.boundary, p = !c & !b & (t.index4 == 1),
            q = !c & !b & (t.index4 == -1);
  return b + 2 * p + 3 * q + 4 * (!c & !b & !p & !q);
}

KindCounts count_kinds(std::span<const EdgeType> types) {
  int n[5] = {};
  for (const EdgeType& t : types) ++n[kind_slot(t)];
  return {n[0], n[1], n[2], n[3], n[4]};
}

// The counts packed into one word for the graph's node pass, 16 bits per slot 0-3; `other` is
// the edge count less the rest (the pass packs only vertices of fewer than 2^16 singular edges).
using PackedKinds = std::uint64_t;
constexpr int kPackedBits = 16;
constexpr int kPackedLimit = 1 << kPackedBits;

PackedKinds packed_kind(const EdgeType& t) {
  const int slot = kind_slot(t);
  return slot < 4 ? PackedKinds{1} << kPackedBits * slot : 0;
}

KindCounts unpack_kinds(PackedKinds w, int n) {
  const auto field = [&](int slot) { return static_cast<int>(w >> kPackedBits * slot & (kPackedLimit - 1)); };
  KindCounts k{field(0), field(1), field(2), field(3), 0};
  k.other = n - k.compound - k.boundary - k.plus - k.minus;
  return k;
}

// Whether the class of a vertex with these n singular edges depends on more of its edges' types
// than their kinds: the axes of two or three arcs (continuation, zippers, turning points) or the
// boundary tables' local configuration.
bool needs_edge_types(const KindCounts& k, int n, bool boundary_vertex, const SignatureTable& table) {
  return n <= 3 || (k.compound == 0 && boundary_vertex && !table.empty());
}

// classify_vertex with the kinds counted; `types` may be empty where needs_edge_types is false.
bool classify_counted(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                      std::span<const int> ev, std::span<const EdgeType> types, const KindCounts& k, FieldNode& node) {
  const int n = static_cast<int>(ev.size());
  const int compound = k.compound, plus = k.plus, minus = k.minus, other = k.other, bnd = k.boundary;
  std::array<Dir, 3> out{};
  if (compound == 0 && (n == 2 || n == 3)) {
    thread_local StarCharts s;
    std::array<int, 3> targets{};
    for (int k = 0; k < n; ++k) targets[k] = types[k].axis_tet;
    star_charts(m, f, v, {targets.data(), static_cast<std::size_t>(n)}, s);
    for (int k = 0; k < n; ++k) out[k] = outward_axis(m, s, types[k], ev[k], v);
  }
  // The first two edges, read only for a pair (n == 2).
  const EdgeType& t0 = n == 2 ? types[0] : EdgeType{};
  const EdgeType& t1 = n == 2 ? types[1] : EdgeType{};
  // An interior arc through a boundary vertex touches the boundary there: a node, as in the hex
  // graph (2.1.2), typed by the boundary tables like any boundary node.
  if (n == 2 && same_kind(t0, t1) && !(m.vertex_boundary[v] && !t0.boundary) &&
      (t0.kind == EdgeKind::compound || out[0] == opposite_dir(out[1])))
    return false;
  node = FieldNode{};
  node.vertex = v;
  node.boundary = m.vertex_boundary[v];
  node.plus = plus, node.minus = minus, node.other = other + compound, node.boundary_edges = bnd;
  const bool interior_pair = n == 2 && !t0.boundary && !t1.boundary;
  if (compound > 0) {
    node.cls = NodeClass::compound;
  } else if (interior_pair && t0.index4 == -t1.index4 && std::abs(t0.index4) == 1 && out[0] == out[1]) {
    node.cls = NodeClass::zipper;
  } else if (n == 3 && bnd == 0 && [&] {
               for (int z = 0; z < 3; ++z) {
                 const int x = (z + 1) % 3, y = (z + 2) % 3;
                 if (out[x] == out[y] && out[z] == opposite_dir(out[x]) &&
                     types[x].index4 + types[y].index4 == types[z].index4)
                   return true;
               }
               return false;
             }()) {
    node.cls = NodeClass::zipper;
  } else if (interior_pair && t0.index4 == t1.index4) {
    node.cls = NodeClass::turning_point;
  } else if (!node.boundary) {
    node.type = other == 0 ? interior_node_type(table, plus, minus) : -1;
    node.candidates = node.type >= 0;
    const bool found = table.empty() ? other == 0 && euler_signature(plus, minus) : node.type >= 0;
    node.cls = found ? NodeClass::valid : NodeClass::unmatched;
  } else if (!table.empty()) {
    const std::vector<int> fit = boundary_node_types(m, f, table, v, ev, types);
    node.candidates = static_cast<int>(fit.size());
    node.type = fit.empty() ? -1 : fit[0];
    node.cls = fit.empty() ? NodeClass::unmatched : NodeClass::valid;
  }
  return true;
}

}  // namespace

bool classify_vertex(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                     std::span<const int> ev, std::span<const EdgeType> types, FieldNode& node) {
  return classify_counted(m, f, table, v, ev, types, count_kinds(types), node);
}

std::vector<int> node_type_candidates(const TetMesh& m, const OctField& f, const SignatureTable& table,
                                      const FieldGraph& g, const FieldNode& n) {
  if (!n.boundary || n.cls != NodeClass::valid) return n.type >= 0 ? std::vector<int>{n.type} : std::vector<int>{};
  const std::vector<int> ev = singular_edges_at(m, g, n.vertex);
  std::vector<EdgeType> types;
  for (int e : ev) types.push_back(g.types[e]);
  return boundary_node_types(m, f, table, n.vertex, ev, types);
}

std::vector<int> singular_edges_at(const TetMesh& m, const FieldGraph& g, int v) {
  return singular_edges_at(m, std::span<const EdgeType>(g.types), v);
}

void field_singularity_graph(const TetMesh& m, const OctField& f, const SignatureTable& table, FieldGraph& g) {
  g.vertex_types = table.types;
  edge_types(m, f, g.types);
  const int nv = m.num_vertices(), ne = m.num_edges();
  // What the arc tracer and the node pass need, in buffers kept between calls: on a million tets
  // fresh ones cost more in page faults (and in the heap trimming they set off) than the tracing
  // itself (docs/performance.md, "One arc tracer"). Read through references, so that the
  // parallel region below sees the calling thread's buffers.
  struct Buffers {
    std::vector<EdgeIndex> index;
    SingularIncidence inc;
    std::vector<char> is_node;
    std::vector<PackedKinds> kinds;
    std::vector<int> count;  // singular edges per vertex
    std::vector<std::vector<FieldNode>> blocks;
  };
  thread_local Buffers buffers;
  std::vector<EdgeIndex>& index = buffers.index;
  SingularIncidence& inc = buffers.inc;
  std::vector<char>& is_node = buffers.is_node;
  std::vector<PackedKinds>& kinds = buffers.kinds;
  std::vector<int>& count = buffers.count;
  std::vector<std::vector<FieldNode>>& blocks = buffers.blocks;
  index.resize(ne);
  // The kinds at each vertex counted here, while the types stream by in edge order: the node
  // pass then reads the types of a vertex's edges (scattered over the edge array) only where
  // their kinds do not decide its class (needs_edge_types).
  kinds.assign(nv, 0);
  count.assign(nv, 0);
  for (int e = 0; e < ne; ++e) {
    const EdgeType& t = g.types[e];
    const bool singular = t.kind != EdgeKind::regular;
    index[e] = {t.index4, singular, t.boundary};
    const PackedKinds w = singular ? packed_kind(t) : 0;
    const int a = m.edges[e][0], b = m.edges[e][1];
    kinds[a] += w, kinds[b] += w;
    count[a] += singular, count[b] += singular;
  }
  singular_incidence(count, m.edges, index, inc);
  // Nodes, in parallel over contiguous blocks of vertices; the blocks' nodes are joined in block
  // order, so the node list is in vertex order for any number of threads.
  is_node.assign(nv, 0);
#pragma omp parallel
  {
#pragma omp single
    {
      blocks.resize(omp_get_num_threads());
      for (std::vector<FieldNode>& b : blocks) b.clear();
    }
    std::vector<FieldNode>& nodes = blocks[omp_get_thread_num()];
    std::vector<EdgeType> local;
#pragma omp for schedule(static)
    for (int v = 0; v < nv; ++v) {
      const std::span<const int> ev = inc.at(v);
      const int n = static_cast<int>(ev.size());
      if (n == 0) continue;
      // A vertex of 2^16 or more singular edges overflows its packed counts: counted from its types.
      const bool packed = n < kPackedLimit;
      const KindCounts k = packed ? unpack_kinds(kinds[v], n) : KindCounts{};
      local.clear();
      if (!packed || needs_edge_types(k, n, m.vertex_boundary[v], table))
        for (int e : ev) local.push_back(g.types[e]);
      FieldNode node;
      if (classify_counted(m, f, table, v, ev, local, packed ? k : count_kinds(local), node)) {
        nodes.push_back(node);
        is_node[v] = 1;
      }
    }
  }
  g.nodes.clear();
  std::size_t num_nodes = 0;
  for (const auto& b : blocks) num_nodes += b.size();
  g.nodes.reserve(num_nodes);
  for (const auto& b : blocks) g.nodes.insert(g.nodes.end(), b.begin(), b.end());
  trace_arcs(m.edges, index, inc, is_node, g);
}

FieldGraph field_singularity_graph(const TetMesh& m, const OctField& f, const SignatureTable& table) {
  FieldGraph g;
  field_singularity_graph(m, f, table, g);
  return g;
}

}  // namespace hexable
