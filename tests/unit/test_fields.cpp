// The field lists (fields.hpp): every field of every options struct is in the results stamp
// (unless it changes no answer), read back by the JSON reader, range-checked with its name in the
// message, and documented. A field missing from any one of them fails here; the command line's
// help and Python's keywords are checked against the same lists in test_cli and python/tests.
#define BOOST_TEST_MODULE fields
#include <boost/test/unit_test.hpp>

#include "modopt/experiment/experiment.hpp"
#include "modopt/form.hpp"
#include "modopt/json_fields.hpp"
#include "modopt/parameter_file.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/trajectory.hpp"
#include "test_support.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

using namespace modopt;

namespace {

// Counts the fields (groups flattened), or changes field number `target` to another valid value
// (or, with invalid, to one outside its range) and records its name.
class Walk {
 public:
  explicit Walk(int target = -1, bool invalid = false) : target_(target), invalid_(invalid) {}
  template <class T>
  void operator()(const Field<T>& f) {
    if (index_++ != target_) return;
    name = prefix_ + f.name, stamped = f.stamped && group_stamped_,
    has_range = f.range.lo > -INFINITY || f.range.hi < INFINITY;
    if constexpr (std::is_same_v<T, bool>) f.value = !f.value;
    else if constexpr (std::is_integral_v<T>)
      f.value = invalid_ ? T(f.range.lo - 1) : f.range.contains(f.value + 1.0) ? f.value + 1 : f.value - 1;
    else if constexpr (std::is_same_v<T, double>) f.value = invalid_ ? NAN : changed(f.value, f.range);
    else if constexpr (std::is_same_v<T, std::optional<double>>)
      f.value = invalid_ ? NAN : f.value ? changed(*f.value, f.range) : 1e-4;
    else if constexpr (std::is_same_v<T, Eigen::Vector3d>) f.value[1] = invalid_ ? NAN : changed(f.value[1], f.range);
  }
  template <class E>
  void operator()(const Choice<E>& c) {
    if (index_++ != target_) return;
    name = prefix_ + c.name, stamped = true, has_range = false;
    c.value = c.parse(c.names()[(static_cast<std::size_t>(c.value) + 1) % c.names().size()]);
  }
  template <class S>
  void operator()(const Group<S>& g) {
    const std::string outer = prefix_;
    const bool outer_stamped = group_stamped_;
    prefix_ += std::string(g.name) + ".";
    group_stamped_ = group_stamped_ && g.stamped;
    g.value.visit(*this);
    prefix_ = outer;
    group_stamped_ = outer_stamped;
  }
  int count() const { return index_; }
  std::string name;
  bool stamped = false, has_range = false;

 private:
  static double changed(double x, const Range& r) { return r.contains(x * 0.5) ? x * 0.5 : x * 1.5; }
  int target_, index_ = 0;
  bool invalid_, group_stamped_ = true;
  std::string prefix_;
};

template <class S>
int field_count() {
  Walk w;
  S s;
  s.visit(w);
  return w.count();
}

// The stamp a search of s with these settings writes, as one text.
std::string stamp_text(const ModuleParams& module, const simulation::Options& sim, const search::Options& so) {
  const Structure s(load_form("rect:2x3"), module);
  const auto trajectory = load_trajectory("hover:0.1");
  const auto evaluator = search::make_simulate_evaluator(s, *trajectory, sim);
  std::string text;
  for (const auto& [key, value] : search::make_stamp(s, *evaluator, so).fields) text += key + ": " + value + "\n";
  return text;
}

// A scheme that uses the simulation field `name`, so that the stamp shows it.
simulation::Scheme scheme_using(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(simulation::kLastScheme); ++i)
    if (simulation::scheme_uses(static_cast<simulation::Scheme>(i), name)) return static_cast<simulation::Scheme>(i);
  BOOST_FAIL("no scheme uses " + name);
  return {};
}

