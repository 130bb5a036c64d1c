#include "enumerate/growing_link.h"

#include "core/util/error.h"

namespace hexable::enumerate {

LinkCode oriented_code(const VertexLink& link, VertexLink* canonical) {
  LinkRotation rot;
  // The generators only glue triangles in ways that keep a disc or close a sphere.
  if (!build_link_rotation(link, rot)) throw Error("internal: the enumeration built a non-disc link");
  CanonicalLink c = canonical_link(rot, MirrorImages::distinct);
  if (canonical) *canonical = relabel_link(link, c.new_label, c.mirrored);
  return std::move(c.code);
}

LinkLevel single_triangle_level() {
  GrowingLink start{VertexLink{3, {{0, 1, 2}}}, {0, 1, 2}, {1, 1, 1}};
  LinkLevel level;
  LinkCode code = oriented_code(start.link);
  level.emplace(std::move(code), std::move(start));
  return level;
}

}  // namespace hexable::enumerate
