// Splitting a compound singular edge into two admissible ones (thesis 7.3.2 after [JHW+14];
// 7.4.1 step 1). Every compound monodromy is a product of two admissible ones, so unzipping an
// admissible arc out of the compound edge e1 across one incident triangle (the disk D; its
// other two edges e2, e3 become the unzipped arc through the triangle's third vertex) leaves e1
// admissible. The triangle and target monodromy are searched over the fan of e1 and the nine
// non-trivial admissible elements; the choice kept leaves e1 meshable (core/operations/
// meshability.h) and the fewest defects on {e1, e2, e3}, which must be fewer than before (in a
// clean field e2, e3 are regular and end as a meshable +-1/4 arc; in a random field they may
// themselves be singular, and the split is then a local improvement). Feature constraints: the
// triangle must not be a feature face, e2, e3 interior and off feature curves. The end vertices
// of e1 typically stay non-meshable nodes (7.4.1: "the end vertices remain non-meshable"); the
// node decomposition of step (3) is what would treat them.
#pragma once
#include "core/field/oct_field.h"
#include "core/operations/repair_outcome.h"

namespace hexable {

RepairOutcome split_compound_edge(const TetMesh& m, OctField& f, int e1);

}  // namespace hexable
