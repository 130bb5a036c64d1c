// Indices of singular edges are quarter-integers (thesis 2.1.1 eq. 2.1 for hex meshes, 4.2 for
// fields), held exactly as their numerator over 4 and named `index4` everywhere.
#pragma once
#include <string>

namespace hexable {

// "1/4", "-1/2", "0", "-5/4": an index given as 4 * index.
std::string quarter_string(int index4);

}  // namespace hexable
