#include "enumerate/svg_drawing.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace hexable::enumerate {

namespace {

constexpr double kSize = 200, kCenter = 100, kRadius = 80;

// Tutte: every inner vertex at the average of its neighbours, the outer cycle placed
// counter-clockwise on the circle.
std::vector<Eigen::Vector2d> tutte_positions(const VertexTypeEntry& e, const std::vector<int>& outer) {
  const int n = static_cast<int>(e.valence.size());
  std::vector<std::set<int>> nb(n);
  for (const auto& t : e.triangles)
    for (int i = 0; i < 3; ++i) {
      nb[t[i]].insert(t[(i + 1) % 3]);
      nb[t[(i + 1) % 3]].insert(t[i]);
    }
  std::vector<bool> fixed(n, false);
  std::vector<Eigen::Vector2d> pos(n, Eigen::Vector2d::Zero());
  for (std::size_t k = 0; k < outer.size(); ++k) {
    const double a = M_PI / 2 + 2 * M_PI * static_cast<double>(k) / static_cast<double>(outer.size());
    pos[outer[k]] = {kCenter + kRadius * std::cos(a), kCenter - kRadius * std::sin(a)};
    fixed[outer[k]] = true;
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 2);
  for (int x = 0; x < n; ++x) {
    if (fixed[x]) {
      b.row(x) = pos[x].transpose();
      continue;
    }
    A(x, x) = static_cast<double>(nb[x].size());
    for (int y : nb[x]) A(x, y) -= 1;
  }
  const Eigen::MatrixXd p = A.partialPivLu().solve(b);
  for (int x = 0; x < n; ++x) pos[x] = p.row(x).transpose();
  return pos;
}

double min_distance(const std::vector<Eigen::Vector2d>& pos) {
  double m = 1e300;
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t j = i + 1; j < pos.size(); ++j) m = std::min(m, (pos[i] - pos[j]).norm());
  return m;
}

// A disc keeps its boundary on the circle. A sphere is cut open at the triangle whose Tutte
// drawing crowds its vertices least (the first such in table order).
std::vector<Eigen::Vector2d> layout(const VertexTypeEntry& e) {
  if (!e.boundary.empty()) return tutte_positions(e, e.boundary);
  std::vector<Eigen::Vector2d> best;
  double best_gap = -1;
  for (const auto& t : e.triangles) {
    auto pos = tutte_positions(e, {t[0], t[1], t[2]});
    const double gap = min_distance(pos);
    if (gap > best_gap + 1e-9) {
      best_gap = gap;
      best = std::move(pos);
    }
  }
  return best;
}

const char* colour(int valence, bool boundary) {
  if (boundary) {
    switch (valence) {
      case 1: return "#e08020";  // convex edge
      case 2: return "#c8c8c8";  // regular boundary edge
      case 3: return "#30a040";  // concave edge
      default: return "#3060d0";
    }
  }
  switch (valence) {
    case 3: return "#30a040";
    case 4: return "#c8c8c8";
    case 5: return "#3060d0";
    default: return "#a040c0";
  }
}

std::string caption(const VertexTypeEntry& e) {
  std::string s = e.id;
  if (!e.signature.empty()) {
    s += " (";
    for (std::size_t i = 0; i < e.signature.size(); ++i) s += (i ? "," : "") + std::to_string(e.signature[i]);
    s += ")";
  }
  s += ", " + std::to_string(e.num_hexahedra) + " hex";
  if (!e.achiral()) s += ", mirror " + e.mirror_of;
  return s;
}

}  // namespace

std::string vertex_type_svg(const VertexTypeEntry& e, VertexKind kind) {
  const auto pos = layout(e);
  std::set<int> on_boundary(e.boundary.begin(), e.boundary.end());
  char buf[256];
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"220\" viewBox=\"0 0 200 220\">\n";
  svg += "<rect width=\"200\" height=\"220\" fill=\"white\"/>\n";
  if (kind == VertexKind::interior) {
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"%.0f\" fill=\"none\" stroke=\"#e0e0e0\" stroke-dasharray=\"4 3\"/>\n",
                  kCenter, kCenter, kRadius + 10);
    svg += buf;
  }
  std::set<std::pair<int, int>> edges;
  for (const auto& t : e.triangles)
    for (int i = 0; i < 3; ++i) edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
  for (const auto& [a, b] : edges) {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#d03030\" stroke-width=\"1.5\"/>\n",
                  pos[a].x(), pos[a].y(), pos[b].x(), pos[b].y());
    svg += buf;
  }
  for (std::size_t x = 0; x < pos.size(); ++x) {
    const bool bd = on_boundary.count(static_cast<int>(x)) > 0;
    const char* fill = colour(e.valence[x], bd);
    if (bd)
      std::snprintf(buf, sizeof buf, "<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"14\" fill=\"%s\" stroke=\"black\"/>\n",
                    pos[x].x() - 7, pos[x].y() - 7, fill);
    else
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"7.5\" fill=\"%s\" stroke=\"black\"/>\n",
                    pos[x].x(), pos[x].y(), fill);
    svg += buf;
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"9\" text-anchor=\"middle\">%d</text>\n",
                  pos[x].x(), pos[x].y() + 3, e.valence[x]);
    svg += buf;
  }
  svg += "<text x=\"100\" y=\"212\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"middle\">" + caption(e) + "</text>\n";
  svg += "</svg>\n";
  return svg;
}

std::string vertex_type_gallery(const VertexTypeList& interior, const VertexTypeList& boundary) {
  std::string md =
      "# Gallery of hex-mesh vertex types\n\n"
      "Generated by `hexable enumerate --out data/vertex_types --svg docs/vertex_types`; see\n"
      "[../vertex_types.md](../vertex_types.md) for the conventions. Each picture is the link of the\n"
      "vertex (thesis 2.1.3): link vertices are hex edges, labelled with their valence; link\n"
      "triangles are hexahedra. Circles are interior hex edges (3 green, 4 grey, 5 blue, 6+ purple, as\n"
      "in thesis Fig. 2.5), squares boundary hex edges (1 orange, 2 grey, 3 green, 4 blue). Interior\n"
      "links are spheres cut open at one triangle (the outer face); boundary links are discs with\n"
      "their boundary on the circle. Captions: id, signature (i,j,k) for interior types, number of\n"
      "hexahedra, and the mirror type of a chiral one.\n";
  for (const auto* list : {&interior, &boundary}) {
    md += std::string("\n## ") + (list == &interior ? "Interior" : "Boundary") + " types (" +
          std::to_string(list->types.size()) + ")\n\n";
    constexpr int kColumns = 6;
    md += "|";
    for (int c = 0; c < kColumns; ++c) md += "   |";
    md += "\n|";
    for (int c = 0; c < kColumns; ++c) md += "---|";
    md += "\n";
    for (std::size_t i = 0; i < list->types.size(); i += kColumns) {
      md += "|";
      for (std::size_t k = i; k < i + kColumns; ++k) {
        if (k < list->types.size()) {
          const auto& e = list->types[k];
          md += " ![" + e.id + "](" + e.id + ".svg)<br>" + caption(e) + " ";
        }
        md += "|";
      }
      md += "\n";
    }
  }
  return md;
}

}  // namespace hexable::enumerate
