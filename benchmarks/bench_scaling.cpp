// bench_scaling: exhaustive search through the modopt binary, on R MPI ranks × T threads for each
// layout "RxT" of a suite run: wall time, configurations per second, parallel efficiency against
// the run's 1x1 layout (end to end, mpiexec's launch included, and of the search alone, as rank 0
// times it), peak memory, and whether the rows equal those of the run's first layout (wall time
// aside). A task ending in .csv is a wrench set, anything else a trajectory.
// OUT_partition.csv: what static splits would have given, from the per-row costs of each run's
// 1x1 layout: the busiest of W workers against the mean, for contiguous blocks and for rows
// dealt round robin. OUT_projection.csv projects exhaustive search to larger n and more cores
// from the cost per configuration measured here and rank 0's measured cost per row
// (docs/benchmarks.md states the assumptions). SIGINT and SIGTERM reach the running modopt or
// mpiexec too (study/child_process.hpp), and the scratch directory of results files is removed
// however the study ends.
#include "study/app.hpp"
#include "study/child_process.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/results_file.hpp"
#include "modopt/text_input.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace {

using namespace modopt;
namespace fs = std::filesystem;

struct Layout {
  int ranks = 1, threads = 1;
  int workers() const { return ranks * threads; }
  std::string text() const { return std::to_string(ranks) + "x" + std::to_string(threads); }
};

Layout parse_layout(const std::string& text, const std::string& where) {
  Layout l;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &l.ranks, &x, &l.threads, &rest) != 3 || x != 'x' || l.ranks < 1 ||
      l.threads < 1)
    throw std::invalid_argument(where + ": layout '" + text + "' is not RANKSxTHREADS");
  return l;
}

// What a projection needs from one measured run.
struct Measured {
  int n = 0;
  double seconds_each = 0;  // wall × workers per configuration, at the layout with fewest workers
  double efficiency = NAN;  // the lowest over layouts of more than one worker
  // Both from each layout's least wall over the repeats: on a shared machine the least
  // disturbed run is the best estimate, and one disturbed 1x1 would make efficiencies exceed 1.
  double row_bytes = 0;
};

std::vector<std::string> command(const Layout& l, const std::vector<std::string>& search) {
  std::vector<std::string> argv;
  if (l.ranks > 1) {
    if (std::string(MODOPT_MPIEXEC).empty()) throw std::invalid_argument("this build has no MPI: layout " + l.text());
    argv = {MODOPT_MPIEXEC, "-n", std::to_string(l.ranks)};
    if (l.ranks > static_cast<int>(std::thread::hardware_concurrency())) argv.push_back("--oversubscribe");
  }
  argv.push_back(MODOPT_CLI);
  argv.insert(argv.end(), search.begin(), search.end());
  argv.insert(argv.end(), {"--threads", std::to_string(l.threads)});
  return argv;
}

// A results file's stamp, blank and column-header lines, which carry no row.
bool is_header_line(const std::string& line) { return line.empty() || line[0] == '#' || line.rfind("bits,", 0) == 0; }

// The wall_time_s column of a results file.
std::vector<double> row_seconds(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> seconds;
  for (std::string line; std::getline(in, line);)
    if (!is_header_line(line)) seconds.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  return seconds;
}

// The busiest worker's load over the mean when row j goes to worker owner(j).
template <typename Owner>
double imbalance(const std::vector<double>& seconds, int workers, Owner owner) {
  std::vector<double> load(static_cast<std::size_t>(workers), 0.0);
  double sum = 0;
  for (std::size_t j = 0; j < seconds.size(); ++j) load[owner(j)] += seconds[j], sum += seconds[j];
  return *std::max_element(load.begin(), load.end()) / (sum / workers);
}

