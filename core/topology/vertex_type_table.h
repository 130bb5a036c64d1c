// The practically relevant hex-mesh vertex types H_V (thesis 2.1.3): the interior and boundary
// tables of data/vertex_types/, and the classification of a vertex link against them.
//
// Mirror convention: the tables list mirror images as distinct types (this reproduces the
// thesis's 237 boundary types; docs/vertex_types.md). classify() therefore distinguishes a
// chiral link from its mirror image, reading the link's orientation as given: the orientation
// of the link triangles must be the one induced by the hex mesh's orientation.
//
// classify() is const and keeps no state, so threads may share one table; it is a hash lookup
// of the link's canonical code, cheap enough to call per vertex (docs/performance.md).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/topology/vertex_type_list.h"

namespace hexable {

class VertexTypeTable {
 public:
  // Reads dir/interior.json and dir/boundary.json; hexable::Error naming the file (and entry)
  // when a file is missing, malformed, or an entry is not a valid, distinct type.
  static VertexTypeTable load(const std::string& dir);
  // Builds a table from lists already in memory (`source` names them in errors).
  static VertexTypeTable from_lists(VertexTypeList interior, VertexTypeList boundary,
                                    const std::string& source);

  // The table id ("I01", "B004") of `link`, or nullopt when it is not a table type: outside the
  // bounds, or not an oriented sphere or disc at all (any input is accepted).
  std::optional<std::string> classify(const VertexLink& link) const;
  // The same answer as the table entry (nullptr for nullopt).
  const VertexTypeEntry* classify_entry(const VertexLink& link) const;
  // classify() without the shortcut by valence histogram: always computes the canonical code.
  const VertexTypeEntry* classify_by_code(const VertexLink& link) const;

  const VertexTypeList& interior() const { return lists_[0]; }
  const VertexTypeList& boundary() const { return lists_[1]; }
  const VertexTypeList& list(VertexKind k) const { return lists_[k == VertexKind::interior ? 0 : 1]; }
  const VertexTypeEntry* find(const std::string& id) const;  // nullptr if unknown

 private:
  // A valence histogram: which valences occur how often, on the boundary and inside.
  using Histogram = std::array<std::uint8_t, 40>;
  struct HistogramHash {
    std::size_t operator()(const Histogram& h) const;
  };
  struct Index {
    std::unordered_map<LinkCode, int> by_code;
    // Entries reachable without a code: the only table type with that histogram, and achiral
    // or mirror-identified. Sound because a table lists every type within its bounds.
    std::unordered_map<Histogram, int, HistogramHash> by_histogram;
    std::array<bool, 64> interior_ok{}, boundary_ok{};
    int max_triangles = 0;
  };

  const VertexTypeEntry* lookup(const VertexLink& link, bool shortcut) const;
  void build_index(int which, const std::string& file);
  static bool histogram_of(const LinkRotation& rot, const Index& index, Histogram& h);

  std::array<VertexTypeList, 2> lists_;
  std::array<Index, 2> index_;
  std::unordered_map<std::string, std::pair<int, int>> by_id_;
};

}  // namespace hexable
