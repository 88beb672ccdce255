// tmq-metrics: measurements of the pipeline's inputs and outputs.
// Each mode is a subcommand whose logic lives in its own library file
// (tools/metrics/<mode>_report.{h,cpp}); this file only parses options.
//   input   a seamless mesh before the pipeline (input_report.h)
//   tmesh   a T-mesh from tmq-trace / tmq-quantize (tmesh_report.h)
//   layout  one run's Table 1 row and guarantee checks (layout_report.h)
//   table   many runs in one table (table.h)
//   render  pictures: the layout or the T-mesh on the surface (picture.h, render.h)
//   image   pixel statistics of a PNG (image.h)
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/metrics/image.h"
#include "tools/metrics/input_report.h"
#include "tools/metrics/layout_report.h"
#include "tools/metrics/picture.h"
#include "tools/metrics/quad_quality.h"
#include "tools/metrics/render.h"
#include "tools/metrics/table.h"
#include "tools/metrics/tmesh_report.h"

namespace {

const char* kDescription =
    "tmq-metrics: measures the pipeline's inputs and outputs.\n"
    "Modes (subcommands):\n"
    "  input MESH.obj     is this seamless mesh usable?\n"
    "  tmesh FILE.tmesh   statistics and checks of a T-mesh (quantized or not)\n"
    "  layout LAYOUT      the paper's Table 1 for one run, and the guarantee checks\n"
    "  table RUN...       many runs in one Table-1 style table (text, Markdown, CSV, JSON)\n"
    "  render layout|tmesh  a PNG of the layout or the T-mesh on the surface\n"
    "  image FILE.png     size and pixel statistics of a picture";

const char* kFooter =
    "Examples:\n"
    "  tmq-metrics input model.obj\n"
    "  tmq-metrics input --json model.obj | jq .cones_by_valence\n"
    "  tmq-gen cube | tmq-metrics input -\n"
    "  tmq-gen cube | tmq-trace --alpha 15 - | tmq-metrics tmesh -\n"
    "  tmq-param plain.off -o m.obj && tmq-metrics input m.obj && tmq-trace m.obj ...\n"
    "  tmq-metrics layout run/layout run/quads.obj --stats run/trace.stats --stats run/quantize.stats\n"
    "  tmq-metrics table runs/*/ --format markdown\n"
    "  tmq-metrics render layout run/layout run/quads.obj -o layout.png --size 1600x1200\n"
    "  scripts/tmq-run model.obj --alpha 15 -o run     # the whole pipeline, metrics and pictures\n"
    "Exit codes (formats/FORMATS.md): 0 ok, 2 usage, 3 i/o, 4 parse, 5 topology,\n"
    "6 parametrization (not seamless, folds, unaligned boundary, missing UVs),\n"
    "7 a check failed (T-mesh: consistency or validity; layout: any guarantee check).";

const char* kLayoutFooter =
    "Prints the columns of the paper's Table 1 for one run: model, #faces, #cones, alpha, #traces,\n"
    "#arcs, #variables, #P, d_mean, d_max, MSJ_avg, t_MCG, t_ILP, then #quads and one line per\n"
    "guarantee check (pass / FAIL / skipped): consistency and validity of the quantized T-mesh, no\n"
    "T-junctions, node valences, singularities = the input's cones and corners, patches are disks\n"
    "(V - E + F), d recomputed from the input parametrization (the separatrices' polylines developed\n"
    "through the mesh's transitions) agrees with the layout's, d_max <= alpha, no inverted quad\n"
    "(every corner's scaled Jacobian > 0), quads cover every patch, the input's feature edges lie\n"
    "on layout arcs, and the quad mesh's own base complex (separatrices walked along edge lines from\n"
    "its irregular vertices, from the quads alone; skipped for inputs with features; at a layout cone\n"
    "of valence 1 tmq-embed's fold block, a vertex of 2 quads and one of 3 they share, counts as the\n"
    "cone with its one separatrix) has the layout's #P. Exit 7 when a check fails.\n"
    "Density (what makes #P large): the longest separatrix (arcs, cells), separatrices with more\n"
    "arcs than --long-separatrix, separatrices that cross one separatrix more than once (they wrap\n"
    "round a handle), the strips (chains of patches through opposite sides): longest, self-crossing.\n"
    "The T-mesh and input mesh are the ones the layout names (as given, or next to the layout\n"
    "file); times come from the tools' --stats output saved in files (--stats, repeatable):\n"
    "  tmq-trace --alpha 15 --stats m.obj -o m.tmesh 2> trace.stats\n"
    "  tmq-quantize solve --stats m.tmesh -o q.tmesh 2> quantize.stats\n"
    "  tmq-metrics layout --json layout quads.obj --stats trace.stats --stats quantize.stats";

const char* kRenderFooter =
    "Off-screen software rendering (no display needed) into an 8-bit RGB PNG. The view always\n"
    "frames the whole model. By default it looks at the model broadside (along its thinnest\n"
    "principal axis, slightly tilted); --view X,Y,Z (from the model towards the eye) or\n"
    "--azimuth/--elevation (degrees, around/above the up axis) choose it; --up (default 0,1,0)\n"
    "is the screen's top.\n"
    "  tmq-metrics render layout LAYOUT [QUADS.obj] -o layout.png   patches coloured, separatrices\n"
    "      dark, cones by valence (without a quad mesh: the input surface in grey)\n"
    "  tmq-metrics render tmesh T.tmesh [MESH.obj] -o tmesh.png     the T-mesh over the surface\n"
    "      (motorcycle arcs blue, boundary/feature arcs black, q = 0 arcs red, T-junctions yellow)";

struct ViewCli {
  std::string size = "1200x900", view, up, background = "#ffffff", title;
  std::optional<double> azimuth, elevation;
  int supersample = 3;
  double line_scale = 1;
  bool no_text = false;
};

void add_view_options(CLI::App* app, ViewCli& v) {
  app->add_option("--size", v.size, "image size WIDTHxHEIGHT in pixels (default 1200x900)");
  app->add_option("--view", v.view, "view direction X,Y,Z from the model towards the eye (default: broadside, automatic)");
  app->add_option("--up", v.up, "screen-up direction X,Y,Z (default 0,1,0)");
  app->add_option("--azimuth", v.azimuth, "view angle around the up axis in degrees (0 = from +z); with --elevation");
  app->add_option("--elevation", v.elevation, "view angle above the horizontal plane in degrees");
  app->add_option("--supersample", v.supersample, "anti-aliasing factor 1..8 (default 3)")->check(CLI::Range(1, 8));
  app->add_option("--background", v.background, "background colour #RRGGBB (default #ffffff)");
  app->add_option("--line-scale", v.line_scale, "scale curve widths and markers (default 1)")->check(CLI::PositiveNumber);
  app->add_option("--title", v.title, "first caption line (default: the file name)");
  app->add_flag("--no-text", v.no_text, "no caption and no legend");
}

tmq::RenderOptions render_options(const ViewCli& v) {
  tmq::RenderOptions ro;
  const size_t x = v.size.find('x');
  long long w = 0, h = 0;
  if (x == std::string::npos || !tmq::parse_int(v.size.substr(0, x), w) || !tmq::parse_int(v.size.substr(x + 1), h))
    throw tmq::UsageError("--size '" + v.size + "' must be WIDTHxHEIGHT, e.g. 1200x900");
  if (w < 16 || h < 16 || w > 16384 || h > 16384)
    throw tmq::UsageError("--size " + v.size + " out of range (16 .. 16384 pixels per side)");
  ro.view.width = static_cast<int>(w);
  ro.view.height = static_cast<int>(h);
  ro.view.auto_view = v.view.empty() && !v.azimuth && !v.elevation;
  if (!v.view.empty()) ro.view.view = tmq::parse_vector3(v.view, "--view");
  if (v.azimuth || v.elevation) {
    if (!v.view.empty()) throw tmq::UsageError("give either --view or --azimuth/--elevation, not both");
    ro.view.view = tmq::view_from_angles(v.azimuth.value_or(0), v.elevation.value_or(0));
  }
  if (!v.up.empty()) ro.view.up = tmq::parse_vector3(v.up, "--up");
  ro.supersample = v.supersample;
  ro.background = tmq::parse_colour(v.background);
  ro.line_scale = v.line_scale;
  ro.show_text = !v.no_text;
  return ro;
}

// The mesh a layout or T-mesh names (`named`, as written by the tool that made
// it): as given if it is a file, else next to `beside` if there is one there.
std::string named_mesh_file(const std::string& named, const std::string& beside) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(named, ec)) return named;
  const std::filesystem::path alt = std::filesystem::path(beside).parent_path() / named;
  return std::filesystem::is_regular_file(alt, ec) ? alt.string() : named;
}

