#!/usr/bin/env python3
"""Groups a `perf report --sort dso,sym -q` listing (stdin) into the parts of a solve and prints
their shares: our LDL^T (factorization, triangular solves, refinement), Ipopt's own code, BLAS,
the projections, the step model (quadrature), the other callbacks, sines and cosines (libm),
allocation, process start-up (dynamic linker) and the kernel. Used by scripts/profile.sh."""
import re
import sys

PARTS = [
    ("LDL factorization", lambda d, s: "SparseLdl::factorize" in s or "analyse" in s),
    ("LDL triangular solves", lambda d, s: "SparseLdl::solve_factor" in s),
    ("LDL refinement (residuals)", lambda d, s: "SparseLdl::solve" in s),
    ("Ipopt's own code", lambda d, s: "libipopt" in d),
    ("BLAS", lambda d, s: "libblas" in d or "liblapack" in d),
    ("projections", lambda d, s: "Polyline" in s or "rtree" in s or "boost::geometry" in s
     or "Evaluation::update" in s),
    ("step model (quadrature)", lambda d, s: "StepModel" in s or "heading_gradient" in s
     or "heading_increment" in s or "DynamicsConstraints" in s),
    ("sin, cos, atan2, hypot (libm)", lambda d, s: "libm" in d or "hypot" in s),
    ("allocation", lambda d, s: re.search(r"malloc|_int_free|cfree|operator new|operator delete"
                                          r"|free@", s) is not None),
    ("process start-up (dynamic linker)", lambda d, s: "ld-linux" in d),
    ("kernel", lambda d, s: "kernel" in d),
    ("other callbacks and NLP", lambda d, s: "planner::" in s),
]

shares = {name: 0.0 for name, _ in PARTS}
shares["rest"] = 0.0
for line in sys.stdin:
    m = re.match(r"\s*([0-9.]+)%\s+(\S+)\s+\[.\]\s+(.*)", line)
    if not m:
        continue
    pct, dso, sym = float(m.group(1)), m.group(2), m.group(3)
    for name, test in PARTS:
        if test(dso, sym):
            shares[name] += pct
            break
    else:
        shares["rest"] += pct
for name, pct in shares.items():
    print(f"{pct:6.1f} %  {name}")
