#include "enumerate/nauty_certificate.h"

#include <nauty.h>

#include <algorithm>
#include <set>

#include "core/topology/link_rotation.h"
#include "core/util/error.h"

namespace hexable::enumerate {

namespace {

// nauty reports automorphism generators through a plain function pointer: they are collected
// here for the one call in progress on this thread.
thread_local std::vector<std::vector<int>>* g_generators = nullptr;

void collect_generator(int, int* perm, int*, int, int, int n) {
  g_generators->emplace_back(perm, perm + n);
}

// Does the vertex permutation map every oriented triangle onto an oppositely oriented one?
bool reverses(const VertexLink& link, const std::vector<int>& perm) {
  std::set<std::array<int, 3>> oriented;
  auto normal = [](std::array<int, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (const auto& t : link.triangles) oriented.insert(normal(t));
  const auto& t = link.triangles.front();
  return !oriented.count(normal({perm[t[0]], perm[t[1]], perm[t[2]]}));
}

}  // namespace

NautyCertificate nauty_certificate(const VertexLink& link) {
  LinkRotation rot;
  if (!build_link_rotation(link, rot)) throw Error("nauty_certificate: not an oriented sphere or disc");
  const bool disc = rot.shape == LinkShape::disc;
  const int n = link.num_vertices + (disc ? 1 : 0);
  const int apex = link.num_vertices;
  const int m = SETWORDSNEEDED(n);
  nauty_check(WORDSIZE, m, n, NAUTYVERSIONID);
  std::vector<graph> g(static_cast<std::size_t>(m) * n, 0), canon(static_cast<std::size_t>(m) * n, 0);
  for (const auto& t : link.triangles)
    for (int i = 0; i < 3; ++i) {
      ADDONEEDGE(g.data(), t[i], t[(i + 1) % 3], m);
    }
  if (disc)
    for (int x = 0; x < link.num_vertices; ++x)
      if (rot.on_boundary(x)) ADDONEEDGE(g.data(), x, apex, m);

  // Colour classes in lab/ptn: interior vertices, boundary vertices, apex (empty ones skipped).
  std::vector<int> lab, ptn(n, 1), orbits(n);
  std::vector<std::uint64_t> cell_sizes;
  for (int cls = 0; cls < 3; ++cls) {
    const auto before = lab.size();
    for (int x = 0; x < n; ++x) {
      const int c = x == apex && disc ? 2 : (rot.on_boundary(x) ? 1 : 0);
      if (c == cls) lab.push_back(x);
    }
    if (lab.size() > before) ptn[lab.size() - 1] = 0;
    cell_sizes.push_back(lab.size() - before);
  }
  DEFAULTOPTIONS_GRAPH(options);
  statsblk stats;
  options.getcanon = TRUE;
  options.defaultptn = FALSE;
  options.userautomproc = collect_generator;
  std::vector<std::vector<int>> generators;
  g_generators = &generators;
  densenauty(g.data(), lab.data(), ptn.data(), orbits.data(), &options, &stats, m, n, canon.data());
  g_generators = nullptr;

  NautyCertificate cert;
  cert.num_vertices = n;
  // The colour classes are part of the certificate: a canonical graph alone does not say which
  // vertices were boundary vertices.
  cert.canonical_graph = cell_sizes;
  cert.canonical_graph.insert(cert.canonical_graph.end(), canon.begin(), canon.end());
  // The generators fix the apex, so they permute the link's vertices; the group contains an
  // orientation-reversing element iff some generator reverses.
  for (const auto& p : generators)
    if (reverses(link, std::vector<int>(p.begin(), p.begin() + link.num_vertices))) cert.has_reflection = true;
  return cert;
}

}  // namespace hexable::enumerate
