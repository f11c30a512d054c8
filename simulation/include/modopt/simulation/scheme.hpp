#pragma once
// The integration schemes a user chooses between for the plant of paper Sec. II in the closed
// loop of Fig. 4, by name ("split", "rk4", "cvode-klu", ...). The names, the list of them in
// help texts and errors, and parsing all come from this enum.
//   split        roll loops in closed form, rigid body by RK4 per hold period (the default)
//   rk4          full right-hand side, fixed-step RK4
//   cvode        CVODE Adams, functional iteration
//   cvode-bdf    CVODE BDF, Newton, dense or KLU by size
//   cvode-dense  CVODE Adams, Newton with the dense linear solver
//   cvode-klu    CVODE Adams, Newton with the KLU sparse linear solver
#include <string>
#include <vector>

namespace modopt::simulation {

enum class Scheme { split, rk4, cvode, cvode_bdf, cvode_dense, cvode_klu };
constexpr Scheme kLastScheme = Scheme::cvode_klu;  // keep it the last enumerator: the names are listed up to it

const char* to_string(Scheme s);
// Inverse of to_string; throws std::invalid_argument listing the known names.
Scheme parse_scheme(const std::string& name);
std::vector<std::string> scheme_names();

}  // namespace modopt::simulation
