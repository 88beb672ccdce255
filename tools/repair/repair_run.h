// tmq-repair as a library call: read a seamless mesh, repair its folds
// (fold_repair.h), check the result the way tmq-trace will read it, and
// describe what changed.
#pragma once
#include <string>

#include "formats/mesh.h"
#include "formats/obj_io.h"
#include "tools/repair/fold_repair.h"

namespace tmq::repair {

struct RepairRun {
  TriMesh mesh;           // the input with the repaired UVs
  RepairResult result;
  int folded_after = -1;  // folds of `mesh` read back as tmq-trace reads it (0 on success)
  double ms = 0;          // wall time of the repair (read and write excluded)
  RepairResult before_align;  // the input's folds, repaired before a re-alignment (the
                          // field is read off the map; empty when there was none)
  bool realigned = false; // the boundary was re-aligned (realign.h) before the fold repair
  RealignReport align;    // what that did
  int misaligned_after = 0;  // boundary/feature edges off their iso-line in `mesh` (0 on success)
};

// An input whose boundary or feature edges are not on iso-lines is first
// re-aligned (realign.h; unless options.align is false: then it is refused as
// tmq-trace refuses it): its folds are repaired first (before_align; the
// field is read off the map), then the map is re-aligned, then the folds of
// the re-aligned map (if its solve left any) are repaired (result).
// Throws the readers' errors, ParametrizationError (exit 6) naming every fold
// group that cannot be repaired locally and why, AlgorithmError (exit 7) if the
// repaired mesh does not read back fold-free.
RepairRun repair_mesh(TriMesh input, const RepairOptions& options = {});

// One line on the re-alignment, for stderr (empty when there was none).
std::string describe_realignment(const RepairRun& run);

// One line per repaired region, for stderr, each starting with prefix.
std::string describe_regions(const RepairResult& r, const std::string& prefix = "");

}  // namespace tmq::repair
