// tmq-param's steps on one connected component (the driver, param.h): the
// component as a mesh of its own (split_components), its cross field
// (component_field: frames, features, the power field), one seamless solve of
// a field (solve_component: field_solve.h's steps, timed and counted), and a
// solution as written (component_output, the component alone on its own grid,
// for --alpha; finish_component, on the output's grid, checked, its cones
// counted). The cone steps between field and output: param_cancel.h
// (cancellation, --alpha), param_align.h (--align-cones).
#pragma once
#include <array>
#include <chrono>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "formats/connectivity.h"
#include "formats/mesh.h"
#include "tools/param/cross_field.h"
#include "tools/param/features.h"
#include "tools/param/field_solve.h"
#include "tools/param/frames.h"
#include "tools/param/param.h"

namespace tmq::param {

// Wall and cpu time per stage into ParamStats::seconds: lap(name) adds the
// time since the last lap to the stage `name` (a stage named again adds to
// its first entry; stages in the order first named).
class StageClock {
 public:
  explicit StageClock(ParamStats& s)
      : stats_(s), last_(std::chrono::steady_clock::now()), last_cpu_(std::clock()) {}
  void lap(const std::string& name) {
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t cpu = std::clock();
    const double dt = std::chrono::duration<double>(now - last_).count();
    const double dc = static_cast<double>(cpu - last_cpu_) / CLOCKS_PER_SEC;
    last_ = now;
    last_cpu_ = cpu;
    for (auto& st : stats_.seconds)
      if (st.stage == name) {
        st.wall += dt;
        st.cpu += dc;
        return;
      }
    stats_.seconds.push_back({name, dt, dc});
  }

 private:
  ParamStats& stats_;
  std::chrono::steady_clock::time_point last_;
  std::clock_t last_cpu_;
};

// Feature edges as pairs of input vertex ids.
using FeatureEdgeList = std::vector<std::array<int, 2>>;

struct Component {
  TriMesh mesh;                // its faces in input order, its feature edges
  std::vector<int> face_id;    // sub face -> input face
  std::vector<int> vertex_id;  // sub vertex -> input vertex (ascending)
};

// The components of `input` (face_comp: per face its component, ncomp of
// them), each with the edges flagged in `feature` (per edge of conn).
std::vector<Component> split_components(const TriMesh& input, const Connectivity& conn,
                                        const std::vector<int>& face_comp, int ncomp,
                                        const std::vector<char>& feature);

// A component's cross field before any cone cancellation.
struct ComponentField {
  Connectivity conn;
  FaceFrames frames;
  std::vector<char> feature;
  FieldConstraints constraints;
  CrossFieldOptions cfo;
  CrossField field;
  bool cancellable = false;  // closed, no fixed face: cone pairs may be cancelled
};

// Frames, features, the cross field (stats: fixed faces, field iterations).
ComponentField component_field(const Component& comp, const ParamOptions& options, double h,
                               ParamStats& stats, StageClock& clock);

// Everything one component's solution needs until the output is written (the
// solver refers to conn and frames: held by pointer).
struct ComponentState {
  const Component* comp = nullptr;
  Connectivity conn;
  FaceFrames frames;
  std::unique_ptr<FieldSolution> sol;
};

// With the field `angle` (cf's or one with cone pairs cancelled): cones,
// iso-lines, cut, constraints, Poisson solves with stiffening (solve_field).
// Its statistics go to `stats` (a fresh ParamStats: see add_solve_stats), the
// feature edges kept as iso-lines to out_features.
std::unique_ptr<ComponentState> solve_component(const Component& comp, const ComponentField& cf,
                                                const std::vector<double>& angle,
                                                const ParamOptions& options, double h,
                                                ParamStats& stats, StageClock& clock,
                                                FeatureEdgeList& out_features);

// The statistics of one solve (solve_component), added to the total only for
// the solve that is kept.
void add_solve_stats(ParamStats& total, const ParamStats& s);

// A component's kept solution and what goes to the totals with it: its
// solve's statistics (add_solve_stats), the feature edges kept as iso-lines,
// its field's energy; with --alpha, its candidate's index in
// ParamStats::cone_candidates (-1: none).
struct KeptSolution {
  std::shared_ptr<ComponentState> st;
  ParamStats stats;
  FeatureEdgeList features;
  double energy = 0;
  int candidate = -1;
  bool aligned_each = false;  // every candidate was aligned already (--align-each-stage)
};

// The component alone as tmq-param would write it with the solution `st`
// (its own grid; `features`: the feature edges kept as iso-lines, input ids).
TriMesh component_output(const ComponentState& st, const FeatureEdgeList& features);

// The solution on the output's grid (when Q is dyadic; output_on_grid), per
// corner of the component; stats: exact components, seam residual, boundary
// misalignment, the cones and boundary corners of the result.
FieldOutput finish_component(const ComponentState& st, double grid, ParamStats& stats);

}  // namespace tmq::param
