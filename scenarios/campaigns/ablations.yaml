# The paper's ablations in closed loop, side by side on the same cases: warm start, corridor
# smoothing, the projection index, exact vs limited-memory Hessian, MUMPS vs our LDL^T.
# Every shipped scenario under each configuration (iteration budget: reproducible outcomes).
name: ablations
timing: iteration_budget
iteration_budget: 60
render: failed
scenarios:
  - files: ../*.yaml
configurations:
  default: {}
  no_warm_start: {warm_start: false}
  raw_corridor: {smooth_corridor: false}
  linear_projection: {projection: linear}
  lbfgs: {exact_hessian: false}
  mumps: {linear_solver: mumps}
