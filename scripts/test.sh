#!/usr/bin/env bash
# Installs what is missing, checks the formatting (clang-format), builds, and runs the whole
# test suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
# The formatter is enforced: every tracked C++ source as the repo's .clang-format has it.
git ls-files -z '*.cpp' '*.hpp' '*.h' | xargs -0 clang-format --dry-run -Werror
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
