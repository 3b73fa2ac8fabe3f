#!/usr/bin/env bash
# Configures and builds mcid in ./build (Release). MCID_WERROR=ON|OFF overrides the warnings-as-
# errors default (ON with GCC 12, the toolchain CI uses).
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
if [ -n "${MCID_WERROR:-}" ]; then extra+=(-DMCID_WERROR="$MCID_WERROR"); fi
# ccache when the machine has it (not required; CI's fresh machine builds without).
if command -v ccache >/dev/null; then extra+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${extra[@]}" >/dev/null
cmake --build build -j"$(nproc)"
