#pragma once
// Warm-starting the dual variables: the previous cycle's multipliers moved with the states.

#include <vector>

#include "planner/nlp.hpp"
#include "planner/types.hpp"

namespace planner {

/// Fills the bound multipliers (zl, zu) and constraint multipliers (lambda) for `nlp` from the
/// previous solve `warm`, shifted by round(elapsed_s / dt) states: block i takes the old block
/// i + shift, the last block repeats beyond the old horizon (with zero dynamics multipliers), and
/// a moving obstacle's rows take those of the same id (zero for one not seen before). With
/// tail_steps as shift_trajectory's, the blocks of the kept tail (after state
/// kept_tail_start(n, tail_steps)) take the old blocks of the same index instead, as their
/// states and controls do (nothing then lies beyond the old horizon). Returns false, leaving
/// the outputs unspecified, if warm's layout does not fit the NLP's.
bool shift_multipliers(const TrajectoryNlp& nlp, const WarmStart& warm, double elapsed_s,
                       int tail_steps, std::vector<double>* zl, std::vector<double>* zu,
                       std::vector<double>* lambda);

}  // namespace planner
