#!/usr/bin/env bash
# The test command: installs what is missing, then configures, builds and runs the whole test
# suite through the `ci` workflow preset (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake --workflow --preset ci
