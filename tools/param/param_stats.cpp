#include "tools/param/param_stats.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "formats/text_io.h"

namespace tmq {

std::string format_param_stats_lines(const ParamStats& s) {
  std::ostringstream o;
  auto line = [&](const std::string& key, const std::string& value) {
    o << "tmq-param: stats: " << key << " " << value << "\n";
  };
  auto count = [](const std::map<int, int>& m) {
    int n = 0;
    for (auto [k, c] : m) n += c;
    return n;
  };
  line("faces", std::to_string(s.faces));
  line("vertices", std::to_string(s.vertices));
  line("components", std::to_string(s.components));
  line("cones", std::to_string(count(s.cones)));
  for (auto [k, c] : s.cones) line("cones_valence_" + std::to_string(k), std::to_string(c));
  line("cancelled_cone_pairs", std::to_string(s.cancelled_cone_pairs));
  line("cancel_trials", std::to_string(s.cancel_trials));
  line("cancel_refused", std::to_string(s.cancel_refused));
  if (s.select_alpha > 0) {
    line("select_alpha", format_double(s.select_alpha));
    for (size_t i = 0; i < s.cone_candidates.size(); ++i) {
      const ConeCandidate& c = s.cone_candidates[i];
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.3f", c.count.seconds);
      line("candidate_" + std::to_string(i),
           "component " + std::to_string(c.component) + " K " + format_double(c.radius) + " pairs " +
               std::to_string(c.pairs) + " cones " + std::to_string(c.count.cones) + " patches " +
               (c.count.ok ? std::to_string(c.count.patches) : std::string("none")) + " d_max " +
               (c.count.ok ? format_double(c.count.d_max) : std::string("none")) + " seconds " + secs +
               (c.each_trial ? " trial" : "") + (c.holonomy_kept ? " holonomy_kept" : "") +
               (c.aligned > 0 ? " aligned " + std::to_string(c.aligned) : "") +
               (c.align_round > 1 ? " round " + std::to_string(c.align_round) : "") +
               (c.count.rejected ? " rejected_at " + std::to_string(c.count.rejected_patches) : "") +
               (c.chosen ? " chosen" : ""));
    }
  }
  if (s.align_cones_deg > 0) {
    line("align_cones", format_double(s.align_cones_deg));
    line("align_found", std::to_string(s.align_found));
    line("align_kept", std::to_string(s.align_kept));
    line("align_dependent", std::to_string(s.align_dependent));
    line("align_solves", std::to_string(s.align_solves));
    line("align_residual", format_double(s.align_residual));
    for (size_t i = 0; i < s.align_pairs.size(); ++i)
      line("align_pair_" + std::to_string(i), s.align_pairs[i]);
  }
  line("boundary_corners", std::to_string(count(s.boundary_corners)));
  line("feature_edges", std::to_string(s.feature_edges));
  line("feature_graph_dropped", std::to_string(s.feature_graph_dropped));
  line("feature_graph_strips", std::to_string(s.feature_graph_strips));
  line("feature_graph_bridged", std::to_string(s.feature_graph_bridged));
  line("released_features", std::to_string(s.released_features));
  line("cut_edges", std::to_string(s.cut_edges));
  line("edge_length", format_double(s.edge_length));
  int solves = 0;
  for (const auto& r : s.flips_per_round) solves = std::max(solves, static_cast<int>(r.size()));
  line("solves", std::to_string(solves));
  line("flips", std::to_string(s.flips));
  line("seam_residual", format_double(s.seam_residual));
  line("uv_extent", format_double(s.uv_extent));
  double total = 0, total_cpu = 0;
  for (const auto& st : s.seconds) {
    std::string key = st.stage;
    for (char& c : key)
      if (c == ' ' || c == '-') c = '_';
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", 1000 * st.wall);
    line("time_" + key + "_ms", buf);
    total += st.wall;
    total_cpu += st.cpu;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", 1000 * total);
  line("time_total_ms", buf);
  std::snprintf(buf, sizeof buf, "%.3f", 1000 * total_cpu);
  line("cpu_total_ms", buf);
  return o.str();
}

std::string format_param_stats(const ParamStats& s) {
  std::ostringstream o;
  auto hist = [](const std::map<int, int>& m) {
    std::string t;
    for (auto [k, n] : m) t += (t.empty() ? "" : ", ") + std::to_string(k) + ":" + std::to_string(n);
    return t.empty() ? std::string("none") : t;
  };
  int ncones = 0, ncorners = 0;
  for (auto [k, n] : s.cones) ncones += n;
  for (auto [k, n] : s.boundary_corners) ncorners += n;
  o << "  faces " << s.faces << ", vertices " << s.vertices << ", components " << s.components
    << ", boundary edges " << s.boundary_edges << ", feature edges " << s.feature_edges << "\n";
  if (!s.feature_graph_changes.empty()) {
    o << "  feature graph: " << s.feature_graph_dropped << " feature edges dropped ("
      << s.feature_graph_caps << " sliver caps, " << s.feature_graph_doubled << " doubled creases, "
      << s.feature_graph_spur_edges << " spur edges, " << s.feature_graph_parallel_edges
      << " beside a parallel chain in " << s.feature_graph_strips << " sliver strips, "
      << s.feature_graph_straightened << " caps straightened), " << s.feature_graph_bridged
      << " added (joins and bridges)\n";
    for (const std::string& c : s.feature_graph_changes) o << "    " << c << "\n";
  }
  o << "  target edge length " << format_double(s.edge_length) << " (h = " << format_double(s.h)
    << ")\n";
  o << "  cross field: " << s.fixed_faces << " fixed faces, energy " << format_double(s.field_energy)
    << ", " << s.field_iterations << " inverse iterations\n";
  o << "  cones " << ncones << " by valence {" << hist(s.cones) << "}, boundary corners "
    << ncorners << " by valence {" << hist(s.boundary_corners) << "}, "
    << s.cancelled_cone_pairs << " cone pairs cancelled (" << s.cancel_trials << " trials, "
    << s.cancel_refused << " refused: cones unreached or more folds)\n";
  if (s.select_alpha > 0) {
    o << "  cone sets laid out at alpha " << format_double(s.select_alpha) << " (fewest patches kept):";
    if (s.cone_candidates.empty()) o << " none (no component where cones are cancelled)";
    o << "\n";
    for (const ConeCandidate& c : s.cone_candidates) {
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.2f", c.count.seconds);
      o << "    component " << c.component << (c.each_trial ? " trial" : "")
        << (c.holonomy_kept ? " holonomy kept" : "")
        << (c.aligned > 0 ? " aligned " + std::to_string(c.aligned) : std::string())
        << (c.align_round > 1 ? " round " + std::to_string(c.align_round) : std::string()) << " K "
        << format_double(c.radius) << ": " << c.pairs
        << " pairs cancelled, " << c.count.cones << " cones, ";
      if (c.count.ok)
        o << c.count.patches << " patches, d_max " << format_double(c.count.d_max);
      else
        o << "no layout (" << c.count.problem << ")";
      o << ", " << secs << " s" << (c.chosen ? "  <- kept" : "") << "\n";
    }
  }
  if (s.align_cones_deg > 0)
    o << "  cone alignment within " << format_double(s.align_cones_deg) << " degrees: "
      << s.align_found << " pairs found, " << s.align_kept << " kept (" << s.align_dependent
      << " already implied), " << s.align_solves << " solves, residual "
      << format_double(s.align_residual) << "\n";
  o << "  iso-lines: " << s.iso_edges << " boundary/feature edges, " << s.released_features
    << " feature edges released (" << s.released_features - s.released_isolated << " would fold, "
    << s.released_isolated << " of isolated creases shorter than one target edge), " << s.turned_boundary_edges
    << " boundary edges turned at cusps, " << s.cusps << " cusps left\n";
  o << "  cut: " << s.cut_edges << " edges in " << s.chains << " chains, " << s.wedges
    << " cut-mesh vertices\n";
  o << "  constraints: " << s.constraint_rows << " rows (" << s.dependent_rows
    << " dependent, removed), " << s.free_unknowns << " free unknowns\n";
  // Flip counts per solve: every component when there are few, else the sums.
  o << "  flips per solve:";
  if (s.flips_per_round.size() <= 4) {
    for (size_t c = 0; c < s.flips_per_round.size(); ++c) {
      o << (c ? " |" : "");
      for (int n : s.flips_per_round[c]) o << " " << n;
    }
  } else {
    size_t rounds = 0;
    for (const auto& r : s.flips_per_round) rounds = std::max(rounds, r.size());
    for (size_t i = 0; i < rounds; ++i) {
      int sum = 0;
      for (const auto& r : s.flips_per_round) sum += r.empty() ? 0 : r[std::min(i, r.size() - 1)];
      o << " " << sum;
    }
    o << " (sums over " << s.flips_per_round.size() << " components)";
  }
  o << "\n  flipped faces " << s.flips << "\n";
  o << "  exact dyadic output (grid " << format_double(s.grid) << "): " << s.exact_components
    << " of " << s.components << " components\n";
  o << "  seam residual " << format_double(s.seam_residual) << " (relative to UV extent "
    << format_double(s.uv_extent) << ": "
    << format_double(s.uv_extent > 0 ? s.seam_residual / s.uv_extent : 0) << ")"
    << ", boundary/feature misalignment " << format_double(s.boundary_misalignment) << "\n";
  o << "  time (wall / cpu seconds):";
  double total = 0, total_cpu = 0;
  for (const auto& st : s.seconds) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " %s %.3f/%.3f", st.stage.c_str(), st.wall, st.cpu);
    o << buf;
    total += st.wall;
    total_cpu += st.cpu;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, ", total %.3f/%.3f\n", total, total_cpu);
  o << buf;
  return o.str();
}

}  // namespace tmq
