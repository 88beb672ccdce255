// A mixed-integer linear program as plain arrays, in the form a second
// solver library takes (cbc_library.h): what lp_solve's LP parser read from
// an LP text (lp_solve_driver.h: read_lp_program), or the same program built
// straight from the model (linear_program_of), which skips writing and
// parsing the text; a unit test holds the two equal. Column-wise sparse
// matrix; infinite bounds are +-infinity (never lp_solve's 1e30 sentinel).
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tools/quantize/ilp_builder.h"

namespace tmq {

struct LinearProgram {
  bool maximize = false;
  std::vector<std::string> col_names, row_names;
  std::vector<double> cost;                  // per column
  std::vector<double> col_lower, col_upper;  // per column
  std::vector<char> integer;                 // per column
  std::vector<int> col_start;                // size ncols + 1, into row_index / value
  std::vector<int> row_index;
  std::vector<double> value;
  std::vector<double> row_lower, row_upper;  // per row (equal for an equality)
  int num_cols() const { return static_cast<int>(col_names.size()); }
  int num_rows() const { return static_cast<int>(row_names.size()); }
};

// The program the LP text of m (lp_writer.h) says, with the rows and columns
// in the order lp_solve reads them from that text: columns as in m.vars (the
// objective names each once), rows by section (consistency, trace rows,
// separation).
LinearProgram linear_program_of(const IlpModel& m);

// The rows and column bounds that the point `probe` (name -> value; columns
// not named are 0) violates by more than 1e-9, by name ("bounds of q_a3" for
// a bound): for the infeasibility report of both solvers.
std::vector<std::string> probe_violations(const LinearProgram& lp,
                                          const std::vector<std::pair<std::string, double>>& probe);

}  // namespace tmq