std::string base_name(const std::string& p) {
  const size_t s = p.find_last_of('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}

const char* kInputFooter =
    "Prints counts, components with Euler characteristic and genus, boundary loops,\n"
    "feature edges (`l` lines), cones and boundary corners by valence (from the UV\n"
    "angle sums), the seam residual before and after sanitization, the sanitization\n"
    "grid and how far any UV moved, folded/degenerate UV triangles, and the boundary\n"
    "alignment; then a verdict. Defects are also printed on stderr as errors, and the\n"
    "exit code is that of the first one (6 for UV defects): 0 means the pipeline can\n"
    "use the file.\n"
    "Example: tmq-metrics input --json horse.obj";

}  // namespace

int main(int argc, char** argv) {
  return tmq::run_tool("tmq-metrics", [&]() -> int {
    CLI::App app{kDescription, "tmq-metrics"};
    app.footer(kFooter);
    app.set_version_flag("--version", tmq::version_string());
    app.require_subcommand(1);

    // --- input
    CLI::App* input = app.add_subcommand("input", "report on a seamless mesh (OBJ with v/vt; - = stdin)");
    input->footer(kInputFooter);
    std::string in_path, in_output = "-";
    bool in_json = false, in_no_weld = false;
    tmq::InputReportOptions in_opt;
    input->add_option("MESH", in_path, "seamless mesh: .obj (f v/vt), - for stdin")->required();
    input->add_flag("--json", in_json, "print the report as JSON");
    input->add_flag("--no-weld", in_no_weld, "do not merge vertices with exactly equal positions");
    input->add_flag("--allow-folds", in_opt.seamless.allow_folds,
                    "report folded/degenerate UV triangles without refusing the mesh");
    input->add_flag("--allow-unaligned-boundary", in_opt.seamless.allow_unaligned_boundary,
                    "report boundary/feature edges off the iso-lines without refusing");
    input->add_option("--seam-tolerance", in_opt.seamless.seam_tolerance,
                      "largest accepted seam residual, relative to the UV extent (default 1e-5)")
        ->check(CLI::PositiveNumber);
    input->add_option("--boundary-tolerance", in_opt.seamless.boundary_tolerance,
                      "largest accepted boundary misalignment, relative to the UV extent (default 1e-5)")
        ->check(CLI::PositiveNumber);
    input->add_option("-o,--output", in_output, "report file, - for stdout (default)");

    // --- tmesh
    CLI::App* tm = app.add_subcommand("tmesh", "statistics and checks of a T-mesh file (- = stdin)");
    tm->footer(
        "Reads the T-mesh with all invariant checks of its reader (exit 4 naming the line or element),\n"
        "prints nodes by kind, cones by valence, traces by kind and stop reason, arcs, patches, V - E + F;\n"
        "for a quantized T-mesh also the independent consistency check (opposite patch sides of equal\n"
        "q-sum) and validity check (no two cones/corners joined by zero-length arcs or collapsed\n"
        "patches), exit 7 if either fails.\n"
        "Example: tmq-trace --alpha 15 horse.obj | tmq-metrics tmesh --json -");
    std::string tm_path, tm_output = "-";
    bool tm_json = false;
    tm->add_option("TMESH", tm_path, "T-mesh file, - for stdin")->required();
    tm->add_flag("--json", tm_json, "print the report as JSON");
    tm->add_option("-o,--output", tm_output, "report file, - for stdout (default)");

    // --- layout
    CLI::App* lay = app.add_subcommand("layout", "Table 1 row and guarantee checks of one run's layout (tmq-embed)");
    lay->footer(kLayoutFooter);
    std::string lay_path, lay_output = "-";
    bool lay_json = false, lay_no_weld = false;
    tmq::LayoutReportOptions lay_opt;
    lay->add_option("LAYOUT", lay_path, "layout file written by tmq-embed")->required();
    lay->add_option("QUADS", lay_opt.quads, "the layout-aligned quad mesh (OBJ) for MSJ_avg and the inverted-quad check");
    lay->add_option("--tmesh", lay_opt.tmesh, "the quantized T-mesh (default: the one the layout names)");
    lay->add_option("--input", lay_opt.input, "the seamless input mesh (default: the one the layout names)");
    lay->add_option("--stats", lay_opt.stats, "a file holding a tool's --stats output (stderr); repeatable")
        ->check(CLI::ExistingFile);
    lay->add_option("--model", lay_opt.model, "model name in the table (default: the input's base name)");
    lay->add_flag("--json", lay_json, "print the report as JSON (the input of `tmq-metrics table`)");
    lay->add_flag("--no-weld", lay_no_weld, "do not merge input vertices with exactly equal positions");
    lay->add_option("--long-separatrix", lay_opt.long_separatrix_arcs,
                    "a separatrix with more arcs than this counts as long (default " +
                        std::to_string(tmq::kDefaultLongSeparatrixArcs) + ")")
        ->check(CLI::Range(1, 1000000));
    lay->add_option("-o,--output", lay_output, "report file, - for stdout (default)");

    // --- table
    CLI::App* tab = app.add_subcommand("table", "gather runs (layout --json reports) into one Table-1 style table");
    tab->footer(
        "Each RUN is a report of `tmq-metrics layout --json`, or a directory holding one as metrics.json\n"
        "(as scripts/tmq-run leaves it). Rows keep the order given. Formats: text (aligned, with units),\n"
        "markdown, csv (plain numbers, one header line; formats/FORMATS.md), json.\n"
        "Example: tmq-metrics table sweep/alpha-*/ --format csv -o sweep.csv");
    std::vector<std::string> tab_runs;
    std::string tab_format = "text", tab_output = "-";
    tab->add_option("RUN", tab_runs, "run reports or run directories")->required();
    tab->add_option("--format,-f", tab_format, "text (default), markdown, csv or json");
    tab->add_option("-o,--output", tab_output, "table file, - for stdout (default)");

    // --- render
    CLI::App* ren = app.add_subcommand("render", "render the layout or the T-mesh on the surface into a PNG");
    ren->footer(kRenderFooter);
    ren->require_subcommand(1);
    CLI::App* rl = ren->add_subcommand("layout", "the layout: patches coloured, separatrices dark, cones by valence");
    std::string rl_path, rl_quads, rl_input, rl_output;
    bool rl_quad_edges = false, rl_no_weld = false;
    ViewCli rl_view;
    rl->add_option("LAYOUT", rl_path, "layout file written by tmq-embed")->required();
    rl->add_option("QUADS", rl_quads, "the quad mesh (OBJ with g patch_<id> groups) to colour the patches");
    rl->add_option("--input", rl_input, "surface to draw without a quad mesh (default: the layout's input mesh)");
    rl->add_flag("--quad-edges", rl_quad_edges, "draw the quad mesh's edges");
    rl->add_flag("--no-weld", rl_no_weld, "do not merge input vertices with exactly equal positions");
    rl->add_option("-o,--output", rl_output, "PNG file (- for stdout)")->required();
    add_view_options(rl, rl_view);
    CLI::App* rt = ren->add_subcommand("tmesh", "the T-mesh over the surface (the paper's Figure 2)");
    std::string rt_path, rt_mesh, rt_output;
    bool rt_no_tj = false, rt_no_weld = false;
    ViewCli rt_view;
    rt->add_option("TMESH", rt_path, "T-mesh file (quantized or not)")->required();
    rt->add_option("MESH", rt_mesh, "the seamless mesh it was traced from (default: the T-mesh's input line)");
    rt->add_flag("--no-tjunctions", rt_no_tj, "do not mark T-junction nodes");
    rt->add_flag("--no-weld", rt_no_weld, "do not merge vertices with exactly equal positions");
    rt->add_option("-o,--output", rt_output, "PNG file (- for stdout)")->required();
    add_view_options(rt, rt_view);

    // --- image
    CLI::App* img = app.add_subcommand("image", "size and pixel statistics of a PNG (is the picture blank?)");
    img->footer(
        "Prints the size, the background (top-left pixel) colour, how many pixels differ from it, the\n"
        "number of distinct colours and the luminance mean and spread. Exit 8 with --min-coverage F\n"
        "when fewer than F (0..1) of the pixels differ from the background.\n"
        "Example: tmq-metrics image layout.png --min-coverage 0.1");
    std::string img_path;
    double img_min_cov = 0;
    img->add_option("PNG", img_path, "PNG file")->required();
    img->add_option("--min-coverage", img_min_cov, "fail (exit 8) below this non-background fraction")
        ->check(CLI::Range(0.0, 1.0));

    if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;

    if (input->parsed()) {
      in_opt.weld = !in_no_weld;
      const tmq::InputReport report = tmq::make_input_report(in_path, in_opt);
      tmq::write_text_atomically(in_output, [&](std::ostream& out) {
        if (in_json) tmq::write_input_report_json(out, report);
        else tmq::write_input_report_text(out, report);
      });
      for (const auto& d : report.defects)
        std::cerr << "tmq-metrics: error: " << report.file << ": " << d.message << "\n";
      return report.exit_code;
    }
    if (tm->parsed()) {
      const tmq::TMeshReport report = tmq::make_tmesh_report(tm_path);
      tmq::write_text_atomically(tm_output, [&](std::ostream& out) {
        if (tm_json) tmq::write_tmesh_report_json(out, report);
        else tmq::write_tmesh_report_text(out, report);
      });
      for (const auto& d : report.defects) std::cerr << "tmq-metrics: error: " << report.file << ": " << d << "\n";
      return report.exit_code;
    }
    if (lay->parsed()) {
      lay_opt.weld = !lay_no_weld;
      const tmq::LayoutReport report = tmq::make_layout_report(lay_path, lay_opt);
      tmq::write_text_atomically(lay_output, [&](std::ostream& out) {
        if (lay_json) tmq::write_layout_report_json(out, report);
        else tmq::write_layout_report_text(out, report);
      });
      for (const auto& c : report.checks)
        if (c.status == tmq::CheckStatus::fail)
          std::cerr << "tmq-metrics: error: " << report.file << ": check " << c.name << " failed: " << c.detail << "\n";
      return report.exit_code;
    }
    if (tab->parsed()) {
      const tmq::TableFormat format = tmq::parse_table_format(tab_format);
      std::vector<tmq::TableRow> rows;
      for (const std::string& r : tab_runs) rows.push_back(tmq::read_table_row(r));
      tmq::write_text_atomically(tab_output, [&](std::ostream& out) { tmq::write_table(out, rows, format); });
      return 0;
    }
    if (rl->parsed()) {
      const tmq::RenderOptions ro = render_options(rl_view);
      const tmq::Layout layout = tmq::read_layout(tmq::read_text_file(rl_path), rl_path);
      std::unique_ptr<tmq::PolygonMesh> quads;
      std::unique_ptr<tmq::TriMesh> surface;
      if (!rl_quads.empty()) quads = std::make_unique<tmq::PolygonMesh>(tmq::read_polygon_obj(tmq::read_text_file(rl_quads), rl_quads));
      else {
        const std::string in = rl_input.empty() ? named_mesh_file(layout.input, rl_path) : rl_input;
        tmq::MeshReadOptions mo;
        mo.weld = !rl_no_weld;
        surface = std::make_unique<tmq::TriMesh>(tmq::read_mesh_file(in, mo));
      }
      tmq::PictureOptions po;
      po.title = rl_view.title.empty() ? base_name(rl_path) : rl_view.title;
      po.quad_edges = rl_quad_edges;
      const tmq::Image image = tmq::render_scene(tmq::layout_scene(layout, quads.get(), surface.get(), po), ro);
      tmq::write_png_file(rl_output, image);
      return 0;
    }
    if (rt->parsed()) {
      const tmq::RenderOptions ro = render_options(rt_view);
      const tmq::TMesh t = tmq::read_tmesh(tmq::read_text_file(rt_path), rt_path);
      const std::string in = rt_mesh.empty() ? named_mesh_file(t.input, rt_path) : rt_mesh;
      if (in.empty() || in == "-")
        throw tmq::UsageError("the T-mesh was traced from stdin: give the seamless mesh as the second argument");
      tmq::MeshReadOptions mo;
      mo.weld = !rt_no_weld;
      tmq::SeamlessOptions so;
      so.allow_folds = true;
      so.allow_unaligned_boundary = true;
      so.keep_going = true;
      const tmq::SeamlessMesh mesh = tmq::make_seamless_mesh(tmq::read_mesh_file(in, mo), so);
      tmq::PictureOptions po;
      po.title = rt_view.title.empty() ? base_name(rt_path) : rt_view.title;
      po.tjunctions = !rt_no_tj;
      const tmq::Image image = tmq::render_scene(tmq::tmesh_scene(t, mesh, po), ro);
      tmq::write_png_file(rt_output, image);
      return 0;
    }
    if (img->parsed()) {
      const tmq::ImageStats st = tmq::image_stats(tmq::read_png_file(img_path));
      tmq::write_image_stats_text(std::cout, img_path, st);
      if (st.non_background_fraction < img_min_cov) {
        std::cerr << "tmq-metrics: error: " << img_path << ": only " << st.non_background_fraction
                  << " of the pixels differ from the background (--min-coverage " << img_min_cov << ")\n";
        return static_cast<int>(tmq::ExitCode::flawed_output);
      }
      return 0;
    }
    return 2;
  });
}
