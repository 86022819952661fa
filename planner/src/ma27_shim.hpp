#pragma once
// SparseLdl behind Ipopt's MA27 interface (private to the planner): Ipopt loads "MA27" through
// its HSL loader, and these functions put our solver in its place for linear_solver "ldl".

#include <string>

namespace planner {

/// Layout of the KKT matrix Ipopt is about to factorize: [x (n_x), slacks (m_ineq),
/// equality duals (m_eq), inequality duals (m_ineq)]. Thread-local; 0 clears it.
void ldl_set_kkt_layout(int n_x, int m_eq, int m_ineq);

/// Installs SparseLdl as Ipopt's MA27 (linear_solver "ma27" then means this solver). Returns
/// false with a message if Ipopt's linear solver loader refuses.
bool ldl_install_as_ma27(std::string* error);
/// Restores Ipopt's own MA27 look-up (the HSL library), e.g. for linear_solver "ma27".
void ldl_uninstall_ma27();

}  // namespace planner
