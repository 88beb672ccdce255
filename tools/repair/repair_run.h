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
};

// Throws the readers' errors, ParametrizationError (exit 6) naming every fold
// group that cannot be repaired locally and why, AlgorithmError (exit 7) if the
// repaired mesh does not read back fold-free.
RepairRun repair_mesh(TriMesh input, const RepairOptions& options = {});

// One line per repaired region, for stderr.
std::string describe_regions(const RepairResult& r);

}  // namespace tmq::repair
