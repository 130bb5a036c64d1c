// The conjugacy classes, computed from the product table, are exactly the five labelled
// classes with sizes 1, 6, 3, 8, 6 (identity, face 90, face 180, vertex 120, edge 180).
#include <map>
#include <set>

#include "core/group/octahedral.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_class_sizes,
              "The conjugacy classes have sizes 1/6/3/8/6 and match the identity/face90/face180/"
              "vertex120/edge180 labels",
              "thesis 4.2 (conjugacy classes after [JHW+14])", false) {
  using hexable::Oct;
  std::set<std::set<int>> classes;
  for (int i = 0; i < 24; ++i) {
    std::set<int> orbit;
    for (int h = 0; h < 24; ++h) {
      const Oct H = Oct::from_id(h);
      orbit.insert((H * Oct::from_id(i) * H.inverse()).id());
    }
    classes.insert(orbit);
  }
  v.check(classes.size() == 5, "expected 5 conjugacy classes, found " + std::to_string(classes.size()));
  const std::map<hexable::OctClass, std::size_t> expected = {
      {hexable::OctClass::identity, 1}, {hexable::OctClass::face90, 6},
      {hexable::OctClass::face180, 3},  {hexable::OctClass::vertex120, 8},
      {hexable::OctClass::edge180, 6}};
  for (const auto& orbit : classes) {
    const auto label = Oct::from_id(*orbit.begin()).cls();
    bool same = true;
    for (int g : orbit) same &= Oct::from_id(g).cls() == label;
    v.check(same, std::string("class of ") + hexable::class_name(label) + " mixes labels");
    v.check(orbit.size() == expected.at(label), std::string(hexable::class_name(label)) +
                                                    " has size " + std::to_string(orbit.size()));
    v.note(std::string(hexable::class_name(label)) + ": " + std::to_string(orbit.size()));
  }
}
