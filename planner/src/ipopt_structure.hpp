#pragma once
// What Ipopt 3.11 builds once per NLP structure and may keep between solves (private to the
// planner): the vector spaces it derives from the bounds, and its gradient-based NLP scaling.
// With its option warm_start_same_structure, ReOptimizeTNLP keeps both (OrigIpoptNLP skips
// TNLPAdapter::GetSpaces and NLPScalingObject::DetermineScaling), which is right only while
// neither would come out differently.

#include <vector>

#include "planner/nlp.hpp"

namespace planner {

/// Ipopt's reading of the NLP's bounds when it builds its vector spaces: for each variable,
/// then each constraint row, bit 0 a finite lower bound (> lower_inf), bit 1 a finite upper
/// bound (< upper_inf), bit 2 equal bounds (a fixed variable, an equality row). Two NLPs with
/// the same pattern get the same spaces, bound selections and equality/inequality split.
void bound_pattern(const TrajectoryNlp& nlp, double lower_inf, double upper_inf,
                   std::vector<unsigned char>* out);

/// True if Ipopt's gradient-based scaling (GradientScaling with nlp_scaling_max_gradient
/// max_gradient and no target gradients) computed from this objective gradient and these
/// Jacobian values is the identity: no entry larger than max_gradient in magnitude.
bool gradient_scaling_is_identity(const std::vector<double>& grad_f,
                                  const std::vector<double>& jac_values, double max_gradient);

}  // namespace planner
