#include "ipopt_structure.hpp"

#include <cmath>

namespace planner {
namespace {

unsigned char bound_bits(double lo, double hi, double lower_inf, double upper_inf) {
  return static_cast<unsigned char>((lo > lower_inf ? 1 : 0) | (hi < upper_inf ? 2 : 0) |
                                    (lo == hi ? 4 : 0));
}

}  // namespace

void bound_pattern(const TrajectoryNlp& nlp, double lower_inf, double upper_inf,
                   std::vector<unsigned char>* out) {
  const std::vector<double>& xl = nlp.variable_lower();
  const std::vector<double>& xu = nlp.variable_upper();
  const std::vector<double>& gl = nlp.constraint_lower();
  const std::vector<double>& gu = nlp.constraint_upper();
  out->resize(xl.size() + gl.size());
  unsigned char* p = out->data();
  for (size_t i = 0; i < xl.size(); ++i) *p++ = bound_bits(xl[i], xu[i], lower_inf, upper_inf);
  for (size_t r = 0; r < gl.size(); ++r) *p++ = bound_bits(gl[r], gu[r], lower_inf, upper_inf);
}

bool gradient_scaling_is_identity(const std::vector<double>& grad_f,
                                  const std::vector<double>& jac_values, double max_gradient) {
  // GradientScaling scales the objective when max |grad f| > max_gradient, and all rows of a
  // constraint family (equalities, inequalities) when one row's largest entry is: with every
  // entry at most max_gradient neither happens.
  for (double v : grad_f)
    if (!(std::abs(v) <= max_gradient)) return false;
  for (double v : jac_values)
    if (!(std::abs(v) <= max_gradient)) return false;
  return true;
}

}  // namespace planner
