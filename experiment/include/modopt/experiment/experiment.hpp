#pragma once
// One experiment, described once: the form, the module parameters, the task (a trajectory flown
// in closed loop, or a wrench set allocated), the simulation options and the search method, each
// by the field lists of its options struct (fields.hpp). An experiment file is this struct as
// one JSON object whose keys are the field names (docs/parameters.md):
//   {"form": "rect:2x5", "module": {"mass_kg": 0.05}, "trajectory": "hover:1",
//    "simulation": {"integrator": "rk4", "gains": {"kp": 12}}, "search": {"method": "exhaustive"}}
// Every key is optional; experiment_to_json writes every field, so that a run can be repeated
// exactly (the round trip gives the same results stamp). prepare_search and run_search
// (run.hpp) turn it into a search that the command line and Python only call.
#include "modopt/fields.hpp"
#include "modopt/params.hpp"
#include "modopt/search/search.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace modopt::experiment {

struct Experiment {
  std::string form;  // a form file or spec (load_form)
  ModuleParams module;
  std::string trajectory = "lissajous";
  std::string payload;             // a payload file or list (payload.hpp); empty: no payload
  std::string wrenches;            // a wrench-set CSV: when given, the task instead of the trajectory
  std::string config;              // simulate: the configuration flown
  simulation::Options simulation;  // the controller gains and the roll gains among them
  search::Options search;

  template <class V>
  void visit(V& v) {
    v(field(form, "form", "", "a form file (.json or picture) or a spec line:N, rect:RxC, square:N, ring:N, corner:N"));
    v(group(module, "module", "module parameters"));
    v(field(trajectory, "trajectory", "",
            "lissajous, lissajous-paper, hover, helix, yaw (NAME:SECONDS) or a JSON file"));
    v(field(wrenches, "wrenches", "", "a CSV of wrenches fx,fy,fz,mx,my,mz as the task instead of the trajectory"));
    v(field(payload, "payload", "",
            "point masses carried: a payload file or its JSON list [{mass_kg, cell or position_m, inertia_kg_m2}] "
            "(docs/payload.md)"));
    v(field(config, "config", "", "simulate: the configuration bit string, character i = k_i"));
    v(group(simulation, "simulation", "closed-loop simulation settings"));
    v(group(search, "search", "search settings"));
  }
  // Every field's range, named by its path ("simulation.gains.kp must lie in ..."), and every
  // setting changed from its default that the task does not use: a setting of another integrator
  // ("simulation.rel_tol is not used by integrator split ..."), and with wrenches, the trajectory
  // and every simulation setting but the allocator and the allocation's.
  void validate() const;
};

// The cores of this machine (at least 1): the threads of a search or design that names none, on
// the command line and in Python alike.
int machine_cores();
// The defaults with the machine's cores as threads, under a file or dict that names none.
Experiment machine_defaults();

// The structure of the experiment's form, module parameters and payload.
Structure make_structure(const Experiment& e);

// The simulation settings as a run flies them: a dock limit implies the dock loads (it measures
// them to hold itself, and the rows are the same), so the two spellings are one experiment with
// one stamp.
simulation::Options as_flown(simulation::Options o);
// e as the run on s uses it: as_flown settings, and in module.spacing_m the spacing s has (a
// form's own spacing_m replaces the parameter); what --print-experiment writes.
Experiment as_run(Experiment e, const Structure& s);

// The settings of an experiment file's text over `defaults`, each checked as it is read (a known
// key of its type); a "payload" given as a JSON list is kept as its text (load_payload reads
// either); throws std::invalid_argument starting with origin. Not validated as a whole: the
// command line validates the experiment once its options are over it, so that an option can
// make a file's setting consistent (--integrator cvode over a file's rel_tol).
Experiment read_experiment(const std::string& text, const std::string& origin, Experiment defaults = {});
// read_experiment over the defaults, validated.
Experiment experiment_from_json(const std::string& text, const std::string& origin, Experiment defaults = {});
// read_experiment of the file at path (at most kMaxInputBytes, text_input.hpp), its relative file
// paths taken from the file's directory (with_paths_from), so that it runs the same from any
// directory.
Experiment read_experiment_file(const std::string& path, Experiment defaults = {});
// read_experiment_file over the defaults, validated.
Experiment load_experiment(const std::string& path, Experiment defaults = {});
// e with each relative file path taken relative to dir: the form, trajectory, payload and wrench
// files, told from a spec (rect:2x5), a trajectory name (hover:2) or a payload list as their
// loaders tell them (looks_like_form_spec, looks_like_trajectory_file, is_payload_list).
Experiment with_paths_from(Experiment e, const std::string& dir);
// with_paths_from the current directory: what the experiment means wherever it is used later
// (Python's Experiment of a dict, --print-experiment).
Experiment with_absolute_paths(Experiment e);
// Every field as a JSON object, a payload list as the list (not its text), paths as they are.
nlohmann::json experiment_fields(const Experiment& e);
// experiment_fields pretty-printed (2 spaces) and newline-terminated, its file paths absolute
// (from the current directory); experiment_from_json reads it back from any directory.
std::string experiment_to_json(const Experiment& e);

}  // namespace modopt::experiment
