#include "core/field/frames/frame_report_json.h"

#include <algorithm>
#include <iterator>

namespace hexable {

namespace {

template <class Name>
nlohmann::ordered_json first_names(const std::vector<int>& ids, Name name) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < std::min<std::size_t>(ids.size(), 8); ++i) j.push_back(name(ids[i]));
  return j;
}

}  // namespace

nlohmann::ordered_json frame_report_json(const FrameAgreement& a, const FixedFrameStats& s,
                                         const std::vector<int>& forced) {
  std::vector<int> unexplained;
  std::set_difference(a.disagreeing_faces.begin(), a.disagreeing_faces.end(), forced.begin(), forced.end(),
                      std::back_inserter(unexplained));
  return {{"interior_faces", a.interior_faces},
          {"disagreeing_faces", a.disagreeing_faces.size()},
          {"first_disagreeing", first_names(a.disagreeing_faces, half_face_name)},
          {"forced_disagreements", forced.size()},
          {"first_forced", first_names(forced, half_face_name)},
          {"unexplained_disagreements", unexplained.size()},
          {"full_twist_regular_edges", a.full_twist_edges.size()},
          {"first_full_twist", first_names(a.full_twist_edges, edge_name)},
          {"energy", s.energy},
          {"relaxed_energy", s.relaxed_energy},
          {"max_alignment_deg", s.max_alignment_deg},
          {"lbfgs_iterations", s.lbfgs_iterations},
          {"penalty_rounds", s.penalty_rounds},
          {"retried", s.retried}};
}

}  // namespace hexable