void write_partitions(study::CsvWriter& csv, const std::string& run, const std::string& form,
                      const std::string& results, const std::vector<int>& worker_counts) {
  const std::vector<double> seconds = row_seconds(results);
  const std::size_t m = seconds.size();
  for (int w : worker_counts) {
    const std::size_t workers = static_cast<std::size_t>(w);
    csv.row({run, form, study::cell(w), "contiguous",
             study::cell(imbalance(seconds, w, [&](std::size_t j) { return j * workers / m; }))});
    csv.row({run, form, study::cell(w), "interleaved",
             study::cell(imbalance(seconds, w, [&](std::size_t j) { return j % workers; }))});
  }
}

// The rows of a results file as written, without the stamp and wall_time_s (the last column), as
// a count and an FNV-1a digest: the study holds no rows, because a child's peak memory
// (ru_maxrss) counts the pages it shared with the study when it was forked.
struct RowsDigest {
  std::size_t rows = 0;
  std::uint64_t hash = 14695981039346656037ULL;
  bool operator==(const RowsDigest& o) const { return rows == o.rows && hash == o.hash; }
};

RowsDigest digest_rows(const std::string& path) {
  std::ifstream in(path);
  RowsDigest d;
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (header) {
      header = is_header_line(line);
      if (header) continue;
    }
    for (char c : line.substr(0, line.rfind(','))) d.hash = (d.hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    d.hash = (d.hash ^ '\n') * 1099511628211ULL;
    ++d.rows;
  }
  return d;
}

double mean_row_bytes(const std::string& path, std::size_t rows) {
  std::ifstream in(path);
  std::size_t header = 0;
  for (std::string line; std::getline(in, line) && is_header_line(line);) header += line.size() + 1;
  return rows ? static_cast<double>(fs::file_size(path) - header) / rows : 0;
}

// The emitter's work per row on rank 0, which no thread count shares: format the row and write it
// to the results file (one write each, so a kill loses nothing). Decoding rows from their
// messages runs on the coordinator's thread; accounting and the engine's hand-off come on top.
double rank0_seconds_per_row(const std::string& results, const std::string& scratch, int repeats) {
  std::vector<search::Row> sample;
  std::ifstream in(results);
  for (std::string line; std::getline(in, line) && sample.size() < 1000;)
    if (!is_header_line(line)) sample.push_back(search::parse_row(line));
  if (sample.empty()) return NAN;
  search::ResultsWriter writer(scratch, {{{"study", "bench_scaling rank 0 rows"}}}, false, true);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) writer.write(sample[i % sample.size()]);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::remove(scratch);
  return seconds / repeats;
}

