#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds, runs ctest.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/setup.sh"
cd "$here"
ctest --test-dir build --output-on-failure -j "$(nproc)"
