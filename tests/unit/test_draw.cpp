#define BOOST_TEST_MODULE draw
#include <boost/test/unit_test.hpp>

#include "modopt/dock_loads.hpp"
#include "modopt/draw.hpp"
#include "modopt/subgroups.hpp"
#include "test_support.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace modopt;
using test::contains;
using test::data_path;
using test::run_cli;

namespace {

// The start tags "<name ...>" of an SVG text in order (attribute values never hold '>': draw_svg escapes it).
std::vector<std::string> tags(const std::string& svg, const std::string& name) {
  std::vector<std::string> out;
  const std::string open = "<" + name + " ";
  for (auto at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1))
    out.push_back(svg.substr(at, svg.find('>', at) - at + 1));
  return out;
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto begin = at + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

std::set<std::string> classes(const std::string& tag) {
  std::istringstream in(attribute(tag, "class"));
  std::set<std::string> out;
  for (std::string c; in >> c;) out.insert(c);
  return out;
}

std::vector<std::string> with_class(const std::vector<std::string>& all, const std::string& name) {
  std::vector<std::string> out;
  for (const auto& t : all)
    if (classes(t).count(name)) out.push_back(t);
  return out;
}

// The cage of each module, by data-index; fails the test unless each index 0..n-1 has exactly one.
std::vector<std::string> cages_by_index(const std::string& svg, int n) {
  const auto cages = with_class(tags(svg, "rect"), "module");
  BOOST_TEST(cages.size() == static_cast<std::size_t>(n));
  std::vector<std::string> by_index(n);
  for (const auto& c : cages) {
    const int i = std::stoi(attribute(c, "data-index"));
    BOOST_REQUIRE(i >= 0 && i < n);
    BOOST_TEST(by_index[i].empty(), "two cages for module " << i);
    by_index[i] = c;
  }
  return by_index;
}

// Parses the text with Python's XML parser (the one the ctest pipes `modopt draw` into).
bool well_formed(const std::string& svg) {
  const auto path = std::filesystem::temp_directory_path() / ("modopt-draw-" + std::to_string(getpid()) + ".svg");
  std::ofstream(path, std::ios::binary) << svg;
  const std::string cmd =
      "/usr/bin/python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' " + path.string();
  const int status = std::system(cmd.c_str());
  std::filesystem::remove(path);
  return status == 0;
}

Structure structure(const std::string& form) { return Structure(load_form(form), ModuleParams{}); }

const char* kForms[] = {"forms/fig9-1.json", "rect:2x5", "corner:3", "forms/t-10.txt", "line:1", "ring:5", "square:6"};

std::string form_source(const char* form) { return contains(form, ":") ? form : data_path(form); }

// Configurations that exercise both orientations: all 0, all 1, alternating, and a few others.
std::vector<Config> configurations(int n) {
  std::vector<Config> out{Config(n, 0), Config(n, 1), Config(n), Config(n)};
  for (int i = 0; i < n; ++i) out[2][i] = i % 2, out[3][i] = (i * 7 + 3) % 5 < 2;
  out.push_back(config_from_index((std::uint64_t{1} << std::min(n, 62)) / 3, n));
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(one_cage_per_module_marked_with_its_orientation) {
  for (const char* form : kForms) {
    const Structure s = structure(form_source(form));
    for (const Config& k : configurations(s.size())) {
      BOOST_TEST_CONTEXT(form << " " << to_string(k)) {
        const std::string svg = draw_svg(s, &k, {});
        const auto cages = cages_by_index(svg, s.size());
        const auto planes = with_class(tags(svg, "path"), "force-plane");
        BOOST_TEST(planes.size() == static_cast<std::size_t>(s.size()));
        for (int i = 0; i < s.size(); ++i) {
          BOOST_TEST(classes(cages[i]).count("perpendicular") == k[i]);
          BOOST_TEST(classes(cages[i]).count("parallel") == 1u - k[i]);
        }
        for (const auto& p : planes) {
          const int i = std::stoi(attribute(p, "data-index"));
          BOOST_TEST(classes(p).count(k[i] ? "along-x" : "along-y") == 1u, "module " << i);
        }
        BOOST_TEST(contains(svg, "<title>form " + s.form().name + ", configuration " + to_string(k) + "</title>"));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(without_a_configuration_no_force_planes) {
  const Structure s = structure(data_path("forms/fig9-1.json"));
  const std::string svg = draw_svg(s, nullptr, {});
  for (const auto& cage : cages_by_index(svg, s.size())) BOOST_TEST(attribute(cage, "class") == "module");
  BOOST_TEST(with_class(tags(svg, "path"), "force-plane").empty());
  BOOST_TEST(contains(svg, "force planes not drawn"));
  BOOST_TEST(with_class(tags(svg, "path"), "axis").size() == 2u);
}

BOOST_AUTO_TEST_CASE(axes_can_be_left_out_and_the_canvas_then_hugs_the_structure) {
  for (const char* form : {"line:1", "line:20", "rect:20x1", "forms/fig9-1.json"}) {
    BOOST_TEST_CONTEXT(form) {
      const Structure s = structure(form_source(form));
      DrawOptions options;
      options.show_axes = false;
      const std::string without = draw_svg(s, nullptr, options), with = draw_svg(s, nullptr, {});
      BOOST_TEST(with_class(tags(without, "path"), "axis").empty());
      BOOST_TEST(!contains(without, "axis-label"));
      BOOST_TEST(!contains(without, "class=\"com\""));
      // The cages' bounding box (an independent measure) plus 12 px padding on each side, unless
      // the heading is wider than that; with the axes the margin is one cage side (48 px).
      const double inset = 0.015 * options.cage_px;
      const auto extent = [&](const std::string& svg) {
        double left = 1e9, right = -1e9, x0, y0, width, height;
        for (const auto& cage : with_class(tags(svg, "rect"), "module")) {
          left = std::min(left, std::stod(attribute(cage, "x")) - inset);
          right = std::max(right, std::stod(attribute(cage, "x")) + std::stod(attribute(cage, "width")) + inset);
        }
        std::istringstream(attribute(tags(svg, "svg").at(0), "viewBox")) >> x0 >> y0 >> width >> height;
        return std::array<double, 3>{left, right, width};
      };
      const auto [left, right, width] = extent(without);
      BOOST_TEST(left == 12.0, boost::test_tools::tolerance(1e-3));
      BOOST_TEST(width >= right + 12.0 - 0.01);
      if (right - left > 600) BOOST_TEST(width == right + 12.0, boost::test_tools::tolerance(1e-3));
      BOOST_TEST(extent(with)[0] == 48.0, boost::test_tools::tolerance(1e-3));
    }
  }
}

// A payload at a position_m can move the centre of mass off the modules' cells: the axes and the
// centre of mass stay on the canvas (tester E2: the marker at x = 517 of a 326 px canvas).
BOOST_AUTO_TEST_CASE(the_centre_of_mass_off_the_cells_is_on_the_canvas) {
  for (const char* payload :
       {R"([{"mass_kg": 2.0, "position_m": [1.0, 0, 0]}])", R"([{"mass_kg": 0.5, "position_m": [-0.5, 0.4, 0]}])"}) {
    BOOST_TEST_CONTEXT(payload) {
      const Structure s(load_form("rect:2x3"), ModuleParams{}, load_payload(payload));
      DrawOptions options;
      options.show_subgroups = true;
      const std::string svg = draw_svg(s, nullptr, options);
      double x0, y0, width, height;
      std::istringstream(attribute(tags(svg, "svg").at(0), "viewBox")) >> x0 >> y0 >> width >> height;
      const std::string com = tags(svg, "circle").at(0);
      BOOST_REQUIRE(attribute(com, "class") == "com");
      const double cx = std::stod(attribute(com, "cx")), cy = std::stod(attribute(com, "cy"));
      const double axis = 0.9 * options.cage_px;  // the arrows' length from the centre of mass
      BOOST_TEST(cx - axis >= 0);
      BOOST_TEST(cx + axis <= width);
      BOOST_TEST(cy - axis >= 0);
      BOOST_TEST(cy + axis <= height);
    }
  }
}

BOOST_AUTO_TEST_CASE(subgroups_colour_the_cages_and_fill_the_legend) {
  for (const char* form : {"forms/fig9-1.json", "rect:2x5", "forms/cross-12.txt", "square:6", "square:16"}) {
    BOOST_TEST_CONTEXT(form) {
      const Structure s = structure(form_source(form));
      const Subgroups groups = create_subgroups(s.form());
      DrawOptions options;
      options.show_subgroups = true;
      const std::string svg = draw_svg(s, nullptr, options);
      // Legend: one item per subgroup in search order, naming its modules as `modopt subgroups` does.
      std::vector<std::string> fill(groups.size());
      std::size_t items = 0;
      for (auto at = svg.find("<g class=\"legend-item\""); at != std::string::npos;
           at = svg.find("<g class=\"legend-item\"", at + 1), ++items) {
        const std::string item = svg.substr(at, svg.find("</g>", at) - at);
        const std::size_t g = std::stoul(attribute(item, "data-subgroup"));
        BOOST_REQUIRE(g < groups.size());
        fill[g] = attribute(tags(item, "rect").at(0), "fill");
        std::string label = std::to_string(g + 1) + ". G" + std::to_string(groups.size() - g) + " (" +
                            std::to_string(groups[g].size()) + "):";
        for (int i : groups[g]) label += ' ' + std::to_string(i);
        BOOST_TEST(contains(item, ">" + label + "</text>"), item);
      }
      BOOST_TEST(items == groups.size());
      BOOST_TEST(std::set<std::string>(fill.begin(), fill.end()).size() == groups.size(), "colours are distinct");
      const auto cages = cages_by_index(svg, s.size());
      for (std::size_t g = 0; g < groups.size(); ++g)
        for (int i : groups[g]) {
          BOOST_TEST(attribute(cages[i], "data-subgroup") == std::to_string(g), "module " << i);
          BOOST_TEST(attribute(cages[i], "fill") == fill[g], "module " << i);
        }
    }
  }
}

BOOST_AUTO_TEST_CASE(the_view_box_holds_every_cage_and_swatch) {
  for (const char* form : {"line:1", "line:20", "rect:20x1", "forms/fig9-1.json", "square:64"})
    for (double cage_px : {kMinCagePx, 48.0, kMaxCagePx}) {
      BOOST_TEST_CONTEXT(form << " at " << cage_px << " px") {
        const Structure s = structure(form_source(form));
        const Config k(s.size(), 1);
        DrawOptions options;
        options.show_subgroups = true;
        options.cage_px = cage_px;
        const std::string svg = draw_svg(s, &k, options);
        const std::string svg_tag = tags(svg, "svg").at(0);
        double x0, y0, width, height;
        std::istringstream(attribute(svg_tag, "viewBox")) >> x0 >> y0 >> width >> height;
        BOOST_TEST((x0 == 0 && y0 == 0 && width > 0 && height > 0));
        for (const auto& r : tags(svg, "rect")) {
          if (classes(r).count("background")) continue;
          const double x = std::stod(attribute(r, "x")), y = std::stod(attribute(r, "y"));
          BOOST_TEST((x >= 0 && y >= 0 && x + std::stod(attribute(r, "width")) <= width &&
                      y + std::stod(attribute(r, "height")) <= height),
                     r);
        }
      }
    }
}

BOOST_AUTO_TEST_CASE(well_formed_even_for_names_with_markup_or_bad_bytes) {
  Form form = form_from_spec("corner:3");
  form.name = "a<b & \"c\" 'd' \xc3\xa9 \xff\x01 \xed\xa0\x80 \xef\xbf\xbe";
  const Structure s(form, ModuleParams{});
  const Config k{0, 1, 1};
  DrawOptions options;
  options.show_subgroups = true;
  const std::string svg = draw_svg(s, &k, options);
  BOOST_TEST(contains(svg, ">a&lt;b &amp; &quot;c&quot; &apos;d&apos; \xc3\xa9 ?? ??? ??\?</text>"));
  BOOST_TEST(well_formed(svg));
  for (const char* f : kForms) BOOST_TEST(well_formed(draw_svg(structure(form_source(f)), nullptr, options)), f);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused) {
  const Structure s = structure("corner:3");
  const Config short_k{0, 1}, bad_bit{0, 2, 1}, k{0, 1, 1};
  BOOST_CHECK_THROW(draw_svg(s, &short_k, {}), std::invalid_argument);
  BOOST_CHECK_THROW(draw_svg(s, &bad_bit, {}), std::invalid_argument);
  for (double cage_px : {0.0, kMinCagePx / 2, kMaxCagePx * 2, std::nan("")}) {
    DrawOptions options;
    options.cage_px = cage_px;
    BOOST_CHECK_THROW(draw_svg(s, &k, options), std::invalid_argument);
  }
}

BOOST_AUTO_TEST_CASE(cli_prints_the_library_drawing) {
  const Structure s = structure("rect:2x5");
  const Config k = parse_config("0110011001", s.size());
  DrawOptions options;
  options.show_subgroups = true;
  const auto r = run_cli("draw --form rect:2x5 --config 0110011001 --subgroups");
  BOOST_TEST(r.exit_code == 0);
  BOOST_TEST(r.out == draw_svg(s, &k, options));
  const auto json = run_cli("draw --form rect:2x5 --config 0110011001 --subgroups --json");
  BOOST_TEST(json.exit_code == 0);
  BOOST_TEST(nlohmann::json::parse(json.out)["svg"].get<std::string>() == r.out);
  const auto help = run_cli("draw --help");
  BOOST_TEST(contains(help.out, "--form"));
  BOOST_TEST(contains(help.out, "without it no force planes are drawn"));
}

BOOST_AUTO_TEST_CASE(cli_refuses_an_existing_out_file_unless_overwrite) {
  const auto path = std::filesystem::temp_directory_path() / ("modopt-draw-out-" + std::to_string(getpid()) + ".svg");
  std::ofstream(path) << "keep";
  const auto read = [&]() {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto refused = run_cli("draw --form rect:2x2 --out " + path.string());
  BOOST_TEST(refused.exit_code != 0);
  BOOST_TEST(contains(refused.out, "exists: pass --overwrite to replace it"), refused.out);
  BOOST_TEST(read() == "keep");
  const auto replaced = run_cli("draw --form rect:2x2 --out " + path.string() + " --overwrite");
  BOOST_TEST(replaced.exit_code == 0, replaced.out);
  BOOST_TEST(replaced.out.empty());
  BOOST_TEST(read() == draw_svg(structure("rect:2x2"), nullptr, {}));
  std::filesystem::remove(path);
  const auto fresh = run_cli("draw --form rect:2x2 --out " + path.string());
  BOOST_TEST(fresh.exit_code == 0, fresh.out);
  BOOST_TEST(std::filesystem::file_size(path) > 0u);
  std::filesystem::remove(path);
}

BOOST_AUTO_TEST_CASE(cli_reports_bad_input_and_write_errors) {
  const std::pair<const char*, const char*> cases[] = {
      {"draw --form rect:2x2 --config 01", "has 2 bits"},
      {"draw --form rect:2x2 --config ''", "has 0 bits"},
      {"draw --form rect:2x2 --cage-px 4", "--cage-px"},
      {"draw --form rect:2x2 --out /nonexistent-dir/x.svg", "cannot write '/nonexistent-dir/x.svg'"},
      {"draw --form rect:2x2 --out /dev/full --overwrite", "output file '/dev/full' is a device, not a regular file"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_cli(args);
    BOOST_TEST(r.exit_code != 0, args);
    BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
  }
  BOOST_TEST(run_cli("draw --form rect:2x2 >/dev/full").exit_code != 0);  // stdout cannot take the picture
  // A file size limit stands in for a full disk: exit 3, and no file is left behind.
  const std::string out = modopt::test::scratch_path("cut.svg");
  std::remove(out.c_str());
  const auto cut =
      modopt::test::run_shell("ulimit -f 0; trap \"\" XFSZ; \"$MODOPT\" draw --form square:8 --out " + out);
  BOOST_TEST(cut.exit_code == 3, cut.out);
  BOOST_TEST(contains(cut.out, "failed (nothing was replaced)"), cut.out);
  BOOST_TEST(!std::filesystem::exists(out));
}

// Each dock on the edge its two cages share, coloured by its utilisation, the worst ringed.
BOOST_AUTO_TEST_CASE(docks_are_coloured_by_utilisation_and_the_worst_is_ringed) {
  const Structure s = structure("square:3");
  const std::vector<Dock> docks = docks_of(s);
  DrawOptions options;
  for (std::size_t e = 0; e < docks.size(); ++e) options.dock_utilisation.push_back(0.1 * static_cast<double>(e % 7));
  options.dock_utilisation[5] = 1.4;  // beyond opening: red, and the worst
  options.dock_utilisation[2] = 0.0;
  const std::string svg = draw_svg(s, nullptr, options);
  const auto lines = with_class(tags(svg, "line"), "dock");
  BOOST_REQUIRE(lines.size() == docks.size());
  const double c = options.cage_px;
  for (const auto& line : lines) {
    const int e = std::stoi(attribute(line, "data-dock"));
    BOOST_TEST(std::stod(attribute(line, "data-utilisation")) == options.dock_utilisation[e],
               boost::test_tools::tolerance(1e-5));
    BOOST_TEST((classes(line).count("worst") == 1u) == (e == 5));
    // The segment is c·0.6 long and perpendicular to the line between the two cage centres.
    const double dx = std::stod(attribute(line, "x2")) - std::stod(attribute(line, "x1"));
    const double dy = std::stod(attribute(line, "y2")) - std::stod(attribute(line, "y1"));
    BOOST_TEST(std::hypot(dx, dy) == 0.6 * c, boost::test_tools::tolerance(0.02));
    const Eigen::Vector3d between = s.positions()[docks[e].second] - s.positions()[docks[e].first];
    BOOST_TEST(std::abs(dx * between.x() - dy * between.y()) < 1e-9);  // SVG y points down
  }
  BOOST_TEST(attribute(with_class(tags(svg, "line"), "worst").at(0), "stroke") == "#d72828");  // red at ≥ 1
  BOOST_TEST(attribute(lines.at(2), "stroke") == "#28b428");                                   // green at 0
  BOOST_TEST(with_class(tags(svg, "circle"), "worst-dock").size() == 1u);
  BOOST_TEST(
      contains(svg, "worst " + std::to_string(docks[5].first) + "-" + std::to_string(docks[5].second) + ": 1.4"));
  options.dock_utilisation.pop_back();
  BOOST_CHECK_THROW(draw_svg(s, nullptr, options), std::invalid_argument);
  options.dock_utilisation.push_back(std::nan(""));
  BOOST_CHECK_THROW(draw_svg(s, nullptr, options), std::invalid_argument);
}

// `draw --loads` colours the docks by the peaks that `modopt loads` reports for the same flight.
BOOST_AUTO_TEST_CASE(cli_draws_the_peaks_of_modopt_loads) {
  const auto loads = run_cli("loads --form rect:2x3 --config 010110 --trajectory lissajous:1 --json");
  BOOST_REQUIRE(loads.exit_code == 0);
  const auto peaks = nlohmann::json::parse(loads.out)["docks"];
  const auto r = run_cli("draw --form rect:2x3 --config 010110 --loads lissajous:1");
  BOOST_REQUIRE(r.exit_code == 0);
  const auto lines = with_class(tags(r.out, "line"), "dock");
  BOOST_REQUIRE(lines.size() == peaks.size());
  int worst = -1;
  for (const auto& line : lines) {
    const int e = std::stoi(attribute(line, "data-dock"));
    BOOST_TEST(std::stod(attribute(line, "data-utilisation")) == peaks[e]["peak_utilisation"].get<double>(),
               boost::test_tools::tolerance(1e-5));
    if (classes(line).count("worst")) worst = e;
  }
  BOOST_TEST(worst == nlohmann::json::parse(loads.out)["worst_dock"].get<int>());
  BOOST_TEST(contains(run_cli("draw --form rect:2x3 --loads lissajous:1").out, "--loads needs --config"));
}

namespace {

// Two masses, one at a cell and one by position: S leaves the cell centroid in x and y.
const std::string kPayload =
    R"([{"mass_kg": 0.02, "cell": [1, 0]}, {"mass_kg": 0.01, "position_m": [0.05, -0.02, 0]}])";

// The centre of the cage of module i less the centre-of-mass marker, in cages (+y up).
Eigen::Vector2d cage_from_marker(const std::string& svg, int n, int i, double cage_px) {
  const std::string cage = cages_by_index(svg, n)[i];
  const std::string marker = with_class(tags(svg, "circle"), "com").at(0);
  const double x = std::stod(attribute(cage, "x")) + std::stod(attribute(cage, "width")) / 2,
               y = std::stod(attribute(cage, "y")) + std::stod(attribute(cage, "height")) / 2;
  return Eigen::Vector2d(x - std::stod(attribute(marker, "cx")), std::stod(attribute(marker, "cy")) - y) / cage_px;
}

}  // namespace

// `draw --payload` draws the loaded structure: S (the marker and the axes) at the centre of mass of
// modules and payload, and the subgroups about it.
BOOST_AUTO_TEST_CASE(cli_draws_the_centre_of_mass_that_a_payload_moves) {
  const Structure unloaded = structure("rect:2x3"),
                  loaded(load_form("rect:2x3"), ModuleParams{}, load_payload(kPayload));
  const Config k = parse_config("001100", 6);
  DrawOptions options;
  options.show_subgroups = true;
  const auto r = run_cli("draw --form rect:2x3 --config 001100 --subgroups --payload '" + kPayload + "'");
  BOOST_REQUIRE(r.exit_code == 0);
  BOOST_TEST(r.out == draw_svg(loaded, &k, options));
  BOOST_TEST(r.out != draw_svg(unloaded, &k, options));
  // Independently: the modules' centroid moved by Σ m_j p_j / M, p_j from the centroid of the cells.
  const ModuleParams m;
  const double a = m.spacing_m, mass = 6 * m.mass_kg + 0.03;
  const Eigen::Vector2d centroid(1, 0.5),
      shift = (0.02 * a * (Eigen::Vector2d(1, 0) - centroid) + 0.01 * Eigen::Vector2d(0.05, -0.02)) / mass;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector2d cell(loaded.form().cells[i].col, loaded.form().cells[i].row);
    const Eigen::Vector2d expected = cell - centroid - shift / a;
    BOOST_TEST((cage_from_marker(r.out, 6, i, options.cage_px) - expected).norm() < 0.01, "module " << i);
  }
}

// `draw --loads --payload` flies the loaded structure, as `loads --payload` does, and a payload the
// flight cannot carry is its negative outcome.
BOOST_AUTO_TEST_CASE(cli_draw_loads_flies_the_payload) {
  const std::string flight = "--form rect:2x3 --config 001100 --payload '" + kPayload + "'";
  const auto loads = run_cli("loads " + flight + " --trajectory lissajous:1 --json");
  BOOST_REQUIRE(loads.exit_code == 0);
  const auto peaks = nlohmann::json::parse(loads.out)["docks"];
  const auto bare = run_cli("loads --form rect:2x3 --config 001100 --trajectory lissajous:1 --json");
  const auto unloaded = nlohmann::json::parse(bare.out)["docks"];
  const auto r = run_cli("draw " + flight + " --loads lissajous:1");
  BOOST_REQUIRE(r.exit_code == 0);
  const auto lines = with_class(tags(r.out, "line"), "dock");
  BOOST_REQUIRE(lines.size() == peaks.size());
  double moved = 0;  // how far the payload moves the peaks: the comparison has teeth
  for (const auto& line : lines) {
    const int e = std::stoi(attribute(line, "data-dock"));
    BOOST_TEST(std::stod(attribute(line, "data-utilisation")) == peaks[e]["peak_utilisation"].get<double>(),
               boost::test_tools::tolerance(1e-5));
    moved = std::max(
        moved, std::abs(peaks[e]["peak_utilisation"].get<double>() - unloaded[e]["peak_utilisation"].get<double>()));
  }
  BOOST_TEST(moved > 1e-3);
  // 0.3 kg at a corner: hover alone needs more than the rotors give.
  const std::string heavy = "--form rect:2x3 --config 001100 --payload '[{\"mass_kg\": 0.3, \"cell\": [0, 0]}]'";
  BOOST_TEST(run_cli("loads " + heavy + " --trajectory lissajous:1").exit_code == 1);
  const auto refused = run_cli("draw " + heavy + " --loads lissajous:1 > /dev/null");
  BOOST_TEST(refused.exit_code == 1, refused.out);
  BOOST_TEST(contains(refused.out, "the flight along lissajous stopped at t = 0 s"), refused.out);
}

// `design --svg` draws its best design as it flew, with the payload.
BOOST_AUTO_TEST_CASE(design_draws_the_best_with_its_payload) {
  const std::string task =
      "design --modules 3 --method exact --trajectory hover:1 --threads 1 --payload "
      "'[{\"mass_kg\": 0.02, \"cell\": [0, 0]}]'";
  const auto json = run_cli(task + " --json");
  BOOST_REQUIRE(json.exit_code == 0);
  const auto best = nlohmann::json::parse(json.out)["best"];
  Form f;
  for (const auto& c : best["cells"]) f.cells.push_back({c[0].get<int>(), c[1].get<int>()});
  f.name = "candidate-" + std::to_string(best["form_index"].get<int>());
  const Structure s(f, ModuleParams{}, load_payload(R"([{"mass_kg": 0.02, "cell": [0, 0]}])"));
  const Config k = parse_config(best["bits"].get<std::string>(), 3);
  const auto svg = run_cli(task + " --svg");
  BOOST_REQUIRE(svg.exit_code == 0);
  BOOST_TEST(svg.out == draw_svg(s, &k));
  BOOST_TEST(svg.out != draw_svg(Structure(f, ModuleParams{}), &k));
}
