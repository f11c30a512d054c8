#pragma once
// The search strategies of paper Sec. IV, each a sequence of Engine batches (guided search,
// which is not in the paper: guided.hpp).
#include "engine.hpp"

namespace modopt::search {

// Alg. 1 over all 2^n configurations (n ≤ 40), streamed in lexicographic order. bounded: exact
// branch and bound in the order of the evaluator's surrogate (ties: lowest bits), which is held:
// 16 bytes per configuration (n ≤ 28; 16 MiB at n = 20, 256 MiB at 24).
void exhaustive_search(const Structure& s, Engine& engine, bool skip_singular, bool bounded);
// Alg. 3 with the subgroups of Alg. 2: from k = 0, each subgroup's 2^|G| settings with the other
// bits fixed, keeping the least-effort completing setting (none: the bits stay).
void subgroup_search(const Structure& s, Engine& engine, bool skip_singular);

// The Fz columns of A(k), (1, y_i, -x_i) in (Fz, Mx, My), do not depend on k, and have rank < 3
// exactly when the modules' cells lie on one line: then every configuration is singular,
// whatever its Fy columns. Decided on the integer cells, not by a rank tolerance, which mixes
// N and N m in that block (a large --rank-tol or a small spacing called a 2x2 square a line).
bool modules_on_one_line(const Structure& s);
// Why a -rank method found nothing when it pruned every configuration it considered (none, for
// guided-rank on a line): the form's, or the configurations tried.
std::string singular_message(const Structure& s, Method method);

}  // namespace modopt::search