// The scratch directory OUT.runs, removed when the study ends, by an error or a signal too.
struct Scratch {
  fs::path dir;
  explicit Scratch(fs::path d) : dir(std::move(d)) { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

// c(n) = a + b n through the measured runs (a constant from one n), the least-squares line, never
// below the cheapest measured cost (a falling line would reach zero).
double cost_at(const std::vector<Measured>& m, int n) {
  double sn = 0, sc = 0, snn = 0, snc = 0, cheapest = INFINITY;
  for (const auto& x : m) {
    sn += x.n, sc += x.seconds_each, snn += 1.0 * x.n * x.n, snc += x.n * x.seconds_each;
    cheapest = std::min(cheapest, x.seconds_each);
  }
  const double k = static_cast<double>(m.size()), det = k * snn - sn * sn;
  if (std::abs(det) < 1e-9) return sc / k;
  const double b = (k * snc - sn * sc) / det;
  return std::max(cheapest, (sc - b * sn) / k + b * n);
}

void project(const study::StudyContext& ctx, const std::vector<Measured>& measured, double row_cost) {
  const auto& p = ctx.suite.at("projection");
  const std::string where = ctx.suite.path + " (projection)";
  double efficiency = 1;
  for (const auto& m : measured)
    if (!std::isnan(m.efficiency)) efficiency = std::min(efficiency, m.efficiency);
  const double row_bytes =
      std::max_element(measured.begin(), measured.end(), [](auto& a, auto& b) { return a.n < b.n; })->row_bytes;
  study::CsvWriter csv(study::companion_csv(ctx.out, "_projection"), ctx.suite,
                       {"n", "cores", "configurations", "seconds_each", "efficiency", "wall_s", "bound_by",
                        "rank0_rows_per_s", "rank0_seconds_per_row", "rank0_busy", "results_file_gb"});
  for (int n : study::counts_in(p, "n", where))
    for (int cores : study::counts_in(p, "cores", where)) {
      const double configurations = std::ldexp(1.0, n), each = cost_at(measured, n);
      const double by_workers = configurations * each / (cores * efficiency), by_rank0 = configurations * row_cost;
      const double wall = std::max(by_workers, by_rank0);
      csv.row({study::cell(n), study::cell(cores), study::cell(configurations), study::cell(each),
               study::cell(efficiency), study::cell(wall), by_workers >= by_rank0 ? "workers" : "rank 0",
               study::cell(configurations / wall), study::cell(row_cost), study::cell(configurations / wall * row_cost),
               study::cell(configurations * row_bytes / 1e9)});
    }
}

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto runs = study::runs_of(suite, {"layouts", "method", "repeats"});
  // A run may repeat itself more or less often than the suite says ("repeats" in the run).
  const int suite_repeats = suite.count("repeats");
  auto repeats_of = [&](const study::Run& r) {
    return r.entry.contains("repeats") ? study::counts_in({{"repeats", {r.entry["repeats"]}}}, "repeats", r.where)[0]
                                       : suite_repeats;
  };
  study::check_keys(suite.at("projection"), {"n", "cores", "runs"}, suite.path + " (projection)");
  const auto projected = study::strings_in(suite.at("projection"), "runs", suite.path + " (projection)");
  long total = 0, done = 0;  // also checks every layout before the CSV is created
  for (const auto& r : runs) {
    const auto layouts = study::strings_in(r.entry, "layouts", r.where);
    for (std::size_t li = 0; li < layouts.size(); ++li) {
      if (parse_layout(layouts[li], r.where).workers() == 1 && li > 0)
        throw std::invalid_argument(r.where + ": a one-worker layout is the efficiency reference and must come first");
      total += static_cast<long>(r.forms.size()) * repeats_of(r);
    }
  }
  const Scratch runs_dir(ctx.out + ".runs");
  const fs::path& scratch = runs_dir.dir;
  study::CsvWriter csv(ctx.out, suite,
                       {"run", "instance", "n", "task", "method", "ranks", "threads", "workers", "repeat",
                        "configurations", "wall_s", "configurations_per_s", "efficiency", "search_wall_s",
                        "search_efficiency", "peak_rss_mb", "best_config", "best_effort_n_s", "rows_match_first"});
  study::CsvWriter partitions(study::companion_csv(ctx.out, "_partition"), suite,
                              {"run", "instance", "workers", "partition", "max_over_mean"});
  const std::vector<int> partition_workers = study::counts_in(suite.params, "partition_workers", suite.path);
  std::vector<Measured> measured;
  double row_cost = NAN;
  for (const auto& r : runs) {
    const std::string method = study::string_in(r.entry, "method", r.where), task = suite.resolve(r.trajectory);
    const bool wrenches = ends_with(task, ".csv");
    for (const auto& form : r.forms) {
      const int n = study::structure_from(suite, form).size();
      Measured m;
      m.n = n;
      const auto layouts = study::strings_in(r.entry, "layouts", r.where);
      std::vector<double> least_wall(layouts.size(), INFINITY);
      RowsDigest first;
      // Repeats outside, layouts inside: a drift of the machine's other load touches every layout.
      for (int rep = 0; rep < repeats_of(r); ++rep) {
        double reference_wall = NAN, reference_search = NAN;
        for (std::size_t li = 0; li < layouts.size(); ++li) {
          const Layout l = parse_layout(layouts[li], r.where);
          const std::string results = (scratch / (r.name + "-" + l.text() + ".csv")).string();
          const auto argv = command(
              l, {"search", "--form", suite.resolve(form), "--method", method, wrenches ? "--wrenches" : "--trajectory",
                  task, "--out", results, "--overwrite", "--quiet", "--json"});
          const auto child = study::run_child(argv);
          if (child.exit_code != 0)  // under mpiexec the exit code may be mpiexec's own (it refuses root)
            throw std::runtime_error(r.name + " " + form + " on " + l.text() + ": " +
                                     (l.ranks > 1 ? "mpiexec (running modopt)" : std::string("modopt")) +
                                     " exited with " + std::to_string(child.exit_code) +
                                     (l.ranks > 1 ? "; its message is above (as root it needs "
                                                    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)"
                                                  : ""));
          const auto summary = nlohmann::json::parse(child.out);
          const double configurations = std::ldexp(1.0, n);
          const double search_wall = summary.at("wall_time_s").get<double>();
          if (l.workers() == 1 && std::isnan(reference_wall)) {
            reference_wall = child.wall_s, reference_search = search_wall;
            if (rep == 0) write_partitions(partitions, r.name, form, results, partition_workers);
          }
          const double efficiency = reference_wall / (child.wall_s * l.workers());
          const double search_efficiency = reference_search / (search_wall * l.workers());
          const RowsDigest rows = digest_rows(results);
          if (first.rows == 0) first = rows;
          if (std::isnan(row_cost)) row_cost = rank0_seconds_per_row(results, (scratch / "rows.csv").string(), 200000);
          least_wall[li] = std::min(least_wall[li], child.wall_s);
          m.row_bytes = mean_row_bytes(results, rows.rows);
          csv.row({r.name, form, study::cell(n), r.trajectory, method, study::cell(l.ranks), study::cell(l.threads),
                   study::cell(l.workers()), study::cell(rep), study::cell(configurations), study::cell(child.wall_s),
                   study::cell(configurations / child.wall_s), std::isnan(efficiency) ? "" : study::cell(efficiency),
                   study::cell(search_wall), std::isnan(search_efficiency) ? "" : study::cell(search_efficiency),
                   study::cell(child.peak_rss_mb), summary.value("best_config", std::string()),
                   summary["best_effort"].is_null() ? "" : study::cell(summary["best_effort"].get<double>()),
                   rows == first ? "yes" : "no"});
          ctx.progress(++done, total,
                       r.name + " " + form + " on " + l.text() + ": " + study::cell(child.wall_s) + " s, " +
                           study::cell(child.peak_rss_mb) + " MB");
        }
      }
      std::size_t fewest = 0;
      for (std::size_t li = 0; li < layouts.size(); ++li)
        if (parse_layout(layouts[li], r.where).workers() < parse_layout(layouts[fewest], r.where).workers())
          fewest = li;
      const int fewest_workers = parse_layout(layouts[fewest], r.where).workers();
      m.seconds_each = least_wall[fewest] * fewest_workers / std::ldexp(1.0, n);
      for (std::size_t li = 0; li < layouts.size(); ++li) {
        const int workers = parse_layout(layouts[li], r.where).workers();
        if (fewest_workers != 1 || workers == 1) continue;
        const double e = least_wall[fewest] / (workers * least_wall[li]);
        m.efficiency = std::isnan(m.efficiency) ? e : std::min(m.efficiency, e);
      }
      if (std::find(projected.begin(), projected.end(), r.name) != projected.end()) measured.push_back(m);
    }
  }
  if (measured.empty()) throw std::invalid_argument(suite.path + ": no run named in \"projection\" was measured");
  project(ctx, measured, row_cost);
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{
      "bench_scaling",
      "Exhaustive search on MPI ranks x threads: wall time, rate, efficiency, memory; writes long-format CSV.",
      {"partition_workers", "projection", "repeats", "runs"},
      {"_partition", "_projection"}};
  return study::run_study(argc, argv, spec, run);
}