// Field `i` of S changed, in `stamp` (given the changed struct) unless it changes no answer, read
// back from JSON, and refused by name outside its range.
template <class S>
void check_field(int i, const std::function<std::string(const S&)>& stamp,
                 const std::function<void(S&, const std::string&)>& prepare = {}) {
  S base;
  Walk probe(i);
  S probe_copy;
  probe_copy.visit(probe);
  if (prepare) prepare(base, probe.name);
  S changed = base;
  Walk walk(i);
  changed.visit(walk);
  // Whether the changed value is stamped: a field or group may be stamped only when it differs
  // from what earlier results files imply (dock_utilisation_max set, dock parameters changed).
  S again = changed;
  Walk stamped_after(i);
  again.visit(stamped_after);
  BOOST_TEST_CONTEXT(walk.name) {
    BOOST_CHECK_NO_THROW(changed.validate());
    BOOST_TEST((stamp(changed) != stamp(base)) == stamped_after.stamped);
    const nlohmann::json j = fields_to_json(changed);
    S read;
    read_fields(read, JsonSource(j, "test"), "setting");
    BOOST_TEST(fields_to_json(read) == j);
    BOOST_TEST(stamp(read) == stamp(changed));
    if (walk.has_range) {
      S bad = base;
      Walk invalid(i, true);
      bad.visit(invalid);
      const std::string error = test::error_of([&] { bad.validate(); });
      BOOST_TEST(test::contains(error, walk.name + " must lie in"), error);
    }
    bool documented = false;
    for (const FieldDoc& d : field_docs(S{})) documented |= d.name == walk.name && !d.description.empty();
    BOOST_TEST(documented);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_module_parameter_is_stamped_read_checked_and_documented) {
  BOOST_TEST(field_count<ModuleParams>() == 11);
  for (int i = 0; i < field_count<ModuleParams>(); ++i)
    check_field<ModuleParams>(i, [](const ModuleParams& m) { return stamp_text(m, {}, {}); });
}

BOOST_AUTO_TEST_CASE(every_simulation_setting_is_stamped_read_checked_and_documented) {
  // integrator (1) + 6 integrator settings + split_substeps + rate + allocator + allocation (6)
  // + gains (4) + roll gains (2) + 2 divergence thresholds + dock_loads, dock_limit
  BOOST_TEST(field_count<simulation::Options>() == 26);
  for (int i = 0; i < field_count<simulation::Options>(); ++i)
    check_field<simulation::Options>(
        i, [](const simulation::Options& o) { return stamp_text({}, o, {}); },
        [](simulation::Options& o, const std::string& name) { o.integrator.scheme = scheme_using(name); });
}

BOOST_AUTO_TEST_CASE(every_search_setting_is_stamped_read_checked_and_documented) {
  BOOST_TEST(field_count<search::Options>() == 4);
  for (int i = 0; i < field_count<search::Options>(); ++i)
    check_field<search::Options>(
        i, [](const search::Options& o) { return stamp_text({}, {}, o); },
        [](search::Options& o, const std::string& name) {
          if (name == "budget") o.method = search::Method::guided;  // only guided takes one
        });
}

BOOST_AUTO_TEST_CASE(every_parameter_file_key_is_read) {
  BOOST_TEST(field_count<ParameterSet>() == 17);
  for (int i = 0; i < field_count<ParameterSet>(); ++i)
    check_field<ParameterSet>(i, [](const ParameterSet& p) {
      simulation::Options o;
      o.gains = p.controller, o.roll_gains = p.roll;
      return stamp_text(p.module, o, {});
    });
}

// The stamp lines of the default experiment are those of the files written before the field
// lists (data/ground_truth), so that those files still resume.
BOOST_AUTO_TEST_CASE(the_default_stamp_is_unchanged) {
  const ModuleParams m;
  BOOST_TEST(
      m.describe() ==
      "mass_kg=0.040000000000000001 inertia_kg_m2=(2.3951000000000002e-05,2.3951000000000002e-05,3.2347e-05) "
      "roll_inertia_kg_m2=1.395e-05 spacing_m=0.115 rotor_offset_m=0.032500000000000001 "
      "rotor_force_max_n=0.14899999999999999 roll_limit_rad=0.78539816339744828 gravity_m_s2=9.8100000000000005");
  BOOST_TEST(
      simulation::Options{}.describe() ==
      "rate_hz=200 gains=(10,5,5,3) roll_gains=(14400,240) allocator=active-set [tolerance=9.9999999999999998e-13 "
      "max_iterations=200 warm_start=1 ipopt_mu_target=1e-14] integrator=[split substeps=2 (rk4 h=0.00125 where "
      "rotors saturate)] divergence=(1 m,1 rad)");
  BOOST_TEST(search::Options{}.describe() == "subgroup rank_tol=1.0000000000000001e-09");
}

// The CVODE settings that were missing from the stamp are in it for the schemes that use them.
BOOST_AUTO_TEST_CASE(cvode_stamps_name_every_setting_they_use) {
  simulation::IntegratorOptions o;
  o.scheme = simulation::Scheme::cvode_bdf;
  BOOST_TEST(o.describe() ==
             "cvode-bdf-auto rtol=1e-08 atol=1e-10 initial_step_s=unset max_steps=100000 klu_from_states=80");
  o.scheme = simulation::Scheme::cvode;
  BOOST_TEST(o.describe() == "cvode-adams-fixedpoint rtol=1e-08 atol=1e-10 initial_step_s=unset max_steps=100000");
  BOOST_TEST(test::error_of([] { simulation::refuse_unused(simulation::Scheme::cvode_klu, {"klu_from_states"}); }) ==
             "klu_from_states is not used by integrator cvode-klu; it applies to cvode-bdf (dense or KLU by size)");
}

BOOST_AUTO_TEST_CASE(unknown_keys_are_refused_listing_the_known_ones) {
  simulation::Options o;
  const std::string error = test::error_of([&] {
    read_fields(o, JsonSource(nlohmann::json{{"gains", {{"kq", 1}}}}, "exp.json"), "setting");
  });
  BOOST_TEST(error == "exp.json: \"gains\": unknown setting \"kq\" (allowed: kp, kd, kr, komega)");
  BOOST_TEST(test::contains(test::error_of([&] {
                              read_fields(o, JsonSource(nlohmann::json{{"max_steps", 1e20}}, "exp.json"), "setting");
                            }),
                            "exp.json: \"max_steps\" must be an integer"));
  BOOST_TEST(test::contains(
      test::error_of([&] {
        read_fields(o, JsonSource(nlohmann::json{{"split_substeps", 5000000000LL}}, "exp.json"), "setting");
      }),
      "exp.json: \"split_substeps\" must lie in [1, 1000], got 5000000000"));
}

// docs/parameters.md is the field lists' table; when a field changes, the test writes the new
// table to the scratch directory for docs/ (cp build/tests/scratch/parameters.md docs/).
BOOST_AUTO_TEST_CASE(the_parameter_table_in_docs_is_generated_from_the_field_lists) {
  const std::string generated =
      "# Settings\n\n"
      "Generated from the field lists (`visit()` in each options struct; tests/unit/test_fields.cpp checks\n"
      "that this file is current). The names are the keys of parameter and experiment files and the\n"
      "keywords of Python's `modopt.simulate` and `modopt.search`; a dotted name is a nested object\n"
      "(`gains.kp` is `{\"gains\": {\"kp\": ...}}`).\n\n"
      "## Module parameters and gains (`--params` file; `params` of `modopt.Structure` takes the module\n"
      "parameters, `modopt.simulate` and `modopt.search` the gains as `gains` and `roll_gains`)\n\n" +
      field_table(field_docs(ParameterSet{})) +
      "\n## Simulation (`modopt simulate`, the flight task of `modopt search`)\n\n" +
      field_table(field_docs(simulation::Options{})) +
      "\nA setting that the integrator does not use (simulation/integration.cpp) is refused: given on\n"
      "the command line (or as a Python keyword), always, even at its default; in an experiment file,\n"
      "once it differs from its default, since `--print-experiment` writes every default. A\n"
      "wrench-set task (`wrenches`) refuses a trajectory and every setting here but `allocator` and\n"
      "`allocation.*` the same way.\n\n"
      "`rel_tol` lies in [1e-13, 1e-3] and `abs_tol` in [1e-15, 1e-3]: tighter, CVODE's error tests meet\n"
      "the rounding of states of order 1; looser, its steps cross the control periods' transients and\n"
      "an effort is off by percents (rtol 1e308 completed 3.5 % off). The roll gains bound the RK4 step\n"
      "of `rk4` and of `split`'s saturated periods: |lambda| h <= 0.3 for the larger root of\n"
      "lambda^2 + kd lambda + kp (0.15 at the defaults, which keep `rk4_step_s`; docs/architecture.md),\n"
      "and gains that would need steps below 1e-6 s (kp above 9e10, or kd above 3e5) are refused for\n"
      "them, naming the gains.\n"
      "\n## Search (`modopt search`)\n\n" +
      field_table(field_docs(search::Options{})) +
      "\n`modopt search` runs on the machine's cores (shared among the MPI ranks on one machine)\n"
      "unless `threads` is given, by `--threads` or in the experiment file; `threads` 1 is the\n"
      "library's default. A search refuses an experiment's `config` (the configuration `modopt\n"
      "simulate` flies).\n";
  std::ifstream in(test::data_path("../docs/parameters.md"));
  const std::string stored((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (stored != generated) {
    std::ofstream(test::scratch_path("parameters.md")) << generated;
    BOOST_ERROR("docs/parameters.md is not the generated table; the current one is " +
                test::scratch_path("parameters.md"));
  }
}

// Every setting of an experiment is in the help of `modopt search` and `modopt simulate`, by the
// name an experiment file gives it.
BOOST_AUTO_TEST_CASE(every_setting_is_in_the_command_lines_help) {
  const std::vector<FieldDoc> docs = field_docs(experiment::Experiment{});
  BOOST_TEST(docs.size() == 5u + 11u + 26u + 4u);  // form, trajectory, wrenches, payload, config, then the groups
  for (const char* command : {"search", "simulate"}) {
    const std::string help = test::run_cli(std::string(command) + " --help").out;
    for (const FieldDoc& d : docs)
      BOOST_TEST((test::contains(help, "\n  " + d.name + ":") || test::contains(help, "\n  " + d.name + " [")),
                 command << ": " << d.name);
  }
}

BOOST_AUTO_TEST_CASE(an_experiment_reads_back_what_it_writes) {
  experiment::Experiment e;
  e.form = "rect:2x3", e.trajectory = "hover:1", e.module.mass_kg = 0.05, e.simulation.gains.kp = 12;
  e.simulation.integrator.scheme = simulation::Scheme::cvode_bdf;  // a scheme that uses initial_step_s
  e.simulation.integrator.settings.initial_step_s = 1e-5, e.search.method = search::Method::guided;
  const std::string text = experiment::experiment_to_json(e);
  BOOST_TEST(experiment::experiment_to_json(experiment::experiment_from_json(text, "e.json")) == text);
  BOOST_TEST(test::error_of([] {
               experiment::experiment_from_json(R"({"simulation": {"gains": {"kp": -1}}})", "e.json");
             }) == "e.json: simulation.gains.kp must lie in (0, inf), got -1");
  BOOST_TEST(test::contains(test::error_of([] { experiment::experiment_from_json(R"({"forms": 1})", "e.json"); }),
                            "e.json: unknown setting \"forms\" (allowed: form, module, trajectory"));
}

// A stamp quoted in a message: its full-precision decimals at their shortest text, each still
// reading back as the same double; integers and digits inside words as they were.
BOOST_AUTO_TEST_CASE(a_stamp_is_quoted_with_its_numbers_at_their_shortest) {
  BOOST_TEST(full_precision(0.03) == "0.029999999999999999");
  BOOST_TEST(shortest_numbers("mass_kg=" + full_precision(0.03) + " cell=1,0 inertia_kg_m2=(0,0," +
                              full_precision(2e-6) + ")") == "mass_kg=0.03 cell=1,0 inertia_kg_m2=(0,0,2e-06)");
  BOOST_TEST(shortest_numbers("rect:2x3 bits=001110 v2 x=-0.10000000000000001") == "rect:2x3 bits=001110 v2 x=-0.1");
  for (double x : {0.1 + 0.2, 1.0 / 3, 6.02214076e23, -4.9e-324})
    BOOST_TEST(std::strtod(shortest_numbers(full_precision(x)).c_str(), nullptr) == x);
}
